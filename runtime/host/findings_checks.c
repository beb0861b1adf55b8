/*
 * ssi host: the checks of `ssi findings`, one function per finding of the
 * paper (Sections 5 and 6), registered in findings.c.  Each measures its
 * quantities with the helpers of findings_internal.h and sets the verdict
 * and the numbers; the criteria and their reasoning are in docs/findings.md.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "findings_internal.h"

/* ---- the checks --------------------------------------------------------- */


/* Figure 4 data: first peaks of A1 and A2 of tall structures for chi =
 * 100, 10, 5, 3 and alpha = 1, 0.1, 0.  want: 0 frequency, 1 amplitude. */
static int soil_tall(const ssi_model *m, const ssi_inputs *base,
                     ssi_finding *f, int want)
{
    static const double chi[4] = {100.0, 10.0, 5.0, 3.0};
    static const double alpha[3] = {1.0, 0.1, 0.0};
    ssi_inputs in[4];
    ssi_fig_curve c[4];
    int a, k, q, st, ok = 1;

    for (a = 0; a < 3; ++a) {
        for (k = 0; k < 4; ++k) {
            in[k] = *base;
            in[k].h_ratio = 4.0;
            in[k].chi = chi[k];
            in[k].alpha = alpha[a];
        }
        st = fd_spectra(m, in, 4, c);
        if (st != SSI_SUCCESS) {
            fd_free_curves(c, 4);
            return st;
        }
        for (q = 0; q < 2; ++q) {
            double v[4];
            char buf[256];
            int n = 0, good = 1;
            n += snprintf(buf + n, sizeof buf - (size_t)n, "alpha=%g A%d:",
                          alpha[a], q + 1);
            for (k = 0; k < 4; ++k) {
                ssi_fig_peak pk;
                if (fd_first_peak(&c[k], q, &pk) != 0) {
                    good = 0;
                    n += snprintf(buf + n, sizeof buf - (size_t)n,
                                  " chi=%g none", chi[k]);
                    continue;
                }
                v[k] = want ? pk.value : pk.omega;
                n += snprintf(buf + n, sizeof buf - (size_t)n,
                              " chi=%g %.4g@%.4f", chi[k], pk.value,
                              pk.omega);
                if (n >= (int)sizeof buf)
                    n = (int)sizeof buf - 1;
            }
            if (!good || !fd_strictly(v, 4, want))
                ok = 0;
            fd_addf(f, "%s%s", buf, (good && fd_strictly(v, 4, want)) ? "" :
                 " (not monotone)");
        }
        fd_free_curves(c, 4);
    }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

int chk_soil_freq_tall(const ssi_model *m, const ssi_inputs *b,
                              ssi_finding *f)
{
    return soil_tall(m, b, f, 0);
}

int chk_soil_amp_tall(const ssi_model *m, const ssi_inputs *b,
                             ssi_finding *f)
{
    return soil_tall(m, b, f, 1);
}

/* Short structures: first-peak A1, A2 on chi = 3 against chi = 100 for
 * the given alphas; more = 1 wants larger on soft soil. */
static int soil_short(const ssi_model *m, const ssi_inputs *base,
                      ssi_finding *f, const double *alpha, int nalpha,
                      int more)
{
    static const double chi[4] = {100.0, 10.0, 5.0, 3.0};
    ssi_inputs in[4];
    ssi_fig_curve c[4];
    int a, k, q, st, ok = 1;

    for (a = 0; a < nalpha; ++a) {
        for (k = 0; k < 4; ++k) {
            in[k] = *base;
            in[k].h_ratio = 1.0;
            in[k].chi = chi[k];
            in[k].alpha = alpha[a];
        }
        st = fd_spectra(m, in, 4, c);
        if (st != SSI_SUCCESS) {
            fd_free_curves(c, 4);
            return st;
        }
        for (q = 0; q < 2; ++q) {
            ssi_fig_peak pk[4];
            int good = 1;
            for (k = 0; k < 4; ++k)
                if (fd_first_peak(&c[k], q, &pk[k]) != 0)
                    good = 0;
            if (!good) {
                ok = 0;
                fd_addf(f, "alpha=%g A%d: a spectrum without a peak", alpha[a],
                     q + 1);
                continue;
            }
            if (more ? !(pk[3].value > pk[0].value)
                     : !(pk[3].value < pk[0].value))
                ok = 0;
            fd_addf(f, "alpha=%g A%d: chi=100 %.4g, chi=10 %.4g, chi=5 %.4g, "
                 "chi=3 %.4g (chi=3/chi=100 = %.3f)", alpha[a], q + 1,
                 pk[0].value, pk[1].value, pk[2].value, pk[3].value,
                 pk[3].value / pk[0].value);
        }
        fd_free_curves(c, 4);
    }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

int chk_short_elastic(const ssi_model *m, const ssi_inputs *b,
                             ssi_finding *f)
{
    static const double alpha[1] = {1.0};
    return soil_short(m, b, f, alpha, 1, 0);
}

int chk_short_nonlinear(const ssi_model *m, const ssi_inputs *b,
                               ssi_finding *f)
{
    static const double alpha[2] = {0.1, 0.0};
    return soil_short(m, b, f, alpha, 2, 1);
}

/* Second resonant peak of tall structures: prominence of the second peak
 * of A1 and A2 (0 when absent) for chi = 100, 10, 5, 3 and alpha = 1, 0.1,
 * 0.  Holds when, for every (alpha, A) with a second peak on chi = 100,
 * its prominence does not grow as chi falls and it is gone at chi = 3. */
int chk_second_peak(const ssi_model *m, const ssi_inputs *base,
                           ssi_finding *f)
{
    static const double chi[4] = {100.0, 10.0, 5.0, 3.0};
    static const double alpha[3] = {1.0, 0.1, 0.0};
    ssi_inputs in[4];
    ssi_fig_curve c[4];
    int a, k, q, st, ok = 1, tested = 0;

    for (a = 0; a < 3; ++a) {
        for (k = 0; k < 4; ++k) {
            in[k] = *base;
            in[k].h_ratio = 4.0;
            in[k].chi = chi[k];
            in[k].alpha = alpha[a];
        }
        st = fd_spectra(m, in, 4, c);
        if (st != SSI_SUCCESS) {
            fd_free_curves(c, 4);
            return st;
        }
        for (q = 0; q < 2; ++q) {
            double prom[4], rel[4];
            int npk[4], good;
            for (k = 0; k < 4; ++k) {
                ssi_fig_peak pk[8], mx;
                npk[k] = ssi_fig_curve_peaks(&c[k], q, PROMINENCE, pk, 8);
                prom[k] = npk[k] >= 2 ? pk[1].prominence : 0.0;
                rel[k] = (npk[k] >= 2 && ssi_fig_curve_max(&c[k], q, &mx) == 0)
                             ? prom[k] / mx.value : 0.0;
            }
            if (npk[0] < 2) {
                fd_addf(f, "alpha=%g A%d: no second peak even on chi=100",
                     alpha[a], q + 1);
                continue;
            }
            ++tested;
            good = npk[3] < 2;
            for (k = 1; k < 4; ++k)
                if (rel[k] > rel[k - 1])
                    good = 0;
            if (!good)
                ok = 0;
            fd_addf(f, "alpha=%g A%d peaks/second-peak prominence (fraction of "
                 "max): chi=100 %d/%.3f, chi=10 %d/%.3f, chi=5 %d/%.3f, "
                 "chi=3 %d/%.3f", alpha[a], q + 1, npk[0], rel[0], npk[1],
                 rel[1], npk[2], rel[2], npk[3], rel[3]);
        }
        fd_free_curves(c, 4);
    }
    f->verdict = (ok && tested > 0) ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* mu_e (e = 0 far, 1 near) over the Omega_theta grid of Fig. 5's soil set:
 * relative spread per (height, chi); dependent wants >= MARGINAL for
 * every curve, else < MARGINAL for every curve. */
static int chk_ot(const ssi_model *m, const ssi_inputs *base, ssi_finding *f,
                  int e, int dependent)
{
    fd_duct_cache *dc = fd_cache_get(m, base);
    int h, c, k, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h)
        for (c = 0; c < 3; ++c) {
            double v[OT_N], sp;
            for (k = 0; k < OT_N; ++k)
                v[k] = dc->soil[h][c][k].mu[e];
            sp = fd_rel_spread(v, OT_N);
            if (dependent ? !(sp >= MARGINAL) : !(sp < MARGINAL))
                ok = 0;
            fd_addf(f, "h=%g chi=%g: mu%d %.3f..%.3f over Omega_theta "
                 "0.5..2 (spread %.1f%%)", fd_heights[h], fd_soil_chi[c], e + 1,
                 fd_vmin(v, OT_N), fd_vmin(v, OT_N) + fd_abs_spread(v, OT_N),
                 100.0 * sp);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

int chk_far_ot(const ssi_model *m, const ssi_inputs *b, ssi_finding *f)
{
    return chk_ot(m, b, f, 0, 1);
}

int chk_near_ot(const ssi_model *m, const ssi_inputs *b,
                       ssi_finding *f)
{
    return chk_ot(m, b, f, 1, 0);
}

/* Soil effect on mu1 (far): increases as chi = 100 -> 5 -> 3 at every
 * Omega_theta, for tall and short; and larger for tall structures (mean
 * over Omega_theta of mu1(chi=3)/mu1(chi=100) - 1). */
int chk_far_soil(const ssi_model *m, const ssi_inputs *base,
                        ssi_finding *f)
{
    fd_duct_cache *dc = fd_cache_get(m, base);
    double mean[2];
    int h, k, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h) {
        double lo = INFINITY, hi = -INFINITY, sum = 0.0, sp_max = 0.0;
        int mono = 1;
        for (k = 0; k < OT_N; ++k) {
            double v[3], r;
            int c;
            for (c = 0; c < 3; ++c)
                v[c] = dc->soil[h][c][k].mu[0];
            if (!fd_strictly(v, 3, 1))
                mono = 0;
            r = v[2] / v[0] - 1.0;
            sum += r;
            if (r < lo)
                lo = r;
            if (r > hi)
                hi = r;
            if (fd_rel_spread(v, 3) > sp_max)
                sp_max = fd_rel_spread(v, 3);
        }
        mean[h] = sum / OT_N;
        if (!mono || !(sp_max >= MARGINAL))
            ok = 0;
        fd_addf(f, "h=%g: mu1 increases chi=100->5->3 at %s Omega_theta; "
             "mu1(chi=3)/mu1(chi=100)-1 from %+.1f%% to %+.1f%% (mean "
             "%+.1f%%), largest spread over chi %.1f%%", fd_heights[h],
             mono ? "every" : "not every", 100.0 * lo, 100.0 * hi,
             100.0 * mean[h], 100.0 * sp_max);
    }
    if (!(mean[0] > mean[1]))
        ok = 0;
    fd_addf(f, "tall effect %s short effect", mean[0] > mean[1] ? ">" : "<=");
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* The near element's insensitivity to a parameter (chi or ebar, three
 * values): over the Omega_theta grid, the largest relative spread of mu2
 * and where, of mu1, and the largest absolute ones. */
typedef struct fd_spreads {
    double worst, wot, far, aw, af;
} fd_spreads;

static void fd_spreads_init(fd_spreads *s)
{
    s->worst = s->far = s->aw = s->af = 0.0;
    s->wot = OT_LO;
}

/* v: mu2 at the three values, u: mu1, at Omega_theta ot. */
static void fd_spreads_add(fd_spreads *s, const double *v, const double *u, double ot)
{
    if (fd_rel_spread(v, 3) > s->worst) {
        s->worst = fd_rel_spread(v, 3);
        s->wot = ot;
    }
    s->far = fmax(s->far, fd_rel_spread(u, 3));
    s->aw = fmax(s->aw, fd_abs_spread(v, 3));
    s->af = fmax(s->af, fd_abs_spread(u, 3));
}

/* "<curve>: largest spread of mu2 over <what> ...", and 0 where the
 * spread of mu2 reaches MARGINAL. */
static int fd_spreads_report(ssi_finding *f, const fd_spreads *s, const char *curve,
                             const char *what)
{
    fd_addf(f, "%s: largest spread of mu2 over %s %.1f%% (at Omega_theta=%.1f), of mu1 "
            "%.1f%%; largest absolute spread mu2 %.3f, mu1 %.3f", curve, what,
            100.0 * s->worst, s->wot, 100.0 * s->far, s->aw, s->af);
    return s->worst < MARGINAL;
}

/* mu2 (near) over chi = 100, 5, 3: spread < MARGINAL at every Omega_theta. */
int chk_near_soil(const ssi_model *m, const ssi_inputs *base,
                         ssi_finding *f)
{
    fd_duct_cache *dc = fd_cache_get(m, base);
    int h, k, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h) {
        fd_spreads sp;
        char curve[32];

        fd_spreads_init(&sp);
        for (k = 0; k < OT_N; ++k) {
            double v[3], u[3];
            int c;
            for (c = 0; c < 3; ++c) {
                v[c] = dc->soil[h][c][k].mu[1];
                u[c] = dc->soil[h][c][k].mu[0];
            }
            fd_spreads_add(&sp, v, u, OT_AT(k));
        }
        snprintf(curve, sizeof curve, "h=%g", fd_heights[h]);
        if (!fd_spreads_report(f, &sp, curve, "chi"))
            ok = 0;
    }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Fig. 8: mu1 strictly increasing in ebar = 0.1, 0.2, 0.3 at every
 * Omega_theta, for both heights and chi = 100, 5. */
int chk_far_ebar(const ssi_model *m, const ssi_inputs *base,
                        ssi_finding *f)
{
    fd_duct_cache *dc = fd_cache_get(m, base);
    int h, c, k, e, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h)
        for (c = 0; c < 2; ++c) {
            int bad = 0;
            double badot = 0.0, sp_min = INFINITY;
            for (k = 0; k < OT_N; ++k) {
                double v[3];
                for (e = 0; e < 3; ++e)
                    v[e] = dc->ecc[h][c][e][k].mu[0];
                if (!fd_strictly(v, 3, 1) && !bad++)
                    badot = OT_AT(k);
                if (fd_rel_spread(v, 3) < sp_min)
                    sp_min = fd_rel_spread(v, 3);
            }
            if (bad) {
                ok = 0;
                fd_addf(f, "h=%g chi=%g: mu1 not increasing in ebar at %d of %d "
                     "Omega_theta (first %.1f); smallest spread %.1f%%",
                     fd_heights[h], fd_eb_chi[c], bad, OT_N, badot, 100.0 * sp_min);
            } else
                fd_addf(f, "h=%g chi=%g: mu1 increasing in ebar at all %d "
                     "Omega_theta; smallest spread %.1f%%", fd_heights[h],
                     fd_eb_chi[c], OT_N, 100.0 * sp_min);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* mu2 over ebar = 0.1, 0.2, 0.3: spread < MARGINAL at every Omega_theta. */
int chk_near_ebar(const ssi_model *m, const ssi_inputs *base,
                         ssi_finding *f)
{
    fd_duct_cache *dc = fd_cache_get(m, base);
    int h, c, k, e, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h)
        for (c = 0; c < 2; ++c) {
            fd_spreads sp;
            char curve[48];

            fd_spreads_init(&sp);
            for (k = 0; k < OT_N; ++k) {
                double v[3], u[3];
                for (e = 0; e < 3; ++e) {
                    v[e] = dc->ecc[h][c][e][k].mu[1];
                    u[e] = dc->ecc[h][c][e][k].mu[0];
                }
                fd_spreads_add(&sp, v, u, OT_AT(k));
            }
            snprintf(curve, sizeof curve, "h=%g chi=%g", fd_heights[h], fd_eb_chi[c]);
            if (!fd_spreads_report(f, &sp, curve, "ebar"))
                ok = 0;
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* The ebar effect on mu1, mu1(0.3)/mu1(0.1), grows as Omega_theta falls:
 * ratio at 0.5 > at 1.0 > at 1.5, for both heights and chi = 100, 5. */
int chk_ebar_weak(const ssi_model *m, const ssi_inputs *base,
                         ssi_finding *f)
{
    static const int ks[3] = {OT_K_05, OT_K_10, OT_K_15};
    fd_duct_cache *dc = fd_cache_get(m, base);
    int h, c, j, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h)
        for (c = 0; c < 2; ++c) {
            double r[3];
            for (j = 0; j < 3; ++j)
                r[j] = dc->ecc[h][c][2][ks[j]].mu[0] /
                       dc->ecc[h][c][0][ks[j]].mu[0];
            if (!fd_strictly(r, 3, 0))
                ok = 0;
            fd_addf(f, "h=%g chi=%g: mu1(ebar=0.3)/mu1(ebar=0.1) = %.3f, %.3f, "
                 "%.3f at Omega_theta = 0.5, 1, 1.5", fd_heights[h], fd_eb_chi[c],
                 r[0], r[1], r[2]);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Fig. 8: element 1 yields (mu1 > 1) at every Omega_theta and ebar. */
int chk_far_yields(const ssi_model *m, const ssi_inputs *base,
                          ssi_finding *f)
{
    fd_duct_cache *dc = fd_cache_get(m, base);
    int h, c, e, k;
    double lo = INFINITY;
    char where[96] = "";

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h)
        for (c = 0; c < 2; ++c)
            for (e = 0; e < 3; ++e)
                for (k = 0; k < OT_N; ++k)
                    if (dc->ecc[h][c][e][k].mu[0] < lo) {
                        lo = dc->ecc[h][c][e][k].mu[0];
                        snprintf(where, sizeof where, "h=%g chi=%g ebar=%g "
                                 "Omega_theta=%.1f", fd_heights[h], fd_eb_chi[c],
                                 fd_eb_ebar[e], OT_AT(k));
                    }
    fd_addf(f, "smallest mu1 %.3f at %s", lo, where);
    f->verdict = lo > 1.0 ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Fig. 6/7 data: tall, Omega_theta = 0.5, 1, 1.5, chi = 5, 100, ebar =
 * 0.05, 0.2, 0.4.  which 0: peak A3 increases with ebar (Fig. 6);
 * which 1: A4 of ebar = 0.05 above that of ebar = 0.4 at the former's
 * resonance and below it at twice that frequency (Fig. 7's reversal). */
static int ecc_spectra(const ssi_model *m, const ssi_inputs *base,
                       ssi_finding *f, int which)
{
    static const double ot[3] = {0.5, 1.0, 1.5};
    static const double chi[2] = {5.0, 100.0};
    static const double eb[3] = {0.05, 0.2, 0.4};
    ssi_inputs in[3];
    ssi_fig_curve c[3];
    int t, k, e, st, ok = 1;

    for (t = 0; t < 3; ++t)
        for (k = 0; k < 2; ++k) {
            for (e = 0; e < 3; ++e) {
                in[e] = *base;
                in[e].h_ratio = 4.0;
                in[e].omega_theta = ot[t];
                in[e].chi = chi[k];
                in[e].ebar = eb[e];
            }
            st = fd_spectra(m, in, 3, c);
            if (st != SSI_SUCCESS) {
                fd_free_curves(c, 3);
                return st;
            }
            if (which == 0) {
                double v[3];
                ssi_fig_peak pk;
                for (e = 0; e < 3; ++e) {
                    ssi_fig_curve_max(&c[e], SSI_Q_A3, &pk);
                    v[e] = pk.value;
                }
                if (!fd_strictly(v, 3, 1))
                    ok = 0;
                fd_addf(f, "Omega_theta=%g chi=%g: max A3 = %.3f, %.3f, %.3f "
                     "for ebar = 0.05, 0.2, 0.4", ot[t], chi[k], v[0], v[1],
                     v[2]);
            } else {
                /* at the resonance of the least eccentric structure (its
                 * A4 maximum, Omega_p) and at 2 Omega_p (capped at OMAX) */
                ssi_fig_peak pk;
                double wl, wh, l0, l1, h0, h1;
                ssi_fig_curve_max(&c[0], SSI_Q_A4, &pk);
                wl = pk.omega;
                wh = 2.0 * wl < OMAX ? 2.0 * wl : OMAX;
                if (fd_value_at(&c[0], SSI_Q_A4, wl, &l0) != 0 ||
                    fd_value_at(&c[2], SSI_Q_A4, wl, &l1) != 0 ||
                    fd_value_at(&c[0], SSI_Q_A4, wh, &h0) != 0 ||
                    fd_value_at(&c[2], SSI_Q_A4, wh, &h1) != 0) {
                    ok = 0;
                    fd_addf(f, "Omega_theta=%g chi=%g: spectra do not reach "
                         "Omega=%.3f/%.3f", ot[t], chi[k], wl, wh);
                } else {
                    if (!(l0 > l1 && h0 < h1))
                        ok = 0;
                    fd_addf(f, "Omega_theta=%g chi=%g: A4(ebar=0.05) vs "
                         "A4(ebar=0.4) = %.3f vs %.3f at Omega_p=%.3f, %.3f "
                         "vs %.3f at 2 Omega_p", ot[t], chi[k], l0, l1, wl,
                         h0, h1);
                }
            }
            fd_free_curves(c, 3);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

int chk_elem1_ebar(const ssi_model *m, const ssi_inputs *b,
                          ssi_finding *f)
{
    return ecc_spectra(m, b, f, 0);
}

int chk_elem2_reverse(const ssi_model *m, const ssi_inputs *b,
                             ssi_finding *f)
{
    return ecc_spectra(m, b, f, 1);
}

/* Conclusions on G_a: first peak of A1 and A2 of the base structure rises
 * and moves to lower Omega as G_a = 0.5, 1, 2, 4 grows. */
int chk_ga(const ssi_model *m, const ssi_inputs *base, ssi_finding *f)
{
    static const double ga[4] = {0.5, 1.0, 2.0, 4.0};
    ssi_inputs in[4];
    ssi_fig_curve c[4];
    int k, q, st, ok = 1;

    for (k = 0; k < 4; ++k) {
        in[k] = *base;
        in[k].ga = ga[k];
    }
    st = fd_spectra(m, in, 4, c);
    if (st != SSI_SUCCESS) {
        fd_free_curves(c, 4);
        return st;
    }
    for (q = 0; q < 2; ++q) {
        double w[4], v[4], vn[4];
        ssi_fig_peak pk;
        int good = 1;
        for (k = 0; k < 4; ++k) {
            if (fd_first_peak(&c[k], q, &pk) != 0) {
                good = 0;
                break;
            }
            w[k] = pk.omega;
            v[k] = pk.value;
            vn[k] = pk.value / ga[k];
        }
        if (!good) {
            ok = 0;
            fd_addf(f, "A%d: a spectrum without a peak", q + 1);
            continue;
        }
        if (!fd_strictly(v, 4, 1) || !fd_strictly(w, 4, 0))
            ok = 0;
        fd_addf(f, "A%d first peak at G_a = 0.5, 1, 2, 4: %.4g@%.4f, %.4g@%.4f, "
             "%.4g@%.4f, %.4g@%.4f (peak/G_a %.3f, %.3f, %.3f, %.3f)", q + 1,
             v[0], w[0], v[1], w[1], v[2], w[2], v[3], w[3], vn[0], vn[1],
             vn[2], vn[3]);
    }
    fd_free_curves(c, 4);
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

static const double alpha5[5] = {1.0, 0.5, 0.25, 0.1, 0.0};

/* Conclusions on alpha: as alpha = 1, 0.5, 0.25, 0.1, 0 falls, the first
 * peak of A1 and A2 moves to lower Omega and gets lower. */
int chk_alpha(const ssi_model *m, const ssi_inputs *base,
                     ssi_finding *f)
{
    ssi_inputs in[5];
    ssi_fig_curve c[5];
    int k, q, st, ok = 1;

    for (k = 0; k < 5; ++k) {
        in[k] = *base;
        in[k].alpha = alpha5[k];
    }
    st = fd_spectra(m, in, 5, c);
    if (st != SSI_SUCCESS) {
        fd_free_curves(c, 5);
        return st;
    }
    for (q = 0; q < 2; ++q) {
        double w[5], v[5];
        ssi_fig_peak pk;
        int good = 1;
        for (k = 0; k < 5; ++k) {
            if (fd_first_peak(&c[k], q, &pk) != 0) {
                good = 0;
                break;
            }
            w[k] = pk.omega;
            v[k] = pk.value;
        }
        if (!good) {
            ok = 0;
            fd_addf(f, "A%d: a spectrum without a peak", q + 1);
            continue;
        }
        if (!fd_strictly(v, 5, 0) || !fd_strictly(w, 5, 0))
            ok = 0;
        fd_addf(f, "A%d first peak at alpha = 1, 0.5, 0.25, 0.1, 0: %.4g@%.4f, "
             "%.4g@%.4f, %.4g@%.4f, %.4g@%.4f, %.4g@%.4f", q + 1, v[0], w[0],
             v[1], w[1], v[2], w[2], v[3], w[3], v[4], w[4]);
    }
    fd_free_curves(c, 5);
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Conclusions: at high Omega the non-linear systems behave elastically.
 * For each alpha < 1: Omega_e = the highest Omega at which an element
 * still yields (max(A3, A4) >= 1).  Holds when Omega_e < Omega_max for
 * every alpha and at Omega_max A1 equals the linear A1 to 1e-8 relative
 * (the corrector's tolerance: below yield the describing function is the
 * linear one, so the two solutions are the same point). */
int chk_elastic_high(const ssi_model *m, const ssi_inputs *base,
                            ssi_finding *f)
{
    ssi_inputs in[5];
    ssi_fig_curve c[5];
    int k, st, ok = 1;
    size_t i;

    for (k = 0; k < 5; ++k) {
        in[k] = *base;
        in[k].alpha = alpha5[k];
    }
    st = fd_spectra(m, in, 5, c);
    if (st != SSI_SUCCESS) {
        fd_free_curves(c, 5);
        return st;
    }
    for (k = 1; k < 5; ++k) {
        double we = -1.0, lin, non, rd;
        for (i = 0; i < c[k].n; ++i)
            if (c[k].a[SSI_Q_A3][i] >= 1.0 || c[k].a[SSI_Q_A4][i] >= 1.0)
                if (c[k].omega[i] > we)
                    we = c[k].omega[i];
        if (fd_value_at(&c[0], SSI_Q_A1, OMAX, &lin) != 0 ||
            fd_value_at(&c[k], SSI_Q_A1, OMAX, &non) != 0) {
            ok = 0;
            fd_addf(f, "alpha=%g: spectrum does not reach Omega=%g", alpha5[k],
                 OMAX);
            continue;
        }
        rd = fabs(non - lin) / lin;
        if (!(we < OMAX) || !(rd <= 1e-8))
            ok = 0;
        fd_addf(f, "alpha=%g: last yielding Omega %.4f, A1 at Omega=%g %.6g vs "
             "linear %.6g (rel. diff %.1e)", alpha5[k], we, OMAX, non, lin,
             rd);
    }
    fd_free_curves(c, 5);
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

