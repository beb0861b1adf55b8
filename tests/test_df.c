/*
 * Describing function of the bilinear element, by an independent path: a
 * return-mapping element driven through x = A cos(psi) and projected onto
 * cos/sin by quadrature, against the generated ssi_gen_df (eq. (25) as
 * derived).  Also continuity at A = 1, the limits alpha = 1 and 0, the loop
 * energy, and the Q-derivatives against finite differences.
 */
#include <math.h>
#include <stdio.h>

#include "ssi_gen.h"

static int failures;

static void check(int ok, const char *what, double a, double b, double tol)
{
    if (!ok) {
        ++failures;
        printf("FAIL %s: %.17g vs %.17g (tol %g)\n", what, a, b, tol);
    }
}

/* Elastic-plastic element with kinematic hardening, unit yield, slopes 1 and
 * alpha: f = alpha x + (1 - alpha) zeta with |zeta| <= 1 (return mapping). */
typedef struct { double x, zeta; } element;

static double element_step(element *e, double alpha, double xnew)
{
    double trial = e->zeta + (xnew - e->x);
    if (trial > 1.0) trial = 1.0;
    if (trial < -1.0) trial = -1.0;
    e->zeta = trial;
    e->x = xnew;
    return alpha * xnew + (1.0 - alpha) * e->zeta;
}

/* First-harmonic components over one steady cycle (after one priming cycle,
 * started from the tip on the skeleton): C/A and S/A. */
static void quadrature(double A, double alpha, double *c, double *s)
{
    enum { N = 400000 };
    const double pi = 3.14159265358979323846;
    element e = {A, A > 1.0 ? 1.0 : A};
    double sc = 0.0, ss = 0.0;
    int cyc, k;
    for (cyc = 0; cyc < 2; ++cyc) {
        for (k = 1; k <= N; ++k) {
            double psi = 2.0 * pi * (double)k / (double)N;
            double f = element_step(&e, alpha, A * cos(psi));
            if (cyc == 1) {
                sc += f * cos(psi);
                ss += f * sin(psi);
            }
        }
    }
    /* periodic trapezoid rule: (1/pi) * integral over 2 pi */
    *c = sc * (2.0 / (double)N) / A;
    *s = ss * (2.0 / (double)N) / A;
}

int main(void)
{
    const double alphas[] = {0.0, 0.1, 0.5, 1.0};
    const double amps[] = {0.2, 0.9, 0.999, 1.001, 1.05, 1.5, 2.0, 3.7, 8.0, 25.0};
    double worst = 0.0;
    size_t i, j;
    for (i = 0; i < sizeof alphas / sizeof *alphas; ++i) {
        for (j = 0; j < sizeof amps / sizeof *amps; ++j) {
            double A = amps[j], al = alphas[i], out[4], c, s;
            ssi_gen_df(A * A, al, out);
            quadrature(A, al, &c, &s);
            /* The quadrature error is O(h^2) at the two reversal kinks of
             * the loop (h = 2 pi/N ~ 1.6e-5), i.e. ~1e-9; 1e-7 leaves a
             * margin while still catching any wrong coefficient. */
            check(fabs(out[0] - c) <= 1e-7, "C/A vs loop quadrature", out[0], c, 1e-7);
            check(fabs(out[1] - s) <= 1e-7, "S/A vs loop quadrature", out[1], s, 1e-7);
            if (fabs(out[0] - c) > worst) worst = fabs(out[0] - c);
            if (fabs(out[1] - s) > worst) worst = fabs(out[1] - s);
            if (A > 1.0) {
                /* loop energy: -pi A S = 4 (1 - alpha)(A - 1), the area of
                 * the bilinear loop (rounding only: 1e-12 relative) */
                double e_df = -3.14159265358979323846 * A * A * out[1];
                double e_cf = 4.0 * (1.0 - al) * (A - 1.0);
                check(fabs(e_df - e_cf) <= 1e-12 * (1.0 + e_cf), "loop energy", e_df, e_cf, 1e-12);
            }
            if (al == 1.0) {
                /* exactly linear up to the rounding of atan2 and pi: 4 ulp */
                check(fabs(out[0] - 1.0) <= 4 * 2.2e-16 && fabs(out[1]) <= 4 * 2.2e-16,
                      "alpha = 1 is linear", out[0], out[1], 8.8e-16);
            }
            if (A > 1.01) {
                /* Q-derivatives vs central differences in Q (smooth away
                 * from the kink; h = 1e-6 Q gives ~1e-10 truncation) */
                double Q = A * A, h = 1e-6 * Q, op[4], om[4];
                ssi_gen_df(Q + h, al, op);
                ssi_gen_df(Q - h, al, om);
                check(fabs(out[2] - (op[0] - om[0]) / (2 * h)) <= 1e-7,
                      "d(C/A)/dQ", out[2], (op[0] - om[0]) / (2 * h), 1e-7);
                check(fabs(out[3] - (op[1] - om[1]) / (2 * h)) <= 1e-7,
                      "d(S/A)/dQ", out[3], (op[1] - om[1]) / (2 * h), 1e-7);
            }
        }
        /* Continuity at A = 1: C/A - 1 = O((A-1)^{3/2}), S/A = O(A-1). */
        {
            double lo[4], hi[4], eps = 1e-9;
            ssi_gen_df((1 - eps) * (1 - eps), alphas[i], lo);
            ssi_gen_df((1 + eps) * (1 + eps), alphas[i], hi);
            check(fabs(hi[0] - lo[0]) <= 1e-12, "C/A continuous at A = 1", hi[0], lo[0], 1e-12);
            check(fabs(hi[1] - lo[1]) <= 1e-8, "S/A continuous at A = 1", hi[1], lo[1], 1e-8);
            /* d(C/A)/dQ -> 0 at A = 1+ (C^1), while d(S/A)/dQ jumps */
            check(fabs(hi[2]) <= 1e-3, "d(C/A)/dQ -> 0 at A = 1+", hi[2], 0.0, 1e-3);
        }
    }
    /* Elasto-plastic limit alpha = 0 at large A: C/A -> 0 like (4/pi)/A^{3/2}
     * ... check the closed form C/A = (theta* - sin(2 theta*)/2)/pi directly. */
    {
        double A = 40.0, out[4];
        double th = acos((A - 2.0) / A);
        double cf = (th - 0.5 * sin(2.0 * th)) / 3.14159265358979323846;
        ssi_gen_df(A * A, 0.0, out);
        check(fabs(out[0] - cf) <= 1e-13, "alpha = 0 closed form", out[0], cf, 1e-13);
    }
    printf("test_df: worst |generated - quadrature| = %.3g; %d failures\n", worst, failures);
    return failures ? 1 : 0;
}
