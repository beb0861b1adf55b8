/*
 * ssi-bench: the KB contenders on one Omega sweep (bench.h): the
 * generated Newton (ssi-newton), pseudo-arclength continuation and GSL's
 * multiroot solvers, all on the same points, the same starts, the same
 * sigma once per point and the same max|F| tolerance; and the reference
 * path the starts come from.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multiroots.h>
#include <gsl/gsl_vector.h>

#include "bench.h"
#include "sweep_predict.h"

#ifdef SSI_HAVE_CONTINUATION
#include "ssi_continuation.h"
#endif

const char *const bench_contender_names[C_COUNT] = {
    "ssi-newton", "ssi-continuation", "gsl-hybrids", "gsl-hybrid",
    "gsl-hybridsj", "gsl-newton"
};

const char *const bench_contender_help[C_COUNT] = {
    "generated Newton (ssi_newton_resolve), given starts",
    "ssi pseudo-arclength continuation",
    "gsl fsolver hybrids, finite-difference J",
    "gsl fsolver hybrid (unscaled), fd J",
    "gsl fdfsolver hybridsj, generated J",
    "gsl fdfsolver newton, generated J"
};

const char *const bench_start_names[BENCH_NSTART] = {
    "previous", "secant", "quadratic", "cubic", "quartic"
};
const char *const bench_start_help[BENCH_NSTART] = {
    "reference at i-1", "secant through the reference at i-2, i-1",
    "quadratic through the reference at i-3..i-1",
    "cubic through the reference at i-4..i-1",
    "quartic through the reference at i-5..i-1"
};
/* bench.h's count of --start values is the predictor's orders 0..max. */
typedef char bench_nstart_check[BENCH_NSTART == SSI_PREDICT_ORDER + 1 ? 1 : -1];

/* CLOCK_THREAD_CPUTIME_ID by default: on a shared machine the time the
 * scheduler gives to other processes is not the solver's (--clock wall
 * measures elapsed time instead). */
static clockid_t bench_clock = CLOCK_THREAD_CPUTIME_ID;

double bench_now(void)
{
    struct timespec ts;

    clock_gettime(bench_clock, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void bench_use_wall_clock(int wall)
{
    bench_clock = wall ? CLOCK_MONOTONIC : CLOCK_THREAD_CPUTIME_ID;
}

int bench_wall_clock(void)
{
    return bench_clock == CLOCK_MONOTONIC;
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

/* One GSL solver over the sweep: an fsolver of type Tf (F only, its own
 * finite-difference J) or, with Tf NULL, an fdfsolver of type Tdf (the
 * generated J). */
static void sweep_gsl(bench *b, const gsl_multiroot_fsolver_type *Tf,
                      const gsl_multiroot_fdfsolver_type *Tdf, double *sol,
                      sweep_result *r)
{
    const size_t n = (size_t)b->n;
    gsl_multiroot_fsolver *sf = Tf != NULL ? gsl_multiroot_fsolver_alloc(Tf, n) : NULL;
    gsl_multiroot_fdfsolver *sd = Tf == NULL ? gsl_multiroot_fdfsolver_alloc(Tdf, n) : NULL;
    gsl_vector *x = gsl_vector_alloc(n);
    gsl_multiroot_function fn;
    gsl_multiroot_function_fdf fdf;
    long i;
    size_t k;
    int it, ok, rc;

    if ((sf == NULL && sd == NULL) || x == NULL) {
        fprintf(stderr, "ssi-bench: out of memory\n");
        exit(1);
    }
    fn.f = fdf.f = gsl_f;
    fdf.df = gsl_df;
    fdf.fdf = gsl_fdf;
    fn.n = fdf.n = n;
    fn.params = fdf.params = b;
    for (i = 0; i < b->npts; ++i) {
        for (k = 0; k < n; ++k)
            gsl_vector_set(x, k, b->start[(size_t)i * n + k]);
        bench_set_omega(b, b->omega[i]);
        rc = sf != NULL ? gsl_multiroot_fsolver_set(sf, &fn, x)
                        : gsl_multiroot_fdfsolver_set(sd, &fdf, x);
        ok = rc == GSL_SUCCESS && converged_vec(sf != NULL ? sf->f : sd->f);
        /* Test first, as ssi_newton_solve does: a converged start is free. */
        for (it = 0; rc == GSL_SUCCESS && !ok && it < BENCH_MAX_ITER;) {
            rc = sf != NULL ? gsl_multiroot_fsolver_iterate(sf)
                            : gsl_multiroot_fdfsolver_iterate(sd);
            ++it;
            if (rc != GSL_SUCCESS)
                break;
            ok = converged_vec(sf != NULL ? sf->f : sd->f);
        }
        r->iters += it;
        if (ok) {
            ++r->converged;
            for (k = 0; k < n; ++k)
                sol[(size_t)i * n + k] = gsl_vector_get(sf != NULL ? sf->x : sd->x, k);
        } else {
            ++r->failures;
            sol[(size_t)i * n] = NAN;
        }
    }
    gsl_vector_free(x);
    if (sf != NULL)
        gsl_multiroot_fsolver_free(sf);
    else
        gsl_multiroot_fdfsolver_free(sd);
}

void bench_run_sweep(bench *b, int c, double *sol, sweep_result *r)
{
    double t0;
    ssi_model counted;

    memset(r, 0, sizeof *r);
    r->available = 1;
    b->nfev = b->njev = 0;
    t0 = bench_now();
    switch (c) {
    case C_SSI_NEWTON:
        sweep_ssi_newton(b, b->m, sol, r);
        r->seconds = bench_now() - t0;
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
        r->seconds = bench_now() - t0;
        r->nfev = r->njev = -1; /* not counted: the core owns the calls */
        r->max_dev = NAN;
#else
        r->available = 0;
#endif
        return;
    case C_GSL_HYBRIDS:
        sweep_gsl(b, gsl_multiroot_fsolver_hybrids, NULL, sol, r);
        break;
    case C_GSL_HYBRID:
        sweep_gsl(b, gsl_multiroot_fsolver_hybrid, NULL, sol, r);
        break;
    case C_GSL_HYBRIDSJ:
        sweep_gsl(b, NULL, gsl_multiroot_fdfsolver_hybridsj, sol, r);
        break;
    case C_GSL_NEWTON:
        sweep_gsl(b, NULL, gsl_multiroot_fdfsolver_newton, sol, r);
        break;
    default:
        r->available = 0;
        return;
    }
    r->seconds = bench_now() - t0;
    r->nfev = b->nfev;
    r->njev = b->njev;
    r->points = b->npts;
}

/* Accuracy of one contender's last sweep against the reference path. */
void bench_check_solutions(const bench *b, const double *sol, sweep_result *r)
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

double bench_median(double *v, int n)
{
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/*
 * The reference path and the starts: ssi-newton swept upwards from the
 * linear solution at the first point (ssi_linear_guess for the building
 * variants, ssi_elastic_guess, the same solution, for any other model), each point started from the previous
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
int bench_make_starts(bench *b)
{
    ssi_real z[SSI_NZ_MAX], z0[SSI_NZ_MAX];
    long i;
    int k, rc, it;
    const int n = b->n;

    rc = ssi_linear_guess(b->m, b->p, (ssi_real)b->omega[0], z);
    if (rc == SSI_EBADMODEL)
        rc = ssi_elastic_guess(b->m, b->p, (ssi_real)b->omega[0], z);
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

