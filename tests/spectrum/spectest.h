/*
 * Shared helpers of the spectrum tests: the independent solvers and checks
 * the continuation is held against (GSL's MINPACK HYBRD root finder; the
 * independent slow flow is slowflow.h) and a pass/fail tally.
 */
#ifndef SSI_SPECTEST_H
#define SSI_SPECTEST_H

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

#include "ssi_continuation.h"

typedef struct st_tally {
    int checks, failures;
} st_tally;

static inline void st_check(st_tally *t, int ok, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));
static inline void st_check(st_tally *t, int ok, const char *fmt, ...)
{
    va_list ap;
    t->checks++;
    if (ok)
        return;
    t->failures++;
    fputs("FAIL: ", stdout);
    va_start(ap, fmt);
    vprintf(fmt, ap);
    va_end(ap);
    fputc('\n', stdout);
}

/* ---- HYBRD (gsl_multiroot_fsolver_hybrid) at fixed omega ----------------- */
struct st_fixed {
    const ssi_model *m;
    const double *p;
    double omega;
};

static int st_fixed_f(const gsl_vector *x, void *params, gsl_vector *f)
{
    const struct st_fixed *c = (const struct st_fixed *)params;
    double z[SSI_NZ_MAX] = {0}, F[SSI_NZ_MAX] = {0};
    int i, n = c->m->nz;

    for (i = 0; i < n; i++)
        z[i] = gsl_vector_get(x, (size_t)i);
    c->m->residual(c->omega, z, c->p, F, NULL, NULL);
    for (i = 0; i < n; i++)
        gsl_vector_set(f, (size_t)i, F[i]);
    return GSL_SUCCESS;
}

/*
 * Solve F(z; omega) = 0 with HYBRD (derivative-free MINPACK hybrid method,
 * the algorithm behind IMSL ZSPOW) from z0; the root goes to z.  Stops at
 * max|F| <= 1e-14 or when HYBRD can make no more progress (it is then at
 * its rounding floor).  Returns 0 when max|F| <= ftol_accept.
 */
static inline int st_hybrd(const ssi_model *m, const double *p, double omega,
                           const double *z0, double *z, double ftol_accept,
                           double *fnorm_out)
{
    const int n = m->nz;
    struct st_fixed c;
    gsl_multiroot_function fn;
    gsl_multiroot_fsolver *s;
    gsl_vector *x = gsl_vector_alloc((size_t)n);
    int i, it, rc = 0;
    double fnorm = INFINITY;

    c.m = m;
    c.p = p;
    c.omega = omega;
    fn.f = st_fixed_f;
    fn.n = (size_t)n;
    fn.params = &c;
    for (i = 0; i < n; i++)
        gsl_vector_set(x, (size_t)i, z0[i]);
    s = gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrid, (size_t)n);
    gsl_multiroot_fsolver_set(s, &fn, x);
    for (it = 0; it < 500; it++) {
        if (gsl_multiroot_test_residual(s->f, 1e-14) == GSL_SUCCESS)
            break;
        rc = gsl_multiroot_fsolver_iterate(s);
        if (rc != GSL_SUCCESS)
            break;
    }
    fnorm = 0.0;
    for (i = 0; i < n; i++) {
        z[i] = gsl_vector_get(s->x, (size_t)i);
        if (fabs(gsl_vector_get(s->f, (size_t)i)) > fnorm)
            fnorm = fabs(gsl_vector_get(s->f, (size_t)i));
    }
    gsl_multiroot_fsolver_free(s);
    gsl_vector_free(x);
    if (fnorm_out != NULL)
        *fnorm_out = fnorm;
    return fnorm <= ftol_accept ? 0 : -1;
}

static inline double st_maxdiff(int n, const double *a, const double *b)
{
    double d = 0.0;
    int i;
    for (i = 0; i < n; i++)
        if (!(fabs(a[i] - b[i]) <= d))
            d = fabs(a[i] - b[i]);
    return d;
}

#endif
