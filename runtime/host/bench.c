/*
 * ssi-bench: the generated Newton solver against GSL's multiroot solvers on
 * one Omega sweep (same points, same starts, same sigma once per point, same
 * max|F| tolerance), plus the time of ssi-derive and the operation counts of
 * the generated code.
 */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <errno.h>
#include <getopt.h>
#include <limits.h>
#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

#include "bench_hb.h"
#include "options.h"
#include "output.h"
#include "sweep_predict.h"

#ifdef SSI_HAVE_CONTINUATION
#include "ssi_continuation.h"
#endif

#ifndef SSI_SOURCE_DIR
#define SSI_SOURCE_DIR "."
#endif

extern char **environ;

/* The common contract of every contender. */
#define BENCH_FTOL 1e-10
#define BENCH_MAX_ITER 50

enum {
    OPT_POINTS = SSI_OPT_USER, OPT_OMEGA_MIN, OPT_OMEGA_MAX, OPT_REPEATS,
    OPT_JSON, OPT_DERIVE, OPT_PREAMBLE, OPT_GEN_HEADER, OPT_NO_DERIVE,
    OPT_DERIVE_REPEATS, OPT_ONLY, OPT_CLOCK, OPT_START, OPT_HB_POINTS,
    OPT_TH_POINTS, OPT_HELP = 'h'
};

enum {
    C_SSI_NEWTON, C_SSI_CONT, C_GSL_HYBRIDS, C_GSL_HYBRID, C_GSL_HYBRIDSJ,
    C_GSL_NEWTON, C_COUNT
};

static const char *const contender_names[C_COUNT] = {
    "ssi-newton", "ssi-continuation", "gsl-hybrids", "gsl-hybrid",
    "gsl-hybridsj", "gsl-newton"
};

static const char *const contender_help[C_COUNT] = {
    "generated Newton (ssi_newton_resolve), given starts",
    "ssi pseudo-arclength continuation",
    "gsl fsolver hybrids, finite-difference J",
    "gsl fsolver hybrid (unscaled), fd J",
    "gsl fdfsolver hybridsj, generated J",
    "gsl fdfsolver newton, generated J"
};

/* --start, by extrapolation order through the reference's last points. */
#define BENCH_NSTART (SSI_PREDICT_ORDER + 1)
static const char *const start_names[BENCH_NSTART] = {
    "previous", "secant", "quadratic", "cubic", "quartic"
};
static const char *const start_help[BENCH_NSTART] = {
    "reference at i-1", "secant through the reference at i-2, i-1",
    "quadratic through the reference at i-3..i-1",
    "cubic through the reference at i-4..i-1",
    "quartic through the reference at i-5..i-1"
};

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
    int order;             /* starts: extrapolation order 0, 1, 2          */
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

/* CLOCK_THREAD_CPUTIME_ID by default: on a shared machine the time the
 * scheduler gives to other processes is not the solver's (--clock wall
 * measures elapsed time instead). */
static clockid_t bench_clock = CLOCK_THREAD_CPUTIME_ID;

static double now_seconds(void)
{
    struct timespec ts;

    clock_gettime(bench_clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double wall_seconds(void)
{
    struct timespec ts;

    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static double maxabs(int n, const double *v)
{
    double m = 0.0;
    int i;

    for (i = 0; i < n; ++i)
        if (!(fabs(v[i]) <= m))
            m = isnan(v[i]) ? INFINITY : fabs(v[i]);
    return m;
}

/* max|F| at z, evaluated independently of the solver that produced z. */
static double residual_norm(const bench *b, double omega, const double *z)
{
    ssi_real F[SSI_NZ_MAX], zz[SSI_NZ_MAX];
    double f[SSI_NZ_MAX];
    int i;

    for (i = 0; i < b->n; ++i)
        zz[i] = (ssi_real)z[i];
    b->m->residual((ssi_real)omega, zz, b->p, F, NULL, NULL);
    for (i = 0; i < b->n; ++i)
        f[i] = (double)F[i];
    return maxabs(b->n, f);
}

/* ---- (a) ssi-newton ------------------------------------------------------ */

/* Counting wrapper for the non-timed evaluation-count pass of ssi-newton. */
static const ssi_model *count_inner;
static long count_fev, count_jev;

static void counting_residual(ssi_real omega, const ssi_real *z,
                              const ssi_real *p, ssi_real *F, ssi_real *J,
                              ssi_real *dFdomega)
{
    ++count_fev;
    if (J != NULL)
        ++count_jev;
    count_inner->residual(omega, z, p, F, J, dFdomega);
}

/* The same for residual_sg, so the counted pass runs the timed code path. */
static void counting_residual_sg(ssi_real omega, const ssi_real *sg,
                                 const ssi_real *dsg, const ssi_real *z,
                                 const ssi_real *p, ssi_real *F, ssi_real *J,
                                 ssi_real *dFdomega)
{
    ++count_fev;
    if (J != NULL)
        ++count_jev;
    count_inner->residual_sg(omega, sg, dsg, z, p, F, J, dFdomega);
}

/* sigma(omega) into b->sg for the GSL wrappers: once per point, as
 * ssi_newton_init does for ssi-newton. */
static void bench_set_omega(bench *b, double omega)
{
    b->omega_cur = omega;
    if (b->have_sg)
        b->m->sigma((ssi_real)omega, b->p, b->sg, NULL);
}

/* F (and J) at z for the GSL wrappers, with the point's sigma. */
static void bench_eval(const bench *b, const ssi_real *z, ssi_real *F,
                       ssi_real *J)
{
    if (b->have_sg)
        b->m->residual_sg((ssi_real)b->omega_cur, b->sg, NULL, z, b->p, F, J,
                          NULL);
    else
        b->m->residual((ssi_real)b->omega_cur, z, b->p, F, J, NULL);
}

/* One solver state for the sweep: ssi_newton_resolve keeps the model and
 * the curvature estimate of its step test from point to point (the starts
 * are the given ones, as for every contender). */
static void sweep_ssi_newton(const bench *b, const ssi_model *m, double *sol,
                             sweep_result *r)
{
    ssi_real z[SSI_NZ_MAX];
    ssi_newton s;
    long i;
    int k, it, rc, have_s = 0;
    const int n = b->n;

    for (i = 0; i < b->npts; ++i) {
        for (k = 0; k < n; ++k)
            z[k] = (ssi_real)b->start[i * n + k];
        it = 0;
        if (!have_s) {
            rc = ssi_newton_init(&s, m, b->p, (ssi_real)b->omega[i], z);
            have_s = rc == SSI_SUCCESS;
            rc = have_s ? ssi_newton_resolve(&s, (ssi_real)b->omega[i], z,
                                             (ssi_real)BENCH_FTOL,
                                             BENCH_MAX_ITER, &it)
                        : rc;
        } else {
            rc = ssi_newton_resolve(&s, (ssi_real)b->omega[i], z,
                                    (ssi_real)BENCH_FTOL, BENCH_MAX_ITER, &it);
        }
        r->iters += it;
        if (rc == SSI_SUCCESS) {
            ++r->converged;
            for (k = 0; k < n; ++k)
                sol[i * n + k] = (double)z[k];
        } else {
            ++r->failures;
            sol[i * n] = NAN;
        }
    }
}

/* ---- ssi-continuation ------------------------------------------------------ */

#ifdef SSI_HAVE_CONTINUATION
struct cont_count {
    long points, iters;
};

static int cont_count_cb(const ssi_cont_point *pt, void *user)
{
    struct cont_count *cc = user;

    ++cc->points;
    cc->iters += pt->iters;
    return 0;
}

/*
 * Pseudo-arclength continuation chooses its own points, so it cannot be
 * handed the grid; it gets the same range, the same tolerance and the same
 * first start, and its Omega step is capped at the grid spacing so that it
 * emits at least as many points as the grid has.  Time is per emitted
 * point (each carries a tangent and a stability verdict as well); a run
 * that stops short of omega-max is one failure.  sol is not filled (the
 * points are not the grid's).
 */
static void sweep_ssi_continuation(const bench *b, sweep_result *r)
{
    ssi_cont c;
    ssi_cont_opts o;
    ssi_real z0[SSI_NZ_MAX];
    struct cont_count cc = {0, 0};
    int k, rc;

    ssi_cont_opts_default(&o);
    o.omega_min = (ssi_real)b->omega[0];
    o.omega_max = (ssi_real)b->omega[b->npts - 1];
    o.domega_max = (ssi_real)((b->omega[b->npts - 1] - b->omega[0]) /
                              (double)(b->npts - 1));
    o.ftol = (ssi_real)BENCH_FTOL;
    o.max_iter = BENCH_MAX_ITER;
    o.max_points = (int)(b->npts < 10000000L ? 4 * b->npts + 100 : 40000000L);
    for (k = 0; k < b->n; ++k)
        z0[k] = (ssi_real)b->start[k];
    rc = ssi_cont_init(&c, b->m, b->p, &o, o.omega_min, z0, +1, NULL);
    if (rc == SSI_SUCCESS)
        rc = ssi_cont_run(&c, NULL, 0, NULL, cont_count_cb, &cc);
    r->converged = cc.points;
    r->iters = cc.iters;
    r->failures = rc == SSI_SUCCESS ? 0 : 1;
    r->points = cc.points;
}
#endif

/* ---- (b)-(e) GSL ------------------------------------------------------------ */

static int gsl_f(const gsl_vector *x, void *params, gsl_vector *f)
{
    bench *b = params;
    ssi_real z[SSI_NZ_MAX] = {0}, F[SSI_NZ_MAX];
    int i;

    ++b->nfev;
    for (i = 0; i < b->n; ++i)
        z[i] = (ssi_real)gsl_vector_get(x, (size_t)i);
    bench_eval(b, z, F, NULL);
    for (i = 0; i < b->n; ++i)
        gsl_vector_set(f, (size_t)i, (double)F[i]);
    return GSL_SUCCESS;
}

/* F and the generated J in one call: the generated code shares their
 * subexpressions, so splitting them would only cost the GSL contenders. */
static int gsl_fdf(const gsl_vector *x, void *params, gsl_vector *f,
                   gsl_matrix *J)
{
    bench *b = params;
    ssi_real z[SSI_NZ_MAX] = {0}, F[SSI_NZ_MAX];
    ssi_real Jz[SSI_NZ_MAX * SSI_NZ_MAX];
    int i, j;
    const int n = b->n;

    ++b->nfev;
    ++b->njev;
    for (i = 0; i < n; ++i)
        z[i] = (ssi_real)gsl_vector_get(x, (size_t)i);
    bench_eval(b, z, F, Jz);
    for (i = 0; i < n; ++i) {
        gsl_vector_set(f, (size_t)i, (double)F[i]);
        for (j = 0; j < n; ++j)
            gsl_matrix_set(J, (size_t)i, (size_t)j, (double)Jz[i * n + j]);
    }
    return GSL_SUCCESS;
}

static int gsl_df(const gsl_vector *x, void *params, gsl_matrix *J)
{
    bench *b = params;
    gsl_vector *f = gsl_vector_alloc(x->size);
    int rc;

    if (f == NULL)
        return GSL_ENOMEM;
    --b->nfev; /* gsl_fdf counts an F evaluation that df does not want */
    rc = gsl_fdf(x, params, f, J);
    gsl_vector_free(f);
    return rc;
}

static int converged_vec(const gsl_vector *f)
{
    double m = 0.0, t;
    size_t i;

    for (i = 0; i < f->size; ++i) {
        t = fabs(gsl_vector_get(f, i));
        if (!(t <= m)) {
            if (isnan(t))
                return 0;
            m = t;
        }
    }
    return m <= BENCH_FTOL;
}

static void sweep_gsl_f(bench *b, const gsl_multiroot_fsolver_type *T,
                        double *sol, sweep_result *r)
{
    const size_t n = (size_t)b->n;
    gsl_multiroot_fsolver *s = gsl_multiroot_fsolver_alloc(T, n);
    gsl_vector *x = gsl_vector_alloc(n);
    gsl_multiroot_function fn;
    long i;
    size_t k;
    int it, ok, rc;

    if (s == NULL || x == NULL) {
        fprintf(stderr, "ssi-bench: out of memory\n");
        exit(1);
    }
    fn.f = gsl_f;
    fn.n = n;
    fn.params = b;
    for (i = 0; i < b->npts; ++i) {
        for (k = 0; k < n; ++k)
            gsl_vector_set(x, k, b->start[(size_t)i * n + k]);
        bench_set_omega(b, b->omega[i]);
        rc = gsl_multiroot_fsolver_set(s, &fn, x);
        ok = rc == GSL_SUCCESS && converged_vec(s->f);
        /* Test first, as ssi_newton_solve does: a converged start is free. */
        for (it = 0; rc == GSL_SUCCESS && !ok && it < BENCH_MAX_ITER;) {
            rc = gsl_multiroot_fsolver_iterate(s);
            ++it;
            if (rc != GSL_SUCCESS)
                break;
            ok = converged_vec(s->f);
        }
        r->iters += it;
        if (ok) {
            ++r->converged;
            for (k = 0; k < n; ++k)
                sol[(size_t)i * n + k] = gsl_vector_get(s->x, k);
        } else {
            ++r->failures;
            sol[(size_t)i * n] = NAN;
        }
    }
    gsl_vector_free(x);
    gsl_multiroot_fsolver_free(s);
}

static void sweep_gsl_fdf(bench *b, const gsl_multiroot_fdfsolver_type *T,
                          double *sol, sweep_result *r)
{
    const size_t n = (size_t)b->n;
    gsl_multiroot_fdfsolver *s = gsl_multiroot_fdfsolver_alloc(T, n);
    gsl_vector *x = gsl_vector_alloc(n);
    gsl_multiroot_function_fdf fn;
    long i;
    size_t k;
    int it, ok, rc;

    if (s == NULL || x == NULL) {
        fprintf(stderr, "ssi-bench: out of memory\n");
        exit(1);
    }
    fn.f = gsl_f;
    fn.df = gsl_df;
    fn.fdf = gsl_fdf;
    fn.n = n;
    fn.params = b;
    for (i = 0; i < b->npts; ++i) {
        for (k = 0; k < n; ++k)
            gsl_vector_set(x, k, b->start[(size_t)i * n + k]);
        bench_set_omega(b, b->omega[i]);
        rc = gsl_multiroot_fdfsolver_set(s, &fn, x);
        ok = rc == GSL_SUCCESS && converged_vec(s->f);
        for (it = 0; rc == GSL_SUCCESS && !ok && it < BENCH_MAX_ITER;) {
            rc = gsl_multiroot_fdfsolver_iterate(s);
            ++it;
            if (rc != GSL_SUCCESS)
                break;
            ok = converged_vec(s->f);
        }
        r->iters += it;
        if (ok) {
            ++r->converged;
            for (k = 0; k < n; ++k)
                sol[(size_t)i * n + k] = gsl_vector_get(s->x, k);
        } else {
            ++r->failures;
            sol[(size_t)i * n] = NAN;
        }
    }
    gsl_vector_free(x);
    gsl_multiroot_fdfsolver_free(s);
}

/* One sweep of contender c into sol (npts*n); timed when counting is 0. */
static void run_sweep(bench *b, int c, double *sol, sweep_result *r)
{
    double t0;
    ssi_model counted;

    memset(r, 0, sizeof *r);
    r->available = 1;
    b->nfev = b->njev = 0;
    t0 = now_seconds();
    switch (c) {
    case C_SSI_NEWTON:
        sweep_ssi_newton(b, b->m, sol, r);
        r->seconds = now_seconds() - t0;
        /* Evaluations come from a second, untimed pass through a counting
         * copy of the model, so the timed pass runs the real code path. */
        counted = *b->m;
        counted.residual = counting_residual;
        if (counted.residual_sg != NULL)
            counted.residual_sg = counting_residual_sg;
        count_inner = b->m;
        count_fev = count_jev = 0;
        {
            sweep_result tmp;
            double *scratch = malloc((size_t)b->npts * (size_t)b->n *
                                     sizeof *scratch);
            if (scratch == NULL) {
                fprintf(stderr, "ssi-bench: out of memory\n");
                exit(1);
            }
            memset(&tmp, 0, sizeof tmp);
            sweep_ssi_newton(b, &counted, scratch, &tmp);
            free(scratch);
        }
        r->nfev = count_fev;
        r->njev = count_jev;
        r->points = b->npts;
        return;
    case C_SSI_CONT:
#ifdef SSI_HAVE_CONTINUATION
        sweep_ssi_continuation(b, r);
        r->seconds = now_seconds() - t0;
        r->nfev = r->njev = -1; /* not counted: the core owns the calls */
        r->max_dev = NAN;
#else
        r->available = 0;
#endif
        return;
    case C_GSL_HYBRIDS:
        sweep_gsl_f(b, gsl_multiroot_fsolver_hybrids, sol, r);
        break;
    case C_GSL_HYBRID:
        sweep_gsl_f(b, gsl_multiroot_fsolver_hybrid, sol, r);
        break;
    case C_GSL_HYBRIDSJ:
        sweep_gsl_fdf(b, gsl_multiroot_fdfsolver_hybridsj, sol, r);
        break;
    case C_GSL_NEWTON:
        sweep_gsl_fdf(b, gsl_multiroot_fdfsolver_newton, sol, r);
        break;
    default:
        r->available = 0;
        return;
    }
    r->seconds = now_seconds() - t0;
    r->nfev = b->nfev;
    r->njev = b->njev;
    r->points = b->npts;
}

/* Accuracy of one contender's last sweep against the reference path. */
static void check_solutions(const bench *b, const double *sol, sweep_result *r)
{
    long i;
    int k;
    const int n = b->n;

    r->max_dev = 0.0;
    r->worst_f = 0.0;
    for (i = 0; i < b->npts; ++i) {
        double f;

        if (isnan(sol[i * n]))
            continue;
        f = residual_norm(b, b->omega[i], &sol[i * n]);
        if (!(f <= r->worst_f))
            r->worst_f = f;
        if (!b->ref_ok[i])
            continue;
        for (k = 0; k < n; ++k) {
            double d = fabs(sol[i * n + k] - b->ref[i * n + k]);
            if (!(d <= r->max_dev))
                r->max_dev = d;
        }
    }
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/*
 * The reference path and the starts: ssi-newton swept upwards from the
 * linear solution at the first point, each point started from the previous
 * converged one.  start[i] is what every contender is given at point i, so
 * the starts are identical for all of them (a contender's own previous
 * answer would differ from the reference by up to the tolerance).  By
 * default (--start quartic) start[i] extrapolates the reference through
 * points i-5..i-1 (sweep_predict.h), which is what a sweep that keeps its
 * last five Newton-corrected points would use; --start secant through
 * i-2, i-1, --start previous gives the reference at i-1.  Each reference
 * point ends on at least one Newton step, so it lies closer to the path
 * than ftol, as the corrected history of such a sweep does.
 */
static int make_starts(bench *b)
{
    ssi_real z[SSI_NZ_MAX], z0[SSI_NZ_MAX];
    long i;
    int k, rc, it;
    const int n = b->n;

    rc = ssi_linear_guess(b->m, b->p, (ssi_real)b->omega[0], z);
    if (rc != SSI_SUCCESS) {
        fprintf(stderr, "ssi-bench: linear guess at omega=%g failed: %s\n",
                b->omega[0], ssi_strerror(rc));
        return -1;
    }
    for (i = 0; i < b->npts; ++i) {
        for (k = 0; k < n; ++k) {
            b->start[i * n + k] = (double)z[k];
            z0[k] = z[k];
        }
        rc = ssi_newton_solve(b->m, b->p, (ssi_real)b->omega[i], z,
                              (ssi_real)BENCH_FTOL, BENCH_MAX_ITER, &it);
        b->ref_ok[i] = rc == SSI_SUCCESS;
        if (rc == SSI_SUCCESS) {
            for (k = 0; k < n; ++k)
                b->ref[i * n + k] = (double)z[k];
        } else {
            /* Continue from the last converged point. */
            for (k = 0; k < n; ++k) {
                z[k] = z0[k];
                b->ref[i * n + k] = NAN;
            }
        }
    }
    /* Extrapolation through the last b->order + 1 reference points
     * (order 0: the previous point, fewer near the first point), where
     * they all converged. */
    for (i = 1; i < b->npts; ++i) {
        int q, ord = b->order < i ? b->order : (int)i - 1;

        for (q = 0; q <= ord && b->ref_ok[i - 1 - q]; ++q)
            ;
        if (q > ord)
            ssi_predict(ord, &b->omega[i - 1 - ord],
                        &b->ref[(i - 1 - ord) * n], n, n, b->omega[i],
                        &b->start[i * n]);
    }
    return 0;
}

/* ---- ssi-derive and the op counts ----------------------------------------- */

typedef struct derive_info {
    int ran;               /* 1: timed, 0: skipped, -1: failed          */
    char why[PATH_MAX + 256]; /* when ran <= 0                          */
    double wall;           /* median wall time of the process, s        */
    double derivation, emission, audit; /* as ssi-derive prints them    */
    long ops_before, ops_after;         /* as ssi-derive prints them    */
} derive_info;

typedef struct ops_info {
    int ok;
    long without_cse, with_cse;
    char path[PATH_MAX];
} ops_info;

static void remove_tree_flat(const char *dir)
{
    DIR *d = opendir(dir);
    struct dirent *e;
    char path[PATH_MAX];

    if (d != NULL) {
        while ((e = readdir(d)) != NULL) {
            if (strcmp(e->d_name, ".") == 0 || strcmp(e->d_name, "..") == 0)
                continue;
            snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
            unlink(path);
        }
        closedir(d);
    }
    rmdir(dir);
}

/* Parse ssi-derive's stdout; returns 0 when the timing line was found. */
static int parse_derive_output(const char *text, derive_info *di)
{
    const char *line = strstr(text, "ssi-derive: derivation ");
    const char *a;

    if (line == NULL ||
        sscanf(line, "ssi-derive: derivation %lf s, CSE + emission %lf s; "
                     "operations %ld -> %ld", &di->derivation, &di->emission,
               &di->ops_before, &di->ops_after) != 4)
        return -1;
    a = strstr(text, "ssi-derive: audit ");
    di->audit = 0.0;
    if (a != NULL && sscanf(a, "ssi-derive: audit %lf", &di->audit) != 1)
        di->audit = 0.0;
    return 0;
}

/* Run `derive --out TMP --preamble preamble` once; stdout into buf. */
static int run_derive_once(const char *derive, const char *preamble,
                           char *buf, size_t cap, double *wall, char *why,
                           size_t whylen)
{
    char tmpl[] = "/tmp/ssi-bench-derive-XXXXXX";
    char *dir = mkdtemp(tmpl);
    char *argv[6];
    int pfd[2], status, rc = -1;
    pid_t pid;
    posix_spawn_file_actions_t fa;
    size_t len = 0;
    ssize_t got;
    double t0;

    if (dir == NULL) {
        snprintf(why, whylen, "mkdtemp: %s", strerror(errno));
        return -1;
    }
    if (pipe(pfd) != 0) {
        snprintf(why, whylen, "pipe: %s", strerror(errno));
        rmdir(dir);
        return -1;
    }
    argv[0] = strdup(derive);
    argv[1] = strdup("--out");
    argv[2] = strdup(dir);
    argv[3] = strdup("--preamble");
    argv[4] = strdup(preamble);
    argv[5] = NULL;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, pfd[1], STDOUT_FILENO);
    posix_spawn_file_actions_addclose(&fa, pfd[0]);
    posix_spawn_file_actions_addclose(&fa, pfd[1]);
    t0 = wall_seconds();
    if (posix_spawn(&pid, derive, &fa, NULL, argv, environ) != 0) {
        snprintf(why, whylen, "cannot run %s: %s", derive, strerror(errno));
        close(pfd[0]);
        close(pfd[1]);
        goto done;
    }
    close(pfd[1]);
    while ((got = read(pfd[0], buf + len, cap - 1 - len)) > 0 ||
           (got < 0 && errno == EINTR))
        if (got > 0)
            len += (size_t)got;
    buf[len] = '\0';
    close(pfd[0]);
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
        ;
    *wall = wall_seconds() - t0;
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        if (WIFSIGNALED(status))
            snprintf(why, whylen, "%s died of signal %d", derive,
                     WTERMSIG(status));
        else
            snprintf(why, whylen, "%s exited with status %d", derive,
                     WEXITSTATUS(status));
        goto done;
    }
    rc = 0;
done:
    posix_spawn_file_actions_destroy(&fa);
    for (status = 0; status < 5; ++status)
        free(argv[status]);
    remove_tree_flat(dir);
    return rc;
}

static void time_derive(const char *derive, const char *preamble, int repeats,
                        derive_info *di)
{
    char out[8192];
    double walls[64];
    int r;

    memset(di, 0, sizeof *di);
    if (access(derive, X_OK) != 0) {
        di->ran = -1;
        snprintf(di->why, sizeof di->why, "no executable ssi-derive at %s",
                 derive);
        return;
    }
    if (repeats > 64)
        repeats = 64;
    for (r = 0; r < repeats; ++r) {
        if (run_derive_once(derive, preamble, out, sizeof out, &walls[r],
                            di->why, sizeof di->why) != 0) {
            di->ran = -1;
            return;
        }
        if (parse_derive_output(out, di) != 0) {
            di->ran = -1;
            snprintf(di->why, sizeof di->why,
                     "unrecognised output of %s", derive);
            return;
        }
    }
    di->wall = median(walls, repeats);
    di->ran = 1;
}

/* "total  10917 ->   4133" in the banner of ssi_gen.h. */
static void read_ops(const char *path, ops_info *oi)
{
    FILE *fp = fopen(path, "r");
    char line[512];
    int in_banner = 0;

    memset(oi, 0, sizeof *oi);
    snprintf(oi->path, sizeof oi->path, "%s", path);
    if (fp == NULL)
        return;
    while (fgets(line, sizeof line, fp) != NULL) {
        if (strstr(line, "Operation counts") != NULL)
            in_banner = 1;
        if (in_banner) {
            const char *t = strstr(line, " total ");
            if (t != NULL && sscanf(t, " total %ld -> %ld", &oi->without_cse,
                                    &oi->with_cse) == 2) {
                oi->ok = 1;
                break;
            }
            if (strstr(line, "*/") != NULL)
                in_banner = 0;
        }
    }
    fclose(fp);
}

/* ssi-derive next to this executable (both are built into the build dir). */
static void default_derive_path(char *buf, size_t len)
{
    char self[PATH_MAX - 16];
    ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
    char *slash;

    if (n <= 0) {
        snprintf(buf, len, "ssi-derive");
        return;
    }
    self[n] = '\0';
    slash = strrchr(self, '/');
    if (slash != NULL)
        *slash = '\0';
    snprintf(buf, len, "%s/ssi-derive", self);
}

/* ---- output ------------------------------------------------------------------ */

static void json_number(FILE *fp, double x)
{
    char buf[40];

    if (!isfinite(x)) {
        fputs("null", fp);
        return;
    }
    ssi_opt_format_double(buf, sizeof buf, x);
    fputs(buf, fp);
}

/* The conditions of the run, for the JSON's "setup" and "machine". */
typedef struct run_info {
    char cpu[128];         /* "model name" of /proc/cpuinfo, or "unknown"  */
    long cores;            /* online processors                            */
    double load[3];        /* /proc/loadavg at start (NAN when unreadable) */
    int repeats;
    double omin, omax;
    const ssi_cli_model *mo;
} run_info;

static void read_machine(run_info *ri)
{
    FILE *fp = fopen("/proc/cpuinfo", "r");
    char line[512];

    snprintf(ri->cpu, sizeof ri->cpu, "unknown");
    while (fp != NULL && fgets(line, sizeof line, fp) != NULL) {
        char *colon = strchr(line, ':');
        if (strncmp(line, "model name", 10) == 0 && colon != NULL) {
            size_t len;
            colon += 1 + strspn(colon + 1, " \t");
            len = strcspn(colon, "\n");
            snprintf(ri->cpu, sizeof ri->cpu, "%.*s", (int)len, colon);
            break;
        }
    }
    if (fp != NULL)
        fclose(fp);
    ri->cores = sysconf(_SC_NPROCESSORS_ONLN);
    ri->load[0] = ri->load[1] = ri->load[2] = NAN;
    fp = fopen("/proc/loadavg", "r");
    if (fp != NULL) {
        if (fscanf(fp, "%lf %lf %lf", &ri->load[0], &ri->load[1],
                   &ri->load[2]) != 3)
            ri->load[0] = ri->load[1] = ri->load[2] = NAN;
        fclose(fp);
    }
}

/* A JSON string of plain text (the CPU name): quotes and controls dropped. */
static void json_text(FILE *fp, const char *t)
{
    fputc('"', fp);
    for (; *t != '\0'; ++t)
        if (*t != '"' && *t != '\\' && (unsigned char)*t >= 0x20)
            fputc(*t, fp);
    fputc('"', fp);
}

static void print_json(const bench *b, const contender_stats *cs,
                       const derive_info *di, const ops_info *oi,
                       const run_info *ri, const ssi_bench_hb *hb)
{
    int c;

    printf("{\"points\": %ld,\n \"setup\": {\"sigma_once_per_point\": %s, "
           "\"starts\": \"%s\", \"tolerance\": ", b->npts,
           b->have_sg ? "true" : "false", start_names[b->order]);
    json_number(stdout, BENCH_FTOL);
    printf(", \"max_iter\": %d, \"repeats\": %d, \"statistic\": \"median\", "
           "\"clock\": \"%s\", \"model\": \"%s\", \"omega_min\": ",
           BENCH_MAX_ITER, ri->repeats,
           bench_clock == CLOCK_MONOTONIC ? "wall" : "cpu", b->m->name);
    json_number(stdout, ri->omin);
    fputs(", \"omega_max\": ", stdout);
    json_number(stdout, ri->omax);
    fputs(", \"chi\": ", stdout);
    json_number(stdout, ri->mo->in.chi);
    fputs(", \"alpha\": ", stdout);
    json_number(stdout, ri->mo->in.alpha);
    fputs(", \"ga\": ", stdout);
    json_number(stdout, ri->mo->in.ga);
    fputs("},\n \"machine\": {\"cpu\": ", stdout);
    json_text(stdout, ri->cpu);
    printf(", \"cores\": %ld, \"load_average\": [", ri->cores);
    for (c = 0; c < 3; ++c) {
        if (c)
            fputs(", ", stdout);
        json_number(stdout, ri->load[c]);
    }
    fputs("]},\n \"contenders\": [", stdout);
    for (c = 0; c < C_COUNT; ++c) {
        printf("%s{\"name\": \"%s\", \"us_per_point\": ", c ? ",\n   " : "",
               contender_names[c]);
        if (cs[c].available) {
            json_number(stdout, cs[c].us_per_point);
            fputs(", \"us_per_point_min\": ", stdout);
            json_number(stdout, cs[c].us_min);
            fputs(", \"us_per_point_max\": ", stdout);
            json_number(stdout, cs[c].us_max);
            fputs(", \"iterations_per_point\": ", stdout);
            json_number(stdout, cs[c].iters_per_point);
            fputs(", \"evaluations_per_point\": ", stdout);
            json_number(stdout, cs[c].fev_per_point);
            printf(", \"failures\": %ld}", cs[c].failures);
        } else {
            /* Missing contender: nulls, never made-up numbers. */
            fputs("null, \"us_per_point_min\": null, \"us_per_point_max\": "
                  "null, \"iterations_per_point\": null, "
                  "\"evaluations_per_point\": null, \"failures\": null}",
                  stdout);
        }
    }
    fputs("],\n \"derive_seconds\": ", stdout);
    if (di->ran == 1)
        json_number(stdout, di->wall);
    else
        fputs("null", stdout);
    fputs(",\n \"ops\": {\"with_cse\": ", stdout);
    if (oi->ok)
        printf("%ld, \"without_cse\": %ld}", oi->with_cse, oi->without_cse);
    else
        fputs("null, \"without_cse\": null}", stdout);
    ssi_bench_hb_json(stdout, hb);
    fputs("}\n", stdout);
}

/* A table cell: the number, or "-" where it was not measured. */
static void cell(double x, int width, const char *fmt)
{
    if (isfinite(x))
        printf(fmt, width, x);
    else
        printf("%*s", width, "-");
}

static void print_table(const bench *b, const contender_stats *cs,
                        const derive_info *di, const ops_info *oi,
                        const run_info *ri)
{
    int c;
    const double base = cs[C_SSI_NEWTON].us_per_point;
    const int repeats = ri->repeats;
    const double omin = ri->omin, omax = ri->omax;

    printf("ssi-bench: model %s, %ld points, Omega in [%g, %g], tolerance "
           "max|F| <= %g, median of %d repeats, %s clock\n", b->m->name,
           b->npts, omin, omax, BENCH_FTOL, repeats,
           bench_clock == CLOCK_MONOTONIC ? "wall" : "thread CPU");
    printf("setup: sigma once per point for every contender: %s; starts: %s\n\n",
           b->have_sg ? "yes" : "no (model has no residual_sg)",
           start_help[b->order]);
    printf("machine: %s, %ld cores, load average at start %.2f %.2f %.2f\n\n",
           ri->cpu, ri->cores, ri->load[0], ri->load[1], ri->load[2]);
    printf("%-17s %8s %10s %8s %8s %7s %7s %8s %9s %17s  %s\n", "contender",
           "points", "us/point", "x(a)", "iter/pt", "F/pt", "J/pt",
           "failures", "max|dz|", "us/pt min..max", "solver");
    for (c = 0; c < C_COUNT; ++c) {
        if (!cs[c].available) {
            printf("%-17s %8s %10s %8s %8s %7s %7s %8s %9s %17s  %s (%s)\n",
                   contender_names[c], "-", "-", "-", "-", "-", "-", "-", "-",
                   "-",
                   contender_help[c], cs[c].skipped ? "not run: --only"
                   : "missing: runtime/core/ssi_continuation.h not built in");
            continue;
        }
        printf("%-17s %8ld", contender_names[c], cs[c].points);
        cell(cs[c].us_per_point, 11, "%*.4f");
        cell(cs[c].us_per_point / base, 9, "%*.2f");
        cell(cs[c].iters_per_point, 9, "%*.3f");
        cell(cs[c].fev_per_point, 8, "%*.3f");
        cell(cs[c].jev_per_point, 8, "%*.3f");
        printf(" %8ld", cs[c].failures);
        cell(cs[c].max_dev, 10, "%*.2e");
        printf(" %8.4f..%-7.4f  %s\n", cs[c].us_min, cs[c].us_max,
               contender_help[c]);
    }
    printf("\nx(a): time per converged point over ssi-newton's, same run; "
           "F/pt, J/pt: residual and Jacobian\nevaluations per point (GSL's "
           "finite differences count as F); max|dz|: largest deviation\n"
           "from the reference path; min..max: spread of us/point over the "
           "repeats.  ssi-continuation\nsolves its own points (Omega step <= "
           "grid spacing, tangent and stability at each), from\nthe same "
           "first start.\n\n");
    if (di->ran == 1)
        printf("ssi-derive: %.3f s wall (median of runs; derivation %.3f s, "
               "CSE + emission %.3f s, audit %.3f s)\n", di->wall,
               di->derivation, di->emission, di->audit);
    else if (di->ran == 0)
        printf("ssi-derive: not timed (%s)\n", di->why);
    else
        printf("ssi-derive: not timed: %s\n", di->why);
    if (oi->ok)
        printf("operations: %ld without CSE -> %ld with CSE (%.2fx fewer; "
               "banner of %s)\n", oi->without_cse, oi->with_cse,
               (double)oi->without_cse / (double)oi->with_cse, oi->path);
    else
        printf("operations: no count found in %s\n", oi->path);
}

static void usage(FILE *fp)
{
    fputs("Usage: ssi-bench [options] [model options]\n"
          "Times ssi's generated Newton against GSL's multiroot solvers on "
          "one Omega sweep.\n\nOptions:\n"
          "  --points N          sweep points, >= 2 (default 10000)\n"
          "  --omega-min W       first Omega, > 0 (default 0.05)\n"
          "  --omega-max W       last Omega, > omega-min (default 3)\n"
          "  --repeats R         timed sweeps per contender, 1..1000 "
          "(default 11)\n"
          "  --json              JSON on stdout instead of the table\n"
          "  --derive PATH       ssi-derive to time (default: next to "
          "ssi-bench)\n"
          "  --preamble PATH     its --preamble (default: the source "
          "tree's)\n"
          "  --derive-repeats R  runs of ssi-derive, 1..64 (default 3)\n"
          "  --no-derive         do not run ssi-derive\n"
          "  --gen-header PATH   ssi_gen.h whose banner gives the op counts\n"
          "  --only LIST         comma list of contenders (ssi-newton always "
          "runs)\n"
          "  --hb-points N       points of the harmonic-balance contenders, "
          "1..100000\n                      (default 100, spread over the "
          "sweep)\n"
          "  --th-points N       points of the time-history contender, "
          "1..10000 (default 8)\n"
          "  --clock cpu|wall    thread CPU time (default) or elapsed time\n"
          "  --start quartic|cubic|quadratic|secant|previous  every "
          "contender's\n                      start at point i: the reference "
          "extrapolated\n                      through its last 5 (default), "
          "4, 3, 2 points,\n                      or the reference at i-1\n"
          "  -h, --help          this help\n", fp);
    ssi_opt_model_usage(fp);
}

/* --only a,b: the contenders to run (ssi-newton always runs: it is the
 * baseline of the ratios). */
static int parse_only(const char *arg, int *wanted, int *wanted_hb)
{
    char buf[256], *tok, *save = NULL;
    int c, found;

    if (strlen(arg) >= sizeof buf) {
        ssi_opt_error("--only: invalid value '%.40s...': too long", arg);
        return -1;
    }
    snprintf(buf, sizeof buf, "%s", arg);
    for (c = 0; c < C_COUNT; ++c)
        wanted[c] = c == C_SSI_NEWTON;
    for (c = 0; c < BHB_COUNT; ++c)
        wanted_hb[c] = 0;
    for (tok = strtok_r(buf, ",", &save); tok != NULL;
         tok = strtok_r(NULL, ",", &save)) {
        for (found = 0, c = 0; c < C_COUNT; ++c)
            if (strcmp(tok, contender_names[c]) == 0)
                wanted[c] = found = 1;
        for (c = 0; c < BHB_COUNT; ++c)
            if (strcmp(tok, ssi_bench_hb_names[c]) == 0)
                wanted_hb[c] = found = 1;
        if (!found) {
            ssi_opt_error("--only: invalid value '%s': expected a comma list "
                          "of ssi-newton, ssi-continuation, gsl-hybrids, "
                          "gsl-hybrid, gsl-hybridsj, gsl-newton, ssi-hb-7, "
                          "ssi-hb-15, ssi-hb-31, ssi-hb-15-odd, ssi-hb-31-odd, "
                          "time-history", tok);
            return -1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    static const struct option extra[] = {
        {"points", required_argument, NULL, OPT_POINTS},
        {"omega-min", required_argument, NULL, OPT_OMEGA_MIN},
        {"omega-max", required_argument, NULL, OPT_OMEGA_MAX},
        {"repeats", required_argument, NULL, OPT_REPEATS},
        {"json", no_argument, NULL, OPT_JSON},
        {"derive", required_argument, NULL, OPT_DERIVE},
        {"preamble", required_argument, NULL, OPT_PREAMBLE},
        {"derive-repeats", required_argument, NULL, OPT_DERIVE_REPEATS},
        {"no-derive", no_argument, NULL, OPT_NO_DERIVE},
        {"gen-header", required_argument, NULL, OPT_GEN_HEADER},
        {"only", required_argument, NULL, OPT_ONLY},
        {"clock", required_argument, NULL, OPT_CLOCK},
        {"start", required_argument, NULL, OPT_START},
        {"hb-points", required_argument, NULL, OPT_HB_POINTS},
        {"th-points", required_argument, NULL, OPT_TH_POINTS},
        {"help", no_argument, NULL, OPT_HELP},
        {NULL, 0, NULL, 0}
    };
    struct option longopts[SSI_OPT_MODEL_COUNT + 17];
    int wanted[C_COUNT], wanted_hb[BHB_COUNT];
    long hb_points = 100, th_points = 8;
    ssi_bench_hb hb;
    ssi_cli_model mo;
    bench b;
    long npts = 10000, repeats = 11, drep = 3, i;
    double omin = 0.05, omax = 3.0;
    const char *omax_arg = NULL;
    int json = 0, no_derive = 0, c, opt, r;
    char derive_path[PATH_MAX], preamble[PATH_MAX], header[PATH_MAX];
    contender_stats cs[C_COUNT];
    derive_info di;
    ops_info oi;
    double *sol, *times;
    int sweeps[C_COUNT];
    int order = SSI_PREDICT_ORDER;
    sweep_result res;
    run_info ri;

    memset(&ri, 0, sizeof ri);
    read_machine(&ri);
    for (c = 0; c < C_COUNT; ++c)
        wanted[c] = 1;
    for (c = 0; c < BHB_COUNT; ++c)
        wanted_hb[c] = 1;
    default_derive_path(derive_path, sizeof derive_path);
    snprintf(preamble, sizeof preamble, "%s/derive/preamble.h", SSI_SOURCE_DIR);
    snprintf(header, sizeof header, "%s/generated/ssi_gen.h", SSI_SOURCE_DIR);
    if (ssi_opt_longopts(longopts, sizeof longopts / sizeof longopts[0],
                         extra) < 0) {
        fprintf(stderr, "ssi-bench: internal error: option table too small\n");
        return 1;
    }
    ssi_opt_model_init(&mo);
    opterr = 0;
    while ((opt = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
        switch (opt) {
        case OPT_HELP:
            usage(stdout);
            return ssi_stdout_finish("ssi-bench", 0);
        case OPT_POINTS:
            if (ssi_opt_integer("points", optarg, 2, 100000000L, &npts) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_OMEGA_MIN:
            if (ssi_opt_number("omega-min", optarg, 0.0, 0, INFINITY, 0,
                               &omin) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_OMEGA_MAX:
            if (ssi_opt_number("omega-max", optarg, 0.0, 0, INFINITY, 0,
                               &omax) != 0)
                return SSI_EXIT_USAGE;
            omax_arg = optarg;
            break;
        case OPT_REPEATS:
            if (ssi_opt_integer("repeats", optarg, 1, 1000, &repeats) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_DERIVE_REPEATS:
            if (ssi_opt_integer("derive-repeats", optarg, 1, 64, &drep) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_JSON:
            json = 1;
            break;
        case OPT_NO_DERIVE:
            no_derive = 1;
            break;
        case OPT_DERIVE:
            snprintf(derive_path, sizeof derive_path, "%s", optarg);
            break;
        case OPT_PREAMBLE:
            snprintf(preamble, sizeof preamble, "%s", optarg);
            break;
        case OPT_GEN_HEADER:
            snprintf(header, sizeof header, "%s", optarg);
            break;
        case OPT_ONLY:
            if (parse_only(optarg, wanted, wanted_hb) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_HB_POINTS:
            if (ssi_opt_integer("hb-points", optarg, 1, 100000L, &hb_points) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_TH_POINTS:
            if (ssi_opt_integer("th-points", optarg, 1, 10000L, &th_points) != 0)
                return SSI_EXIT_USAGE;
            break;
        case OPT_START:
            for (order = 0; order < BENCH_NSTART; ++order)
                if (strcmp(optarg, start_names[order]) == 0)
                    break;
            if (order == BENCH_NSTART) {
                ssi_opt_error("--start: invalid value '%s': expected "
                              "quartic, cubic, quadratic, secant or previous",
                              optarg);
                return SSI_EXIT_USAGE;
            }
            break;
        case OPT_CLOCK:
            if (strcmp(optarg, "cpu") == 0) {
                bench_clock = CLOCK_THREAD_CPUTIME_ID;
            } else if (strcmp(optarg, "wall") == 0) {
                bench_clock = CLOCK_MONOTONIC;
            } else {
                ssi_opt_error("--clock: invalid value '%s': expected cpu or "
                              "wall", optarg);
                return SSI_EXIT_USAGE;
            }
            break;
        case '?':
        case ':':
            return ssi_opt_bad_getopt("bench", opt, argv, longopts);
        default:
            switch (ssi_opt_model(opt, optarg, &mo)) {
            case 1:
                break;
            case 0:
                fprintf(stderr, "ssi-bench: internal error: option %d\n", opt);
                return 1;
            default:
                return SSI_EXIT_USAGE;
            }
        }
    }
    if (optind < argc) {
        ssi_opt_error("bench: unexpected argument '%s'", argv[optind]);
        return SSI_EXIT_USAGE;
    }
    if (!(omax > omin)) {
        char lo[40];
        ssi_opt_format_double(lo, sizeof lo, omin);
        ssi_opt_error("--omega-max: invalid value '%s': expected a number in "
                      "(%s, inf)", omax_arg != NULL ? omax_arg : "3", lo);
        return SSI_EXIT_USAGE;
    }
    if (ssi_opt_model_finish(&mo) != 0)
        return SSI_EXIT_USAGE;
    if (mo.model->nz < 1 || mo.model->nz > SSI_NZ_MAX ||
        mo.model->nsigma != 4) {
        ssi_opt_error("--variant: '%s' is not a building model",
                      mo.model->name);
        return SSI_EXIT_USAGE;
    }
    gsl_set_error_handler_off();

    memset(&b, 0, sizeof b);
    b.m = mo.model;
    b.p = mo.p;
    b.n = mo.model->nz;
    b.npts = npts;
    b.order = order;
    b.have_sg = b.m->sigma != NULL && b.m->residual_sg != NULL &&
                b.m->nsigma > 0 && b.m->nsigma <= SSI_NSIGMA_MAX;
    b.omega = malloc((size_t)npts * sizeof *b.omega);
    b.start = malloc((size_t)npts * (size_t)b.n * sizeof *b.start);
    b.ref = malloc((size_t)npts * (size_t)b.n * sizeof *b.ref);
    b.ref_ok = malloc((size_t)npts);
    sol = malloc((size_t)npts * (size_t)b.n * sizeof *sol);
    times = malloc((size_t)C_COUNT * (size_t)repeats * sizeof *times);
    if (b.omega == NULL || b.start == NULL || b.ref == NULL ||
        b.ref_ok == NULL || sol == NULL || times == NULL) {
        fprintf(stderr, "ssi-bench: out of memory for %ld points\n", npts);
        return 1;
    }
    for (i = 0; i < npts; ++i)
        b.omega[i] = i == npts - 1 ? omax
                     : omin + (omax - omin) * (double)i / (double)(npts - 1);
    if (make_starts(&b) != 0)
        return SSI_EXIT_NOCONV;

    for (c = 0; c < C_COUNT; ++c) {
        memset(&cs[c], 0, sizeof cs[c]);
        if (!wanted[c]) {
            cs[c].skipped = 1;
            continue;
        }
        /* One untimed sweep warms caches and gives counts and accuracy. */
        run_sweep(&b, c, sol, &res);
        if (!res.available)
            continue;
        /* A sample is as many sweeps as take >= 20 ms: the shortest sweep
         * (ssi-newton, ~3 ms) is then no more exposed to the clock's
         * granularity and to a scheduler tick than the longest. */
        sweeps[c] = res.seconds > 0.0 ? (int)ceil(0.02 / res.seconds) : 1;
        if (sweeps[c] < 1)
            sweeps[c] = 1;
        if (sweeps[c] > 1000)
            sweeps[c] = 1000;
        cs[c].available = 1;
        cs[c].failures = res.failures;
        cs[c].points = res.points;
        if (c != C_SSI_CONT) {
            check_solutions(&b, sol, &res);
            if (res.worst_f > BENCH_FTOL) {
                fprintf(stderr, "ssi-bench: %s returned a point with max|F| "
                        "= %.3g > %g\n", contender_names[c], res.worst_f,
                        BENCH_FTOL);
                return SSI_EXIT_NOCONV;
            }
        }
        cs[c].max_dev = res.max_dev;
        cs[c].worst_f = res.worst_f;
        cs[c].converged = res.converged;
        cs[c].iters_per_point = (double)res.iters / (double)res.points;
        cs[c].fev_per_point = res.nfev < 0 ? NAN
                              : (double)res.nfev / (double)res.points;
        cs[c].jev_per_point = res.njev < 0 ? NAN
                              : (double)res.njev / (double)res.points;
    }
    /* Repeats go round-robin over the contenders, so that a slow phase of
     * a shared machine hits all of them alike and the ratios stay fair. */
    for (r = 0; r < repeats; ++r)
        for (c = 0; c < C_COUNT; ++c) {
            if (!cs[c].available || cs[c].converged == 0)
                continue;
            double secs = 0.0;
            int k;
            for (k = 0; k < sweeps[c]; ++k) {
                run_sweep(&b, c, sol, &res);
                secs += res.seconds;
            }
            times[(size_t)c * (size_t)repeats + (size_t)r] =
                secs * 1e6 / ((double)res.converged * (double)sweeps[c]);
        }
    for (c = 0; c < C_COUNT; ++c) {
        double *t = times + (size_t)c * (size_t)repeats;
        if (!cs[c].available)
            continue;
        if (cs[c].converged == 0) {
            cs[c].us_per_point = cs[c].us_min = cs[c].us_max = NAN;
            continue;
        }
        cs[c].us_per_point = median(t, (int)repeats); /* sorts t */
        cs[c].us_min = t[0];
        cs[c].us_max = t[repeats - 1];
    }
    ssi_bench_hb_run(&mo, b.omega, b.ref, b.ref_ok, b.npts, hb_points, th_points,
                     (int)repeats, wanted_hb, now_seconds, &hb);
    ri.repeats = (int)repeats;
    ri.omin = omin;
    ri.omax = omax;
    ri.mo = &mo;

    if (no_derive) {
        di.ran = 0;
        snprintf(di.why, sizeof di.why, "--no-derive");
    } else {
        time_derive(derive_path, preamble, (int)drep, &di);
    }
    read_ops(header, &oi);
    if (di.ran == 1 && oi.ok &&
        (di.ops_before != oi.without_cse || di.ops_after != oi.with_cse))
        fprintf(stderr, "ssi-bench: warning: ssi-derive counts %ld -> %ld "
                "differ from the banner of %s (%ld -> %ld): generated/ may "
                "be stale\n", di.ops_before, di.ops_after, header,
                oi.without_cse, oi.with_cse);

    if (json)
        print_json(&b, cs, &di, &oi, &ri, &hb);
    else {
        print_table(&b, cs, &di, &oi, &ri);
        ssi_bench_hb_table(stdout, &hb);
    }

    free(b.omega);
    free(b.start);
    free(b.ref);
    free(b.ref_ok);
    free(sol);
    free(times);
    return ssi_stdout_finish("ssi-bench", 0);
}
