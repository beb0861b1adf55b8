/*
 * ssi host: `ssi spectrum --model NAME --grid a:b:n` for any declared model
 * (issue 10): the KB steady state swept up the grid (the branch a slow
 * upward sweep follows, runtime/host/timehistory.h's KB sweep, which jumps
 * a fold to the lower branch), one row per frequency with the model's named
 * outputs; with --harmonics H each row is solved by harmonic balance from
 * that KB solution (hb_point.h's columns).
 */
#define _POSIX_C_SOURCE 200809L

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "declared_cli.h"
#include "dm_spectrum.h"
#include "hb_commands.h"
#include "hb_point.h"
#include "options.h"
#include "output.h"
#include "spectrum.h"
#include "timehistory.h"

enum { DS_GRID = SSI_DM_OPT_EXTRA, DS_OUTPUT, DS_PARTIAL, DS_HARM, DS_ODD };

typedef struct ds_args {
    int have_grid;
    ssi_grid grid;
    const char *output;
    int allow_partial;
    long harmonics;
    int odd;
} ds_args;

static int ds_handle(int code, const char *arg, void *ctx)
{
    ds_args *a = (ds_args *)ctx;

    switch (code) {
    case DS_GRID:
        if (ssi_parse_grid("grid", arg, &a->grid) != 0)
            return SSI_EXIT_USAGE;
        a->have_grid = 1;
        return 0;
    case DS_OUTPUT:
        if (arg[0] == '\0') {
            ssi_opt_error("--output: invalid value '': expected a file name or '-'");
            return SSI_EXIT_USAGE;
        }
        a->output = arg;
        return 0;
    case DS_PARTIAL:
        a->allow_partial = 1;
        return 0;
    case DS_HARM:
        return ssi_hb_opt_harmonics(arg, &a->harmonics) != 0 ? SSI_EXIT_USAGE : 0;
    case DS_ODD:
        a->odd = 1;
        return 0;
    default:
        return SSI_EXIT_USAGE;
    }
}

static void ds_usage(const ssi_dmodel *m, FILE *fp)
{
    fprintf(fp, "Usage: ssi spectrum --model %s --grid a:b:n [options] [model options]\n"
                "Steady states of the declared model %s (%s),\nfrom %s, swept up the "
                "grid (KB, eq. (24); a fold is jumped to the lower branch):\n"
                "one row per frequency, columns omega,<named outputs>,status.\n\n"
                "Options:\n"
                "  --grid a:b:n                frequencies a + k (b - a)/(n - 1); required\n"
                "  --harmonics H               each row by harmonic balance with harmonics\n"
                "                              0..H from its KB solution (the columns of\n"
                "                              `ssi solve --harmonics`); integer in [1, 31]\n"
                "  --odd                       with --harmonics: odd harmonics only\n"
                "  --output FILE               CSV to FILE (default stdout '-')\n"
                "  --allow-partial             exit 0 even if some point failed\n"
                "Exit status: 0 ok, 1 output error, 2 bad input, 3 a point failed.\n\n",
            m->base.name, m->base.name, m->base.description, m->source);
}

void ssi_dm_sweep_header(FILE *fp, const ssi_dmodel *m, int H)
{
    int i;

    if (H > 1) {
        ssi_hb_csv_header(fp, m);
        return;
    }
    fputs("omega", fp);
    for (i = 0; i < m->nout; i++)
        fprintf(fp, ",%s", m->outputs[i].name);
    fputs(",status\n", fp);
}

int ssi_dm_sweep(FILE *fp, const char *key, const ssi_dmodel *m, const ssi_real *p,
                 const ssi_grid *g, int H, int odd, ssi_hb_host *w, ssi_dm_sweep_sum *sum)
{
    ssi_real out[SSI_DM_NOUT_MAX];
    ssi_th_kb kb;
    long k;
    int i, st;

    sum->failures = 0;
    sum->first = SSI_SUCCESS;
    sum->wfail = NAN;
    st = ssi_th_kb_start(&kb, &m->base, p, ssi_grid_value(g, 0) < 0.05
                                               ? ssi_grid_value(g, 0) : 0.05);
    for (k = 0; k < g->n; k++) {
        const double omega = ssi_grid_value(g, k);
        int pst = st;

        fputs(key, fp);
        if (pst == SSI_SUCCESS)
            pst = ssi_th_kb_advance(&kb, omega, NULL);
        if (H > 1) {
            ssi_hb_point r;

            ssi_hb_point_start(&r, m, H, odd, omega, pst);
            if (pst == SSI_SUCCESS)
                pst = ssi_hb_point_solve(w, m, p, omega, kb.z, H, odd, &r);
            ssi_hb_csv_row(fp, &r);
        } else {
            char buf[40];

            ssi_opt_format_double(buf, sizeof buf, omega);
            fputs(buf, fp);
            if (pst == SSI_SUCCESS) {
                ssi_dm_outputs(m, kb.z, p, out);
                for (i = 0; i < m->nout; i++)
                    if (!isfinite(out[i]))
                        pst = SSI_ENONFINITE;
            }
            for (i = 0; i < m->nout; i++) {
                fputc(',', fp);
                if (pst == SSI_SUCCESS)
                    ssi_csv_num(fp, out[i]);
            }
            fprintf(fp, ",%s\n", ssi_status_name(pst));
        }
        if (pst != SSI_SUCCESS && sum->failures++ == 0) {
            sum->first = pst;
            sum->wfail = omega;
        }
    }
    return ferror(fp);
}

int ssi_dm_cmd_spectrum(const char *name, int argc, char **argv)
{
    static const struct option opts[] = {
        {"grid", required_argument, NULL, DS_GRID},
        {"output", required_argument, NULL, DS_OUTPUT},
        {"allow-partial", no_argument, NULL, DS_PARTIAL},
        {"harmonics", required_argument, NULL, DS_HARM},
        {"odd", no_argument, NULL, DS_ODD},
        {NULL, 0, NULL, 0}};
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    ds_args a;
    ssi_dm_extra x;
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    ssi_hb_host w;
    ssi_dm_sweep_sum sum;
    ssi_out o;
    int rc, bad;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    memset(&a, 0, sizeof a);
    a.output = "-";
    a.harmonics = 1;
    x.opts = opts;
    x.handle = ds_handle;
    x.ctx = &a;
    x.usage = ds_usage;
    rc = ssi_dm_cli_parse(m, "spectrum", argc, argv, &x, in);
    if (rc >= 0)
        return rc;
    if (!a.have_grid) {
        ssi_opt_error("spectrum: --model %s needs --grid a:b:n (frequencies swept upward)",
                      m->base.name);
        return SSI_EXIT_USAGE;
    }
    if (ssi_hb_opt_check("spectrum", a.harmonics, a.odd) != 0)
        return SSI_EXIT_USAGE;
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        ssi_opt_error("spectrum: the inputs of model %s give a non-finite model constant "
                      "(an extreme combination of in-range inputs)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    if (a.harmonics > 1 && ssi_hb_host_alloc(&w) != 0) {
        ssi_opt_error("spectrum: out of memory for the harmonic-balance workspace");
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_open(&o, a.output) != 0) {
        if (a.harmonics > 1)
            ssi_hb_host_free(&w);
        return SSI_EXIT_FAILURE;
    }
    ssi_dm_sweep_header(o.fp, m, (int)a.harmonics);
    ssi_dm_sweep(o.fp, "", m, p, &a.grid, (int)a.harmonics, a.odd, &w, &sum);
    if (a.harmonics > 1)
        ssi_hb_host_free(&w);
    if (ferror(o.fp)) {
        ssi_out_fail(&o);
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_commit(&o) != 0)
        return SSI_EXIT_FAILURE;
    if (sum.failures > 0) {
        ssi_opt_error("spectrum: %d of %ld points failed (first: %s at omega %.10g)%s",
                      sum.failures, a.grid.n, ssi_status_name(sum.first), sum.wfail,
                      a.allow_partial ? "" : "; see the status column");
        return a.allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
