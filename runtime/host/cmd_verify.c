/*
 * ssi host: `ssi verify`, the KB steady state (eqs. (21)-(25), continued up
 * the grid) against steady-state time histories of the generated
 * time-domain equations with exact hysteretic elements, as CSV.
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "options.h"
#include "output.h"
#include "timehistory.h"

/* KB continuation starts here (or at the first grid point if lower), where
 * the linear guess is close to the bilinear solution. */
#define VERIFY_OMEGA_START 0.05
#define VERIFY_GRID_MAX_N 100000L

enum {
    OPT_GRID = SSI_OPT_USER, OPT_OUTPUT, OPT_SEGMENTS, OPT_TOL, OPT_MAX_CYCLES,
    OPT_START, OPT_STEPPER, OPT_RTOL, OPT_NO_LOCATE, OPT_HELP = 'h'
};

static void usage(FILE *fp)
{
    fputs("Usage: ssi verify --grid a:b:n [options] [model options]\n"
          "KB steady state against time histories of eqs. (1)-(7) with exact "
          "hysteretic elements.\n\nOptions:\n"
          "  --grid a:b:n                frequencies a + k (b - a)/(n - 1); "
          "0 < a < b, 2 <= n <= 100000 (or a:a:1); required\n"
          "  --output FILE               CSV destination (default -, stdout)\n"
          "  --segments N                segments per forcing period, integer "
          "in [16, 65536] (default 256)\n"
          "  --tol X                     steady state: cycle-to-cycle relative "
          "change of the first harmonics, in (0, 0.01] (default 1e-7)\n"
          "  --max-cycles N              cycles at most, integer in [4, 1000000] "
          "(default 4000)\n"
          "  --start kb|rest             initial state: KB harmonic motion or "
          "rest (default kb)\n"
          "  --stepper rk4imp|bsimp|msbdf\n"
          "                              GSL odeiv2 stepper (default rk4imp)\n"
          "  --rtol X                    odeiv2 relative tolerance, in "
          "[1e-14, 1e-4] (default 1e-10)\n"
          "  --no-locate                 do not locate element reversals "
          "inside segments\n"
          "  -h, --help                  print this help and exit\n", fp);
    ssi_opt_model_usage(fp);
    fputs("\nColumns: A1..A4 are the first-harmonic amplitudes of Gamma_x, "
          "Gamma_theta,\ndelta_1, delta_2; mu1_th, mu2_th the true peaks "
          "max|delta_i| over a cycle,\nhalf1_th, half2_th their half ranges (max - min)/2, mean1_th, mean2_th their\ncycle means (plastic offset);\nerr_X = (X_kb - X_th)/X_th (err_mu: "
          "A3_kb, A4_kb against mu1_th, mu2_th; err_half likewise).\n"
          "Exit status: 0 all points ok, 2 bad input, 3 some point failed.\n",
          fp);
}

typedef struct vgrid {
    double a, b;
    long n;
} vgrid;

static double grid_value(const vgrid *g, long k)
{
    if (g->n == 1 || k == g->n - 1)
        return g->b;
    /* Weighted form: 0.2:2.4:23 gives 1.3, not 1.2999999999999998. */
    return (g->a * (double)(g->n - 1 - k) + g->b * (double)k) /
           (double)(g->n - 1);
}

static int parse_grid(const char *arg, vgrid *g)
{
    char buf[256], *c1, *c2, *end;
    double a = 0, b = 0;
    long n;
    int ok = 0;

    if (strlen(arg) < sizeof buf) {
        strcpy(buf, arg);
        c1 = strchr(buf, ':');
        c2 = c1 ? strchr(c1 + 1, ':') : NULL;
        if (c1 && c2 && !strchr(c2 + 1, ':')) {
            *c1 = *c2 = '\0';
            if (ssi_opt_number("grid", buf, 0.0, 0, INFINITY, 0, &a) == 0 &&
                ssi_opt_number("grid", c1 + 1, 0.0, 0, INFINITY, 0, &b) == 0) {
                errno = 0;
                n = strtol(c2 + 1, &end, 10);
                if (errno == 0 && end != c2 + 1 && *end == '\0' &&
                    c2[1] != ' ' && c2[1] != '+' && n >= 1 &&
                    n <= VERIFY_GRID_MAX_N &&
                    ((n == 1 && a == b) || (n >= 2 && a < b))) {
                    g->a = a;
                    g->b = b;
                    g->n = n;
                    ok = 1;
                }
            } else {
                return -1; /* ssi_opt_number printed the line */
            }
        }
    }
    if (!ok) {
        ssi_opt_error("--grid: invalid value '%s': expected a:b:n with "
                      "0 < a < b and integer 2 <= n <= %ld, or a:a:1",
                      arg, VERIFY_GRID_MAX_N);
        return -1;
    }
    return 0;
}

static int parse_int(const char *name, const char *arg, long lo, long hi,
                     long *out)
{
    char *end;
    long v;

    errno = 0;
    v = strtol(arg, &end, 10);
    if (errno != 0 || end == arg || *end != '\0' || arg[0] == ' ' ||
        arg[0] == '+' || v < lo || v > hi) {
        ssi_opt_error("--%s: invalid value '%s': expected an integer in "
                      "[%ld, %ld]", name, arg, lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

/* One CSV field: value or empty when not finite (never "nan"). */
static void put_field(FILE *fp, double x)
{
    char buf[40];

    fputc(',', fp);
    if (isfinite(x)) {
        ssi_opt_format_double(buf, sizeof buf, x);
        fputs(buf, fp);
    }
}

static double relerr(double kb, double th)
{
    return (kb - th) / th; /* inf/nan (empty field) when th == 0 */
}

static const char *kb_status_name(int st)
{
    switch (st) {
    case SSI_ESINGULAR:  return "kb_singular";
    case SSI_EMAXITER:   return "kb_no_convergence";
    case SSI_ENOPROG:    return "kb_no_progress";
    case SSI_ENONFINITE: return "kb_nonfinite";
    case SSI_EBADPARAM:  return "kb_bad_param";
    case SSI_EBADMODEL:  return "kb_bad_model";
    default:             return "kb_error";
    }
}

int ssi_cmd_verify(int argc, char **argv)
{
    static const struct option extra[] = {
        {"grid", required_argument, NULL, OPT_GRID},
        {"output", required_argument, NULL, OPT_OUTPUT},
        {"segments", required_argument, NULL, OPT_SEGMENTS},
        {"tol", required_argument, NULL, OPT_TOL},
        {"max-cycles", required_argument, NULL, OPT_MAX_CYCLES},
        {"start", required_argument, NULL, OPT_START},
        {"stepper", required_argument, NULL, OPT_STEPPER},
        {"rtol", required_argument, NULL, OPT_RTOL},
        {"no-locate", no_argument, NULL, OPT_NO_LOCATE},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}
    };
    struct option longopts[SSI_OPT_MODEL_COUNT + 11];
    ssi_cli_model mo;
    ssi_th_opts o;
    vgrid g = {0.0, 0.0, 0};
    ssi_out out;
    ssi_th_kb kb;
    const char *output = "-";
    int c, have_grid = 0, start = SSI_TH_START_KB, kb_st, failures = 0;
    long k, v;

    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         extra) < 0) {
        ssi_opt_error("verify: internal error: option table too small");
        return SSI_EXIT_FAILURE;
    }
    ssi_opt_model_init(&mo);
    ssi_th_opts_default(&o);
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (c) {
        case OPT_HELP:
            usage(stdout);
            return fflush(stdout) == 0 ? SSI_EXIT_OK : SSI_EXIT_FAILURE;
        case OPT_GRID:
            if (parse_grid(optarg, &g) != 0)
                return SSI_EXIT_USAGE;
            have_grid = 1;
            break;
        case OPT_OUTPUT:
            if (optarg[0] == '\0') {
                ssi_opt_error("--output: invalid value '': expected a file "
                              "path or -");
                return SSI_EXIT_USAGE;
            }
            output = optarg;
            break;
        case OPT_SEGMENTS:
            if (parse_int("segments", optarg, 16, 65536, &v) != 0)
                return SSI_EXIT_USAGE;
            o.segments = (int)v;
            break;
        case OPT_MAX_CYCLES:
            if (parse_int("max-cycles", optarg, 4, 1000000, &v) != 0)
                return SSI_EXIT_USAGE;
            o.max_cycles = (int)v;
            break;
        case OPT_TOL:
            if (ssi_opt_number("tol", optarg, 0.0, 0, 0.01, 1, &o.ss_tol) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_RTOL:
            if (ssi_opt_number("rtol", optarg, 1e-14, 1, 1e-4, 1, &o.rtol) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_START:
            if (strcmp(optarg, "kb") == 0) {
                start = SSI_TH_START_KB;
            } else if (strcmp(optarg, "rest") == 0) {
                start = SSI_TH_START_REST;
            } else {
                ssi_opt_error("--start: invalid value '%s': expected kb or "
                              "rest", optarg);
                return SSI_EXIT_USAGE;
            }
            break;
        case OPT_STEPPER: {
            int s, found = -1;
            for (s = 0; s < SSI_TH_STEPPER_COUNT; ++s)
                if (strcmp(optarg, ssi_th_stepper_name(s)) == 0)
                    found = s;
            if (found < 0) {
                ssi_opt_error("--stepper: invalid value '%s': expected "
                              "rk4imp, bsimp or msbdf", optarg);
                return SSI_EXIT_USAGE;
            }
            o.stepper = found;
            break;
        }
        case OPT_NO_LOCATE:
            o.locate = 0;
            break;
        case '?':
        case ':':
            return ssi_opt_bad_getopt("verify", c, argv, longopts);
        default:
            switch (ssi_opt_model(c, optarg, &mo)) {
            case 1:
                break;
            case 0:
                ssi_opt_error("verify: internal error: unhandled option "
                              "code %d", c);
                return SSI_EXIT_FAILURE;
            default:
                return SSI_EXIT_USAGE;
            }
            break;
        }
    }
    if (optind < argc) {
        ssi_opt_error("verify: unexpected argument '%s'", argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (ssi_opt_model_finish(&mo) != 0)
        return SSI_EXIT_USAGE;
    if (!have_grid) {
        ssi_opt_error("verify: missing required option --grid");
        return SSI_EXIT_USAGE;
    }
    if (mo.model->nz != 4 || mo.model->ny <= 0 || mo.model->td_rhs == NULL) {
        ssi_opt_error("--variant: invalid value '%s': expected a building "
                      "model with a time-domain form", mo.model->name);
        return SSI_EXIT_USAGE;
    }
    if (ssi_out_open(&out, output) != 0)
        return SSI_EXIT_FAILURE;

    fputs("omega,A1_kb,A1_th,err_A1,A2_kb,A2_th,err_A2,A3_kb,A3_th,err_A3,"
          "A4_kb,A4_th,err_A4,mu1_th,err_mu1,mu2_th,err_mu2,half1_th,"
          "err_half1,half2_th,err_half2,mean1_th,"
          "mean2_th,cycles,kb_jump,status\n", out.fp);
    kb_st = ssi_th_kb_start(&kb, mo.model, mo.p,
                            g.a < VERIFY_OMEGA_START ? g.a : VERIFY_OMEGA_START);
    for (k = 0; k < g.n; ++k) {
        const double omega = grid_value(&g, k);
        ssi_th_result r;
        ssi_real resp[6];
        double A[4] = {NAN, NAN, NAN, NAN};
        int jumped = 0, th_ok, j;
        const char *status;

        /* After a KB failure the sweep cannot go on from a solution: the
         * remaining points keep that status (and start from rest). */
        if (kb_st == SSI_SUCCESS)
            kb_st = ssi_th_kb_advance(&kb, omega, &jumped);
        if (kb_st == SSI_SUCCESS) {
            ssi_response(kb.m, kb.p, kb.z, resp);
            A[0] = (double)resp[0];
            A[1] = (double)resp[2];
            A[2] = (double)resp[4];
            A[3] = (double)resp[5];
        }
        ssi_th_verify_point(mo.model, mo.p, omega,
                            kb_st == SSI_SUCCESS ? kb.z : NULL,
                            kb_st == SSI_SUCCESS ? start : SSI_TH_START_REST,
                            &o, &r);
        /* A run that stopped without a steady state still has its last
         * cycles; failures of the integration itself have no values. */
        th_ok = r.status == SSI_TH_OK || r.status == SSI_TH_NOSTEADY;
        if (kb_st != SSI_SUCCESS)
            status = kb_status_name(kb_st);
        else
            status = ssi_th_status_name(r.status);
        if (kb_st != SSI_SUCCESS || r.status != SSI_TH_OK)
            ++failures;

        {
            char buf[40];
            ssi_opt_format_double(buf, sizeof buf, omega);
            fputs(buf, out.fp);
        }
        for (j = 0; j < 4; ++j) {
            double th = th_ok ? r.amp[j] : NAN;
            put_field(out.fp, A[j]);
            put_field(out.fp, th);
            put_field(out.fp, relerr(A[j], th));
        }
        for (j = 0; j < 2; ++j) {
            double th = th_ok ? r.peak[j] : NAN;
            put_field(out.fp, th);
            put_field(out.fp, relerr(A[2 + j], th));
        }
        for (j = 0; j < 2; ++j) {
            double th = th_ok ? r.half[j] : NAN;
            put_field(out.fp, th);
            put_field(out.fp, relerr(A[2 + j], th));
        }
        put_field(out.fp, th_ok ? r.mean[0] : NAN);
        put_field(out.fp, th_ok ? r.mean[1] : NAN);
        fprintf(out.fp, ",%d,%d,%s\n", r.cycles, jumped, status);
        if (ferror(out.fp))
            break;
    }
    if (ssi_out_commit(&out) != 0)
        return SSI_EXIT_FAILURE;
    if (failures > 0) {
        ssi_opt_error("verify: %d of %ld points did not reach a steady state "
                      "or KB solution (see the status column)", failures, g.n);
        return SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
