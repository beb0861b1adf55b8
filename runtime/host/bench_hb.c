/*
 * ssi-bench: the harmonic-balance and time-history contenders
 * (bench_hb.h).  Every contender starts from the same KB solution of the
 * sweep at each of its points, so the time is that of the method alone.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench_hb.h"
#include "ssi_hb.h"
#include "timehistory.h"
#include "variant_model.h"

#define BHB_FTOL 1e-10
#define BHB_MAX_ITER 60
#define BHB_NX (SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX))

const char *const ssi_bench_hb_names[BHB_COUNT] = {
    "ssi-hb-7", "ssi-hb-15", "ssi-hb-31", "ssi-hb-15-odd", "ssi-hb-31-odd", "time-history"};
const char *const ssi_bench_hb_help[BHB_COUNT] = {
    "harmonic balance, harmonics 0..7, from KB (+ predict)",
    "harmonic balance, harmonics 0..15, from KB (+ predict)",
    "harmonic balance, harmonics 0..31, from KB (+ predict)",
    "odd harmonics 1..15 only (--odd)",
    "odd harmonics 1..31 only (--odd)",
    "ssi's integrator to steady state (ssi verify)"};

static const int bhb_order[BHB_NHB] = {7, 15, 31, 15, 31};
static const int bhb_odd[BHB_NHB] = {0, 0, 0, 1, 1};

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;

    return (x > y) - (x < y);
}

/* Indices of n points spread evenly over the converged ones of the sweep. */
static long pick(const unsigned char *ok, long npts, long n, long *idx)
{
    long i, k = 0, nok = 0, seen = 0;

    for (i = 0; i < npts; i++)
        nok += ok[i] != 0;
    if (n > nok)
        n = nok;
    for (i = 0; i < npts && k < n; i++) {
        if (!ok[i])
            continue;
        /* the seen-th converged point is taken when it crosses k's share */
        if (seen * n >= k * nok)
            idx[k++] = i;
        seen++;
    }
    return k;
}

/* First harmonics (Gamma_x, Gamma_theta, delta_1, delta_2; re, im) and
 * element peaks of an HB solution, as the time history reports them. */
static void hb_observe(ssi_hb *s, double w, const ssi_real *X, double *q, double *pk)
{
    ssi_real c[SSI_HB_NC(SSI_HB_H_MAX)];
    int e, j;

    for (j = 0; j < 2 && j < s->m->ns; j++) {
        q[2 * j] = X[j * s->nc + 1];
        q[2 * j + 1] = -X[j * s->nc + 2];
    }
    ssi_hb_residual(s, w, X, s->R, 0, 0);
    for (e = 0; e < 2 && e < s->m->base.ne; e++) {
        ssi_hb_element_coefs(s, X, e, c);
        q[4 + 2 * e] = c[1];
        q[5 + 2 * e] = -c[2];
        pk[e] = s->info[e].peak;
    }
}

void ssi_bench_hb_run(const ssi_cli_model *mo, const double *omega, const double *kb,
                      const unsigned char *kb_ok, long npts, long hb_points,
                      long th_points, int repeats, const int *wanted,
                      double (*clock)(void), ssi_bench_hb *out)
{
    const ssi_dmodel *dm = NULL;
    double din[SSI_DM_NIN_MAX], *times = NULL, *thq = NULL, *thpk = NULL;
    ssi_real p[SSI_DM_NP_MAX], *buf = NULL, X[BHB_NX];
    long *hidx = NULL, *tidx = NULL, nh, nt, i, len;
    int c, r, rep_th = repeats < 3 ? repeats : 3;
    ssi_hb s;
    ssi_th_opts o;

    memset(out, 0, sizeof *out);
    for (c = 0; c < BHB_COUNT; c++)
        out->row[c].max_dev_th = NAN;
    out->jac_us_analytic = out->jac_us_fd = NAN;
    if (ssi_variant_declared(mo, &dm, din, p) != 0 || dm->ns != 2 || dm->base.ne != 2) {
        out->why = "no declared model of this variant with 2 DOFs and 2 elements";
        return;
    }
    len = ssi_hb_buf_len(dm, SSI_HB_H_MAX);
    buf = malloc(sizeof *buf * (size_t)len);
    hidx = malloc(sizeof *hidx * (size_t)(hb_points + 1));
    tidx = malloc(sizeof *tidx * (size_t)(th_points + 1));
    times = malloc(sizeof *times * (size_t)(repeats + 1));
    thq = malloc(sizeof *thq * 8 * (size_t)(th_points + 1));
    thpk = malloc(sizeof *thpk * 2 * (size_t)(th_points + 1));
    if (!buf || !hidx || !tidx || !times || !thq || !thpk) {
        out->why = "out of memory";
        goto done;
    }
    nh = pick(kb_ok, npts, hb_points, hidx);
    nt = pick(kb_ok, npts, th_points, tidx);
    ssi_th_opts_default(&o);

    /* the time history first: its points are the accuracy reference */
    if (wanted[BHB_TH]) {
        ssi_bench_hb_row *row = &out->row[BHB_TH];

        row->available = 1;
        row->points = nt;
        for (r = 0; r < rep_th; r++) {
            double t0 = clock();
            long conv = 0;

            for (i = 0; i < nt; i++) {
                ssi_th_result tr;
                int j;

                ssi_th_verify_point(mo->model, mo->p, omega[tidx[i]], kb + 4 * tidx[i],
                                    SSI_TH_START_KB, &o, &tr);
                if (tr.status != SSI_TH_OK) {
                    thpk[2 * i] = NAN;
                    continue;
                }
                conv++;
                for (j = 0; j < 4; j++) {
                    thq[8 * i + 2 * j] = tr.qr[j];
                    thq[8 * i + 2 * j + 1] = tr.qi[j];
                }
                thpk[2 * i] = tr.peak[0];
                thpk[2 * i + 1] = tr.peak[1];
                row->iters_per_point += (double)tr.cycles;
            }
            times[r] = (clock() - t0) * 1e6 / (double)(nt > 0 ? nt : 1);
            row->converged = conv;
        }
        row->iters_per_point /= (double)(rep_th * (nt > 0 ? nt : 1));
        qsort(times, (size_t)rep_th, sizeof *times, cmp_double);
        row->us_per_point = times[rep_th / 2];
        row->us_min = times[0];
        row->us_max = times[rep_th - 1];
    }
    for (c = 0; c < BHB_NHB; c++) {
        ssi_bench_hb_row *row = &out->row[c];
        const int H = bhb_order[c], odd = bhb_odd[c];

        if (!wanted[c] || H > SSI_HB_H_MAX)
            continue;
        row->available = 1;
        row->points = nh;
        for (r = 0; r < repeats; r++) {
            double t0 = clock();
            long conv = 0, iters = 0;

            for (i = 0; i < nh; i++) {
                ssi_hb_init(&s, dm, p, H, odd, buf, len);
                ssi_hb_from_kb(&s, kb + 4 * hidx[i], X);
                ssi_hb_predict(&s, omega[hidx[i]], X);
                if (ssi_hb_solve(&s, omega[hidx[i]], X, BHB_FTOL, BHB_MAX_ITER) == SSI_SUCCESS)
                    conv++;
                iters += s.iters;
            }
            times[r] = (clock() - t0) * 1e6 / (double)(nh > 0 ? nh : 1);
            row->converged = conv;
            row->iters_per_point = (double)iters / (double)(nh > 0 ? nh : 1);
        }
        qsort(times, (size_t)repeats, sizeof *times, cmp_double);
        row->us_per_point = times[repeats / 2];
        row->us_min = times[0];
        row->us_max = times[repeats - 1];
        /* accuracy at the time-history points (untimed) */
        if (out->row[BHB_TH].available) {
            double dev = 0.0;

            for (i = 0; i < nt; i++) {
                double q[8] = {0}, pk[2] = {0};
                int j;

                if (!isfinite(thpk[2 * i]))
                    continue;
                ssi_hb_init(&s, dm, p, H, odd, buf, len);
                ssi_hb_from_kb(&s, kb + 4 * tidx[i], X);
                ssi_hb_predict(&s, omega[tidx[i]], X);
                if (ssi_hb_solve(&s, omega[tidx[i]], X, BHB_FTOL, BHB_MAX_ITER) != SSI_SUCCESS)
                    continue;
                hb_observe(&s, omega[tidx[i]], X, q, pk);
                for (j = 0; j < 4; j++)
                    dev = fmax(dev, hypot(q[2 * j] - thq[8 * i + 2 * j],
                                          q[2 * j + 1] - thq[8 * i + 2 * j + 1]) /
                                        hypot(thq[8 * i + 2 * j], thq[8 * i + 2 * j + 1]));
                for (j = 0; j < 2; j++)
                    dev = fmax(dev, fabs(pk[j] - thpk[2 * i + j]) / thpk[2 * i + j]);
            }
            row->max_dev_th = dev;
        }
    }
    /* the analytic Jacobian against forward differences of the residual, at
     * H = 15 on the middle HB point */
    if (nh > 0 && 15 <= SSI_HB_H_MAX) {
        static ssi_real R[BHB_NX], R2[BHB_NX], J[BHB_NX * BHB_NX], Y[BHB_NX];
        const long k = hidx[nh / 2];
        const int reps = 200;
        double t0, h;
        int n, rr, col;

        ssi_hb_init(&s, dm, p, 15, 0, buf, len);
        ssi_hb_from_kb(&s, kb + 4 * k, X);
        ssi_hb_predict(&s, omega[k], X);
        ssi_hb_solve(&s, omega[k], X, BHB_FTOL, BHB_MAX_ITER);
        n = dm->ns * s.nc;
        out->jac_H = 15;
        t0 = clock();
        for (rr = 0; rr < reps; rr++)
            ssi_hb_residual(&s, omega[k], X, R, J, 0);
        out->jac_us_analytic = (clock() - t0) * 1e6 / reps;
        t0 = clock();
        for (rr = 0; rr < reps; rr++) {
            ssi_hb_residual(&s, omega[k], X, R, 0, 0);
            memcpy(Y, X, sizeof(ssi_real) * (size_t)n);
            for (col = 0; col < n; col++) {
                h = 1e-7 * fmax(1.0, fabs(X[col]));
                Y[col] = X[col] + h;
                ssi_hb_residual(&s, omega[k], Y, R2, 0, 0);
                for (i = 0; i < s.n; i++)
                    J[i * s.n + col] = (R2[i] - R[i]) / h;
                Y[col] = X[col];
            }
        }
        out->jac_us_fd = (clock() - t0) * 1e6 / reps;
    }
done:
    free(buf);
    free(hidx);
    free(tidx);
    free(times);
    free(thq);
    free(thpk);
}

static void cell(FILE *fp, double x, int width, const char *fmt)
{
    if (isfinite(x))
        fprintf(fp, fmt, width, x);
    else
        fprintf(fp, "%*s", width, "-");
}

void ssi_bench_hb_table(FILE *fp, const ssi_bench_hb *r)
{
    const ssi_bench_hb_row *th = &r->row[BHB_TH];
    int c;

    fputs("\nharmonic balance (issue 11), each from the KB solution at its points:\n", fp);
    if (r->why) {
        fprintf(fp, "  not run: %s\n", r->why);
        return;
    }
    fprintf(fp, "%-17s %8s %10s %10s %10s %9s %10s %12s\n", "contender", "points", "us/point",
            "min", "max", "iters", "vs TH", "TH/this");
    for (c = 0; c < BHB_COUNT; c++) {
        const ssi_bench_hb_row *w = &r->row[c];

        if (!w->available) {
            fprintf(fp, "%-17s %8s  not run\n", ssi_bench_hb_names[c], "-");
            continue;
        }
        fprintf(fp, "%-17s %8ld", ssi_bench_hb_names[c], w->points);
        cell(fp, w->us_per_point, 11, "%*.1f");
        cell(fp, w->us_min, 11, "%*.1f");
        cell(fp, w->us_max, 11, "%*.1f");
        cell(fp, w->iters_per_point, 10, "%*.2f");
        cell(fp, w->max_dev_th, 11, "%*.2e");
        cell(fp, c != BHB_TH && th->available ? th->us_per_point / w->us_per_point : NAN, 13,
             "%*.0f");
        fprintf(fp, "  %s\n", ssi_bench_hb_help[c]);
    }
    if (isfinite(r->jac_us_analytic))
        fprintf(fp, "HB Jacobian at H = %d: analytic %.1f us, forward differences %.1f us "
                    "(%.1fx)\n", r->jac_H, r->jac_us_analytic, r->jac_us_fd,
                r->jac_us_fd / r->jac_us_analytic);
    fputs("(iters: Newton iterations; cycles integrated for time-history.  vs TH: max\n"
          " relative deviation of first harmonics and true peaks from the time history.)\n", fp);
}

static void jnum(FILE *fp, double x)
{
    if (isfinite(x))
        fprintf(fp, "%.6g", x);
    else
        fputs("null", fp);
}

void ssi_bench_hb_json(FILE *fp, const ssi_bench_hb *r)
{
    int c;

    fputs(",\n \"harmonic_balance\": {\"contenders\": [", fp);
    for (c = 0; c < BHB_COUNT; c++) {
        const ssi_bench_hb_row *w = &r->row[c];
        const int on = w->available && !r->why;

        fprintf(fp, "%s{\"name\": \"%s\", \"points\": ", c ? ",\n   " : "",
                ssi_bench_hb_names[c]);
        jnum(fp, on ? (double)w->points : NAN);
        fputs(", \"us_per_point\": ", fp);
        jnum(fp, on ? w->us_per_point : NAN);
        fputs(", \"us_per_point_min\": ", fp);
        jnum(fp, on ? w->us_min : NAN);
        fputs(", \"us_per_point_max\": ", fp);
        jnum(fp, on ? w->us_max : NAN);
        fputs(", \"iterations_per_point\": ", fp);
        jnum(fp, on ? w->iters_per_point : NAN);
        fputs(", \"max_deviation_from_time_history\": ", fp);
        jnum(fp, on ? w->max_dev_th : NAN);
        fputs("}", fp);
    }
    fputs("],\n  \"jacobian\": {\"H\": ", fp);
    jnum(fp, isfinite(r->jac_us_analytic) ? (double)r->jac_H : NAN);
    fputs(", \"analytic_us\": ", fp);
    jnum(fp, r->jac_us_analytic);
    fputs(", \"forward_differences_us\": ", fp);
    jnum(fp, r->jac_us_fd);
    fputs("}}", fp);
}
