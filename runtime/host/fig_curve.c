/*
 * ssi host: response curves (continuation spectra collected into arrays),
 * their peaks and the peak ductility (findings.h), shared by `ssi figures`
 * and `ssi findings`.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "findings.h"

void ssi_fig_curve_init(ssi_fig_curve *c)
{
    memset(c, 0, sizeof *c);
    c->status = SSI_SUCCESS;
}

void ssi_fig_curve_free(ssi_fig_curve *c)
{
    int q;

    free(c->omega);
    free(c->s);
    for (q = 0; q < SSI_Q_COUNT; ++q)
        free(c->a[q]);
    free(c->stable);
    ssi_fig_curve_init(c);
}

int ssi_fig_curve_reserve(ssi_fig_curve *c, size_t need)
{
    size_t cap = c->cap ? c->cap : 256;
    int q;
    void *p;

    if (need <= c->cap)
        return 0;
    while (cap < need)
        cap *= 2;
#define GROW(field)                                                      \
    do {                                                                 \
        p = realloc(c->field, cap * sizeof *c->field);                   \
        if (p == NULL)                                                   \
            return -1;                                                   \
        c->field = p;                                                    \
    } while (0)
    GROW(omega);
    GROW(s);
    GROW(stable);
    for (q = 0; q < SSI_Q_COUNT; ++q)
        GROW(a[q]);
#undef GROW
    c->cap = cap;
    return 0;
}

struct collect {
    ssi_fig_curve *c;
    int oom;
};

/* spectrum.h callback: keep converged points with finite amplitudes
 * (A1, A2, A3, A4 = resp[0], resp[2], resp[4], resp[5]). */
static int collect_row(const ssi_spec_row *r, void *user)
{
    struct collect *col = user;
    ssi_fig_curve *c = col->c;
    static const int idx[SSI_Q_COUNT] = {0, 2, 4, 5};
    int q;

    if (r->status != SSI_SUCCESS || !r->have_response) {
        ++c->failures;
        return 0;
    }
    for (q = 0; q < SSI_Q_COUNT; ++q)
        if (!isfinite(r->resp[idx[q]])) {
            ++c->failures;
            return 0;
        }
    if (!isfinite(r->omega) || ssi_fig_curve_reserve(c, c->n + 1) != 0) {
        if (isfinite(r->omega))
            col->oom = 1;
        else
            ++c->failures;
        return col->oom;
    }
    c->omega[c->n] = r->omega;
    c->s[c->n] = r->s;
    for (q = 0; q < SSI_Q_COUNT; ++q)
        c->a[q][c->n] = r->resp[idx[q]];
    c->stable[c->n] = r->stable;
    ++c->n;
    return 0;
}

int ssi_fig_curve_compute(const ssi_model *m, const ssi_inputs *in,
                          double omega_min, double omega_max, ssi_fig_curve *c)
{
    ssi_real p[SSI_NP];
    ssi_spec_opts o;
    struct collect col;
    int st;

    st = ssi_constants(m, in, p);
    if (st != SSI_SUCCESS) {
        c->status = st;
        return st;
    }
    ssi_spec_opts_default(&o);
    o.omega_min = omega_min;
    o.omega_max = omega_max;
    col.c = c;
    col.oom = 0;
    st = ssi_spectrum_cont(m, p, &o, NULL, collect_row, &col, NULL);
    if (col.oom)
        st = SSI_FIG_ENOMEM;
    if (st == SSI_SUCCESS && c->failures > 0)
        st = SSI_EMAXITER;
    c->status = st;
    return st;
}

/* Value at x of the parabola through (x[k], y[k]), k = 0..2 (Lagrange). */
static double lagrange3(const double *x, const double *y, double t)
{
    return y[0] * (t - x[1]) * (t - x[2]) / ((x[0] - x[1]) * (x[0] - x[2])) +
           y[1] * (t - x[0]) * (t - x[2]) / ((x[1] - x[0]) * (x[1] - x[2])) +
           y[2] * (t - x[0]) * (t - x[1]) / ((x[2] - x[0]) * (x[2] - x[1]));
}

/*
 * Refine the maximum at point i by the parabola in arclength through
 * points i-1, i, i+1 (omega is interpolated the same way, so a maximum near
 * a fold, where omega(s) turns, is placed correctly).  Kept at point i when
 * the three s are not increasing or the parabola does not open downwards.
 */
static void refine_max(const ssi_fig_curve *c, int q, size_t i,
                       ssi_fig_peak *pk)
{
    double x[3], y[3], w[3], a2, b, sv;

    pk->omega = c->omega[i];
    pk->value = c->a[q][i];
    if (i == 0 || i + 1 >= c->n)
        return;
    x[0] = c->s[i - 1];
    x[1] = c->s[i];
    x[2] = c->s[i + 1];
    if (!(x[0] < x[1] && x[1] < x[2]))
        return;
    y[0] = c->a[q][i - 1];
    y[1] = c->a[q][i];
    y[2] = c->a[q][i + 1];
    w[0] = c->omega[i - 1];
    w[1] = c->omega[i];
    w[2] = c->omega[i + 1];
    /* Divided differences: y = y1 + b (s - s1) + a2 (s - s1)^2 near s1. */
    a2 = ((y[2] - y[1]) / (x[2] - x[1]) - (y[1] - y[0]) / (x[1] - x[0])) /
         (x[2] - x[0]);
    if (!(a2 < 0.0))
        return;
    b = (y[2] - y[1]) / (x[2] - x[1]) - a2 * (x[2] - x[1]);
    sv = x[1] - b / (2.0 * a2);
    if (!(sv >= x[0] && sv <= x[2]))
        return;
    pk->value = lagrange3(x, y, sv);
    pk->omega = lagrange3(x, w, sv);
}

int ssi_fig_curve_max(const ssi_fig_curve *c, int q, ssi_fig_peak *out)
{
    size_t i, best = 0;

    if (c->n == 0 || q < 0 || q >= SSI_Q_COUNT)
        return -1;
    for (i = 1; i < c->n; ++i)
        if (c->a[q][i] > c->a[q][best])
            best = i;
    refine_max(c, q, best, out);
    out->prominence = out->value;
    return 0;
}

int ssi_fig_curve_peaks(const ssi_fig_curve *c, int q, double min_prom,
                        ssi_fig_peak *out, int cap)
{
    const double *a;
    double gmax, lmin, rmin, prom;
    size_t i, j;
    int count = 0;

    if (c->n < 3 || q < 0 || q >= SSI_Q_COUNT)
        return 0;
    a = c->a[q];
    gmax = a[0];
    for (i = 1; i < c->n; ++i)
        if (a[i] > gmax)
            gmax = a[i];
    for (i = 1; i + 1 < c->n; ++i) {
        /* strict rise into i, no rise out of it: one report per plateau */
        if (!(a[i] > a[i - 1] && a[i] >= a[i + 1]))
            continue;
        /* Topographic prominence: the lowest ground on each side before
         * higher ground (or the end of the curve); the peak stands
         * prominence above the higher of the two. */
        lmin = a[i];
        for (j = i; j-- > 0 && a[j] <= a[i];)
            if (a[j] < lmin)
                lmin = a[j];
        rmin = a[i];
        for (j = i + 1; j < c->n && a[j] <= a[i]; ++j)
            if (a[j] < rmin)
                rmin = a[j];
        prom = a[i] - (lmin > rmin ? lmin : rmin);
        if (prom < min_prom * gmax)
            continue;
        if (count < cap) {
            refine_max(c, q, i, &out[count]);
            out[count].prominence = prom;
        }
        ++count;
    }
    return count;
}

int ssi_fig_ductility(const ssi_model *m, const ssi_inputs *in,
                      double omega_min, double omega_max, ssi_peak *out)
{
    ssi_real p[SSI_NP];
    ssi_spec_opts o;
    int st;

    memset(out, 0, sizeof *out);
    st = ssi_constants(m, in, p);
    if (st != SSI_SUCCESS) {
        out->status = st;
        return st;
    }
    ssi_spec_opts_default(&o);
    o.omega_min = omega_min;
    o.omega_max = omega_max;
    st = ssi_peak_ductility(m, p, &o, out);
    if (st == SSI_SUCCESS &&
        !(isfinite(out->mu[0]) && isfinite(out->mu[1]) &&
          isfinite(out->omega[0]) && isfinite(out->omega[1])))
        st = SSI_ENONFINITE;
    out->status = st;
    return st;
}
