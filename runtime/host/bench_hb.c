/*
 * ssi-bench: the harmonic-balance and time-history contenders
 * (bench_hb.h), on any declared model.  Every contender starts from the
 * same KB solution of the sweep at each of its points, so the time is that
 * of the method alone.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "bench_hb.h"
#include "hb_point.h"
#include "ssi_hb.h"

#define BHB_FTOL 1e-10
#define BHB_MAX_ITER 60
#define BHB_NX (SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX))
/* Rounds that time the time history (~0.3 s each at the default 8 points). */
#define BHB_TH_ROUNDS 11

const char *const ssi_bench_hb_names[BHB_COUNT] = {
    "ssi-hb-7",      "ssi-hb-15", "ssi-hb-31",   "ssi-hb-15-odd",
    "ssi-hb-31-odd", "ssi-hb-47", "ssi-hb-15-tail", "ssi-hb-31-tail", "ssi-hb-15-auto", "time-history"};
const char *const ssi_bench_hb_help[BHB_COUNT] = {
    "harmonic balance, harmonics 0..7, from KB",
    "harmonic balance, harmonics 0..15, from KB",
    "harmonic balance, harmonics 0..31, from KB",
    "odd harmonics 1..15 only (--odd)",
    "odd harmonics 1..31 only (--odd)",
    "harmonic balance, harmonics 0..47 (2e-4 in every documented case)",
    "harmonics 0..15 and the slaved tail to 31 (ssi_hb_tail_solve)",
    "harmonics 0..31 and the slaved tail to 63 (ssi_hb_tail_solve)",
    "harmonics 0..15, the tail to 31 where truncated (--auto-tail)",
    "ssi's integrator to steady state (ssi verify)"};

static const int bhb_order[BHB_NHB] = {7, 15, 31, 15, 31, 47, 15, 31, 15};
static const int bhb_odd[BHB_NHB] = {0, 0, 0, 1, 1, 0, 0, 0, 0};
/* which points take the slaved tail, to order SSI_HB_TAIL_K(H) */
static const int bhb_tail[BHB_NHB] = {SSI_HB_TAIL_NONE, SSI_HB_TAIL_NONE, SSI_HB_TAIL_NONE,
                                      SSI_HB_TAIL_NONE, SSI_HB_TAIL_NONE, SSI_HB_TAIL_NONE,
                                      SSI_HB_TAIL_ALL,  SSI_HB_TAIL_ALL,  SSI_HB_TAIL_AUTO};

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

/* The median and spread of a contender's times per point (sorts times). */
static void spread(ssi_bench_hb_row *row, double *times, int repeats)
{
    qsort(times, (size_t)repeats, sizeof *times, cmp_double);
    row->us_per_point = times[repeats / 2];
    row->us_min = times[0];
    row->us_max = times[repeats - 1];
}

/* HB at order H (odd: odd only) from the KB solution z at omega into X,
 * as ssi solve --harmonics starts it (ssi_hb_solve_kb); where tail (an
 * SSI_HB_TAIL_* mode) asks for it, as ssi solve --tail or --auto-tail
 * (ssi_hb_point_tail_if), its slaved tail to order SSI_HB_TAIL_K(H)
 * (ssi_hb_tail_solve, on tbuf), s then bound to that order (unless it
 * fails). */
static int hb_point(ssi_hb *s, const ssi_bench_hb_model *bm, ssi_real *buf, ssi_real *tbuf,
                    long len, int H, int odd, int tail, double omega, const double *z,
                    ssi_real *X)
{
    ssi_real zk[SSI_NZ_MAX];
    ssi_real Y[BHB_NX];
    ssi_hb t;
    int k, st;

    for (k = 0; k < bm->kb->nz; k++)
        zk[k] = (ssi_real)z[k];
    ssi_hb_init(s, bm->dm, bm->dp, H, odd, buf, len);
    st = ssi_hb_solve_kb(s, (ssi_real)omega, zk, X, BHB_FTOL, BHB_MAX_ITER);
    if (st != SSI_SUCCESS || !ssi_hb_tail_wanted(tail, s, X))
        return st;
    /* as ssi solve --tail: where neither the rounds nor the order-K Newton
     * solve settle, the order-H solution stands */
    if (ssi_hb_init(&t, bm->dm, bm->dp, SSI_HB_TAIL_K(H), odd, tbuf, len) != SSI_SUCCESS ||
        ssi_hb_tail_solve(s, &t, (ssi_real)omega, X, Y, BHB_FTOL, BHB_MAX_ITER) != SSI_SUCCESS)
        return SSI_SUCCESS;
    t.iters = s->iters;
    *s = t;
    memcpy(X, Y, sizeof(ssi_real) * (size_t)(bm->dm->ns * t.nc));
    return SSI_SUCCESS;
}

void ssi_bench_hb_run(const ssi_bench_hb_model *bm, const double *omega, const double *kb,
                      const unsigned char *kb_ok, long npts, long hb_points,
                      long th_points, int repeats, const int *wanted,
                      double (*clock)(void), ssi_bench_hb *out)
{
    const ssi_dmodel *dm = bm->dm;
    double *times = NULL, *thq = NULL, *thpk = NULL, ratio[BHB_TH_ROUNDS];
    ssi_real *buf = NULL, *tbuf = NULL, X[BHB_NX];
    long *hidx = NULL, *tidx = NULL, nh, nt, i, len;
    int c, r, nq, ne, nz, rep_th = 0;
    ssi_hb s;
    ssi_th_opts o;

    memset(out, 0, sizeof *out);
    for (c = 0; c < BHB_COUNT; c++)
        out->row[c].max_dev_th = out->row[c].th_ratio = out->row[c].th_ratio_min =
            out->row[c].th_ratio_max = NAN;
    out->jac_us_analytic = out->jac_us_fd = NAN;
    if (dm == NULL) {
        out->why = bm->why;
        return;
    }
    if (dm->ns > SSI_HB_NS_MAX || dm->base.ne > SSI_HB_NE_MAX || bm->kb->nz != 2 * dm->ns) {
        out->why = "the model has more DOFs or elements than harmonic balance is built for";
        return;
    }
    nz = bm->kb->nz;
    ne = dm->base.ne;
    nq = 2 * (dm->ns + ne);
    len = ssi_hb_buf_len(dm, SSI_HB_H_MAX);
    buf = malloc(sizeof *buf * (size_t)len);
    tbuf = malloc(sizeof *tbuf * (size_t)len);
    hidx = malloc(sizeof *hidx * (size_t)(hb_points + 1));
    tidx = malloc(sizeof *tidx * (size_t)(th_points + 1));
    times = malloc(sizeof *times * (size_t)BHB_COUNT * (size_t)(repeats + 1));
    thq = malloc(sizeof *thq * (size_t)nq * (size_t)(th_points + 1));
    /* per point: each element's true peak, then its half range */
    thpk = malloc(sizeof *thpk * (size_t)(ne > 0 ? 2 * ne : 1) * (size_t)(th_points + 1));
    if (!buf || !tbuf || !hidx || !tidx || !times || !thq || !thpk) {
        out->why = "out of memory";
        goto done;
    }
    nh = pick(kb_ok, npts, hb_points, hidx);
    nt = pick(kb_ok, npts, th_points, tidx);
    ssi_th_opts_default(&o);
    if (wanted[BHB_TH] && bm->th != NULL)
        rep_th = repeats < BHB_TH_ROUNDS ? repeats : BHB_TH_ROUNDS;

    /* Round-robin: round r times one repeat of the time history (the first
     * BHB_TH_ROUNDS rounds) and then one of every HB contender, so that a
     * slow phase of the machine hits both sides of a ratio alike; each
     * contender's ratio to the time history is the median over the rounds
     * of the ratio within the round.  The time history's values at its
     * points (the accuracy reference) come from its first round. */
    for (r = 0; r < repeats; r++) {
        if (r < rep_th) {
            ssi_bench_hb_row *row = &out->row[BHB_TH];
            double t0 = clock();
            long conv = 0;

            row->available = 1;
            row->points = nt;
            for (i = 0; i < nt; i++) {
                ssi_real zk[SSI_NZ_MAX];
                ssi_th_result tr;
                int j;

                for (j = 0; j < nz; j++)
                    zk[j] = (ssi_real)kb[nz * tidx[i] + j];
                ssi_th_verify_point_sys(bm->th, bm->kb, bm->kp, omega[tidx[i]], zk,
                                        SSI_TH_START_KB, &o, &tr);
                if (tr.status != SSI_TH_OK) {
                    thq[nq * i] = NAN;
                    continue;
                }
                conv++;
                row->iters_per_point += (double)tr.cycles;
                if (r > 0)
                    continue;
                for (j = 0; j < nq / 2; j++) {
                    thq[nq * i + 2 * j] = tr.qr[j];
                    thq[nq * i + 2 * j + 1] = tr.qi[j];
                }
                for (j = 0; j < ne; j++) {
                    thpk[2 * ne * i + j] = tr.peak[j];
                    thpk[2 * ne * i + ne + j] = tr.half[j];
                }
            }
            times[BHB_TH * repeats + r] = (clock() - t0) * 1e6 / (double)(nt > 0 ? nt : 1);
            row->converged = conv;
        }
        for (c = 0; c < BHB_NHB; c++) {
            ssi_bench_hb_row *row = &out->row[c];
            const int H = bhb_order[c], odd = bhb_odd[c];
            double t0;
            long conv = 0, iters = 0;

            if (!wanted[c] || H > SSI_HB_H_MAX)
                continue;
            row->available = 1;
            row->points = nh;
            t0 = clock();
            for (i = 0; i < nh; i++) {
                if (hb_point(&s, bm, buf, tbuf, len, H, odd, bhb_tail[c], omega[hidx[i]],
                             kb + nz * hidx[i], X) == SSI_SUCCESS)
                    conv++;
                iters += s.iters;
            }
            times[c * repeats + r] = (clock() - t0) * 1e6 / (double)(nh > 0 ? nh : 1);
            row->converged = conv;
            row->iters_per_point = (double)iters / (double)(nh > 0 ? nh : 1);
        }
    }
    if (rep_th > 0) {
        ssi_bench_hb_row *row = &out->row[BHB_TH];

        row->iters_per_point /= (double)(rep_th * (nt > 0 ? nt : 1));
        for (c = 0; c < BHB_NHB; c++) {
            if (!out->row[c].available)
                continue;
            for (r = 0; r < rep_th; r++)
                ratio[r] = times[BHB_TH * repeats + r] / times[c * repeats + r];
            qsort(ratio, (size_t)rep_th, sizeof *ratio, cmp_double);
            out->row[c].th_ratio = ratio[rep_th / 2];
            out->row[c].th_ratio_min = ratio[0];
            out->row[c].th_ratio_max = ratio[rep_th - 1];
        }
        spread(row, times + BHB_TH * repeats, rep_th);
    }
    for (c = 0; c < BHB_NHB; c++) {
        ssi_bench_hb_row *row = &out->row[c];
        const int H = bhb_order[c], odd = bhb_odd[c];

        if (!row->available)
            continue;
        spread(row, times + c * repeats, repeats);
        /* accuracy at the time-history points (untimed) */
        if (out->row[BHB_TH].available) {
            double dev = 0.0, q[2 * (SSI_HB_NS_MAX + SSI_HB_NE_MAX)], pk[SSI_HB_NE_MAX];
            int j, hist[SSI_HB_NE_MAX];

            for (i = 0; i < nt; i++) {
                const double *tq = thq + nq * i, *tp = thpk + 2 * ne * i;

                if (!isfinite(tq[0]) ||
                    hb_point(&s, bm, buf, tbuf, len, H, odd, bhb_tail[c], omega[tidx[i]],
                             kb + nz * tidx[i], X) != SSI_SUCCESS ||
                    ssi_hb_observe(&s, omega[tidx[i]], X, q, pk, hist) != SSI_SUCCESS)
                    continue;
                for (j = 0; j < nq / 2; j++)
                    dev = fmax(dev, hypot(q[2 * j] - tq[2 * j], q[2 * j + 1] - tq[2 * j + 1]) /
                                        hypot(tq[2 * j], tq[2 * j + 1]));
                /* a history-dependent peak is not compared: its half range is */
                for (j = 0; j < ne; j++) {
                    const double ref = tp[hist[j] ? ne + j : j];

                    dev = fmax(dev, fabs(pk[j] - ref) / ref);
                }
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

        hb_point(&s, bm, buf, tbuf, len, 15, 0, SSI_HB_TAIL_NONE, omega[k], kb + nz * k, X);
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
    free(tbuf);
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
    fprintf(fp, "%-17s %8s %10s %10s %10s %9s %10s %12s %12s\n", "contender", "points",
            "us/point", "min", "max", "iters", "vs TH", "TH/this", "min..max");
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
        cell(fp, c != BHB_TH && th->available ? w->th_ratio : NAN, 13, "%*.0f");
        if (c != BHB_TH && th->available && isfinite(w->th_ratio))
            fprintf(fp, " %5.0f..%-5.0f", w->th_ratio_min, w->th_ratio_max);
        else
            fprintf(fp, " %12s", "-");
        fprintf(fp, "  %s\n", ssi_bench_hb_help[c]);
    }
    if (isfinite(r->jac_us_analytic))
        fprintf(fp, "HB Jacobian at H = %d: analytic %.1f us, forward differences %.1f us "
                    "(%.1fx)\n", r->jac_H, r->jac_us_analytic, r->jac_us_fd,
                r->jac_us_fd / r->jac_us_analytic);
    fputs("(iters: Newton iterations; cycles integrated for time-history.  vs TH: max\n"
          " relative deviation of first harmonics and true peaks from the time history.\n"
          " TH/this: median over the rounds of the time history's time over this one's in\n"
          " the same round; the repeats go round-robin, the time history in the first\n"
          " rounds.)\n", fp);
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
        {
            /* the row's numbers by name, null where the contender did not run */
            const struct { const char *key; double v; } f[] = {
                {"us_per_point", w->us_per_point},
                {"us_per_point_min", w->us_min},
                {"us_per_point_max", w->us_max},
                {"iterations_per_point", w->iters_per_point},
                {"max_deviation_from_time_history", w->max_dev_th},
                {"time_history_ratio", w->th_ratio},
                {"time_history_ratio_min", w->th_ratio_min},
                {"time_history_ratio_max", w->th_ratio_max}};
            size_t i;

            for (i = 0; i < sizeof f / sizeof f[0]; i++) {
                fprintf(fp, ", \"%s\": ", f[i].key);
                jnum(fp, on ? f[i].v : NAN);
            }
        }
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
