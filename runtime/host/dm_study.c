/*
 * ssi host: `ssi study --model NAME` (issue 10): the parameter grid of
 * study.h over any inputs of a declared model, each case computed as
 * `ssi peak --model` (the peak ductility of every element) or `ssi
 * spectrum --model --grid` (the named outputs along the KB sweep), with
 * --harmonics H as those commands take it.  Cases run on all cores and are
 * written in case order (study_emit.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "declared_cli.h"
#include "dm_spectrum.h"
#include "dm_study.h"
#include "hb_commands.h"
#include "options.h"
#include "study.h"
#include "study_emit.h"
#include "study_opts.h"

typedef struct dy_args {
    const ssi_dmodel *m;
    int nvary;
    ssi_vary vary[SSI_STUDY_MAX_VARY];
    const char *vary_arg[SSI_STUDY_MAX_VARY];
    ssi_study st;
    double in[SSI_DM_NIN_MAX];   /* the fixed inputs (defaults or given)   */
    ssi_study_opts o;
} dy_args;

/* NAME=... of --vary: an input of the model, its values. */
static int parse_vary(dy_args *a, const char *arg)
{
    const ssi_dmodel *m = a->m;
    const char *eq = strchr(arg, '=');
    ssi_vary *v = &a->vary[a->nvary];
    char range[200];
    size_t nl;
    int i, id = -1;

    if (a->nvary >= SSI_STUDY_MAX_VARY) {
        ssi_opt_error("--vary: invalid value '%s': at most %d --vary options", arg,
                      SSI_STUDY_MAX_VARY);
        return SSI_EXIT_USAGE;
    }
    memset(v, 0, sizeof *v);
    nl = eq != NULL ? (size_t)(eq - arg) : 0;
    for (i = 0; i < m->n_in && nl > 0; i++)
        if (strlen(m->inputs[i].name) == nl && strncmp(m->inputs[i].name, arg, nl) == 0)
            id = i;
    if (id < 0 || nl >= sizeof v->name) {
        fprintf(stderr, "ssi: --vary: invalid value '%s': expected NAME=a:b:n or NAME=v1,v2,... "
                        "with NAME an input of model %s:", arg, m->base.name);
        for (i = 0; i < m->n_in; i++)
            fprintf(stderr, " %s", m->inputs[i].name);
        fputc('\n', stderr);
        return SSI_EXIT_USAGE;
    }
    v->input = id;
    memcpy(v->name, arg, nl);
    v->name[nl] = '\0';
    ssi_dm_cli_range_text(m, NULL, id, range, sizeof range);
    if (ssi_parse_vary_values("vary", arg, eq + 1, range, v) != 0)
        return SSI_EXIT_USAGE;
    a->vary_arg[a->nvary++] = arg;
    return 0;
}

static int dy_handle(int code, const char *arg, void *ctx)
{
    dy_args *a = (dy_args *)ctx;

    if (code == SSI_DM_OPT_EXTRA + SSI_STUDY_OPT_VARY)
        return parse_vary(a, arg);
    return ssi_study_opt(code - SSI_DM_OPT_EXTRA, arg, &a->o);
}

static void dy_usage(const ssi_dmodel *m, FILE *fp)
{
    fprintf(fp, "Usage: ssi study --model %s --vary NAME=a:b:n|NAME=v1,v2,... [--vary ...]\n"
                "                 [--what peak|spectrum] [--grid a:b:n] [--omega-min a]\n"
                "                 [--omega-max b] [--shard k/N] [--output FILE]\n"
                "                 [--allow-partial] [--harmonics H [--odd]] [model options]\n"
                "Parameter study of the declared model %s (%s), from %s:\n"
                "every combination of the --vary values (the last --vary varies fastest),\n"
                "computed on all cores and written in case order.  CSV columns:\n"
                "case,<varied names>, then for peak those of `ssi peak --model %s`, for\n"
                "spectrum those of `ssi spectrum --model %s --grid` (one row per frequency).\n\n"
                "Options:\n"
                "  --vary NAME=a:b:n           vary input NAME (any model option below) over\n"
                "                              n >= 2 values in [a, b] (up to %d --vary)\n"
                "  --vary NAME=v1,v2,...       ... or over the listed values\n"
                "  --what peak|spectrum        peak ductilities (default) or spectra\n"
                "  --grid a:b:n                spectrum frequencies, swept upward; required\n"
                "                              with --what spectrum\n"
                "  --omega-min a, --omega-max b  peak: the Omega range; default %g and %g\n"
                "  --shard k/N                 only cases c with c mod N = k-1 (1 <= k <= N)\n"
                "  --threads N                 threads, 1..1024 (default: all cores)\n"
                "  --window W                  cases computed ahead of the output, 1..1000000\n"
                "  --output FILE               CSV to FILE (default stdout '-')\n"
                "  --allow-partial             exit 0 even if some cases failed\n"
                "  --harmonics H               harmonic balance with harmonics 0..H, as `ssi\n"
                "                              peak/spectrum --harmonics`; integer in [1, %d]\n"
                "  --odd                       with --harmonics: odd harmonics only\n"
                "  --tail                      with --harmonics H: the slaved tail, as `ssi\n"
                "                              peak/spectrum --tail` (docs/hb-tail.md)\n"
                "  --auto-tail                 with --harmonics H: the tail only where the\n"
                "                              order-H state is truncated\n"
                "Exit status: 0 ok, 1 output error, 2 bad input, 3 a case did not converge.\n\n",
            m->base.name, m->base.name, m->base.description, m->source, m->base.name,
            m->base.name, SSI_STUDY_MAX_VARY, SSI_SPEC_OMEGA_MIN, SSI_SPEC_OMEGA_MAX,
            SSI_HB_H_MAX);
}

/* The inputs of case c: the fixed ones with the varied ones set. */
static void case_inputs(const dy_args *a, long c, double *in)
{
    double v[SSI_STUDY_MAX_VARY];
    int i;

    memcpy(in, a->in, sizeof a->in);
    ssi_study_values(&a->st, c, v);
    for (i = 0; i < a->st.nvary; i++)
        in[a->st.vary[i].input] = v[i];
}

/* Case c in range with finite constants p; else one line naming the
 * input, its value and range at this case, and -1. */
static int case_check(const dy_args *a, long c, ssi_real *p)
{
    double in[SSI_DM_NIN_MAX];
    char range[200], val[40];
    int bad = -1, i, varied = -1;

    case_inputs(a, c, in);
    if (ssi_dm_validate(a->m, in, &bad) == SSI_SUCCESS) {
        if (ssi_dm_constants(a->m, in, p, &bad) == SSI_SUCCESS)
            return 0;
        ssi_opt_error("study: case %ld of model %s gives a non-finite model constant (an "
                      "extreme combination of in-range inputs)", c, a->m->base.name);
        return -1;
    }
    for (i = 0; i < a->st.nvary; i++)
        if (a->st.vary[i].input == bad)
            varied = i;
    ssi_dm_cli_range_text(a->m, in, bad, range, sizeof range);
    ssi_opt_format_double(val, sizeof val, in[bad]);
    if (varied >= 0)
        ssi_opt_error("--vary: invalid value '%s': %s=%s (case %ld) is outside %s",
                      a->vary_arg[varied], a->m->inputs[bad].name, val, c, range);
    else
        ssi_opt_error("--%s: invalid value '%s': expected a number in %s (at case %ld of "
                      "the --vary grid)", a->m->inputs[bad].name, val, range, c);
    return -1;
}

/* Returns -1 to go on, else the exit status. */
static int parse_args(const ssi_dmodel *m, int argc, char **argv, dy_args *a)
{
    struct option opts[SSI_STUDY_NOPT + 1];
    const char *given[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    ssi_dm_extra x;
    long c;
    int rc, i;

    memset(a, 0, sizeof *a);
    a->m = m;
    ssi_study_opts_init(&a->o);
    ssi_study_init(&a->st);
    ssi_study_longopts(opts, SSI_DM_OPT_EXTRA);
    x.opts = opts;
    x.handle = dy_handle;
    x.ctx = a;
    x.usage = dy_usage;
    rc = ssi_dm_cli_parse_given(m, "study", argc, argv, &x, a->in, given);
    if (rc >= 0)
        return rc;
    for (i = 0; i < a->nvary; i++) {
        if (given[a->vary[i].input] != NULL) {
            ssi_opt_error("--vary: invalid value '%s': %s is also set by --%s", a->vary_arg[i],
                          a->vary[i].name, a->vary[i].name);
            return SSI_EXIT_USAGE;
        }
        if (ssi_study_add(&a->st, &a->vary[i], a->vary_arg[i], NULL) != 0)
            return SSI_EXIT_USAGE;
    }
    if (ssi_study_opts_check(&a->o) != 0)
        return SSI_EXIT_USAGE;
    if (a->o.what == SSI_STUDY_SPECTRUM && !a->o.have_grid) {
        ssi_opt_error("study: --what spectrum with --model %s needs --grid a:b:n (frequencies "
                      "swept upward)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    if (a->o.what == SSI_STUDY_PEAK && (m->base.ne < 1 || m->base.ne > SSI_PEAK_NE_MAX)) {
        ssi_opt_error("study: model %s has %d elements; --what peak handles 1 to %d",
                      m->base.name, m->base.ne, SSI_PEAK_NE_MAX);
        return SSI_EXIT_USAGE;
    }
    /* Every case is checked before anything is written (also those of
     * other shards, so that all shards agree on bad input). */
    for (c = 0; c < a->st.ncases; c++)
        if (case_check(a, c, p) != 0)
            return SSI_EXIT_USAGE;
    return -1;
}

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

typedef struct dy_ctx {
    const dy_args *a;
    ssi_spec_opts so;
    /* harmonic balance: truncated rows (peak: a case whose either maximum
     * is; grid: a point) out of all rows */
    ssi_study_tally *trunc;
} dy_ctx;

static int work_case(long j, char **buf, size_t *len, void *user)
{
    const dy_ctx *x = (const dy_ctx *)user;
    const dy_args *a = x->a;
    const long c = ssi_study_opts_case(&a->o, j);
    const int H = (int)a->o.harmonics;
    ssi_real p[SSI_DM_NP_MAX];
    double in[SSI_DM_NIN_MAX];
    FILE *fp;
    int rc, bad;

    *buf = NULL;
    *len = 0;
    fp = open_memstream(buf, len);
    if (fp == NULL)
        return SSI_ENONFINITE;
    case_inputs(a, c, in);
    /* checked up front */
    if (ssi_dm_constants(a->m, in, p, &bad) != SSI_SUCCESS) {
        fclose(fp);
        return SSI_EBADPARAM;
    }
    if (a->o.what == SSI_STUDY_PEAK) {
        int truncated = 0;

        put_key(fp, &a->st, c);
        rc = ssi_dm_peak_row(fp, a->m, p, &x->so, H, a->o.odd, a->o.tail, &truncated);
        ssi_study_tally_add(x->trunc, truncated, 1);
    } else {
        char *key = NULL;
        size_t klen = 0;
        FILE *kf = open_memstream(&key, &klen);
        ssi_hb_host w;
        ssi_dm_sweep_sum sum;

        memset(&w, 0, sizeof w);
        if (kf == NULL || (H > 1 && ssi_hb_host_alloc(&w) != 0)) {
            if (kf != NULL)
                fclose(kf);
            free(key);
            fclose(fp);
            return SSI_ENONFINITE;
        }
        put_key(kf, &a->st, c);
        fclose(kf);
        if (H > 1)
            w.tail = a->o.tail;
        ssi_dm_sweep(fp, key, a->m, p, &a->o.grid, H, a->o.odd, &w, &sum);
        ssi_study_tally_add(x->trunc, sum.truncated, a->o.grid.n);
        if (H > 1)
            ssi_hb_host_free(&w);
        free(key);
        rc = sum.failures > 0 ? sum.first : SSI_SUCCESS;
    }
    if (ferror(fp))
        rc = SSI_ENONFINITE;
    fclose(fp);
    return rc;
}

int ssi_dm_cmd_study(const char *name, int argc, char **argv)
{
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    dy_args *a;
    dy_ctx x;
    ssi_study_emit em;
    ssi_out out;
    long count;
    ssi_study_tally trunc = {0, 0};
    int rc, i;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    a = malloc(sizeof *a);
    if (a == NULL) {
        ssi_opt_error("study: out of memory");
        return SSI_EXIT_FAILURE;
    }
    rc = parse_args(m, argc, argv, a);
    if (rc >= 0) {
        free(a);
        return rc;
    }
    count = ssi_study_opts_count(&a->o, a->st.ncases);
    x.a = a;
    ssi_spec_opts_default(&x.so);
    x.so.omega_min = a->o.omega_min;
    x.so.omega_max = a->o.omega_max;
    if (ssi_out_open(&out, a->o.output) != 0) {
        free(a);
        return SSI_EXIT_FAILURE;
    }
    fputs("case,", out.fp);
    for (i = 0; i < a->st.nvary; i++)
        fprintf(out.fp, "%s,", a->st.vary[i].name);
    if (a->o.what == SSI_STUDY_PEAK)
        ssi_dm_peak_header(out.fp, m, (int)a->o.harmonics, a->o.tail);
    else
        ssi_dm_sweep_header(out.fp, m, (int)a->o.harmonics, a->o.tail);
    x.trunc = &trunc;
    rc = ssi_study_stream(count, (int)a->o.window, (int)a->o.threads, work_case, &x, out.fp, &em);
    if (a->o.harmonics > 1 && trunc.flagged > 0)
        ssi_hb_warn_truncation("study", trunc.flagged, trunc.rows,
                               a->o.what == SSI_STUDY_PEAK ? "cases' maxima" : "points");
    rc = ssi_study_finish(&out, rc, &em, a->o.allow_partial);
    free(a);
    return rc;
}
