/*
 * ssi host: `ssi figures --model NAME` (issue 10): the figures of any
 * declared model, from what the model file provides.  Every panel states
 * what it needs (outputs of a kind, an input it varies, elements); a model
 * that lacks it gets the panel skipped with the reason in index.html and
 * on stderr.  Spectra are the continuation curves of the named outputs
 * (all branches), ductility panels the peak ductility of every element
 * (spectrum.h's refined maximum, as `ssi peak --model`) against an input.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "declared_cli.h"
#include "dm_figures.h"
#include "fig_plot.h"
#include "options.h"
#include "output.h"
#include "spectrum.h"


/* Inputs a ductility panel sweeps, with the paper's ranges (Figs 5, 8 for
 * omega-theta; the conclusions' G_a and alpha; Table 1's soils). */
typedef struct sweep_spec {
    const char *input;
    double lo, hi;
    const char *xlabel;
} sweep_spec;

static const sweep_spec sweeps[] = {
    {"omega-theta", 0.5, 2.0, "Ω_θ = ω_θ/ω_x"},
    {"ga", 0.25, 2.5, "G_a = ü_g/(δ_y ω_x^2)"},
    {"alpha", 0.0, 1.0, "α, post-yield stiffness ratio"},
    {"chi", 3.0, 100.0, "χ = 2π V_s/(h_1 ω_x)"},
};
#define NSWEEPS ((int)(sizeof sweeps / sizeof sweeps[0]))

typedef struct dfig {
    const ssi_dmodel *m;
    char name[64];        /* m's name with '-' for '_' (gnuplot reads _ as
                             a subscript; the CLI takes both)            */
    const double *in;
    const ssi_figures_opts *o;
    ssi_figures_stats *st;
    ssi_plot *pl;
} dfig;

static int input_index(const ssi_dmodel *m, const char *name)
{
    int i;

    for (i = 0; i < m->n_in; i++)
        if (strcmp(m->inputs[i].name, name) == 0)
            return i;
    return -1;
}

/* The named outputs of kind (all when kind < 0) into idx; how many. */
static int outputs_of(const ssi_dmodel *m, int kind, int *idx)
{
    int i, n = 0;

    for (i = 0; i < m->nout; i++)
        if (kind < 0 || m->outputs[i].kind == kind)
            idx[n++] = i;
    return n;
}

/* in with input i set to v, validated, and its constants; 0 or -1. */
static int inputs_at(const dfig *x, int i, double v, double *in, ssi_real *p)
{
    int bad;

    memcpy(in, x->in, (size_t)x->m->n_in * sizeof *in);
    if (i >= 0)
        in[i] = v;
    return ssi_dm_validate(x->m, in, &bad) == SSI_SUCCESS &&
                   ssi_dm_constants(x->m, in, p, &bad) == SSI_SUCCESS
               ? 0
               : -1;
}

/* ---- spectra ---------------------------------------------------------------- */

struct spec_rows {
    const dfig *x;
    long written;         /* converged rows written                     */
    const ssi_real *p;
    FILE *fp;
    int curve;
    const char *label;
    const int *cols;
    int ncols;
};

static int spec_row(const ssi_spec_row *r, void *user)
{
    struct spec_rows *w = (struct spec_rows *)user;
    ssi_real out[SSI_DM_NOUT_MAX];
    int k;

    if (r->status != SSI_SUCCESS) {
        ++w->x->st->failures;
        return 0;
    }
    ssi_dm_outputs(w->x->m, r->z, w->p, out);
    fprintf(w->fp, "%d,%s,", w->curve, w->label);
    ssi_csv_num(w->fp, r->omega);
    for (k = 0; k < w->ncols; k++) {
        fputc(',', w->fp);
        ssi_csv_num(w->fp, out[w->cols[k]]);
    }
    fprintf(w->fp, ",%d\n", r->stable);
    ++w->x->st->points;
    ++w->written;
    return ferror(w->fp) ? 1 : 0;
}

/* The continuation spectrum of the outputs cols at constants p as curve
 * `curve` of fp; a stopped continuation keeps the points reached.
 * Returns the rows written. */
static long spectrum_curve(const dfig *x, const ssi_real *p, FILE *fp, int curve,
                           const char *label, const int *cols, int ncols)
{
    struct spec_rows w = {x, 0, p, fp, curve, label, cols, ncols};
    ssi_spec_opts so;
    ssi_spec_summary sum;
    int st;

    ssi_spec_opts_default(&so);
    so.omega_min = x->o->omega_min;
    so.omega_max = x->o->omega_max;
    st = ssi_spectrum_cont(&x->m->base, p, &so, NULL, spec_row, &w, &sum);
    ++x->st->spectra;
    if (st != SSI_SUCCESS && !x->o->quiet)
        fprintf(stderr, "ssi: figures: spectrum '%s': %s (%d points kept)\n", label,
                ssi_strerror(st), sum.points - sum.failures);
    if (st != SSI_SUCCESS && sum.failures == 0)
        ++x->st->failures;
    return w.written;
}

/* After the CSV of panel id: nothing to draw is a skipped panel (gnuplot
 * fails on an empty plot), not a failed set.  1 if skipped. */
static int skip_empty(dfig *x, const char *id, long rows)
{
    if (rows > 0)
        return 0;
    ssi_plot_skip(x->pl, id, "no point converged (see the failures above)", x->o->quiet);
    return 1;
}

/* "curve,label,[<input>,]omega,<outputs cols>,stable" */
static void spec_header(FILE *fp, const ssi_dmodel *m, const char *input, const int *cols,
                        int ncols)
{
    int k;

    fputs("curve,label,", fp);
    if (input != NULL)
        fprintf(fp, "%s,", input);
    fputs("omega", fp);
    for (k = 0; k < ncols; k++)
        fprintf(fp, ",%s", m->outputs[cols[k]].name);
    fputs(",stable\n", fp);
}

/* Panel ID: every output of kind against Omega at the base inputs. */
static void panel_outputs(dfig *x, const char *id, int kind, const char *what,
                          const char *ylabel)
{
    const ssi_dmodel *m = x->m;
    int cols[SSI_DM_NOUT_MAX], n = outputs_of(m, kind, cols), k;
    ssi_plot_line l[SSI_DM_NOUT_MAX];
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    char reason[200], title[200], cap[512];
    ssi_out out;
    long rows;

    if (n == 0) {
        snprintf(reason, sizeof reason, "model %s declares no %s outputs", m->base.name, what);
        ssi_plot_skip(x->pl, id, reason, x->o->quiet);
        return;
    }
    if (ssi_plot_failed(x->pl) || inputs_at(x, -1, 0.0, in, p) != 0 ||
        ssi_plot_csv(x->pl, id, &out) != 0) {
        ssi_plot_fail(x->pl);
        return;
    }
    spec_header(out.fp, m, NULL, cols, n);
    rows = spectrum_curve(x, p, out.fp, 0, "base", cols, n);
    if (ssi_out_commit(&out) != 0) {
        ssi_plot_fail(x->pl);
        return;
    }
    if (skip_empty(x, id, rows))
        return;
    for (k = 0; k < n; k++) {
        memset(&l[k], 0, sizeof l[k]);
        l[k].series = 0;
        l[k].col_x = 3;
        l[k].col_y = 4 + k;
        snprintf(l[k].key, sizeof l[k].key, "%s", m->outputs[cols[k]].name);
        l[k].color = k;
        l[k].dash = k / SSI_PLOT_NCOLORS;
    }
    snprintf(title, sizeof title, "Model %s: %s outputs", x->name, what);
    snprintf(cap, sizeof cap, "The %s outputs of model <code>%s</code> at the inputs above "
                              "against &Omega;: %d continuation curve(s).", what, m->base.name, n);
    ssi_plot_panel(x->pl, id, NULL, title, "Ω = ω/ω_x", ylabel, x->o->omega_min, x->o->omega_max, l, n,
                   cap);
}

/* Families of ductility spectra, one curve per value of an input: the four
 * soils of Table 1 (Figures 4 and 11) and the eccentricities of Figures 6
 * and 7 (ebar = 0.1, 0.2, 0.3 there, with omega-theta = 1). */
typedef struct family_spec {
    const char *input;     /* the input varied                          */
    const char *id;        /* panel id prefix and CSV name              */
    const char *key;       /* its symbol in the plot keys (UTF-8)       */
    const char *html;      /* and in the captions (HTML)                */
    const char *what;      /* what it is, for a skipped panel           */
    int n;
    double v[4];
} family_spec;

static const family_spec families[] = {
    {"chi", "soil", "χ", "&chi;", "the soil stiffness", 4, {100.0, 10.0, 5.0, 3.0}},
    {"ebar", "eccentricity", "ē", "&emacr;", "the stiffness eccentricity", 3, {0.1, 0.2, 0.3, 0.0}},
};
#define NFAMILIES ((int)(sizeof families / sizeof families[0]))

/* Panels <id>-<output>: each ductility output against Omega for every value
 * of the family's input (one continuation per value, shared by the
 * panels). */
static void panels_family(dfig *x, const family_spec *f)
{
    const ssi_dmodel *m = x->m;
    int cols[SSI_DM_NOUT_MAX], n = outputs_of(m, SSI_OUT_DUCTILITY, cols), iv, k, s;
    char id[64], reason[200], title[200], cap[512], label[48], vals[80] = "";
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    ssi_plot_line l[4];
    ssi_out out;
    long rows = 0;

    iv = input_index(m, f->input);
    if (n == 0 || iv < 0) {
        if (n == 0)
            snprintf(reason, sizeof reason, "model %s declares no ductility outputs", m->base.name);
        else
            snprintf(reason, sizeof reason, "model %s has no input %s (%s this panel varies)",
                     m->base.name, f->input, f->what);
        ssi_plot_skip(x->pl, f->id, reason, x->o->quiet);
        return;
    }
    if (ssi_plot_failed(x->pl) || ssi_plot_csv(x->pl, f->id, &out) != 0) {
        ssi_plot_fail(x->pl);
        return;
    }
    spec_header(out.fp, m, f->input, cols, n);
    for (s = 0; s < f->n; s++) {
        /* label, then the input's column */
        snprintf(label, sizeof label, "%s=%g,%g", f->input, f->v[s], f->v[s]);
        if (inputs_at(x, iv, f->v[s], in, p) == 0)
            rows += spectrum_curve(x, p, out.fp, s, label, cols, n);
        snprintf(vals + strlen(vals), sizeof vals - strlen(vals), "%s%g",
                 s == 0 ? "" : s == f->n - 1 ? " and " : ", ", f->v[s]);
    }
    if (ssi_out_commit(&out) != 0) {
        ssi_plot_fail(x->pl);
        return;
    }
    if (skip_empty(x, f->id, rows))
        return;
    for (k = 0; k < n; k++) {
        for (s = 0; s < f->n; s++) {
            memset(&l[s], 0, sizeof l[s]);
            l[s].series = s;
            l[s].col_x = 4;
            l[s].col_y = 5 + k;
            snprintf(l[s].key, sizeof l[s].key, "%s = %g", f->key, f->v[s]);
            l[s].color = s;
        }
        snprintf(id, sizeof id, "%s-%s", f->id, m->outputs[cols[k]].name);
        snprintf(title, sizeof title, "Model %s: %s for %d values of %s", x->name,
                 m->outputs[cols[k]].name, f->n, f->input);
        snprintf(cap, sizeof cap, "<code>%s</code> (%s) against &Omega; for %s = %s (data: %s.csv).",
                 m->outputs[cols[k]].name, m->outputs[cols[k]].doc, f->html, vals, f->id);
        if (ssi_plot_panel(x->pl, id, f->id, title, "Ω = ω/ω_x", "ductility |δ_e|/δ_y",
                           x->o->omega_min, x->o->omega_max, l, f->n, cap) != 0)
            return;
    }
}

/* ---- peak ductility against an input ------------------------------------- */

static void panel_sweep(dfig *x, const sweep_spec *sw)
{
    const ssi_dmodel *m = x->m;
    const int ne = m->base.ne, npts = x->o->ot_points;
    const int i = input_index(m, sw->input);
    char id[64], reason[200], title[200], cap[512];
    ssi_plot_line l[SSI_PEAK_NE_MAX];
    ssi_spec_opts so;
    ssi_out out;
    int k, e, drawn = 0;

    snprintf(id, sizeof id, "ductility-%s", sw->input);
    if (i < 0 || ne < 1 || ne > SSI_PEAK_NE_MAX) {
        if (i < 0)
            snprintf(reason, sizeof reason, "model %s has no input %s (what this panel varies)",
                     m->base.name, sw->input);
        else
            snprintf(reason, sizeof reason, "model %s has %d elements; peak ductility handles "
                                            "1 to %d", m->base.name, ne, SSI_PEAK_NE_MAX);
        ssi_plot_skip(x->pl, id, reason, x->o->quiet);
        return;
    }
    if (ssi_plot_failed(x->pl) || ssi_plot_csv(x->pl, id, &out) != 0) {
        ssi_plot_fail(x->pl);
        return;
    }
    ssi_spec_opts_default(&so);
    so.omega_min = x->o->omega_min;
    so.omega_max = x->o->omega_max;
    fprintf(out.fp, "curve,label,%s,", sw->input);
    ssi_dm_peak_header(out.fp, m, 1, 0);
    for (k = 0; k < npts; k++) {
        const double v = sw->lo + (sw->hi - sw->lo) * k / (npts - 1);
        double in[SSI_DM_NIN_MAX];
        ssi_real p[SSI_DM_NP_MAX];

        /* points outside the model's range here (ebar >= omega-theta) are left out */
        if (inputs_at(x, i, v, in, p) != 0)
            continue;
        fputs("0,peak,", out.fp);
        ssi_csv_num(out.fp, v);
        fputc(',', out.fp);
        ++x->st->spectra;
        if (ssi_dm_peak_row(out.fp, m, p, &so, 1, 0, 0, NULL) != SSI_SUCCESS) {
            ++x->st->failures;
            if (!x->o->quiet)
                fprintf(stderr, "ssi: figures: peak ductility of model %s at %s=%g failed\n",
                        m->base.name, sw->input, v);
        } else {
            ++drawn;
        }
    }
    if (ssi_out_commit(&out) != 0) {
        ssi_plot_fail(x->pl);
        return;
    }
    if (skip_empty(x, id, drawn))
        return;
    for (e = 0; e < ne; e++) {
        memset(&l[e], 0, sizeof l[e]);
        l[e].series = 0;
        l[e].col_x = 3;
        l[e].col_y = 4 + 2 * e;
        snprintf(l[e].key, sizeof l[e].key, "μ_%d, %s", e + 1, m->element_names[e]);
        l[e].color = e;
        l[e].points = SSI_PLOT_LINESPOINTS;
    }
    snprintf(title, sizeof title, "Model %s: peak ductility against %s", x->name,
             sw->input);
    snprintf(cap, sizeof cap, "Peak ductility &mu;<sub>e</sub> = max over &Omega; of |&delta;"
                              "<sub>e</sub>|/&delta;<sub>y</sub> of every element of <code>%s"
                              "</code> against %s in [%g, %g] (%d of %d points in range and "
                              "converged; columns as <code>ssi peak --model</code>).",
             m->base.name, sw->input, sw->lo, sw->hi, drawn, npts);
    ssi_plot_panel(x->pl, id, NULL, title, sw->xlabel, "peak ductility μ_e", sw->lo, sw->hi, l, ne, cap);
}

/* ---- the set ---------------------------------------------------------------- */

static void intro_text(const dfig *x, char *buf, size_t len)
{
    const ssi_dmodel *m = x->m;
    char v[40];
    size_t n;
    int i;

    n = (size_t)snprintf(buf, len, "Written by <code>ssi figures --model %s</code> (%s, from "
                                   "<code>%s</code>).  Inputs (a panel overrides what it "
                                   "varies):", m->base.name, m->base.description, m->source);
    for (i = 0; i < m->n_in && n < len; i++) {
        ssi_opt_format_double(v, sizeof v, x->in[i]);
        n += (size_t)snprintf(buf + n, len - n, " %s = %s;", m->inputs[i].name, v);
    }
    if (n < len)
        snprintf(buf + n, len - n, " &Omega; from %g to %g.  %d spectra and peak searches, %ld "
                                   "continuation points, %ld failures; %d panels drawn, %d "
                                   "skipped (the model lacks what they need).",
                 x->o->omega_min, x->o->omega_max, x->st->spectra, x->st->points,
                 x->st->failures, ssi_plot_panels(x->pl), ssi_plot_skipped(x->pl));
}

int ssi_dm_figures_run(const ssi_dmodel *m, const double *in, const ssi_figures_opts *o,
                       ssi_figures_stats *st)
{
    dfig x;
    char intro[8192], title[160];
    int s;

    memset(st, 0, sizeof *st);
    x.m = m;
    snprintf(x.name, sizeof x.name, "%s", m->base.name);
    for (s = 0; x.name[s] != '\0'; s++)
        if (x.name[s] == '_')
            x.name[s] = '-';
    x.in = in;
    x.o = o;
    x.st = st;
    x.pl = ssi_plot_open(o->outdir, o->gnuplot);
    if (x.pl == NULL)
        return SSI_EXIT_FAILURE;

    ssi_plot_group(x.pl, "Response spectra of the named outputs",
                   "The model's named outputs against &Omega; by pseudo-arclength "
                   "continuation (all branches, stable or not; column <code>stable</code>), "
                   "at the inputs above.");
    panel_outputs(&x, "spectra-amplitude", SSI_OUT_AMP, "amplitude", "amplitude / δ_y");
    panel_outputs(&x, "spectra-ductility", SSI_OUT_DUCTILITY, "ductility",
                  "ductility |δ_e|/δ_y");

    ssi_plot_group(x.pl, "Influence of soil condition",
                   "As Figures 4 and 11 of the paper: every element's ductility spectrum "
                   "on the four soils of Table 1, &chi; = 100 (rigid), 10, 5, 3 (soft).");
    panels_family(&x, &families[0]);
    ssi_plot_group(x.pl, "Influence of eccentricity",
                   "As Figures 6 and 7 of the paper: every element's ductility spectrum "
                   "for the eccentricities &emacr; = 0.1, 0.2, 0.3 (the other inputs as "
                   "above).");
    panels_family(&x, &families[1]);

    ssi_plot_group(x.pl, "Peak ductility demand against an input",
                   "As Figures 5 and 8 of the paper (against &Omega;<sub>&theta;</sub>) and "
                   "the conclusions' G<sub>a</sub> and &alpha;: the peak ductility of every "
                   "element, each point the refined maximum over &Omega; of one continuation "
                   "spectrum.");
    for (s = 0; s < NSWEEPS; s++)
        panel_sweep(&x, &sweeps[s]);

    st->panels = ssi_plot_panels(x.pl);
    intro_text(&x, intro, sizeof intro);
    snprintf(title, sizeof title, "ssi: figures of model %s", m->base.name);
    return ssi_plot_close(x.pl, title, intro) != 0 ? SSI_EXIT_FAILURE : SSI_EXIT_OK;
}
