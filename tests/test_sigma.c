/*
 * test_sigma: the generated sigma1..sigma4 (and d sigma/d Omega) of every
 * model against an independent numerical path: eqs. (1)-(3) solved with GSL
 * complex LU at random Omega and random Table 1 inputs.
 */
#include <complex.h>
#include <float.h>

#include "testutil.h"

#ifndef NPOINTS
#define NPOINTS 400
#endif
/* Points per model, each with random inputs: of every 4, 2 are at a random
 * Omega in [0.05, 3] (200 in all), one on the peak of |H| and one on the peak
 * of |G| in that range (resonance(), below). */
#define NSCAN 300

/*
 * Value tolerance.  Both paths evaluate the same rational function of Omega:
 * GSL by a backward-stable 2x2 / 1x1 complex LU, the generated code by a
 * closed form.  Each sigma is a real or imaginary part of H or G, which can
 * cross zero while |H| stays large, and near a lightly damped soil mode the
 * systems are ill conditioned (kappa up to ~1e4): there no evaluation from the
 * rounded p can be better than ~eps kappa |H| in each part.  So the check is
 *   |a - b| <= TOL_SIGMA max(|a|, |b|, 1e-3 scale) + KAPPA_ULPS eps kappa scale
 * with scale the natural size of that sigma (|H|/W, |H|, W|G|, W^2|G|) and
 * kappa the 1-norm condition number of the system it comes from.  Away from
 * the modes (kappa ~ 1..10) this is the 1e-12 relative test (1e-12 leaves
 * ~1e3 of margin over round-off and any wrong term is >= 1e-6); on a mode
 * peak it admits the error of a backward-stable evaluation, KAPPA_ULPS = 16
 * ulps times kappa, and nothing more.  Reported: worst |a-b|/tol (<= 1).
 * Calibration: an independent stable evaluation (complex Cramer's rule)
 * stays below 0.01 of this tolerance over 20000 such points.
 */
#define TOL_SIGMA 1e-12
#define KAPPA_ULPS 16.0
/*
 * Derivatives.  d sigma/d Omega is checked two ways.
 * (i) Against the exact derivative of the GSL path by implicit
 *     differentiation (A x' = b' - A' x, GSL LU), with the same form of
 *     tolerance as the values: 1e-10 relative + KAPPA_ULPS eps kappa times
 *     the natural size of d sigma/d Omega.  The extra solve and the rounding
 *     of x feed through A^-1 once more, so 1e-10 (1e2 above the value test)
 *     keeps the margin; a wrong derivative term is O(1).
 * (ii) Against a central difference of the GSL value path (the brief's
 *     check), Richardson-extrapolated, D = (4 D(h) - D(2h))/3, with the step
 *     h = 1e-3 min(Omega, l), l = min(|H|/|H'|, |G|/|G'|) the local length
 *     scale of the response (only the step uses the exact derivative).
 *     Truncation ~ (h/l)^4 ~ 1e-12, round-off ~ eps l/h ~ 2e-13, so 1e-6
 *     relative has >= 1e5 margin; a plain fixed step 1e-5 Omega fails near
 *     the sharp modes (measured 1.4e-5 relative), which is why the step
 *     follows the local scale.
 */
#define TOL_DSIGMA_EXACT 1e-10
#define TOL_DSIGMA_FD 1e-6
#define DSTEP 1e-3

/* Omega in [0.05, 3] where |H| (soil-structure mode of eqs. (1)-(2)) or |G|
 * (torsional foundation mode, eq. (3)) peaks: there the systems are worst
 * conditioned (lightly damped rocking), so a closed form that cancels badly
 * shows it.  Grid, then golden section. */
#define PEAK(hh, gg) gsl_complex_abs(use_g ? (gg) : (hh))
static double resonance(const ssi_model *m, const double *p, int use_g)
{
    gsl_complex hh, gg;
    double best = -1.0, wb = 0.05, a, b, c, d, fc, fd;
    const double gr = 0.6180339887498949;
    int k;

    for (k = 0; k < NSCAN; ++k) {
        double w = 0.05 + (3.0 - 0.05) * k / (NSCAN - 1);
        if (tu_ref_hg(m, p, w, &hh, &gg) == 0 && PEAK(hh, gg) > best) {
            best = PEAK(hh, gg);
            wb = w;
        }
    }
    a = fmax(0.05, wb - 3.0 / (NSCAN - 1));
    b = fmin(3.0, wb + 3.0 / (NSCAN - 1));
    c = b - gr * (b - a);
    d = a + gr * (b - a);
    tu_ref_hg(m, p, c, &hh, &gg);
    fc = PEAK(hh, gg);
    tu_ref_hg(m, p, d, &hh, &gg);
    fd = PEAK(hh, gg);
    for (k = 0; k < 60; ++k) {
        if (fc > fd) {
            b = d; d = c; fd = fc;
            c = b - gr * (b - a);
            tu_ref_hg(m, p, c, &hh, &gg);
            fc = PEAK(hh, gg);
        } else {
            a = c; c = d; fc = fd;
            d = a + gr * (b - a);
            tu_ref_hg(m, p, d, &hh, &gg);
            fd = PEAK(hh, gg);
        }
    }
    return 0.5 * (a + b);
}

static double relerr(double a, double b, double scale)
{
    double d = fmax(fmax(fabs(a), fabs(b)), 1e-3 * scale);
    if (a == b)
        return 0.0;
    return fabs(a - b) / d;
}

/* |a-b| / (tol max(|a|,|b|,1e-3 scale) + KAPPA_ULPS eps kappa scale) */
static double tolratio(double a, double b, double scale, double tol, double kappa)
{
    double t = tol * fmax(fmax(fabs(a), fabs(b)), 1e-3 * scale) +
               KAPPA_ULPS * DBL_EPSILON * kappa * scale;
    if (a == b)
        return 0.0;
    return fabs(a - b) / t;
}

/* 1-norm condition numbers of the systems behind H (eqs. (1)-(2), 2x2) and
 * G (eq. (3), 1x1). */
static void conds(const ssi_model *m, const double *p, double w, double *kh,
                  double *kg)
{
    const double w2 = w * w, h1 = p[SSI_P_H1], j1 = p[SSI_P_J1];
    gsl_complex a00 = tu_c(-w2 + p[SSI_P_KV], w * p[SSI_P_CV]);
    gsl_complex a01 = tu_c(-w2 * h1, 0.0);
    gsl_complex a11 = tu_c(-w2 * (tu_i1(m, p) + h1 * h1) + p[SSI_P_KPHI], w * p[SSI_P_CPHI]);
    gsl_complex det = gsl_complex_sub(gsl_complex_mul(a00, a11), gsl_complex_mul(a01, a01));
    double c0 = gsl_complex_abs(a00) + gsl_complex_abs(a01);
    double c1 = gsl_complex_abs(a01) + gsl_complex_abs(a11);
    /* A^-1 = adj(A)/det has the same column sums as A, swapped */
    double n1 = fmax(c0, c1);
    *kh = n1 * n1 / gsl_complex_abs(det);
    *kg = (fabs(p[SSI_P_KTHETA]) + w2 * j1 + w * fabs(p[SSI_P_CTHETA])) /
          gsl_complex_abs(tu_c(-w2 * j1 + p[SSI_P_KTHETA], w * p[SSI_P_CTHETA]));
}

/* The same elimination of eqs. (1)-(3) in long double (64-bit mantissa):
 * Cramer's rule on the 2x2 translation-rocking block and the scalar
 * torsion equation.  Its own rounding error is about kappa * 1e-19, four
 * orders below the 1e-12 the generated sigma must meet, so unlike the
 * double-precision GSL path it can referee the plain relative criterion
 * even on the foundation-mode peaks (kappa up to ~1e3). */
static void ld_sigma(const ssi_model *m, const long double *p, long double w,
                     long double *s)
{
    typedef long double complex lc;
    const long double W = w, w2 = W * W, h1 = p[SSI_P_H1], j1 = p[SSI_P_J1];
    const long double i1 = tu_is(m, "rotary") ? p[SSI_P_I1] : 0.0L;
    lc a0 = (-w2 + (long double)p[SSI_P_KV]) + I * (W * (long double)p[SSI_P_CV]);
    lc a1 = -w2 * h1, a2 = -w2 * h1;
    lc a3 = (-w2 * (i1 + h1 * h1) + (long double)p[SSI_P_KPHI]) +
            I * (W * (long double)p[SSI_P_CPHI]);
    lc b0 = w2, b1 = w2 * h1;
    lc det = a0 * a3 - a1 * a2;
    lc ub = (b0 * a3 - a1 * b1) / det, ph = (a0 * b1 - a2 * b0) / det;
    lc hh = ub + h1 * ph;
    lc ag = (-w2 * j1 + (long double)p[SSI_P_KTHETA]) + I * (W * (long double)p[SSI_P_CTHETA]);
    lc gg = w2 * j1 / ag;
    s[0] = -cimagl(hh) / W;
    s[1] = -creall(hh);
    s[2] = -W * cimagl(gg);
    s[3] = -w2 * creall(gg);
}

/* Relative condition number of sigma_k with respect to the inputs that a
 * double evaluation must round (Omega and the model constants): the sum of
 * |d log sigma_k / d log x_j|, by central differences in long double.
 * Near a lightly damped rocking resonance Kphi - Omega^2 h1^2 nearly
 * cancels and this reaches ~1e5: no double-precision algorithm (GSL's LU
 * included) can then be better than about eps * kappa. */
static void ld_kappa(const ssi_model *m, const double *p, double w, double *kap)
{
    static const int idx[] = {SSI_P_H1, SSI_P_J1, SSI_P_I1, SSI_P_KV, SSI_P_CV,
                              SSI_P_KPHI, SSI_P_CPHI, SSI_P_KTHETA, SSI_P_CTHETA};
    long double pl[SSI_NP], s0[4], sp[4], sm[4], hstep = 1e-7L;
    size_t j;
    int k, q;
    for (q = 0; q < SSI_NP; ++q)
        pl[q] = p[q];
    ld_sigma(m, pl, w, s0);
    for (k = 0; k < 4; ++k)
        kap[k] = 0.0;
    for (j = 0; j <= sizeof idx / sizeof *idx; ++j) {
        long double wp = w, wm = w;
        for (q = 0; q < SSI_NP; ++q)
            pl[q] = p[q];
        if (j == sizeof idx / sizeof *idx) {
            wp = w * (1 + hstep);
            wm = w * (1 - hstep);
        } else {
            pl[idx[j]] = p[idx[j]] * (1 + hstep);
        }
        ld_sigma(m, pl, wp, sp);
        if (j < sizeof idx / sizeof *idx)
            pl[idx[j]] = p[idx[j]] * (1 - hstep);
        ld_sigma(m, pl, wm, sm);
        for (k = 0; k < 4; ++k)
            if (s0[k] != 0.0L)
                kap[k] += (double)fabsl((sp[k] - sm[k]) / (2 * hstep * s0[k]));
    }
}

int main(void)
{
    const ssi_model *models[3];
    int failures = 0, im;
    tu_rng rng;

    gsl_set_error_handler_off();
    models[0] = &ssi_model_paper;
    models[1] = &ssi_model_rotary;
    models[2] = &ssi_model_rigid;
    tu_seed(&rng, UINT64_C(20240601));

    for (im = 0; im < 3; ++im) {
        const ssi_model *m = models[im];
        const int rigid = tu_is(m, "rigid");
        tu_worst wv, wd, wf, wplain, wld;
        int n_above_1e12 = 0;
        int i, nfail_model = 0;

        tu_worst_init(&wv);
        tu_worst_init(&wd);
        tu_worst_init(&wf);
        tu_worst_init(&wplain);
        tu_worst_init(&wld);
        if (m->sigma == NULL || m->nsigma != 4) {
            printf("FAIL %s: sigma %s, nsigma = %d (expected a sigma "
                   "function with nsigma = 4)\n", m->name,
                   m->sigma == NULL ? "NULL" : "set", m->nsigma);
            ++failures;
            continue;
        }
        for (i = 0; i < NPOINTS; ++i) {
            ssi_inputs in;
            ssi_real p[SSI_NP];
            double w, s[4], ds[4], s2[4], ref[4], rp[4], rm[4], dref[4], dfd[4];
            double sc[4], dsc[4], h, ell, kh, kg;
            gsl_complex hh, gg, dh, dg;
            int rc, k;

            tu_random_inputs(&rng, &in);
            w = tu_uniform(&rng, 0.05, 3.0);
            rc = ssi_constants(m, &in, p);
            if (rc != SSI_SUCCESS) {
                printf("FAIL %s: ssi_constants rejected valid inputs: %s\n",
                       m->name, ssi_strerror(rc));
                ++nfail_model;
                continue;
            }
            if (!rigid && i % 4 >= 2) /* the hardest places for a closed form */
                w = resonance(m, p, i % 4 == 3);
            for (k = 0; k < 4; ++k)
                s[k] = ds[k] = s2[k] = NAN;
            m->sigma(w, p, s, ds);
            m->sigma(w, p, s2, NULL); /* dsigma is nullable */
            for (k = 0; k < 4; ++k)
                if (!(s2[k] == s[k])) {
                    printf("FAIL %s: sigma%d differs with dsigma = NULL "
                           "(%.17g vs %.17g) at W = %.17g\n",
                           m->name, k + 1, s2[k], s[k], w);
                    ++nfail_model;
                }

            if (rigid) {
                /* Rigid base: no soil terms, sigma identically zero. */
                for (k = 0; k < 4; ++k) {
                    tu_worst_update(&wv, fabs(s[k]), "sigma%d W=%.6g", k + 1, w);
                    tu_worst_update(&wd, fabs(ds[k]), "dsigma%d W=%.6g", k + 1, w);
                    if (!(s[k] == 0.0) || !(ds[k] == 0.0))
                        ++nfail_model;
                }
                continue;
            }

            if (tu_ref_hg(m, p, w, &hh, &gg) || tu_ref_dhg(m, p, w, hh, gg, &dh, &dg)) {
                printf("FAIL %s: GSL reference singular at W = %.17g\n", m->name, w);
                ++nfail_model;
                continue;
            }
            tu_sigma_from_hg(w, hh, gg, ref);
            tu_dsigma_from_hg(w, hh, gg, dh, dg, dref);
            {
                /* Plain criterion of the issue: |gen - ref| <= 1e-12 of
                 * max(|ref|, 1e-3 x natural size) against the long-double
                 * elimination (the floor keeps a sigma that crosses zero
                 * from demanding an absolute error below rounding). */
                long double lds[4], pl[SSI_NP];
                double scl[4], kin[4];
                for (k = 0; k < SSI_NP; ++k)
                    pl[k] = p[k];
                ld_sigma(m, pl, w, lds);
                ld_kappa(m, p, w, kin);
                scl[0] = gsl_complex_abs(hh) / w;
                scl[1] = gsl_complex_abs(hh);
                scl[2] = w * gsl_complex_abs(gg);
                scl[3] = w * w * gsl_complex_abs(gg);
                for (k = 0; k < 4; ++k) {
                    long double den = fabsl(lds[k]) > 1e-3L * scl[k] ? fabsl(lds[k])
                                                                     : 1e-3L * scl[k];
                    double e = (double)(fabsl((long double)s[k] - lds[k]) / den);
                    /* 1e-12, or what rounding the inputs to double allows
                     * (4 eps kappa_in) where the problem is that sensitive */
                    double tol = 1e-12 > 4 * DBL_EPSILON * kin[k] ? 1e-12
                                                                  : 4 * DBL_EPSILON * kin[k];
                    tu_worst_update(&wld, e / tol, "sigma%d W=%.17g: rel err %.3g, tol %.3g, kappa_in %.3g",
                                    k + 1, w, e, tol, kin[k]);
                    if (e > 1e-12) {
                        ++n_above_1e12;
                        /* the plain 1e-12 may only be missed where the
                         * inputs' rounding alone costs more (kappa_in > 1e3) */
                        if (!(kin[k] > 1e3)) {
                            printf("FAIL %s: sigma%d rel err %.3g > 1e-12 at W = %.17g "
                                   "with kappa_in only %.3g\n", m->name, k + 1, e, w, kin[k]);
                            ++nfail_model;
                        }
                    }
                    if (!(e <= tol))
                        ++nfail_model;
                }
            }
            conds(m, p, w, &kh, &kg);
            ell = fmin(gsl_complex_abs(hh) / gsl_complex_abs(dh),
                       gsl_complex_abs(gg) / gsl_complex_abs(dg));
            h = DSTEP * fmin(w, ell);
            {
                gsl_complex hp, gp, hm, gm, hp2, gp2, hm2, gm2;
                double rp2[4], rm2[4];
                if (tu_ref_hg(m, p, w + h, &hp, &gp) || tu_ref_hg(m, p, w - h, &hm, &gm) ||
                    tu_ref_hg(m, p, w + 2 * h, &hp2, &gp2) ||
                    tu_ref_hg(m, p, w - 2 * h, &hm2, &gm2)) {
                    printf("FAIL %s: GSL reference singular near W = %.17g\n", m->name, w);
                    ++nfail_model;
                    continue;
                }
                tu_sigma_from_hg(w + h, hp, gp, rp);
                tu_sigma_from_hg(w - h, hm, gm, rm);
                tu_sigma_from_hg(w + 2 * h, hp2, gp2, rp2);
                tu_sigma_from_hg(w - 2 * h, hm2, gm2, rm2);
                for (k = 0; k < 4; ++k) {
                    double d1 = (rp[k] - rm[k]) / (2.0 * h);
                    double d2 = (rp2[k] - rm2[k]) / (4.0 * h);
                    dfd[k] = (4.0 * d1 - d2) / 3.0;
                }
            }

            /* natural sizes of sigma_k and of d sigma_k / d W */
            sc[0] = gsl_complex_abs(hh) / w;
            sc[1] = gsl_complex_abs(hh);
            sc[2] = w * gsl_complex_abs(gg);
            sc[3] = w * w * gsl_complex_abs(gg);
            dsc[0] = gsl_complex_abs(dh) / w + gsl_complex_abs(hh) / (w * w);
            dsc[1] = gsl_complex_abs(dh);
            dsc[2] = gsl_complex_abs(gg) + w * gsl_complex_abs(dg);
            dsc[3] = 2.0 * w * gsl_complex_abs(gg) + w * w * gsl_complex_abs(dg);

            for (k = 0; k < 4; ++k) {
                double kap = k < 2 ? kh : kg;
                double ev = tolratio(s[k], ref[k], sc[k], TOL_SIGMA, kap);
                double ed = tolratio(ds[k], dref[k], dsc[k], TOL_DSIGMA_EXACT, kap);
                double ef = relerr(ds[k], dfd[k], dsc[k]);
                tu_worst_update(&wplain, relerr(s[k], ref[k], sc[k]), "-");
                const char *fmt = "sigma%d %sW=%.17g h_ratio=%.6g chi=%.6g nu=%.4g "
                                  "dens=%.4g ebar=%.4g Oth=%.4g gyr=%.4g fgyr=%.4g: "
                                  "gen %.17g ref %.17g, kappa %.3g";
                const char *at = rigid || i % 4 < 2 ? "" : i % 4 == 2 ? "(|H| peak) "
                                                                       : "(|G| peak) ";
                tu_worst_update(&wv, ev, fmt, k + 1, at, w, in.h_ratio, in.chi, in.nu,
                                in.density_ratio, in.ebar, in.omega_theta,
                                in.gyration_ratio, in.floor_gyration_ratio,
                                s[k], ref[k], kap);
                tu_worst_update(&wd, ed, fmt, k + 1, at, w, in.h_ratio, in.chi, in.nu,
                                in.density_ratio, in.ebar, in.omega_theta,
                                in.gyration_ratio, in.floor_gyration_ratio,
                                ds[k], dref[k], kap);
                tu_worst_update(&wf, ef, fmt, k + 1, at, w, in.h_ratio, in.chi, in.nu,
                                in.density_ratio, in.ebar, in.omega_theta,
                                in.gyration_ratio, in.floor_gyration_ratio,
                                ds[k], dfd[k], kap);
                if (!tu_ok(ev, 1.0) || !tu_ok(ed, 1.0) ||
                    !tu_ok(ef, TOL_DSIGMA_FD))
                    ++nfail_model;
            }
        }
        if (rigid) {
            printf("%-6s sigma : max |sigma| = %.3g, max |dsigma| = %.3g "
                   "(must be exactly 0) over %d points\n",
                   m->name, wv.err, wd.err, NPOINTS);
        } else {
            printf("%-6s sigma : worst err/tol %.3g (tol %.0e rel + %g eps kappa) at %s\n",
                   m->name, wv.err, TOL_SIGMA, KAPPA_ULPS, wv.where);
            printf("%-6s dsigma vs implicit derivative: worst err/tol %.3g (tol %.0e rel + "
                   "%g eps kappa) at %s\n",
                   m->name, wd.err, TOL_DSIGMA_EXACT, KAPPA_ULPS, wd.where);
            printf("%-6s sigma : worst plain rel err %.3g vs GSL (|a-b|/max(|a|,|b|,1e-3 scale))\n",
                   m->name, wplain.err);
            printf("%-6s sigma : vs long-double elimination, worst err/tol %.3g at %s; "
                   "%d of %d values above 1e-12 (all where kappa_in > 1e3)\n",
                   m->name, wld.err, wld.where, n_above_1e12, 4 * NPOINTS);
            printf("%-6s dsigma vs central difference : worst rel err %.3g (tol %.0e) at %s\n",
                   m->name, wf.err, TOL_DSIGMA_FD, wf.where);
        }
        if (nfail_model)
            printf("FAIL %s: %d failed checks\n", m->name, nfail_model);
        failures += nfail_model;
    }
    return tu_finish("test_sigma", failures);
}
