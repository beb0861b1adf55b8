/*
 * The exact periodic bilinear element (runtime/core/hb_bilinear.c, issue 11)
 * against independent paths: the generated describing function at H = 1,
 * the host return mapping (runtime/host/hysteresis.c) sampled at N = 2^16
 * over a period, continuity through the events, the elastic gauge, bad
 * input and half-wave symmetry.  Its Jacobian: tests/test_hb_bilinear_jac.c.
 */
#include <string.h>

#include "hysteresis.h"
#include "test_hb_law.h"

#define NS 65536 /* samples per period of the return-mapping reference */

static double cos_t[NS], sin_t[NS], dsamp[NS], fsamp[NS];

/* sum_k k^p |X_k|: bounds |d^(p)| */
static double dbound(int H, const double *c, int p)
{
    double s = 0.0;
    int k;
    for (k = 1; k <= H; k++)
        s += pow((double)k, (double)p) * hypot(c[2 * k - 1], c[2 * k]);
    return s;
}

/* ---- the sampled reference ------------------------------------------------ */
typedef struct ref_out {
    double F[NMAX];
    double dmax, dmin, xpmean;
    int nrev; /* sign changes of the sampled increments */
} ref_out;

/* The host return mapping driven through the NS samples of d from a virgin
 * element, one priming period (the play forgets its initial state in one
 * period that sweeps the range of d, and a virgin element reaches the
 * elastic gauge), then the DFT sums of the second period in long double. */
static void ref_sampled(int H, const double *c, double alpha, ref_out *r)
{
    const int n = SSI_HB_NC(H);
    long double acc[NMAX], xps = 0.0L;
    ssi_hyst el;
    int i, k, pass;

    for (i = 0; i < NS; i++) {
        double d = c[0];
        for (k = 1; k <= H; k++) {
            int idx = (int)(((long)k * i) & (NS - 1));
            d += c[2 * k - 1] * cos_t[idx] + c[2 * k] * sin_t[idx];
        }
        dsamp[i] = d;
    }
    r->dmax = r->dmin = dsamp[0];
    r->nrev = 0;
    for (i = 0; i < NS; i++) {
        double d0 = dsamp[(i + NS - 1) % NS], d1 = dsamp[i], d2 = dsamp[(i + 1) % NS];
        if (d1 > r->dmax)
            r->dmax = d1;
        if (d1 < r->dmin)
            r->dmin = d1;
        if ((d1 - d0) * (d2 - d1) < 0.0)
            r->nrev++;
    }
    for (i = 0; i < n; i++)
        acc[i] = 0.0L;
    ssi_hyst_init(&el, alpha);
    for (pass = 0; pass < 2; pass++) {
        for (i = 0; i < NS; i++) {
            double xpn, f = ssi_hyst_force(&el, dsamp[i], NULL, &xpn);
            el.xp = xpn;
            if (pass == 1) {
                fsamp[i] = f;
                acc[0] += f;
                xps += xpn;
                for (k = 1; k <= H; k++) {
                    int idx = (int)(((long)k * i) & (NS - 1));
                    acc[2 * k - 1] += (long double)f * cos_t[idx];
                    acc[2 * k] += (long double)f * sin_t[idx];
                }
            }
        }
    }
    r->F[0] = (double)(acc[0] / NS);
    for (i = 1; i < n; i++)
        r->F[i] = (double)(acc[i] * 2.0L / NS);
    r->xpmean = (double)(xps / NS);
}

/* max over the samples of |f from the workspace's pieces - sampled f|: the
 * event list a Floquet computation would use, against the return mapping. */
static double pieces_error(double alpha)
{
    const double t0 = ws.seg_theta[0];
    double e = 0.0;
    int i;

    for (i = 0; i < NS; i++) {
        double u = 2.0 * PI * i / NS, f;
        int lo = 0, hi = ws.nseg;
        if (u < t0)
            u += 2.0 * PI;
        while (hi - lo > 1) { /* seg_theta[lo] <= u < seg_theta[hi] */
            int mid = (lo + hi) / 2;
            if (ws.seg_theta[mid] <= u)
                lo = mid;
            else
                hi = mid;
        }
        if (lo % 2 == 0)
            f = dsamp[i] - (1.0 - alpha) * ws.seg_val[lo];
        else
            f = alpha * dsamp[i] + (1.0 - alpha) * ws.seg_val[lo];
        e = fmax(e, fabs(f - fsamp[i]));
    }
    return e;
}

/* ---- 1. H = 1 against the describing function ------------------------------ */
static void test_h1(tu_rng *r)
{
    const double alphas[] = {0.0, 0.1, 0.5, 1.0};
    const double amps[] = {0.2, 0.9, 0.999, 1.001, 1.05, 1.5, 2.0, 3.7, 8.0, 25.0};
    double worst = 0.0, worst0 = 0.0;
    size_t i, j;

    for (i = 0; i < sizeof alphas / sizeof *alphas; i++) {
        for (j = 0; j < sizeof amps / sizeof *amps; j++) {
            const double A = amps[j], al = alphas[i], ph = tu_uniform(r, 0.0, 2.0 * PI);
            const double c0 = tu_uniform(r, -3.0, 3.0);
            double c[3] = {c0, A * cos(ph), -A * sin(ph)}, F[3], df[4], e, e0, f0;
            ssi_hb_elem_info info;
            /* X = A e^{i ph} = c1 - i c2; the first harmonic of f is N X,
             * N = C/A - i S/A (test_df.c), so F1 - i F2 = N X. */
            double nr, ni, xr = c[1], xi = -c[2];
            call(1, c, al, F, NULL, &info);
            ssi_gen_df(A * A, al, df);
            nr = df[0];
            ni = -df[1];
            e = hypot(F[1] - (nr * xr - ni * xi), -F[2] - (nr * xi + ni * xr));
            /* mean of f: the loop of a harmonic deformation is symmetric
             * about (c0, alpha c0) when it yields; elastic, f = d - (1 -
             * alpha) xp with the gauge xp = clamp(0, c0 + A - 1, c0 - A + 1). */
            if (A > 1.0) {
                f0 = al * c0;
            } else {
                double lo = c0 + A - 1.0, hi = c0 - A + 1.0;
                f0 = c0 - (1.0 - al) * (lo > 0.0 ? lo : (hi < 0.0 ? hi : 0.0));
            }
            e0 = fabs(F[0] - f0);
            /* both paths are closed forms: rounding only, a few hundred ulps
             * of the amplitude */
            check(e <= 1e-13 * (1.0 + A), "H=1: F1 - i F2 vs describing function x amplitude", e, 1e-13 * (1.0 + A));
            check(e0 <= 1e-13 * (1.0 + A + fabs(c0)), "H=1: F0 vs mean of f", e0, 1e-13);
            check(info.yielding == (A > 1.0), "H=1: yielding flag", (double)info.yielding, 0);
            if (A < 1.0)
                check(F[1] == c[1] && F[2] == c[2], "H=1: elastic below yield (F1, F2 = c1, c2)", F[1] - c[1], 0.0);
            if (e > worst)
                worst = e;
            if (e0 > worst0)
                worst0 = e0;
        }
    }
    printf("1. H = 1: max |F1 - i F2 - N X| = %.3g, max |F0 - mean f| = %.3g (tol 1e-13 (1 + A))\n",
           worst, worst0);
}

/* ---- 2. against the sampled return mapping --------------------------------- */
static void test_sampled(tu_rng *r)
{
    const int Hs[] = {2, 3, 5, 7, 15, 31};
    const double alphas[] = {0.0, 0.1, 0.5, 1.0};
    const double h = 2.0 * PI / NS;
    double worst_ratio = 0.0, worst_err = 0.0, worst_info = 0.0, worst_pieces = 0.0;
    int ih, ia, cls, ncase = 0, ninner = 0, nelastic = 0, nrev_bad = 0;
    static ref_out ref;

    for (ih = 0; ih < (int)(sizeof Hs / sizeof *Hs); ih++) {
        for (ia = 0; ia < (int)(sizeof alphas / sizeof *alphas); ia++) {
            for (cls = 0; cls < 4; cls++) {
                const int H = Hs[ih], n = SSI_HB_NC(H);
                const double al = alphas[ia];
                double c[NMAX], F[NMAX], err = 0.0, bound, d1, d2, scale, tol, einfo, exp_, epc;
                ssi_hb_elem_info info;
                int i, kb = H >= 3 ? 3 : 2;

                if (cls == 0) { /* elastic; the mean picks each gauge branch */
                    rand_poly(r, H, tu_uniform(r, -1.2, 1.2), 0.5, 2.0, 0, 0.0, c);
                    d1 = norm1(n - 1, c + 1);
                    for (i = 1; i < n; i++)
                        c[i] *= 0.95 / d1;
                } else if (cls == 1) { /* yielding, smooth */
                    rand_poly(r, H, tu_uniform(r, -2.0, 2.0), tu_uniform(r, 1.5, 4.0), 2.0, 0, 0.0, c);
                } else if (cls == 2) { /* yielding with inner loops */
                    const double a1 = tu_uniform(r, 2.5, 4.0);
                    rand_poly(r, H, tu_uniform(r, -1.0, 1.0), a1, 2.5, kb,
                              a1 * tu_uniform(r, kb == 3 ? 0.25 : 0.35, 0.5), c);
                } else { /* large ductility, slow decay */
                    rand_poly(r, H, tu_uniform(r, -5.0, 5.0), tu_uniform(r, 10.0, 30.0), 1.5, 0, 0.0, c);
                }
                if (call(H, c, al, F, NULL, &info) != SSI_SUCCESS)
                    continue;
                ref_sampled(H, c, al, &ref);
                for (i = 0; i < n; i++)
                    if (fabs(F[i] - ref.F[i]) > err)
                        err = fabs(F[i] - ref.F[i]);
                /* Sampling error of the reference (docs/hb-element.md):
                 * the sampled play is the play of the linear interpolant,
                 * within D2 h^2/8 of d, so its offset is off by at most that
                 * (contributes 2 (1-alpha) D2 h^2/8 to F_k); the rectangle
                 * rule on a kink of slope jump (1-alpha)|d'| <= (1-alpha) D1
                 * errs by <= jump h^2/8, one kink per yield point (at most
                 * one per reversal).  Plus rounding of the 2^16-term sums. */
                d1 = dbound(H, c, 1);
                d2 = dbound(H, c, 2);
                scale = norm1(n, c);
                bound = (1.0 - al) * h * h * (d2 / 4.0 + (double)ref.nrev * d1 / (8.0 * PI));
                tol = bound + 1e-13 * (1.0 + scale);
                check(err <= tol, "F vs sampled return mapping", err, tol);
                if (err / tol > worst_ratio)
                    worst_ratio = err / tol;
                if (err > worst_err)
                    worst_err = err;
                /* dmax, dmin: the samples are within D2 h^2/8 below the
                 * extrema; the mean offset like F_0. */
                einfo = fmax(fabs(info.dmax - ref.dmax), fabs(info.dmin - ref.dmin));
                check(einfo <= d2 * h * h / 8.0 + 1e-13 * scale, "dmax/dmin vs samples", einfo,
                      d2 * h * h / 8.0);
                check(info.dmax >= ref.dmax - 1e-13 * scale && info.dmin <= ref.dmin + 1e-13 * scale,
                      "dmax/dmin bracket the sampled extrema", info.dmax - ref.dmax, 0.0);
                /* xp: the same offset error D2 h^2/8, and a slope jump
                 * <= D1 at each yield point in the rectangle rule */
                exp_ = h * h * (d2 / 8.0 + (double)ref.nrev * d1 / (16.0 * PI)) + 1e-13 * (1.0 + scale);
                check(fabs(info.offset_mean - ref.xpmean) <= exp_, "mean offset vs sampled",
                      fabs(info.offset_mean - ref.xpmean), exp_);
                if (einfo > worst_info)
                    worst_info = einfo;
                /* the pieces in the workspace reproduce the sampled force
                 * pointwise: the sampled offset is within D2 h^2/8 */
                epc = pieces_error(al);
                check(epc <= (1.0 - al) * d2 * h * h / 8.0 + 1e-12 * (1.0 + scale),
                      "force from the workspace's pieces vs sampled", epc, (1.0 - al) * d2 * h * h / 8.0);
                worst_pieces = fmax(worst_pieces, epc);
                check(info.peak == fmax(fabs(info.dmax), fabs(info.dmin)), "peak = max |d|", info.peak, 0.0);
                check(info.yielding == (info.dmax - info.dmin > 2.0), "yielding flag", info.dmax - info.dmin, 2.0);
                /* the reversal search finds the sampled count of reversals
                 * (these random cases have no pair closer than 2 pi/2^16) */
                if (ws.nrev != ref.nrev) {
                    ++nrev_bad;
                    printf("FAIL reversals: %d located, %d in the samples (H = %d, class %d)\n",
                           ws.nrev, ref.nrev, H, cls);
                }
                ncase++;
                if (ref.nrev > 2 && info.yielding)
                    ninner++;
                if (!info.yielding)
                    nelastic++;
            }
        }
    }
    failures += nrev_bad;
    /* the classes must really produce inner loops and elastic elements */
    check(ninner >= 12, "cases with inner loops", (double)ninner, 12.0);
    check(nelastic >= 12, "elastic cases", (double)nelastic, 12.0);
    printf("2. sampled return mapping (N = 2^16, %d cases, %d with inner loops, %d elastic):\n"
           "   max |F - F_sampled| = %.3g, max error / (sampling bound + rounding) = %.3f,"
           " max |dmax/dmin - sampled| = %.3g, max |f(pieces) - f_sampled| = %.3g\n",
           ncase, ninner, nelastic, worst_err, worst_ratio, worst_info, worst_pieces);
}

/* ---- 4. continuity through events ------------------------------------------ */
/* Sweep c(p) = c0 + p dc over nstep steps; the play is 1-Lipschitz in the
 * sup norm, so |F_i(c + dc) - F_i(c)| <= 2 sup|df| <= 4 |dc|_1: a jump
 * beyond that is a discontinuity.  Returns the largest increment / bound. */
static double sweep(int H, const double *cbase, const double *dc, double al, int nstep,
                    int *nev_changes)
{
    const int n = SSI_HB_NC(H);
    double c[NMAX], F[NMAX], Fp[NMAX], worst = 0.0, bound = 4.0 * norm1(n, dc) + 1e-13;
    ssi_hb_elem_info info;
    int s, i, nev_prev = -1;

    *nev_changes = 0;
    for (s = 0; s <= nstep; s++) {
        double inc = 0.0;
        for (i = 0; i < n; i++)
            c[i] = cbase[i] + (s - nstep / 2) * dc[i];
        call(H, c, al, F, NULL, &info);
        if (s > 0) {
            for (i = 0; i < n; i++)
                inc = fmax(inc, fabs(F[i] - Fp[i]));
            worst = fmax(worst, inc / bound);
            if (info.nevents != nev_prev)
                ++*nev_changes;
        }
        memcpy(Fp, F, sizeof(double) * (size_t)n);
        nev_prev = info.nevents;
    }
    return worst;
}

static void test_continuity(tu_rng *r)
{
    double worst = 0.0, w;
    int k, nch, nch_total = 0;

    /* dmax - dmin through 2, each gauge branch, steps of 1e-7 relative */
    for (k = 0; k < 3; k++) {
        double chat[7], c[7], dc[7];
        int i;
        rand_poly(r, 3, 1.5 * (k - 1), 1.0, 1.5, 0, 0.0, chat);
        scale_to_range(3, chat, 0.0, c);
        dc[0] = 0.0;
        for (i = 1; i < 7; i++)
            dc[i] = 1e-7 * c[i];
        w = sweep(3, c, dc, 0.3, 2000, &nch);
        nch_total += nch;
        check(w <= 1.0, "continuity through dmax - dmin = 2", w, 1.0);
        worst = fmax(worst, w);
    }
    /* an inner-loop reversal pair appearing during yielding */
    {
        double c3[7], dc[7] = {0}, bstar, al;
        if (inner_loop_case(3.0, c3, &bstar, &al)) {
            dc[5] = 1e-7 * c3[5];
            dc[6] = 1e-7 * c3[6];
            w = sweep(3, c3, dc, al, 2000, &nch);
            nch_total += nch;
            check(w <= 1.0, "continuity through a reversal pair's birth", w, 1.0);
            worst = fmax(worst, w);
        }
    }
    /* the global maximum jumping between two near-equal maxima:
     * d = 2 cos 2 theta + e cos theta + 0.3 sin 3 theta, e through 0 */
    {
        double c[7] = {0.1, 0.0, 0.0, 2.0, 0.0, 0.0, 0.3}, dc[7] = {0, 1e-9, 0, 0, 0, 0, 0};
        w = sweep(3, c, dc, 0.1, 2000, &nch);
        check(w <= 1.0, "continuity through a switch of the global maximum", w, 1.0);
        worst = fmax(worst, w);
    }
    /* the sweeps must cross events (the event count changes) */
    check(nch_total >= 4, "event count changes inside the sweeps", (double)nch_total, 4.0);
    printf("4. continuity: max increment / Lipschitz bound 4 |dc|_1 = %.3f (tol 1), %d event changes crossed\n",
           worst, nch_total);
}

/* ---- 5. gauge and bad input ------------------------------------------------ */
static void test_gauge(tu_rng *r)
{
    double c[NMAX], F[NMAX], dF[NMAX * NMAX], bad[3] = {0.0, 1.0, 0.0}, worst0 = 0.0;
    int k, i, exact = 1;

    for (k = 0; k < 20; k++) {
        const int H = 1 + k % 10, n = SSI_HB_NC(H);
        double s;
        rand_poly(r, H, 0.0, 1.0, 1.0, 0, 0.0, c);
        s = norm1(n - 1, c + 1);
        /* |d - c0| <= 0.9 |c|_1 scale and |c0| <= 0.05: 0 in [dmax - 1, dmin + 1] */
        for (i = 1; i < n; i++)
            c[i] *= 0.9 / s;
        c[0] = tu_uniform(r, -0.05, 0.05);
        call(H, c, tu_uniform(r, 0.0, 1.0), F, dF, NULL);
        for (i = 0; i < n; i++)
            exact &= F[i] == c[i];
        for (i = 0; i < n * n; i++)
            exact &= dF[i] == (i % (n + 1) == 0 ? 1.0 : 0.0);
    }
    check(exact, "elastic element with 0 in [dmax-1, dmin+1]: F = c, dF = I exactly", 0.0, 0.0);

    /* alpha = 0 and yielding: the mean of d is neutral (the offset follows
     * it), so F does not depend on c[0] and column 0 of dF vanishes; both
     * to rounding, a few ulps of the amplitude.  The HB solver must pin
     * the mean with a gauge of its own. */
    for (k = 0; k < 10; k++) {
        const int H = 1 + 3 * (k % 4), n = SSI_HB_NC(H);
        double F2[NMAX], s, e = 0.0;
        rand_poly(r, H, tu_uniform(r, -2.0, 2.0), tu_uniform(r, 1.5, 5.0), 2.0, 0, 0.0, c);
        s = norm1(n, c);
        call(H, c, 0.0, F, dF, NULL);
        for (i = 0; i < n; i++)
            e = fmax(e, fabs(dF[i * n]));
        c[0] += 0.37;
        call(H, c, 0.0, F2, NULL, NULL);
        for (i = 0; i < n; i++)
            e = fmax(e, fabs(F2[i] - F[i]));
        check(e <= 1e-13 * s, "alpha = 0: F independent of the mean, dF[:, 0] = 0", e, 1e-13 * s);
        worst0 = fmax(worst0, e / s);
    }

    /* ssi_hb_eval against the direct sum and a central difference */
    {
        double d, dd, ref, drf = 0.0, dp, dm, th = 1.234;
        const int H = 10;
        rand_poly(r, H, 0.3, 1.0, 1.0, 0, 0.0, c);
        ref = c[0];
        for (i = 1; i <= H; i++) {
            ref += c[2 * i - 1] * cos(i * th) + c[2 * i] * sin(i * th);
            drf += i * (c[2 * i] * cos(i * th) - c[2 * i - 1] * sin(i * th));
        }
        check(ssi_hb_eval(H, c, th, &d, &dd) == SSI_SUCCESS && fabs(d - ref) <= 1e-14 * norm1(21, c) &&
                  fabs(dd - drf) <= 1e-13 * norm1(21, c),
              "ssi_hb_eval against the direct sum", fabs(d - ref) + fabs(dd - drf), 1e-13);
        ssi_hb_eval(H, c, th + 1e-6, &dp, NULL);
        ssi_hb_eval(H, c, th - 1e-6, &dm, NULL);
        check(fabs((dp - dm) / 2e-6 - dd) <= 1e-7 * norm1(21, c), "ssi_hb_eval d' against a difference",
              fabs((dp - dm) / 2e-6 - dd), 1e-7);
        check(ssi_hb_eval(SSI_HB_H_MAX + 1, c, th, &d, NULL) == SSI_EBADPARAM &&
                  ssi_hb_eval(H, c, th, NULL, NULL) == SSI_EBADPARAM,
              "ssi_hb_eval bad input rejected", 0, 0);
    }

    check(ssi_hb_bilinear(0, bad, 0.5, F, NULL, NULL, &ws) == SSI_EBADPARAM, "H = 0 rejected", 0, 0);
    check(ssi_hb_bilinear(-1, bad, 0.5, F, NULL, NULL, &ws) == SSI_EBADPARAM, "H < 0 rejected", 0, 0);
    check(ssi_hb_bilinear(SSI_HB_H_MAX + 1, c, 0.5, F, NULL, NULL, &ws) == SSI_EBADPARAM,
          "H > max rejected", 0, 0);
    check(ssi_hb_bilinear(1, bad, 1.5, F, NULL, NULL, &ws) == SSI_EBADPARAM, "alpha = 1.5 rejected", 0, 0);
    check(ssi_hb_bilinear(1, bad, -0.1, F, NULL, NULL, &ws) == SSI_EBADPARAM, "alpha < 0 rejected", 0, 0);
    check(ssi_hb_bilinear(1, bad, NAN, F, NULL, NULL, &ws) == SSI_EBADPARAM, "alpha = NaN rejected", 0, 0);
    bad[2] = NAN;
    check(ssi_hb_bilinear(1, bad, 0.5, F, NULL, NULL, &ws) == SSI_EBADPARAM, "NaN coefficient rejected", 0, 0);
    bad[2] = INFINITY;
    check(ssi_hb_bilinear(1, bad, 0.5, F, NULL, NULL, &ws) == SSI_EBADPARAM, "infinite coefficient rejected", 0, 0);
    bad[2] = 0.0;
    check(ssi_hb_bilinear(1, bad, 0.5, F, NULL, NULL, NULL) == SSI_EBADPARAM, "NULL workspace rejected", 0, 0);
    check(ssi_hb_bilinear(1, bad, 0.5, F, NULL, NULL, &ws) == SSI_SUCCESS, "valid input accepted", 0, 0);
    {   /* finite coefficients whose sum or integrals overflow (fuzz_hb) */
        ssi_hb_elem_kept kp;
        double big[7] = {0.0, 1.5e308, 1.5e308, 0.0, 0.0, 0.0, 0.0};

        check(ssi_hb_bilinear(3, big, 0.1, F, NULL, NULL, &ws) == SSI_ENONFINITE &&
                  !ssi_hb_bilinear_keep(&ws, &kp),
              "overflowing coefficients: ENONFINITE and nothing kept", 0, 0);
        big[1] = big[2] = 1e300;
        check(ssi_hb_bilinear(3, big, 0.1, F, NULL, NULL, &ws) == SSI_SUCCESS,
              "large coefficients below the overflow accepted", 0, 0);
    }
    printf("5. gauge: F = c and dF = I exactly for 20 elastic elements; alpha = 0: max |F(c0 + 0.37) - F(c0)|, "
           "|dF[:, 0]| = %.3g |c|_1 (tol 1e-13); bad input rejected\n",
           worst0);
}

/* ---- 6. half-wave symmetry -------------------------------------------------- */
static void test_halfwave(tu_rng *r)
{
    const int Hs[] = {3, 7, 15, 31};
    double worst = 0.0;
    int ih, ia;

    for (ih = 0; ih < 4; ih++)
        for (ia = 0; ia < 3; ia++) {
            const int H = Hs[ih], n = SSI_HB_NC(H);
            double c[NMAX], F[NMAX], e = 0.0, s;
            int k;
            rand_poly(r, H, 0.0, tu_uniform(r, 1.5, 6.0), 1.5, H >= 3 ? 3 : 0, 1.0, c);
            for (k = 2; k <= H; k += 2)
                c[2 * k - 1] = c[2 * k] = 0.0;
            call(H, c, 0.5 * ia, F, NULL, NULL);
            e = fabs(F[0]);
            for (k = 2; k <= H; k += 2)
                e = fmax(e, fmax(fabs(F[2 * k - 1]), fabs(F[2 * k])));
            s = norm1(n, c);
            /* d(theta + pi) = -d(theta): f is odd in the same sense; rounding
             * only (a few hundred ulps of the amplitude) */
            check(e <= 1e-13 * s, "half-wave symmetric d: even harmonics of F vanish", e, 1e-13 * s);
            worst = fmax(worst, e / s);
        }
    printf("6. half-wave symmetry: max |even harmonic of F| / |c|_1 = %.3g (tol 1e-13)\n", worst);
}

/* ---- 8. events between the samples ---------------------------------------- */
/* The element at order H against the same deformation at order 2H + 1
 * (zero harmonics above H): the reversal search samples d' on a grid at
 * least twice as fine there, with other offsets, so an event that falls
 * between the coarse samples is found by the fine grid even where the
 * coarse one misses it.  The exact F is the same: they must agree to
 * rounding, with the same events.  Cases: the deformation of element R1 of
 * three-element found by a random sweep of HB(7) continuations (three
 * zeros of d' within one sampling interval near each extremum, missed at
 * H = 7 and found at H = 8 before the bisection of hb_reversals: F
 * differed by 9.5e-4 and Newton stalled there), and random deformations
 * whose harmonics decay like 1/k, odd only (half-wave symmetric, as the
 * building's) or all, with ductility 2 to 15.  The found case and 20 of
 * its perturbations also against the sampled return mapping's reversal
 * count. */
static void test_between_samples(tu_rng *r)
{
    static const double found[15] = {
        0.0, -12.978516091752244, -2.5936626352634922, 0.0, 0.0,
        0.81674623261921464, 0.5345274035300146, 0.0, 0.0,
        -0.32288541082239131, 0.48891238138101295, 0.0, 0.0,
        0.29476670953265177, -0.20536126704014904};
    const int Hs[] = {5, 7, 11, 15};
    double worst = 0.0, F[NMAX], G[NMAX], c[NMAX];
    int ih, i, rep, nev_diff = 0, ncase = 0, nclose = 0;
    ssi_hb_elem_info a, b;

    for (ih = -1; ih < 4; ih++)
        for (rep = 0; rep < (ih < 0 ? 200 : 150); rep++) {
            const int H = ih < 0 ? 7 : Hs[ih], n = SSI_HB_NC(H), n2 = SSI_HB_NC(2 * H + 1);
            const double al = ih < 0 ? 0.2937 : tu_uniform(r, 0.0, 0.5);
            double e = 0.0, sc;
            int k;

            if (ih < 0) {
                /* the found deformation, then perturbed by up to 10 % per
                 * coefficient and shifted in time by a random angle */
                const double ph = rep == 0 ? 0.0 : tu_uniform(r, 0.0, 2.0 * PI);

                c[0] = 0.0;
                for (k = 1; k <= 7; k++) {
                    const double u = rep == 0 ? 1.0 : 1.0 + tu_uniform(r, -0.1, 0.1);
                    const double ca = u * found[2 * k - 1], sa = u * found[2 * k];

                    c[2 * k - 1] = ca * cos(k * ph) - sa * sin(k * ph);
                    c[2 * k] = ca * sin(k * ph) + sa * cos(k * ph);
                }
            } else {
                rand_poly(r, H, 0.0, tu_uniform(r, 2.0, 15.0), 1.0, 0, 0.0, c);
                if (rep % 2 == 0)
                    for (k = 2; k <= H; k += 2)
                        c[2 * k - 1] = c[2 * k] = 0.0;
            }
            for (i = n; i < n2; i++)
                c[i] = 0.0;
            if (call(2 * H + 1, c, al, G, NULL, &b) != SSI_SUCCESS ||
                call(H, c, al, F, NULL, &a) != SSI_SUCCESS)
                continue;
            if (ih < 0 && rep < 20) {
                /* and the reversals against the 2^16 samples, a path with
                 * no event search (the closest pair here is 0.1 apart) */
                static ref_out ref;

                ref_sampled(H, c, al, &ref);
                if (ws.nrev != ref.nrev) {
                    ++nev_diff;
                    printf("FAIL reversals: %d located, %d in the samples\n", ws.nrev, ref.nrev);
                }
            }
            for (i = 0; i < n; i++)
                e = fmax(e, fabs(F[i] - G[i]));
            sc = norm1(n, c);
            check(e <= 1e-12 * sc, "F at order H vs at order 2H + 1 (finer samples)", e, 1e-12 * sc);
            if (a.nevents != b.nevents) {
                ++nev_diff;
                printf("FAIL events: %d at order %d, %d at order %d\n", a.nevents, H, b.nevents,
                       2 * H + 1);
            }
            worst = fmax(worst, e / sc);
            /* reversals closer than a coarse sampling interval */
            for (i = 1; i < ws.nrev; i++)
                if (ws.rev_theta[i] - ws.rev_theta[i - 1] < 2.0 * PI / SSI_HB_NSAMP(H)) {
                    nclose++;
                    break;
                }
            ncase++;
        }
    failures += nev_diff;
    check(nclose >= 10, "cases with reversals closer than the sampling", (double)nclose, 10.0);
    printf("8. events between the samples (%d cases, %d with reversals closer than the "
           "sampling): max |F_H - F_2H+1| / |c|_1 = %.3g (tol 1e-12)\n", ncase, nclose, worst);
}

/* 9. The force at order K from the pieces kept at order H
 * (ssi_hb_bilinear_raise, the slaved tail's first round) against the
 * element evaluated at K on the same deformation (its own samples and
 * event search), yielding and elastic, and its refusals. */
static void test_raise(tu_rng *r)
{
    const int Hs[] = {3, 7, 15, 31};
    static ssi_hb_elem_kept kp;
    double worst = 0.0, wy = 0.0, F[NMAX], G[NMAX], c[NMAX], y;
    int ih, rep, i, ncase = 0, nyield = 0, bad = 0;
    ssi_hb_elem_info b;

    for (ih = 0; ih < 4; ih++)
        for (rep = 0; rep < 60; rep++) {
            const int H = Hs[ih], K = 2 * H + 1, n = SSI_HB_NC(H), nk = SSI_HB_NC(K);
            const double al = tu_uniform(r, 0.0, 0.5);
            double e = 0.0, sc;

            /* every third stays elastic (first harmonic below 0.6) */
            rand_poly(r, H, tu_uniform(r, -1.0, 1.0),
                      rep % 3 == 0 ? tu_uniform(r, 0.1, 0.6) : tu_uniform(r, 1.5, 15.0), 1.0, 0, 0.0,
                      c);
            for (i = n; i < nk; i++)
                c[i] = 0.0;
            if (call(H, c, al, F, NULL, NULL) != SSI_SUCCESS || !ssi_hb_bilinear_keep(&ws, &kp) ||
                call(K, c, al, G, NULL, &b) != SSI_SUCCESS)
                continue;
            if (ssi_hb_bilinear_raise(K, c, al, &kp, F, &y, &ws) != SSI_SUCCESS) {
                bad++;
                printf("FAIL raise refused a kept call (H %d)\n", H);
                continue;
            }
            for (i = 0; i < nk; i++)
                e = fmax(e, fabs(F[i] - G[i]));
            sc = norm1(n, c);
            check(e <= 1e-12 * sc, "F raised from order H vs evaluated at 2H + 1", e, 1e-12 * sc);
            check(fabs(y - (double)b.yield_frac) <= 1e-12, "yield fraction raised vs evaluated",
                  fabs(y - (double)b.yield_frac), 1e-12);
            worst = fmax(worst, e / sc);
            wy = fmax(wy, fabs(y - (double)b.yield_frac));
            nyield += b.yielding;
            ncase++;
            /* refusals: another deformation, an order below the call's */
            c[1] += 1e-3;
            bad += ssi_hb_bilinear_raise(K, c, al, &kp, F, &y, &ws) != SSI_EBADPARAM;
            c[1] -= 1e-3;
            c[n] = 1e-3;
            bad += ssi_hb_bilinear_raise(K, c, al, &kp, F, &y, &ws) != SSI_EBADPARAM;
            c[n] = 0.0;
            bad += H > 1 && ssi_hb_bilinear_raise(H - 1, c, al, &kp, F, &y, &ws) != SSI_EBADPARAM;
        }
    failures += bad;
    check(nyield >= 60 && ncase - nyield >= 20, "yielding and elastic cases",
          (double)(ncase - nyield), 20.0);
    printf("9. raised from the kept pieces (%d cases, %d yielding): max |F - F_2H+1| / |c|_1 = "
           "%.3g (tol 1e-12), yield fraction %.3g; %d refusals wrong\n",
           ncase, nyield, worst, wy, bad);
}

int main(void)
{
    tu_rng r;
    int i;

    for (i = 0; i < NS; i++) {
        cos_t[i] = cos(2.0 * PI * i / NS);
        sin_t[i] = sin(2.0 * PI * i / NS);
    }
    tu_seed(&r, 20240611u);
    test_h1(&r);
    test_sampled(&r);
    test_continuity(&r);
    test_gauge(&r);
    test_halfwave(&r);
    test_between_samples(&r);
    test_raise(&r);
    return tu_finish("test_hb_bilinear", failures);
}
