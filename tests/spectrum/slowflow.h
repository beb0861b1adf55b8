/*
 * Independent slow flow of the KB averaged equations, for the stability
 * cross-check of the spectrum tests: the Jacobian by central finite
 * differences of model->residual (never the model's analytic J), the
 * inertia of each unknown pair measured from the residual (never assumed),
 * the slow flow built from the harmonic convention of docs/model.md (not
 * from the core's code), and its eigenvalues and eigenvectors by GSL
 * (gsl_eigen_nonsymmv), not by a characteristic polynomial; and the
 * comparison of its verdict and eigenvalues with the core's
 * (sf_check_point).
 *
 * Derivation.  Each unknown pair is a complex amplitude,
 * q(tau) = Re[X(tau) e^{i Omega tau}], with z = (Re X, Im X, ...) and
 * F = (Re E, Im E, ...) (docs/model.md, "Averaged equations").  When X
 * drifts slowly, the second derivative acts as (i Omega + d/dtau)^2, so a
 * pair's inertia term -Omega^2 m X averages to
 * (-Omega^2 X + 2 i Omega X' + X'') m.  First-order KB averaging keeps
 * 2 i Omega m X' and drops X'' and the X' of the damping and foundation
 * terms (docs/model.md, "Stability (slow flow)"), so a steady state
 * E(X) = 0 is a rest point of
 *     M X' = -E(X),   M = 2 i Omega m   (per pair).
 * m is measured, not taken as 1.  With the foundation's sigma set to zero
 * (residual_sg; the frequency-dependent sigma terms are the part the slow
 * flow treats like the rest of E) the residual is exactly quadratic in
 * Omega at fixed z: J(Omega) = J0 + Omega J1 + Omega^2 J2 with J2 = -m in
 * the real form, so m = -(J(3) - 2 J(2) + J(1))/2.  That it is quadratic
 * is checked: the same difference over Omega = 2, 3, 4 must agree to 1e-9
 * relative, else sf_slow_flow refuses the model.  In the real pairs,
 * multiplying by i is the 2 x 2 block [[0, -1], [1, 0]] applied to each
 * row pair, so M = 2 Omega blockdiag([[0, -1], [1, 0]]) m, and the
 * linearisation at a steady state is A = -M^{-1} J.  A steady state is
 * stable when every eigenvalue of A has Re < 0.
 *
 * Steps.  J: central differences with h = 1e-5 max(1, max|z|).  The error
 * is h^2 |d3F|/6 (truncation) + eps |F|/h (rounding); the terms of F are
 * O(|J| max|z|), so both are ~1e-10 relative to |J| where the third
 * derivative d3F is O(1).  The describing function has a kink at
 * |delta| = 1 (docs/model.md); a central difference across it is wrong by
 * O(1), so the forward and backward differences are compared and the
 * point is flagged not smooth when they differ by more than 1e-4 |J|
 * (where smooth they differ by h |d2F| ~ 1e-5 relative).  m: a second
 * difference of an exact quadratic in Omega, so only rounding remains
 * (~1e-10 relative with the finite-difference J).
 */
#ifndef SSI_SLOWFLOW_H
#define SSI_SLOWFLOW_H

#include <math.h>
#include <string.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "ssi_continuation.h"

#define SF_N SSI_NZ_MAX

typedef struct sf_result {
    int n;
    int smooth;                    /* 0: J is not differentiable here      */
    double J[SF_N * SF_N];         /* dF/dz by central differences         */
    double mass[SF_N * SF_N];      /* inertia m of the pairs (real form)   */
    double M[SF_N * SF_N];         /* M = 2 i Omega m (real form)          */
    double A[SF_N * SF_N];         /* A = -M^{-1} J                        */
    double re[SF_N], im[SF_N];     /* eigenvalues of A                     */
    double maxre;                  /* largest real part                    */
    double kappa;                  /* Frobenius condition number of A's
                                    * eigenvector matrix (Bauer-Fike)      */
} sf_result;

/* F at (omega, z); with nosigma, the residual with sigma = 0. */
static inline void sf_residual(const ssi_model *m, const double *p,
                               double omega, const double *z, int nosigma,
                               double *F)
{
    static const double zero[SSI_NSIGMA_MAX] = {0.0};

    if (nosigma && m->nsigma > 0)
        m->residual_sg(omega, zero, zero, z, p, F, NULL, NULL);
    else
        m->residual(omega, z, p, F, NULL, NULL);
}

/* dF/dz at (omega, z) by central differences; *smooth = 0 when a forward
 * and a backward difference disagree (a kink inside [z - h, z + h]). */
static inline void sf_jacobian(const ssi_model *m, const double *p,
                               double omega, const double *z, int nosigma,
                               double *J, int *smooth)
{
    const int n = m->nz;
    double zs[SF_N], F0[SF_N], Fp[SF_N], Fm[SF_N], scale = 1.0, h;
    double jmax = 0.0, gap = 0.0;
    int i, j;

    for (i = 0; i < n; i++)
        if (fabs(z[i]) > scale)
            scale = fabs(z[i]);
    h = 1e-5 * scale;
    sf_residual(m, p, omega, z, nosigma, F0);
    for (j = 0; j < n; j++) {
        memcpy(zs, z, sizeof(double) * (size_t)n);
        zs[j] = z[j] + h;
        sf_residual(m, p, omega, zs, nosigma, Fp);
        zs[j] = z[j] - h;
        sf_residual(m, p, omega, zs, nosigma, Fm);
        for (i = 0; i < n; i++) {
            double fwd = (Fp[i] - F0[i]) / h, bwd = (F0[i] - Fm[i]) / h;
            J[i * n + j] = (Fp[i] - Fm[i]) / (2.0 * h);
            if (fabs(J[i * n + j]) > jmax)
                jmax = fabs(J[i * n + j]);
            if (fabs(fwd - bwd) > gap)
                gap = fabs(fwd - bwd);
        }
    }
    if (smooth != NULL)
        *smooth = gap <= 1e-4 * jmax;
}

/* Inertia m (real form, nz x nz) at z: -J2 of the sigma-free residual,
 * from Omega = 1, 2, 3.  Returns 0, or -1 when Omega = 2, 3, 4 give a
 * different m (the residual is not quadratic in Omega). */
static inline int sf_inertia(const ssi_model *m, const double *p,
                             const double *z, double *mass)
{
    const int n = m->nz;
    double J1[SF_N * SF_N], J2[SF_N * SF_N], J3[SF_N * SF_N];
    double J4[SF_N * SF_N], d = 0.0, mmax = 0.0;
    int i;

    sf_jacobian(m, p, 1.0, z, 1, J1, NULL);
    sf_jacobian(m, p, 2.0, z, 1, J2, NULL);
    sf_jacobian(m, p, 3.0, z, 1, J3, NULL);
    sf_jacobian(m, p, 4.0, z, 1, J4, NULL);
    for (i = 0; i < n * n; i++) {
        double a = -(J3[i] - 2.0 * J2[i] + J1[i]) / 2.0;
        double b = -(J4[i] - 2.0 * J3[i] + J2[i]) / 2.0;
        mass[i] = a;
        if (fabs(a) > mmax)
            mmax = fabs(a);
        if (fabs(a - b) > d)
            d = fabs(a - b);
    }
    return mmax > 0.0 && d <= 1e-9 * mmax ? 0 : -1;
}

/* Frobenius condition number of the complex eigenvector matrix V, through
 * its real form [[Vr, -Vi], [Vi, Vr]] (which doubles both squared norms). */
static inline double sf_kappa(const gsl_matrix_complex *V, int n)
{
    const size_t N2 = 2 * (size_t)n;
    gsl_matrix *R = gsl_matrix_alloc(N2, N2), *Inv = gsl_matrix_alloc(N2, N2);
    gsl_permutation *perm = gsl_permutation_alloc(N2);
    double nv = 0.0, ni = 0.0, kappa = INFINITY;
    int i, j, sgn;

    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            gsl_complex v = gsl_matrix_complex_get(V, (size_t)i, (size_t)j);
            gsl_matrix_set(R, (size_t)i, (size_t)j, GSL_REAL(v));
            gsl_matrix_set(R, (size_t)i, (size_t)(j + n), -GSL_IMAG(v));
            gsl_matrix_set(R, (size_t)(i + n), (size_t)j, GSL_IMAG(v));
            gsl_matrix_set(R, (size_t)(i + n), (size_t)(j + n), GSL_REAL(v));
            nv += GSL_REAL(v) * GSL_REAL(v) + GSL_IMAG(v) * GSL_IMAG(v);
        }
    if (gsl_linalg_LU_decomp(R, perm, &sgn) == GSL_SUCCESS &&
        gsl_linalg_LU_det(R, sgn) != 0.0 &&
        gsl_linalg_LU_invert(R, perm, Inv) == GSL_SUCCESS) {
        for (i = 0; i < 2 * n; i++)
            for (j = 0; j < 2 * n; j++)
                ni += gsl_matrix_get(Inv, (size_t)i, (size_t)j) *
                      gsl_matrix_get(Inv, (size_t)i, (size_t)j);
        kappa = sqrt(nv) * sqrt(ni / 2.0);
    }
    gsl_permutation_free(perm);
    gsl_matrix_free(Inv);
    gsl_matrix_free(R);
    return kappa;
}

/*
 * The slow flow at a steady state (omega, z) of m (nz even): m, M, A and
 * the eigenvalues of A.  Returns 0, or -1 when nz is odd, the sigma-free
 * residual is not quadratic in Omega, M is singular or the eigensolver
 * fails.
 */
static inline int sf_slow_flow(const ssi_model *m, const double *p,
                               double omega, const double *z, sf_result *r)
{
    const int n = m->nz;
    int i, j, sgn, rc = 0;
    gsl_matrix *Mg, *Ag;
    gsl_vector_complex *ev;
    gsl_matrix_complex *V;
    gsl_eigen_nonsymmv_workspace *w;
    gsl_permutation *perm;

    memset(r, 0, sizeof *r);
    r->n = n;
    if (n < 2 || n > SF_N || n % 2 != 0 || !(omega > 0.0) ||
        (m->nsigma > 0 && m->residual_sg == NULL))
        return -1;
    sf_jacobian(m, p, omega, z, 0, r->J, &r->smooth);
    if (sf_inertia(m, p, z, r->mass) != 0)
        return -1;
    /* M = 2 Omega blockdiag([[0, -1], [1, 0]]) m. */
    for (i = 0; i < n; i += 2)
        for (j = 0; j < n; j++) {
            r->M[i * n + j] = -2.0 * omega * r->mass[(i + 1) * n + j];
            r->M[(i + 1) * n + j] = 2.0 * omega * r->mass[i * n + j];
        }

    Mg = gsl_matrix_alloc((size_t)n, (size_t)n);
    Ag = gsl_matrix_alloc((size_t)n, (size_t)n);
    perm = gsl_permutation_alloc((size_t)n);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            gsl_matrix_set(Mg, (size_t)i, (size_t)j, r->M[i * n + j]);
            gsl_matrix_set(Ag, (size_t)i, (size_t)j, -r->J[i * n + j]);
        }
    /* A = M^{-1} (-J), column by column. */
    if (gsl_linalg_LU_decomp(Mg, perm, &sgn) != GSL_SUCCESS ||
        gsl_linalg_LU_det(Mg, sgn) == 0.0)
        rc = -1;
    for (j = 0; rc == 0 && j < n; j++) {
        gsl_vector_view c = gsl_matrix_column(Ag, (size_t)j);
        if (gsl_linalg_LU_svx(Mg, perm, &c.vector) != GSL_SUCCESS)
            rc = -1;
    }
    for (i = 0; rc == 0 && i < n; i++)
        for (j = 0; j < n; j++)
            r->A[i * n + j] = gsl_matrix_get(Ag, (size_t)i, (size_t)j);

    ev = gsl_vector_complex_alloc((size_t)n);
    V = gsl_matrix_complex_alloc((size_t)n, (size_t)n);
    w = gsl_eigen_nonsymmv_alloc((size_t)n);
    if (rc == 0 && gsl_eigen_nonsymmv(Ag, ev, V, w) != GSL_SUCCESS)
        rc = -1;
    r->maxre = -INFINITY;
    for (i = 0; rc == 0 && i < n; i++) {
        gsl_complex e = gsl_vector_complex_get(ev, (size_t)i);
        r->re[i] = GSL_REAL(e);
        r->im[i] = GSL_IMAG(e);
        if (r->re[i] > r->maxre)
            r->maxre = r->re[i];
    }
    if (rc == 0)
        r->kappa = sf_kappa(V, n);
    gsl_eigen_nonsymmv_free(w);
    gsl_matrix_complex_free(V);
    gsl_vector_complex_free(ev);
    gsl_permutation_free(perm);
    gsl_matrix_free(Ag);
    gsl_matrix_free(Mg);
    return rc;
}

/* ---- comparison with the core's verdict and slow-flow matrix ----------- */
/*
 * Tolerance of the comparison, relative to kappa ||A||_F (Bauer-Fike: an
 * error E in A moves each eigenvalue by at most kappa ||E||).  Where J is
 * smooth the finite-difference A is good to ~1e-9 relative; a kink that
 * the smoothness check lets through (gap <= 1e-4 |J|) leaves an error of
 * at most about gap/2 in J.  So eigenvalues must agree to 1e-4 kappa
 * ||A||_F, and a verdict is compared only where |max Re lambda| exceeds
 * that bound (inside it, the sign is not determined by this path).
 */
#define SF_TOL 1e-4

typedef struct sf_stats {
    int points;        /* points offered                                  */
    int failed;        /* sf_slow_flow or the core's matrix failed        */
    int kink;          /* not smooth: skipped                             */
    int marginal;      /* |max Re| within the tolerance: verdict skipped  */
    int compared;      /* verdicts compared                               */
    int mismatches;    /* core verdict != independent verdict             */
    int stable, unstable;   /* independent verdicts among the compared    */
    double worst_eig;  /* max eigenvalue distance / (kappa ||A||_F)       */
    double closest;    /* smallest |max Re|/(kappa ||A||_F) compared      */
} sf_stats;

static inline void sf_stats_init(sf_stats *s)
{
    memset(s, 0, sizeof *s);
    s->closest = INFINITY;
}

/* Eigenvalues of the core's slow-flow matrix (ssi_slow_flow_matrix with the
 * model's analytic J) into re, im.  Returns 0 or -1. */
static inline int sf_core_eigs(const ssi_model *m, const double *p,
                               double omega, const double *z, double *re,
                               double *im)
{
    const int n = m->nz;
    double F[SF_N], J[SF_N * SF_N], S[SF_N * SF_N];
    gsl_matrix *Sg;
    gsl_vector_complex *ev;
    gsl_eigen_nonsymm_workspace *w;
    int i, j, rc = 0;

    m->residual(omega, z, p, F, J, NULL);
    if (ssi_slow_flow_matrix(n, omega, J, S) != SSI_SUCCESS)
        return -1;
    Sg = gsl_matrix_alloc((size_t)n, (size_t)n);
    ev = gsl_vector_complex_alloc((size_t)n);
    w = gsl_eigen_nonsymm_alloc((size_t)n);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            gsl_matrix_set(Sg, (size_t)i, (size_t)j, S[i * n + j]);
    if (gsl_eigen_nonsymm(Sg, ev, w) != GSL_SUCCESS)
        rc = -1;
    for (i = 0; rc == 0 && i < n; i++) {
        re[i] = GSL_REAL(gsl_vector_complex_get(ev, (size_t)i));
        im[i] = GSL_IMAG(gsl_vector_complex_get(ev, (size_t)i));
    }
    gsl_eigen_nonsymm_free(w);
    gsl_vector_complex_free(ev);
    gsl_matrix_free(Sg);
    return rc;
}

/* Hausdorff distance between two eigenvalue sets of size n. */
static inline double sf_eig_distance(int n, const double *ar, const double *ai,
                                     const double *br, const double *bi)
{
    double d = 0.0;
    int i, j, pass;

    for (pass = 0; pass < 2; pass++)
        for (i = 0; i < n; i++) {
            const double *xr = pass == 0 ? ar : br, *xi = pass == 0 ? ai : bi;
            const double *yr = pass == 0 ? br : ar, *yi = pass == 0 ? bi : ai;
            double best = INFINITY;
            for (j = 0; j < n; j++) {
                double e = hypot(xr[i] - yr[j], xi[i] - yi[j]);
                if (e < best)
                    best = e;
            }
            if (!(best <= d))
                d = best;
        }
    return d;
}

/*
 * One steady state (omega, z) whose core verdict is core_stable (the
 * ssi_cont_point's stable): the independent slow flow, its eigenvalues
 * against those of the core's matrix, and its verdict against the core's,
 * into s.  Returns the independent verdict (1 stable, 0 unstable) or -1
 * when the point was not compared.
 */
static inline int sf_check_point(const ssi_model *m, const double *p,
                                 double omega, const double *z,
                                 int core_stable, sf_stats *s)
{
    sf_result r;
    double cre[SF_N], cim[SF_N], an = 0.0, scale, d;
    int i, verdict;

    s->points++;
    if (sf_slow_flow(m, p, omega, z, &r) != 0 ||
        sf_core_eigs(m, p, omega, z, cre, cim) != 0) {
        s->failed++;
        return -1;
    }
    if (!r.smooth) {
        s->kink++;
        return -1;
    }
    for (i = 0; i < r.n * r.n; i++)
        an += r.A[i] * r.A[i];
    scale = r.kappa * sqrt(an);
    d = sf_eig_distance(r.n, r.re, r.im, cre, cim) / scale;
    if (!(d <= s->worst_eig))
        s->worst_eig = d;
    if (!(fabs(r.maxre) > SF_TOL * scale)) {
        s->marginal++;
        return -1;
    }
    verdict = r.maxre < 0.0;
    s->compared++;
    if (verdict)
        s->stable++;
    else
        s->unstable++;
    if (verdict != (core_stable == 1))
        s->mismatches++;
    if (fabs(r.maxre) / scale < s->closest)
        s->closest = fabs(r.maxre) / scale;
    return verdict;
}

#endif
