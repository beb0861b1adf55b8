/*
 * ssi host: response spectra of any ssi_model by pseudo-arclength
 * continuation (runtime/core/continuation.c), grid spectra with one row per
 * branch, peak ductility with refinement, the CSV row format, and the
 * parsers of `a:b:n` grids and `--vary NAME=a:b:n|v1,v2,...`.
 */
#ifndef SSI_SPECTRUM_H
#define SSI_SPECTRUM_H

#include <stdio.h>

#include "options.h"
#include "ssi_continuation.h"

/* Default frequency range of `ssi spectrum` and `ssi peak`. */
#define SSI_SPEC_OMEGA_MIN 0.05
#define SSI_SPEC_OMEGA_MAX 3.0
/* Largest n of an a:b:n grid, and of a --vary list. */
#define SSI_GRID_MAX_N 1000000L
#define SSI_VARY_LIST_MAX 256
/* Fold locations kept in a summary (more are counted, not stored). */
#define SSI_SPEC_MAX_FOLDS 16

/* Options of a spectrum computation. */
typedef struct ssi_spec_opts {
    double omega_min, omega_max;  /* range [a, b], 0 < a < b               */
    ssi_cont_opts cont;           /* continuation tuning (range ignored:
                                     omega_min/max above are used)          */
    double polish_ftol;           /* max|F| of grid points (default 1e-12) */
    int polish_max_iter;          /* Newton iterations for grid points     */
} ssi_spec_opts;

/* Defaults: [0.05, 3], ssi_cont_opts_default. */
void ssi_spec_opts_default(ssi_spec_opts *o);

/* One spectrum point (one CSV row). */
typedef struct ssi_spec_row {
    double omega;
    int nz;
    double z[SSI_NZ_MAX];
    int have_response;    /* nz == 4, ne == 2: resp is set (building)     */
    double resp[6];       /* A1, phi1, A2, phi2, A3, A4, eqs. (21)-(23)   */
    int have_sigma;       /* model has sigma (nsigma == 4)                */
    double sigma[4];      /* sigma1..4 at omega, eqs. (9)-(10), (19)-(20) */
    int stable;           /* 1 stable, 0 unstable, -1 undetermined        */
    int status;           /* SSI_SUCCESS, or why the point failed (then z,
                             resp are not a solution and are not printed) */
    int branch;           /* monotone piece of the curve: folds passed     */
    int kind;             /* enum ssi_cont_kind (grid rows: REGULAR)       */
    double s;             /* arclength along the continuation curve        */
} ssi_spec_row;

/* Per-row callback: return 0 to go on, nonzero to stop (the function then
 * returns SSI_CONTINUE). */
typedef int (*ssi_spec_callback)(const ssi_spec_row *row, void *user);

/* What a run did. */
typedef struct ssi_spec_summary {
    int points;           /* rows delivered                               */
    int failures;         /* rows with status != SSI_SUCCESS              */
    int folds;            /* folds located                                */
    double fold_omega[SSI_SPEC_MAX_FOLDS];
    int retries;          /* rejected continuation attempts               */
    int status;           /* SSI_SUCCESS, or the first failure            */
    double omega_reached; /* last omega solved (NAN if none)              */
} ssi_spec_summary;

/*
 * Spectrum over [o->omega_min, o->omega_max] by continuation upwards from
 * omega_min.  z0 (nz values) is the Newton start at omega_min; NULL uses
 * the linear guess (building models only).  Every continuation point
 * (start, steps, folds, end) goes to cb.  On a continuation failure one
 * last row with that status (at the omega where it stalled, z empty) is
 * delivered and the status returned.  sum nullable.
 * Returns SSI_SUCCESS, SSI_CONTINUE (cb stopped) or the failure.
 */
int ssi_spectrum_cont(const ssi_model *m, const ssi_real *p,
                      const ssi_spec_opts *o, const ssi_real *z0,
                      ssi_spec_callback cb, void *user,
                      ssi_spec_summary *sum);

/* The corrected start of a continuation at omega0: damped Newton on m's
 * KB equations from z0 or (z0 NULL) the linear or elastic guess, into
 * z[m->nz].  Returns an ssi_status. */
int ssi_spec_start(const ssi_model *m, const ssi_real *p, double omega0,
                   const ssi_real *z0, double ftol, ssi_real *z);

/* An evenly spaced grid a + k (b - a)/(n - 1), k = 0..n-1 (last = b). */
typedef struct ssi_grid {
    double a, b;
    long n;
} ssi_grid;

double ssi_grid_value(const ssi_grid *g, long k);

/*
 * Grid spectrum: continue over [g->a, g->b] (o's range is ignored), then at
 * every grid omega deliver one row per branch of the curve that crosses it
 * (interpolated from the curve, polished by Newton at that omega), in
 * branch order.  A grid omega the continuation did not reach gets one row
 * with the failure status.  Returns as ssi_spectrum_cont.
 */
int ssi_spectrum_grid(const ssi_model *m, const ssi_real *p,
                      const ssi_spec_opts *o, const ssi_real *z0,
                      const ssi_grid *g, ssi_spec_callback cb, void *user,
                      ssi_spec_summary *sum);

/* Peak ductility of both elements over [omega_min, omega_max]. */
/* Most elements ssi_peak_ductility reports. */
#define SSI_PEAK_NE_MAX 4

typedef struct ssi_peak {
    int ne;                        /* elements of the model (mu[0..ne-1])  */
    double mu[SSI_PEAK_NE_MAX];    /* max |delta_e|/delta_y per element:
                                      A3, A4 for the paper's building     */
    double omega[SSI_PEAK_NE_MAX]; /* Omega where each occurs              */
    int stable[SSI_PEAK_NE_MAX];   /* stability there                      */
    int at_end[SSI_PEAK_NE_MAX];   /* 1 if the maximum is at a range end
                                      (not a refined interior extremum)    */
    int points;           /* continuation points used                     */
    int folds;            /* folds on the curve                           */
    int status;           /* SSI_SUCCESS or the continuation failure      */
} ssi_peak;

/*
 * mu_k = max over the continuation curve (all branches) of A3 resp. A4.
 * The largest continuation point is refined by locating the zero of
 * d(A^2)/ds = grad(A^2) . t along the curve (bracketed Illinois iteration
 * on ssi_cont_point_at), so Omega and mu are exact to the corrector's
 * tolerance rather than the step.  Building models only (nz == 4).
 * Returns SSI_SUCCESS or the failure (out->status).
 */
int ssi_peak_ductility(const ssi_model *m, const ssi_real *p,
                       const ssi_spec_opts *o, ssi_peak *out);

/* ---- CSV ---------------------------------------------------------------- */
/* Optional trailing columns. */
enum { SSI_CSV_BRANCH = 1, SSI_CSV_KIND = 2 };
/* Header "omega,A1,phi1,A2,phi2,A3,A4,sigma1,sigma2,sigma3,sigma4,stable,
 * status[,branch][,kind]" (building; sigma columns empty if the model has
 * none), or "omega,z1..z<nz>,stable,status[,...]" when nz != 4.
 * stable is 1 or 0 (empty if undetermined); kind is start, point, fold
 * or end. */
void ssi_spec_write_header(FILE *fp, const ssi_model *m, int flags);
/* The kind column's word for enum ssi_cont_kind. */
const char *ssi_spec_kind_name(int kind);
/* One row; failed rows leave the number fields empty (never NaN). */
void ssi_spec_write_row(FILE *fp, const ssi_spec_row *r, int flags);

/* ---- argument parsers (one stderr line and -1 on error) ----------------- */
/* s[0..len) as digits only (no sign, no blanks) with value in [lo, hi];
 * 0, or -1 without a message. */
int ssi_parse_count(const char *s, size_t len, long lo, long hi, long *out);
/* The Omega-range rules shared by spectrum, peak and study: --grid excludes
 * --omega-min/--omega-max, and omega_max > omega_min.  SSI_EXIT_OK, or
 * SSI_EXIT_USAGE with one line on stderr. */
int ssi_spec_check_range(int have_grid, const char *grid_arg,
                         const char *omin_arg, const char *omax_arg,
                         double omega_min, double omega_max);
/* "a:b:n" with finite 0 < a < b and integer 2 <= n <= SSI_GRID_MAX_N.
 * opt is the option name without "--" (for the message). */
int ssi_parse_grid(const char *opt, const char *arg, ssi_grid *g);

/* A model input varied by `--vary NAME=a:b:n` or `--vary NAME=v1,v2,...`. */
typedef struct ssi_vary {
    int input;            /* enum ssi_input_id                            */
    char name[32];        /* the option name, e.g. "omega-theta"          */
    int is_list;
    ssi_grid grid;        /* when !is_list                                */
    int nlist;
    double list[SSI_VARY_LIST_MAX];
    char text[48];        /* value text of the last ssi_vary_apply        */
} ssi_vary;

/* Parse; NAME is any numeric model option (ssi_input_range names).  Values
 * are checked against the option's range ("--vary: invalid value ...").
 * For grids 0 < a < b is not required (a < b and both in range). */
int ssi_parse_vary(const char *opt, const char *arg, ssi_vary *v);
/* The values part val of arg ("a:b:n" or "v1,v2,..."; v->name set) into
 * v, without range checks; range is the text the message quotes.  0, or
 * -1 after one line. */
int ssi_parse_vary_values(const char *opt, const char *arg, const char *val,
                          const char *range, ssi_vary *v);
long ssi_vary_count(const ssi_vary *v);
double ssi_vary_value(const ssi_vary *v, long k);

/*
 * out = base with input v->input set to value k, then finished
 * (validated, constants computed).  base must not be finished yet or be
 * finished with the same args; out->arg[input] points into v->text, so use
 * out before the next apply.  Returns 0, or -1 after a one-line message
 * (e.g. ebar >= omega-theta for this value).
 */
int ssi_vary_apply(ssi_vary *v, long k, const ssi_cli_model *base,
                   ssi_cli_model *out);

#endif
