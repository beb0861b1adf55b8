/*
 * ssi core: helpers shared by the core's own modules (Newton and
 * continuation).  Not part of the public API.
 */
#ifndef SSI_INTERNAL_H
#define SSI_INTERNAL_H

#include <float.h>
#include <stddef.h>
#include "ssi_gen.h"

/* The working precision's unit roundoff. */
#ifdef SSI_SINGLE
#define SSI_EPS FLT_EPSILON
#else
#define SSI_EPS DBL_EPSILON
#endif

/* 1 if all n entries of v are finite. */
int ssi_all_finite(int n, const ssi_real *v);

/* Gaussian elimination with partial pivoting of a (row-major n x n) in
 * place: L below the diagonal, U on and above it, 1/U_kk in rdiag.  The
 * interchanges go to piv and/or b (each nullable), the elimination to b.
 * Statuses of ssi_lu_solve_w. */
int ssi_lu_eliminate(int n, ssi_real *a, ssi_real *b, int *piv, ssi_real *rdiag);
/* The same on a and b already checked finite, with amax = max |a_ij|. */
int ssi_lu_eliminate_scaled(int n, ssi_real *a, ssi_real *b, int *piv, ssi_real *rdiag,
                            ssi_real amax);
/* Step k of the elimination's pivot search: the row p >= k of largest
 * |a_pk|, swapped with row k (whole rows; b's entries too, b nullable).
 * 0 if that |a_pk| is not above tol. */
static inline int ssi_lu_pivot(int n, ssi_real *a, ssi_real *b, int k, ssi_real tol, int *pk)
{
    ssi_real t;
    int i, j, p = k;

    for (i = k + 1; i < n; i++)
        if (SSI_FABS(a[i * n + k]) > SSI_FABS(a[p * n + k]))
            p = i;
    if (!(SSI_FABS(a[p * n + k]) > tol))
        return 0;
    *pk = p;
    if (p != k) {
        for (j = 0; j < n; j++) {
            t = a[k * n + j];
            a[k * n + j] = a[p * n + j];
            a[p * n + j] = t;
        }
        if (b != 0) {
            t = b[k];
            b[k] = b[p];
            b[p] = t;
        }
    }
    return 1;
}

/* U x = b in place (U and 1/U_kk from ssi_lu_eliminate). */
int ssi_lu_back(int n, const ssi_real *a, const ssi_real *rdiag, ssi_real *b);
/* max |v_i| over n entries (0 for n <= 0; NaN entries passed over). */
ssi_real ssi_maxabs(int n, const ssi_real *v);


/* Rounding level of the residual F at z with Jacobian J (n x n, row-major):
 * 64 eps max_i(|F_i| + sum_j |J_ij z_j|).  A solve that stalls below it has
 * converged as far as the arithmetic allows, whatever ftol says, so the
 * convergence tests stay reachable at any scale of forcing and unknowns. */
ssi_real ssi_fround(int n, const ssi_real *z, const ssi_real *F,
                    const ssi_real *J);

#endif
