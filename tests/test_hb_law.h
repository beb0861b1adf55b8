/*
 * What the tests of the exact periodic bilinear element share
 * (tests/test_hb_bilinear.c, tests/test_hb_bilinear_jac.c): one element
 * workspace, the failure count and its check, a checked call, random
 * trig polynomials, and deformations placed at a yield threshold or at the
 * birth of an inner loop.  Each test executable includes it once.
 */
#ifndef SSI_TEST_HB_LAW_H
#define SSI_TEST_HB_LAW_H

#include <math.h>
#include <stdio.h>

#include "ssi_hb_law.h"
#include "testutil.h"

#define NMAX SSI_HB_NC(SSI_HB_H_MAX)

static const double PI = 3.14159265358979323846;
static ssi_hb_elem_ws ws;
static int failures;

static inline void check(int ok, const char *what, double got, double tol)
{
    if (!ok) {
        ++failures;
        printf("FAIL %s: %.6g (tol %.3g)\n", what, got, tol);
    }
}

static inline int call(int H, const double *c, double alpha, double *F, double *dF,
                       ssi_hb_elem_info *info)
{
    int rc = ssi_hb_bilinear(H, c, alpha, F, dF, info, &ws);
    if (rc != SSI_SUCCESS) {
        ++failures;
        printf("FAIL ssi_hb_bilinear returned %d (H = %d, alpha = %g)\n", rc, H, alpha);
    }
    return rc;
}

static inline double norm1(int n, const double *c)
{
    double s = 0.0;
    int i;
    for (i = 0; i < n; i++)
        s += fabs(c[i]);
    return s;
}

/* Harmonics k^-decay a1 u_k (u_k uniform in [0.2, 1]) with random phases,
 * harmonic kbig (if > 0) of amplitude abig, mean c0. */
static inline void rand_poly(tu_rng *r, int H, double c0, double a1, double decay,
                             int kbig, double abig, double *c)
{
    int k;
    c[0] = c0;
    for (k = 1; k <= H; k++) {
        double a = (k == kbig ? abig : a1 * pow((double)k, -decay) * tu_uniform(r, 0.2, 1.0));
        double ph = tu_uniform(r, 0.0, 2.0 * PI);
        if (k == 1)
            a = a1;
        c[2 * k - 1] = a * cos(ph);
        c[2 * k] = a * sin(ph);
    }
}

/* ---- deformations with events placed on purpose (tests 3 and 4) ---- */
/* Scale the harmonics of chat so that dmax - dmin = 2 (1 + rel). */
static inline void scale_to_range(int H, const double *chat, double rel, double *c)
{
    const int n = SSI_HB_NC(H);
    ssi_hb_elem_info info;
    double F[NMAX], s;
    int i;

    call(H, chat, 0.5, F, NULL, &info);
    s = 2.0 * (1.0 + rel) / (info.dmax - info.dmin);
    c[0] = chat[0];
    for (i = 1; i < n; i++)
        c[i] = chat[i] * s;
}

/* d = A cos theta + B cos(3 theta + phi) with d' having a double zero:
 * B* from d' = d'' = 0.  Solves g(theta) = 3 sin t cos(3t+phi) - cos t
 * sin(3t+phi) = 0 by bisection on the first sign change from t0 and
 * returns B* = -A cos t/(9 cos(3t+phi)); *tc gets the angle. */
static inline double pair_birth(double A, double phi, double t0, double *tc)
{
    double a = t0, b, ga, gm, m;
    int it;

    ga = 3.0 * sin(a) * cos(3.0 * a + phi) - cos(a) * sin(3.0 * a + phi);
    for (b = a + 1e-3; b < t0 + 2.0 * PI; b += 1e-3) {
        double gb = 3.0 * sin(b) * cos(3.0 * b + phi) - cos(b) * sin(3.0 * b + phi);
        if ((ga < 0.0) != (gb < 0.0))
            break;
        a = b;
        ga = gb;
    }
    for (it = 0; it < 200; it++) {
        m = 0.5 * (a + b);
        gm = 3.0 * sin(m) * cos(3.0 * m + phi) - cos(m) * sin(3.0 * m + phi);
        if ((gm < 0.0) == (ga < 0.0)) {
            a = m;
            ga = gm;
        } else {
            b = m;
        }
    }
    *tc = a;
    return -A * cos(a) / (9.0 * cos(3.0 * a + phi));
}

/* A pair-birth configuration whose new inner loop lies in a yielding
 * stretch (the number of yield points grows at B*).  Returns 0 if none of
 * the tried phases gives one. */
static inline int inner_loop_case(double A, double *c3, double *bstar, double *alpha)
{
    int ip, is;
    *alpha = 0.2;
    for (ip = 0; ip < 40; ip++) {
        const double phi = 0.1 + 0.15 * ip;
        for (is = 0; is < 8; is++) {
            double tc, B = pair_birth(A, phi, 0.05 + is * 0.8, &tc), F[7];
            double c[7] = {0.3, A, 0.0, 0.0, 0.0, 0.0, 0.0};
            ssi_hb_elem_info lo, hi;
            int nylo, nyhi;
            if (!(fabs(B) > 0.05 && fabs(B) < 0.6 * A))
                continue;
            c[5] = B * cos(phi) * (1.0 - 1e-4);
            c[6] = -B * sin(phi) * (1.0 - 1e-4);
            call(3, c, *alpha, F, NULL, &lo);
            nylo = lo.nevents - ws.nrev;
            c[5] = B * cos(phi) * (1.0 + 1e-4);
            c[6] = -B * sin(phi) * (1.0 + 1e-4);
            call(3, c, *alpha, F, NULL, &hi);
            nyhi = hi.nevents - ws.nrev;
            if (lo.yielding && nyhi != nylo) {
                memcpy(c3, c, sizeof c);
                c3[5] = B * cos(phi);
                c3[6] = -B * sin(phi);
                *bstar = B;
                return 1;
            }
        }
    }
    return 0;
}

#endif
