/*
 * ssi host: Floquet multipliers along a harmonic-balance orbit
 * (hb_floquet.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_complex.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>

#include "hb_floquet.h"

#define FLQ_TWO_PI 6.283185307179586
#define FLQ_NB_MAX (SSI_TH_NE_MAX * (SSI_HB_SEG_MAX + 1) + 2)

/* theta in [0, 2 pi) */
static double wrap(double t)
{
    t = fmod(t, FLQ_TWO_PI);
    return t < 0.0 ? t + FLQ_TWO_PI : t;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;

    return (x > y) - (x < y);
}

/* 1 when element e (pieces of ws, yielding in the period) yields at
 * theta: the pieces start at seg_theta[0], even ones elastic. */
static int yields_at(const ssi_hb_elem_ws *ws, double theta)
{
    double t = theta;
    int j;

    while (t < ws->seg_theta[0])
        t += FLQ_TWO_PI;
    while (t >= ws->seg_theta[0] + FLQ_TWO_PI)
        t -= FLQ_TWO_PI;
    for (j = 0; j < ws->nseg; j++)
        if (t < ws->seg_theta[j + 1])
            return j % 2 == 1;
    return 0;
}

typedef struct flq_order {
    double abs;
    int k;
} flq_order;

static int cmp_order(const void *a, const void *b)
{
    double x = ((const flq_order *)a)->abs, y = ((const flq_order *)b)->abs;

    return (x < y) - (x > y);
}

int ssi_hb_floquet(const ssi_th_sys *sys, ssi_hb *s, double omega, const ssi_real *X,
                   ssi_floquet *fl)
{
    const int ny = sys->ny, ne = sys->ne, n = ny + ne;
    ssi_hb_elem_ws *ws = NULL;
    ssi_real c[SSI_HB_NC(SSI_HB_H_MAX)], F[SSI_HB_NC(SSI_HB_H_MAX)];
    double bnd[FLQ_NB_MAX], dist[SSI_FLQ_N_MAX];
    int yielding[SSI_TH_NE_MAX], state[SSI_TH_NE_MAX], nb = 0, e, i, j, k, q, rc = SSI_SUCCESS;
    gsl_matrix *Phi = NULL, *Mp = NULL, *E = NULL, *T = NULL;
    gsl_vector_complex *ev = NULL;
    gsl_eigen_nonsymm_workspace *w = NULL;
    gsl_error_handler_t *old;
    flq_order ord[SSI_FLQ_N_MAX];
    int neutral[SSI_FLQ_N_MAX];

    memset(fl, 0, sizeof *fl);
    fl->stable = -1;
    if (ne != s->m->base.ne || n > SSI_FLQ_N_MAX || ny < 1 || !(omega > 0.0))
        return SSI_EBADMODEL;
    ws = malloc(sizeof *ws * (size_t)(ne > 0 ? ne : 1));
    Phi = gsl_matrix_alloc((size_t)n, (size_t)n);
    Mp = gsl_matrix_alloc((size_t)n, (size_t)n);
    E = gsl_matrix_alloc((size_t)n, (size_t)n);
    T = gsl_matrix_alloc((size_t)n, (size_t)n);
    ev = gsl_vector_complex_alloc((size_t)n);
    w = gsl_eigen_nonsymm_alloc((size_t)n);
    if (!ws || !Phi || !Mp || !E || !T || !ev || !w) {
        rc = SSI_EBADPARAM;
        goto done;
    }
    old = gsl_set_error_handler_off();
    /* each element's pieces over the period, and the union of the events */
    bnd[nb++] = 0.0;
    for (e = 0; e < ne; e++) {
        ssi_hb_element_coefs(s, X, e, c);
        rc = ssi_hb_bilinear(s->H, c, sys->alpha[e], F, NULL, NULL, &ws[e]);
        if (rc != SSI_SUCCESS)
            goto restore;
        yielding[e] = ws[e].nseg > 1;
        if (yielding[e])
            for (j = 0; j <= ws[e].nseg && nb < FLQ_NB_MAX; j++)
                bnd[nb++] = wrap(ws[e].seg_theta[j]);
    }
    qsort(bnd, (size_t)nb, sizeof *bnd, cmp_double);
    k = 0;
    for (i = 0; i < nb; i++)
        if (k == 0 || bnd[i] - bnd[k - 1] > 1e-13)
            bnd[k++] = bnd[i];
    nb = k;
    bnd[nb++] = FLQ_TWO_PI;

    gsl_matrix_set_identity(Phi);
    for (e = 0; e < ne; e++)
        state[e] = 0;
    for (i = 0; i + 1 < nb; i++) {
        const double a = bnd[i], b = bnd[i + 1], mid = 0.5 * (a + b);

        if (!(b - a > 1e-13))
            continue;
        fl->npieces++;
        /* saltation at the onset of yield (and at the period's start for
         * an element yielding there): eta_e = D_e xi */
        for (e = 0; e < ne; e++) {
            int now = yielding[e] && yields_at(&ws[e], mid);

            if (now && (i == 0 || !state[e])) {
                for (q = 0; q < n; q++) {
                    double v = 0.0;

                    for (j = 0; j < ny; j++)
                        v += sys->D[e * ny + j] * gsl_matrix_get(Phi, (size_t)j, (size_t)q);
                    gsl_matrix_set(Phi, (size_t)(ny + e), (size_t)q, v);
                }
            }
            state[e] = now;
        }
        /* the piece's constant-coefficient variational matrix */
        gsl_matrix_set_zero(Mp);
        for (j = 0; j < ny; j++) {
            for (q = 0; q < ny; q++) {
                double v = sys->A[j * ny + q];

                for (e = 0; e < ne; e++)
                    v += sys->B[j * ne + e] * (state[e] ? sys->alpha[e] : 1.0) *
                         sys->D[e * ny + q];
                gsl_matrix_set(Mp, (size_t)j, (size_t)q, v);
            }
            for (e = 0; e < ne; e++)
                if (!state[e])
                    gsl_matrix_set(Mp, (size_t)j, (size_t)(ny + e),
                                   -(1.0 - sys->alpha[e]) * sys->B[j * ne + e]);
        }
        for (e = 0; e < ne; e++) {
            if (!state[e])
                continue;
            for (q = 0; q < n; q++) {
                double v = 0.0;

                for (j = 0; j < ny; j++)
                    v += sys->D[e * ny + j] * gsl_matrix_get(Mp, (size_t)j, (size_t)q);
                gsl_matrix_set(Mp, (size_t)(ny + e), (size_t)q, v);
            }
        }
        gsl_matrix_scale(Mp, (b - a) / omega);
        if (gsl_linalg_exponential_ss(Mp, E, GSL_PREC_DOUBLE) != GSL_SUCCESS) {
            rc = SSI_ESINGULAR;
            goto restore;
        }
        gsl_matrix_memcpy(T, Phi);
        gsl_blas_dgemm(CblasNoTrans, CblasNoTrans, 1.0, E, T, 0.0, Phi);
    }
    for (i = 0; i < n * n; i++)
        if (!isfinite(Phi->data[i / n * Phi->tda + i % n])) {
            rc = SSI_ENONFINITE;
            goto restore;
        }
    if (gsl_eigen_nonsymm(Phi, ev, w) != GSL_SUCCESS) {
        rc = SSI_ESINGULAR;
        goto restore;
    }
    fl->n = n;
    for (k = 0; k < n; k++) {
        gsl_complex z = gsl_vector_complex_get(ev, (size_t)k);

        ord[k].abs = hypot(GSL_REAL(z), GSL_IMAG(z));
        ord[k].k = k;
    }
    qsort(ord, (size_t)n, sizeof *ord, cmp_order);
    for (k = 0; k < n; k++) {
        gsl_complex z = gsl_vector_complex_get(ev, (size_t)ord[k].k);

        fl->mr[k] = GSL_REAL(z);
        fl->mi[k] = GSL_IMAG(z);
        dist[k] = hypot(fl->mr[k] - 1.0, fl->mi[k]);
        neutral[k] = 0;
    }
    /* the neutral multipliers: elastic elements with alpha < 1 and the
     * gauge's directions */
    fl->nneutral = s->ngauge;
    if (s->odd) {
        /* odd harmonics hold the means at 0, so the solve pinned no
         * direction; the family of the time-domain equations is the same:
         * one direction per alpha = 0 yielding element, at most ns */
        for (e = 0; e < ne && fl->nneutral < s->m->ns; e++)
            if (yielding[e] && sys->alpha[e] == 0.0)
                fl->nneutral++;
    }
    for (e = 0; e < ne; e++)
        if (!yielding[e] && sys->alpha[e] < 1.0)
            fl->nneutral++;
    if (fl->nneutral > n)
        fl->nneutral = n;
    for (q = 0; q < fl->nneutral; q++) {
        int best = -1;

        for (k = 0; k < n; k++)
            if (!neutral[k] && (best < 0 || dist[k] < dist[best]))
                best = k;
        if (best < 0) /* nneutral <= n: not reached */
            break;
        neutral[best] = 1;
        if (dist[best] > fl->neutral_dev)
            fl->neutral_dev = dist[best];
    }
    for (k = 0; k < n; k++)
        if (!neutral[k] && ord[k].abs > fl->rho)
            fl->rho = ord[k].abs;
    if (fl->neutral_dev > 1e-6)
        fl->stable = -1;
    else if (fl->rho < 1.0 - SSI_FLQ_TOL)
        fl->stable = 1;
    else if (fl->rho > 1.0 + SSI_FLQ_TOL)
        fl->stable = 0;
    else
        fl->stable = -1;
restore:
    gsl_set_error_handler(old);
done:
    free(ws);
    gsl_matrix_free(Phi);
    gsl_matrix_free(Mp);
    gsl_matrix_free(E);
    gsl_matrix_free(T);
    gsl_vector_complex_free(ev);
    if (w)
        gsl_eigen_nonsymm_free(w);
    return rc;
}
