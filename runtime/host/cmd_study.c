/*
 * ssi host: `ssi study` (commands.h): peak ductilities or spectra for every
 * combination of several --vary grids, on all cores, streamed in case order
 * (byte-identical for any thread count), optionally one --shard k/N slice.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "declared_cli.h"
#include "dm_study.h"
#include "hb_commands.h"
#include "options.h"
#include "output.h"
#include "spectrum.h"
#include "study.h"
#include "study_emit.h"
#include "study_opts.h"

/* --help, and the options of study_opts.h from OPT_BASE up. */
enum { OPT_BASE = SSI_OPT_USER, OPT_HELP = 'h' };

static void usage(FILE *fp)
{
    fputs("Usage: ssi study --vary NAME=a:b:n|NAME=v1,v2,... [--vary ...]\n"
          "                 [--what peak|spectrum] [--grid a:b:n]\n"
          "                 [--omega-min a] [--omega-max b] [--shard k/N]\n"
          "                 [--output FILE] [--allow-partial] [--harmonics H [--odd]]\n"
          "                 [model options]\n"
          "Parameter study: every combination of the --vary values (the last\n"
          "--vary varies fastest), computed on all cores (OMP_NUM_THREADS or\n"
          "--threads), written in case order, so the output does not depend\n"
          "on the thread count.  CSV columns: case,<varied names>, then for\n"
          "peak: mu1,omega_mu1,mu2,omega_mu2,status; for spectrum: the\n"
          "columns of `ssi spectrum` (one row per point and branch).\n\n"
          "Options:\n"
          "  --vary NAME=a:b:n           vary model option NAME over n >= 2\n"
          "                              values in [a, b] (up to 8 --vary)\n"
          "  --vary NAME=v1,v2,...       ... or over the listed values\n"
          "  --what peak|spectrum        peak ductilities (default) or spectra\n"
          "  --grid a:b:n                spectrum at n evenly spaced Omega in\n"
          "                              [a, b] (default: continuation points)\n"
          "  --omega-min a, --omega-max b  Omega range; default 0.05 and 3\n"
          "  --shard k/N                 only cases c with c mod N = k-1\n"
          "                              (1 <= k <= N); merge shards with\n"
          "                              sort -s -t, -k1,1n (docs/performance.md)\n"
          "  --threads N                 threads, 1..1024 (default: all cores)\n"
          "  --window W                  cases computed ahead of the output,\n"
          "                              1..1000000 (default 16 per thread)\n"
          "  --output FILE               CSV to FILE (default stdout '-')\n"
          "  --allow-partial             exit 0 even if some cases failed\n"
          "  --harmonics H               harmonic balance with harmonics 0..H of the\n"
          "                              declared model of the variant (docs/\n"
          "                              harmonic-balance.md): peak gives the true\n"
          "                              peaks (+ top_harmonic, top_peak, hb_failed), spectrum\n"
          "                              the columns of `ssi spectrum --harmonics`;\n"
          "                              integer in [1, " SSI_HB_H_MAX_S "], default 1 (KB)\n"
          "  --odd                       with --harmonics: odd harmonics only\n"
          "  --tail                      with --harmonics H: the slaved tail, as `ssi\n"
          "                              peak/spectrum --tail` (docs/hb-tail.md)\n"
          "  --auto-tail                 with --harmonics H: the tail only where the\n"
          "                              order-H state is truncated\n"
          "  --model NAME                a declared model instead, any of its inputs\n"
          "                              varied (ssi study --model NAME --help)\n"
          "  -h, --help                  print this help and exit\n"
          "A progress bar goes to stderr when it is a terminal.\n"
          "Exit status: 0 ok, 1 output error, 2 bad input, 3 a case did not\n"
          "converge (its status column says why).\n", fp);
    ssi_opt_model_usage(fp);
}

typedef struct study_args {
    ssi_cli_model mo;        /* base model, not finished                  */
    ssi_study st;
    ssi_study_opts o;
} study_args;

/* Returns -1 to go on, else the exit status. */
static int parse_args(int argc, char **argv, study_args *a)
{
    struct option extra[SSI_STUDY_NOPT + 2];
    struct option longopts[SSI_OPT_MODEL_COUNT + SSI_STUDY_NOPT + 2];
    /* --vary texts are checked against the model options only after the
     * loop (a --chi may follow a --vary chi=...). */
    const char *vary_arg[SSI_STUDY_MAX_VARY + 1];
    ssi_vary *vary;
    int nvary = 0, c, i, rc;
    ssi_cli_model check;

    memset(a, 0, sizeof *a);
    ssi_study_opts_init(&a->o);
    ssi_study_longopts(extra, OPT_BASE);
    extra[SSI_STUDY_NOPT] = (struct option){"help", no_argument, NULL, OPT_HELP};
    extra[SSI_STUDY_NOPT + 1] = (struct option){NULL, 0, NULL, 0};
    ssi_study_init(&a->st);
    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         extra) < 0) {
        ssi_opt_error("study: internal error: option table too small");
        return SSI_EXIT_FAILURE;
    }
    vary = malloc((SSI_STUDY_MAX_VARY + 1) * sizeof *vary);
    if (vary == NULL) {
        ssi_opt_error("study: out of memory");
        return SSI_EXIT_FAILURE;
    }
    ssi_opt_model_init(&a->mo);
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (c) {
        case OPT_HELP:
            free(vary);
            usage(stdout);
            return ssi_stdout_finish("ssi", SSI_EXIT_OK);
        case OPT_BASE + SSI_STUDY_OPT_VARY:
            if (nvary >= SSI_STUDY_MAX_VARY) {
                ssi_opt_error("--vary: invalid value '%s': at most %d --vary "
                              "options", optarg, SSI_STUDY_MAX_VARY);
                free(vary);
                return SSI_EXIT_USAGE;
            }
            if (ssi_parse_vary("vary", optarg, &vary[nvary]) != 0) {
                free(vary);
                return SSI_EXIT_USAGE;
            }
            vary_arg[nvary++] = optarg;
            break;
        case '?':
        case ':':
            free(vary);
            return ssi_opt_bad_getopt("study", c, argv, longopts);
        default:
            if (c > OPT_BASE && c < OPT_BASE + SSI_STUDY_NOPT) {
                rc = ssi_study_opt(c - OPT_BASE, optarg, &a->o);
                if (rc != 0) {
                    free(vary);
                    return rc;
                }
                break;
            }
            switch (ssi_opt_model(c, optarg, &a->mo)) {
            case 1:
                break;
            case 0:
                ssi_opt_error("study: internal error: unhandled option code "
                              "%d", c);
                free(vary);
                return SSI_EXIT_FAILURE;
            default:
                free(vary);
                return SSI_EXIT_USAGE;
            }
            break;
        }
    }
    if (optind < argc) {
        ssi_opt_error("study: unexpected argument '%s'", argv[optind]);
        free(vary);
        return SSI_EXIT_USAGE;
    }
    for (i = 0; i < nvary; i++)
        if (ssi_study_add(&a->st, &vary[i], vary_arg[i], &a->mo) != 0) {
            free(vary);
            return SSI_EXIT_USAGE;
        }
    free(vary);
    if (ssi_study_opts_check(&a->o) != 0)
        return SSI_EXIT_USAGE;
    /* The fixed options on their own (a bad --nu is reported as such)... */
    check = a->mo;
    if (ssi_opt_model_finish(&check) != 0)
        return SSI_EXIT_USAGE;
    if (check.model->nz != 4) {
        ssi_opt_error("--variant: invalid value '%s': not a building model "
                      "(nz=%d)", check.model->name, check.model->nz);
        return SSI_EXIT_USAGE;
    }
    return -1;
}

/* ---- the work of one case ------------------------------------------------ */

typedef struct study_ctx {
    const study_args *a;
    ssi_spec_opts so;
    int csv_flags;
    /* harmonic balance: the truncated rows (peak: a case whose either
     * maximum is; spectrum: a point) out of all rows */
    ssi_study_tally *trunc;
} study_ctx;

/* "c,v1,...,vk," : the key columns of every row of case c. */
static void put_key(FILE *fp, const ssi_study *st, long c)
{
    double v[SSI_STUDY_MAX_VARY];
    int i;

    ssi_study_values(st, c, v);
    fprintf(fp, "%ld,", c);
    for (i = 0; i < st->nvary; i++) {
        ssi_csv_num(fp, v[i]);
        fputc(',', fp);
    }
}

struct spec_row_ctx {
    FILE *fp;
    const ssi_study *st;
    long c;
    int flags;
};

static int spec_row_cb(const ssi_spec_row *r, void *user)
{
    struct spec_row_ctx *x = (struct spec_row_ctx *)user;

    put_key(x->fp, x->st, x->c);
    ssi_spec_write_row(x->fp, r, x->flags);
    return ferror(x->fp) ? 1 : 0;
}

/* Harmonic balance of a case (--harmonics H > 1): the HB rows of each KB
 * spectrum row behind the case's key columns. */
struct hb_row_ctx {
    ssi_hb_spec hs;
    const ssi_study *st;
    long c;
};

static int hb_row_cb(const ssi_spec_row *r, void *user)
{
    struct hb_row_ctx *x = (struct hb_row_ctx *)user;

    put_key(x->hs.fp, x->st, x->c);
    return ssi_hb_spec_row(&x->hs, r);
}

/* "case,<vary>," is written by the caller; the HB spectrum columns. */
static void hb_header(const study_args *a, FILE *fp, int flags)
{
    const ssi_dmodel *dm;
    ssi_real dp[SSI_DM_NP_MAX];
    ssi_cli_model mk = a->mo;
    ssi_hb_spec hs;

    /* validated in ssi_cmd_study: the variant has its declared model */
    if (ssi_opt_model_finish(&mk) != 0 || ssi_hb_variant_model("study", &mk, &dm, dp) != 0 ||
        ssi_hb_spec_open(&hs, fp, dm, dp, (int)a->o.harmonics, a->o.odd, flags) != 0)
        return;
    hs.w.tail = a->o.tail;
    ssi_hb_spec_header(&hs);
    ssi_hb_spec_close(&hs);
}

/* The HB true peaks of a case, as `ssi peak --harmonics`. */
static int hb_peak_case(const study_args *a, const ssi_cli_model *mk, const ssi_spec_opts *so,
                        FILE *fp, int *truncated)
{
    const ssi_dmodel *dm;
    ssi_real dp[SSI_DM_NP_MAX];
    ssi_peak_hb ph;
    int rc, e, ok;

    rc = ssi_hb_variant_model("study", mk, &dm, dp) != 0
             ? SSI_EBADMODEL
             : ssi_peak_hb_ductility(mk->model, mk->p, dm, dp, so, (int)a->o.harmonics, a->o.odd,
                                     a->o.tail, &ph);
    ok = rc == SSI_SUCCESS;
    for (e = 0; ok && e < 2; e++)
        ok = isfinite(ph.mu[e]) && isfinite(ph.omega[e]);
    if (rc == SSI_SUCCESS && !ok)
        rc = SSI_ENONFINITE;
    if (ok) {
        ssi_csv_num(fp, ph.mu[0]);
        fputc(',', fp);
        ssi_csv_num(fp, ph.omega[0]);
        fputc(',', fp);
        ssi_csv_num(fp, ph.mu[1]);
        fputc(',', fp);
        ssi_csv_num(fp, ph.omega[1]);
        fputc(',', fp);
        ssi_csv_num(fp, fmax(ph.top[0], ph.top[1]));
        fputc(',', fp);
        ssi_csv_num(fp, fmax(ph.top_peak[0], ph.top_peak[1]));
        fprintf(fp, ",%d", ph.hb_failures);
        if (a->o.tail)
            fprintf(fp, ",%d", ph.tail_unsettled);
        *truncated = ssi_hb_truncated(fmax(ph.top[0], ph.top[1]),
                                      fmax(ph.top_peak[0], ph.top_peak[1]));
    } else {
        fputs(a->o.tail ? ",,,,,,," : ",,,,,,", fp);
    }
    fprintf(fp, ",%s\n", ssi_status_name(rc));
    return rc;
}

/* Case status: SSI_SUCCESS, or why it failed (its rows say so too). */
static int work_case(long j, char **buf, size_t *len, void *user)
{
    const study_ctx *x = (const study_ctx *)user;
    const study_args *a = x->a;
    const long c = ssi_study_opts_case(&a->o, j);
    ssi_cli_model mk;
    ssi_study_text text;
    FILE *fp;
    int rc;

    *buf = NULL;
    *len = 0;
    fp = open_memstream(buf, len);
    if (fp == NULL)
        return SSI_ENONFINITE;
    /* Validated up front, so this cannot fail (or print) here. */
    if (ssi_study_case_model(&a->st, c, &a->mo, &mk, &text) != 0) {
        fclose(fp);
        return SSI_EBADPARAM;
    }
    if (a->o.what == SSI_STUDY_PEAK && a->o.harmonics > 1) {
        int truncated = 0;

        put_key(fp, &a->st, c);
        rc = hb_peak_case(a, &mk, &x->so, fp, &truncated);
        ssi_study_tally_add(x->trunc, truncated, 1);
    } else if (a->o.what == SSI_STUDY_SPECTRUM && a->o.harmonics > 1) {
        struct hb_row_ctx hx;
        const ssi_dmodel *dm;
        ssi_real dp[SSI_DM_NP_MAX];
        ssi_spec_summary sum;

        memset(&sum, 0, sizeof sum);
        hx.st = &a->st;
        hx.c = c;
        if (ssi_hb_variant_model("study", &mk, &dm, dp) != 0 ||
            ssi_hb_spec_open(&hx.hs, fp, dm, dp, (int)a->o.harmonics, a->o.odd, x->csv_flags) != 0) {
            fclose(fp);
            return SSI_EBADMODEL;
        }
        hx.hs.w.tail = a->o.tail;
        if (a->o.have_grid)
            rc = ssi_spectrum_grid(mk.model, mk.p, &x->so, NULL, &a->o.grid, hb_row_cb, &hx, &sum);
        else
            rc = ssi_spectrum_cont(mk.model, mk.p, &x->so, NULL, hb_row_cb, &hx, &sum);
        if (rc == SSI_SUCCESS && sum.failures > 0)
            rc = sum.status != SSI_SUCCESS ? sum.status : SSI_ENONFINITE;
        if (rc == SSI_SUCCESS && hx.hs.failures > 0)
            rc = hx.hs.first_status;
        ssi_study_tally_add(x->trunc, hx.hs.truncated, sum.points);
        ssi_hb_spec_close(&hx.hs);
    } else if (a->o.what == SSI_STUDY_PEAK) {
        ssi_peak pk;
        int ok;

        rc = ssi_peak_ductility(mk.model, mk.p, &x->so, &pk);
        ok = rc == SSI_SUCCESS && isfinite(pk.mu[0]) && isfinite(pk.mu[1]) &&
             isfinite(pk.omega[0]) && isfinite(pk.omega[1]);
        if (rc == SSI_SUCCESS && !ok)
            rc = SSI_ENONFINITE;
        put_key(fp, &a->st, c);
        if (ok) {
            ssi_csv_num(fp, pk.mu[0]);
            fputc(',', fp);
            ssi_csv_num(fp, pk.omega[0]);
            fputc(',', fp);
            ssi_csv_num(fp, pk.mu[1]);
            fputc(',', fp);
            ssi_csv_num(fp, pk.omega[1]);
        } else {
            fputs(",,,", fp);
        }
        fprintf(fp, ",%s\n", ssi_status_name(rc));
    } else {
        struct spec_row_ctx rx;
        ssi_spec_summary sum;

        rx.fp = fp;
        rx.st = &a->st;
        rx.c = c;
        rx.flags = x->csv_flags;
        if (a->o.have_grid)
            rc = ssi_spectrum_grid(mk.model, mk.p, &x->so, NULL, &a->o.grid,
                                   spec_row_cb, &rx, &sum);
        else
            rc = ssi_spectrum_cont(mk.model, mk.p, &x->so, NULL, spec_row_cb,
                                   &rx, &sum);
        if (rc == SSI_SUCCESS && sum.failures > 0)
            rc = sum.status != SSI_SUCCESS ? sum.status : SSI_ENONFINITE;
    }
    if (ferror(fp))
        rc = SSI_ENONFINITE;
    fclose(fp);
    return rc;
}

int ssi_cmd_study(int argc, char **argv)
{
    study_args a;
    study_ctx x;
    ssi_study_emit em;
    ssi_out out;
    long c, count;
    ssi_study_tally trunc = {0, 0};
    int rc, i;

    {
        const char *declared = ssi_dm_cli_model_arg(argc, argv);

        if (declared == NULL)
            declared = ssi_dm_cli_variant_alias(argc, argv);
        if (declared != NULL)
            return ssi_stdout_finish("ssi", ssi_dm_cmd_study(declared, argc, argv));
    }
    rc = parse_args(argc, argv, &a);
    if (rc >= 0)
        return rc;
    /* Every combination is checked before anything is written (also the
     * ones of other shards, so that all shards agree on bad input): a
     * combination outside the model's range is bad input, not a failure. */
    for (c = 0; c < a.st.ncases; c++) {
        ssi_cli_model mk;
        ssi_study_text text;
        const ssi_dmodel *dm;
        ssi_real dp[SSI_DM_NP_MAX];

        if (ssi_study_case_model(&a.st, c, &a.mo, &mk, &text) != 0)
            return SSI_EXIT_USAGE;
        if (a.o.harmonics > 1 && ssi_hb_variant_model("study", &mk, &dm, dp) != 0)
            return SSI_EXIT_USAGE;
    }
    count = ssi_study_opts_count(&a.o, a.st.ncases);

    memset(&x, 0, sizeof x);
    x.a = &a;
    ssi_spec_opts_default(&x.so);
    x.so.omega_min = a.o.omega_min;
    x.so.omega_max = a.o.omega_max;
    x.csv_flags = a.o.have_grid ? SSI_CSV_BRANCH
                              : (SSI_CSV_BRANCH | SSI_CSV_KIND);

    if (ssi_out_open(&out, a.o.output) != 0)
        return SSI_EXIT_FAILURE;
    fputs("case,", out.fp);
    for (i = 0; i < a.st.nvary; i++)
        fprintf(out.fp, "%s,", a.st.vary[i].name);
    if (a.o.what == SSI_STUDY_PEAK)
        fputs(a.o.harmonics <= 1 ? "mu1,omega_mu1,mu2,omega_mu2,status\n"
              : a.o.tail ? "mu1,omega_mu1,mu2,omega_mu2,top_harmonic,top_peak,hb_failed,"
                           "tail_unsettled,status\n"
                         : "mu1,omega_mu1,mu2,omega_mu2,top_harmonic,top_peak,hb_failed,status\n",
              out.fp);
    else if (a.o.harmonics > 1)
        hb_header(&a, out.fp, x.csv_flags);
    else
        ssi_spec_write_header(out.fp, a.mo.model, x.csv_flags);

    x.trunc = &trunc;
    rc = ssi_study_stream(count, (int)a.o.window, (int)a.o.threads, work_case, &x, out.fp, &em);
    /* the rows come from the workers, so one line for the whole output */
    if (a.o.harmonics > 1 && trunc.flagged > 0)
        ssi_hb_warn_truncation("study", trunc.flagged, trunc.rows,
                               a.o.what == SSI_STUDY_PEAK ? "cases' maxima" : "points");
    return ssi_study_finish(&out, rc, &em, a.o.allow_partial);
}
