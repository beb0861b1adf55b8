/*
 * ssi host: `ssi spectrum --model NAME` for any declared model.  Without
 * --grid: the continuation spectrum (issue 11), by pseudo-arclength
 * continuation of the KB equations (spectrum.h) or, with --harmonics H, of
 * the harmonic equations (hb_cont.h), with the folds located and the
 * branch and kind columns of the legacy `ssi spectrum`.  With --grid a:b:n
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
#include "hb_cont.h"
#include "hb_point.h"
#include "options.h"
#include "output.h"
#include "spectrum.h"
#include "timehistory.h"

enum { DS_GRID = SSI_DM_OPT_EXTRA, DS_OUTPUT, DS_PARTIAL, DS_HARM, DS_ODD, DS_TAIL, DS_AUTO_TAIL,
       DS_WMIN, DS_WMAX };

typedef struct ds_args {
    int have_grid;
    ssi_grid grid;
    const char *grid_arg, *omin_arg, *omax_arg;
    double omega_min, omega_max;
    const char *output;
    int allow_partial;
    long harmonics;
    int odd;
    int tail;
} ds_args;

static int ds_handle(int code, const char *arg, void *ctx)
{
    ds_args *a = (ds_args *)ctx;

    switch (code) {
    case DS_GRID:
        if (ssi_parse_grid("grid", arg, &a->grid) != 0)
            return SSI_EXIT_USAGE;
        a->have_grid = 1;
        a->grid_arg = arg;
        return 0;
    case DS_WMIN:
        a->omin_arg = arg;
        return ssi_opt_number("omega-min", arg, 0.0, 0, INFINITY, 0, &a->omega_min) != 0
                   ? SSI_EXIT_USAGE : 0;
    case DS_WMAX:
        a->omax_arg = arg;
        return ssi_opt_number("omega-max", arg, 0.0, 0, INFINITY, 0, &a->omega_max) != 0
                   ? SSI_EXIT_USAGE : 0;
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
    case DS_TAIL:
    case DS_AUTO_TAIL:
        return ssi_hb_opt_tail_mode(&a->tail, code == DS_TAIL ? SSI_HB_TAIL_ALL
                                                              : SSI_HB_TAIL_AUTO) != 0
                   ? SSI_EXIT_USAGE : 0;
    default:
        return SSI_EXIT_USAGE;
    }
}

static void ds_usage(const ssi_dmodel *m, FILE *fp)
{
    fprintf(fp, "Usage: ssi spectrum --model %s [--grid a:b:n | --omega-min a --omega-max b]\n"
                "                    [options] [model options]\n"
                "Steady states of the declared model %s (%s),\nfrom %s.\n"
                "Without --grid: pseudo-arclength continuation in Omega (KB, eq. (24), or\n"
                "with --harmonics the harmonic equations), folds located: columns\n"
                "omega,<named outputs>,stable,status,branch,kind (KB; stable from the slow\n"
                "flow) or those of `ssi solve --harmonics` plus branch,kind.\n"
                "With --grid: swept up the grid (KB; a fold is jumped to the lower\n"
                "branch), one row per frequency, columns omega,<named outputs>,status.\n\n"
                "Options:\n"
                "  --grid a:b:n                frequencies a + k (b - a)/(n - 1)\n"
                "  --omega-min a               continuation from a, in (0, inf); default 0.05\n"
                "  --omega-max b               continuation to b, in (a, inf); default 3\n"
                "  --harmonics H               harmonic balance with harmonics 0..H: the\n"
                "                              continuation of its equations, or each grid\n"
                "                              row from its KB solution; integer in [1, " SSI_HB_H_MAX_S "]\n"
                "  --odd                       with --harmonics: odd harmonics only\n"
                "  --tail                      with --harmonics H: each row takes the slaved\n"
                "                              tail, harmonics H+1..min(2H+1, " SSI_HB_H_MAX_S ")\n"
                "                              (docs/hb-tail.md; the continuation itself is\n"
                "                              of the order-H equations); column tail\n"
                "  --auto-tail                 with --harmonics H: the tail only at rows whose\n"
                "                              order-H state is truncated; column tail\n"
                "  --output FILE               CSV to FILE (default stdout '-')\n"
                "  --allow-partial             exit 0 even if some point failed\n"
                "Exit status: 0 ok, 1 output error, 2 bad input, 3 a point failed.\n\n",
            m->base.name, m->base.name, m->base.description, m->source);
}

void ssi_dm_sweep_header(FILE *fp, const ssi_dmodel *m, int H, int tail)
{
    int i;

    if (H > 1) {
        ssi_hb_csv_header(fp, m, tail);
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
    sum->truncated = 0;
    sum->unsettled = 0;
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
            r.tail = w->tail;
            if (pst == SSI_SUCCESS)
                pst = ssi_hb_point_solve(w, m, p, omega, kb.z, H, odd, &r);
            ssi_hb_csv_row(fp, &r);
            sum->truncated += pst == SSI_SUCCESS && ssi_hb_point_truncated(&r);
            sum->unsettled += pst == SSI_SUCCESS && ssi_hb_point_unsettled(&r);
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

/* ---- the continuation spectrum ------------------------------------------ */

struct cont_out {
    FILE *fp;
    const ssi_dmodel *m;
    const ssi_real *p;
    ssi_hb_spec *hb;         /* HB rows (hb_commands.h) when non-NULL       */
    int branch;              /* of the last point, for a failure row        */
};

/* KB rows: omega,<named outputs>,stable,status,branch,kind. */
static int kb_row(const ssi_spec_row *r, void *user)
{
    struct cont_out *c = (struct cont_out *)user;
    ssi_real z[SSI_NZ_MAX], out[SSI_DM_NOUT_MAX];
    char buf[40];
    int i, ok = r->status == SSI_SUCCESS;

    for (i = 0; i < r->nz && i < SSI_NZ_MAX; i++)
        z[i] = (ssi_real)r->z[i];
    if (ok)
        ssi_dm_outputs(c->m, z, c->p, out);
    ssi_opt_format_double(buf, sizeof buf, r->omega);
    fputs(buf, c->fp);
    for (i = 0; i < c->m->nout; i++) {
        fputc(',', c->fp);
        if (ok)
            ssi_csv_num(c->fp, out[i]);
    }
    fputc(',', c->fp);
    if (ok && r->stable >= 0)
        fprintf(c->fp, "%d", r->stable);
    fprintf(c->fp, ",%s,%d,%s\n", ssi_status_name(r->status), r->branch,
            ok ? ssi_spec_kind_name(r->kind) : "");
    return ferror(c->fp) ? 1 : 0;
}

static int hb_row(const ssi_hb_cont *hc, const ssi_pac_pt *pt, const ssi_hb_point *r,
                  void *user)
{
    struct cont_out *c = (struct cont_out *)user;

    (void)hc;
    if (pt != NULL)
        c->branch = pt->branch;
    return ssi_hb_spec_put(c->hb, r, pt != NULL, c->branch,
                           pt != NULL ? pt->kind : SSI_CONT_REGULAR);
}

static int cont_spectrum(const ssi_dmodel *m, const ssi_real *p, const ds_args *a)
{
    ssi_spec_opts so;
    ssi_spec_summary sum;
    ssi_hb_spec hb;
    struct cont_out c;
    ssi_out o;
    int i, rc;

    ssi_spec_opts_default(&so);
    so.omega_min = a->omega_min;
    so.omega_max = a->omega_max;
    if (ssi_out_open(&o, a->output) != 0)
        return SSI_EXIT_FAILURE;
    c.fp = o.fp;
    c.m = m;
    c.p = p;
    c.hb = NULL;
    c.branch = 0;
    if (a->harmonics > 1) {
        if (ssi_hb_spec_open(&hb, o.fp, m, p, (int)a->harmonics, a->odd,
                             SSI_CSV_BRANCH | SSI_CSV_KIND) != 0) {
            ssi_out_abort(&o);
            ssi_opt_error("spectrum: out of memory for the harmonic-balance workspace");
            return SSI_EXIT_FAILURE;
        }
        c.hb = &hb;
        hb.w.tail = a->tail;
        ssi_hb_spec_header(&hb);
        rc = ssi_hb_cont_run(&hb.w, m, p, (int)a->harmonics, a->odd, &so, 1, hb_row, &c, &sum);
        ssi_hb_spec_close(&hb);
    } else {
        fputs("omega", o.fp);
        for (i = 0; i < m->nout; i++)
            fprintf(o.fp, ",%s", m->outputs[i].name);
        fputs(",stable,status,branch,kind\n", o.fp);
        rc = ssi_spectrum_cont(&m->base, p, &so, NULL, kb_row, &c, &sum);
    }
    if (rc == SSI_CONTINUE || ferror(o.fp)) {
        ssi_out_fail(&o);
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_commit(&o) != 0)
        return SSI_EXIT_FAILURE;
    if (sum.failures > 0) {
        ssi_opt_error("spectrum: the continuation of model %s stopped at omega %.10g (%s)%s",
                      m->base.name, isfinite(sum.omega_reached) ? sum.omega_reached
                                                                : a->omega_min,
                      ssi_status_name(sum.status),
                      a->allow_partial ? "" : "; see the status column");
        return a->allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    if (c.hb != NULL && hb.truncated > 0)
        ssi_hb_warn_truncation("spectrum", hb.truncated, sum.points, "points");
    if (c.hb != NULL && hb.unsettled > 0)
        ssi_hb_warn_unsettled("spectrum", hb.unsettled, sum.points);
    return SSI_EXIT_OK;
}

int ssi_dm_cmd_spectrum(const char *name, int argc, char **argv)
{
    static const struct option opts[] = {
        {"grid", required_argument, NULL, DS_GRID},
        {"output", required_argument, NULL, DS_OUTPUT},
        {"allow-partial", no_argument, NULL, DS_PARTIAL},
        {"harmonics", required_argument, NULL, DS_HARM},
        {"odd", no_argument, NULL, DS_ODD},
        {"tail", no_argument, NULL, DS_TAIL},
        {"auto-tail", no_argument, NULL, DS_AUTO_TAIL},
        {"omega-min", required_argument, NULL, DS_WMIN},
        {"omega-max", required_argument, NULL, DS_WMAX},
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
    a.omega_min = SSI_SPEC_OMEGA_MIN;
    a.omega_max = SSI_SPEC_OMEGA_MAX;
    x.opts = opts;
    x.handle = ds_handle;
    x.ctx = &a;
    x.usage = ds_usage;
    rc = ssi_dm_cli_parse(m, "spectrum", argc, argv, &x, in);
    if (rc >= 0)
        return rc;
    if (ssi_hb_opt_check("spectrum", a.harmonics, a.odd) != 0 ||
        ssi_spec_check_range(a.have_grid, a.grid_arg, a.omin_arg, a.omax_arg, a.omega_min,
                             a.omega_max) != SSI_EXIT_OK)
        return SSI_EXIT_USAGE;
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        ssi_opt_error("spectrum: the inputs of model %s give a non-finite model constant "
                      "(an extreme combination of in-range inputs)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    if (ssi_hb_opt_tail(a.harmonics, a.tail) != 0)
        return SSI_EXIT_USAGE;
    if (!a.have_grid)
        return cont_spectrum(m, p, &a);
    if (a.harmonics > 1 && ssi_hb_host_alloc(&w) != 0) {
        ssi_opt_error("spectrum: out of memory for the harmonic-balance workspace");
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_open(&o, a.output) != 0) {
        if (a.harmonics > 1)
            ssi_hb_host_free(&w);
        return SSI_EXIT_FAILURE;
    }
    w.tail = a.tail;
    ssi_dm_sweep_header(o.fp, m, (int)a.harmonics, a.tail);
    ssi_dm_sweep(o.fp, "", m, p, &a.grid, (int)a.harmonics, a.odd, &w, &sum);
    if (a.harmonics > 1)
        ssi_hb_host_free(&w);
    if (ferror(o.fp)) {
        ssi_out_fail(&o);
        return SSI_EXIT_FAILURE;
    }
    if (ssi_out_commit(&o) != 0)
        return SSI_EXIT_FAILURE;
    if (sum.truncated > 0)
        ssi_hb_warn_truncation("spectrum", sum.truncated, a.grid.n, "points");
    if (sum.unsettled > 0)
        ssi_hb_warn_unsettled("spectrum", sum.unsettled, a.grid.n);
    if (sum.failures > 0) {
        ssi_opt_error("spectrum: %d of %ld points failed (first: %s at omega %.10g)%s",
                      sum.failures, a.grid.n, ssi_status_name(sum.first), sum.wfail,
                      a.allow_partial ? "" : "; see the status column");
        return a.allow_partial ? SSI_EXIT_OK : SSI_EXIT_NOCONV;
    }
    return SSI_EXIT_OK;
}
