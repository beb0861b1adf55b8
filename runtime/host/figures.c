/*
 * ssi host: `ssi figures` on the built-in variants -- the paper's Figures
 * 4-8 and the figures of its conclusions (G_a, alpha, short structures),
 * computed by continuation (fig_curve.c) and drawn by fig_plot.h, with the
 * CSV behind every panel and DIR/index.html.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fig_plot.h"
#include "fig_verify.h"
#include "findings.h"
#include "output.h"

#define MAX_SERIES 12
#define OT_MIN 0.5   /* Omega_theta range of Figs 5 and 8: Table 1's     */
#define OT_MAX 2.0   /* torsionally weak 0.5 up past its stiff 1.5       */

/* One curve of a panel: its inputs, key text and line style, and the data:
 * a spectrum, or peak ductility over the Omega_theta grid. */
typedef struct fig_series {
    char key[128];        /* gnuplot key, UTF-8 enhanced text            */
    char label[96];       /* CSV label, ASCII, no commas                 */
    ssi_inputs in;
    int color, dash;
    ssi_fig_curve c;      /* spectrum series                             */
    int n;                /* ductility series: points computed           */
    double *ot;           /* Omega_theta of each point                   */
    ssi_peak *pk;         /* peak ductility at each point                */
} fig_series;

typedef struct fig_ctx {
    const ssi_model *m;
    const ssi_inputs *base;
    const ssi_figures_opts *o;
    ssi_figures_stats *st;
    ssi_plot *pl;
} fig_ctx;

static void fig_series_init(fig_series *s, const ssi_inputs *in, int color,
                            int dash, const char *key, const char *label)
{
    memset(s, 0, sizeof *s);
    s->in = *in;
    s->color = color;
    s->dash = dash;
    snprintf(s->key, sizeof s->key, "%s", key);
    snprintf(s->label, sizeof s->label, "%s", label);
    ssi_fig_curve_init(&s->c);
}

static void fig_series_free(fig_series *s, int n)
{
    int i;

    for (i = 0; i < n; ++i) {
        ssi_fig_curve_free(&s[i].c);
        free(s[i].ot);
        free(s[i].pk);
        s[i].ot = NULL;
        s[i].pk = NULL;
    }
}

static void compute_spectra(fig_ctx *x, fig_series *s, int n)
{
    int i;

    for (i = 0; i < n; ++i) {
        int st = ssi_fig_curve_compute(x->m, &s[i].in, x->o->omega_min,
                                       x->o->omega_max, &s[i].c);
        ++x->st->spectra;
        x->st->points += (long)s[i].c.n;
        x->st->failures += s[i].c.failures;
        if (st != SSI_SUCCESS && s[i].c.failures == 0)
            ++x->st->failures;  /* stopped early without a failed row */
        if (st != SSI_SUCCESS && !x->o->quiet)
            fprintf(stderr, "ssi: figures: spectrum '%s': %s (%lu points "
                    "kept)\n", s[i].label,
                    st == SSI_FIG_ENOMEM ? "out of memory" : ssi_strerror(st),
                    (unsigned long)s[i].c.n);
    }
}

/* Peak ductility of every series over the Omega_theta grid; grid points
 * where the series' ebar is not below Omega_theta (eq. (27) has no eta)
 * are left out. */
static int compute_ductility(fig_ctx *x, fig_series *s, int n)
{
    int i, k, npts = x->o->ot_points;

    for (i = 0; i < n; ++i) {
        s[i].ot = malloc((size_t)npts * sizeof *s[i].ot);
        s[i].pk = malloc((size_t)npts * sizeof *s[i].pk);
        if (s[i].ot == NULL || s[i].pk == NULL) {
            ssi_opt_error("figures: out of memory");
            return -1;
        }
        s[i].n = 0;
        for (k = 0; k < npts; ++k) {
            ssi_inputs in = s[i].in;
            ssi_peak pk;
            int st;

            in.omega_theta = OT_MIN + (OT_MAX - OT_MIN) * k / (npts - 1);
            if (ssi_inputs_validate(&in, NULL) != SSI_SUCCESS)
                continue;
            st = ssi_fig_ductility(x->m, &in, x->o->omega_min,
                                   x->o->omega_max, &pk);
            x->st->points += pk.points;
            ++x->st->spectra;
            if (st != SSI_SUCCESS) {
                ++x->st->failures;
                if (!x->o->quiet)
                    fprintf(stderr, "ssi: figures: peak ductility '%s' at "
                            "omega-theta=%g: %s\n", s[i].label,
                            in.omega_theta, ssi_strerror(st));
                continue;
            }
            s[i].ot[s[i].n] = in.omega_theta;
            s[i].pk[s[i].n] = pk;
            ++s[i].n;
        }
    }
    return 0;
}

/* ---- CSV ------------------------------------------------------------- */

static const char spec_header[] =
    "curve,label,h_ratio,chi,alpha,ebar,omega_theta,ga,omega,A1,A2,A3,A4,"
    "stable\n";
/* gnuplot columns of spec_header */
#define SPEC_COL_OMEGA 9
#define SPEC_COL_A1 10

static const char duct_header[] =
    "curve,label,h_ratio,chi,alpha,ebar,ga,omega_theta,mu1,omega_mu1,mu2,"
    "omega_mu2\n";
#define DUCT_COL_OT 8
#define DUCT_COL_MU1 9
#define DUCT_COL_MU2 11

static void put_inputs(FILE *fp, const ssi_inputs *in, int with_ot)
{
    ssi_csv_num(fp, in->h_ratio);
    fputc(',', fp);
    ssi_csv_num(fp, in->chi);
    fputc(',', fp);
    ssi_csv_num(fp, in->alpha);
    fputc(',', fp);
    ssi_csv_num(fp, in->ebar);
    fputc(',', fp);
    if (with_ot) {
        ssi_csv_num(fp, in->omega_theta);
        fputc(',', fp);
    }
    ssi_csv_num(fp, in->ga);
}

static int write_csv(fig_ctx *x, const char *id, int ductility,
                     const fig_series *s, int n)
{
    ssi_out out;
    int i, q;
    size_t k;

    if (ssi_plot_csv(x->pl, id, &out) != 0)
        return -1;
    fputs(ductility ? duct_header : spec_header, out.fp);
    for (i = 0; i < n; ++i) {
        if (!ductility) {
            for (k = 0; k < s[i].c.n; ++k) {
                fprintf(out.fp, "%d,%s,", i, s[i].label);
                put_inputs(out.fp, &s[i].in, 1);
                fputc(',', out.fp);
                ssi_csv_num(out.fp, s[i].c.omega[k]);
                for (q = 0; q < SSI_Q_COUNT; ++q) {
                    fputc(',', out.fp);
                    ssi_csv_num(out.fp, s[i].c.a[q][k]);
                }
                fprintf(out.fp, ",%d\n", s[i].c.stable[k]);
            }
        } else {
            for (k = 0; k < (size_t)s[i].n; ++k) {
                const ssi_peak *pk = &s[i].pk[k];
                fprintf(out.fp, "%d,%s,", i, s[i].label);
                put_inputs(out.fp, &s[i].in, 0);
                fputc(',', out.fp);
                ssi_csv_num(out.fp, s[i].ot[k]);
                for (q = 0; q < 2; ++q) {
                    fputc(',', out.fp);
                    ssi_csv_num(out.fp, pk->mu[q]);
                    fputc(',', out.fp);
                    ssi_csv_num(out.fp, pk->omega[q]);
                }
                fputc('\n', out.fp);
            }
        }
    }
    return ssi_out_commit(&out);
}

static const char *const q_label[SSI_Q_COUNT] = {
    "A_1 = translational amplitude of the floor / δ_y",
    "A_2 = torsional amplitude pθ / δ_y",
    "A_3 = displacement amplitude of element 1 / δ_y",
    "A_4 = displacement amplitude of element 2 / δ_y"
};

/* One spectrum panel: amplitude q of every series against Omega. */
static int spec_panel(fig_ctx *x, const char *id, const char *title, int q,
                      const fig_series *s, int n, const char *caption)
{
    ssi_plot_line l[MAX_SERIES];
    int i;

    if (ssi_plot_failed(x->pl))
        return -1;
    for (i = 0; i < n; ++i) {
        l[i].series = i;
        l[i].col_x = SPEC_COL_OMEGA;
        l[i].col_y = SPEC_COL_A1 + q;
        snprintf(l[i].key, sizeof l[i].key, "%.150s", s[i].key);
        l[i].color = s[i].color;
        l[i].dash = s[i].dash;
        l[i].points = SSI_PLOT_LINES;
    }
    if (write_csv(x, id, 0, s, n) != 0) {
        ssi_plot_fail(x->pl);
        return -1;
    }
    return ssi_plot_panel(x->pl, id, NULL, title, "Ω = ω/ω_x", q_label[q], x->o->omega_min,
                          x->o->omega_max, l, n, caption);
}

/* One ductility panel: mu1 (elements & 1) and/or mu2 (elements & 2) of
 * every series against Omega_theta; with both, element 2 is dashed. */
static int duct_panel(fig_ctx *x, const char *id, const char *title,
                      int elements, const fig_series *s, int n,
                      const char *caption)
{
    ssi_plot_line l[2 * MAX_SERIES];
    int i, e, nl = 0;

    if (ssi_plot_failed(x->pl))
        return -1;
    for (e = 1; e <= 2; ++e) {
        if (!(elements & e))
            continue;
        for (i = 0; i < n; ++i) {
            l[nl].series = i;
            l[nl].col_x = DUCT_COL_OT;
            l[nl].col_y = e == 1 ? DUCT_COL_MU1 : DUCT_COL_MU2;
            if (elements == 3)
                snprintf(l[nl].key, sizeof l[nl].key, "element %d, %.140s", e,
                         s[i].key);
            else
                snprintf(l[nl].key, sizeof l[nl].key, "%.150s", s[i].key);
            l[nl].color = s[i].color;
            l[nl].dash = elements == 3 ? e - 1 : s[i].dash;
            l[nl].points = SSI_PLOT_LINESPOINTS;
            ++nl;
        }
    }
    if (write_csv(x, id, 1, s, n) != 0) {
        ssi_plot_fail(x->pl);
        return -1;
    }
    return ssi_plot_panel(x->pl, id, NULL, title, "Ω_θ = ω_θ/ω_x",
                          elements == 1 ? "peak ductility μ_1 = max A_3"
                                        : "peak ductility μ_1 = max A_3, "
                                          "μ_2 = max A_4",
                          OT_MIN, OT_MAX, l, nl, caption);
}

/* ---- the figures -------------------------------------------------------- */

static const double chi4[4] = {100.0, 10.0, 5.0, 3.0};
static const double alpha3[3] = {1.0, 0.1, 0.0};
static const char *const alpha_name[3] = {"linear", "bilinear",
                                          "elastoplastic"};

/* Tall (Fig. 4) or short (Fig. 11) structures: A1 and A2 spectra for the
 * four soils of Table 1, one panel per alpha. */
static void fig_soil_spectra(fig_ctx *x, double h, const char *fig,
                             int with_torsion)
{
    fig_series s[4];
    char id[48], title[160], cap[768];
    int a, k, q;

    for (a = 0; a < 3 && !ssi_plot_failed(x->pl); ++a) {
        for (k = 0; k < 4; ++k) {
            ssi_inputs in = *x->base;
            char key[96], label[96];
            in.h_ratio = h;
            in.chi = chi4[k];
            in.alpha = alpha3[a];
            snprintf(key, sizeof key, "χ = %g", chi4[k]);
            snprintf(label, sizeof label, "chi=%g alpha=%g", chi4[k],
                     alpha3[a]);
            fig_series_init(&s[k], &in, k, 0, key, label);
        }
        compute_spectra(x, s, 4);
        for (q = 0; q < (with_torsion ? 2 : 1); ++q) {
            snprintf(id, sizeof id, "%s%c-%s", fig, 'a' + q, alpha_name[a]);
            snprintf(title, sizeof title,
                     "%s structures (h_1/R = %g), %s (α = %g): %s",
                     h > 2 ? "Tall" : "Short", h, alpha_name[a], alpha3[a],
                     q ? "torsion A_2" : "translation A_1");
            snprintf(cap, sizeof cap,
                     "(%c) %s displacement of the floor, %s structure "
                     "(&alpha; = %g); &chi; = 100, 10, 5, 3.",
                     'a' + q, q ? "Torsional (A2)" : "Translational (A1)",
                     alpha_name[a], alpha3[a]);
            spec_panel(x, id, title, q, s, 4, cap);
        }
        fig_series_free(s, 4);
    }
}

/* Fig. 5: peak ductility of elements 1 and 2 against Omega_theta for
 * chi = 100, 5, 3; (a) tall, (b) short. */
static void fig5(fig_ctx *x)
{
    static const double chi[3] = {100.0, 5.0, 3.0};
    fig_series s[3];
    char title[160], cap[512];
    int t, k;

    for (t = 0; t < 2 && !ssi_plot_failed(x->pl); ++t) {
        double h = t ? 1.0 : 4.0;
        for (k = 0; k < 3; ++k) {
            ssi_inputs in = *x->base;
            char key[64], label[64];
            in.h_ratio = h;
            in.chi = chi[k];
            snprintf(key, sizeof key, "χ = %g", chi[k]);
            snprintf(label, sizeof label, "h_ratio=%g chi=%g", h, chi[k]);
            fig_series_init(&s[k], &in, k, 0, key, label);
        }
        if (compute_ductility(x, s, 3) == 0) {
            snprintf(title, sizeof title,
                     "%s structures (h_1/R = %g): peak ductility demand",
                     t ? "Short" : "Tall", h);
            snprintf(cap, sizeof cap,
                     "(%c) %s structures: element 1 (solid) and element 2 "
                     "(dashed), &chi; = 100, 5, 3.",
                     'a' + t, t ? "Short" : "Tall");
            duct_panel(x, t ? "fig5b" : "fig5a", title, 3, s, 3, cap);
        } else {
            ssi_plot_fail(x->pl);
        }
        fig_series_free(s, 3);
    }
}

/* Figs. 6 and 7: element 1 (A3) and element 2 (A4) spectra of tall
 * structures for Omega_theta = 0.5, 1, 1.5 and (chi, ebar) in
 * {5, 100} x {0.4, 0.2, 0.05}. */
static void fig6_7(fig_ctx *x, int group6, int group7)
{
    static const double ot[3] = {0.5, 1.0, 1.5};
    static const double eb[3] = {0.4, 0.2, 0.05};
    static const double chi[2] = {5.0, 100.0};
    fig_series s[6];
    char id[48], title[160], cap[512];
    int t, e, k, f;

    for (t = 0; t < 3 && !ssi_plot_failed(x->pl); ++t) {
        int n = 0;
        for (e = 0; e < 3; ++e)
            for (k = 0; k < 2; ++k) {
                ssi_inputs in = *x->base;
                char key[64], label[64];
                in.h_ratio = 4.0;
                in.omega_theta = ot[t];
                in.ebar = eb[e];
                in.chi = chi[k];
                snprintf(key, sizeof key, "χ = %g, ē = %g", chi[k], eb[e]);
                snprintf(label, sizeof label, "chi=%g ebar=%g", chi[k],
                         eb[e]);
                fig_series_init(&s[n++], &in, e, k ? 0 : 1, key, label);
            }
        compute_spectra(x, s, n);
        for (f = 0; f < 2; ++f) {
            ssi_plot_set_group(x->pl, f ? group7 : group6);
            snprintf(id, sizeof id, "fig%d%c", 6 + f, 'a' + t);
            snprintf(title, sizeof title,
                     "Element %d, tall structures, Ω_θ = %g", f + 1, ot[t]);
            snprintf(cap, sizeof cap,
                     "(%c) &Omega;<sub>&theta;</sub> = %g: element %d (A%d); "
                     "solid &chi; = 100, dashed &chi; = 5.",
                     'a' + t, ot[t], f + 1, 3 + f);
            spec_panel(x, id, title, SSI_Q_A3 + f, s, n, cap);
        }
        fig_series_free(s, n);
    }
}

/* Fig. 8: peak ductility of element 1 against Omega_theta for (chi, ebar)
 * in {100, 5} x {0.1, 0.2, 0.3}; (a) tall, (b) short. */
static void fig8(fig_ctx *x)
{
    static const double eb[3] = {0.1, 0.2, 0.3};
    static const double chi[2] = {100.0, 5.0};
    fig_series s[6];
    char title[160], cap[512];
    int t, e, k;

    for (t = 0; t < 2 && !ssi_plot_failed(x->pl); ++t) {
        double h = t ? 1.0 : 4.0;
        int n = 0;
        for (e = 0; e < 3; ++e)
            for (k = 0; k < 2; ++k) {
                ssi_inputs in = *x->base;
                char key[64], label[64];
                in.h_ratio = h;
                in.ebar = eb[e];
                in.chi = chi[k];
                snprintf(key, sizeof key, "χ = %g, ē = %g", chi[k], eb[e]);
                snprintf(label, sizeof label, "h_ratio=%g chi=%g ebar=%g", h,
                         chi[k], eb[e]);
                fig_series_init(&s[n++], &in, e, k, key, label);
            }
        if (compute_ductility(x, s, n) == 0) {
            snprintf(title, sizeof title,
                     "%s structures (h_1/R = %g): peak ductility of "
                     "element 1", t ? "Short" : "Tall", h);
            snprintf(cap, sizeof cap,
                     "(%c) %s structures: solid &chi; = 100, dashed &chi; = "
                     "5; &ebar; = 0.1, 0.2, 0.3 by colour.",
                     'a' + t, t ? "Short" : "Tall");
            duct_panel(x, t ? "fig8b" : "fig8a", title, 1, s, n, cap);
        } else {
            ssi_plot_fail(x->pl);
        }
        fig_series_free(s, n);
    }
}

/* Figs. 9 and 10 (conclusions, no figure in the paper): A1, A2 and A3
 * spectra of the base structure for several G_a resp. alpha. */
static void fig_vary(fig_ctx *x, int which)
{
    static const double ga[4] = {0.5, 1.0, 2.0, 4.0};
    static const double al[5] = {1.0, 0.5, 0.25, 0.1, 0.0};
    const int n = which ? 5 : 4;
    fig_series s[5];
    char id[48], title[160], cap[512];
    int k, q;

    for (k = 0; k < n; ++k) {
        ssi_inputs in = *x->base;
        char key[64], label[64];
        if (which) {
            in.alpha = al[k];
            snprintf(key, sizeof key, "α = %g", al[k]);
            snprintf(label, sizeof label, "alpha=%g", al[k]);
        } else {
            in.ga = ga[k];
            snprintf(key, sizeof key, "G_a = %g", ga[k]);
            snprintf(label, sizeof label, "ga=%g", ga[k]);
        }
        fig_series_init(&s[k], &in, k, 0, key, label);
    }
    compute_spectra(x, s, n);
    for (q = 0; q < 3; ++q) {
        static const char *const what[3] = {
            "translation of the floor (A1)", "torsion of the floor (A2)",
            "element 1 (A3)"};
        snprintf(id, sizeof id, "fig%d%c", which ? 10 : 9, 'a' + q);
        snprintf(title, sizeof title, "Effect of %s: %s",
                 which ? "the bilinear coefficient α" : "the ground "
                 "acceleration G_a", q == 0 ? "A_1" : q == 1 ? "A_2" : "A_3");
        snprintf(cap, sizeof cap, "(%c) %s; %s.", 'a' + q, what[q],
                 which ? "&alpha; = 1, 0.5, 0.25, 0.1, 0"
                       : "G<sub>a</sub> = 0.5, 1, 2, 4");
        spec_panel(x, id, title, q == 2 ? SSI_Q_A3 : q, s, n, cap);
    }
    fig_series_free(s, n);
}

/* ---- index.html ----------------------------------------------------------- */

/* The paragraph before the figures: the variant, the base inputs, the
 * counts. */
static void intro_text(const fig_ctx *x, char *buf, size_t len)
{
    const ssi_inputs *b = x->base;
    char v[40];
    size_t n;

    n = (size_t)snprintf(buf, len, "Written by <code>ssi figures</code> (model variant "
                                   "<code>%s</code>).  Base inputs (each figure overrides "
                                   "what it varies):", x->m->name);
#define SHOW(label, val)                                                     \
    do {                                                                     \
        ssi_opt_format_double(v, sizeof v, (val));                           \
        if (n < len)                                                         \
            n += (size_t)snprintf(buf + n, len - n, " %s = %s;", label, v);  \
    } while (0)
    SHOW("h<sub>1</sub>/R", b->h_ratio);
    SHOW("&chi;", b->chi);
    SHOW("&nu;", b->nu);
    SHOW("M<sub>1</sub>/(&pi;R<sup>2</sup>h<sub>1</sub>&rho;)", b->density_ratio);
    SHOW("&#275;", b->ebar);
    SHOW("&Omega;<sub>&theta;</sub>", b->omega_theta);
    SHOW("&zeta;<sub>x</sub>", b->zeta_x);
    SHOW("&zeta;<sub>&theta;</sub>", b->zeta_theta);
    SHOW("&alpha;", b->alpha);
    SHOW("G<sub>a</sub>", b->ga);
    SHOW("r/R", b->gyration_ratio);
#undef SHOW
    if (n < len)
        snprintf(buf + n, len - n,
                 " &Omega; from %g to %g.  Curves are the "
                 "pseudo-arclength continuation points (all branches, stable or "
                 "not); peak ductility is the refined maximum along the curve.  "
                 "%d spectra, %ld continuation points, %ld failures.",
                 x->o->omega_min, x->o->omega_max, x->st->spectra, x->st->points,
                 x->st->failures);
}

int ssi_figures_run(const ssi_model *m, const ssi_inputs *base,
                    const ssi_figures_opts *o, ssi_figures_stats *st)
{
    fig_ctx ctx, *x = &ctx;
    char cap[2048], intro[4096];
    int rc;

    memset(st, 0, sizeof *st);
    x->m = m;
    x->base = base;
    x->o = o;
    x->st = st;
    x->pl = ssi_plot_open(o->outdir, o->gnuplot);
    if (x->pl == NULL)
        return SSI_EXIT_FAILURE;

    ssi_plot_group(x->pl, "Figure 4. Influence of soil condition on response "
                "spectra of tall structures",
                "Tall structures (h<sub>1</sub>/R = 4) on soils &chi; = 100 "
                "(rigid), 10, 5 and 3 (soft): (a) translational displacement "
                "A<sub>1</sub> and (b) torsional displacement A<sub>2</sub> "
                "of the floor, for linear (&alpha; = 1), bilinear (&alpha; = "
                "0.1) and elasto-plastic (&alpha; = 0) structures.  The "
                "paper draws each quantity in one panel; here each &alpha; "
                "has its own panel so that the elastic peaks (up to ~30) do "
                "not flatten the inelastic ones (~3-7).");
    fig_soil_spectra(x, 4.0, "fig4", 1);

    ssi_plot_group(x->pl, "Figure 5. Influence of soil condition on the peak "
                "ductility demand",
                "Peak ductility demand &mu;<sub>1</sub> = max A<sub>3</sub> "
                "of element 1 (far from the centre of stiffness) and "
                "&mu;<sub>2</sub> = max A<sub>4</sub> of element 2 (near) "
                "against &Omega;<sub>&theta;</sub>, for &chi; = 100, 5 and 3: "
                "(a) tall (h<sub>1</sub>/R = 4) and (b) short (h<sub>1</sub>/R "
                "= 1) bilinear structures (base &alpha;).  Each point is the "
                "maximum over &Omega; of one continuation spectrum.");
    fig5(x);

    ssi_plot_group(x->pl, "Figure 6. Influence of eccentricity on the displacement "
                "response spectra of element 1",
                "Element 1 amplitude A<sub>3</sub> of tall structures "
                "(h<sub>1</sub>/R = 4) for (a) &Omega;<sub>&theta;</sub> = "
                "0.5, (b) 1.0, (c) 1.5, with &#275; = 0.4, 0.2, 0.05 (colour) "
                "on stiff (&chi; = 100, solid) and soft (&chi; = 5, dashed) "
                "soil.");
    ssi_plot_group(x->pl, "Figure 7. Influence of eccentricity on the displacement "
                "response spectra of element 2",
                "Element 2 amplitude A<sub>4</sub>; key as Figure 6.");
    /* Figs 6 and 7 share their spectra: fig6_7 files each panel under
     * its own group (cur_group = 6's or 7's). */
    fig6_7(x, ssi_plot_ngroups(x->pl) - 2, ssi_plot_ngroups(x->pl) - 1);
    ssi_plot_set_group(x->pl, ssi_plot_ngroups(x->pl) - 1);

    ssi_plot_group(x->pl, "Figure 8. Influence of eccentricity on the ductility "
                "demand of element 1",
                "Peak ductility &mu;<sub>1</sub> of element 1 against "
                "&Omega;<sub>&theta;</sub> for &#275; = 0.1, 0.2, 0.3 "
                "(colour) on stiff (&chi; = 100, solid) and soft (&chi; = "
                "5, dashed) soil: (a) tall and (b) short structures.");
    fig8(x);
    x->st->paper_points = x->st->points;
    x->st->paper_failures = x->st->failures;
    x->st->paper_spectra = x->st->spectra;

    snprintf(cap, sizeof cap,
             "Not a figure of the paper: the effect of the ground "
             "acceleration stated in its conclusions (Section 6).  Base "
             "structure (inputs above) for G<sub>a</sub> = 0.5, 1, 2, 4.");
    ssi_plot_group(x->pl, "Figure 9. Effect of the ground acceleration G_a", cap);
    if (!ssi_plot_failed(x->pl))
        fig_vary(x, 0);

    snprintf(cap, sizeof cap,
             "Not a figure of the paper: the effect of the bilinear "
             "coefficient stated in its conclusions (Section 6).  Base "
             "structure for &alpha; = 1 (linear), 0.5, 0.25, 0.1 and 0 "
             "(elasto-plastic).");
    ssi_plot_group(x->pl, "Figure 10. Effect of the bilinear coefficient alpha",
                cap);
    if (!ssi_plot_failed(x->pl))
        fig_vary(x, 1);

    ssi_plot_group(x->pl, "Figure 11. Influence of soil condition on short "
                "structures",
                "Not a figure of the paper: the translational spectra "
                "A<sub>1</sub> of short structures (h<sub>1</sub>/R = 1) "
                "behind its statements on short elastic and short "
                "non-linear buildings (Section 5.1); &chi; = 100, 10, 5, 3.");
    if (!ssi_plot_failed(x->pl))
        fig_soil_spectra(x, 1.0, "fig11", 0);

    if (o->harmonics > 1 && !ssi_plot_failed(x->pl))
        ssi_fig_verify(x->pl, m, base, o, st);

    st->panels = ssi_plot_panels(x->pl);
    intro_text(x, intro, sizeof intro);
    rc = ssi_plot_close(x->pl, "ssi: Figures 4-8 of the paper, and the effects of "
                               "G<sub>a</sub> and &alpha;", intro) != 0
             ? SSI_EXIT_FAILURE
             : SSI_EXIT_OK;
    return rc;
}
