/*
 * ssi core: helpers shared by the core's own modules (Newton and
 * continuation).  Not part of the public API.
 */
#ifndef SSI_INTERNAL_H
#define SSI_INTERNAL_H

#include "ssi_gen.h"

/* 1 if all n entries of v are finite. */
int ssi_all_finite(int n, const ssi_real *v);
/* max |v_i| over n entries (0 for n <= 0). */
ssi_real ssi_maxabs(int n, const ssi_real *v);

/* Rounding level of the residual F at z with Jacobian J (n x n, row-major):
 * 64 eps max_i(|F_i| + sum_j |J_ij z_j|).  A solve that stalls below it has
 * converged as far as the arithmetic allows, whatever ftol says, so the
 * convergence tests stay reachable at any scale of forcing and unknowns. */
ssi_real ssi_fround(int n, const ssi_real *z, const ssi_real *F,
                    const ssi_real *J);

#endif
