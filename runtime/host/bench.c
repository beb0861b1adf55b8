/*
 * ssi-bench: the generated Newton solver against GSL's multiroot solvers on
 * one Omega sweep (same points, same starts, same sigma once per point, same
 * max|F| tolerance), the harmonic-balance and time-history contenders, the
 * time of ssi-derive and the operation counts of the generated code.
 * This file is the command line and the run: the model is a built-in
 * variant (--variant and Table 1's options) or, with --model NAME (or
 * --variant NAME for a name that is no built-in variant), any declared
 * model with the options of its own input table (declared_cli.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "bench.h"
#include "declared_cli.h"
#include "dm_timedomain.h"
#include "output.h"
#include "sweep_predict.h"
#include "variant_model.h"

#ifndef SSI_SOURCE_DIR
#define SSI_SOURCE_DIR "."
#endif

/* ssi-bench's own options; codes in the range ssi_dm_cli_parse hands to
 * its caller, clear of the variants' model options too. */
enum {
    BO_POINTS = SSI_DM_OPT_EXTRA, BO_OMEGA_MIN, BO_OMEGA_MAX, BO_REPEATS,
    BO_JSON, BO_DERIVE, BO_GEN_HEADER, BO_NO_DERIVE,
    BO_DERIVE_REPEATS, BO_ONLY, BO_CLOCK, BO_START, BO_HB_POINTS,
    BO_TH_POINTS, BO_SOLUTIONS, BO_END, BO_HELP = 'h'
};

static const struct option bench_opts[] = {
    {"points", required_argument, NULL, BO_POINTS},
    {"omega-min", required_argument, NULL, BO_OMEGA_MIN},
    {"omega-max", required_argument, NULL, BO_OMEGA_MAX},
    {"repeats", required_argument, NULL, BO_REPEATS},
    {"json", no_argument, NULL, BO_JSON},
    {"derive", required_argument, NULL, BO_DERIVE},
    {"derive-repeats", required_argument, NULL, BO_DERIVE_REPEATS},
    {"no-derive", no_argument, NULL, BO_NO_DERIVE},
    {"gen-header", required_argument, NULL, BO_GEN_HEADER},
    {"only", required_argument, NULL, BO_ONLY},
    {"clock", required_argument, NULL, BO_CLOCK},
    {"start", required_argument, NULL, BO_START},
    {"hb-points", required_argument, NULL, BO_HB_POINTS},
    {"th-points", required_argument, NULL, BO_TH_POINTS},
    {"solutions", required_argument, NULL, BO_SOLUTIONS},
    {NULL, 0, NULL, 0}
};
#define BENCH_NOPTS (sizeof bench_opts / sizeof bench_opts[0] - 1)
typedef char bench_opts_fit[BENCH_NOPTS <= SSI_DM_EXTRA_MAX ? 1 : -1];

/* What the options ask for. */
typedef struct bench_args {
    long npts, repeats, drep, hb_points, th_points;
    double omin, omax;
    const char *omax_arg;      /* as given, for the range message          */
    int json, no_derive, order, have_header;
    int wanted[C_COUNT], wanted_hb[BHB_COUNT];
    char derive_path[PATH_MAX], header[PATH_MAX];
    char model_file[PATH_MAX]; /* with --model: the file ssi-derive derives */
    const char *solutions;     /* --solutions FILE, or NULL                */
} bench_args;

static void args_init(bench_args *a)
{
    int c;

    memset(a, 0, sizeof *a);
    a->npts = 10000;
    a->repeats = 11;
    a->drep = 3;
    a->hb_points = 100;
    a->th_points = 8;
    a->omin = 0.05;
    a->omax = 3.0;
    a->order = SSI_PREDICT_ORDER;
    for (c = 0; c < C_COUNT; ++c)
        a->wanted[c] = 1;
    for (c = 0; c < BHB_COUNT; ++c)
        a->wanted_hb[c] = 1;
    bench_default_derive_path(a->derive_path, sizeof a->derive_path);
    snprintf(a->header, sizeof a->header, "%s/generated/ssi_gen.h", SSI_SOURCE_DIR);
}

static void usage_options(FILE *fp)
{
    fputs("  --points N          sweep points, >= 2 (default 10000)\n"
          "  --omega-min W       first Omega, > 0 (default 0.05)\n"
          "  --omega-max W       last Omega, > omega-min (default 3)\n"
          "  --repeats R         timed sweeps per contender, 1..1000 "
          "(default 11)\n"
          "  --json              JSON on stdout instead of the table\n"
          "  --solutions FILE    ssi-newton's solution at every point as CSV, "
          "with\n                      ssi solve's columns\n"
          "  --derive PATH       ssi-derive to time (default: next to "
          "ssi-bench), run on\n                      the built-in variants, "
          "or with --model on the model's file\n"
          "  --derive-repeats R  runs of ssi-derive, 1..64 (default 3)\n"
          "  --no-derive         do not run ssi-derive\n"
          "  --gen-header PATH   the generated file whose banner gives the op "
          "counts\n                      (default generated/ssi_gen.h, with "
          "--model\n                      generated/ssi_dm_NAME.c)\n"
          "  --only LIST         comma list of contenders (ssi-newton always "
          "runs)\n"
          "  --hb-points N       points of the harmonic-balance contenders, "
          "1..100000\n                      (default 100, spread over the "
          "sweep)\n"
          "  --th-points N       points of the time-history contender, "
          "1..10000 (default 8)\n"
          "  --clock cpu|wall    thread CPU time (default) or elapsed time\n"
          "  --start quartic|cubic|quadratic|secant|previous  every "
          "contender's\n                      start at point i: the reference "
          "extrapolated\n                      through its last 5 (default), "
          "4, 3, 2 points,\n                      or the reference at i-1\n",
          fp);
}

static void usage(FILE *fp)
{
    fputs("Usage: ssi-bench [options] [model options]\n"
          "       ssi-bench --model NAME [options] [NAME's options]\n"
          "Times ssi's generated Newton against GSL's multiroot solvers on "
          "one Omega sweep.\n\nOptions:\n", fp);
    usage_options(fp);
    fputs("  --model NAME        any declared model (", fp);
    ssi_dm_cli_model_names(fp);
    fputs(");\n                      its options: ssi-bench --model NAME "
          "--help\n"
          "  -h, --help          this help\n", fp);
    ssi_opt_model_usage(fp);
}

static void dm_usage(const ssi_dmodel *m, FILE *fp)
{
    fprintf(fp, "Usage: ssi-bench --model %s [options] [model options]\n"
                "Times ssi's generated Newton against GSL's multiroot solvers "
                "on one Omega sweep\nof the declared model %s (%s), from %s.\n\n"
                "Options:\n", m->base.name, m->base.name, m->base.description,
            m->source);
    usage_options(fp);
}

/* --only a,b: the contenders to run (ssi-newton always runs: it is the
 * baseline of the ratios). */
static int parse_only(const char *arg, int *wanted, int *wanted_hb)
{
    char buf[256], *tok, *save = NULL;
    int c, found;

    if (strlen(arg) >= sizeof buf) {
        ssi_opt_error("--only: invalid value '%.40s...': too long", arg);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", arg);
    for (c = 0; c < C_COUNT; ++c)
        wanted[c] = c == C_SSI_NEWTON;
    for (c = 0; c < BHB_COUNT; ++c)
        wanted_hb[c] = 0;
    for (tok = strtok_r(buf, ",", &save); tok != NULL;
         tok = strtok_r(NULL, ",", &save)) {
        for (found = 0, c = 0; c < C_COUNT; ++c)
            if (strcmp(tok, bench_contender_names[c]) == 0)
                wanted[c] = found = 1;
        for (c = 0; c < BHB_COUNT; ++c)
            if (strcmp(tok, ssi_bench_hb_names[c]) == 0)
                wanted_hb[c] = found = 1;
        if (!found) {
            ssi_opt_error("--only: invalid value '%s': expected a comma list "
                          "of ssi-newton, ssi-continuation, gsl-hybrids, "
                          "gsl-hybrid, gsl-hybridsj, gsl-newton, ssi-hb-7, "
                          "ssi-hb-15, ssi-hb-31, ssi-hb-15-odd, ssi-hb-31-odd, "
                          "ssi-hb-47, ssi-hb-15-tail, ssi-hb-31-tail, ssi-hb-15-auto, "
                          "time-history", tok);
            return -1;
        }
    }
    return 0;
}

/* One of ssi-bench's own options: 0, or SSI_EXIT_USAGE after one line. */
static int bench_option(int code, const char *arg, void *ctx)
{
    bench_args *a = ctx;
    int bad = 0;

    switch (code) {
    case BO_POINTS:
        bad = ssi_opt_integer("points", arg, 2, 100000000L, &a->npts);
        break;
    case BO_OMEGA_MIN:
        bad = ssi_opt_number("omega-min", arg, 0.0, 0, INFINITY, 0, &a->omin);
        break;
    case BO_OMEGA_MAX:
        bad = ssi_opt_number("omega-max", arg, 0.0, 0, INFINITY, 0, &a->omax);
        a->omax_arg = arg;
        break;
    case BO_REPEATS:
        bad = ssi_opt_integer("repeats", arg, 1, 1000, &a->repeats);
        break;
    case BO_DERIVE_REPEATS:
        bad = ssi_opt_integer("derive-repeats", arg, 1, 64, &a->drep);
        break;
    case BO_JSON:
        a->json = 1;
        break;
    case BO_NO_DERIVE:
        a->no_derive = 1;
        break;
    case BO_DERIVE:
        snprintf(a->derive_path, sizeof a->derive_path, "%s", arg);
        break;
    case BO_GEN_HEADER:
        snprintf(a->header, sizeof a->header, "%s", arg);
        a->have_header = 1;
        break;
    case BO_SOLUTIONS:
        a->solutions = arg;
        break;
    case BO_ONLY:
        bad = parse_only(arg, a->wanted, a->wanted_hb);
        break;
    case BO_HB_POINTS:
        bad = ssi_opt_integer("hb-points", arg, 1, 100000L, &a->hb_points);
        break;
    case BO_TH_POINTS:
        bad = ssi_opt_integer("th-points", arg, 1, 10000L, &a->th_points);
        break;
    case BO_START:
        for (a->order = 0; a->order < BENCH_NSTART; ++a->order)
            if (strcmp(arg, bench_start_names[a->order]) == 0)
                break;
        if (a->order == BENCH_NSTART) {
            ssi_opt_error("--start: invalid value '%s': expected "
                          "quartic, cubic, quadratic, secant or previous", arg);
            bad = 1;
        }
        break;
    case BO_CLOCK:
        if (strcmp(arg, "cpu") == 0 || strcmp(arg, "wall") == 0) {
            bench_use_wall_clock(strcmp(arg, "wall") == 0);
        } else {
            ssi_opt_error("--clock: invalid value '%s': expected cpu or wall", arg);
            bad = 1;
        }
        break;
    default:
        fprintf(stderr, "ssi-bench: internal error: option %d\n", code);
        return 1;
    }
    return bad ? SSI_EXIT_USAGE : 0;
}

/* The command line of a built-in variant.  -1 to go on, else the exit
 * status. */
static int parse_variant(int argc, char **argv, bench_args *a, ssi_cli_model *mo)
{
    struct option extra[BENCH_NOPTS + 2];
    struct option longopts[SSI_OPT_MODEL_COUNT + BENCH_NOPTS + 2];
    int opt, rc;

    memcpy(extra, bench_opts, sizeof bench_opts);
    extra[BENCH_NOPTS] = (struct option){"help", no_argument, NULL, BO_HELP};
    extra[BENCH_NOPTS + 1] = (struct option){NULL, 0, NULL, 0};
    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0], extra) < 0) {
        fprintf(stderr, "ssi-bench: internal error: option table too small\n");
        return 1;
    }
    ssi_opt_model_init(mo);
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        if (opt == BO_HELP) {
            usage(stdout);
            return SSI_EXIT_OK;
        }
        if (opt == '?' || opt == ':')
            return ssi_opt_bad_getopt("bench", opt, argv, longopts);
        if (opt >= SSI_DM_OPT_EXTRA && opt < BO_END) {
            rc = bench_option(opt, optarg, a);
            if (rc != 0)
                return rc;
            continue;
        }
        switch (ssi_opt_model(opt, optarg, mo)) {
        case 1:
            break;
        case 0:
            fprintf(stderr, "ssi-bench: internal error: option %d\n", opt);
            return 1;
        default:
            return SSI_EXIT_USAGE;
        }
    }
    if (optind < argc) {
        ssi_opt_error("bench: unexpected argument '%s'", argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (ssi_opt_model_finish(mo) != 0)
        return SSI_EXIT_USAGE;
    if (mo->model->nz < 1 || mo->model->nz > SSI_NZ_MAX || mo->model->nsigma != 4) {
        ssi_opt_error("--variant: '%s' is not a building model", mo->model->name);
        return SSI_EXIT_USAGE;
    }
    return -1;
}

/* Every contender on the sweep of model m at p; the report. */
static int run(const bench_args *a, const ssi_model *m, const ssi_real *p, run_info *ri,
               const ssi_bench_hb_model *bm)
{
    contender_stats cs[C_COUNT];
    int sweeps[C_COUNT];
    derive_info di;
    ops_info oi;
    sweep_result res;
    ssi_bench_hb hb;
    bench b;
    double *sol, *newton_sol, *times;
    const long npts = a->npts, repeats = a->repeats;
    long i;
    int c, r, rc = SSI_EXIT_OK;

    memset(&b, 0, sizeof b);
    b.m = m;
    b.p = p;
    b.n = m->nz;
    b.npts = npts;
    b.order = a->order;
    b.have_sg = b.m->sigma != NULL && b.m->residual_sg != NULL &&
                b.m->nsigma > 0 && b.m->nsigma <= SSI_NSIGMA_MAX;
    b.omega = malloc((size_t)npts * sizeof *b.omega);
    b.start = malloc((size_t)npts * (size_t)b.n * sizeof *b.start);
    b.ref = malloc((size_t)npts * (size_t)b.n * sizeof *b.ref);
    b.ref_ok = malloc((size_t)npts);
    sol = malloc((size_t)npts * (size_t)b.n * sizeof *sol);
    newton_sol = malloc((size_t)npts * (size_t)b.n * sizeof *newton_sol);
    times = malloc((size_t)C_COUNT * (size_t)repeats * sizeof *times);
    if (b.omega == NULL || b.start == NULL || b.ref == NULL ||
        b.ref_ok == NULL || sol == NULL || newton_sol == NULL || times == NULL) {
        fprintf(stderr, "ssi-bench: out of memory for %ld points\n", npts);
        rc = 1;
        goto done;
    }
    for (i = 0; i < npts; ++i)
        b.omega[i] = i == npts - 1 ? a->omax
                     : a->omin + (a->omax - a->omin) * (double)i / (double)(npts - 1);
    if (bench_make_starts(&b) != 0) {
        rc = SSI_EXIT_NOCONV;
        goto done;
    }

    for (c = 0; c < C_COUNT; ++c) {
        memset(&cs[c], 0, sizeof cs[c]);
        if (!a->wanted[c]) {
            cs[c].skipped = 1;
            continue;
        }
        /* One untimed sweep warms caches and gives counts and accuracy. */
        bench_run_sweep(&b, c, sol, &res);
        if (!res.available)
            continue;
        if (c == C_SSI_NEWTON)
            memcpy(newton_sol, sol, (size_t)npts * (size_t)b.n * sizeof *sol);
        /* A sample is as many sweeps as take >= 20 ms: the shortest sweep
         * (ssi-newton, ~3 ms) is then no more exposed to the clock's
         * granularity and to a scheduler tick than the longest. */
        sweeps[c] = res.seconds > 0.0 ? (int)ceil(0.02 / res.seconds) : 1;
        if (sweeps[c] < 1)
            sweeps[c] = 1;
        if (sweeps[c] > 1000)
            sweeps[c] = 1000;
        cs[c].available = 1;
        cs[c].failures = res.failures;
        cs[c].points = res.points;
        if (c != C_SSI_CONT) {
            bench_check_solutions(&b, sol, &res);
            if (res.worst_f > BENCH_FTOL) {
                fprintf(stderr, "ssi-bench: %s returned a point with max|F| "
                        "= %.3g > %g\n", bench_contender_names[c], res.worst_f,
                        BENCH_FTOL);
                rc = SSI_EXIT_NOCONV;
                goto done;
            }
        }
        cs[c].max_dev = res.max_dev;
        cs[c].worst_f = res.worst_f;
        cs[c].converged = res.converged;
        cs[c].iters_per_point = (double)res.iters / (double)res.points;
        cs[c].fev_per_point = res.nfev < 0 ? NAN
                              : (double)res.nfev / (double)res.points;
        cs[c].jev_per_point = res.njev < 0 ? NAN
                              : (double)res.njev / (double)res.points;
    }
    /* Repeats go round-robin over the contenders, so that a slow phase of
     * a shared machine hits all of them alike and the ratios stay fair. */
    for (r = 0; r < repeats; ++r)
        for (c = 0; c < C_COUNT; ++c) {
            double secs = 0.0;
            int k;

            if (!cs[c].available || cs[c].converged == 0)
                continue;
            for (k = 0; k < sweeps[c]; ++k) {
                bench_run_sweep(&b, c, sol, &res);
                secs += res.seconds;
            }
            times[(size_t)c * (size_t)repeats + (size_t)r] =
                secs * 1e6 / ((double)res.converged * (double)sweeps[c]);
        }
    for (c = 0; c < C_COUNT; ++c) {
        double *t = times + (size_t)c * (size_t)repeats;

        if (!cs[c].available)
            continue;
        if (cs[c].converged == 0) {
            cs[c].us_per_point = cs[c].us_min = cs[c].us_max = NAN;
            continue;
        }
        cs[c].us_per_point = bench_median(t, (int)repeats); /* sorts t */
        cs[c].us_min = t[0];
        cs[c].us_max = t[repeats - 1];
    }
    ssi_bench_hb_run(bm, b.omega, b.ref, b.ref_ok, b.npts, a->hb_points, a->th_points,
                     (int)repeats, a->wanted_hb, bench_now, &hb);
    ri->repeats = (int)repeats;
    ri->omin = a->omin;
    ri->omax = a->omax;

    if (a->no_derive) {
        di.ran = 0;
        snprintf(di.why, sizeof di.why, "--no-derive");
    } else {
        bench_time_derive(a->derive_path,
                          a->model_file[0] != '\0' ? a->model_file : NULL, (int)a->drep, &di);
    }
    bench_read_ops(a->header, &oi);
    if (di.ran == 1 && oi.ok &&
        (di.ops_before != oi.without_cse || di.ops_after != oi.with_cse))
        fprintf(stderr, "ssi-bench: warning: ssi-derive counts %ld -> %ld "
                "differ from the banner of %s (%ld -> %ld): generated/ may "
                "be stale\n", di.ops_before, di.ops_after, a->header,
                oi.without_cse, oi.with_cse);

    if (a->solutions != NULL && bench_write_solutions(a->solutions, &b, ri, newton_sol) != 0) {
        rc = SSI_EXIT_FAILURE;
        goto done;
    }
    if (a->json) {
        bench_print_json(&b, cs, &di, &oi, ri, &hb);
    } else {
        bench_print_table(&b, cs, &di, &oi, ri);
        ssi_bench_hb_table(stdout, &hb);
    }
done:
    free(b.omega);
    free(b.start);
    free(b.ref);
    free(b.ref_ok);
    free(sol);
    free(newton_sol);
    free(times);
    return rc;
}

int main(int argc, char **argv)
{
    /* large: the time-domain forms the time-history contender runs on */
    static ssi_th_sys variant_th;
    static ssi_dm_td dm_td;
    const char *name = ssi_dm_cli_model_arg(argc, argv);
    const ssi_dmodel *dm = NULL;
    const ssi_model *km;       /* the model of the KB contenders, at kp  */
    const ssi_real *kp;
    ssi_bench_hb_model bm;
    ssi_cli_model mo;
    bench_args a;
    run_info ri;
    double din[SSI_DM_NIN_MAX];
    ssi_real dp[SSI_DM_NP_MAX];
    int rc, bad = 0;

    args_init(&a);
    memset(&ri, 0, sizeof ri);
    memset(&bm, 0, sizeof bm);
    bench_read_machine(&ri);
    if (name != NULL) {
        ssi_dm_extra x = {bench_opts, bench_option, &a, dm_usage};

        dm = ssi_dm_cli_find(name);
        if (dm == NULL)
            return SSI_EXIT_USAGE;
        rc = ssi_dm_cli_parse(dm, "bench", argc, argv, &x, din);
        if (rc >= 0)
            return rc == SSI_EXIT_OK ? ssi_stdout_finish("ssi-bench", 0) : rc;
        if (ssi_dm_constants(dm, din, dp, &bad) != SSI_SUCCESS) {
            ssi_opt_error("bench: the inputs of model %s give a non-finite model constant "
                          "(an extreme combination of in-range inputs)", dm->base.name);
            return SSI_EXIT_USAGE;
        }
        km = &dm->base;
        kp = dp;
        /* ssi-derive on the model's file, its ops from its generated file */
        snprintf(a.model_file, sizeof a.model_file, "%s/%s", SSI_SOURCE_DIR, dm->source);
        if (!a.have_header)
            snprintf(a.header, sizeof a.header, "%s/generated/ssi_dm_%s.c", SSI_SOURCE_DIR,
                     dm->base.name);
        ri.dm = dm;
        ri.din = din;
        bm.dm = dm;
        bm.dp = dp;
        bm.kb = &dm->base;
        bm.kp = dp;
        if (ssi_dm_td_build(dm, dp, &dm_td) == SSI_TH_OK)
            bm.th = &dm_td.sys;
    } else {
        rc = parse_variant(argc, argv, &a, &mo);
        if (rc >= 0)
            return rc == SSI_EXIT_OK ? ssi_stdout_finish("ssi-bench", 0) : rc;
        km = mo.model;
        kp = mo.p;
        ri.mo = &mo;
        /* harmonic balance on the declared model of the variant's name */
        if (ssi_variant_declared(&mo, &dm, din, dp) == 0 && dm->base.nz == mo.model->nz) {
            bm.dm = dm;
            bm.dp = dp;
            bm.kb = mo.model;
            bm.kp = mo.p;
            if (ssi_th_sys_variant(mo.model, mo.p, &variant_th) == SSI_TH_OK)
                bm.th = &variant_th;
        } else {
            bm.why = "no declared model of this variant with its unknowns";
        }
    }
    if (!(a.omax > a.omin)) {
        char lo[40];

        ssi_opt_format_double(lo, sizeof lo, a.omin);
        ssi_opt_error("--omega-max: invalid value '%s': expected a number in "
                      "(%s, inf)", a.omax_arg != NULL ? a.omax_arg : "3", lo);
        return SSI_EXIT_USAGE;
    }
    gsl_set_error_handler_off();
    rc = run(&a, km, kp, &ri, &bm);
    return rc != SSI_EXIT_OK ? rc : ssi_stdout_finish("ssi-bench", 0);
}
