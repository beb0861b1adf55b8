/*
 * ssi host: the generic time-domain system of a built-in variant (from its
 * generated td_jac/td_rhs/td_delta, eqs. (1)-(7)), the harmonic balance of
 * any such system with describing-function elements (eq. (25)), and the
 * initial states of a time history (rest, or on a harmonic state); see
 * timehistory.h.
 */
#include "timehistory.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "hysteresis.h"

#define NY SSI_TH_NY_MAX
#define NE SSI_TH_NE_MAX
#define TH_PI 3.14159265358979323846

static int variant_ok(const ssi_model *m)
{
    return m != 0 && m->ny > 0 && m->ny <= SSI_NY_MAX && m->td_rhs != 0 &&
           m->td_jac != 0 && m->td_delta != 0 && m->np == SSI_NP;
}

/* The variants' equations are linear in x, f and ug_acc, so td_jac gives
 * A = d rhs/dx, B = d rhs/df, D = d delta/dx, one evaluation of td_rhs at
 * x = 0, f = 0, ug_acc = 1 the ground column, and td_delta at the unit
 * vectors the rows of (Gamma_x, Gamma_theta). */
int ssi_th_sys_variant(const ssi_model *m, const ssi_real *p, ssi_th_sys *s)
{
    ssi_real a[SSI_NY_MAX * SSI_NY_MAX], b[SSI_NY_MAX * 2], d[2 * SSI_NY_MAX];
    ssi_real x[SSI_NY_MAX], dx[SSI_NY_MAX], f0[2] = {0, 0}, dl[2], gm[2];
    int i, j, n;

    if (!variant_ok(m))
        return SSI_TH_EBADMODEL;
    memset(s, 0, sizeof *s);
    n = m->ny;
    s->ny = n;
    s->ne = 2;
    s->nq = 2;
    m->td_jac(p, a, b, d);
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j)
            s->A[i * n + j] = (double)a[i * n + j];
        s->B[i * 2] = (double)b[i * 2];
        s->B[i * 2 + 1] = (double)b[i * 2 + 1];
        s->D[i] = (double)d[i];
        s->D[n + i] = (double)d[n + i];
        x[i] = 0;
    }
    m->td_rhs(x, (ssi_real)1, f0, p, dx);
    for (i = 0; i < n; ++i)
        s->G2[i] = (double)dx[i];
    for (j = 0; j < n; ++j) {
        for (i = 0; i < n; ++i)
            x[i] = (ssi_real)(i == j);
        m->td_delta(x, p, dl, gm);
        s->Qm[j] = (double)gm[0];
        s->Qm[n + j] = (double)gm[1];
    }
    s->acc = (double)p[SSI_P_GA];
    s->alpha[0] = s->alpha[1] = (double)p[SSI_P_ALPHA];
    return SSI_TH_OK;
}

void ssi_th_describing(double alpha, double a, double *out)
{
    ssi_real df[4];

    ssi_gen_df((ssi_real)(a * a), (ssi_real)alpha, df);
    out[0] = (double)df[0];   /* c = C(A)/A  */
    out[1] = -(double)df[1];  /* -s = -S(A)/A: N = c - i s, eq. (25) */
}

int ssi_th_harmonic_sys(const ssi_th_sys *s, double omega, const double *N,
                        ssi_th_harm *h)
{
    gsl_matrix_complex *a;
    gsl_vector_complex *b, *x;
    gsl_permutation *perm;
    int i, j, k, n, sig, rc = SSI_TH_OK;

    if (s == 0 || s->ny < 1 || s->ny > NY || s->ne < 0 || s->ne > NE ||
        s->nq < 0 || s->nq > SSI_TH_NQ_MAX)
        return SSI_TH_EBADMODEL;
    if (!(omega > 0.0) || !isfinite(omega))
        return SSI_TH_EBADPARAM;
    n = s->ny;
    a = gsl_matrix_complex_alloc((size_t)n, (size_t)n);
    b = gsl_vector_complex_alloc((size_t)n);
    x = gsl_vector_complex_alloc((size_t)n);
    perm = gsl_permutation_alloc((size_t)n);
    if (a == 0 || b == 0 || x == 0 || perm == 0) {
        rc = SSI_TH_ENOMEM;
        goto done;
    }
    /* i Omega X = A X + B diag(N) D X + F. */
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            double re = -s->A[i * n + j], im = 0.0;
            for (k = 0; k < s->ne; ++k) {
                re -= s->B[i * s->ne + k] * N[2 * k] * s->D[k * n + j];
                im -= s->B[i * s->ne + k] * N[2 * k + 1] * s->D[k * n + j];
            }
            if (i == j)
                im += omega;
            gsl_matrix_complex_set(a, (size_t)i, (size_t)j,
                                   gsl_complex_rect(re, im));
        }
        gsl_vector_complex_set(
            b, (size_t)i,
            gsl_complex_rect(s->acc * (s->G2[i] - s->G0[i] / (omega * omega)),
                             -s->acc * s->G1[i] / omega));
    }
    {
        gsl_error_handler_t *old = gsl_set_error_handler_off();
        int e = gsl_linalg_complex_LU_decomp(a, perm, &sig);
        if (e == 0)
            e = gsl_linalg_complex_LU_solve(a, perm, b, x);
        gsl_set_error_handler(old);
        if (e != 0) {
            rc = SSI_TH_ESINGULAR;
            goto done;
        }
    }
    h->ny = n;
    h->nq = s->nq;
    h->ne = s->ne;
    for (i = 0; i < n; ++i) {
        gsl_complex v = gsl_vector_complex_get(x, (size_t)i);
        h->xr[i] = GSL_REAL(v);
        h->xi[i] = GSL_IMAG(v);
        if (!isfinite(h->xr[i]) || !isfinite(h->xi[i]))
            rc = SSI_TH_ESINGULAR;
    }
    /* (Gamma, delta) = (Qm X, D X), linear. */
    for (k = 0; k < s->nq + s->ne; ++k) {
        const double *row = k < s->nq ? s->Qm + k * n : s->D + (k - s->nq) * n;
        double re = 0.0, im = 0.0;
        for (j = 0; j < n; ++j) {
            re += row[j] * h->xr[j];
            im += row[j] * h->xi[j];
        }
        h->qr[k] = re;
        h->qi[k] = im;
    }
done:
    if (perm != 0)
        gsl_permutation_free(perm);
    if (x != 0)
        gsl_vector_complex_free(x);
    if (b != 0)
        gsl_vector_complex_free(b);
    if (a != 0)
        gsl_matrix_complex_free(a);
    return rc;
}

int ssi_th_harmonic(const ssi_model *m, const ssi_real *p, double omega,
                    const double *N, ssi_th_harm *h)
{
    ssi_th_sys s;
    int rc = ssi_th_sys_variant(m, p, &s);

    return rc != SSI_TH_OK ? rc : ssi_th_harmonic_sys(&s, omega, N, h);
}

void ssi_th_init_rest(const ssi_model *m, ssi_th_init *init)
{
    (void)m;
    memset(init, 0, sizeof *init);
}

void ssi_th_init_harmonic_sys(const ssi_th_sys *s, const ssi_th_harm *h,
                              ssi_th_init *init)
{
    int i, k;

    memset(init, 0, sizeof *init);
    for (i = 0; i < h->ny && i < NY; ++i)
        init->x[i] = h->xr[i];
    for (k = 0; k < s->ne && k < h->ne; ++k) {
        /* delta_k(tau) = a cos(Omega tau + phi): the element comes from
         * rest to +a, goes round -a -> +a (a kinematic-hardening loop is
         * stable after one reversal) and then to its value at tau = 0,
         * each leg monotone so the return mapping is exact. */
        const int q = h->nq + k;
        double a = hypot(h->qr[q], h->qi[q]);
        double phi = atan2(h->qi[q], h->qr[q]);
        ssi_hyst e;

        ssi_hyst_init(&e, s->alpha[k]);
        if (phi < 0.0)
            phi += 2.0 * TH_PI;
        ssi_hyst_commit(&e, 0.0, a, 0);
        ssi_hyst_commit(&e, a, -a, 0);
        ssi_hyst_commit(&e, -a, a, 0);
        if (phi <= TH_PI) {
            ssi_hyst_commit(&e, a, a * cos(phi), 0);
        } else {
            ssi_hyst_commit(&e, a, -a, 0);
            ssi_hyst_commit(&e, -a, a * cos(phi), 0);
        }
        init->xp[k] = e.xp;
    }
}

void ssi_th_init_harmonic(const ssi_model *m, const ssi_real *p,
                          const ssi_th_harm *h, ssi_th_init *init)
{
    ssi_th_sys s;

    if (ssi_th_sys_variant(m, p, &s) != SSI_TH_OK) {
        memset(init, 0, sizeof *init);
        return;
    }
    ssi_th_init_harmonic_sys(&s, h, init);
}
