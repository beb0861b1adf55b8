/*
 * ssi host: the start of a point in an Omega sweep, extrapolated from the
 * last converged points (ssi-bench's starts and their tests).
 *
 * On ssi-bench's 10,000-point grid (step 2.95e-4) the quadratic
 * (three-point) predictor still leaves max|F| of 1e-8 .. 1.5e-7 between
 * Omega = 0.2 and 0.7, where the resonance makes the third derivative of
 * the path large; the quartic one (five points, SSI_PREDICT_ORDER) meets
 * ftol = 1e-10 at about 98 % of the points, so the solve returns on its
 * first evaluation there (docs/performance.md).
 *
 * The history must be better than ftol: a point accepted on max|F| <= ftol
 * is off the path by up to |J^-1| ftol, and the quartic weights
 * (5, -10, 10, -5, 1) amplify that 31-fold.  ssi_predict_history gives the
 * Newton-corrected point from the F and J of the solve's last evaluation,
 * one 4 x 4 solve and no evaluation: that is what a sweep keeps for its
 * predictor, while the verified z is what it returns.
 */
#ifndef SSI_SWEEP_PREDICT_H
#define SSI_SWEEP_PREDICT_H

#include "ssi_core.h"

/* Extrapolation order of ssi-bench's default start (--start quartic). */
#define SSI_PREDICT_ORDER 4

/* Lagrange extrapolation to wt through the q + 1 points (w[j], z[j ld ..
 * j ld + n - 1]), j = 0..q, in any order (distinct w): out[0..n-1].
 * q = 0 copies the point, q = 1 is the secant. */
static inline void ssi_predict(int q, const double *w, const double *z,
                               int ld, int n, double wt, double *out)
{
    int j, l, k;

    for (k = 0; k < n; ++k)
        out[k] = 0.0;
    for (j = 0; j <= q; ++j) {
        double c = 1.0;

        for (l = 0; l <= q; ++l)
            if (l != j)
                c *= (wt - w[l]) / (w[j] - w[l]);
        for (k = 0; k < n; ++k)
            out[k] += c * z[j * ld + k];
    }
}

/* The history point of a converged solve that returned z: z - J^-1 F with
 * the solve's last F and J (s->J may belong to the iterate before z when
 * the last step was checked by F alone; the correction is then still
 * second order).  z itself where that system is singular. */
static inline void ssi_predict_history(const ssi_newton *s, const ssi_real *z,
                                       double *out)
{
    ssi_real a[SSI_NZ_MAX * SSI_NZ_MAX], b[SSI_NZ_MAX];
    int i, n = s->n, ok;

    for (i = 0; i < n * n; ++i)
        a[i] = s->J[i];
    for (i = 0; i < n; ++i)
        b[i] = -s->F[i];
    ok = ssi_lu_solve(n, a, b) == SSI_SUCCESS;
    for (i = 0; i < n; ++i)
        out[i] = (double)z[i] + (ok ? (double)b[i] : 0.0);
}

#endif
