/*
 * ssi host: one harmonic-balance point of a declared model (issue 11): the
 * solve from the KB solution (with an order ladder when the direct solve
 * fails), what a user reads off it (first harmonics as KB reports them,
 * true element peaks and means, truncation, gauge) and its CSV columns.
 */
#ifndef SSI_HB_POINT_H
#define SSI_HB_POINT_H

#include <stdio.h>

#include "ssi_declared.h"
#include "hb_floquet.h"
#include "ssi_hb.h"

/* The top harmonic above this fraction of the first gets a warning. */
#define SSI_HB_TOP_WARN 1e-3
/* Which points take the slaved tail (ssi_hb_host.tail, ssi_hb_point.tail):
 * none; every one (--tail); or those whose order-H state is truncated,
 * ssi_hb_state_truncated (--auto-tail, docs/hb-tail.md, "Where truncated
 * only"). */
enum { SSI_HB_TAIL_NONE, SSI_HB_TAIL_ALL, SSI_HB_TAIL_AUTO };
/* SSI_HB_H_MAX as a string, for the help texts' ranges. */
#define SSI_HB_XSTR(x) #x
#define SSI_HB_STR(x) SSI_HB_XSTR(x)
#define SSI_HB_H_MAX_S SSI_HB_STR(SSI_HB_H_MAX)

typedef struct ssi_hb_point {
    const ssi_dmodel *m;
    int H, odd;
    int tail;                   /* the tail mode asked for (SSI_HB_TAIL_*)   */
    int tail_tried;             /* the tail was applied (all, or truncated)  */
    int K;                      /* the order of X's layout: H, or 2H + 1 where
                                   the tail was applied (ssi_hb_tail_solve)  */
    double omega;
    int status;                 /* ssi_status of the solve                  */
    int iters;                  /* Newton iterations at the final order     */
    ssi_real X[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];   /* full layout     */
    double out[SSI_DM_NOUT_MAX];/* named outputs from the first harmonics   */
    double mu[SSI_HB_NE_MAX];   /* true peak |delta_e|/yield_e              */
    double mean[SSI_HB_NE_MAX]; /* mean of delta_e/yield_e                  */
    int history[SSI_HB_NE_MAX]; /* 1: peak and mean not fixed by the steady
                                   state (elastic, or alpha = 0 yielding)   */
    double top;                 /* ssi_hb_top_harmonic                      */
    double top_el[SSI_HB_NE_MAX]; /* ssi_hb_element_top of each element     */
    double top_peak;            /* max of top_el: the elements' truncation,
                                   which top misses where a mode lies just
                                   above H Omega                            */
    double rnorm;               /* max |R| of the harmonic equations (of
                                   order K at a tailed state)               */
    int ngauge;                 /* neutral mean directions pinned           */
    int stable;                 /* Floquet verdict (hb_floquet.h): 1, 0, -1 */
    double rho;                 /* largest non-neutral |multiplier|         */
} ssi_hb_point;

/* Workspace for any compiled model at any order (host heap); one per
 * thread. */
struct ssi_dm_td;
typedef struct ssi_hb_host {
    ssi_hb s;
    ssi_real *buf;
    long len;
    struct ssi_dm_td *td;       /* the time-domain form, for Floquet        */
    int tail;                   /* which points take the slaved tail
                                   (SSI_HB_TAIL_*)                           */
    ssi_real *tbuf;             /* its order's workspace (len reals)         */
} ssi_hb_host;

int ssi_hb_host_alloc(ssi_hb_host *w);
void ssi_hb_host_free(ssi_hb_host *w);

/* r as a point of m at omega not (yet) solved: status, no outputs, no
 * verdict (stable -1, rho NAN).  The start of every HB row. */
void ssi_hb_point_start(ssi_hb_point *r, const ssi_dmodel *m, int H, int odd, double omega,
                        int status);

/* Solve at omega from the KB solution z_kb (ssi_solve_continuation) with H
 * harmonics (odd: odd ones only).  Where w->tail asks for it at this point
 * (ssi_hb_point_tail_if) the solution then takes its slaved tail to K =
 * SSI_HB_TAIL_K(H) (ssi_hb_tail_solve; docs/hb-tail.md): r->X has order
 * K, and w->s is bound to K for the outputs.  Where neither the tail's rounds nor the
 * order-K Newton solve after them settle, the order-H solution stands
 * (r->K = H) and the warning column says so.  Returns r->status. */
int ssi_hb_point_solve(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                       double omega, const ssi_real *z_kb, int H, int odd,
                       ssi_hb_point *r);

/* The slaved tail of r's order-H solution X, solved by w->s at r->omega
 * (constants p), into r->X at order K = SSI_HB_TAIL_K(r->H) with w->s
 * re-bound to K (r->K = K): ssi_hb_tail_solve, whose Newton solve where
 * the rounds do not settle gives r and w->s its gauge.  Where that fails
 * too, r and w->s's order stay as they were (r->K = H).
 * ssi_hb_point_finish then sets r->rnorm of a tailed state (r->K > r->H)
 * to max|R| of the order-K equations there. */
void ssi_hb_point_tail(ssi_hb_host *w, const ssi_real *p, ssi_hb_point *r);

/* ssi_hb_point_tail where w->tail asks for it at r (solved at order H by
 * w->s, whose last residual was at r->X, as ssi_hb_solve leaves it):
 * ssi_hb_tail_wanted.  Sets r->tail_tried where it calls it. */
void ssi_hb_point_tail_if(ssi_hb_host *w, const ssi_real *p, ssi_hb_point *r);

/* Whether the state X solved by s (its last residual at X) takes the
 * slaved tail under mode (SSI_HB_TAIL_*): with SSI_HB_TAIL_ALL at every
 * point, with SSI_HB_TAIL_AUTO where ssi_hb_state_truncated; never with
 * SSI_HB_TAIL_NONE, H = 1 or H = SSI_HB_H_MAX.  The rule of every command,
 * the bench and hb_error_table. */
int ssi_hb_tail_wanted(int mode, const ssi_hb *s, const ssi_real *X);

/* Whether the state X of s (s's last residual at X, which gives the
 * elements' ranges) is truncated: ssi_hb_truncated of its top_harmonic
 * (ssi_hb_top_harmonic) and of its elements' largest ssi_hb_element_top.
 * The test of SSI_HB_TAIL_AUTO, the same as the warning column's. */
int ssi_hb_state_truncated(const ssi_hb *s, const ssi_real *X);

/* The same without the Floquet verdict (stable = -1, rho = NAN): the
 * solution, outputs, peaks and truncation only, for the sweeps of
 * `ssi peak` and `ssi findings` that read peaks off many points. */
int ssi_hb_point_peaks(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                       double omega, const ssi_real *z_kb, int H, int odd,
                       ssi_hb_point *r);

/* What a user reads off r->X, solved at r->omega by w->s (bound to r's
 * model, order and constants p): the named outputs, true peaks, means,
 * truncation, and with floquet the verdict.  The solve's fields (status,
 * iters, rnorm, ngauge) are the caller's.  Returns r->status. */
int ssi_hb_point_finish(ssi_hb_host *w, const ssi_real *p, ssi_hb_point *r, int floquet);

/* The orbit X of s at omega as a time history reports it (ssi_th_result's
 * harmonics and peaks): q[2 (ns + ne)], the first harmonics (re, im) of
 * the structure DOFs in KB's unknowns (ssi_hb_first) and then of each
 * element's delta_e/yield_e, and pk[ne], each element's true peak
 * max |delta_e|/yield_e.  With hist[ne] (nullable) each element's
 * history-dependence (ssi_hb_history_dependent) is reported, and such an
 * element's pk is its half range (max - min)/2 instead, the part of its
 * peak the steady state determines (compare ssi_th_result's half).
 * Returns an ssi_status (of the residual that gives the element states). */
int ssi_hb_observe(ssi_hb *s, double omega, const ssi_real *X, double *q, double *pk,
                   int *hist);

/* Whether element e's peak and mean at s's last residual are fixed by the
 * steady state only up to its history: it stays elastic (any alpha < 1,
 * keeping whatever offset its history left) or alpha = 0 (the neutral mean,
 * docs/harmonic-balance.md, "Gauge and history-dependent peaks"). */
int ssi_hb_history_dependent(const ssi_hb *s, int e);

/* The check of --tail (mode SSI_HB_TAIL_ALL) or --auto-tail
 * (SSI_HB_TAIL_AUTO): 0 where H leaves the tail room (2 <= H <
 * SSI_HB_H_MAX), else -1 after one line naming the option and the valid
 * range.  With SSI_HB_TAIL_NONE, 0. */
int ssi_hb_opt_tail(long H, int mode);
/* The parsers' --tail and --auto-tail: *mode = want, or -1 after one line
 * where the other one was given already (they exclude each other). */
int ssi_hb_opt_tail_mode(int *mode, int want);

/* Whether truncation indicators call for a higher H: top_harmonic or
 * top_peak above SSI_HB_TOP_WARN; for r's own, ssi_hb_point_truncated. */
int ssi_hb_truncated(double top, double top_peak);
int ssi_hb_point_truncated(const ssi_hb_point *r);
/* Whether r took the slaved tail (r->tail_tried) and it did not settle
 * (r->K = H). */
int ssi_hb_point_unsettled(const ssi_hb_point *r);
/* The warning line of cmd where n of its `of` points did not settle their
 * tail. */
void ssi_hb_warn_unsettled(const char *cmd, long n, long of);
/* The warning line of cmd where n of its `of` points or rows (unit) are
 * ssi_hb_truncated. */
void ssi_hb_warn_truncation(const char *cmd, long n, long of, const char *unit);

/* CSV: "omega,<named outputs>,mu1..,mean1..,top_harmonic,status,stable,
 * floquet_rho,residual,neutral,history_dependent,top_peak,warning" and
 * with tail ",tail" (the order K of the slaved tail, or the row's H where
 * it did not settle) (a named output called like a peak column gets the
 * suffix _h1; warning "truncation" where ssi_hb_point_truncated,
 * "tail_unsettled" where the tail was asked and did not settle, both
 * joined by ';'). */
void ssi_hb_csv_header(FILE *fp, const ssi_dmodel *m, int tail);
void ssi_hb_csv_row(FILE *fp, const ssi_hb_point *r);

/* With the tail asked (r->tail): ",K", the order of r's state (2H + 1, or
 * H where the tail did not settle), "," where r is unsolved; else nothing.
 * The tail column of ssi_hb_csv_row and of `ssi verify`. */
void ssi_hb_csv_tail(FILE *fp, const ssi_hb_point *r);

/* The harmonic content: "dof,k,cos,sin,amplitude" per structure DOF and
 * active harmonic. */
void ssi_hb_csv_harmonics(FILE *fp, const ssi_hb_point *r);

#endif
