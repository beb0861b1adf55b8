/*
 * ssi-bench: the harmonic-balance contenders (issue 11).  ssi-hb-7,
 * ssi-hb-15 and ssi-hb-31 solve the declared model (the --model one, or
 * the one behind the benchmarked variant) with harmonics 0..H from the KB
 * solution at each point of a subsample of the sweep, ssi-hb-15-odd and
 * ssi-hb-31-odd with the odd ones only (the building's response is
 * half-wave symmetric), ssi-hb-47 at the order that meets issue 11's
 * 2e-4 in every documented case, ssi-hb-15-tail and ssi-hb-31-tail with
 * the slaved tail to order 2H + 1 (ssi_hb_tail_solve), ssi-hb-15-auto with
 * it only where the order-15 state is truncated (--auto-tail); time-history is
 * ssi's own integrator to steady state (ssi verify's per-point cost) on a
 * smaller subsample.  Also the analytic HB Jacobian against forward
 * differences of the same residual.
 */
#ifndef SSI_BENCH_HB_H
#define SSI_BENCH_HB_H

#include <stdio.h>

#include "ssi_declared.h"
#include "timehistory.h"

enum { BHB_HB7, BHB_HB15, BHB_HB31, BHB_HB15_ODD, BHB_HB31_ODD, BHB_HB47, BHB_HB15_TAIL,
       BHB_HB31_TAIL, BHB_HB15_AUTO, BHB_TH, BHB_COUNT };
#define BHB_NHB BHB_TH

typedef struct ssi_bench_hb_row {
    int available;        /* 0: not run (--only, or no declared model)    */
    long points, converged;
    double us_per_point, us_min, us_max;   /* median and spread           */
    double iters_per_point;
    double max_dev_th;    /* HB: max relative deviation from the time
                             history at the time-history points (first
                             harmonics and peaks); NAN where not measured */
    double th_ratio, th_ratio_min, th_ratio_max; /* HB: the time history's
                             time over this one's, median and spread over
                             the rounds that time both; NAN otherwise       */
} ssi_bench_hb_row;

typedef struct ssi_bench_hb {
    ssi_bench_hb_row row[BHB_COUNT];
    int jac_H;                         /* order of the Jacobian timing     */
    double jac_us_analytic, jac_us_fd; /* one R + J evaluation each        */
    const char *why;                   /* reason when nothing ran, or NULL */
} ssi_bench_hb;

extern const char *const ssi_bench_hb_names[BHB_COUNT];
extern const char *const ssi_bench_hb_help[BHB_COUNT];

/* What the contenders run on: harmonic balance on dm at dp, started from
 * the KB solutions of kb at kp (kb->nz = 2 dm->ns, the same unknowns); the
 * time history on th (started from the same KB solutions; NULL: not run). */
typedef struct ssi_bench_hb_model {
    const ssi_dmodel *dm;     /* NULL: nothing runs, why says why          */
    const ssi_real *dp;
    const ssi_model *kb;
    const ssi_real *kp;
    const ssi_th_sys *th;
    const char *why;
} ssi_bench_hb_model;

/* The contenders on the sweep omega[npts] with the KB solutions
 * kb[npts x nz] (kb_ok[i] set where converged): HB on hb_points of them,
 * the time history on th_points, each timed repeats times (the time
 * history at most 11) round-robin with clock() the benchmark's clock.  The accuracy
 * "vs TH" is over every structure DOF's and element's first harmonic and
 * every element's peak, or its half range where the peak is history-dependent
 * (ssi_hb_observe).  wanted[BHB_COUNT] selects. */
void ssi_bench_hb_run(const ssi_bench_hb_model *bm, const double *omega, const double *kb,
                      const unsigned char *kb_ok, long npts, long hb_points,
                      long th_points, int repeats, const int *wanted,
                      double (*clock)(void), ssi_bench_hb *out);

/* Table rows (same columns as the KB contenders where they apply) and the
 * ratios against the time history. */
void ssi_bench_hb_table(FILE *fp, const ssi_bench_hb *r);

/* JSON: ,"harmonic_balance": {...} (the leading comma included). */
void ssi_bench_hb_json(FILE *fp, const ssi_bench_hb *r);

#endif
