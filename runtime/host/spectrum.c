/*
 * ssi host: spectra by continuation, grid spectra with one row per branch,
 * peak ductility refined along the curve and the spectrum CSV format (the
 * a:b:n / --vary parsers are in spectrum_args.c).
 */
#define _POSIX_C_SOURCE 200809L

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "spectrum.h"

/* Damped Newton budget for the starting point at omega_min (the linear
 * guess can be far from a yielded quasi-static state). */
#define START_MAX_ITER 200
/* Illinois iterations when locating a point on a curve segment. */
#define LOCATE_MAX_ITER 100

void ssi_spec_opts_default(ssi_spec_opts *o)
{
    ssi_cont_opts_default(&o->cont);
    o->omega_min = SSI_SPEC_OMEGA_MIN;
    o->omega_max = SSI_SPEC_OMEGA_MAX;
    o->polish_ftol = 1e-12;
    o->polish_max_iter = 50;
}

static void summary_init(ssi_spec_summary *s)
{
    memset(s, 0, sizeof *s);
    s->status = SSI_SUCCESS;
    s->omega_reached = NAN;
}

static void fill_row(const ssi_model *m, const ssi_real *p,
                     const ssi_cont_point *pt, ssi_spec_row *r)
{
    int i;

    memset(r, 0, sizeof *r);
    r->omega = (double)pt->omega;
    r->nz = m->nz;
    for (i = 0; i < m->nz; i++)
        r->z[i] = (double)pt->z[i];
    /* A1..A4 of eqs. (21)-(23): the paper's shape (two DOFs, two
     * elements); other models read their named outputs off z. */
    if (m->nz == 4 && m->ne == 2) {
        ssi_real out[6];
        ssi_response(m, p, pt->z, out);
        for (i = 0; i < 6; i++)
            r->resp[i] = (double)out[i];
        r->have_response = 1;
    }
    if (m->nsigma == 4 && m->sigma != NULL) {
        ssi_real sg[4];
        m->sigma(pt->omega, p, sg, NULL);
        for (i = 0; i < 4; i++)
            r->sigma[i] = (double)sg[i];
        r->have_sigma = 1;
    }
    r->stable = pt->stable;
    r->status = SSI_SUCCESS;
    r->branch = pt->branch;
    r->kind = pt->kind;
    r->s = (double)pt->s;
}

static void fail_row(const ssi_model *m, double omega, int status,
                     int branch, ssi_spec_row *r)
{
    memset(r, 0, sizeof *r);
    r->omega = omega;
    r->nz = m->nz;
    r->stable = -1;
    r->status = status;
    r->branch = branch;
    r->kind = SSI_CONT_REGULAR;
    r->s = NAN;
}

static int row_finite(const ssi_spec_row *r)
{
    int i;

    if (!isfinite(r->omega))
        return 0;
    for (i = 0; i < r->nz; i++)
        if (!isfinite(r->z[i]))
            return 0;
    for (i = 0; r->have_response && i < 6; i++)
        if (!isfinite(r->resp[i]))
            return 0;
    for (i = 0; r->have_sigma && i < 4; i++)
        if (!isfinite(r->sigma[i]))
            return 0;
    return 1;
}

/* Corrected start at omega0: damped Newton from z0 or the linear guess. */
int ssi_spec_start(const ssi_model *m, const ssi_real *p, double omega0,
                   const ssi_real *z0, double ftol, ssi_real *z)
{
    int i, rc;

    if (m == NULL || m->nz < 1 || m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (z0 != NULL) {
        for (i = 0; i < m->nz; i++)
            z[i] = z0[i];
    } else {
        /* The building variants' alpha = 1 solution, or for any other
         * model the elastic one (the same state, see ssi_elastic_guess). */
        rc = ssi_model_is_builtin(m) ? ssi_linear_guess(m, p, (ssi_real)omega0, z)
                             : ssi_elastic_guess(m, p, (ssi_real)omega0, z);
        if (rc != SSI_SUCCESS)
            return rc;
    }
    return ssi_newton_solve(m, p, (ssi_real)omega0, z, (ssi_real)ftol,
                            START_MAX_ITER, NULL);
}

/* A continuation run collected in memory (host: malloc allowed). */
typedef struct curve {
    ssi_cont c;
    ssi_cont_point *pt;
    int n, cap;
    int status;              /* SSI_SUCCESS, or the failure that ended it */
} curve;

static int curve_push(const ssi_cont_point *pt, void *user)
{
    curve *cv = (curve *)user;

    if (cv->n == cv->cap) {
        int ncap = cv->cap ? 2 * cv->cap : 256;
        ssi_cont_point *np = realloc(cv->pt, (size_t)ncap * sizeof *np);
        if (np == NULL)
            return 1;
        cv->pt = np;
        cv->cap = ncap;
    }
    cv->pt[cv->n++] = *pt;
    return 0;
}

/* Run continuation over [a, b] upwards; per-point callback cb (nullable). */
static int trace(const ssi_model *m, const ssi_real *p, const ssi_spec_opts *o,
                 double a, double b, const ssi_real *z0, ssi_cont *c,
                 ssi_cont_callback cb, void *user)
{
    ssi_cont_opts co = o->cont;
    ssi_real z[SSI_NZ_MAX];
    int rc;

    co.omega_min = (ssi_real)a;
    co.omega_max = (ssi_real)b;
    rc = ssi_spec_start(m, p, a, z0, (double)co.ftol, z);
    if (rc != SSI_SUCCESS)
        return rc;
    rc = ssi_cont_init(c, m, p, &co, (ssi_real)a, z, +1, NULL);
    if (rc != SSI_SUCCESS)
        return rc;
    return ssi_cont_run(c, NULL, 0, NULL, cb, user);
}

static int trace_curve(const ssi_model *m, const ssi_real *p,
                       const ssi_spec_opts *o, double a, double b,
                       const ssi_real *z0, curve *cv)
{
    memset(cv, 0, sizeof *cv);
    cv->status = trace(m, p, o, a, b, z0, &cv->c, curve_push, cv);
    if (cv->status == SSI_CONTINUE) /* only curve_push stops: no memory */
        cv->status = SSI_ENONFINITE;
    return cv->status;
}

static void curve_free(curve *cv)
{
    free(cv->pt);
    cv->pt = NULL;
    cv->n = cv->cap = 0;
}

/* ---- continuation spectrum ---------------------------------------------- */
struct cont_ctx {
    const ssi_model *m;
    const ssi_real *p;
    ssi_spec_callback cb;
    void *user;
    ssi_spec_summary *sum;
    int stopped;
};

static int cont_emit(const ssi_cont_point *pt, void *user)
{
    struct cont_ctx *x = (struct cont_ctx *)user;
    ssi_spec_row r;

    fill_row(x->m, x->p, pt, &r);
    if (!row_finite(&r))
        fail_row(x->m, r.omega, SSI_ENONFINITE, pt->branch, &r);
    x->sum->points++;
    if (r.status != SSI_SUCCESS) {
        x->sum->failures++;
        if (x->sum->status == SSI_SUCCESS)
            x->sum->status = r.status;
    } else {
        x->sum->omega_reached = r.omega;
    }
    if (pt->kind == SSI_CONT_FOLD) {
        if (x->sum->folds < SSI_SPEC_MAX_FOLDS)
            x->sum->fold_omega[x->sum->folds] = r.omega;
        x->sum->folds++;
    }
    if (x->cb != NULL && x->cb(&r, x->user) != 0) {
        x->stopped = 1;
        return 1;
    }
    return 0;
}

static int check_range(const ssi_model *m, const ssi_real *p, double a,
                       double b)
{
    if (m == NULL || m->residual == NULL || m->nz < 1 || m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (p == NULL || !(a > 0.0) || !(b > a) || !isfinite(b))
        return SSI_EBADPARAM;
    return SSI_SUCCESS;
}

int ssi_spectrum_cont(const ssi_model *m, const ssi_real *p,
                      const ssi_spec_opts *o, const ssi_real *z0,
                      ssi_spec_callback cb, void *user,
                      ssi_spec_summary *sum)
{
    ssi_spec_summary local;
    struct cont_ctx x;
    ssi_cont c;
    int rc;

    if (sum == NULL)
        sum = &local;
    summary_init(sum);
    rc = check_range(m, p, o->omega_min, o->omega_max);
    if (rc != SSI_SUCCESS) {
        sum->status = rc;
        return rc;
    }
    x.m = m;
    x.p = p;
    x.cb = cb;
    x.user = user;
    x.sum = sum;
    x.stopped = 0;
    memset(&c, 0, sizeof c);
    rc = trace(m, p, o, o->omega_min, o->omega_max, z0, &c, cont_emit, &x);
    sum->retries = c.pac.nretries;
    if (x.stopped)
        return SSI_CONTINUE;
    if (rc != SSI_SUCCESS) {
        /* One marked row where the curve stopped (the start, if nothing
         * converged), so the CSV says how far it got and why. */
        ssi_spec_row r;
        double w = isnan(sum->omega_reached) ? o->omega_min
                                             : sum->omega_reached;
        fail_row(m, w, rc, c.pac.npoints > 0 ? c.pac.last.branch : 0, &r);
        sum->points++;
        sum->failures++;
        sum->status = rc;
        if (cb != NULL && cb(&r, user) != 0)
            return SSI_CONTINUE;
        return rc;
    }
    return sum->status;
}

/* ---- locating points on a curve segment ---------------------------------- */
typedef double (*seg_fn)(const ssi_cont_point *pt, int n, void *ctx);

/* Arclength offset of b along a's tangent (the corrector's parameter). */
static double seg_offset(int n, const ssi_cont_point *a,
                         const ssi_cont_point *b)
{
    double s = 0.0;
    int i;

    for (i = 0; i < n; i++)
        s += (double)a->t[i] * (double)(b->z[i] - a->z[i]);
    s += (double)a->t[n] * (double)(b->omega - a->omega);
    return s;
}

/*
 * Zero of f on the curve between a and b (f(a), f(b) of opposite signs or
 * one zero) by Illinois on ssi_cont_point_at(a, s).  tol: |f| to accept.
 */
static int seg_locate(const ssi_cont *c, const ssi_cont_point *a,
                      const ssi_cont_point *b, seg_fn f, void *ctx,
                      double tol, ssi_cont_point *out)
{
    const int n = c->pac.n;
    double slo = 0.0, shi = seg_offset(n, a, b);
    double flo = f(a, n, ctx), fhi = f(b, n, ctx), s, g;
    ssi_cont_point lo = *a, hi = *b, trial;
    int k, side = 0, rc;

    if (fabs(flo) <= tol) {
        *out = *a;
        return SSI_SUCCESS;
    }
    if (fabs(fhi) <= tol) {
        *out = *b;
        return SSI_SUCCESS;
    }
    if ((flo > 0.0) == (fhi > 0.0) || !(shi > 0.0))
        return SSI_EBADPARAM;
    for (k = 0; k < LOCATE_MAX_ITER; k++) {
        s = shi - fhi * (shi - slo) / (fhi - flo);
        if (!(s > slo && s < shi))
            s = 0.5 * (slo + shi);
        rc = ssi_cont_point_at(c, a, (ssi_real)s, &trial);
        if (rc != SSI_SUCCESS)
            return rc;
        g = f(&trial, n, ctx);
        if (fabs(g) <= tol || shi - slo <= 1e-15 * (1.0 + shi)) {
            *out = trial;
            return SSI_SUCCESS;
        }
        if ((g > 0.0) == (flo > 0.0)) {
            slo = s;
            flo = g;
            lo = trial;
            if (side == -1)
                fhi *= 0.5;
            side = -1;
        } else {
            shi = s;
            fhi = g;
            hi = trial;
            if (side == 1)
                flo *= 0.5;
            side = 1;
        }
    }
    *out = fabs(f(&lo, n, ctx)) <= fabs(f(&hi, n, ctx)) ? lo : hi;
    return SSI_SUCCESS;
}

static double omega_minus(const ssi_cont_point *pt, int n, void *ctx)
{
    (void)n;
    return (double)pt->omega - *(const double *)ctx;
}

/* ---- grid spectrum ------------------------------------------------------- */
double ssi_grid_value(const ssi_grid *g, long k)
{
    if (k <= 0)
        return g->a;
    if (k >= g->n - 1)
        return g->b;
    return g->a + (g->b - g->a) * (double)k / (double)(g->n - 1);
}

/* Branch of the segment pt[i]..pt[i+1]: a fold point carries the branch it
 * ends, so a segment starting at a fold belongs to the next one. */
static int seg_branch(const curve *cv, int i)
{
    return cv->pt[i].kind == SSI_CONT_FOLD ? cv->pt[i + 1].branch
                                           : cv->pt[i].branch;
}

/* The curve point at exactly omega w on segment i, polished at fixed w. */
static int grid_point(const ssi_model *m, const ssi_real *p,
                      const ssi_spec_opts *o, const curve *cv, int i,
                      double w, ssi_spec_row *r)
{
    ssi_cont_point q, fx;
    ssi_cont_opts po = cv->c.pac.o;
    int rc, dir;

    rc = seg_locate(&cv->c, &cv->pt[i], &cv->pt[i + 1], omega_minus, &w,
                    1e-14 * (1.0 + fabs(w)), &q);
    if (rc != SSI_SUCCESS)
        return rc;
    po.ftol = (ssi_real)o->polish_ftol;
    po.max_iter = o->polish_max_iter;
    dir = cv->pt[i + 1].omega >= cv->pt[i].omega ? 1 : -1;
    /* Exactly at w; q is already within ~1e-14 of it, so this Newton is a
     * short polish (a start at a fold is accepted at zero iterations). */
    rc = ssi_cont_point_fixed(m, p, &po, (ssi_real)w, q.z, dir, &fx);
    if (rc != SSI_SUCCESS) {
        /* Too close to a fold for a fixed-omega Newton to converge to
         * polish_ftol: the curve point itself is exact to the continuation
         * tolerance; keep it at its own omega (within 1e-14 of w). */
        fx = q;
    }
    fx.omega = (ssi_real)w;
    fx.kind = SSI_CONT_REGULAR;
    fx.branch = seg_branch(cv, i);
    fx.s = q.s;
    fill_row(m, p, &fx, r);
    if (!row_finite(r))
        fail_row(m, w, SSI_ENONFINITE, fx.branch, r);
    return SSI_SUCCESS;
}

int ssi_spectrum_grid(const ssi_model *m, const ssi_real *p,
                      const ssi_spec_opts *o, const ssi_real *z0,
                      const ssi_grid *g, ssi_spec_callback cb, void *user,
                      ssi_spec_summary *sum)
{
    ssi_spec_summary local;
    curve cv;
    long k;
    int i, rc, last_branch = -1;

    if (sum == NULL)
        sum = &local;
    summary_init(sum);
    if (g == NULL || g->n < 2) {
        sum->status = SSI_EBADPARAM;
        return SSI_EBADPARAM;
    }
    rc = check_range(m, p, g->a, g->b);
    if (rc != SSI_SUCCESS) {
        sum->status = rc;
        return rc;
    }
    rc = trace_curve(m, p, o, g->a, g->b, z0, &cv);
    sum->retries = cv.c.pac.nretries;
    for (i = 0; i < cv.n; i++)
        if (cv.pt[i].kind == SSI_CONT_FOLD) {
            if (sum->folds < SSI_SPEC_MAX_FOLDS)
                sum->fold_omega[sum->folds] = (double)cv.pt[i].omega;
            sum->folds++;
        }

    for (k = 0; k < g->n; k++) {
        double w = ssi_grid_value(g, k);
        int found = 0, done_branch[64], nd = 0, j;

        for (i = 0; i + 1 < cv.n; i++) {
            double w0 = (double)cv.pt[i].omega, w1 = (double)cv.pt[i + 1].omega;
            double lo = w0 < w1 ? w0 : w1, hi = w0 < w1 ? w1 : w0;
            int br = seg_branch(&cv, i), dup = 0, st;
            ssi_spec_row r;

            if (!(w >= lo && w <= hi))
                continue;
            /* A branch is monotone in omega: one row per branch, even when
             * w is the shared end of two of its segments. */
            for (j = 0; j < nd; j++)
                if (done_branch[j] == br)
                    dup = 1;
            if (dup)
                continue;
            if (nd < 64)
                done_branch[nd++] = br;
            st = grid_point(m, p, o, &cv, i, w, &r);
            if (st != SSI_SUCCESS)
                fail_row(m, w, st, br, &r);
            found = 1;
            last_branch = br;
            sum->points++;
            if (r.status != SSI_SUCCESS) {
                sum->failures++;
                if (sum->status == SSI_SUCCESS)
                    sum->status = r.status;
            } else {
                sum->omega_reached = w;
            }
            if (cb != NULL && cb(&r, user) != 0) {
                curve_free(&cv);
                return SSI_CONTINUE;
            }
        }
        if (!found) {
            /* Beyond where the continuation stopped. */
            ssi_spec_row r;
            int st = rc != SSI_SUCCESS ? rc : SSI_EMAXITER;
            fail_row(m, w, st, last_branch < 0 ? 0 : last_branch, &r);
            sum->points++;
            sum->failures++;
            if (sum->status == SSI_SUCCESS)
                sum->status = st;
            if (cb != NULL && cb(&r, user) != 0) {
                curve_free(&cv);
                return SSI_CONTINUE;
            }
        }
    }
    if (rc != SSI_SUCCESS && sum->status == SSI_SUCCESS)
        sum->status = rc;
    curve_free(&cv);
    return sum->status;
}

/* ---- peak ductility ------------------------------------------------------ */
/* Element e's squared amplitude A_e^2 = |delta_e/delta_y|^2 and its
 * derivative along the curve, from the model's generated kinematics. */
struct elem_ctx {
    const ssi_model *m;
    const ssi_real *p;
    int e;
};

static double elem_a2(const struct elem_ctx *c, const ssi_cont_point *pt)
{
    ssi_real Q[SSI_PEAK_NE_MAX];

    c->m->kinematics(pt->z, c->p, 0, Q, 0);
    return (double)Q[c->e];
}

/* d(A^2)/ds = grad(A^2) . t along the curve. */
static double elem_da2(const ssi_cont_point *pt, int n, void *ctx)
{
    const struct elem_ctx *c = ctx;
    ssi_real Q[SSI_PEAK_NE_MAX], dQ[SSI_PEAK_NE_MAX * SSI_NZ_MAX];
    double g = 0.0;
    int j;

    c->m->kinematics(pt->z, c->p, 0, Q, dQ);
    for (j = 0; j < n; j++)
        g += (double)dQ[c->e * n + j] * (double)pt->t[j];
    return g;
}

int ssi_peak_ductility(const ssi_model *m, const ssi_real *p,
                       const ssi_spec_opts *o, ssi_peak *out)
{
    curve cv;
    int e, i, rc;

    memset(out, 0, sizeof *out);
    for (e = 0; e < SSI_PEAK_NE_MAX; e++) {
        out->mu[e] = NAN;
        out->omega[e] = NAN;
        out->stable[e] = -1;
    }
    if (m == NULL || m->kinematics == NULL || m->ne < 1 || m->ne > SSI_PEAK_NE_MAX) {
        out->status = SSI_EBADMODEL;
        return out->status;
    }
    rc = check_range(m, p, o->omega_min, o->omega_max);
    if (rc != SSI_SUCCESS) {
        out->status = rc;
        return rc;
    }
    rc = trace_curve(m, p, o, o->omega_min, o->omega_max, NULL, &cv);
    out->points = cv.n;
    for (i = 0; i < cv.n; i++)
        if (cv.pt[i].kind == SSI_CONT_FOLD)
            out->folds++;
    if (rc != SSI_SUCCESS || cv.n < 2) {
        out->status = rc != SSI_SUCCESS ? rc : SSI_EMAXITER;
        curve_free(&cv);
        return out->status;
    }
    out->ne = m->ne;
    for (e = 0; e < m->ne; e++) {
        int imax = 0;
        double best = -1.0, scale;
        ssi_cont_point pk;
        struct elem_ctx ec;

        ec.m = m;
        ec.p = p;
        ec.e = e;
        for (i = 0; i < cv.n; i++)
            if (elem_a2(&ec, &cv.pt[i]) > best) {
                best = elem_a2(&ec, &cv.pt[i]);
                imax = i;
            }
        pk = cv.pt[imax];
        if (imax == 0 || imax == cv.n - 1) {
            out->at_end[e] = 1;
        } else {
            /* The maximum lies where d(A^2)/ds changes from + to -: on the
             * segment before or after imax, whichever brackets it. */
            double gi = elem_da2(&cv.pt[imax], m->nz, &ec);
            int a = gi > 0.0 ? imax : imax - 1;
            ssi_cont_point r;

            scale = 2.0 * sqrt(best);
            rc = seg_locate(&cv.c, &cv.pt[a], &cv.pt[a + 1], elem_da2, &ec,
                            1e-13 * (scale > 1.0 ? scale : 1.0), &r);
            if (rc == SSI_SUCCESS && elem_a2(&ec, &r) >= best)
                pk = r;
        }
        out->mu[e] = sqrt(elem_a2(&ec, &pk));
        out->omega[e] = (double)pk.omega;
        out->stable[e] = pk.stable;
    }
    out->status = SSI_SUCCESS;
    curve_free(&cv);
    return SSI_SUCCESS;
}

/* ---- CSV ------------------------------------------------------------------ */
static void put_num(FILE *fp, double x)
{
    char buf[40];

    fputc(',', fp);
    if (isfinite(x)) {
        ssi_opt_format_double(buf, sizeof buf, x);
        fputs(buf, fp);
    }
}

const char *ssi_spec_kind_name(int kind)
{
    switch (kind) {
    case SSI_CONT_START: return "start";
    case SSI_CONT_FOLD:  return "fold";
    case SSI_CONT_END:   return "end";
    default:             return "point";
    }
}

void ssi_spec_write_header(FILE *fp, const ssi_model *m, int flags)
{
    int i;

    if (m != NULL && m->nz != 4) {
        fputs("omega", fp);
        for (i = 0; i < m->nz; i++)
            fprintf(fp, ",z%d", i + 1);
    } else {
        fputs("omega,A1,phi1,A2,phi2,A3,A4,sigma1,sigma2,sigma3,sigma4", fp);
    }
    fputs(",stable,status", fp);
    if (flags & SSI_CSV_BRANCH)
        fputs(",branch", fp);
    if (flags & SSI_CSV_KIND)
        fputs(",kind", fp);
    fputc('\n', fp);
}

void ssi_spec_write_row(FILE *fp, const ssi_spec_row *r, int flags)
{
    char buf[40];
    int ok = r->status == SSI_SUCCESS, i;

    ssi_opt_format_double(buf, sizeof buf, r->omega);
    fputs(isfinite(r->omega) ? buf : "", fp);
    if (r->nz != 4) {
        for (i = 0; i < r->nz; i++)
            put_num(fp, ok ? r->z[i] : NAN);
    } else {
        for (i = 0; i < 6; i++)
            put_num(fp, ok && r->have_response ? r->resp[i] : NAN);
        for (i = 0; i < 4; i++)
            put_num(fp, ok && r->have_sigma ? r->sigma[i] : NAN);
    }
    if (ok && r->stable >= 0)
        fprintf(fp, ",%d", r->stable);
    else
        fputc(',', fp);
    fprintf(fp, ",%s", ssi_status_name(r->status));
    if (flags & SSI_CSV_BRANCH)
        fprintf(fp, ",%d", r->branch);
    if (flags & SSI_CSV_KIND)
        fprintf(fp, ",%s", ok ? ssi_spec_kind_name(r->kind) : "");
    fputc('\n', fp);
}
