/*
 * ssi host: the `ssi spectrum` and `ssi peak` subcommands (commands.h):
 * option parsing and validation, CSV through an all-or-nothing output file,
 * exit status 3 on non-converged points unless --allow-partial.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "commands.h"
#include "options.h"
#include "output.h"
#include "declared_cli.h"
#include "dm_spectrum.h"
#include "hb_commands.h"
#include "spectrum.h"

enum {
    OPT_OMEGA_MIN = SSI_OPT_USER,
    OPT_OMEGA_MAX,
    OPT_GRID,
    OPT_OUTPUT,
    OPT_ALLOW_PARTIAL,
    OPT_VARY,
    OPT_HARMONICS,
    OPT_ODD,
    OPT_HELP = 'h'
};

static void usage_spectrum(FILE *fp)
{
    fputs("Usage: ssi spectrum [model options] [--omega-min a] [--omega-max b]\n"
          "                    [--grid a:b:n] [--output FILE] [--allow-partial]\n"
          "                    [--harmonics H [--odd]]\n"
          "Steady-state response spectrum by pseudo-arclength continuation in\n"
          "Omega (folds located, stability from the slow flow).  CSV columns:\n"
          "omega,A1,phi1,A2,phi2,A3,A4,sigma1..4,stable,status,branch[,kind].\n\n"
          "Options:\n"
          "  --omega-min a               lower end, in (0, inf); default 0.05\n"
          "  --omega-max b               upper end, in (omega-min, inf); "
          "default 3\n"
          "  --grid a:b:n                n >= 2 evenly spaced Omega in [a, b]\n"
          "                              instead of the continuation points; one\n"
          "                              row per branch where multivalued\n"
          "  --output FILE               write CSV to FILE (default stdout '-')\n"
          "  --allow-partial             exit 0 even if some points failed\n"
          "  --harmonics H               harmonic balance with harmonics 0..H of\n"
          "                              the variant's declared model at every\n"
          "                              row, from its KB solution; the columns\n"
          "                              of `ssi solve --harmonics` plus branch\n"
          "                              [,kind]; integer in [1, " SSI_HB_H_MAX_S "], 1 = KB\n"
          "  --odd                       with --harmonics: odd harmonics only\n"
          "  -h, --help                  print this help and exit\n"
          "Exit status: 0 ok, 1 output error, 2 bad input, 3 a point did not\n"
          "converge (its status column says why).\n", fp);
    ssi_opt_model_usage(fp);
}

static void usage_peak(FILE *fp)
{
    fputs("Usage: ssi peak [model options] [--vary NAME=a:b:n | NAME=v1,v2,...]\n"
          "                [--omega-min a] [--omega-max b] [--output FILE]\n"
          "                [--allow-partial] [--harmonics H [--odd]]\n"
          "Peak ductility of both elements: mu1 = max A3, mu2 = max A4 over\n"
          "Omega in [a, b], refined at the extremum along the continuation\n"
          "curve.  CSV columns: [NAME,]mu1,omega_mu1,mu2,omega_mu2,status.\n\n"
          "Options:\n"
          "  --vary NAME=a:b:n           vary model option NAME (e.g. chi, ebar,\n"
          "                              omega-theta) over n values in [a, b]\n"
          "  --vary NAME=v1,v2,...       ... or over the listed values\n"
          "  --omega-min a               lower end, in (0, inf); default 0.05\n"
          "  --omega-max b               upper end, in (omega-min, inf); "
          "default 3\n"
          "  --output FILE               write CSV to FILE (default stdout '-')\n"
          "  --allow-partial             exit 0 even if some values failed\n"
          "  --harmonics H               mu_e = max over Omega of the true peak\n"
          "                              |delta_e|/delta_y of the harmonic-balance\n"
          "                              orbit with harmonics 0..H (HB at every\n"
          "                              continuation point, golden section in\n"
          "                              Omega to 1e-9 around the best); adds the\n"
          "                              columns top_harmonic and top_peak (the\n"
          "                              truncation indicators at the maxima);\n"
          "                              integer in [1, " SSI_HB_H_MAX_S "]\n"
          "  --odd                       with --harmonics: odd harmonics only\n"
          "  -h, --help                  print this help and exit\n", fp);
    ssi_opt_model_usage(fp);
}

/* Common options of both commands. */
typedef struct cmd_args {
    ssi_cli_model mo;
    double omega_min, omega_max;
    const char *omin_arg, *omax_arg;
    int have_grid;
    const char *grid_arg;
    ssi_grid grid;
    int have_vary;
    ssi_vary vary;
    const char *output;
    int allow_partial;
    long harmonics;      /* 1: KB only                                   */
    int odd;
} cmd_args;

static int parse_args(const char *cmd, int argc, char **argv, int is_peak,
                      cmd_args *a)
{
    static const struct option extra_spec[] = {
        {"omega-min", required_argument, NULL, OPT_OMEGA_MIN},
        {"omega-max", required_argument, NULL, OPT_OMEGA_MAX},
        {"grid", required_argument, NULL, OPT_GRID},
        {"output", required_argument, NULL, OPT_OUTPUT},
        {"allow-partial", no_argument, NULL, OPT_ALLOW_PARTIAL},
        {"harmonics", required_argument, NULL, OPT_HARMONICS},
        {"odd", no_argument, NULL, OPT_ODD},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}
    };
    static const struct option extra_peak[] = {
        {"omega-min", required_argument, NULL, OPT_OMEGA_MIN},
        {"omega-max", required_argument, NULL, OPT_OMEGA_MAX},
        {"vary", required_argument, NULL, OPT_VARY},
        {"output", required_argument, NULL, OPT_OUTPUT},
        {"allow-partial", no_argument, NULL, OPT_ALLOW_PARTIAL},
        {"harmonics", required_argument, NULL, OPT_HARMONICS},
        {"odd", no_argument, NULL, OPT_ODD},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}
    };
    struct option longopts[SSI_OPT_MODEL_COUNT + 10];
    int c;

    memset(a, 0, sizeof *a);
    a->omega_min = SSI_SPEC_OMEGA_MIN;
    a->omega_max = SSI_SPEC_OMEGA_MAX;
    a->output = "-";
    a->harmonics = 1;
    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         is_peak ? extra_peak : extra_spec) < 0) {
        ssi_opt_error("%s: internal error: option table too small", cmd);
        return SSI_EXIT_FAILURE;
    }
    ssi_opt_model_init(&a->mo);
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (c) {
        case OPT_HELP:
            if (is_peak)
                usage_peak(stdout);
            else
                usage_spectrum(stdout);
            return ssi_stdout_finish("ssi", SSI_EXIT_OK);
        case OPT_OMEGA_MIN:
            if (ssi_opt_number("omega-min", optarg, 0.0, 0, INFINITY, 0,
                               &a->omega_min) != 0)
                return SSI_EXIT_USAGE;
            a->omin_arg = optarg;
            break;
        case OPT_OMEGA_MAX:
            if (ssi_opt_number("omega-max", optarg, 0.0, 0, INFINITY, 0,
                               &a->omega_max) != 0)
                return SSI_EXIT_USAGE;
            a->omax_arg = optarg;
            break;
        case OPT_GRID:
            if (ssi_parse_grid("grid", optarg, &a->grid) != 0)
                return SSI_EXIT_USAGE;
            a->have_grid = 1;
            a->grid_arg = optarg;
            break;
        case OPT_VARY:
            if (ssi_parse_vary("vary", optarg, &a->vary) != 0)
                return SSI_EXIT_USAGE;
            a->have_vary = 1;
            break;
        case OPT_OUTPUT:
            if (optarg[0] == '\0') {
                ssi_opt_error("--output: invalid value '': expected a file "
                              "name or '-'");
                return SSI_EXIT_USAGE;
            }
            a->output = optarg;
            break;
        case OPT_ALLOW_PARTIAL:
            a->allow_partial = 1;
            break;
        case OPT_HARMONICS:
            if (ssi_hb_opt_harmonics(optarg, &a->harmonics) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_ODD:
            a->odd = 1;
            break;
        case '?':
        case ':':
            return ssi_opt_bad_getopt(cmd, c, argv, longopts);
        default:
            switch (ssi_opt_model(c, optarg, &a->mo)) {
            case 1:
                break;
            case 0:
                ssi_opt_error("%s: internal error: unhandled option code %d",
                              cmd, c);
                return SSI_EXIT_FAILURE;
            default:
                return SSI_EXIT_USAGE;
            }
            break;
        }
    }
    if (optind < argc) {
        ssi_opt_error("%s: unexpected argument '%s'", cmd, argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (ssi_hb_opt_check(cmd, a->harmonics, a->odd) != 0)
        return SSI_EXIT_USAGE;
    if (ssi_spec_check_range(a->have_grid, a->grid_arg, a->omin_arg, a->omax_arg,
                             a->omega_min, a->omega_max) != SSI_EXIT_OK)
        return SSI_EXIT_USAGE;
    /* With --vary the varied input is validated per value in
     * ssi_vary_apply; the others (and the default of the varied one) now. */
    if (ssi_opt_model_finish(&a->mo) != 0)
        return SSI_EXIT_USAGE;
    if (a->mo.model->nz != 4) {
        ssi_opt_error("--variant: invalid value '%s': not a building model "
                      "(nz=%d)", a->mo.model->name, a->mo.model->nz);
        return SSI_EXIT_USAGE;
    }
    return -1;
}

struct write_ctx {
    FILE *fp;
    int flags;
    ssi_hb_spec *hb;     /* non-NULL: HB rows instead of KB rows */
};

static int write_cb(const ssi_spec_row *r, void *user)
{
    struct write_ctx *w = (struct write_ctx *)user;

    if (w->hb != NULL)
        return ssi_hb_spec_row(w->hb, r);
    ssi_spec_write_row(w->fp, r, w->flags);
    return ferror(w->fp) ? 1 : 0;
}

int ssi_cmd_spectrum(int argc, char **argv)
{
    cmd_args a;
    ssi_spec_opts so;
    ssi_spec_summary sum;
    ssi_out out;
    struct write_ctx w;
    ssi_hb_spec hb;
    const ssi_dmodel *dm = NULL;
    ssi_real dp[SSI_DM_NP_MAX];
    int rc;
    const char *declared = ssi_dm_cli_model_arg(argc, argv);

    if (declared != NULL)
        return ssi_stdout_finish("ssi", ssi_dm_cmd_spectrum(declared, argc, argv));

    rc = parse_args("spectrum", argc, argv, 0, &a);
    if (rc >= 0)
        return rc;
    if (a.harmonics > 1 && ssi_hb_variant_model("spectrum", &a.mo, &dm, dp) != 0)
        return SSI_EXIT_USAGE;
    ssi_spec_opts_default(&so);
    so.omega_min = a.omega_min;
    so.omega_max = a.omega_max;
    if (ssi_out_open(&out, a.output) != 0)
        return SSI_EXIT_FAILURE;
    w.fp = out.fp;
    w.flags = a.have_grid ? SSI_CSV_BRANCH : (SSI_CSV_BRANCH | SSI_CSV_KIND);
    w.hb = NULL;
    if (dm != NULL) {
        if (ssi_hb_spec_open(&hb, w.fp, dm, dp, (int)a.harmonics, a.odd, w.flags) != 0) {
            ssi_out_abort(&out);
            ssi_opt_error("spectrum: out of memory for the harmonic-balance workspace");
            return SSI_EXIT_FAILURE;
        }
        w.hb = &hb;
        ssi_hb_spec_header(&hb);
    } else {
        ssi_spec_write_header(w.fp, a.mo.model, w.flags);
    }
    if (a.have_grid)
        rc = ssi_spectrum_grid(a.mo.model, a.mo.p, &so, NULL, &a.grid,
                               write_cb, &w, &sum);
    else
        rc = ssi_spectrum_cont(a.mo.model, a.mo.p, &so, NULL, write_cb, &w,
                               &sum);
    if (w.hb != NULL)
        ssi_hb_spec_close(&hb);
    if (rc == SSI_CONTINUE || ferror(w.fp)) {
        ssi_out_fail(&out);
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_commit(&out) != 0)
        return SSI_EXIT_FAILURE;
    if (sum.failures > 0) {
        char reached[48] = "no point solved";

        /* omega_reached is NAN when no point converged: say so in words */
        if (isfinite(sum.omega_reached))
            snprintf(reached, sizeof reached, "last omega solved %.10g",
                     sum.omega_reached);
        ssi_opt_error("spectrum: %d of %d points did not converge (first: %s, "
                      "%s)%s", sum.failures, sum.points,
                      ssi_status_name(sum.status), reached,
                      a.allow_partial ? "" : "; see the status column");
        return a.allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    if (w.hb != NULL && hb.failures > 0) {
        ssi_opt_error("spectrum: harmonic balance with H = %ld did not converge at %d of %d "
                      "points (first: %s at omega %.10g)%s", a.harmonics, hb.failures,
                      sum.points, ssi_status_name(hb.first_status), hb.omega_failed,
                      a.allow_partial ? "" : "; see the status column");
        return a.allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    if (w.hb != NULL && hb.truncated > 0)
        ssi_hb_warn_truncation("spectrum", hb.truncated, sum.points, "points");
    return SSI_EXIT_OK;
}

static void put_num(FILE *fp, double x, int lead)
{
    char buf[40];

    if (!lead)
        fputc(',', fp);
    if (isfinite(x)) {
        ssi_opt_format_double(buf, sizeof buf, x);
        fputs(buf, fp);
    }
}

int ssi_cmd_peak(int argc, char **argv)
{
    cmd_args a;
    ssi_spec_opts so;
    ssi_out out;
    long k, nval;
    int rc, nfail = 0, ntrunc = 0, first_fail = SSI_SUCCESS;
    const char *declared = ssi_dm_cli_model_arg(argc, argv);

    if (declared != NULL)
        return ssi_stdout_finish("ssi", ssi_dm_cmd_peak(declared, argc, argv));

    rc = parse_args("peak", argc, argv, 1, &a);
    if (rc >= 0)
        return rc;
    ssi_spec_opts_default(&so);
    so.omega_min = a.omega_min;
    so.omega_max = a.omega_max;
    nval = a.have_vary ? ssi_vary_count(&a.vary) : 1;
    /* Validate every value before writing anything: a bad value (ebar >=
     * omega-theta for one of them) is bad input, not a partial result. */
    for (k = 0; a.have_vary && k < nval; k++) {
        ssi_cli_model mk;
        if (ssi_vary_apply(&a.vary, k, &a.mo, &mk) != 0)
            return SSI_EXIT_USAGE;
    }
    if (a.harmonics > 1) {
        const ssi_dmodel *dm;
        ssi_real dp[SSI_DM_NP_MAX];

        if (ssi_hb_variant_model("peak", &a.mo, &dm, dp) != 0)
            return SSI_EXIT_USAGE;
    }
    if (ssi_out_open(&out, a.output) != 0)
        return SSI_EXIT_FAILURE;
    if (a.have_vary)
        fprintf(out.fp, "%s,", a.vary.name);
    fputs(a.harmonics > 1 ? "mu1,omega_mu1,mu2,omega_mu2,top_harmonic,top_peak,hb_failed,status\n"
                          : "mu1,omega_mu1,mu2,omega_mu2,status\n", out.fp);
    for (k = 0; k < nval; k++) {
        ssi_cli_model mk;
        const ssi_cli_model *use = &a.mo;
        ssi_peak pk;
        double top = NAN, tpk = NAN;
        int ok, hb_failed = 0;

        if (a.have_vary) {
            if (ssi_vary_apply(&a.vary, k, &a.mo, &mk) != 0) {
                ssi_out_abort(&out);
                return SSI_EXIT_USAGE;
            }
            use = &mk;
            put_num(out.fp, ssi_vary_value(&a.vary, k), 1);
            fputc(',', out.fp);
        }
        if (a.harmonics > 1) {
            /* the true peaks of the HB orbits (hb_commands.h) */
            const ssi_dmodel *dm;
            ssi_real dp[SSI_DM_NP_MAX];
            ssi_peak_hb ph;

            rc = ssi_hb_variant_model("peak", use, &dm, dp) != 0
                     ? SSI_EBADMODEL
                     : ssi_peak_hb_ductility(use->model, use->p, dm, dp, &so, (int)a.harmonics,
                                             a.odd, 0, &ph);
            memset(&pk, 0, sizeof pk);
            pk.mu[0] = ph.mu[0];
            pk.mu[1] = ph.mu[1];
            pk.omega[0] = ph.omega[0];
            pk.omega[1] = ph.omega[1];
            top = fmax(ph.top[0], ph.top[1]);
            tpk = fmax(ph.top_peak[0], ph.top_peak[1]);
            hb_failed = ph.hb_failures;
        } else {
            rc = ssi_peak_ductility(use->model, use->p, &so, &pk);
        }
        ok = rc == SSI_SUCCESS && isfinite(pk.mu[0]) && isfinite(pk.mu[1]) &&
             isfinite(pk.omega[0]) && isfinite(pk.omega[1]);
        if (ok && rc == SSI_SUCCESS) {
            put_num(out.fp, pk.mu[0], 1);
            put_num(out.fp, pk.omega[0], 0);
            put_num(out.fp, pk.mu[1], 0);
            put_num(out.fp, pk.omega[1], 0);
            if (a.harmonics > 1) {
                put_num(out.fp, top, 0);
                put_num(out.fp, tpk, 0);
                fprintf(out.fp, ",%d", hb_failed);
                ntrunc += ssi_hb_truncated(top, tpk);
            }
        } else {
            if (rc == SSI_SUCCESS)
                rc = SSI_ENONFINITE;
            fputs(a.harmonics > 1 ? ",,,,,," : ",,,", out.fp);
            if (nfail++ == 0)
                first_fail = rc;
        }
        fprintf(out.fp, ",%s\n", ssi_status_name(ok ? SSI_SUCCESS : rc));
    }
    if (ferror(out.fp)) {
        ssi_out_fail(&out);
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_commit(&out) != 0)
        return SSI_EXIT_FAILURE;
    if (ntrunc > 0)
        ssi_hb_warn_truncation("peak", ntrunc, nval, "rows");
    if (nfail > 0) {
        ssi_opt_error("peak: %d of %ld values did not converge (first: %s)",
                      nfail, nval, ssi_status_name(first_fail));
        return a.allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
