/*
 * test_stability: the core's Faddeev-LeVerrier characteristic polynomial and
 * Routh-Hurwitz test against GSL eigenvalues (gsl_eigen_nonsymm) on random
 * matrices, and the slow-flow verdict on hand-checkable cases.
 */
#include <stdint.h>

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_poly.h>

#include "spectest.h"

static uint64_t rng = 0x243F6A8885A308D3u;
static double uni(double lo, double hi)
{
    rng ^= rng << 13;
    rng ^= rng >> 7;
    rng ^= rng << 17;
    return lo + (hi - lo) * (double)(rng >> 11) / 9007199254740992.0;
}

/* Eigenvalues of A by GSL: max real part. */
static double max_re(int n, const double *A)
{
    gsl_matrix *M = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_vector_complex *ev = gsl_vector_complex_alloc((size_t)n);
    gsl_eigen_nonsymm_workspace *w = gsl_eigen_nonsymm_alloc((size_t)n);
    double mx = -INFINITY;
    int i, j;

    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            gsl_matrix_set(M, (size_t)i, (size_t)j, A[i * n + j]);
    gsl_eigen_nonsymm(M, ev, w);
    for (i = 0; i < n; i++)
        if (GSL_REAL(gsl_vector_complex_get(ev, (size_t)i)) > mx)
            mx = GSL_REAL(gsl_vector_complex_get(ev, (size_t)i));
    gsl_eigen_nonsymm_free(w);
    gsl_vector_complex_free(ev);
    gsl_matrix_free(M);
    return mx;
}

int main(void)
{
    st_tally t = {0, 0};
    int n, k, i, mism = 0, cases = 0, stable_cases = 0;
    double worst_c = 0.0;

    /* Characteristic polynomial vs GSL: the roots of the polynomial the
     * core returns must have the eigenvalues' max real part.  Random
     * matrices with entries in [-1, 1] shifted by -s I spread the cases over
     * stable and unstable. */
    for (n = 1; n <= SSI_NZ_MAX; n++)
        for (k = 0; k < 2000; k++) {
            double A[SSI_NZ_MAX * SSI_NZ_MAX], c[SSI_NZ_MAX], me;
            double shift = uni(-0.5, 1.5);
            int rh;
            for (i = 0; i < n * n; i++)
                A[i] = uni(-1.0, 1.0);
            for (i = 0; i < n; i++)
                A[i * n + i] -= shift;
            st_check(&t, ssi_charpoly(n, A, c) == SSI_SUCCESS, "charpoly n=%d", n);
            me = max_re(n, A);
            /* Roots of the returned polynomial (GSL) vs eigenvalues. */
            if (n >= 2) {
                double a[SSI_NZ_MAX + 1], r[2 * SSI_NZ_MAX], pm = -INFINITY;
                gsl_poly_complex_workspace *w =
                    gsl_poly_complex_workspace_alloc((size_t)n + 1);
                a[n] = 1.0;
                for (i = 0; i < n; i++)
                    a[n - 1 - i] = c[i];
                gsl_poly_complex_solve(a, (size_t)n + 1, w, r);
                gsl_poly_complex_workspace_free(w);
                for (i = 0; i < n; i++)
                    if (r[2 * i] > pm)
                        pm = r[2 * i];
                /* Repeated roots lose half the digits: 1e-6 absolute on
                 * entries of size ~1 is well above that (~1e-8). */
                if (fabs(pm - me) > worst_c)
                    worst_c = fabs(pm - me);
            }
            rh = ssi_hurwitz_stable(n, c);
            /* Skip near-marginal matrices, where the verdict is decided by
             * rounding in either method. */
            if (fabs(me) < 1e-6)
                continue;
            cases++;
            stable_cases += me < 0.0;
            if (rh != (me < 0.0)) {
                mism++;
                if (mism < 5)
                    printf("n=%d: Routh-Hurwitz %d, max Re lambda %.3e\n", n,
                           rh, me);
            }
        }
    printf("%d random matrices (%d stable): %d Routh-Hurwitz mismatches; "
           "worst |max Re root - max Re eig| %.2e\n", cases, stable_cases,
           mism, worst_c);
    st_check(&t, mism == 0, "%d Routh-Hurwitz mismatches", mism);
    st_check(&t, stable_cases > cases / 5 && stable_cases < cases * 4 / 5,
             "random cases are not mixed (%d of %d stable)", stable_cases,
             cases);
    st_check(&t, worst_c <= 1e-6, "charpoly roots off by %.2e", worst_c);

    /* Hand cases.  lambda^2 + 2 lambda + 5: roots -1 +- 2i, stable;
     * lambda^2 - 1: roots +-1, unstable; lambda^4 + lambda^3 + 2 lambda^2
     * + 3 lambda + 1 fails a1 a2 a3 > a3^2 + a1^2 a4 (6 > 10 false). */
    {
        double c2[2] = {2.0, 5.0}, c2u[2] = {0.0, -1.0};
        double c4[4] = {1.0, 2.0, 3.0, 1.0}, c4s[4] = {4.0, 6.0, 4.0, 1.0};
        st_check(&t, ssi_hurwitz_stable(2, c2) == 1, "(l+1)^2+4 stable");
        st_check(&t, ssi_hurwitz_stable(2, c2u) == 0, "l^2-1 unstable");
        st_check(&t, ssi_hurwitz_stable(4, c4) == 0, "quartic unstable");
        st_check(&t, ssi_hurwitz_stable(4, c4s) == 1, "(l+1)^4 stable");
    }
    /* Slow flow of a damped linear oscillator, E = (1 - W^2 + 2 i zeta W) X
     * - F: stable for zeta > 0, unstable for zeta < 0 (negative damping). */
    {
        double W = 0.7, zeta = 0.05;
        double J[4] = {1 - W * W, -2 * zeta * W, 2 * zeta * W, 1 - W * W};
        double Jn[4] = {1 - W * W, 2 * zeta * W, -2 * zeta * W, 1 - W * W};
        st_check(&t, ssi_slow_flow_stable(2, W, J) == 1, "damped oscillator");
        st_check(&t, ssi_slow_flow_stable(2, W, Jn) == 0,
                 "negatively damped oscillator");
        st_check(&t, ssi_slow_flow_stable(3, W, J) == -1, "odd nz undetermined");
    }
    printf("test_stability: %s (%d checks, %d failed)\n",
           t.failures ? "FAIL" : "PASS", t.checks, t.failures);
    return t.failures ? 1 : 0;
}
