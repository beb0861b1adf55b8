/*
 * ssi core: LU with partial pivoting factored once for several right-hand
 * sides (ssi_lu_factor_w, ssi_lu_apply_w; ssi_hb.h), on the elimination
 * of ssi_lu_solve_w (newton.c).  Harmonic balance's Newton reuses its
 * factors (hb.c); a KB firmware does not link this file.
 */
#include "ssi_hb.h"
#include "ssi_internal.h"

int ssi_lu_factor_w(int n, ssi_real *a, int *piv, ssi_real *rdiag)
{
    if (n < 1 || a == 0 || piv == 0 || rdiag == 0)
        return SSI_EBADPARAM;
    return ssi_lu_eliminate(n, a, 0, piv, rdiag);
}

int ssi_lu_apply_w(int n, const ssi_real *a, const int *piv, const ssi_real *rdiag, ssi_real *b)
{
    ssi_real t;
    int i, k;

    if (n < 1 || a == 0 || piv == 0 || rdiag == 0 || b == 0)
        return SSI_EBADPARAM;
    if (!ssi_all_finite(n, b))
        return SSI_ENONFINITE;
    /* the interchanges first (L's rows moved with the later ones), then
     * the elimination: each entry of b gets ssi_lu_eliminate's updates in
     * its order */
    for (k = 0; k < n; k++) {
        const int p = piv[k];

        if (p < k || p >= n)
            return SSI_EBADPARAM;
        t = b[k];
        b[k] = b[p];
        b[p] = t;
    }
    for (k = 0; k < n; k++)
        for (i = k + 1; i < n; i++)
            b[i] -= a[i * n + k] * b[k];
    return ssi_lu_back(n, a, rdiag, b);
}
