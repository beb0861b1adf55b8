/*
 * ssi host: `ssi verify`, the KB steady state (eqs. (21)-(25), continued up
 * the grid) against steady-state time histories of the time-domain
 * equations with exact hysteretic elements, as CSV: for the built-in
 * variants (--variant, their generated td_* form) and for declared models
 * (--model NAME, the first-order reduction of dm_timedomain.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "declared_cli.h"
#include "dm_timedomain.h"
#include "hb_commands.h"
#include "options.h"
#include "output.h"
#include "timehistory.h"
#include "verify_sweep.h"

#define VERIFY_GRID_MAX_N 100000L

enum {
    OPT_GRID = SSI_OPT_USER, OPT_OUTPUT, OPT_SEGMENTS, OPT_TOL, OPT_MAX_CYCLES,
    OPT_START, OPT_STEPPER, OPT_RTOL, OPT_NO_LOCATE, OPT_OMEGA, OPT_HARMONICS, OPT_ODD, OPT_TAIL,
    OPT_AUTO_TAIL,
    OPT_HELP = 'h'
};

/* The command's own options (help last): the variants take them as they
 * are, declared models with --omega in place of --help. */
static const struct option verify_opts[] = {
    {"grid", required_argument, NULL, OPT_GRID},
    {"output", required_argument, NULL, OPT_OUTPUT},
    {"segments", required_argument, NULL, OPT_SEGMENTS},
    {"tol", required_argument, NULL, OPT_TOL},
    {"max-cycles", required_argument, NULL, OPT_MAX_CYCLES},
    {"start", required_argument, NULL, OPT_START},
    {"stepper", required_argument, NULL, OPT_STEPPER},
    {"rtol", required_argument, NULL, OPT_RTOL},
    {"no-locate", no_argument, NULL, OPT_NO_LOCATE},
    {"harmonics", required_argument, NULL, OPT_HARMONICS},
    {"odd", no_argument, NULL, OPT_ODD},
    {"tail", no_argument, NULL, OPT_TAIL},
    {"auto-tail", no_argument, NULL, OPT_AUTO_TAIL},
    {"help", no_argument, NULL, OPT_HELP},
    {NULL, 0, NULL, 0}
};

/* The integration options both forms of the command take. */
static const char verify_options_help[] =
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
          "  --harmonics H               add harmonic balance with harmonics 0..H "
          "(integer in [1, " SSI_HB_H_MAX_S "]):\n"
          "                              X_hb beside X_kb, err_X_hb beside err_X, "
          "the true peaks\n"
          "                              mu_hb (err_mu_hb against mu_th; empty where "
          "the element's\n"
          "                              peak is history-dependent, see ssi solve "
          "--harmonics),\n"
          "                              mean_hb, top_harmonic, top_peak, hb_stable,\n"
          "                              hb_status\n"
          "  --odd                       with --harmonics: odd harmonics only\n"
          "  --tail                      with --harmonics H: HB with the slaved tail\n"
          "                              (docs/hb-tail.md); column hb_tail\n"
          "  --auto-tail                 with --harmonics H: the tail only where the\n"
          "                              order-H state is truncated; column hb_tail\n";

static void usage(FILE *fp)
{
    fputs("Usage: ssi verify --grid a:b:n [options] [model options]\n"
          "       ssi verify --model NAME (--omega W | --grid a:b:n) [options] [NAME's options]\n"
          "KB steady state against time histories of eqs. (1)-(7) with exact "
          "hysteretic elements\n(ssi verify --model NAME --help for a declared "
          "model's columns and options).\n\nOptions:\n"
          "  --grid a:b:n                frequencies a + k (b - a)/(n - 1); "
          "0 < a < b, 2 <= n <= 100000 (or a:a:1); required\n", fp);
    fputs(verify_options_help, fp);
    fputs("  -h, --help                  print this help and exit\n", fp);
    ssi_opt_model_usage(fp);
    fputs("\nColumns: A1..A4 are the first-harmonic amplitudes of Gamma_x, "
          "Gamma_theta,\ndelta_1, delta_2; mu1_th, mu2_th the true peaks "
          "max|delta_i| over a cycle,\nhalf1_th, half2_th their half ranges (max - min)/2, mean1_th, mean2_th their\ncycle means (plastic offset);\nerr_X = (X_kb - X_th)/X_th (err_mu: "
          "A3_kb, A4_kb against mu1_th, mu2_th; err_half likewise).\n"
          "Exit status: 0 all points ok, 2 bad input, 3 some point failed.\n",
          fp);
}

static int parse_grid(const char *arg, ssi_vgrid *g)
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

/* What the options set, for both forms of the command. */
typedef struct verify_cfg {
    ssi_th_opts o;
    ssi_vgrid g;
    int have_grid, have_omega, start;
    const char *output;
    long harmonics;          /* > 1: harmonic balance columns            */
    int odd;
    int tail;                /* --tail, --auto-tail: SSI_HB_TAIL_*       */
} verify_cfg;

static void verify_cfg_init(verify_cfg *c)
{
    ssi_th_opts_default(&c->o);
    c->g.a = c->g.b = 0.0;
    c->g.n = 0;
    c->have_grid = c->have_omega = 0;
    c->start = SSI_TH_START_KB;
    c->output = "-";
    c->harmonics = 1;
    c->odd = 0;
    c->tail = 0;
}

/* One of the command's own options: 1 handled, 0 not one of them, -1 after
 * a one-line error. */
static int verify_option(verify_cfg *c, int code, const char *arg)
{
    long v;

    switch (code) {
    case OPT_GRID:
        if (parse_grid(arg, &c->g) != 0)
            return -1;
        c->have_grid = 1;
        return 1;
    case OPT_OMEGA:
        if (ssi_opt_number("omega", arg, 0.0, 0, INFINITY, 0, &c->g.a) != 0)
            return -1;
        c->g.b = c->g.a;
        c->g.n = 1;
        c->have_omega = 1;
        return 1;
    case OPT_OUTPUT:
        if (arg[0] == '\0') {
            ssi_opt_error("--output: invalid value '': expected a file "
                          "path or -");
            return -1;
        }
        c->output = arg;
        return 1;
    case OPT_SEGMENTS:
        if (parse_int("segments", arg, 16, 65536, &v) != 0)
            return -1;
        c->o.segments = (int)v;
        return 1;
    case OPT_MAX_CYCLES:
        if (parse_int("max-cycles", arg, 4, 1000000, &v) != 0)
            return -1;
        c->o.max_cycles = (int)v;
        return 1;
    case OPT_TOL:
        return ssi_opt_number("tol", arg, 0.0, 0, 0.01, 1, &c->o.ss_tol) != 0 ? -1 : 1;
    case OPT_RTOL:
        return ssi_opt_number("rtol", arg, 1e-14, 1, 1e-4, 1, &c->o.rtol) != 0 ? -1 : 1;
    case OPT_START:
        if (strcmp(arg, "kb") == 0) {
            c->start = SSI_TH_START_KB;
        } else if (strcmp(arg, "rest") == 0) {
            c->start = SSI_TH_START_REST;
        } else {
            ssi_opt_error("--start: invalid value '%s': expected kb or "
                          "rest", arg);
            return -1;
        }
        return 1;
    case OPT_STEPPER: {
        int st, found = -1;
        for (st = 0; st < SSI_TH_STEPPER_COUNT; ++st)
            if (strcmp(arg, ssi_th_stepper_name(st)) == 0)
                found = st;
        if (found < 0) {
            ssi_opt_error("--stepper: invalid value '%s': expected "
                          "rk4imp, bsimp or msbdf", arg);
            return -1;
        }
        c->o.stepper = found;
        return 1;
    }
    case OPT_NO_LOCATE:
        c->o.locate = 0;
        return 1;
    case OPT_HARMONICS:
        return ssi_hb_opt_harmonics(arg, &c->harmonics) != 0 ? -1 : 1;
    case OPT_ODD:
        c->odd = 1;
        return 1;
    case OPT_TAIL:
    case OPT_AUTO_TAIL:
        return ssi_hb_opt_tail_mode(&c->tail,
                                    code == OPT_TAIL ? SSI_HB_TAIL_ALL : SSI_HB_TAIL_AUTO) != 0
                   ? -1 : 1;
    default:
        return 0;
    }
}

/* Commit the CSV; the exit status, with one line when points failed. */
static int verify_finish(ssi_out *out, long failures, long n)
{
    if (ssi_out_commit(out) != 0)
        return SSI_EXIT_FAILURE;
    if (failures > 0) {
        ssi_opt_error("verify: %ld of %ld points did not reach a steady state "
                      "or KB solution (see the status column)", failures, n);
        return SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}

/* ---- declared models ---------------------------------------------------- */
static int dm_handle(int code, const char *arg, void *ctx)
{
    return verify_option((verify_cfg *)ctx, code, arg) == 1 ? 0 : SSI_EXIT_USAGE;
}

static void dm_usage(const ssi_dmodel *m, FILE *fp)
{
    fprintf(fp, "Usage: ssi verify --model %s (--omega W | --grid a:b:n) [options] [model options]\n"
                "KB steady state of the declared model %s (%s),\nfrom %s, against "
                "time histories of its first-order form (docs/verification.md)\n"
                "with exact hysteretic elements.\n\n",
            m->base.name, m->base.name, m->base.description, m->source);
    fputs("Columns: per named output X, X_kb, X_th and err_X = (X_kb - X_th)/X_th;\n"
          "amplitudes from the first harmonics of the time history, phases with\n"
          "diff_X = X_kb - X_th in radians wrapped to (-pi, pi]; per ductility output\n"
          "also X_peak_th, the true peak max|delta_e|/yield_e over a cycle, and\n"
          "err_X_peak = (X_kb - X_peak_th)/X_peak_th; mean_E_th the cycle mean of\n"
          "element E (plastic offset).\n"
          "Exit status: 0 all points ok, 2 bad input, 3 some point failed.\n\n"
          "Options (exactly one of --omega, --grid):\n"
          "  --omega W                   one frequency ratio w/w_x, in (0, inf)\n"
          "  --grid a:b:n                frequencies a + k (b - a)/(n - 1); "
          "0 < a < b, 2 <= n <= 100000 (or a:a:1)\n", fp);
    fputs(verify_options_help, fp);
    fputs("  --model NAME                one of: ", fp);
}

static double wrap_pi(double x)
{
    const double two_pi = 2.0 * 3.14159265358979323846;

    x = fmod(x, two_pi);
    if (x > 0.5 * two_pi)
        x -= two_pi;
    else if (x <= -0.5 * two_pi)
        x += two_pi;
    return x;
}

static int verify_declared(const char *name, int argc, char **argv)
{
    struct option extra[sizeof verify_opts / sizeof verify_opts[0] + 1];
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    verify_cfg c;
    ssi_dm_extra x;
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    ssi_dm_td td;
    ssi_th_kb kb;
    ssi_out out;
    ssi_hb_host hw;
    long k;
    int rc, bad = 0, i, kb_st;
    long failures = 0;
    int hb;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    verify_cfg_init(&c);
    /* The variants' options, with --omega in place of --help (the declared
     * parser has its own). */
    memcpy(extra, verify_opts, sizeof verify_opts);
    i = (int)(sizeof verify_opts / sizeof verify_opts[0]) - 2;
    extra[i] = (struct option){"omega", required_argument, NULL, OPT_OMEGA};
    extra[i + 1] = (struct option){NULL, 0, NULL, 0};
    x.opts = extra;
    x.handle = dm_handle;
    x.ctx = &c;
    x.usage = dm_usage;
    rc = ssi_dm_cli_parse(m, "verify", argc, argv, &x, in);
    if (rc >= 0)
        return rc == SSI_EXIT_OK && fflush(stdout) != 0 ? SSI_EXIT_FAILURE : rc;
    if (c.have_grid == c.have_omega) {
        ssi_opt_error("verify: expected exactly one of --omega W and --grid a:b:n");
        return SSI_EXIT_USAGE;
    }
    if (ssi_hb_opt_check("verify", c.harmonics, c.odd) != 0 ||
        ssi_hb_opt_tail(c.harmonics, c.tail) != 0)
        return SSI_EXIT_USAGE;
    hb = c.harmonics > 1;
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        ssi_opt_error("verify: the inputs of model %s give a non-finite model constant "
                      "(an extreme combination of in-range inputs)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    rc = ssi_dm_td_build(m, p, &td);
    if (rc != SSI_TH_OK) {
        ssi_opt_error("verify: model %s has no time-domain form at these inputs: %s: %s",
                      m->base.name, ssi_th_status_name(rc), td.msg);
        return SSI_EXIT_NOCONV;
    }
    if (hb && ssi_hb_host_alloc(&hw) != 0) {
        ssi_opt_error("verify: out of memory for the harmonic-balance workspace");
        return SSI_EXIT_FAILURE;
    }
    if (hb)
        hw.tail = c.tail;
    if (ssi_out_open(&out, c.output) != 0) {
        if (hb)
            ssi_hb_host_free(&hw);
        return SSI_EXIT_FAILURE;
    }

    fputs("omega", out.fp);
    for (i = 0; i < m->nout; ++i) {
        const char *o = m->outputs[i].name, *d = m->outputs[i].kind == SSI_OUT_PHASE ? "diff" : "err";
        if (hb)
            fprintf(out.fp, ",%s_kb,%s_hb,%s_th,%s_%s,%s_%s_hb", o, o, o, d, o, d, o);
        else
            fprintf(out.fp, ",%s_kb,%s_th,%s_%s", o, o, d, o);
    }
    for (i = 0; i < m->nout; ++i)
        if (m->outputs[i].kind == SSI_OUT_DUCTILITY) {
            const char *o = m->outputs[i].name;
            if (hb)
                fprintf(out.fp, ",%s_peak_hb,%s_peak_th,err_%s_peak,err_%s_peak_hb", o, o, o, o);
            else
                fprintf(out.fp, ",%s_peak_th,err_%s_peak", o, o);
        }
    for (i = 0; i < m->base.ne; ++i) {
        if (hb)
            fprintf(out.fp, ",mean_%s_hb", m->element_names[i]);
        fprintf(out.fp, ",mean_%s_th", m->element_names[i]);
    }
    fputs(hb ? ",top_harmonic,top_peak,hb_stable,hb_status,cycles,kb_jump,status"
             : ",cycles,kb_jump,status", out.fp);
    fputs(c.tail ? ",hb_tail\n" : "\n", out.fp);

    kb_st = ssi_th_kb_start(&kb, &m->base, p,
                            c.g.a < SSI_VERIFY_OMEGA_START ? c.g.a : SSI_VERIFY_OMEGA_START);
    for (k = 0; k < c.g.n; ++k) {
        const double omega = ssi_vgrid_value(&c.g, k);
        ssi_th_result r;
        ssi_real okb[SSI_DM_NOUT_MAX], oth[SSI_DM_NOUT_MAX], zth[SSI_NZ_MAX];
        ssi_hb_point h;
        int jumped = 0, th_ok, j, hb_ok = 0;
        const char *status;

        memset(&h, 0, sizeof h);
        if (kb_st == SSI_SUCCESS)
            kb_st = ssi_th_kb_advance(&kb, omega, &jumped);
        if (kb_st == SSI_SUCCESS)
            ssi_dm_outputs(m, kb.z, p, okb);
        ssi_th_verify_point_sys(&td.sys, &m->base, p, omega,
                                kb_st == SSI_SUCCESS ? kb.z : NULL,
                                kb_st == SSI_SUCCESS ? c.start : SSI_TH_START_REST,
                                &c.o, &r);
        th_ok = r.status == SSI_TH_OK || r.status == SSI_TH_NOSTEADY;
        /* The time history's outputs: the model's own output forms on its
         * first harmonics of the structure amplitudes. */
        for (j = 0; j < m->ns; ++j) {
            zth[2 * j] = (ssi_real)r.qr[j];
            zth[2 * j + 1] = (ssi_real)r.qi[j];
        }
        ssi_dm_outputs(m, zth, p, oth);
        status = kb_st != SSI_SUCCESS ? ssi_verify_kb_status(kb_st) : ssi_th_status_name(r.status);
        if (kb_st != SSI_SUCCESS || r.status != SSI_TH_OK)
            ++failures;
        if (hb) {
            hb_ok = ssi_verify_hb(&hw, m, p, (int)c.harmonics, c.odd, omega, kb_st, kb.z, &h) ==
                    SSI_SUCCESS;
            if (!hb_ok && kb_st == SSI_SUCCESS && r.status == SSI_TH_OK)
                ++failures;
        }

        ssi_csv_num(out.fp, omega);
        for (i = 0; i < m->nout; ++i) {
            const double kbv = kb_st == SSI_SUCCESS ? (double)okb[i] : NAN;
            const double thv = th_ok ? (double)oth[i] : NAN;
            const double hbv = hb_ok ? h.out[i] : NAN;
            const int ph = m->outputs[i].kind == SSI_OUT_PHASE;
            ssi_verify_put(out.fp, kbv);
            if (hb)
                ssi_verify_put(out.fp, hbv);
            ssi_verify_put(out.fp, thv);
            ssi_verify_put(out.fp, ph ? wrap_pi(kbv - thv) : ssi_verify_relerr(kbv, thv));
            if (hb)
                ssi_verify_put(out.fp, ph ? wrap_pi(hbv - thv) : ssi_verify_relerr(hbv, thv));
        }
        for (i = 0; i < m->nout; ++i)
            if (m->outputs[i].kind == SSI_OUT_DUCTILITY) {
                const double kbv = kb_st == SSI_SUCCESS ? (double)okb[i] : NAN;
                const double pk = th_ok ? r.peak[m->outputs[i].index] : NAN;
                const double hbv = hb_ok ? h.mu[m->outputs[i].index] : NAN;
                if (hb)
                    ssi_verify_put(out.fp, hbv);
                ssi_verify_put(out.fp, pk);
                ssi_verify_put(out.fp, ssi_verify_relerr(kbv, pk));
                /* a history-dependent peak is not compared (left empty) */
                if (hb)
                    ssi_verify_put(out.fp, hb_ok && h.history[m->outputs[i].index]
                                               ? NAN
                                               : ssi_verify_relerr(hbv, pk));
            }
        for (i = 0; i < m->base.ne; ++i) {
            if (hb)
                ssi_verify_put(out.fp, hb_ok ? h.mean[i] : NAN);
            ssi_verify_put(out.fp, th_ok ? r.mean[i] : NAN);
        }
        if (hb)
            ssi_verify_put_hb_tail(out.fp, &h);
        fprintf(out.fp, ",%d,%d,%s", r.cycles, jumped, status);
        if (hb)
            ssi_hb_csv_tail(out.fp, &h);
        fputc('\n', out.fp);
        if (ferror(out.fp))
            break;
    }
    if (hb)
        ssi_hb_host_free(&hw);
    return verify_finish(&out, failures, c.g.n);
}

/* ---- the built-in variants ---------------------------------------------- */
int ssi_cmd_verify(int argc, char **argv)
{
    struct option longopts[SSI_OPT_MODEL_COUNT + sizeof verify_opts / sizeof verify_opts[0]];
    const char *declared = ssi_dm_cli_model_arg(argc, argv);
    ssi_cli_model mo;
    verify_cfg cfg;
    ssi_verify_case vc;
    ssi_out out;
    int c, hb;
    long failures;
    const ssi_dmodel *dm = NULL;
    ssi_real dp[SSI_DM_NP_MAX];

    if (declared != NULL)
        return verify_declared(declared, argc, argv);

    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         verify_opts) < 0) {
        ssi_opt_error("verify: internal error: option table too small");
        return SSI_EXIT_FAILURE;
    }
    ssi_opt_model_init(&mo);
    verify_cfg_init(&cfg);
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        int handled;
        if (c == OPT_HELP) {
            usage(stdout);
            return fflush(stdout) == 0 ? SSI_EXIT_OK : SSI_EXIT_FAILURE;
        }
        handled = verify_option(&cfg, c, optarg);
        if (handled < 0)
            return SSI_EXIT_USAGE;
        if (handled > 0)
            continue;
        switch (c) {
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
    if (!cfg.have_grid) {
        ssi_opt_error("verify: missing required option --grid");
        return SSI_EXIT_USAGE;
    }
    if (mo.model->nz != 4 || mo.model->ny <= 0 || mo.model->td_rhs == NULL) {
        ssi_opt_error("--variant: invalid value '%s': expected a building "
                      "model with a time-domain form", mo.model->name);
        return SSI_EXIT_USAGE;
    }
    if (ssi_hb_opt_check("verify", cfg.harmonics, cfg.odd) != 0 ||
        ssi_hb_opt_tail(cfg.harmonics, cfg.tail) != 0)
        return SSI_EXIT_USAGE;
    hb = cfg.harmonics > 1;
    if (hb && ssi_hb_variant_model("verify", &mo, &dm, dp) != 0)
        return SSI_EXIT_USAGE;
    if (ssi_out_open(&out, cfg.output) != 0)
        return SSI_EXIT_FAILURE;
    vc.m = mo.model;
    vc.p = mo.p;
    vc.o = &cfg.o;
    vc.start = cfg.start;
    vc.H = (int)cfg.harmonics;
    vc.odd = cfg.odd;
    vc.dm = dm;
    vc.dp = dp;
    vc.tail = cfg.tail;
    ssi_verify_header(out.fp, vc.H, vc.tail);
    failures = ssi_verify_rows(out.fp, "", &vc, &cfg.g);
    if (failures < 0) {
        ssi_out_abort(&out);
        return SSI_EXIT_USAGE;
    }
    return verify_finish(&out, failures, cfg.g.n);
}
