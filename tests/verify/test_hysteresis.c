/*
 * verify_hysteresis: the bilinear element of runtime/host/hysteresis.c under
 * prescribed displacement histories: loop vertices and slopes, and the loop
 * area 4 (1 - alpha)(A - 1) (zero for A <= 1), by exact work and by an
 * independent trapezoid sum of the returned forces.
 */
#include <math.h>
#include <stdio.h>

#include "hysteresis.h"

static int failures;

static void check(int ok, const char *what, double alpha, double a,
                  double got, double want, double tol)
{
    if (!ok) {
        printf("FAIL %s: alpha=%g A=%g got %.17g want %.17g (tol %.1e)\n",
               what, alpha, a, got, want, tol);
        ++failures;
    }
}

/* Deterministic irregular step sizes so yield points fall inside steps. */
static double step_len(unsigned *s, double base)
{
    *s = *s * 1103515245u + 12345u;
    return base * (0.3 + 1.4 * (double)((*s >> 8) & 0xffff) / 65535.0);
}

/* Drive the element monotonically from x0 to x1 in irregular steps;
 * returns the exact work (sum of ssi_hyst_commit's work) and adds the
 * trapezoid sum of the forces to *trap. */
static double leg(ssi_hyst *h, double x0, double x1, double base,
                  unsigned *seed, double *trap, double *fprev)
{
    double x = x0, w = 0.0, dw;
    const double dir = x1 > x0 ? 1.0 : -1.0;

    while (dir * (x1 - x) > 0.0) {
        double xn = x + dir * step_len(seed, base), f;
        if (dir * (xn - x1) > 0.0)
            xn = x1;
        f = ssi_hyst_commit(h, x, xn, &dw);
        *trap += 0.5 * (*fprev + f) * (xn - x);
        *fprev = f;
        w += dw;
        x = xn;
    }
    return w;
}

int main(void)
{
    static const double alphas[] = {0.0, 0.1, 0.5, 1.0};
    static const double amps[] = {0.25, 0.999, 1.0, 1.001, 1.5, 2.0, 5.0, 20.0};
    size_t i, j;
    unsigned seed = 12345u;

    for (i = 0; i < sizeof alphas / sizeof alphas[0]; ++i) {
        for (j = 0; j < sizeof amps / sizeof amps[0]; ++j) {
            const double al = alphas[i], a = amps[j];
            const double area = ssi_hyst_loop_area(al, a);
            ssi_hyst h;
            double f, kt, fprev = 0.0, trap = 0.0, w;

            ssi_hyst_init(&h, al);
            /* virgin loading to +A, then the closed cycle +A -> -A -> +A */
            (void)leg(&h, 0.0, a, 0.01, &seed, &trap, &fprev);
            f = ssi_hyst_force(&h, a, &kt, 0);
            /* tip on the skeleton: 1 + alpha (A - 1) for A > 1 (Figure 3) */
            check(fabs(f - (a > 1.0 ? 1.0 + al * (a - 1.0) : a)) <= 1e-14,
                  "skeleton tip", al, a, f, a > 1.0 ? 1.0 + al * (a - 1.0) : a,
                  1e-14);
            trap = 0.0;
            w = leg(&h, a, -a, 0.01, &seed, &trap, &fprev);
            f = ssi_hyst_force(&h, -a, &kt, 0);
            check(fabs(f + (a > 1.0 ? 1.0 + al * (a - 1.0) : a)) <= 1e-14,
                  "lower tip", al, a, f, -(a > 1.0 ? 1.0 + al * (a - 1.0) : a),
                  1e-14);
            /* unloading from the lower tip is elastic (slope 1) until the
             * upper yield at -A + 2 */
            if (a > 1.0) {
                double d = -a + 1.0;   /* midway through elastic unloading */
                double fd = ssi_hyst_force(&h, d, &kt, 0);
                check(fabs(kt - 1.0) <= 0.0 && fabs(fd - (f + 1.0)) <= 1e-13,
                      "elastic unloading", al, a, fd, f + 1.0, 1e-13);
                fd = ssi_hyst_force(&h, -a + 2.5, &kt, 0);
                check(kt == al && fabs(fd - (1.0 + al * (-a + 2.5 - 1.0))) <= 1e-13,
                      "upper yield branch", al, a, fd,
                      1.0 + al * (-a + 2.5 - 1.0), 1e-13);
            }
            w += leg(&h, -a, a, 0.01, &seed, &trap, &fprev);
            /* Exact work: rounding only (tolerance 1e-12 relative). */
            check(fabs(w - area) <= 1e-12 * (1.0 + area), "loop area (work)",
                  al, a, w, area, 1e-12 * (1.0 + area));
            /* Trapezoid on steps of ~0.01: exact on linear pieces, O(step^2)
             * at the 4 kinks: |error| <= 4 * (1 - alpha) * 0.014^2 / 2. */
            check(fabs(trap - area) <= 4e-4, "loop area (trapezoid)", al, a,
                  trap, area, 4e-4);
            if (a <= 1.0)
                check(h.xp == 0.0 && w == w && fabs(w) <= 1e-13,
                      "no yield below A = 1", al, a, h.xp, 0.0, 0.0);
        }
    }
    if (failures == 0)
        printf("verify_hysteresis: PASS\n");
    else
        printf("verify_hysteresis: FAIL (%d)\n", failures);
    return failures != 0;
}
