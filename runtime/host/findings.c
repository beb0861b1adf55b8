/*
 * ssi host: the paper's findings (Sections 5 and 6) as named, quantitative
 * checks for `ssi findings`: the registry, the measuring helpers the checks
 * share (spectra, peaks, spreads, the ductility grids of Figs 5 and 8) and
 * the harmonic-balance switch.  The checks themselves are in
 * findings_checks.c; docs/findings.md explains them.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "findings_internal.h"


/* Harmonic-balance order of the computations (1: KB) and the largest
 * truncation indicators of the current check (ssi_findings_set_harmonics). */
static int fd_H = 1;
static ssi_hb_tops fd_top;
static long fd_dropped;

void ssi_findings_set_harmonics(int H)
{
    fd_H = H;
}

ssi_hb_tops ssi_findings_hb_top(void)
{
    return fd_top;
}

void ssi_hb_tops_raise(ssi_hb_tops *to, ssi_hb_tops by)
{
    to->harmonic = fmax(to->harmonic, by.harmonic);
    to->peak = fmax(to->peak, by.peak);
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

static int fd_ductility(const ssi_model *m, const ssi_inputs *in, ssi_peak *out,
                        ssi_hb_tops *top, long *dropped)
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

void fd_addf(ssi_finding *f, const char *fmt, ...)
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

double fd_rel_spread(const double *v, int n)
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

double fd_abs_spread(const double *v, int n)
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

double fd_vmin(const double *v, int n)
{
    double lo = v[0];
    int i;

    for (i = 1; i < n; ++i)
        if (v[i] < lo)
            lo = v[i];
    return lo;
}

int fd_strictly(const double *v, int n, int increasing)
{
    int i;

    for (i = 1; i < n; ++i)
        if (increasing ? !(v[i] > v[i - 1]) : !(v[i] < v[i - 1]))
            return 0;
    return 1;
}

/* ---- spectra ------------------------------------------------------------ */

/* The first resonant peak (lowest Omega with PROMINENCE) of amplitude q. */
int fd_first_peak(const ssi_fig_curve *c, int q, ssi_fig_peak *pk)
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
int fd_value_at(const ssi_fig_curve *c, int q, double omega, double *v)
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
int fd_spectra(const ssi_model *m, const ssi_inputs *in, int n,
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

void fd_free_curves(ssi_fig_curve *c, int n)
{
    int i;

    for (i = 0; i < n; ++i)
        ssi_fig_curve_free(&c[i]);
}

/* ---- the ductility grids behind Figs 5 and 8, computed once per run ---- */

const double fd_soil_chi[3] = {100.0, 5.0, 3.0};
const double fd_eb_chi[2] = {100.0, 5.0};
const double fd_eb_ebar[3] = {0.1, 0.2, 0.3};
const double fd_heights[2] = {4.0, 1.0};


fd_duct_cache *fd_cache_get(const ssi_model *m, const ssi_inputs *base)
{
    static fd_duct_cache *cache[2];   /* KB, harmonic balance */
    fd_duct_cache *dc;
    int h, c, e, k, st;

    if (cache[fd_H > 1] == NULL) {
        cache[fd_H > 1] = calloc(1, sizeof *cache[0]);
        if (cache[fd_H > 1] == NULL)
            return NULL;
    }
    dc = cache[fd_H > 1];
    if (dc->ready && dc->m == m && dc->H == fd_H &&
        memcmp(&dc->base, base, sizeof *base) == 0) {
        ssi_hb_tops_raise(&fd_top, dc->top);
        fd_dropped += dc->dropped;
        return dc;
    }
    dc->m = m;
    dc->H = fd_H;
    dc->top.harmonic = dc->top.peak = 0.0;
    dc->dropped = 0;
    dc->base = *base;
    dc->status = SSI_SUCCESS;
    for (h = 0; h < 2; ++h)
        for (k = 0; k < OT_N; ++k) {
            for (c = 0; c < 3; ++c) {
                ssi_inputs in = *base;
                in.h_ratio = fd_heights[h];
                in.chi = fd_soil_chi[c];
                in.omega_theta = OT_AT(k);
                st = fd_ductility(m, &in, &dc->soil[h][c][k], &dc->top, &dc->dropped);
                if (st != SSI_SUCCESS && dc->status == SSI_SUCCESS)
                    dc->status = st;
            }
            for (c = 0; c < 2; ++c)
                for (e = 0; e < 3; ++e) {
                    ssi_inputs in = *base;
                    in.h_ratio = fd_heights[h];
                    in.chi = fd_eb_chi[c];
                    in.ebar = fd_eb_ebar[e];
                    in.omega_theta = OT_AT(k);
                    st = fd_ductility(m, &in, &dc->ecc[h][c][e][k], &dc->top,
                                      &dc->dropped);
                    if (st != SSI_SUCCESS && dc->status == SSI_SUCCESS)
                        dc->status = st;
                }
        }
    dc->ready = 1;
    ssi_hb_tops_raise(&fd_top, dc->top);
    fd_dropped += dc->dropped;
    return dc;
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
    fd_top.harmonic = fd_top.peak = 0.0;
    fd_dropped = 0;
    st = checks[i].fn(m, base, f);
    if (st != SSI_SUCCESS) {
        f->verdict = SSI_NOT_COMPUTED;
        fd_addf(f, "computation failed: %s", st == SSI_FIG_ENOMEM
             ? "out of memory" : ssi_strerror(st));
    }
    return st;
}
