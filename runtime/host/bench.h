/*
 * ssi-bench: what its parts share.  bench.c parses the command line (a
 * built-in variant, or any declared model with --model NAME) and runs the
 * benchmark; bench_sweep.c holds the KB contenders (ssi-newton,
 * ssi-continuation, GSL's multiroot solvers) on one Omega sweep;
 * bench_derive.c times ssi-derive and reads the operation counts;
 * bench_report.c writes the table, the JSON and the solutions CSV.
 */
#ifndef SSI_BENCH_H
#define SSI_BENCH_H

#include <limits.h>
#include <stdio.h>

#include "bench_hb.h"
#include "options.h"
#include "ssi_declared.h"

/* The common contract of every contender. */
#define BENCH_FTOL 1e-10
#define BENCH_MAX_ITER 50

enum {
    C_SSI_NEWTON, C_SSI_CONT, C_GSL_HYBRIDS, C_GSL_HYBRID, C_GSL_HYBRIDSJ,
    C_GSL_NEWTON, C_COUNT
};

extern const char *const bench_contender_names[C_COUNT];
extern const char *const bench_contender_help[C_COUNT];

/* --start, by extrapolation order through the reference's last points. */
#define BENCH_NSTART 5
extern const char *const bench_start_names[BENCH_NSTART];
extern const char *const bench_start_help[BENCH_NSTART];

/* The sweep shared by all contenders. */
typedef struct bench {
    const ssi_model *m;
    const ssi_real *p;
    int n;                 /* unknowns                                     */
    long npts;
    double *omega;         /* npts grid points                             */
    double *start;         /* npts*n starts, extrapolated from the reference */
    double *ref;           /* npts*n reference solution (ssi-newton)       */
    unsigned char *ref_ok; /* reference converged at i                     */
    long nfev, njev;       /* evaluation counters of the GSL wrappers      */
    double omega_cur;      /* frequency the GSL wrappers evaluate at       */
    int have_sg;           /* the model has sigma + residual_sg            */
    ssi_real sg[SSI_NSIGMA_MAX]; /* sigma(omega_cur), once per point       */
    int order;             /* starts: extrapolation order                  */
} bench;

/* One contender's sweep: totals over all points. */
typedef struct sweep_result {
    int available;
    long points;           /* points the contender solved (grid: npts)      */
    long converged, failures, iters;
    long nfev, njev;       /* evaluations (counted in a separate pass for ssi) */
    double seconds;
    double max_dev;        /* max |z - z_ref| over points both converged    */
    double worst_f;        /* max |F| re-evaluated at accepted solutions     */
} sweep_result;

typedef struct contender_stats {
    int available;
    int skipped;           /* left out by --only                            */
    double us_per_point;   /* median over repeats                           */
    double us_min, us_max; /* spread over the repeats                        */
    double iters_per_point;
    double fev_per_point, jev_per_point;
    long failures;
    double max_dev, worst_f;
    long points, converged;
} contender_stats;

/* ---- bench_sweep.c ------------------------------------------------------- */

/* The benchmark's clock: thread CPU time (default) or, with wall set,
 * elapsed time. */
void bench_use_wall_clock(int wall);
int bench_wall_clock(void);
double bench_now(void);

/* The reference path (ssi-newton swept up from the elastic solution at the
 * first point) and every contender's starts from it.  0, or -1 after a
 * message when the first point has no elastic solution. */
int bench_make_starts(bench *b);

/* One sweep of contender c into sol (npts*n), timed. */
void bench_run_sweep(bench *b, int c, double *sol, sweep_result *r);

/* Accuracy of a sweep's sol against the reference path. */
void bench_check_solutions(const bench *b, const double *sol, sweep_result *r);

/* The median of v[n] (sorts v). */
double bench_median(double *v, int n);

/* ---- bench_derive.c ------------------------------------------------------ */

typedef struct derive_info {
    int ran;               /* 1: timed, 0: skipped, -1: failed          */
    char why[PATH_MAX + 256]; /* when ran <= 0                          */
    double wall;           /* median wall time of the process, s        */
    double derivation, emission, audit; /* as ssi-derive prints them    */
    long ops_before, ops_after;         /* as ssi-derive prints them    */
    int model;             /* 1: a declared model's run (derivation = all) */
} derive_info;

typedef struct ops_info {
    int ok;
    long without_cse, with_cse;
    char path[PATH_MAX];
} ops_info;

/* Run `derive --out TMP --variants` (model NULL: the built-in variants)
 * or `derive --model model --out TMP` repeats times (<= 64). */
void bench_time_derive(const char *derive, const char *model,
                       int repeats, derive_info *di);

/* The operation counts of path: its banner's "total N -> M" line, or the
 * sum of its rows where there is none (a declared model's file). */
void bench_read_ops(const char *path, ops_info *oi);

/* ssi-derive next to this executable. */
void bench_default_derive_path(char *buf, size_t len);

/* ---- bench_report.c ------------------------------------------------------ */

/* The conditions of the run, for the JSON's "setup" and "machine". */
typedef struct run_info {
    char cpu[128];         /* "model name" of /proc/cpuinfo, or "unknown"  */
    long cores;            /* online processors                            */
    double load[3];        /* /proc/loadavg at start (NAN when unreadable) */
    int repeats;
    double omin, omax;
    const ssi_cli_model *mo;   /* the built-in variant, or NULL            */
    const ssi_dmodel *dm;      /* with --model: the declared model, else NULL */
    const double *din;         /* its inputs (dm->n_in)                    */
} run_info;

void bench_read_machine(run_info *ri);

void bench_print_json(const bench *b, const contender_stats *cs,
                      const derive_info *di, const ops_info *oi,
                      const run_info *ri, const ssi_bench_hb *hb);

void bench_print_table(const bench *b, const contender_stats *cs,
                       const derive_info *di, const ops_info *oi,
                       const run_info *ri);

/* sol[npts*n] (NAN first entry: not converged) as CSV with `ssi solve`'s
 * columns: omega, the named outputs of the declared model (ri->dm) or
 * A1,phi1,A2,phi2,A3,A4 of the variant, status.  0, or -1 after a message. */
int bench_write_solutions(const char *path, const bench *b, const run_info *ri,
                          const double *sol);

#endif
