/*
 * fuzz: the checks two solver harnesses share (fuzz_solver, fuzz_models):
 * finiteness, and the core's convergence contract (ssi_newton_test):
 * max|F| <= ftol, or below the rounding level of the residual's terms,
 * 64 eps max_i(|F_i| + sum_j |J_ij z_j|), where a solve at a large scale
 * stalls.  Recomputed here from the model, independently of the solver.
 */
#ifndef SSI_FUZZ_CHECKS_H
#define SSI_FUZZ_CHECKS_H

#include <float.h>
#include <math.h>
#include <stddef.h>

#include "ssi_core.h"

static inline int all_finite(int n, const ssi_real *v)
{
    int i;

    for (i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
}

/* max|F| and the rounding level 64 eps max_i (|F_i| + sum_j |J_ij z_j|)
 * of n equations with Jacobian J (row-major) at z. */
static inline void fz_levels(int n, const ssi_real *F, const ssi_real *J, const ssi_real *z,
                             double *fm, double *lvl)
{
    double t;
    int i, j;

    *fm = *lvl = 0.0;
    for (i = 0; i < n; i++) {
        t = fabs((double)F[i]);
        *fm = t > *fm ? t : *fm;
        for (j = 0; j < n; j++)
            t += fabs((double)J[(size_t)i * (size_t)n + (size_t)j] * (double)z[j]);
        *lvl = t > *lvl ? t : *lvl;
    }
#ifdef SSI_SINGLE
    *lvl *= 64.0 * (double)FLT_EPSILON;
#else
    *lvl *= 64.0 * DBL_EPSILON;
#endif
}

static inline int meets_ftol(const ssi_model *m, ssi_real omega, const ssi_real *z,
                             const ssi_real *p, ssi_real ftol)
{
    ssi_real F[SSI_NZ_MAX], J[SSI_NZ_MAX * SSI_NZ_MAX];
    double fm, lvl;

    m->residual(omega, z, p, F, J, NULL);
    fz_levels(m->nz, F, J, z, &fm, &lvl);
    return fm <= (double)ftol || fm <= lvl;
}

#endif
