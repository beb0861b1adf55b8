/*
 * ssi core: LU with partial pivoting factored once for several right-hand
 * sides (ssi_lu_factor_w, ssi_lu_apply_w; ssi_hb.h), ssi_lu_solve_w's
 * elimination (newton.c) in panels of columns with its bits, and the
 * long-vector checks of hb_internal.h.  Harmonic balance's Newton reuses
 * its factors (hb_newton.c); a KB firmware does not link this file.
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

/* Columns per panel of ssi_lu_blocked. */
#define SSI_LU_NB 4

/* Row i of a (n x n) minus l_im times row m over columns j0..j1-1, l_im at
 * a[i][m]: one of the elimination's updates (distinct rows: restrict lets
 * it vectorise). */
static void ssi_lu_row_update(ssi_real *a, int n, int i, int m, int j0, int j1)
{
    ssi_real *restrict ai = a + (ptrdiff_t)i * n;
    const ssi_real *restrict am = a + (ptrdiff_t)m * n;
    const ssi_real l = ai[m];
    int j;

    for (j = j0; j < j1; j++)
        ai[j] -= l * am[j];
}

/*
 * ssi_lu_eliminate_scaled's factorization (b = 0) in panels of SSI_LU_NB
 * columns: the pivots and multipliers of a panel first, then its rows of U,
 * then one pass over the trailing matrix for the whole panel.  The
 * right-looking elimination streams that matrix once per pivot, which at
 * harmonic balance's sizes (96 odd unknowns at H = 47) is bound by the
 * loads, not by the arithmetic.  Every entry still gets the same updates,
 * l_im u_mj subtracted in increasing m, so the factors are bit-identical
 * to ssi_lu_eliminate_scaled's (tests/test_hb.c, ctest hb_models, checks
 * this).
 */
static int ssi_lu_blocked(int n, ssi_real *a, int *piv, ssi_real *rdiag, ssi_real amax)
{
    const ssi_real tol = (ssi_real)n * SSI_EPS * amax;
    int k0, k, i, j, m, kb, ke;
    ssi_real t, r;

    for (k0 = 0; k0 < n; k0 += SSI_LU_NB) {
        kb = n - k0 < SSI_LU_NB ? n - k0 : SSI_LU_NB;
        ke = k0 + kb;
        /* the panel: columns k0..ke-1 of every row below k0 */
        for (k = k0; k < ke; k++) {
            if (!ssi_lu_pivot(n, a, 0, k, tol, &piv[k]))
                return SSI_ESINGULAR;
            r = SSI_C(1.0) / a[k * n + k];
            rdiag[k] = r;
            for (i = k + 1; i < n; i++) {
                a[i * n + k] *= r;
                ssi_lu_row_update(a, n, i, k, k + 1, ke);
            }
        }
        /* the panel's rows of U right of it */
        for (k = k0 + 1; k < ke; k++)
            for (m = k0; m < k; m++)
                ssi_lu_row_update(a, n, k, m, ke, n);
        /* the trailing matrix, once for the panel */
        if (kb == SSI_LU_NB) {
            const ssi_real *restrict u0 = a + (ptrdiff_t)k0 * n;
            const ssi_real *restrict u1 = u0 + n;
            const ssi_real *restrict u2 = u1 + n;
            const ssi_real *restrict u3 = u2 + n;

            /* two rows at a time: each load of U serves both */
            for (i = ke; i + 1 < n; i += 2) {
                ssi_real *restrict ai = a + (ptrdiff_t)i * n;
                ssi_real *restrict bi = ai + n;
                const ssi_real l0 = ai[k0], l1 = ai[k0 + 1], l2 = ai[k0 + 2], l3 = ai[k0 + 3];
                const ssi_real m0 = bi[k0], m1 = bi[k0 + 1], m2 = bi[k0 + 2], m3 = bi[k0 + 3];

                for (j = ke; j < n; j++) {
                    const ssi_real v0 = u0[j], v1 = u1[j], v2 = u2[j], v3 = u3[j];

                    t = ai[j] - l0 * v0;
                    t -= l1 * v1;
                    t -= l2 * v2;
                    ai[j] = t - l3 * v3;
                    t = bi[j] - m0 * v0;
                    t -= m1 * v1;
                    t -= m2 * v2;
                    bi[j] = t - m3 * v3;
                }
            }
            for (; i < n; i++) {
                ssi_real *restrict ai = a + (ptrdiff_t)i * n;
                const ssi_real l0 = ai[k0], l1 = ai[k0 + 1], l2 = ai[k0 + 2], l3 = ai[k0 + 3];

                for (j = ke; j < n; j++) {
                    t = ai[j] - l0 * u0[j];
                    t -= l1 * u1[j];
                    t -= l2 * u2[j];
                    ai[j] = t - l3 * u3[j];
                }
            }
        } else
            for (i = ke; i < n; i++)
                for (m = k0; m < ke; m++)
                    ssi_lu_row_update(a, n, i, m, ke, n);
    }
    return SSI_SUCCESS;
}

int ssi_lu_factor_w(int n, ssi_real *a, int *piv, ssi_real *rdiag)
{
    if (n < 1 || a == 0 || piv == 0 || rdiag == 0)
        return SSI_EBADPARAM;
    if (!ssi_all_finite_long(n * n, a))
        return SSI_ENONFINITE;
    return ssi_lu_blocked(n, a, piv, rdiag, ssi_maxabs_long(n * n, a));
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
