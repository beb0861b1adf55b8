/*
 * Shared helpers of the ssi tests: a seeded deterministic RNG, random Table 1
 * inputs, worst-error bookkeeping and the independent GSL (complex LU)
 * solutions of eqs. (1)-(5) that the generated code is checked against.
 */
#ifndef SSI_TESTUTIL_H
#define SSI_TESTUTIL_H

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "ssi_core.h"

/* ---- deterministic RNG (splitmix64): same sequence on every platform ---- */
typedef struct tu_rng {
    uint64_t s;
} tu_rng;

static inline void tu_seed(tu_rng *r, uint64_t seed) { r->s = seed; }

static inline uint64_t tu_next(tu_rng *r)
{
    uint64_t z = (r->s += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    return z ^ (z >> 31);
}

/* Uniform in [lo, hi). */
static inline double tu_uniform(tu_rng *r, double lo, double hi)
{
    double u = (double)(tu_next(r) >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
}

/* Random building inputs over the ranges the brief asks for; the rest keep
 * their defaults (callers override what they vary). */
static inline void tu_random_inputs(tu_rng *r, ssi_inputs *in)
{
    ssi_inputs_default(in);
    in->h_ratio = tu_uniform(r, 0.5, 6.0);
    in->chi = tu_uniform(r, 2.0, 200.0);
    in->nu = tu_uniform(r, 0.0, 0.49);
    in->density_ratio = tu_uniform(r, 0.05, 0.5);
    in->omega_theta = tu_uniform(r, 0.3, 2.0);
    in->ebar = tu_uniform(r, 0.0, 0.9 * in->omega_theta);
    in->gyration_ratio = tu_uniform(r, 0.3, 1.2);
    in->floor_gyration_ratio = tu_uniform(r, 0.0, 1.0);
}

/* ---- models ------------------------------------------------------------- */
static inline int tu_is(const ssi_model *m, const char *name)
{
    return m != NULL && m->name != NULL && strcmp(m->name, name) == 0;
}

/* ---- worst-error bookkeeping -------------------------------------------- */
typedef struct tu_worst {
    double err;        /* worst value seen (error, or error/tolerance)       */
    char where[384];   /* description of the case that produced it           */
} tu_worst;

static inline void tu_worst_init(tu_worst *w)
{
    w->err = 0.0;
    w->where[0] = '\0';
}

/* Record err if it is the worst so far (a NaN error always counts as worst). */
static inline void tu_worst_update(tu_worst *w, double err, const char *fmt, ...)
{
    if (err > w->err || (isnan(err) && !isnan(w->err))) {
        va_list ap;
        w->err = err;
        va_start(ap, fmt);
        vsnprintf(w->where, sizeof w->where, fmt, ap);
        va_end(ap);
    }
}

/* err <= tol, treating NaN as a failure. */
static inline int tu_ok(double err, double tol) { return err <= tol; }

static inline double tu_maxabs(int n, const double *v)
{
    double m = 0.0;
    int i;
    for (i = 0; i < n; ++i)
        if (!(fabs(v[i]) <= m))
            m = fabs(v[i]); /* also propagates NaN */
    return m;
}

/* ---- complex linear algebra via GSL --------------------------------------- */
/* Solve A x = b (n x n, row-major, complex) with gsl_linalg_complex_LU_*.
 * Returns 0 on success, nonzero when GSL reports an error (singular). */
static inline int tu_csolve(int n, const gsl_complex *a, const gsl_complex *b,
                            gsl_complex *x)
{
    gsl_matrix_complex *m = gsl_matrix_complex_alloc((size_t)n, (size_t)n);
    gsl_vector_complex *vb = gsl_vector_complex_alloc((size_t)n);
    gsl_vector_complex *vx = gsl_vector_complex_alloc((size_t)n);
    gsl_permutation *perm = gsl_permutation_alloc((size_t)n);
    int i, j, sig, rc;

    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j)
            gsl_matrix_complex_set(m, (size_t)i, (size_t)j, a[i * n + j]);
        gsl_vector_complex_set(vb, (size_t)i, b[i]);
    }
    rc = gsl_linalg_complex_LU_decomp(m, perm, &sig);
    if (rc == 0)
        rc = gsl_linalg_complex_LU_solve(m, perm, vb, vx);
    if (rc == 0)
        for (i = 0; i < n; ++i)
            x[i] = gsl_vector_complex_get(vx, (size_t)i);
    gsl_permutation_free(perm);
    gsl_vector_complex_free(vx);
    gsl_vector_complex_free(vb);
    gsl_matrix_complex_free(m);
    return rc;
}

static inline gsl_complex tu_c(double re, double im) { return gsl_complex_rect(re, im); }

/* Floor rotary inertia of eq. (2): I1 for "rotary", 0 for "paper". */
static inline double tu_i1(const ssi_model *m, const double *p)
{
    return tu_is(m, "rotary") ? p[SSI_P_I1] : 0.0;
}

/* ---- independent sigma path, eqs. (1)-(3) --------------------------------- */
/* H = Ub + h1 Ph from (1)-(2) with Ug = 0, X = 1; G = T0 from (3) with T = 1.
 * Returns 0 on success. */
static inline int tu_ref_hg(const ssi_model *m, const double *p, double w,
                            gsl_complex *h, gsl_complex *g)
{
    const double w2 = w * w, h1 = p[SSI_P_H1], j1 = p[SSI_P_J1];
    const double i1 = tu_i1(m, p);
    gsl_complex a[4], b[2], x[2];
    int rc;

    /* eq. (1): (-W^2 + i W Cv + Kv) Ub - W^2 h1 Ph = W^2 X           */
    a[0] = tu_c(-w2 + p[SSI_P_KV], w * p[SSI_P_CV]);
    a[1] = tu_c(-w2 * h1, 0.0);
    /* eq. (2): -W^2 h1 Ub + (-W^2 (I1 + h1^2) + i W Cphi + Kphi) Ph
     *          = W^2 h1 X                                               */
    a[2] = tu_c(-w2 * h1, 0.0);
    a[3] = tu_c(-w2 * (i1 + h1 * h1) + p[SSI_P_KPHI], w * p[SSI_P_CPHI]);
    b[0] = tu_c(w2, 0.0);
    b[1] = tu_c(w2 * h1, 0.0);
    rc = tu_csolve(2, a, b, x);
    if (rc != 0)
        return rc;
    *h = gsl_complex_add(x[0], gsl_complex_mul_real(x[1], h1));

    /* eq. (3): (-W^2 J1 + i W Ctheta + Ktheta) T0 = W^2 J1 T          */
    a[0] = tu_c(-w2 * j1 + p[SSI_P_KTHETA], w * p[SSI_P_CTHETA]);
    b[0] = tu_c(w2 * j1, 0.0);
    rc = tu_csolve(1, a, b, x);
    if (rc != 0)
        return rc;
    *g = x[0];
    return 0;
}

/* d H/d W and d G/d W by implicit differentiation of the same systems,
 * A x' = b' - A' x, solved with GSL: an exact derivative path that shares no
 * code with the generated closed forms. */
static inline int tu_ref_dhg(const ssi_model *m, const double *p, double w,
                             gsl_complex h, gsl_complex g, gsl_complex *dh,
                             gsl_complex *dg)
{
    const double w2 = w * w, h1 = p[SSI_P_H1], j1 = p[SSI_P_J1];
    const double i1 = tu_i1(m, p);
    gsl_complex a[4], b[2], x[2], r[2], ag, dag;
    int rc;

    a[0] = tu_c(-w2 + p[SSI_P_KV], w * p[SSI_P_CV]);
    a[1] = tu_c(-w2 * h1, 0.0);
    a[2] = tu_c(-w2 * h1, 0.0);
    a[3] = tu_c(-w2 * (i1 + h1 * h1) + p[SSI_P_KPHI], w * p[SSI_P_CPHI]);
    b[0] = tu_c(w2, 0.0);
    b[1] = tu_c(w2 * h1, 0.0);
    rc = tu_csolve(2, a, b, x);
    if (rc != 0)
        return rc;
    /* r = b' - A' x */
    r[0] = gsl_complex_sub(tu_c(2.0 * w, 0.0),
                           gsl_complex_add(gsl_complex_mul(tu_c(-2.0 * w, p[SSI_P_CV]), x[0]),
                                           gsl_complex_mul_real(x[1], -2.0 * w * h1)));
    r[1] = gsl_complex_sub(
        tu_c(2.0 * w * h1, 0.0),
        gsl_complex_add(gsl_complex_mul_real(x[0], -2.0 * w * h1),
                        gsl_complex_mul(tu_c(-2.0 * w * (i1 + h1 * h1), p[SSI_P_CPHI]),
                                        x[1])));
    rc = tu_csolve(2, a, r, b);
    if (rc != 0)
        return rc;
    *dh = gsl_complex_add(b[0], gsl_complex_mul_real(b[1], h1));
    (void)h;

    ag = tu_c(-w2 * j1 + p[SSI_P_KTHETA], w * p[SSI_P_CTHETA]);
    dag = tu_c(-2.0 * w * j1, p[SSI_P_CTHETA]);
    r[0] = gsl_complex_sub(tu_c(2.0 * w * j1, 0.0), gsl_complex_mul(dag, g));
    rc = tu_csolve(1, &ag, r, b);
    if (rc != 0)
        return rc;
    *dg = b[0];
    return 0;
}

/* d sigma / d W from H, G and their derivatives. */
static inline void tu_dsigma_from_hg(double w, gsl_complex h, gsl_complex g,
                                     gsl_complex dh, gsl_complex dg, double *ds)
{
    ds[0] = -GSL_IMAG(dh) / w + GSL_IMAG(h) / (w * w);
    ds[1] = -GSL_REAL(dh);
    ds[2] = -GSL_IMAG(g) - w * GSL_IMAG(dg);
    ds[3] = -2.0 * w * GSL_REAL(g) - w * w * GSL_REAL(dg);
}

/* sigma from H and G, eqs. (9), (10), (19), (20). */
static inline void tu_sigma_from_hg(double w, gsl_complex h, gsl_complex g,
                                    double *s)
{
    s[0] = -GSL_IMAG(h) / w;         /* sigma1 */
    s[1] = -GSL_REAL(h);             /* sigma2 */
    s[2] = -w * GSL_IMAG(g);         /* sigma3 */
    s[3] = -w * w * GSL_REAL(g);     /* sigma4 */
}

/* ---- independent linear (alpha = 1) solution of the full system ---------- */
/* Solve eqs. (1)-(5) (rigid: (4)-(5) with Ub = Ph = T0 = 0) with GSL complex LU
 * at omega = w for the constants p; output z = (Re X, Im X, Re pe T, Im pe T).
 * Returns 0 on success. */
static inline int tu_ref_linear(const ssi_model *m, const double *p, double w,
                                double *z)
{
    const double w2 = w * w, h1 = p[SSI_P_H1], j1 = p[SSI_P_J1];
    const double eta = p[SSI_P_ETA];
    const double k1 = 1.0 / (2.0 + eta), k2 = (1.0 + eta) / (2.0 + eta);
    const double c1 = 2.0 * p[SSI_P_ZETA_X];
    const double oth = p[SSI_P_OMEGA_THETA];
    const double cth = 2.0 * p[SSI_P_ZETA_THETA] * j1 * oth;
    const double pe = oth * sqrt(j1);
    const double ug = -p[SSI_P_GA] / w2;     /* Ga cos(W t) = d2 ug/dt2 */
    const double i1 = tu_i1(m, p);
    gsl_complex a[25], b[5], x[5];
    gsl_complex xx, tt;
    int rc, i;

    for (i = 0; i < 25; ++i)
        a[i] = tu_c(0.0, 0.0);
    if (tu_is(m, "rigid")) {
        /* unknowns (X, T) */
        /* eq. (4) */
        a[0] = tu_c(-w2 + k1 + k2, w * c1);
        a[1] = tu_c(pe * (k1 - k2), 0.0);
        b[0] = tu_c(w2 * ug, 0.0);
        /* eq. (5) */
        a[2] = tu_c(pe * (k1 - k2), 0.0);
        a[3] = tu_c(-w2 * j1 + pe * pe * (k1 + k2), w * cth);
        b[1] = tu_c(0.0, 0.0);
        rc = tu_csolve(2, a, b, x);
        if (rc != 0)
            return rc;
        xx = x[0];
        tt = x[1];
    } else {
        /* unknowns (Ub, Ph, T0, X, T), row-major 5 x 5 */
#define A5(r, c) a[(r) * 5 + (c)]
        /* eq. (1) */
        A5(0, 0) = tu_c(-w2 + p[SSI_P_KV], w * p[SSI_P_CV]);
        A5(0, 1) = tu_c(-w2 * h1, 0.0);
        A5(0, 3) = tu_c(-w2, 0.0);
        b[0] = tu_c(w2 * ug, 0.0);
        /* eq. (2) */
        A5(1, 0) = tu_c(-w2 * h1, 0.0);
        A5(1, 1) = tu_c(-w2 * (i1 + h1 * h1) + p[SSI_P_KPHI], w * p[SSI_P_CPHI]);
        A5(1, 3) = tu_c(-w2 * h1, 0.0);
        b[1] = tu_c(w2 * h1 * ug, 0.0);
        /* eq. (3) */
        A5(2, 2) = tu_c(-w2 * j1 + p[SSI_P_KTHETA], w * p[SSI_P_CTHETA]);
        A5(2, 4) = tu_c(-w2 * j1, 0.0);
        b[2] = tu_c(0.0, 0.0);
        /* eq. (4) */
        A5(3, 0) = tu_c(-w2, 0.0);
        A5(3, 1) = tu_c(-w2 * h1, 0.0);
        A5(3, 3) = tu_c(-w2 + k1 + k2, w * c1);
        A5(3, 4) = tu_c(pe * (k1 - k2), 0.0);
        b[3] = tu_c(w2 * ug, 0.0);
        /* eq. (5) */
        A5(4, 2) = tu_c(-w2 * j1, 0.0);
        A5(4, 3) = tu_c(pe * (k1 - k2), 0.0);
        A5(4, 4) = tu_c(-w2 * j1 + pe * pe * (k1 + k2), w * cth);
        b[4] = tu_c(0.0, 0.0);
#undef A5
        rc = tu_csolve(5, a, b, x);
        if (rc != 0)
            return rc;
        xx = x[3];
        tt = x[4];
    }
    /* Gamma_x = X, Gamma_theta = pe T (theta_y = delta_y / p). */
    z[0] = GSL_REAL(xx);
    z[1] = GSL_IMAG(xx);
    z[2] = pe * GSL_REAL(tt);
    z[3] = pe * GSL_IMAG(tt);
    return 0;
}

/* Amplitudes of the element displacements, eqs. (18), (22): A3 = |delta1|,
 * A4 = |delta2| computed directly from z. */
static inline double tu_a3(const double *z) { return hypot(z[0] + z[2], z[1] + z[3]); }
static inline double tu_a4(const double *z) { return hypot(z[0] - z[2], z[1] - z[3]); }

/* Final line of every test. */
static inline int tu_finish(const char *test, int failures)
{
    if (failures == 0)
        printf("%s: PASS\n", test);
    else
        printf("%s: FAIL (%d failed checks)\n", test, failures);
    return failures == 0 ? 0 : 1;
}

#endif
