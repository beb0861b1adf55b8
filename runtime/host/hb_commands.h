/*
 * ssi host: what `--harmonics H [--odd]` adds to spectrum, peak, verify and
 * findings (issue 11, "Interface"): the option values and their checks,
 * the declared model behind a variant for harmonic balance, the HB rows of
 * a spectrum (hb_point.h's columns plus the KB row's branch/kind) and the
 * HB peak ductility (the true peak maximised over Omega).
 */
#ifndef SSI_HB_COMMANDS_H
#define SSI_HB_COMMANDS_H

#include <stdio.h>

#include "hb_point.h"
#include "spectrum.h"

/* --harmonics H: an integer in [1, SSI_HB_H_MAX] (1 = KB).  0, or -1 after
 * one line naming the option, the value and the range. */
int ssi_hb_opt_harmonics(const char *arg, long *H);

/* After parsing: --odd needs --harmonics H with H >= 2.  0, or -1 after
 * one line. */
int ssi_hb_opt_check(const char *cmd, long H, int odd);

/* The declared model behind the built-in variant mo (variant_model.h) with
 * the same unknowns as mo->model, for HB from the variant's KB solution.
 * 0, or -1 after one line naming the variant. */
int ssi_hb_variant_model(const char *cmd, const ssi_cli_model *mo, const ssi_dmodel **dm,
                         ssi_real *p);

/* HB rows of a spectrum: each KB row r (ssi_spec_row) solved by HB(H) from
 * its z; columns ssi_hb_csv_header's, then the KB row's branch and kind
 * (flags as ssi_spec_write_header).  A row whose KB point failed keeps
 * that status. */
typedef struct ssi_hb_spec {
    FILE *fp;
    const ssi_dmodel *m;
    const ssi_real *p;
    int H, odd, flags;
    ssi_hb_host w;
    int failures;            /* rows whose HB solve failed (KB was ok)   */
    int first_status;        /* status of the first of them              */
    double omega_failed;     /* where                                    */
    int truncated;           /* rows where ssi_hb_point_truncated      */
    int unsettled;           /* rows whose slaved tail did not settle  */
} ssi_hb_spec;

int ssi_hb_spec_open(ssi_hb_spec *s, FILE *fp, const ssi_dmodel *m, const ssi_real *p, int H,
                     int odd, int flags);
void ssi_hb_spec_header(ssi_hb_spec *s);
/* Write one row; returns nonzero on an output error. */
int ssi_hb_spec_row(ssi_hb_spec *s, const ssi_spec_row *r);
void ssi_hb_spec_close(ssi_hb_spec *s);
/* Write the HB row h with the branch and kind columns of s->flags,
 * counting it as failed or truncated when its KB start was ok (kb_ok);
 * returns nonzero on an output error. */
int ssi_hb_spec_put(ssi_hb_spec *s, const ssi_hb_point *h, int kb_ok, int branch, int kind);

/* HB peak ductility (peak_hb.c). */
typedef struct ssi_peak_hb {
    int ne;
    double mu[SSI_PEAK_NE_MAX];     /* max over Omega of the true peak      */
    double omega[SSI_PEAK_NE_MAX];  /* where                                */
    double top[SSI_PEAK_NE_MAX];    /* top-harmonic indicator there         */
    double top_peak[SSI_PEAK_NE_MAX]; /* the element's own top_peak there   */
    int at_end[SSI_PEAK_NE_MAX];    /* maximum at a range end (unrefined)   */
    int points;                     /* continuation points solved by HB     */
    int hb_failures;                /* of them, HB solves that failed (left
                                       out of the maximum; the caller says
                                       so)                                 */
    int evals;                      /* HB solves of the refinement          */
    int tail_unsettled;             /* tail: continuation points whose slaved
                                       tail did not settle (order H stands) */
    int status;
} ssi_peak_hb;

/*
 * The KB continuation of km (constants kp) over [o->omega_min,
 * o->omega_max]; HB(H) of the declared model m (constants p, the same
 * unknowns) at every continuation point; for each element the point of
 * the largest true peak is refined by golden section in Omega between its
 * neighbours on the same branch (the KB start there polished at fixed
 * Omega from the neighbours' interpolation) to SSI_PEAK_HB_OMEGA_TOL.
 * With tail every HB solve takes the slaved tail (hb_point.h, w->tail).
 * Returns SSI_SUCCESS or the failure (out->status).
 */
#define SSI_PEAK_HB_OMEGA_TOL 1e-9
int ssi_peak_hb_ductility(const ssi_model *km, const ssi_real *kp, const ssi_dmodel *m,
                          const ssi_real *p, const ssi_spec_opts *o, int H, int odd, int tail,
                          ssi_peak_hb *out);

#endif
