/*
 * ssi host: the figure and findings layer behind `ssi figures` and
 * `ssi findings`.  Exports response curves (continuation spectra collected
 * into arrays), peak detection on them, peak ductility, the figure writer
 * (figures.c) and the paper's findings as named checks (findings.c).
 */
#ifndef SSI_FINDINGS_H
#define SSI_FINDINGS_H

#include <stddef.h>
#include <stdio.h>

#include "spectrum.h"

/* Frequency band of every spectrum and every peak search (Figures 4-10):
 * it holds both coupled modes of all of Table 1's structures (the highest
 * linear resonance, Omega_theta = 1.5 with ebar = 0.4, lies near 1.9) and
 * reaches the elastic tail where A3, A4 < 1. */
#define SSI_FIG_OMEGA_MIN 0.05
#define SSI_FIG_OMEGA_MAX 3.0

/* Host-side status of the curve helpers: an allocation failed (outside
 * enum ssi_status, whose codes stop at SSI_ESTEP). */
#define SSI_FIG_ENOMEM 64

/* Which response amplitude of a curve point, eqs. (21)-(23). */
enum ssi_fig_q { SSI_Q_A1 = 0, SSI_Q_A2 = 1, SSI_Q_A3 = 2, SSI_Q_A4 = 3,
                   SSI_Q_COUNT = 4 };

/* One response spectrum: the continuation points in arclength order (so a
 * folded curve keeps its turning points), heap arrays owned by the curve. */
typedef struct ssi_fig_curve {
    size_t n, cap;
    double *omega;
    double *s;               /* arclength of each point (for refinement) */
    double *a[SSI_Q_COUNT];  /* A1, A2, A3, A4 at each point           */
    int *stable;             /* 1 stable, 0 unstable, -1 not known      */
    int failures;            /* points that did not converge (dropped)  */
    int status;              /* SSI_SUCCESS or the first error status   */
} ssi_fig_curve;

void ssi_fig_curve_init(ssi_fig_curve *c);
void ssi_fig_curve_free(ssi_fig_curve *c);
/* Grow every array of c to hold at least need points; 0 or -1. */
int ssi_fig_curve_reserve(ssi_fig_curve *c, size_t need);

/* Spectrum of model m at inputs in over [omega_min, omega_max] by the
 * continuation of runtime/host/spectrum.h.  Returns SSI_SUCCESS, or an
 * ssi_status when the inputs are invalid, memory ran out or the
 * continuation stopped before omega_max (the points reached are kept). */
int ssi_fig_curve_compute(const ssi_model *m, const ssi_inputs *in,
                      double omega_min, double omega_max, ssi_fig_curve *c);

/* A local maximum of one amplitude along a curve. */
typedef struct ssi_fig_peak {
    double omega;       /* where it occurs                                */
    double value;       /* the amplitude there                            */
    double prominence;  /* value minus the higher of the two valleys that
                           separate it from higher ground (or the ends)   */
} ssi_fig_peak;

/*
 * Local maxima of amplitude q along c whose prominence is at least
 * min_prom times the curve's global maximum, in increasing omega; the
 * value and omega of each are refined by a parabola through the point and
 * its two neighbours.  Returns how many were found (at most cap stored).
 */
int ssi_fig_curve_peaks(const ssi_fig_curve *c, int q, double min_prom,
                    ssi_fig_peak *out, int cap);

/* Global maximum of amplitude q along c (parabola-refined).  Returns 0, or
 * -1 when c has no points. */
int ssi_fig_curve_max(const ssi_fig_curve *c, int q, ssi_fig_peak *out);

/* Peak ductility of both elements (spectrum.h's ssi_peak_ductility, which
 * refines the extremum along the curve) at inputs in over [omega_min,
 * omega_max].  Returns SSI_SUCCESS or the failure status. */
int ssi_fig_ductility(const ssi_model *m, const ssi_inputs *in,
                      double omega_min, double omega_max, ssi_peak *out);

/* The largest truncation indicators of harmonic balance met by a
 * computation (docs/harmonic-balance.md, "Truncation indicators"):
 * top_harmonic over the structure DOFs, top_peak over the elements. */
typedef struct ssi_hb_tops {
    double harmonic, peak;
} ssi_hb_tops;
/* Raises each member of *to to the one of by where that is larger. */
void ssi_hb_tops_raise(ssi_hb_tops *to, ssi_hb_tops by);

/* The same two under harmonic balance with harmonics 0..H (findings_hb.c)
 * of the declared model behind m: the curve's A1, A2 are the first
 * harmonics of the HB orbit at every KB continuation point, its A3, A4 the
 * true element peaks max|delta_e|/delta_y (what the findings read as
 * ductility); stable is -1.  The ductility is hb_commands.h's
 * ssi_peak_hb_ductility.  *top's members are raised to the largest
 * truncation indicators met; *dropped counts the continuation points where the HB
 * solve failed, left out of the curve or the maximum (KB failures still
 * fail the computation). */
int ssi_fig_curve_compute_hb(const ssi_model *m, const ssi_inputs *in, double omega_min,
                             double omega_max, int H, ssi_fig_curve *c, ssi_hb_tops *top,
                             long *dropped);
int ssi_fig_ductility_hb(const ssi_model *m, const ssi_inputs *in, double omega_min,
                         double omega_max, int H, ssi_peak *out, ssi_hb_tops *top,
                         long *dropped);

/* Options of `ssi figures`. */
typedef struct ssi_figures_opts {
    const char *outdir;      /* existing, writable directory              */
    const char *gnuplot;     /* gnuplot program to run                    */
    double omega_min, omega_max;
    int ot_points;           /* Omega_theta grid points of Figs 5 and 8   */
    int quiet;               /* no progress lines on stderr               */
    int harmonics;           /* > 1: the KB/HB/time-history overlays of
                                fig_verify.h with this H                   */
    int verify_points;       /* their frequencies per case                */
} ssi_figures_opts;

/* Statistics of one `ssi figures` run, for its closing summary line. */
typedef struct ssi_figures_stats {
    int panels;              /* panels drawn (one PNG + one SVG each)     */
    long points;             /* continuation points over all spectra      */
    long failures;           /* points or peak searches that failed       */
    int spectra;             /* spectra computed                          */
    /* The same counts over the paper's own Figures 4-8 only. */
    long paper_points, paper_failures;
    int paper_spectra;
} ssi_figures_stats;

/*
 * Compute Figures 4-10, write DIR/<panel>.csv, .gp, .png, .svg and
 * DIR/index.html (every file through a temporary and a rename).  base
 * holds the model options; each figure overrides the parameters it
 * varies.  Returns an SSI_EXIT_* status with a one-line message printed
 * on failure.
 */
int ssi_figures_run(const ssi_model *m, const ssi_inputs *base,
                    const ssi_figures_opts *o, ssi_figures_stats *st);

/* Verdicts of the findings checks. */
enum ssi_verdict { SSI_HOLDS = 0, SSI_DOES_NOT_HOLD = 1, SSI_NOT_COMPUTED = 2 };

/* The text of a verdict: "holds", "does not hold", "not computed". */
const char *ssi_verdict_name(int v);

/* One finding: a stable name, the paper's statement, and the result. */
typedef struct ssi_finding {
    const char *name;        /* e.g. "soil_lowers_peak_frequency_tall"    */
    const char *claim;       /* the paper's words, with the section       */
    const char *criterion;   /* the quantitative test, thresholds stated  */
    int verdict;
    char numbers[2048];      /* the computed quantities, "k=v; k=v; ..."  */
} ssi_finding;

/* Evaluate the checks that follow under harmonic balance with harmonics
 * 0..H (H >= 2; 1 restores KB): every spectrum and peak ductility comes
 * from ssi_fig_curve_compute_hb / ssi_fig_ductility_hb.  The largest
 * truncation indicators met by the last check are ssi_findings_hb_top(),
 * the HB points it dropped ssi_findings_hb_dropped(). */
void ssi_findings_set_harmonics(int H);
ssi_hb_tops ssi_findings_hb_top(void);
long ssi_findings_hb_dropped(void);

/* Number of findings checks. */
int ssi_findings_count(void);

/* Run check i (0 <= i < ssi_findings_count()) for model m with base
 * inputs (the check overrides what it varies).  With m or base NULL only
 * name, claim and criterion are filled (verdict "not computed").  Returns SSI_SUCCESS or
 * the status of a failed computation (the verdict is then "not
 * computed"). */
int ssi_findings_check(int i, const ssi_model *m, const ssi_inputs *base,
                       ssi_finding *f);

#endif
