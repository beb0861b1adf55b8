/*
 * ssi core: the pseudo-arclength continuation of ssi_pac.h for any residual
 * of n unknowns (Keller's bordered systems, fold location by Illinois on
 * dOmega/ds, END points at the range's ends).
 */
#include <float.h>
#include <stddef.h>
#include "ssi_pac.h"
#include "ssi_internal.h"

#ifdef SSI_SINGLE
#define SSI_BIG FLT_MAX
#else
#define SSI_BIG DBL_MAX
#endif

void ssi_cont_opts_default(ssi_cont_opts *o)
{
    if (o == 0)
        return;
    o->omega_min = SSI_C(0.05);
    o->omega_max = SSI_C(3.0);
    o->ds0 = SSI_C(0.01);
    o->ds_min = SSI_C(1e-9);
    o->ds_max = SSI_C(0.05);
    o->domega_max = SSI_C(0.02);
#ifdef SSI_SINGLE
    o->ftol = SSI_C(1e-4);
    o->fold_tol = SSI_C(1e-4);
#else
    o->ftol = SSI_C(1e-11);
    o->fold_tol = SSI_C(1e-11);
#endif
    o->max_iter = 12;
    o->max_points = 20000;
    o->max_retries = 40;
    o->fast_iter = 3;
    o->cos_grow = SSI_C(0.9986);  /* 3 degrees  */
    o->cos_min = SSI_C(0.9397);   /* 20 degrees */
    o->ds_corner = SSI_C(1e-5);
    o->grow = SSI_C(1.5);
    o->shrink = SSI_C(0.5);
    o->max_locate = 60;
}

long ssi_pac_buf_len(int n)
{
    if (n < 1)
        return 0;
    return SSI_PAC_BUF_LEN((long)n);
}

/* ---- small dense linear algebra ----------------------------------------- */

/* Euclidean norm, scaled so float builds do not overflow. */
static ssi_real norm2(int n, const ssi_real *v)
{
    ssi_real m = ssi_maxabs(n, v), s = SSI_C(0.0), t;
    int i;

    if (m == SSI_C(0.0))
        return SSI_C(0.0);
    for (i = 0; i < n; i++) {
        t = v[i] / m;
        s += t * t;
    }
    return m * SSI_SQRT(s);
}

static ssi_real dot(int n, const ssi_real *a, const ssi_real *b)
{
    ssi_real s = SSI_C(0.0);
    int i;

    for (i = 0; i < n; i++)
        s += a[i] * b[i];
    return s;
}

/* The bordered matrix [J dF; v^T] of the N = n + 1 unknowns into c->a. */
static void border(const ssi_pac *c, const ssi_real *v)
{
    const int n = c->n, N = n + 1;
    int i, j;

    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++)
            c->a[i * N + j] = c->J[i * n + j];
        c->a[i * N + n] = c->dF[i];
    }
    for (j = 0; j < N; j++)
        c->a[n * N + j] = v[j];
}

/* ---- corrector and tangent ---------------------------------------------- */

/* F, J, dF/dOmega at u = (z, Omega). */
static int eval(const ssi_pac *c, const ssi_real *u, ssi_real *F,
                ssi_real *J, ssi_real *dF)
{
    const int n = c->n;
    int rc;

    if (!(u[n] > SSI_C(0.0)) || !ssi_all_finite(n + 1, u))
        return SSI_ENONFINITE;
    rc = c->fn(c->ctx, u[n], u, F, J, dF);
    if (rc != SSI_SUCCESS)
        return rc;
    if (!ssi_all_finite(n, F) || (J != 0 && !ssi_all_finite(n * n, J)) ||
        (dF != 0 && !ssi_all_finite(n, dF)))
        return SSI_ENONFINITE;
    return SSI_SUCCESS;
}

/* Unit tangent t with [J dF; tref^T] t = e_n, normalised: J t_z + dF t_O
 * = 0 and tref . t > 0. */
static int tangent(const ssi_pac *c, const ssi_real *tref, ssi_real *t)
{
    const int n = c->n, N = n + 1;
    ssi_real nrm;
    int i, rc;

    border(c, tref);
    for (i = 0; i < n; i++)
        t[i] = SSI_C(0.0);
    t[n] = SSI_C(1.0);
    rc = ssi_lu_solve_w(N, c->a, t, c->rd);
    if (rc != SSI_SUCCESS)
        return rc;
    nrm = norm2(N, t);
    if (!(nrm > SSI_C(0.0)) || !isfinite(nrm))
        return SSI_ENONFINITE;
    for (i = 0; i < N; i++)
        t[i] /= nrm;
    return SSI_SUCCESS;
}

/*
 * Newton on G(u) = [F(u); nv . (u - up)] from u = up into c->u: the
 * hyperplane through the predictor normal to nv (pseudo-arclength, Keller)
 * or, with nv = e_Omega, the fixed-Omega solve.  On success c->J, c->dF
 * are at the solution.  maxdist bounds |u - up| (a corrector that wanders
 * further has probably jumped to another branch).
 */
static int corrector(const ssi_pac *c, const ssi_real *up, const ssi_real *nv,
                     ssi_real maxdist, ssi_real *fnorm, int *iters)
{
    const int n = c->n, N = n + 1;
    ssi_real *F = c->F, *J = c->J, *b = c->b, *d = c->d, *u = c->u;
    ssi_real f0 = SSI_C(0.0);
    int i, k, rc;

    for (i = 0; i < N; i++)
        u[i] = up[i];
    *iters = 0;
    for (k = 0; k <= c->o.max_iter; k++) {
        rc = eval(c, u, F, J, c->dF);
        if (rc != SSI_SUCCESS)
            return rc;
        *fnorm = ssi_maxabs(n, F);
        if (*fnorm <= c->o.ftol)
            return SSI_SUCCESS;
        /* Stalled below the rounding level of the terms (a step that did
         * not halve max|F|): as converged as the arithmetic allows, at any
         * scale of the forcing (see ssi_newton_test). */
        if (k > 0 && *fnorm > SSI_C(0.5) * f0 &&
            *fnorm <= ssi_fround(n, u, F, J))
            return SSI_SUCCESS;
        f0 = *fnorm;
        if (k == c->o.max_iter)
            break;
        border(c, nv);
        for (i = 0; i < n; i++)
            b[i] = -F[i];
        for (i = 0; i < N; i++)
            d[i] = u[i] - up[i];
        b[n] = -dot(N, nv, d);
        rc = ssi_lu_solve_w(N, c->a, b, c->rd);
        if (rc != SSI_SUCCESS)
            return rc;
        for (i = 0; i < N; i++) {
            u[i] += b[i];
            d[i] = u[i] - up[i];
        }
        if (!ssi_all_finite(N, u))
            return SSI_ENONFINITE;
        if (norm2(N, d) > maxdist)
            return SSI_ENOPROG;
        *iters = k + 1;
    }
    return SSI_EMAXITER;
}

static void pack(int n, const ssi_pac_pt *pt, ssi_real *u)
{
    int i;

    for (i = 0; i < n; i++)
        u[i] = pt->z[i];
    u[n] = pt->omega;
}

void ssi_pac_pt_copy(int n, ssi_pac_pt *dst, const ssi_pac_pt *src)
{
    ssi_real *z = dst->z, *t = dst->t;
    int i;

    if (dst == src)
        return;
    for (i = 0; i < n; i++)
        z[i] = src->z[i];
    for (i = 0; i <= n; i++)
        t[i] = src->t[i];
    *dst = *src;
    dst->z = z;
    dst->t = t;
}

/* Fill a point from c->u and the J, dF there; the tangent is oriented by
 * tref (which must not be pt's own tangent). */
static int make_point(const ssi_pac *c, const ssi_real *tref, ssi_real fnorm,
                      int iters, ssi_pac_pt *pt)
{
    const int n = c->n;
    int i, rc;

    for (i = 0; i < n; i++)
        pt->z[i] = c->u[i];
    pt->omega = c->u[n];
    pt->fnorm = fnorm;
    pt->iters = iters;
    rc = tangent(c, tref, pt->t);
    if (rc != SSI_SUCCESS)
        return rc;
    pt->stable = c->stab != 0 ? c->stab(c->ctx, pt->omega, pt->z, c->J) : -1;
    return SSI_SUCCESS;
}

/* The options ssi_pac_bind has not checked. */
/* The corrector from c->up on the hyperplane normal to nv, then the point
 * there (tangent oriented by tref, kind REGULAR) into pt. */
static int settle(const ssi_pac *c, const ssi_real *nv, const ssi_real *tref,
                  ssi_real maxdist, ssi_pac_pt *pt)
{
    ssi_real fnorm = SSI_C(0.0);
    int iters = 0, rc = corrector(c, c->up, nv, maxdist, &fnorm, &iters);

    if (rc != SSI_SUCCESS)
        return rc;
    pt->kind = SSI_CONT_REGULAR;
    return make_point(c, tref, fnorm, iters, pt);
}

static int check_opts(const ssi_cont_opts *o)
{
    if (o == 0 || !(o->omega_min > SSI_C(0.0)) ||
        !(o->omega_max > o->omega_min) || !isfinite(o->omega_max) ||
        !(o->ds_min > SSI_C(0.0)) || !(o->ds_max >= o->ds_min) ||
        !(o->ds0 >= o->ds_min) || !isfinite(o->ds_max) ||
        !(o->domega_max >= SSI_C(0.0)) || o->max_iter > 1000 ||
        o->max_points < 1 ||
        o->max_retries < 0 || o->max_retries > 1000 ||
        !(o->grow >= SSI_C(1.0)) || !(o->shrink > SSI_C(0.0)) ||
        !(o->shrink < SSI_C(1.0)) || !(o->cos_min < SSI_C(1.0)) ||
        !(o->ds_corner >= SSI_C(0.0)) ||
        !(o->fold_tol > SSI_C(0.0)) || o->max_locate < 1 ||
        o->max_locate > 1000)
        return SSI_EBADPARAM;
    return SSI_SUCCESS;
}

static ssi_real *take(ssi_real **p, long len)
{
    ssi_real *v = *p;

    *p += (ptrdiff_t)len;
    return v;
}


int ssi_pac_bind(ssi_pac *c, int n, ssi_pac_fn fn, ssi_pac_stab_fn stab,
                 void *ctx, const ssi_cont_opts *o, ssi_real *buf,
                 long buf_len)
{
    ssi_pac_pt *const pts[7] = {&c->last, &c->out, &c->pb, &c->pf,
                                &c->lo, &c->hi, &c->trial};
    ssi_real *p = buf;
    const long N = (long)n + 1;
    int i;

    if (c == 0 || fn == 0 || o == 0 || buf == 0 || n < 1 ||
        buf_len < ssi_pac_buf_len(n) || !(o->ftol > SSI_C(0.0)) ||
        o->max_iter < 1)
        return SSI_EBADPARAM;
    c->fn = fn;
    c->stab = stab;
    c->ctx = ctx;
    c->o = *o;
    c->n = n;
    c->F = take(&p, n);
    c->J = take(&p, (long)n * n);
    c->dF = take(&p, n);
    c->a = take(&p, N * N);
    c->b = take(&p, N);
    c->d = take(&p, N);
    c->up = take(&p, N);
    c->u = take(&p, N);
    c->ua = take(&p, N);
    c->nv = take(&p, N);
    c->rd = take(&p, N);
    c->zp = take(&p, n);
    for (i = 0; i < 7; i++) {
        pts[i]->z = take(&p, n);
        pts[i]->t = take(&p, N);
    }
    c->ds = SSI_C(0.0);
    c->npoints = 0;
    c->nfolds = 0;
    c->nretries = 0;
    c->done = 0;
    c->omega_dir = 1;
    return SSI_SUCCESS;
}

int ssi_pac_point_fixed(const ssi_pac *c, ssi_real omega, const ssi_real *z,
                        int direction, ssi_pac_pt *out)
{
    int i, n, rc;

    if (c == 0 || z == 0 || out == 0)
        return SSI_EBADPARAM;
    n = c->n;
    for (i = 0; i < n; i++) {
        c->up[i] = z[i];
        c->nv[i] = SSI_C(0.0);
    }
    c->up[n] = omega;
    c->nv[n] = direction < 0 ? -SSI_C(1.0) : SSI_C(1.0);
    rc = settle(c, c->nv, c->nv, SSI_BIG, out);
    out->s = SSI_C(0.0);
    out->branch = 0;
    return rc;
}

int ssi_pac_init(ssi_pac *c, ssi_real omega0, const ssi_real *z0,
                 int direction)
{
    const ssi_cont_opts *o;
    int rc;

    if (c == 0 || c->fn == 0)
        return SSI_EBADPARAM;
    o = &c->o;
    rc = check_opts(o);
    if (rc != SSI_SUCCESS)
        return rc;
    if (z0 == 0 || !(omega0 >= o->omega_min) || !(omega0 <= o->omega_max))
        return SSI_EBADPARAM;
    c->ds = o->ds0 < o->ds_max ? o->ds0 : o->ds_max;
    c->npoints = 0;
    c->nfolds = 0;
    c->nretries = 0;
    c->done = 0;
    c->omega_dir = direction < 0 ? -1 : 1;
    rc = ssi_pac_point_fixed(c, omega0, z0, c->omega_dir, &c->last);
    if (rc != SSI_SUCCESS)
        return rc;
    c->last.kind = SSI_CONT_START;
    c->last.s = SSI_C(0.0);
    c->last.branch = 0;
    c->npoints = 1;
    ssi_pac_pt_copy(c->n, &c->out, &c->last);
    return SSI_SUCCESS;
}

int ssi_pac_point_at(const ssi_pac *c, const ssi_pac_pt *a, ssi_real s,
                     ssi_pac_pt *out)
{
    int i, n, rc;

    if (c == 0 || a == 0 || out == 0 || !isfinite(s))
        return SSI_EBADPARAM;
    n = c->n;
    pack(n, a, c->ua);
    for (i = 0; i <= n; i++)
        c->up[i] = c->ua[i] + s * a->t[i];
    rc = settle(c, a->t, a->t, SSI_BIG, out);
    out->s = a->s + s;
    out->branch = a->branch;
    return rc;
}

/*
 * The fold between a (dOmega/ds of sign dir) and b (opposite sign), b at
 * offset sb along a's tangent, into c->pf: Illinois (modified regula falsi)
 * on g(s) = dOmega/ds at point_at(a, s), bracketed in [0, sb].  On a failed
 * evaluation the best bracket end is returned, so detection never fails.
 */
static void locate_fold(ssi_pac *c, const ssi_pac_pt *a,
                        const ssi_pac_pt *b, ssi_real sb)
{
    const int n = c->n;
    ssi_real slo = SSI_C(0.0), shi = sb, glo = a->t[n], ghi = b->t[n];
    ssi_real s, g;
    int k, side = 0;

    ssi_pac_pt_copy(n, &c->lo, a);
    ssi_pac_pt_copy(n, &c->hi, b);
    for (k = 0; k < c->o.max_locate; k++) {
        if (SSI_FABS(glo) <= c->o.fold_tol || SSI_FABS(ghi) <= c->o.fold_tol)
            break;
        if (shi - slo <= SSI_C(4.0) * SSI_EPS * (SSI_C(1.0) + SSI_FABS(shi)))
            break;
        s = shi - ghi * (shi - slo) / (ghi - glo);
        if (!(s > slo && s < shi))
            s = SSI_C(0.5) * (slo + shi);
        if (ssi_pac_point_at(c, a, s, &c->trial) != SSI_SUCCESS)
            break;
        g = c->trial.t[n];
        if ((g > SSI_C(0.0)) == (glo > SSI_C(0.0))) {
            slo = s;
            glo = g;
            ssi_pac_pt_copy(n, &c->lo, &c->trial);
            if (side == -1)
                ghi *= SSI_C(0.5);
            side = -1;
        } else {
            shi = s;
            ghi = g;
            ssi_pac_pt_copy(n, &c->hi, &c->trial);
            if (side == 1)
                glo *= SSI_C(0.5);
            side = 1;
        }
    }
    /* glo/ghi may have been halved by Illinois: compare true values. */
    ssi_pac_pt_copy(n, &c->pf,
                    SSI_FABS(c->lo.t[n]) <= SSI_FABS(c->hi.t[n]) ? &c->lo
                                                                 : &c->hi);
    c->pf.kind = SSI_CONT_FOLD;
    c->pf.branch = a->branch;
}

int ssi_pac_test(const ssi_pac *c)
{
    if (c == 0)
        return SSI_EBADPARAM;
    if (c->done)
        return SSI_SUCCESS;
    if (c->npoints >= c->o.max_points)
        return SSI_EMAXITER;
    return SSI_CONTINUE;
}

/* Past the range in the direction of travel? */
static int outside(const ssi_pac *c, ssi_real omega)
{
    return omega > c->o.omega_max || omega < c->o.omega_min;
}

/* END point into c->out at the boundary crossed between a (inside) and b
 * (outside): the fixed-Omega corrector from the linear interpolant. */
static int end_point(ssi_pac *c, const ssi_pac_pt *a, const ssi_pac_pt *b)
{
    const int n = c->n;
    ssi_real wb = b->omega > c->o.omega_max ? c->o.omega_max : c->o.omega_min;
    ssi_real th, s = b->s;
    int i, rc;

    th = (b->omega != a->omega) ? (wb - a->omega) / (b->omega - a->omega)
                                : SSI_C(1.0);
    if (!(th >= SSI_C(0.0)))
        th = SSI_C(0.0);
    if (th > SSI_C(1.0))
        th = SSI_C(1.0);
    for (i = 0; i < n; i++) {
        c->up[i] = a->z[i] + th * (b->z[i] - a->z[i]);
        c->nv[i] = SSI_C(0.0);
    }
    c->up[n] = wb;
    c->nv[n] = SSI_C(1.0);
    rc = settle(c, c->nv, a->t, SSI_BIG, &c->out);
    if (rc != SSI_SUCCESS)
        return rc;
    c->out.s = a->s + th * (s - a->s);
    c->out.kind = SSI_CONT_END;
    c->out.branch = a->branch;
    return SSI_SUCCESS;
}

/* Across the yield kink (|delta| = 1, where the quadrature part of the
 * describing function has a corner) the arclength corrector can fail at
 * every step size: the tangent of one piece points off the other.  A
 * fixed-Omega Newton solve just beyond the corner, started from the
 * tangent's prediction, still converges (the residual is piecewise smooth,
 * so Newton is semismooth there).  Tries a few small Omega steps; accepts a
 * point (into c->pb) only if it lies close to the prediction, so that it
 * cannot jump to another branch.  *dist receives the arclength covered. */
static int kink_hop(ssi_pac *c, const ssi_pac_pt *a, ssi_real *dist)
{
    static const ssi_real hs[4] = {SSI_C(1e-7), SSI_C(1e-6), SSI_C(1e-5),
                                   SSI_C(1e-4)};
    ssi_pac_pt *b = &c->pb;
    ssi_real *zp = c->zp, *d = c->d, scale;
    int i, k, n = c->n, rc;

    if (SSI_FABS(a->t[n]) < SSI_C(1e-3))
        return SSI_ENOPROG;   /* near a fold: not a kink crossing */
    scale = SSI_C(1.0) + ssi_maxabs(n, a->z);
    for (k = 0; k < 4; k++) {
        ssi_real h = hs[k] * (SSI_C(1.0) + SSI_FABS(a->omega));
        ssi_real dw = (ssi_real)c->omega_dir * h, dsp = dw / a->t[n];
        for (i = 0; i < n; i++)
            zp[i] = a->z[i] + dsp * a->t[i];
        rc = ssi_pac_point_fixed(c, a->omega + dw, zp, c->omega_dir, b);
        if (rc != SSI_SUCCESS)
            continue;
        for (i = 0; i < n; i++)
            d[i] = b->z[i] - zp[i];
        /* the corner bends the curve by O(h): allow 10 h relative */
        if (norm2(n, d) > SSI_C(10.0) * h * scale)
            continue;
        for (i = 0; i < n; i++)
            d[i] = b->z[i] - a->z[i];
        d[n] = b->omega - a->omega;
        *dist = norm2(n + 1, d);
        return SSI_SUCCESS;
    }
    return SSI_ESTEP;
}

/* The next step after an accepted one of length ds: grow when the
 * corrector was fast and the curve straight, shrink when either was slow
 * or sharp (peaks, folds, the yield kink). */
static void next_step(ssi_pac *c, ssi_real ds, int iters, ssi_real cosang,
                      const ssi_pac_pt *b)
{
    /* ds_max is relative to the solution's size: the arclength is measured
     * in z, whose scale grows with the amplitude (A ~ 1e2 at alpha = 0,
     * large G_a), while domega_max keeps Omega resolved. */
    ssi_real zs = ssi_maxabs(c->n, b->z), cap = c->o.ds_max;

    if (iters <= c->o.fast_iter && cosang >= c->o.cos_grow)
        c->ds = ds * c->o.grow;
    else if (iters > c->o.fast_iter + 2 ||
             cosang < SSI_C(0.5) * (c->o.cos_grow + c->o.cos_min))
        c->ds = ds * c->o.shrink;
    else
        c->ds = ds;
    if (zs > SSI_C(1.0))
        cap *= zs;
    if (c->ds > cap)
        c->ds = cap;
    if (c->ds < c->o.ds_min)
        c->ds = c->o.ds_min;
}

int ssi_pac_step(ssi_pac *c)
{
    const ssi_pac_pt *a;
    ssi_pac_pt *b;
    ssi_real ds, cosang = SSI_C(1.0);
    int i, n, rc, iters = 0, tries;

    if (c == 0)
        return SSI_EBADPARAM;
    rc = ssi_pac_test(c);
    if (rc != SSI_CONTINUE)
        return rc == SSI_SUCCESS ? SSI_EBADPARAM : rc;
    n = c->n;
    a = &c->last;
    b = &c->pb;
    pack(n, a, c->ua);
    ds = c->ds;
    if (c->o.domega_max > SSI_C(0.0) &&
        SSI_FABS(a->t[n]) * ds > c->o.domega_max)
        ds = c->o.domega_max / SSI_FABS(a->t[n]);
    if (ds < c->o.ds_min)
        ds = c->o.ds_min;

    for (tries = 0;; tries++) {
        for (i = 0; i <= n; i++)
            c->up[i] = c->ua[i] + ds * a->t[i];
        /* A corrector moving further than the step suggests a jump to
         * another branch, except across a corner, where the hyperplane meets
         * the far piece at ds / cos(corner angle): allow 10 ds_corner. */
        rc = settle(c, a->t, a->t,
                    ds > SSI_C(10.0) * c->o.ds_corner
                        ? ds : SSI_C(10.0) * c->o.ds_corner, b);
        if (rc == SSI_SUCCESS) {
            iters = b->iters;
            cosang = dot(n + 1, a->t, b->t);
            /* Turned too far within one step: the step may have jumped
             * across a sharp peak or to another branch. */
            if (cosang < c->o.cos_min && ds > c->o.ds_corner)
                rc = SSI_ENOPROG;
        }
        if (rc == SSI_SUCCESS)
            break;
        c->nretries++;
        ds *= c->o.shrink;
        if (ds < c->o.ds_min || tries >= c->o.max_retries) {
            if (kink_hop(c, a, &ds) != SSI_SUCCESS)
                return SSI_ESTEP;
            cosang = dot(n + 1, a->t, b->t);
            iters = c->o.fast_iter + 1;   /* keep the next step cautious */
            break;
        }
    }
    b->s = a->s + ds;
    b->kind = SSI_CONT_REGULAR;
    b->branch = a->branch;
    next_step(c, ds, iters, cosang, b);

    if ((b->t[n] > SSI_C(0.0) ? 1 : -1) != c->omega_dir &&
        b->t[n] != SSI_C(0.0)) {
        locate_fold(c, a, b, ds);
        if (outside(c, c->pf.omega)) {
            rc = end_point(c, a, &c->pf);
            if (rc != SSI_SUCCESS)
                return rc;
            c->done = 1;
        } else {
            ssi_pac_pt_copy(n, &c->out, &c->pf);
            c->nfolds++;
            c->omega_dir = -c->omega_dir;
            /* the next step starts from the fold, on the new branch */
            ssi_pac_pt_copy(n, &c->last, &c->pf);
            c->last.branch = c->nfolds;
            c->npoints++;
            return SSI_SUCCESS;
        }
    } else if (outside(c, b->omega)) {
        rc = end_point(c, a, b);
        if (rc != SSI_SUCCESS)
            return rc;
        c->done = 1;
    } else {
        ssi_pac_pt_copy(n, &c->out, b);
    }
    ssi_pac_pt_copy(n, &c->last, &c->out);
    c->npoints++;
    return SSI_SUCCESS;
}
