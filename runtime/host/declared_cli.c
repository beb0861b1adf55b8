/*
 * ssi host: the command line of declared models.  Every option of a model
 * comes from its generated input table (name, default, range, doc), so a
 * new model file brings its options without any edit here.  The parser
 * and the model lookup; solve and peak are in dm_solve.c.
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "declared_cli.h"
#include "hb_commands.h"
#include "options.h"

#define DM_OPT_INPUT 1000
enum { DM_OPT_MODEL = 900, DM_OPT_OMEGA, DM_OPT_HELP, DM_OPT_OMIN, DM_OPT_OMAX,
       DM_OPT_HARM, DM_OPT_ODD, DM_OPT_HOUT, DM_OPT_TAIL,
       DM_OPT_AUTO_TAIL };


/* A built-in variant of generated/ssi_gen.h of that name. */
static int is_builtin(const char *name)
{
    int j;

    for (j = 0; j < ssi_model_count; ++j)
        if (ssi_models[j]->nsigma > 0 && strcmp(ssi_models[j]->name, name) == 0)
            return 1;
    return 0;
}

const char *ssi_dm_cli_model_arg(int argc, char **argv)
{
    const char *variant = NULL;
    int i;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--") == 0)
            break;
        if (strcmp(argv[i], "--model") == 0 && i + 1 < argc)
            return argv[i + 1];
        if (strncmp(argv[i], "--model=", 8) == 0)
            return argv[i] + 8;
        if (strcmp(argv[i], "--variant") == 0 && i + 1 < argc)
            variant = argv[i + 1];
        else if (strncmp(argv[i], "--variant=", 10) == 0)
            variant = argv[i] + 10;
    }
    /* --variant is an alias of --model: a name that is not a built-in
     * variant goes to the declared model of that name. */
    if (variant != NULL && !is_builtin(variant) && ssi_dm_find(variant) != NULL)
        return variant;
    return NULL;
}

const char *ssi_dm_cli_variant_alias(int argc, char **argv)
{
    const char *v = NULL;
    int i;

    for (i = 1; i < argc; ++i) {
        if (strcmp(argv[i], "--") == 0)
            break;
        if (strcmp(argv[i], "--variant") == 0 && i + 1 < argc)
            v = argv[i + 1];
        else if (strncmp(argv[i], "--variant=", 10) == 0)
            v = argv[i] + 10;
    }
    if (v == NULL || ssi_dm_find(v) == NULL)
        return NULL;
    for (i = 0; i < ssi_model_count; ++i)
        if (ssi_models[i] != NULL && strcmp(ssi_models[i]->name, v) == 0)
            return NULL;
    return v;
}

static void print_models(FILE *fp)
{
    int k;

    for (k = 0; k < ssi_dmodel_count; ++k)
        fprintf(fp, "%s%s", k ? ", " : "", ssi_dmodels[k]->base.name);
}

static void format_end(char *buf, size_t len, const ssi_dmodel *m, int ref, double v)
{
    char num[40];

    if (ref >= 0) {
        snprintf(buf, len, "%s", m->inputs[ref].name);
        return;
    }
    if (isinf(v)) {
        snprintf(buf, len, "%sinf", v < 0 ? "-" : "");
        return;
    }
    ssi_opt_format_double(num, sizeof num, v);
    snprintf(buf, len, "%s", num);
}

/* "[0, omega-theta)" etc. */
void ssi_dm_cli_format_range(char *buf, size_t len, const ssi_dmodel *m, int i)
{
    const ssi_input_spec *s = &m->inputs[i];
    char lo[64], hi[64];

    format_end(lo, sizeof lo, m, s->lo_ref, s->lo);
    format_end(hi, sizeof hi, m, s->hi_ref, s->hi);
    snprintf(buf, len, "%c%s, %s%c", s->lo_closed ? '[' : '(', lo, hi, s->hi_closed ? ']' : ')');
}

void ssi_dm_cli_range_text(const ssi_dmodel *m, const double *in, int i, char *buf,
                           size_t len)
{
    char range[160], lo[64], hi[64];
    double l, h;
    int lc, hc;

    ssi_dm_cli_format_range(range, sizeof range, m, i);
    if (in == NULL) {
        snprintf(buf, len, "%s", range);
        return;
    }
    ssi_dm_range(m, in, i, &l, &lc, &h, &hc);
    format_end(lo, sizeof lo, m, -1, l);
    format_end(hi, sizeof hi, m, -1, h);
    snprintf(buf, len, "%s (here %c%s, %s%c)", range, lc ? '[' : '(', lo, hi, hc ? ']' : ')');
}

static void usage(const ssi_dmodel *m, const ssi_dm_args *a, FILE *fp)
{
    int i;
    char range[160], def[40];

    if (a->x != NULL)
        a->x->usage(m, fp);
    else if (a->range)
        fprintf(fp, "Usage: ssi peak --model %s [--omega-min A] [--omega-max B] [--harmonics H [--odd]]\n"
                    "                [model options]\n"
                    "Peak ductility mu_e = max over Omega of |delta_e|/yield_e of every element of the\n"
                    "declared model %s (%s), from %s, by continuation over [A, B].\n\nOptions:\n"
                    "  --omega-min A, --omega-max B  the range, 0 < A < B (default %g, %g)\n"
                    "  --harmonics H               the true peak of the harmonic-balance orbit with\n"
                    "                              harmonics 0..H at every continuation point, refined\n"
                    "                              by golden section in Omega (to %g); adds the columns\n"
                    "                              top_harmonic, top_peak; integer in [1, %d], 1 = KB\n"
                    "  --odd                       with --harmonics: odd harmonics only\n"
                    "  --tail                      with --harmonics H: every HB solve takes the\n"
                    "                              slaved tail (docs/hb-tail.md); adds the column\n"
                    "                              tail_unsettled\n"
                    "  --auto-tail                 with --harmonics H: the tail only where the\n"
                    "                              order-H state is truncated\n"
                    "  --model NAME                one of: ", m->base.name, m->base.name,
                m->base.description, m->source, a->omin, a->omax, SSI_PEAK_HB_OMEGA_TOL,
                SSI_HB_H_MAX);
    else
        fprintf(fp, "Usage: ssi solve --model %s --omega W [model options]\n"
                    "Steady-state named outputs of the declared model %s (%s),\n"
                    "from %s.\n\nOptions:\n"
                    "  --omega W                   frequency ratio w/w_x, in (0, inf); required\n"
                    "  --harmonics H               harmonic balance with harmonics 0..H, integer in\n"
                    "                              [1, %d]; default 1, the KB solution (eq. (24))\n"
                    "  --odd                       odd harmonics only (half-wave symmetric response)\n"
                    "  --harmonics-out FILE        with --harmonics: the harmonic content as CSV\n"
                    "  --tail                      with --harmonics H: add the slaved tail, harmonics\n"
                    "                              H+1..min(2H+1, %d) (docs/hb-tail.md); column tail\n"
                    "  --auto-tail                 with --harmonics H: the tail only where the\n"
                    "                              order-H state is truncated (top_harmonic or\n"
                    "                              top_peak above 1e-3); column tail\n"
                    "  --model NAME                one of: ", m->base.name, m->base.name,
                m->base.description, m->source, SSI_HB_H_MAX, SSI_HB_H_MAX);
    print_models(fp);
    fputs("\n  -h, --help                  print this help and exit\n\nModel options:\n", fp);
    for (i = 0; i < m->n_in; ++i) {
        ssi_dm_cli_format_range(range, sizeof range, m, i);
        ssi_opt_format_double(def, sizeof def, m->inputs[i].def);
        fprintf(fp, "  --%-26s %s; default %s, in %s\n", m->inputs[i].name, m->inputs[i].doc, def, range);
    }
}

int ssi_dm_cli_parse_args(const ssi_dmodel *m, int argc, char **argv, ssi_dm_args *a, double *in)
{
    struct option opts[SSI_DM_NIN_MAX + SSI_DM_EXTRA_MAX + 10];
    const char *given[SSI_DM_NIN_MAX];
    int i, code, have_omega = 0, nx = 0;

    for (i = 0; i < m->n_in; ++i) {
        opts[i].name = m->inputs[i].name;
        opts[i].has_arg = required_argument;
        opts[i].flag = NULL;
        opts[i].val = DM_OPT_INPUT + i;
        given[i] = NULL;
    }
    opts[i++] = (struct option){"model", required_argument, NULL, DM_OPT_MODEL};
    opts[i++] = (struct option){"variant", required_argument, NULL, DM_OPT_MODEL};
    if (a->x != NULL) {
        for (nx = 0; nx < SSI_DM_EXTRA_MAX && a->x->opts[nx].name != NULL; ++nx)
            opts[i++] = a->x->opts[nx];
    } else if (a->range) {
        opts[i++] = (struct option){"omega-min", required_argument, NULL, DM_OPT_OMIN};
        opts[i++] = (struct option){"omega-max", required_argument, NULL, DM_OPT_OMAX};
        opts[i++] = (struct option){"harmonics", required_argument, NULL, DM_OPT_HARM};
        opts[i++] = (struct option){"odd", no_argument, NULL, DM_OPT_ODD};
        opts[i++] = (struct option){"tail", no_argument, NULL, DM_OPT_TAIL};
        opts[i++] = (struct option){"auto-tail", no_argument, NULL, DM_OPT_AUTO_TAIL};
    } else {
        opts[i++] = (struct option){"omega", required_argument, NULL, DM_OPT_OMEGA};
        opts[i++] = (struct option){"harmonics", required_argument, NULL, DM_OPT_HARM};
        opts[i++] = (struct option){"odd", no_argument, NULL, DM_OPT_ODD};
        opts[i++] = (struct option){"harmonics-out", required_argument, NULL, DM_OPT_HOUT};
        opts[i++] = (struct option){"tail", no_argument, NULL, DM_OPT_TAIL};
        opts[i++] = (struct option){"auto-tail", no_argument, NULL, DM_OPT_AUTO_TAIL};
    }
    opts[i++] = (struct option){"help", no_argument, NULL, DM_OPT_HELP};
    opts[i] = (struct option){NULL, 0, NULL, 0};
    ssi_dm_defaults(m, in);
    optind = 1;
    opterr = 0;
    while ((code = getopt_long(argc, argv, ":h", opts, NULL)) != -1) {
        if (code == 'h' || code == DM_OPT_HELP) {
            usage(m, a, stdout);
            return SSI_EXIT_OK;
        }
        if (code == DM_OPT_MODEL) {
            if (ssi_dm_find(optarg) != m) {
                ssi_opt_error("%s: invalid value '%s' for --model/--variant: model %s is "
                              "already selected", a->cmd, optarg, m->base.name);
                return SSI_EXIT_USAGE;
            }
            continue;
        }
        if (a->x != NULL && code >= SSI_DM_OPT_EXTRA && code < DM_OPT_MODEL) {
            int rc = a->x->handle(code, optarg, a->x->ctx);
            if (rc != 0)
                return rc;
            continue;
        }
        if (code == DM_OPT_OMEGA) {
            if (ssi_opt_number("omega", optarg, 0.0, 0, INFINITY, 0, &a->omega) != 0)
                return SSI_EXIT_USAGE;
            have_omega = 1;
            continue;
        }
        if (code == DM_OPT_HARM) {
            if (ssi_opt_integer("harmonics", optarg, 1, SSI_HB_H_MAX, &a->harmonics) != 0)
                return SSI_EXIT_USAGE;
            continue;
        }
        if (code == DM_OPT_ODD) {
            a->odd = 1;
            continue;
        }
        if (code == DM_OPT_TAIL || code == DM_OPT_AUTO_TAIL) {
            if (ssi_hb_opt_tail_mode(&a->tail, code == DM_OPT_TAIL ? SSI_HB_TAIL_ALL
                                                                    : SSI_HB_TAIL_AUTO) != 0)
                return SSI_EXIT_USAGE;
            continue;
        }
        if (code == DM_OPT_HOUT) {
            a->hout = optarg;
            continue;
        }
        if (code == DM_OPT_OMIN || code == DM_OPT_OMAX) {
            if (ssi_opt_number(code == DM_OPT_OMIN ? "omega-min" : "omega-max", optarg, 0.0, 0,
                               INFINITY, 0, code == DM_OPT_OMIN ? &a->omin : &a->omax) != 0)
                return SSI_EXIT_USAGE;
            continue;
        }
        if (code >= DM_OPT_INPUT && code < DM_OPT_INPUT + m->n_in) {
            const ssi_input_spec *s = &m->inputs[code - DM_OPT_INPUT];
            /* Fixed ends now; ends that name another input after all are read. */
            if (ssi_opt_number(s->name, optarg, s->lo_ref >= 0 ? -INFINITY : s->lo,
                               s->lo_ref >= 0 ? 0 : s->lo_closed,
                               s->hi_ref >= 0 ? INFINITY : s->hi,
                               s->hi_ref >= 0 ? 0 : s->hi_closed,
                               &in[code - DM_OPT_INPUT]) != 0)
                return SSI_EXIT_USAGE;
            given[code - DM_OPT_INPUT] = optarg;
            continue;
        }
        return ssi_opt_bad_getopt(a->cmd, code, argv, opts);
    }
    if (optind < argc) {
        ssi_opt_error("%s: unexpected argument '%s'", a->cmd, argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (a->x == NULL && !a->range && !have_omega) {
        ssi_opt_error("solve: --omega is required (a frequency ratio in (0, inf))");
        return SSI_EXIT_USAGE;
    }
    if (a->hout != NULL && a->harmonics < 2) {
        ssi_opt_error("--harmonics-out: needs --harmonics H with H in [2, %d]", SSI_HB_H_MAX);
        return SSI_EXIT_USAGE;
    }
    if (ssi_hb_opt_tail(a->harmonics, a->tail) != 0)
        return SSI_EXIT_USAGE;
    if (a->odd && a->harmonics < 2) {
        ssi_opt_error("--odd: needs --harmonics H with H in [2, %d]", SSI_HB_H_MAX);
        return SSI_EXIT_USAGE;
    }
    if (a->x == NULL && a->range && !(a->omin < a->omax)) {
        ssi_opt_error("--omega-max: invalid value %g: expected a number above --omega-min = %g",
                      a->omax, a->omin);
        return SSI_EXIT_USAGE;
    }
    if (a->given != NULL)
        for (i = 0; i < m->n_in; ++i)
            a->given[i] = given[i];
    {
        int bad = 0;
        if (ssi_dm_validate(m, in, &bad) != SSI_SUCCESS) {
            char range[200], val[40];

            ssi_dm_cli_range_text(m, in, bad, range, sizeof range);
            ssi_opt_format_double(val, sizeof val, in[bad]);
            ssi_opt_error("--%s: invalid value '%s': expected a number in %s",
                          m->inputs[bad].name, given[bad] ? given[bad] : val, range);
            return SSI_EXIT_USAGE;
        }
    }
    return -1;
}

/* The model, or NULL after a one-line error naming the valid ones. */
const ssi_dmodel *ssi_dm_cli_find(const char *name)
{
    const ssi_dmodel *m = ssi_dm_find(name);

    if (m == NULL) {
        fprintf(stderr, "ssi: --model: unknown model '%s'; expected one of: ", name);
        print_models(stderr);
        fputc('\n', stderr);
        return NULL;
    }
    if (m->base.nz > SSI_NZ_MAX) {
        ssi_opt_error("--model: '%s' has %d unknowns; this build solves at most %d", m->base.name,
                      m->base.nz, SSI_NZ_MAX);
        return NULL;
    }
    return m;
}

int ssi_dm_cli_parse(const ssi_dmodel *m, const char *cmd, int argc, char **argv,
                     const ssi_dm_extra *x, double *in)
{
    return ssi_dm_cli_parse_given(m, cmd, argc, argv, x, in, NULL);
}

int ssi_dm_cli_parse_given(const ssi_dmodel *m, const char *cmd, int argc, char **argv,
                           const ssi_dm_extra *x, double *in, const char **given)
{
    ssi_dm_args a = {cmd, 0, 0.0, 0.0, 0.0, 1, 0, NULL, x, given, 0};

    return ssi_dm_cli_parse_args(m, argc, argv, &a, in);
}

void ssi_dm_cli_model_names(FILE *fp)
{
    print_models(fp);
}
