/*
 * ssi host: the `ssi figures` and `ssi findings` subcommands (commands.h):
 * option parsing and validation, the output directory (outdir.h), and the
 * findings CSV.  The work is in figures.c and findings.c (findings.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <time.h>
#include <unistd.h>

#include "commands.h"
#include "declared_cli.h"
#include "dm_figures.h"
#include "fig_verify.h"
#include "findings.h"
#include "hb_commands.h"
#include "options.h"
#include "outdir.h"
#include "output.h"

enum {
    OPT_OUT = SSI_OPT_USER,
    OPT_OMIN,
    OPT_OMAX,
    OPT_OT_POINTS,
    OPT_GNUPLOT,
    OPT_PARTIAL,
    OPT_QUIET,
    OPT_OUTPUT,
    OPT_CHECK,
    OPT_LIST,
    OPT_HARMONICS,
    OPT_VERIFY_POINTS,
    OPT_HELP = 'h'
};

#define OT_POINTS_DEFAULT 16
#define OT_POINTS_MAX 1000

/* The getopt loop shared by both commands: model options go to mo, the
 * rest to handle (returns 0 to go on, else the exit status + 1). */
typedef int (*opt_handler)(int code, const char *arg, void *user);

static int parse(const char *cmd, int argc, char **argv,
                 const struct option *extra, int nextra, opt_handler handle,
                 void *user, ssi_cli_model *mo)
{
    struct option longopts[SSI_OPT_MODEL_COUNT + 16];
    int c, r;

    if (nextra + 1 > 16 ||
        ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         extra) < 0) {
        ssi_opt_error("%s: internal error: option table too small", cmd);
        return SSI_EXIT_FAILURE;
    }
    ssi_opt_model_init(mo);
    opterr = 0;
    optind = 1;
    while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        if (c == '?' || c == ':')
            return ssi_opt_bad_getopt(cmd, c, argv, longopts);
        r = handle(c, optarg, user);
        if (r > 0)
            return r - 1;
        if (r == 0)
            continue;
        switch (ssi_opt_model(c, optarg, mo)) {
        case 1:
            break;
        case 0:
            ssi_opt_error("%s: internal error: unhandled option code %d", cmd,
                          c);
            return SSI_EXIT_FAILURE;
        default:
            return SSI_EXIT_USAGE;
        }
    }
    if (optind < argc) {
        ssi_opt_error("%s: unexpected argument '%s'", cmd, argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (ssi_opt_model_finish(mo) != 0)
        return SSI_EXIT_USAGE;
    if (mo->model->nz != 4 || mo->model->nsigma != 4) {
        ssi_opt_error("--variant: '%s' is not a building model (nz=%d)",
                      mo->model->name, mo->model->nz);
        return SSI_EXIT_USAGE;
    }
    return -1;
}

/* ---- ssi figures -------------------------------------------------------- */

struct fig_args {
    ssi_figures_opts o;
    const char *out, *omin_arg, *omax_arg, *vpoints_arg;
    int have_out, partial;
};

static void usage_figures(FILE *fp)
{
    fputs("Usage: ssi figures --out DIR [options] [model options]\n"
          "Reproduce Figures 4-8 of the paper and the G_a, alpha and "
          "short-structure\nfigures of its conclusions: per panel DIR/ID.csv, "
          "ID.gp, ID.png, ID.svg, and\nDIR/index.html with all of them and "
          "their captions.  The model options set\nthe parameters a figure "
          "does not vary.\n\nOptions:\n"
          "  --out DIR                   output directory (created if "
          "missing); required\n"
          "  --omega-min A               spectra from Omega = A, in (0, B); "
          "default 0.05\n"
          "  --omega-max B               spectra up to Omega = B, in (A, 100]; "
          "default 3\n"
          "  --ot-points N               Omega_theta points of Figs 5, 8 in "
          "[0.5, 2],\n"
          "                              integer in [2, 1000]; default 16\n"
          "  --gnuplot PROG              gnuplot program; default gnuplot\n"
          "  --allow-partial             exit 0 even if some points did not "
          "converge\n"
          "  --quiet                     no per-failure lines on stderr\n"
          "  --harmonics H               add the verification overlays: in the twelve\n"
          "                              cases of docs/verification.md, KB, harmonic\n"
          "                              balance with harmonics 0..H and the time history\n"
          "                              against Omega in [0.2, 2.4] (panels verification-\n"
          "                              hbH-*); integer in [2, " SSI_HB_H_MAX_S "]; default: none\n"
          "  --verify-points N           their frequencies per case, integer in [2, 45];\n"
          "                              default 12 (the time history is ~30 ms a point)\n"
          "  --model NAME                a declared model's figures instead (ssi figures\n"
          "                              --model NAME --help)\n"
          "  -h, --help                  print this help and exit\n", fp);
    ssi_opt_model_usage(fp);
    fputs("\nExit status: 0 success, 1 a file or gnuplot failed, 2 bad input, "
          "3 a point did\nnot converge (without --allow-partial).\n", fp);
}

static int fig_handle(int code, const char *arg, void *user)
{
    struct fig_args *a = user;
    double v;

    switch (code) {
    case OPT_HELP:
        usage_figures(stdout);
        return ssi_stdout_finish("ssi", SSI_EXIT_OK) + 1;
    case OPT_OUT:
        if (arg[0] == '\0') {
            ssi_opt_error("--out: invalid value '': expected a directory "
                          "path");
            return SSI_EXIT_USAGE + 1;
        }
        a->out = arg;
        a->have_out = 1;
        return 0;
    case OPT_OMIN:
        if (ssi_opt_number("omega-min", arg, 0.0, 0, 100.0, 0, &v) != 0)
            return SSI_EXIT_USAGE + 1;
        a->o.omega_min = v;
        a->omin_arg = arg;
        return 0;
    case OPT_OMAX:
        if (ssi_opt_number("omega-max", arg, 0.0, 0, 100.0, 1, &v) != 0)
            return SSI_EXIT_USAGE + 1;
        a->o.omega_max = v;
        a->omax_arg = arg;
        return 0;
    case OPT_OT_POINTS:
        if (ssi_opt_number("ot-points", arg, 2.0, 1, OT_POINTS_MAX, 1, &v) !=
                0)
            return SSI_EXIT_USAGE + 1;
        if (v != floor(v)) {
            ssi_opt_error("--ot-points: invalid value '%s': expected an "
                          "integer in [2, %d]", arg, OT_POINTS_MAX);
            return SSI_EXIT_USAGE + 1;
        }
        a->o.ot_points = (int)v;
        return 0;
    case OPT_GNUPLOT:
        if (arg[0] == '\0') {
            ssi_opt_error("--gnuplot: invalid value '': expected a program "
                          "name or path");
            return SSI_EXIT_USAGE + 1;
        }
        a->o.gnuplot = arg;
        return 0;
    case OPT_PARTIAL:
        a->partial = 1;
        return 0;
    case OPT_QUIET:
        a->o.quiet = 1;
        return 0;
    case OPT_HARMONICS: {
        long H;
        if (ssi_opt_integer("harmonics", arg, 2, SSI_HB_H_MAX, &H) != 0)
            return SSI_EXIT_USAGE + 1;
        a->o.harmonics = (int)H;
        return 0;
    }
    case OPT_VERIFY_POINTS: {
        long n;
        if (ssi_opt_integer("verify-points", arg, 2, SSI_FIG_VERIFY_POINTS_MAX, &n) != 0)
            return SSI_EXIT_USAGE + 1;
        a->o.verify_points = (int)n;
        a->vpoints_arg = arg;
        return 0;
    }
    default:
        return -1;
    }
}

static const struct option fig_opts[] = {
    {"out", required_argument, NULL, OPT_OUT},
    {"omega-min", required_argument, NULL, OPT_OMIN},
    {"omega-max", required_argument, NULL, OPT_OMAX},
    {"ot-points", required_argument, NULL, OPT_OT_POINTS},
    {"gnuplot", required_argument, NULL, OPT_GNUPLOT},
    {"allow-partial", no_argument, NULL, OPT_PARTIAL},
    {"quiet", no_argument, NULL, OPT_QUIET},
    /* the variants' only: */
    {"harmonics", required_argument, NULL, OPT_HARMONICS},
    {"verify-points", required_argument, NULL, OPT_VERIFY_POINTS},
    {"help", no_argument, NULL, OPT_HELP},
    {NULL, 0, NULL, 0}
};
#define FIG_NOPTS 7   /* the options --model takes (fig_opts' first ones) */

static void fig_args_init(struct fig_args *a)
{
    memset(a, 0, sizeof *a);
    a->o.gnuplot = "gnuplot";
    a->o.omega_min = SSI_FIG_OMEGA_MIN;
    a->o.omega_max = SSI_FIG_OMEGA_MAX;
    a->o.ot_points = OT_POINTS_DEFAULT;
    a->o.harmonics = 1;
    a->o.verify_points = SSI_FIG_VERIFY_POINTS;
}

/* After parsing: the checks, the output directory swapped in whole
 * (outdir.h), the run (the paper's figures for m, or declared model dm's
 * at inputs in) and the closing line. */
static int figures_run(struct fig_args *a, const ssi_model *m, const ssi_inputs *base,
                       const ssi_dmodel *dm, const double *in)
{
    ssi_figures_stats st;
    ssi_outdir od;
    struct timespec t0, t1;
    int rc;

    if (!(a->o.omega_min < a->o.omega_max)) {
        ssi_opt_error("--omega-min: invalid value '%s': expected a number "
                      "below --omega-max=%g", a->omin_arg ? a->omin_arg : "0.05",
                      a->o.omega_max);
        return SSI_EXIT_USAGE;
    }
    if (!a->have_out) {
        ssi_opt_error("figures: missing required option --out DIR");
        return SSI_EXIT_USAGE;
    }
    /* The set is built beside DIR and swapped in whole (outdir.h);
     * failing to create that temporary is the old "not writable". */
    if (ssi_outdir_open(&od, a->out) != 0) {
        ssi_opt_error("--out: invalid value '%s': expected a writable "
                      "directory (%s)", a->out, strerror(errno));
        return SSI_EXIT_USAGE;
    }
    a->o.outdir = od.tmp;

    clock_gettime(CLOCK_MONOTONIC, &t0);
    rc = dm != NULL ? ssi_dm_figures_run(dm, in, &a->o, &st) : ssi_figures_run(m, base, &a->o, &st);
    clock_gettime(CLOCK_MONOTONIC, &t1);
    if (rc != SSI_EXIT_OK) {
        ssi_outdir_abort(&od);
        return rc;
    }
    if (ssi_outdir_commit(&od, "index.html") != 0)
        return SSI_EXIT_FAILURE;
    printf("figures: %d panels (PNG + SVG + CSV + gnuplot script) in %s, "
           "index %s/index.html; %d spectra, %ld continuation points, %ld "
           "failures", st.panels, a->out, a->out, st.spectra, st.points, st.failures);
    if (dm == NULL)
        printf(" (Figures 4-8 alone: %d spectra, %ld points, %ld failures)", st.paper_spectra,
               st.paper_points, st.paper_failures);
    printf("; %.1f s\n", (double)(t1.tv_sec - t0.tv_sec) + 1e-9 * (double)(t1.tv_nsec - t0.tv_nsec));
    rc = ssi_stdout_finish("ssi", SSI_EXIT_OK);
    if (rc == SSI_EXIT_OK && st.failures > 0 && !a->partial) {
        ssi_opt_error("figures: %ld points did not converge (pass "
                      "--allow-partial to accept)", st.failures);
        return SSI_EXIT_NOCONV;
    }
    return rc;
}

/* `ssi figures --model NAME`: the options above from SSI_DM_OPT_EXTRA up,
 * the model's inputs from its file. */
static int dm_fig_handle(int code, const char *arg, void *ctx)
{
    int r = fig_handle(code - SSI_DM_OPT_EXTRA + OPT_OUT, arg, ctx);

    return r > 0 ? r - 1 : 0;
}

static void dm_fig_usage(const ssi_dmodel *m, FILE *fp)
{
    fprintf(fp, "Usage: ssi figures --model %s --out DIR [options] [model options]\n"
                "The figures of the declared model %s (%s), from %s, that\n"
                "the model provides what they need for: spectra of its named amplitude and\n"
                "ductility outputs, its ductility spectra on four soils (needs input chi) and\n"
                "peak ductility against omega-theta, ga, alpha and chi (each needs that\n"
                "input); a panel the model cannot feed is skipped with the reason (stderr,\n"
                "index.html).  Per panel DIR/ID.csv, .gp, .png, .svg; DIR/index.html.\n\n"
                "Options:\n"
                "  --out DIR                   output directory (created if missing); required\n"
                "  --omega-min A, --omega-max B  spectra over [A, B]; default 0.05, 3\n"
                "  --ot-points N               points of each peak-ductility sweep, integer in\n"
                "                              [2, %d]; default %d\n"
                "  --gnuplot PROG              gnuplot program; default gnuplot\n"
                "  --allow-partial             exit 0 even if some points did not converge\n"
                "  --quiet                     no per-failure or skip lines on stderr\n"
                "Exit status: 0 success, 1 a file or gnuplot failed, 2 bad input, 3 a point\n"
                "did not converge (without --allow-partial).\n\n",
            m->base.name, m->base.name, m->base.description, m->source, OT_POINTS_MAX,
            OT_POINTS_DEFAULT);
}

static int dm_figures(const char *name, int argc, char **argv)
{
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    struct option opts[FIG_NOPTS + 1];
    struct fig_args a;
    ssi_dm_extra x;
    double in[SSI_DM_NIN_MAX];
    int i, rc;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    for (i = 0; i < FIG_NOPTS; i++) {
        opts[i] = fig_opts[i];
        opts[i].val = SSI_DM_OPT_EXTRA + fig_opts[i].val - OPT_OUT;
    }
    memset(&opts[FIG_NOPTS], 0, sizeof opts[FIG_NOPTS]);
    fig_args_init(&a);
    x.opts = opts;
    x.handle = dm_fig_handle;
    x.ctx = &a;
    x.usage = dm_fig_usage;
    rc = ssi_dm_cli_parse(m, "figures", argc, argv, &x, in);
    if (rc >= 0)
        return rc == SSI_EXIT_OK ? ssi_stdout_finish("ssi", rc) : rc;
    return figures_run(&a, NULL, NULL, m, in);
}

int ssi_cmd_figures(int argc, char **argv)
{
    const char *declared = ssi_dm_cli_model_arg(argc, argv);
    struct fig_args a;
    ssi_cli_model mo;
    int rc;

    if (declared == NULL)
        declared = ssi_dm_cli_variant_alias(argc, argv);
    if (declared != NULL)
        return dm_figures(declared, argc, argv);
    fig_args_init(&a);
    rc = parse("figures", argc, argv, fig_opts, 10, fig_handle, &a, &mo);
    if (rc >= 0)
        return rc;
    if (a.vpoints_arg != NULL && a.o.harmonics < 2) {
        ssi_opt_error("--verify-points: invalid value '%s': needs --harmonics H with H in "
                      "[2, %d]", a.vpoints_arg, SSI_HB_H_MAX);
        return SSI_EXIT_USAGE;
    }
    return figures_run(&a, mo.model, &mo.in, NULL, NULL);
}

/* ---- ssi findings ------------------------------------------------------- */

struct find_args {
    const char *output;
    const char *check;
    int list, partial;
    long harmonics;          /* > 1: the hb_verdict,...,hb_dropped columns */
};

static void usage_findings(FILE *fp)
{
    fputs("Usage: ssi findings [--output FILE] [--check NAME] [--list] "
          "[model options]\n"
          "Evaluate the paper's findings (Sections 5 and 6) as named checks "
          "and print\nCSV: name,verdict,numbers (verdict \"holds\", \"does "
          "not hold\" or \"not computed\").\nThe model options set the "
          "parameters a check does not vary; the verdicts\nrecorded in "
          "docs/findings.md are for the defaults.\n\nOptions:\n"
          "  --output FILE               write the CSV to FILE (default "
          "stdout)\n"
          "  --check NAME                run only the check NAME\n"
          "  --list                      print name,claim,criterion of every "
          "check and exit\n"
          "  --allow-partial             exit 0 even if a check could not be "
          "computed\n"
          "  --harmonics H               also re-evaluate every check under "
          "harmonic balance\n"
          "                              with harmonics 0..H (integer in [1, " SSI_HB_H_MAX_S "]; "
          "15 is\n"
          "                              converged): adds hb_verdict, hb_numbers, "
          "hb_top and\n"
          "                              hb_top_peak (the largest truncation "
          "indicators,\n"
          "                              top_harmonic and top_peak), hb_dropped "
          "(HB points\n"
          "                              that failed, left out); A1, A2 "
          "are first\n"
          "                              harmonics, ductility the true peak "
          "(docs/findings.md)\n"
          "  -h, --help                  print this help and exit\n", fp);
    ssi_opt_model_usage(fp);
    fputs("\nExit status: 0 success, 1 output failed, 2 bad input, 3 a check "
          "could not be\ncomputed (without --allow-partial).\n", fp);
}

static int find_handle(int code, const char *arg, void *user)
{
    struct find_args *a = user;

    switch (code) {
    case OPT_HELP:
        usage_findings(stdout);
        return ssi_stdout_finish("ssi", SSI_EXIT_OK) + 1;
    case OPT_OUTPUT:
        if (arg[0] == '\0') {
            ssi_opt_error("--output: invalid value '': expected a file path "
                          "or -");
            return SSI_EXIT_USAGE + 1;
        }
        a->output = arg;
        return 0;
    case OPT_CHECK:
        a->check = arg;
        return 0;
    case OPT_LIST:
        a->list = 1;
        return 0;
    case OPT_PARTIAL:
        a->partial = 1;
        return 0;
    case OPT_HARMONICS:
        return ssi_hb_opt_harmonics(arg, &a->harmonics) != 0 ? SSI_EXIT_USAGE + 1 : 0;
    default:
        return -1;
    }
}

/* One CSV field, quoted when it holds a comma, quote or newline. */
static void csv_field(FILE *fp, const char *s)
{
    const char *c;

    if (strpbrk(s, ",\"\n") == NULL) {
        fputs(s, fp);
        return;
    }
    fputc('"', fp);
    for (c = s; *c; ++c) {
        if (*c == '"')
            fputc('"', fp);
        fputc(*c, fp);
    }
    fputc('"', fp);
}

int ssi_cmd_findings(int argc, char **argv)
{
    static const struct option extra[] = {
        {"output", required_argument, NULL, OPT_OUTPUT},
        {"check", required_argument, NULL, OPT_CHECK},
        {"list", no_argument, NULL, OPT_LIST},
        {"allow-partial", no_argument, NULL, OPT_PARTIAL},
        {"harmonics", required_argument, NULL, OPT_HARMONICS},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}
    };
    struct find_args a;
    ssi_cli_model mo;
    ssi_finding *f;
    ssi_out out;
    int rc, i, n = ssi_findings_count(), only = -1, missing = 0;

    memset(&a, 0, sizeof a);
    a.harmonics = 1;
    rc = parse("findings", argc, argv, extra, 6, find_handle, &a, &mo);
    if (rc >= 0)
        return rc;
    f = calloc((size_t)n, sizeof *f);
    if (f == NULL) {
        ssi_opt_error("findings: out of memory");
        return SSI_EXIT_FAILURE;
    }
    /* names, claims and criteria are static: fill them without computing */
    for (i = 0; i < n; ++i)
        ssi_findings_check(i, NULL, NULL, &f[i]);
    if (a.check != NULL) {
        for (i = 0; i < n; ++i)
            if (strcmp(a.check, f[i].name) == 0)
                only = i;
        if (only < 0) {
            fprintf(stderr, "ssi: --check: invalid value '%s': expected one "
                    "of", a.check);
            for (i = 0; i < n; ++i)
                fprintf(stderr, "%s %s", i ? "," : "", f[i].name);
            fputc('\n', stderr);
            free(f);
            return SSI_EXIT_USAGE;
        }
    }
    if (ssi_out_open(&out, a.output) != 0) {
        free(f);
        return SSI_EXIT_FAILURE;
    }
    if (a.list) {
        fputs("name,claim,criterion\n", out.fp);
        for (i = 0; i < n; ++i) {
            if (only >= 0 && i != only)
                continue;
            csv_field(out.fp, f[i].name);
            fputc(',', out.fp);
            csv_field(out.fp, f[i].claim);
            fputc(',', out.fp);
            csv_field(out.fp, f[i].criterion);
            fputc('\n', out.fp);
        }
    } else {
        fputs(a.harmonics > 1 ? "name,verdict,numbers,hb_verdict,hb_numbers,hb_top,hb_top_peak,"
                                "hb_dropped\n"
                              : "name,verdict,numbers\n", out.fp);
        for (i = 0; i < n; ++i) {
            if (only >= 0 && i != only)
                continue;
            ssi_findings_set_harmonics(1);
            if (ssi_findings_check(i, mo.model, &mo.in, &f[i]) !=
                SSI_SUCCESS)
                ++missing;
            csv_field(out.fp, f[i].name);
            fputc(',', out.fp);
            csv_field(out.fp, ssi_verdict_name(f[i].verdict));
            fputc(',', out.fp);
            csv_field(out.fp, f[i].numbers);
            if (a.harmonics > 1) {
                /* the same check on the exact periodic steady state */
                ssi_finding fh;
                char top[40], top_peak[40];
                ssi_hb_tops t;

                ssi_findings_set_harmonics((int)a.harmonics);
                if (ssi_findings_check(i, mo.model, &mo.in, &fh) != SSI_SUCCESS)
                    ++missing;
                ssi_findings_set_harmonics(1);
                fputc(',', out.fp);
                csv_field(out.fp, ssi_verdict_name(fh.verdict));
                fputc(',', out.fp);
                csv_field(out.fp, fh.numbers);
                t = ssi_findings_hb_top();
                ssi_opt_format_double(top, sizeof top, t.harmonic);
                ssi_opt_format_double(top_peak, sizeof top_peak, t.peak);
                fprintf(out.fp, ",%s,%s,%ld", top, top_peak, ssi_findings_hb_dropped());
            }
            fputc('\n', out.fp);
        }
    }
    free(f);
    if (ssi_out_commit(&out) != 0)
        return SSI_EXIT_FAILURE;
    if (missing > 0 && !a.partial) {
        ssi_opt_error("findings: %d checks could not be computed (pass "
                      "--allow-partial to accept)", missing);
        return SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
