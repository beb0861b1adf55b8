/*
 * Micro-timing of ssi_hb_bilinear (runtime/core/hb_bilinear.c): microseconds
 * per call at H = 7, 15, 31, with and without the Jacobian, on yielding
 * deformations (best of 10 batches).  Not a test; docs/hb-element.md
 * quotes its output.  Usage: hb_element_bench [calls per case]
 */
#define _POSIX_C_SOURCE 199309L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

#include "ssi_hb_law.h"

static ssi_hb_elem_ws ws;
static double F[SSI_HB_NC(SSI_HB_H_MAX)];
static double dF[SSI_HB_NC(SSI_HB_H_MAX) * SSI_HB_NC(SSI_HB_H_MAX)];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    const int Hs[] = {7, 15, 31};
    const int reps = argc > 1 ? atoi(argv[1]) : 20000;
    double c[SSI_HB_NC(SSI_HB_H_MAX)], sink = 0.0;
    int ih, k, i, jac, nev = 0;

    if (reps < 1) {
        fprintf(stderr, "usage: hb_element_bench [calls per case >= 1]\n");
        return 2;
    }
    printf("H,jacobian,us_per_call,events\n");
    for (ih = 0; ih < 3; ih++) {
        const int H = Hs[ih];
        /* ductility 3 on the first harmonic, a third harmonic of 1.4 that
         * puts inner loops into the yielding stretches (6 reversals, 4
         * yield points) and small decaying others */
        c[0] = 0.2;
        for (k = 1; k <= H; k++) {
            double a = k == 1 ? 3.0 : (k == 3 ? 1.4 : 0.3 / (double)(k * k));
            c[2 * k - 1] = a * cos(0.7 * k);
            c[2 * k] = a * sin(1.3 * k);
        }
        for (jac = 0; jac < 2; jac++) {
            double best = 1e300;
            int batch;
            ssi_hb_elem_info info;
            /* the best of 10 batches: the machine is shared, and the
             * fastest batch is the one least disturbed */
            for (batch = 0; batch < 10; batch++) {
                const double t0 = now();
                for (i = 0; i < reps / 10 + 1; i++) {
                    c[0] = 0.2 + 1e-9 * (double)(i & 7);
                    if (ssi_hb_bilinear(H, c, 0.1, F, jac ? dF : NULL, &info, &ws) != SSI_SUCCESS)
                        return 1;
                    sink += F[1];
                    nev = info.nevents;
                }
                if ((now() - t0) / (reps / 10 + 1) < best)
                    best = (now() - t0) / (reps / 10 + 1);
            }
            printf("%d,%s,%.3f,%d\n", H, jac ? "yes" : "no", 1e6 * best, nev);
        }
    }
    return sink == 12345.678 ? 3 : 0;
}
