/*
 * ssi core: LU with partial pivoting factored once for several right-hand
 * sides (ssi_lu_factor_w, ssi_lu_apply_w; ssi_hb.h), on the elimination
 * of ssi_lu_solve_w (newton.c), and the long-vector checks of
 * hb_internal.h.  Harmonic balance's Newton reuses its factors (hb.c); a
 * KB firmware does not link this file.
 */
#include "ssi_hb.h"
#include "hb_internal.h"
#include "ssi_internal.h"

int ssi_all_finite_long(int n, const ssi_real *v)
{
    ssi_real s0 = SSI_C(0.0), s1 = SSI_C(0.0), s2 = SSI_C(0.0), s3 = SSI_C(0.0);
    int i;

    for (i = 0; i + 4 <= n; i += 4) {
        s0 += v[i] * SSI_C(0.0);
        s1 += v[i + 1] * SSI_C(0.0);
        s2 += v[i + 2] * SSI_C(0.0);
        s3 += v[i + 3] * SSI_C(0.0);
    }
    for (; i < n; i++)
        s0 += v[i] * SSI_C(0.0);
    return (s0 + s1) + (s2 + s3) == SSI_C(0.0);
}

ssi_real ssi_maxabs_long(int n, const ssi_real *v)
{
    ssi_real m0 = SSI_C(0.0), m1 = SSI_C(0.0), m2 = SSI_C(0.0), m3 = SSI_C(0.0), t;
    int i;

    for (i = 0; i + 4 <= n; i += 4) {
        t = SSI_FABS(v[i]);
        m0 = t > m0 ? t : m0;
        t = SSI_FABS(v[i + 1]);
        m1 = t > m1 ? t : m1;
        t = SSI_FABS(v[i + 2]);
        m2 = t > m2 ? t : m2;
        t = SSI_FABS(v[i + 3]);
        m3 = t > m3 ? t : m3;
    }
    for (; i < n; i++) {
        t = SSI_FABS(v[i]);
        m0 = t > m0 ? t : m0;
    }
    m0 = m1 > m0 ? m1 : m0;
    m2 = m3 > m2 ? m3 : m2;
    return m2 > m0 ? m2 : m0;
}

int ssi_lu_factor_w(int n, ssi_real *a, int *piv, ssi_real *rdiag)
{
    if (n < 1 || a == 0 || piv == 0 || rdiag == 0)
        return SSI_EBADPARAM;
    if (!ssi_all_finite_long(n * n, a))
        return SSI_ENONFINITE;
    return ssi_lu_eliminate_scaled(n, a, 0, piv, rdiag, ssi_maxabs_long(n * n, a));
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
