/*
 * ssi host: what findings.c shares with the checks of findings_checks.c:
 * the thresholds and grids of the checks, the measuring helpers and the
 * check functions the registry lists.  Not a public interface.
 */
#ifndef SSI_FINDINGS_INTERNAL_H
#define SSI_FINDINGS_INTERNAL_H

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

/* Grids of the ductility checks: soil (Fig. 5), eccentricity (Fig. 8). */
extern const double fd_soil_chi[3], fd_eb_chi[2], fd_eb_ebar[3], fd_heights[2];

typedef struct fd_duct_cache {
    int ready, status, H;
    ssi_hb_tops top;         /* largest truncation indicators (HB)      */
    long dropped;            /* HB points dropped                       */
    const ssi_model *m;
    ssi_inputs base;
    /* soil[h][chi][ot] (Fig. 5) and ecc[h][chi][ebar][ot] (Fig. 8) */
    ssi_peak soil[2][3][OT_N];
    ssi_peak ecc[2][2][3][OT_N];
} fd_duct_cache;

/* The grids of Figs 5 and 8 for base (each point's peak ductility by KB or
 * HB, as ssi_findings_set_harmonics says), computed once per run. */
fd_duct_cache *fd_cache_get(const ssi_model *m, const ssi_inputs *base);

/* Append to f->numbers ("; "-separated). */
void fd_addf(ssi_finding *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
/* (max - min)/max, max - min, min of v[n]; strictly: v strictly
 * increasing (increasing = 1) or decreasing (0). */
double fd_rel_spread(const double *v, int n);
double fd_abs_spread(const double *v, int n);
double fd_vmin(const double *v, int n);
int fd_strictly(const double *v, int n, int increasing);
/* The first resonant peak (prominence >= PROMINENCE) of amplitude q. */
int fd_first_peak(const ssi_fig_curve *c, int q, ssi_fig_peak *pk);
/* Amplitude q of a curve at omega (interpolated). */
int fd_value_at(const ssi_fig_curve *c, int q, double omega, double *v);
/* Spectra of n input sets over [OMIN, OMAX]; free_curves releases them. */
int fd_spectra(const ssi_model *m, const ssi_inputs *in, int n, ssi_fig_curve *c);
void fd_free_curves(ssi_fig_curve *c, int n);

typedef int (*check_fn)(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);

/* The checks of the registry (findings_checks.c). */
int chk_alpha(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_ebar_weak(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_elastic_high(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_elem1_ebar(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_elem2_reverse(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_far_ebar(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_far_ot(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_far_soil(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_far_yields(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_ga(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_near_ebar(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_near_ot(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_near_soil(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_second_peak(const ssi_model *m, const ssi_inputs *base, ssi_finding *f);
int chk_short_elastic(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_short_nonlinear(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_soil_amp_tall(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);
int chk_soil_freq_tall(const ssi_model *m, const ssi_inputs *b, ssi_finding *f);

#endif
