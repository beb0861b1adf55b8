/*
 * ssi host: the rows of `ssi verify` on a built-in variant -- the KB steady
 * state continued up a frequency grid, at each point the steady-state time
 * history and, with H > 1, harmonic balance of the variant's declared
 * model -- for the command (cmd_verify.c) and the KB/HB/time-history
 * overlays of `ssi figures --harmonics H` (fig_verify.c); and the field
 * helpers the declared-model rows share.
 */
#ifndef SSI_VERIFY_SWEEP_H
#define SSI_VERIFY_SWEEP_H

#include <stdio.h>

#include "hb_point.h"
#include "timehistory.h"

/* KB continuation starts here (or at the first grid point if lower), where
 * the linear guess is close to the bilinear solution. */
#define SSI_VERIFY_OMEGA_START 0.05

/* n frequencies from a to b (n = 1: b); the weighted form gives 1.3 for
 * 0.2:2.4:23, not 1.2999999999999998. */
typedef struct ssi_vgrid {
    double a, b;
    long n;
} ssi_vgrid;
double ssi_vgrid_value(const ssi_vgrid *g, long k);

/* One case: the variant m with constants p, time-history options o and
 * start (enum ssi_th_start); H > 1 adds harmonic balance (odd: odd
 * harmonics only; tail: with the slaved tail, docs/hb-tail.md) of the
 * declared model dm (constants dp) behind m. */
typedef struct ssi_verify_case {
    const ssi_model *m;
    const ssi_real *p;
    const ssi_th_opts *o;
    int start;
    int H, odd;
    const ssi_dmodel *dm;
    const ssi_real *dp;
    int tail;
} ssi_verify_case;

/* The columns of the rows (H > 1: with the _hb columns; tail: and a last
 * column hb_tail, ssi_hb_csv_tail's). */
void ssi_verify_header(FILE *fp, int H, int tail);

/* The rows of v over grid g, each after the text key ("" for none).
 * Returns the points that failed (no KB solution, no steady state, or HB
 * failed where both others succeeded), or -1 after one line when dm does
 * not fit (H > 1: not the A1..A4 outputs of two elements) or memory ran
 * out. */
long ssi_verify_rows(FILE *fp, const char *key, const ssi_verify_case *v, const ssi_vgrid *g);

/* ",x", or "," when x is not finite. */
void ssi_verify_put(FILE *fp, double x);
/* (x - th)/th: inf or nan (an empty field) when th = 0. */
double ssi_verify_relerr(double x, double th);
/* The status column of a point without a KB solution. */
const char *ssi_verify_kb_status(int st);
/* HB(H) at omega from the KB solution z (status kb_st); r->status is the
 * KB status when there is no KB start. */
int ssi_verify_hb(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p, int H, int odd,
                  double omega, int kb_st, const ssi_real *z, ssi_hb_point *r);
/* ",top_harmonic,hb_stable,hb_status" of r. */
void ssi_verify_put_hb_tail(FILE *fp, const ssi_hb_point *r);

#endif
