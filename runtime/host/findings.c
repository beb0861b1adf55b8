/*
 * ssi host: the paper's findings (Sections 5 and 6) as named, quantitative
 * checks for `ssi findings`.  Each check computes its quantities by
 * continuation spectra and refined peak ductility (findings.h) and reports
 * "holds" / "does not hold" with the numbers; docs/findings.md explains them.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "findings.h"

/*
 * Thresholds (docs/findings.md gives the reasoning):
 * PROMINENCE: a local maximum of a spectrum is a resonant peak when it
 *   stands at least 5% of the spectrum's maximum above the valleys on both
 *   sides; shallower bumps are not visible as peaks at the scale of the
 *   paper's plots.
 * MARGINAL: a peak ductility that varies by less than 10% (relative spread
 *   (max - min)/max) over a parameter is "insensitive" / "marginally
 *   affected"; 10% is the accuracy Iwan [11] gives for the equivalent
 *   linearisation the paper relies on (Section 3), so smaller differences
 *   are not resolved by the method.  A spread of at least 10% is an effect
 *   ("depends on", "profound", "significant").
 */
#define PROMINENCE 0.05
#define MARGINAL 0.10

#define OMIN SSI_FIG_OMEGA_MIN
#define OMAX SSI_FIG_OMEGA_MAX

/* Omega_theta grid of the ductility checks (Figs 5 and 8): 0.5 .. 2.0 in
 * steps of 0.1, so 0.5, 1.0 and 1.5 (Table 1) are grid points 0, 5, 10. */
#define OT_N 16
#define OT_LO 0.5
#define OT_HI 2.0
#define OT_AT(k) (OT_LO + (OT_HI - OT_LO) * (double)(k) / (OT_N - 1))
#define OT_K_05 0
#define OT_K_10 5
#define OT_K_15 10

/* Harmonic-balance order of the computations (1: KB) and the largest
 * top-harmonic indicator of the current check (ssi_findings_set_harmonics). */
static int fd_H = 1;
static double fd_top;
static long fd_dropped;

void ssi_findings_set_harmonics(int H)
{
    fd_H = H;
}

double ssi_findings_hb_top(void)
{
    return fd_top;
}

long ssi_findings_hb_dropped(void)
{
    return fd_dropped;
}

static int fd_curve(const ssi_model *m, const ssi_inputs *in, ssi_fig_curve *c)
{
    return fd_H > 1 ? ssi_fig_curve_compute_hb(m, in, OMIN, OMAX, fd_H, c, &fd_top, &fd_dropped)
                    : ssi_fig_curve_compute(m, in, OMIN, OMAX, c);
}

static int fd_ductility(const ssi_model *m, const ssi_inputs *in, ssi_peak *out, double *top,
                        long *dropped)
{
    return fd_H > 1 ? ssi_fig_ductility_hb(m, in, OMIN, OMAX, fd_H, out, top, dropped)
                    : ssi_fig_ductility(m, in, OMIN, OMAX, out);
}

const char *ssi_verdict_name(int v)
{
    switch (v) {
    case SSI_HOLDS:         return "holds";
    case SSI_DOES_NOT_HOLD: return "does not hold";
    default:                return "not computed";
    }
}

/* Append to f->numbers ("; "-separated). */
static void addf(ssi_finding *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void addf(ssi_finding *f, const char *fmt, ...)
{
    size_t n = strlen(f->numbers);
    va_list ap;

    if (n + 4 >= sizeof f->numbers)
        return;
    if (n > 0) {
        memcpy(f->numbers + n, "; ", 3);
        n += 2;
    }
    va_start(ap, fmt);
    vsnprintf(f->numbers + n, sizeof f->numbers - n, fmt, ap);
    va_end(ap);
}

static double rel_spread(const double *v, int n)
{
    double lo = v[0], hi = v[0];
    int i;

    for (i = 1; i < n; ++i) {
        if (v[i] < lo)
            lo = v[i];
        if (v[i] > hi)
            hi = v[i];
    }
    return hi > 0.0 ? (hi - lo) / hi : 0.0;
}

static double abs_spread(const double *v, int n)
{
    double lo = v[0], hi = v[0];
    int i;

    for (i = 1; i < n; ++i) {
        if (v[i] < lo)
            lo = v[i];
        if (v[i] > hi)
            hi = v[i];
    }
    return hi - lo;
}

static double vmin(const double *v, int n)
{
    double lo = v[0];
    int i;

    for (i = 1; i < n; ++i)
        if (v[i] < lo)
            lo = v[i];
    return lo;
}

static int strictly(const double *v, int n, int increasing)
{
    int i;

    for (i = 1; i < n; ++i)
        if (increasing ? !(v[i] > v[i - 1]) : !(v[i] < v[i - 1]))
            return 0;
    return 1;
}

/* ---- spectra ------------------------------------------------------------ */

/* The first resonant peak (lowest Omega with PROMINENCE) of amplitude q. */
static int first_peak(const ssi_fig_curve *c, int q, ssi_fig_peak *pk)
{
    ssi_fig_peak buf[8];
    int n = ssi_fig_curve_peaks(c, q, PROMINENCE, buf, 8);

    if (n <= 0)
        return -1;
    *pk = buf[0];
    return 0;
}

/* Amplitude q at omega on the first stretch of c that crosses omega
 * (linear interpolation between continuation points); -1 if none. */
static int value_at(const ssi_fig_curve *c, int q, double omega, double *v)
{
    size_t i;

    for (i = 0; i + 1 < c->n; ++i) {
        double w0 = c->omega[i], w1 = c->omega[i + 1];
        if ((w0 <= omega && omega <= w1) || (w1 <= omega && omega <= w0)) {
            double t = (w1 != w0) ? (omega - w0) / (w1 - w0) : 0.0;
            *v = c->a[q][i] + t * (c->a[q][i + 1] - c->a[q][i]);
            return 0;
        }
    }
    return -1;
}

/* Spectra of n input sets; returns SSI_SUCCESS or the first failure. */
static int spectra(const ssi_model *m, const ssi_inputs *in, int n,
                   ssi_fig_curve *c)
{
    int i, st = SSI_SUCCESS;

    for (i = 0; i < n; ++i)
        ssi_fig_curve_init(&c[i]);
    for (i = 0; i < n; ++i) {
        int s = fd_curve(m, &in[i], &c[i]);
        if (s != SSI_SUCCESS && st == SSI_SUCCESS)
            st = s;
    }
    return st;
}

static void free_curves(ssi_fig_curve *c, int n)
{
    int i;

    for (i = 0; i < n; ++i)
        ssi_fig_curve_free(&c[i]);
}

/* ---- the ductility grids behind Figs 5 and 8, computed once per run ---- */

static const double soil_chi[3] = {100.0, 5.0, 3.0};
static const double eb_chi[2] = {100.0, 5.0};
static const double eb_ebar[3] = {0.1, 0.2, 0.3};
static const double heights[2] = {4.0, 1.0};

typedef struct duct_cache {
    int ready, status, H;
    double top;              /* largest top-harmonic indicator (HB)     */
    long dropped;            /* HB points dropped                       */
    const ssi_model *m;
    ssi_inputs base;
    /* soil[h][chi][ot] (Fig. 5) and ecc[h][chi][ebar][ot] (Fig. 8) */
    ssi_peak soil[2][3][OT_N];
    ssi_peak ecc[2][2][3][OT_N];
} duct_cache;

static duct_cache *cache_get(const ssi_model *m, const ssi_inputs *base)
{
    static duct_cache *cache[2];   /* KB, harmonic balance */
    duct_cache *dc;
    int h, c, e, k, st;

    if (cache[fd_H > 1] == NULL) {
        cache[fd_H > 1] = calloc(1, sizeof *cache[0]);
        if (cache[fd_H > 1] == NULL)
            return NULL;
    }
    dc = cache[fd_H > 1];
    if (dc->ready && dc->m == m && dc->H == fd_H &&
        memcmp(&dc->base, base, sizeof *base) == 0) {
        fd_top = fmax(fd_top, dc->top);
        fd_dropped += dc->dropped;
        return dc;
    }
    dc->m = m;
    dc->H = fd_H;
    dc->top = 0.0;
    dc->dropped = 0;
    dc->base = *base;
    dc->status = SSI_SUCCESS;
    for (h = 0; h < 2; ++h)
        for (k = 0; k < OT_N; ++k) {
            for (c = 0; c < 3; ++c) {
                ssi_inputs in = *base;
                in.h_ratio = heights[h];
                in.chi = soil_chi[c];
                in.omega_theta = OT_AT(k);
                st = fd_ductility(m, &in, &dc->soil[h][c][k], &dc->top, &dc->dropped);
                if (st != SSI_SUCCESS && dc->status == SSI_SUCCESS)
                    dc->status = st;
            }
            for (c = 0; c < 2; ++c)
                for (e = 0; e < 3; ++e) {
                    ssi_inputs in = *base;
                    in.h_ratio = heights[h];
                    in.chi = eb_chi[c];
                    in.ebar = eb_ebar[e];
                    in.omega_theta = OT_AT(k);
                    st = fd_ductility(m, &in, &dc->ecc[h][c][e][k], &dc->top,
                                      &dc->dropped);
                    if (st != SSI_SUCCESS && dc->status == SSI_SUCCESS)
                        dc->status = st;
                }
        }
    dc->ready = 1;
    fd_top = fmax(fd_top, dc->top);
    fd_dropped += dc->dropped;
    return dc;
}

/* ---- the checks --------------------------------------------------------- */

typedef int (*check_fn)(const ssi_model *m, const ssi_inputs *base,
                        ssi_finding *f);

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
        st = spectra(m, in, 4, c);
        if (st != SSI_SUCCESS) {
            free_curves(c, 4);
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
                if (first_peak(&c[k], q, &pk) != 0) {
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
            if (!good || !strictly(v, 4, want))
                ok = 0;
            addf(f, "%s%s", buf, (good && strictly(v, 4, want)) ? "" :
                 " (not monotone)");
        }
        free_curves(c, 4);
    }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

static int chk_soil_freq_tall(const ssi_model *m, const ssi_inputs *b,
                              ssi_finding *f)
{
    return soil_tall(m, b, f, 0);
}

static int chk_soil_amp_tall(const ssi_model *m, const ssi_inputs *b,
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
        st = spectra(m, in, 4, c);
        if (st != SSI_SUCCESS) {
            free_curves(c, 4);
            return st;
        }
        for (q = 0; q < 2; ++q) {
            ssi_fig_peak pk[4];
            int good = 1;
            for (k = 0; k < 4; ++k)
                if (first_peak(&c[k], q, &pk[k]) != 0)
                    good = 0;
            if (!good) {
                ok = 0;
                addf(f, "alpha=%g A%d: a spectrum without a peak", alpha[a],
                     q + 1);
                continue;
            }
            if (more ? !(pk[3].value > pk[0].value)
                     : !(pk[3].value < pk[0].value))
                ok = 0;
            addf(f, "alpha=%g A%d: chi=100 %.4g, chi=10 %.4g, chi=5 %.4g, "
                 "chi=3 %.4g (chi=3/chi=100 = %.3f)", alpha[a], q + 1,
                 pk[0].value, pk[1].value, pk[2].value, pk[3].value,
                 pk[3].value / pk[0].value);
        }
        free_curves(c, 4);
    }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

static int chk_short_elastic(const ssi_model *m, const ssi_inputs *b,
                             ssi_finding *f)
{
    static const double alpha[1] = {1.0};
    return soil_short(m, b, f, alpha, 1, 0);
}

static int chk_short_nonlinear(const ssi_model *m, const ssi_inputs *b,
                               ssi_finding *f)
{
    static const double alpha[2] = {0.1, 0.0};
    return soil_short(m, b, f, alpha, 2, 1);
}

/* Second resonant peak of tall structures: prominence of the second peak
 * of A1 and A2 (0 when absent) for chi = 100, 10, 5, 3 and alpha = 1, 0.1,
 * 0.  Holds when, for every (alpha, A) with a second peak on chi = 100,
 * its prominence does not grow as chi falls and it is gone at chi = 3. */
static int chk_second_peak(const ssi_model *m, const ssi_inputs *base,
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
        st = spectra(m, in, 4, c);
        if (st != SSI_SUCCESS) {
            free_curves(c, 4);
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
                addf(f, "alpha=%g A%d: no second peak even on chi=100",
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
            addf(f, "alpha=%g A%d peaks/second-peak prominence (fraction of "
                 "max): chi=100 %d/%.3f, chi=10 %d/%.3f, chi=5 %d/%.3f, "
                 "chi=3 %d/%.3f", alpha[a], q + 1, npk[0], rel[0], npk[1],
                 rel[1], npk[2], rel[2], npk[3], rel[3]);
        }
        free_curves(c, 4);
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
    duct_cache *dc = cache_get(m, base);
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
            sp = rel_spread(v, OT_N);
            if (dependent ? !(sp >= MARGINAL) : !(sp < MARGINAL))
                ok = 0;
            addf(f, "h=%g chi=%g: mu%d %.3f..%.3f over Omega_theta "
                 "0.5..2 (spread %.1f%%)", heights[h], soil_chi[c], e + 1,
                 vmin(v, OT_N), vmin(v, OT_N) + abs_spread(v, OT_N),
                 100.0 * sp);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

static int chk_far_ot(const ssi_model *m, const ssi_inputs *b, ssi_finding *f)
{
    return chk_ot(m, b, f, 0, 1);
}

static int chk_near_ot(const ssi_model *m, const ssi_inputs *b,
                       ssi_finding *f)
{
    return chk_ot(m, b, f, 1, 0);
}

/* Soil effect on mu1 (far): increases as chi = 100 -> 5 -> 3 at every
 * Omega_theta, for tall and short; and larger for tall structures (mean
 * over Omega_theta of mu1(chi=3)/mu1(chi=100) - 1). */
static int chk_far_soil(const ssi_model *m, const ssi_inputs *base,
                        ssi_finding *f)
{
    duct_cache *dc = cache_get(m, base);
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
            if (!strictly(v, 3, 1))
                mono = 0;
            r = v[2] / v[0] - 1.0;
            sum += r;
            if (r < lo)
                lo = r;
            if (r > hi)
                hi = r;
            if (rel_spread(v, 3) > sp_max)
                sp_max = rel_spread(v, 3);
        }
        mean[h] = sum / OT_N;
        if (!mono || !(sp_max >= MARGINAL))
            ok = 0;
        addf(f, "h=%g: mu1 increases chi=100->5->3 at %s Omega_theta; "
             "mu1(chi=3)/mu1(chi=100)-1 from %+.1f%% to %+.1f%% (mean "
             "%+.1f%%), largest spread over chi %.1f%%", heights[h],
             mono ? "every" : "not every", 100.0 * lo, 100.0 * hi,
             100.0 * mean[h], 100.0 * sp_max);
    }
    if (!(mean[0] > mean[1]))
        ok = 0;
    addf(f, "tall effect %s short effect", mean[0] > mean[1] ? ">" : "<=");
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* mu2 (near) over chi = 100, 5, 3: spread < MARGINAL at every Omega_theta. */
static int chk_near_soil(const ssi_model *m, const ssi_inputs *base,
                         ssi_finding *f)
{
    duct_cache *dc = cache_get(m, base);
    int h, k, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h) {
        double worst = 0.0, wot = OT_LO, far = 0.0, aw = 0.0, af = 0.0;
        for (k = 0; k < OT_N; ++k) {
            double v[3], u[3];
            int c;
            for (c = 0; c < 3; ++c) {
                v[c] = dc->soil[h][c][k].mu[1];
                u[c] = dc->soil[h][c][k].mu[0];
            }
            if (rel_spread(v, 3) > worst) {
                worst = rel_spread(v, 3);
                wot = OT_AT(k);
            }
            if (rel_spread(u, 3) > far)
                far = rel_spread(u, 3);
            if (abs_spread(v, 3) > aw)
                aw = abs_spread(v, 3);
            if (abs_spread(u, 3) > af)
                af = abs_spread(u, 3);
        }
        if (!(worst < MARGINAL))
            ok = 0;
        addf(f, "h=%g: largest spread of mu2 over chi %.1f%% (at "
             "Omega_theta=%.1f), of mu1 %.1f%%; largest absolute spread "
             "mu2 %.3f, mu1 %.3f", heights[h], 100.0 * worst, wot,
             100.0 * far, aw, af);
    }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Fig. 8: mu1 strictly increasing in ebar = 0.1, 0.2, 0.3 at every
 * Omega_theta, for both heights and chi = 100, 5. */
static int chk_far_ebar(const ssi_model *m, const ssi_inputs *base,
                        ssi_finding *f)
{
    duct_cache *dc = cache_get(m, base);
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
                if (!strictly(v, 3, 1) && !bad++)
                    badot = OT_AT(k);
                if (rel_spread(v, 3) < sp_min)
                    sp_min = rel_spread(v, 3);
            }
            if (bad) {
                ok = 0;
                addf(f, "h=%g chi=%g: mu1 not increasing in ebar at %d of %d "
                     "Omega_theta (first %.1f); smallest spread %.1f%%",
                     heights[h], eb_chi[c], bad, OT_N, badot, 100.0 * sp_min);
            } else
                addf(f, "h=%g chi=%g: mu1 increasing in ebar at all %d "
                     "Omega_theta; smallest spread %.1f%%", heights[h],
                     eb_chi[c], OT_N, 100.0 * sp_min);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* mu2 over ebar = 0.1, 0.2, 0.3: spread < MARGINAL at every Omega_theta. */
static int chk_near_ebar(const ssi_model *m, const ssi_inputs *base,
                         ssi_finding *f)
{
    duct_cache *dc = cache_get(m, base);
    int h, c, k, e, ok = 1;

    if (dc == NULL)
        return SSI_FIG_ENOMEM;
    if (dc->status != SSI_SUCCESS)
        return dc->status;
    for (h = 0; h < 2; ++h)
        for (c = 0; c < 2; ++c) {
            double worst = 0.0, wot = OT_LO, far = 0.0, aw = 0.0, af = 0.0;
            for (k = 0; k < OT_N; ++k) {
                double v[3], u[3];
                for (e = 0; e < 3; ++e) {
                    v[e] = dc->ecc[h][c][e][k].mu[1];
                    u[e] = dc->ecc[h][c][e][k].mu[0];
                }
                if (rel_spread(v, 3) > worst) {
                    worst = rel_spread(v, 3);
                    wot = OT_AT(k);
                }
                if (rel_spread(u, 3) > far)
                    far = rel_spread(u, 3);
                if (abs_spread(v, 3) > aw)
                    aw = abs_spread(v, 3);
                if (abs_spread(u, 3) > af)
                    af = abs_spread(u, 3);
            }
            if (!(worst < MARGINAL))
                ok = 0;
            addf(f, "h=%g chi=%g: largest spread of mu2 over ebar %.1f%% (at "
                 "Omega_theta=%.1f), of mu1 %.1f%%; largest absolute spread "
                 "mu2 %.3f, mu1 %.3f", heights[h], eb_chi[c], 100.0 * worst,
                 wot, 100.0 * far, aw, af);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* The ebar effect on mu1, mu1(0.3)/mu1(0.1), grows as Omega_theta falls:
 * ratio at 0.5 > at 1.0 > at 1.5, for both heights and chi = 100, 5. */
static int chk_ebar_weak(const ssi_model *m, const ssi_inputs *base,
                         ssi_finding *f)
{
    static const int ks[3] = {OT_K_05, OT_K_10, OT_K_15};
    duct_cache *dc = cache_get(m, base);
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
            if (!strictly(r, 3, 0))
                ok = 0;
            addf(f, "h=%g chi=%g: mu1(ebar=0.3)/mu1(ebar=0.1) = %.3f, %.3f, "
                 "%.3f at Omega_theta = 0.5, 1, 1.5", heights[h], eb_chi[c],
                 r[0], r[1], r[2]);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Fig. 8: element 1 yields (mu1 > 1) at every Omega_theta and ebar. */
static int chk_far_yields(const ssi_model *m, const ssi_inputs *base,
                          ssi_finding *f)
{
    duct_cache *dc = cache_get(m, base);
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
                                 "Omega_theta=%.1f", heights[h], eb_chi[c],
                                 eb_ebar[e], OT_AT(k));
                    }
    addf(f, "smallest mu1 %.3f at %s", lo, where);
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
            st = spectra(m, in, 3, c);
            if (st != SSI_SUCCESS) {
                free_curves(c, 3);
                return st;
            }
            if (which == 0) {
                double v[3];
                ssi_fig_peak pk;
                for (e = 0; e < 3; ++e) {
                    ssi_fig_curve_max(&c[e], SSI_Q_A3, &pk);
                    v[e] = pk.value;
                }
                if (!strictly(v, 3, 1))
                    ok = 0;
                addf(f, "Omega_theta=%g chi=%g: max A3 = %.3f, %.3f, %.3f "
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
                if (value_at(&c[0], SSI_Q_A4, wl, &l0) != 0 ||
                    value_at(&c[2], SSI_Q_A4, wl, &l1) != 0 ||
                    value_at(&c[0], SSI_Q_A4, wh, &h0) != 0 ||
                    value_at(&c[2], SSI_Q_A4, wh, &h1) != 0) {
                    ok = 0;
                    addf(f, "Omega_theta=%g chi=%g: spectra do not reach "
                         "Omega=%.3f/%.3f", ot[t], chi[k], wl, wh);
                } else {
                    if (!(l0 > l1 && h0 < h1))
                        ok = 0;
                    addf(f, "Omega_theta=%g chi=%g: A4(ebar=0.05) vs "
                         "A4(ebar=0.4) = %.3f vs %.3f at Omega_p=%.3f, %.3f "
                         "vs %.3f at 2 Omega_p", ot[t], chi[k], l0, l1, wl,
                         h0, h1);
                }
            }
            free_curves(c, 3);
        }
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

static int chk_elem1_ebar(const ssi_model *m, const ssi_inputs *b,
                          ssi_finding *f)
{
    return ecc_spectra(m, b, f, 0);
}

static int chk_elem2_reverse(const ssi_model *m, const ssi_inputs *b,
                             ssi_finding *f)
{
    return ecc_spectra(m, b, f, 1);
}

/* Conclusions on G_a: first peak of A1 and A2 of the base structure rises
 * and moves to lower Omega as G_a = 0.5, 1, 2, 4 grows. */
static int chk_ga(const ssi_model *m, const ssi_inputs *base, ssi_finding *f)
{
    static const double ga[4] = {0.5, 1.0, 2.0, 4.0};
    ssi_inputs in[4];
    ssi_fig_curve c[4];
    int k, q, st, ok = 1;

    for (k = 0; k < 4; ++k) {
        in[k] = *base;
        in[k].ga = ga[k];
    }
    st = spectra(m, in, 4, c);
    if (st != SSI_SUCCESS) {
        free_curves(c, 4);
        return st;
    }
    for (q = 0; q < 2; ++q) {
        double w[4], v[4], vn[4];
        ssi_fig_peak pk;
        int good = 1;
        for (k = 0; k < 4; ++k) {
            if (first_peak(&c[k], q, &pk) != 0) {
                good = 0;
                break;
            }
            w[k] = pk.omega;
            v[k] = pk.value;
            vn[k] = pk.value / ga[k];
        }
        if (!good) {
            ok = 0;
            addf(f, "A%d: a spectrum without a peak", q + 1);
            continue;
        }
        if (!strictly(v, 4, 1) || !strictly(w, 4, 0))
            ok = 0;
        addf(f, "A%d first peak at G_a = 0.5, 1, 2, 4: %.4g@%.4f, %.4g@%.4f, "
             "%.4g@%.4f, %.4g@%.4f (peak/G_a %.3f, %.3f, %.3f, %.3f)", q + 1,
             v[0], w[0], v[1], w[1], v[2], w[2], v[3], w[3], vn[0], vn[1],
             vn[2], vn[3]);
    }
    free_curves(c, 4);
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

static const double alpha5[5] = {1.0, 0.5, 0.25, 0.1, 0.0};

/* Conclusions on alpha: as alpha = 1, 0.5, 0.25, 0.1, 0 falls, the first
 * peak of A1 and A2 moves to lower Omega and gets lower. */
static int chk_alpha(const ssi_model *m, const ssi_inputs *base,
                     ssi_finding *f)
{
    ssi_inputs in[5];
    ssi_fig_curve c[5];
    int k, q, st, ok = 1;

    for (k = 0; k < 5; ++k) {
        in[k] = *base;
        in[k].alpha = alpha5[k];
    }
    st = spectra(m, in, 5, c);
    if (st != SSI_SUCCESS) {
        free_curves(c, 5);
        return st;
    }
    for (q = 0; q < 2; ++q) {
        double w[5], v[5];
        ssi_fig_peak pk;
        int good = 1;
        for (k = 0; k < 5; ++k) {
            if (first_peak(&c[k], q, &pk) != 0) {
                good = 0;
                break;
            }
            w[k] = pk.omega;
            v[k] = pk.value;
        }
        if (!good) {
            ok = 0;
            addf(f, "A%d: a spectrum without a peak", q + 1);
            continue;
        }
        if (!strictly(v, 5, 0) || !strictly(w, 5, 0))
            ok = 0;
        addf(f, "A%d first peak at alpha = 1, 0.5, 0.25, 0.1, 0: %.4g@%.4f, "
             "%.4g@%.4f, %.4g@%.4f, %.4g@%.4f, %.4g@%.4f", q + 1, v[0], w[0],
             v[1], w[1], v[2], w[2], v[3], w[3], v[4], w[4]);
    }
    free_curves(c, 5);
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* Conclusions: at high Omega the non-linear systems behave elastically.
 * For each alpha < 1: Omega_e = the highest Omega at which an element
 * still yields (max(A3, A4) >= 1).  Holds when Omega_e < Omega_max for
 * every alpha and at Omega_max A1 equals the linear A1 to 1e-8 relative
 * (the corrector's tolerance: below yield the describing function is the
 * linear one, so the two solutions are the same point). */
static int chk_elastic_high(const ssi_model *m, const ssi_inputs *base,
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
    st = spectra(m, in, 5, c);
    if (st != SSI_SUCCESS) {
        free_curves(c, 5);
        return st;
    }
    for (k = 1; k < 5; ++k) {
        double we = -1.0, lin, non, rd;
        for (i = 0; i < c[k].n; ++i)
            if (c[k].a[SSI_Q_A3][i] >= 1.0 || c[k].a[SSI_Q_A4][i] >= 1.0)
                if (c[k].omega[i] > we)
                    we = c[k].omega[i];
        if (value_at(&c[0], SSI_Q_A1, OMAX, &lin) != 0 ||
            value_at(&c[k], SSI_Q_A1, OMAX, &non) != 0) {
            ok = 0;
            addf(f, "alpha=%g: spectrum does not reach Omega=%g", alpha5[k],
                 OMAX);
            continue;
        }
        rd = fabs(non - lin) / lin;
        if (!(we < OMAX) || !(rd <= 1e-8))
            ok = 0;
        addf(f, "alpha=%g: last yielding Omega %.4f, A1 at Omega=%g %.6g vs "
             "linear %.6g (rel. diff %.1e)", alpha5[k], we, OMAX, non, lin,
             rd);
    }
    free_curves(c, 5);
    f->verdict = ok ? SSI_HOLDS : SSI_DOES_NOT_HOLD;
    return SSI_SUCCESS;
}

/* ---- registry ----------------------------------------------------------- */

typedef struct check_def {
    const char *name, *claim, *criterion;
    check_fn fn;
} check_def;

static const check_def checks[] = {
    {"soil_lowers_peak_frequency_tall",
     "Sec. 5.1, Fig. 4: as the soil becomes more flexible the first resonant "
     "peak of tall structures shifts to lower Omega",
     "tall (h-ratio 4), alpha = 1, 0.1, 0: Omega of the first resonant peak "
     "(lowest-Omega local maximum with prominence >= 5% of the spectrum's "
     "maximum) of A1 and of A2 strictly decreases along chi = 100, 10, 5, 3",
     chk_soil_freq_tall},
    {"soil_raises_peak_tall",
     "Sec. 5.1, Fig. 4, Sec. 6: for tall linear and non-linear structures a "
     "softer soil increases the resonant amplitude (whipping dominates)",
     "tall, alpha = 1, 0.1, 0: amplitude of the first resonant peak of A1 "
     "and of A2 strictly increases along chi = 100, 10, 5, 3",
     chk_soil_amp_tall},
    {"short_elastic_less_on_soft_soil",
     "Sec. 5.1, Sec. 6: in short elastic structures a softer soil decreases "
     "the resonant amplitude (soil damping dominates)",
     "short (h-ratio 1), alpha = 1: first-peak amplitude of A1 and of A2 on "
     "the softest soil chi = 3 below that on rigid soil chi = 100",
     chk_short_elastic},
    {"short_nonlinear_more_on_soft_soil",
     "Sec. 5.1, Sec. 6: for short non-linear structures the resonant "
     "amplitude increases as the soil becomes softer",
     "short, alpha = 0.1 and 0: first-peak amplitude of A1 and of A2 on chi "
     "= 3 above that on chi = 100",
     chk_short_nonlinear},
    {"second_peak_disappears_soft_soil",
     "Sec. 5.1, Fig. 4: the second resonant amplitude gradually disappears "
     "as the soil becomes softer",
     "tall, alpha = 1, 0.1, 0, A1 and A2: wherever chi = 100 shows a second "
     "resonant peak (prominence >= 5% of the maximum), its prominence "
     "relative to the maximum does not increase along chi = 100, 10, 5, 3 "
     "and it is absent at chi = 3; fails if no case has a second peak",
     chk_second_peak},
    {"far_element_ductility_depends_on_omega_theta",
     "Sec. 5.2, Fig. 5, Sec. 6: the ductility of the far element (1) is "
     "highly dependent on Omega_theta for tall and short structures",
     "mu1 = max over Omega of A3 at Omega_theta = 0.5, 0.6, ..., 2.0: "
     "relative spread (max-min)/max >= 10% for tall and short, chi = 100, "
     "5, 3",
     chk_far_ot},
    {"near_element_insensitive_to_omega_theta",
     "Sec. 6: Omega_theta only marginally affects the peak ductility of the "
     "near element (2)",
     "mu2 = max A4 over the same Omega_theta grid: relative spread < 10% "
     "for tall and short, chi = 100, 5, 3",
     chk_near_ot},
    {"soil_raises_far_element_ductility",
     "Sec. 5.2, Fig. 5: the far element's ductility demand increases as the "
     "soil becomes more flexible, a profound effect, greater for tall "
     "structures",
     "at every Omega_theta of the grid mu1 strictly increases along chi = "
     "100, 5, 3, its largest spread over chi is >= 10%, for tall and short; "
     "and the mean over Omega_theta of mu1(chi=3)/mu1(chi=100)-1 is larger "
     "for tall than for short",
     chk_far_soil},
    {"near_element_insensitive_to_soil",
     "Sec. 5.2, Sec. 6: the stiffness of the soil marginally affects the "
     "ductility of the near element",
     "relative spread of mu2 over chi = 100, 5, 3 below 10% at every "
     "Omega_theta of the grid, tall and short",
     chk_near_soil},
    {"far_element_ductility_increases_with_ebar",
     "Sec. 5.2, Fig. 8, Sec. 6: the higher the eccentricity, the greater the "
     "peak ductility demand of the far element",
     "mu1 strictly increases along ebar = 0.1, 0.2, 0.3 at every Omega_theta "
     "of the grid, tall and short, chi = 100 and 5",
     chk_far_ebar},
    {"near_element_insensitive_to_ebar",
     "Sec. 5.2, Sec. 6: eccentricity has only a marginal effect on the peak "
     "ductility of the near element",
     "relative spread of mu2 over ebar = 0.1, 0.2, 0.3 below 10% at every "
     "Omega_theta of the grid, tall and short, chi = 100 and 5",
     chk_near_ebar},
    {"ebar_effect_grows_torsionally_weak",
     "Sec. 5.2, Fig. 8: as Omega_theta becomes smaller the far element's "
     "ductility demand of a more eccentric structure increases significantly",
     "mu1(ebar=0.3)/mu1(ebar=0.1) strictly larger at Omega_theta = 0.5 than "
     "at 1.0 and at 1.0 than at 1.5, tall and short, chi = 100 and 5",
     chk_ebar_weak},
    {"far_element_yields_everywhere",
     "Sec. 5.2, Fig. 8: at all Omega_theta element 1 has yielded (peak "
     "ductility above 1) regardless of the eccentricity",
     "mu1 > 1 at every Omega_theta of the grid, ebar = 0.1, 0.2, 0.3, tall "
     "and short, chi = 100 and 5",
     chk_far_yields},
    {"element1_response_increases_with_ebar",
     "Sec. 5.2, Fig. 6: as the eccentricity increases the response of "
     "element 1 increases for both soils, especially near resonance",
     "tall, Omega_theta = 0.5, 1, 1.5, chi = 5 and 100: max over Omega of A3 "
     "strictly increases along ebar = 0.05, 0.2, 0.4",
     chk_elem1_ebar},
    {"element2_eccentricity_trend_reverses",
     "Sec. 5.2, Fig. 7: for element 2 the less eccentric structure responds "
     "more at lower Omega, and the trend reverses at higher Omega",
     "tall, Omega_theta = 0.5, 1, 1.5, chi = 5 and 100: with Omega_p the "
     "frequency of the maximum of A4 for ebar = 0.05, A4(ebar=0.05) > "
     "A4(ebar=0.4) at Omega_p and A4(ebar=0.05) < A4(ebar=0.4) at 2 Omega_p "
     "(capped at Omega = 3)",
     chk_elem2_reverse},
    {"ga_raises_and_lowers_peak",
     "Sec. 6: the resonant amplitude increases as the ground acceleration "
     "G_a increases, and the peaks shift to lower Omega",
     "base structure, G_a = 0.5, 1, 2, 4: first-peak amplitude of A1 and of "
     "A2 strictly increases and its Omega strictly decreases",
     chk_ga},
    {"alpha_lowers_peak_frequency_and_amplitude",
     "Sec. 6: as the system becomes more inelastic the resonant peaks shift "
     "to lower Omega with a decrease in amplitude",
     "base structure, alpha = 1, 0.5, 0.25, 0.1, 0: first-peak Omega and "
     "amplitude of A1 and of A2 both strictly decrease",
     chk_alpha},
    {"nonlinear_elastic_at_high_frequency",
     "Sec. 6: at higher frequencies the non-linear systems behave "
     "elastically",
     "base structure, alpha = 0.5, 0.25, 0.1, 0: the highest Omega where an "
     "element yields (max(A3, A4) >= 1) lies below Omega = 3, and A1 at "
     "Omega = 3 equals the linear (alpha = 1) A1 to 1e-8 relative",
     chk_elastic_high},
};

int ssi_findings_count(void)
{
    return (int)(sizeof checks / sizeof checks[0]);
}

int ssi_findings_check(int i, const ssi_model *m, const ssi_inputs *base,
                       ssi_finding *f)
{
    int st;

    memset(f, 0, sizeof *f);
    f->verdict = SSI_NOT_COMPUTED;
    if (i < 0 || i >= ssi_findings_count())
        return SSI_EBADPARAM;
    f->name = checks[i].name;
    f->claim = checks[i].claim;
    f->criterion = checks[i].criterion;
    if (m == NULL || base == NULL)
        return SSI_SUCCESS;
    fd_top = 0.0;
    fd_dropped = 0;
    st = checks[i].fn(m, base, f);
    if (st != SSI_SUCCESS) {
        f->verdict = SSI_NOT_COMPUTED;
        addf(f, "computation failed: %s", st == SSI_FIG_ENOMEM
             ? "out of memory" : ssi_strerror(st));
    }
    return st;
}
