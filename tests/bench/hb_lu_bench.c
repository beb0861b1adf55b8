/*
 * Micro-timing of harmonic balance's factored LU (runtime/core/hb_lu.c):
 * ssi_lu_factor_w, in panels of 4 columns, against the unblocked
 * elimination of ssi_lu_solve_w (newton.c) as the baseline in the same
 * run, at the sizes of the odd block (2 DOFs: 32, 64, 96, 128 unknowns at
 * H = 15, 31, 47, 63) and of a full J at H = 47 (190).  Best of 7 batches
 * each, alternating; the factors are bit-identical (hb_models checks it).
 * Not a test; docs/harmonic-balance.md quotes its output.
 * Usage: hb_lu_bench [factorisations per batch at n = 96]
 */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "ssi_core.h"
#include "ssi_hb.h"

#define NMAX 190

static double a0[NMAX * NMAX], a[NMAX * NMAX], b[NMAX], rd[NMAX];
static int piv[NMAX];

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

/* Seconds per factorisation of a0 (n x n) over reps copies: blocked or
 * the baseline. */
static double batch(int n, int reps, int blocked)
{
    const size_t bytes = sizeof(double) * (size_t)n * (size_t)n;
    double t0 = now();
    int r, i;

    for (r = 0; r < reps; r++) {
        memcpy(a, a0, bytes);
        if (blocked) {
            ssi_lu_factor_w(n, a, piv, rd);
        } else {
            for (i = 0; i < n; i++)
                b[i] = 1.0;
            ssi_lu_solve_w(n, a, b, rd);
        }
    }
    return (now() - t0) / reps;
}

int main(int argc, char **argv)
{
    const int ns[] = {32, 64, 96, 128, 190};
    const int reps96 = argc > 1 ? atoi(argv[1]) : 2000;
    unsigned long s = 12345;
    int k, i, j;

    if (reps96 < 1) {
        fprintf(stderr, "hb_lu_bench: factorisations per batch: invalid value '%s': expected an integer >= 1\n",
                argv[1]);
        return 2;
    }
    printf("n\tbaseline_us\tpanel_us\tpanel_gflops\tbaseline/panel\n");
    for (k = 0; k < (int)(sizeof ns / sizeof ns[0]); k++) {
        const int n = ns[k];
        const int reps = reps96 * 96 / n * 96 / n * 96 / n + 1;
        double tb = 1e30, tp = 1e30;

        /* uniform in [-1/2, 1/2], 1/2 more on the diagonal: the pivots
         * still move rows */
        for (i = 0; i < n * n; i++) {
            s = s * 6364136223846793005UL + 1442695040888963407UL;
            a0[i] = (double)(s >> 11) / 9007199254740992.0 - 0.5;
        }
        for (j = 0; j < n; j++)
            a0[j * n + j] += 0.5;
        for (i = 0; i < 7; i++) {
            const double x = batch(n, reps, 0), y = batch(n, reps, 1);

            tb = x < tb ? x : tb;
            tp = y < tp ? y : tp;
        }
        printf("%d\t%.2f\t%.2f\t%.1f\t%.2f\n", n, 1e6 * tb, 1e6 * tp,
               2.0 * n * n * n / 3.0 / tp / 1e9, tb / tp);
    }
    return 0;
}
