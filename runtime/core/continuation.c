/*
 * ssi core: pseudo-arclength continuation (INIT / STEP / TEST) of
 * F(z, Omega) = 0 for any ssi_model, using its analytic J and dF/dOmega,
 * with fold location and Routh-Hurwitz stability of the slow flow.
 */
#include <float.h>
#include "ssi_continuation.h"
#include "ssi_internal.h"

#ifdef SSI_SINGLE
#define SSI_EPS FLT_EPSILON
#define SSI_BIG FLT_MAX
#else
#define SSI_EPS DBL_EPSILON
#define SSI_BIG DBL_MAX
#endif

#define NU SSI_CONT_NU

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

/* ---- stability ---------------------------------------------------------- */

int ssi_charpoly(int n, const ssi_real *A, ssi_real *c)
{
    ssi_real M[SSI_NZ_MAX * SSI_NZ_MAX], AM[SSI_NZ_MAX * SSI_NZ_MAX], tr;
    int i, j, k, l;

    if (n < 1 || n > SSI_NZ_MAX || A == 0 || c == 0)
        return SSI_EBADPARAM;
    /* Faddeev-LeVerrier: M_1 = I, c_(n-1) = -tr A; then
     * M_k = A M_(k-1) + c_(n-k+1) I and c_(n-k) = -tr(A M_k)/k. */
    for (i = 0; i < n * n; i++)
        M[i] = SSI_C(0.0);
    for (i = 0; i < n; i++)
        M[i * n + i] = SSI_C(1.0);
    tr = SSI_C(0.0);
    for (i = 0; i < n; i++)
        tr += A[i * n + i];
    c[0] = -tr;
    for (k = 2; k <= n; k++) {
        for (i = 0; i < n; i++)
            for (j = 0; j < n; j++) {
                ssi_real s = SSI_C(0.0);
                for (l = 0; l < n; l++)
                    s += A[i * n + l] * M[l * n + j];
                AM[i * n + j] = s;
            }
        for (i = 0; i < n * n; i++)
            M[i] = AM[i];
        for (i = 0; i < n; i++)
            M[i * n + i] += c[k - 2];
        tr = SSI_C(0.0);
        for (i = 0; i < n; i++)
            for (l = 0; l < n; l++)
                tr += A[i * n + l] * M[l * n + i];
        c[k - 1] = -tr / (ssi_real)k;
    }
    return SSI_SUCCESS;
}

int ssi_hurwitz_stable(int n, const ssi_real *c)
{
    ssi_real H[SSI_NZ_MAX * SSI_NZ_MAX];
    int i, j, k, idx;

    if (n < 1 || n > SSI_NZ_MAX || c == 0)
        return 0;
    /* Hurwitz matrix H_ij = a_(2j-i) (1-based) of a_0 = 1, a_k = c[k-1];
     * stable iff every leading principal minor is positive, i.e. iff every
     * pivot of Gaussian elimination without row exchanges is positive
     * (pivot_k = Delta_k / Delta_(k-1)). */
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            idx = 2 * (j + 1) - (i + 1);
            if (idx == 0)
                H[i * n + j] = SSI_C(1.0);
            else if (idx < 0 || idx > n)
                H[i * n + j] = SSI_C(0.0);
            else
                H[i * n + j] = c[idx - 1];
        }
    if (!ssi_all_finite(n * n, H))
        return 0;
    for (k = 0; k < n; k++) {
        ssi_real piv = H[k * n + k];
        if (!(piv > SSI_C(0.0)))
            return 0;
        for (i = k + 1; i < n; i++) {
            ssi_real l = H[i * n + k] / piv;
            for (j = k; j < n; j++)
                H[i * n + j] -= l * H[k * n + j];
        }
    }
    return 1;
}

int ssi_slow_flow_matrix(int nz, ssi_real omega, const ssi_real *J,
                         ssi_real *S)
{
    ssi_real f;
    int k, j;

    if (J == 0 || S == 0 || nz < 2 || nz > SSI_NZ_MAX || (nz % 2) != 0 ||
        !(omega > SSI_C(0.0)) || !ssi_all_finite(nz * nz, J))
        return SSI_EBADPARAM;
    f = SSI_C(1.0) / (SSI_C(2.0) * omega);
    /* S = (1/(2 Omega)) R J, R = blockdiag([[0,-1],[1,0]]): from
     * X' = i E/(2 Omega), Xr' = -Im E/(2 Omega), Xi' = Re E/(2 Omega). */
    for (k = 0; k < nz; k += 2)
        for (j = 0; j < nz; j++) {
            S[k * nz + j] = -f * J[(k + 1) * nz + j];
            S[(k + 1) * nz + j] = f * J[k * nz + j];
        }
    return SSI_SUCCESS;
}

int ssi_slow_flow_stable(int nz, ssi_real omega, const ssi_real *J)
{
    ssi_real S[SSI_NZ_MAX * SSI_NZ_MAX], c[SSI_NZ_MAX];

    if (ssi_slow_flow_matrix(nz, omega, J, S) != SSI_SUCCESS ||
        ssi_charpoly(nz, S, c) != SSI_SUCCESS || !ssi_all_finite(nz, c))
        return -1;
    return ssi_hurwitz_stable(nz, c);
}

/* ---- corrector and tangent ---------------------------------------------- */

/* F, J, dF/dOmega at u = (z, Omega). */
static int eval(const ssi_model *m, const ssi_real *p, int n,
                const ssi_real *u, ssi_real *F, ssi_real *J, ssi_real *dF)
{
    if (!(u[n] > SSI_C(0.0)) || !ssi_all_finite(n + 1, u))
        return SSI_ENONFINITE;
    m->residual(u[n], u, p, F, J, dF);
    if (!ssi_all_finite(n, F) || (J != 0 && !ssi_all_finite(n * n, J)) ||
        (dF != 0 && !ssi_all_finite(n, dF)))
        return SSI_ENONFINITE;
    return SSI_SUCCESS;
}

/* Unit tangent t with [J dF; tref^T] t = e_n, normalised: J t_z + dF t_O
 * = 0 and tref . t > 0. */
static int tangent(int n, const ssi_real *J, const ssi_real *dF,
                   const ssi_real *tref, ssi_real *t)
{
    ssi_real a[NU * NU], nrm;
    int i, j, rc, N = n + 1;

    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++)
            a[i * N + j] = J[i * n + j];
        a[i * N + n] = dF[i];
        t[i] = SSI_C(0.0);
    }
    for (j = 0; j < N; j++)
        a[n * N + j] = tref[j];
    t[n] = SSI_C(1.0);
    rc = ssi_lu_solve(N, a, t);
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
 * Newton on G(u) = [F(u); nv . (u - up)] from u = up: the hyperplane
 * through the predictor normal to nv (pseudo-arclength, Keller) or, with
 * nv = e_Omega, the fixed-Omega solve.  On success J, dF are at the
 * solution.  maxdist bounds |u - up| (a corrector that wanders further has
 * probably jumped to another branch).
 */
static int corrector(const ssi_model *m, const ssi_real *p,
                     const ssi_cont_opts *o, int n, const ssi_real *up,
                     const ssi_real *nv, ssi_real maxdist, ssi_real *u,
                     ssi_real *J, ssi_real *dF, ssi_real *fnorm, int *iters)
{
    ssi_real F[SSI_NZ_MAX], a[NU * NU], b[NU], d[NU], f0 = SSI_C(0.0);
    int i, j, k, rc, N = n + 1;

    for (i = 0; i < N; i++)
        u[i] = up[i];
    *iters = 0;
    for (k = 0; k <= o->max_iter; k++) {
        rc = eval(m, p, n, u, F, J, dF);
        if (rc != SSI_SUCCESS)
            return rc;
        *fnorm = ssi_maxabs(n, F);
        if (*fnorm <= o->ftol)
            return SSI_SUCCESS;
        /* Stalled below the rounding level of the terms (a step that did
         * not halve max|F|): as converged as the arithmetic allows, at any
         * scale of the forcing (see ssi_newton_test). */
        if (k > 0 && *fnorm > SSI_C(0.5) * f0 &&
            *fnorm <= ssi_fround(n, u, F, J))
            return SSI_SUCCESS;
        f0 = *fnorm;
        if (k == o->max_iter)
            break;
        for (i = 0; i < n; i++) {
            for (j = 0; j < n; j++)
                a[i * N + j] = J[i * n + j];
            a[i * N + n] = dF[i];
            b[i] = -F[i];
        }
        for (j = 0; j < N; j++) {
            a[n * N + j] = nv[j];
            d[j] = u[j] - up[j];
        }
        b[n] = -dot(N, nv, d);
        rc = ssi_lu_solve(N, a, b);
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

static void pack(int n, const ssi_cont_point *pt, ssi_real *u)
{
    int i;

    for (i = 0; i < n; i++)
        u[i] = pt->z[i];
    u[n] = pt->omega;
}

/* Fill a point from u and the J, dF there; the tangent is oriented by tref. */
static int make_point(int n, const ssi_real *u, const ssi_real *J,
                      const ssi_real *dF, const ssi_real *tref,
                      ssi_real fnorm, int iters, ssi_cont_point *pt)
{
    int i, rc;

    for (i = 0; i < SSI_NZ_MAX; i++)
        pt->z[i] = i < n ? u[i] : SSI_C(0.0);
    for (i = 0; i < NU; i++)
        pt->t[i] = SSI_C(0.0);
    pt->omega = u[n];
    pt->fnorm = fnorm;
    pt->iters = iters;
    rc = tangent(n, J, dF, tref, pt->t);
    if (rc != SSI_SUCCESS)
        return rc;
    pt->stable = ssi_slow_flow_stable(n, u[n], J);
    return SSI_SUCCESS;
}

static int check_model(const ssi_model *m, const ssi_real *p)
{
    if (m == 0 || m->residual == 0 || m->nz < 1 || m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (p == 0)
        return SSI_EBADPARAM;
    return SSI_SUCCESS;
}

static int check_opts(const ssi_cont_opts *o)
{
    if (o == 0 || !(o->omega_min > SSI_C(0.0)) ||
        !(o->omega_max > o->omega_min) || !isfinite(o->omega_max) ||
        !(o->ds_min > SSI_C(0.0)) || !(o->ds_max >= o->ds_min) ||
        !(o->ds0 >= o->ds_min) || !isfinite(o->ds_max) ||
        !(o->domega_max >= SSI_C(0.0)) || !(o->ftol > SSI_C(0.0)) ||
        o->max_iter < 1 || o->max_iter > 1000 || o->max_points < 1 ||
        o->max_retries < 0 || o->max_retries > 1000 ||
        !(o->grow >= SSI_C(1.0)) || !(o->shrink > SSI_C(0.0)) ||
        !(o->shrink < SSI_C(1.0)) || !(o->cos_min < SSI_C(1.0)) ||
        !(o->ds_corner >= SSI_C(0.0)) ||
        !(o->fold_tol > SSI_C(0.0)) || o->max_locate < 1 ||
        o->max_locate > 1000)
        return SSI_EBADPARAM;
    return SSI_SUCCESS;
}

int ssi_cont_point_fixed(const ssi_model *m, const ssi_real *p,
                         const ssi_cont_opts *o, ssi_real omega,
                         const ssi_real *z, int direction,
                         ssi_cont_point *out)
{
    ssi_real up[NU], nv[NU], u[NU], J[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real dF[SSI_NZ_MAX], fnorm = SSI_C(0.0);
    int i, n, rc, iters = 0;

    rc = check_model(m, p);
    if (rc != SSI_SUCCESS)
        return rc;
    if (o == 0 || z == 0 || out == 0 || !(o->ftol > SSI_C(0.0)) ||
        o->max_iter < 1)
        return SSI_EBADPARAM;
    n = m->nz;
    for (i = 0; i < n; i++) {
        up[i] = z[i];
        nv[i] = SSI_C(0.0);
    }
    up[n] = omega;
    nv[n] = direction < 0 ? -SSI_C(1.0) : SSI_C(1.0);
    rc = corrector(m, p, o, n, up, nv, SSI_BIG, u, J, dF, &fnorm, &iters);
    if (rc != SSI_SUCCESS)
        return rc;
    rc = make_point(n, u, J, dF, nv, fnorm, iters, out);
    if (rc != SSI_SUCCESS)
        return rc;
    out->s = SSI_C(0.0);
    out->kind = SSI_CONT_REGULAR;
    out->branch = 0;
    return SSI_SUCCESS;
}

int ssi_cont_init(ssi_cont *c, const ssi_model *m, const ssi_real *p,
                  const ssi_cont_opts *o, ssi_real omega0, const ssi_real *z0,
                  int direction, ssi_cont_point *first)
{
    int rc;

    if (c == 0)
        return SSI_EBADPARAM;
    rc = check_model(m, p);
    if (rc != SSI_SUCCESS)
        return rc;
    rc = check_opts(o);
    if (rc != SSI_SUCCESS)
        return rc;
    if (z0 == 0 || !(omega0 >= o->omega_min) || !(omega0 <= o->omega_max))
        return SSI_EBADPARAM;
    c->m = m;
    c->p = p;
    c->o = *o;
    c->n = m->nz;
    c->ds = o->ds0 < o->ds_max ? o->ds0 : o->ds_max;
    c->npoints = 0;
    c->nfolds = 0;
    c->nretries = 0;
    c->done = 0;
    c->omega_dir = direction < 0 ? -1 : 1;
    rc = ssi_cont_point_fixed(m, p, o, omega0, z0, c->omega_dir, &c->last);
    if (rc != SSI_SUCCESS)
        return rc;
    c->last.kind = SSI_CONT_START;
    c->last.s = SSI_C(0.0);
    c->last.branch = 0;
    c->npoints = 1;
    if (first != 0)
        *first = c->last;
    return SSI_SUCCESS;
}

int ssi_cont_point_at(const ssi_cont *c, const ssi_cont_point *a, ssi_real s,
                      ssi_cont_point *out)
{
    ssi_real ua[NU], up[NU], u[NU], J[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real dF[SSI_NZ_MAX], fnorm = SSI_C(0.0);
    int i, n, rc, iters = 0;

    if (c == 0 || a == 0 || out == 0 || !isfinite(s))
        return SSI_EBADPARAM;
    n = c->n;
    pack(n, a, ua);
    for (i = 0; i <= n; i++)
        up[i] = ua[i] + s * a->t[i];
    rc = corrector(c->m, c->p, &c->o, n, up, a->t, SSI_BIG, u, J, dF, &fnorm,
                   &iters);
    if (rc != SSI_SUCCESS)
        return rc;
    rc = make_point(n, u, J, dF, a->t, fnorm, iters, out);
    if (rc != SSI_SUCCESS)
        return rc;
    out->s = a->s + s;
    out->kind = SSI_CONT_REGULAR;
    out->branch = a->branch;
    return SSI_SUCCESS;
}

/*
 * The fold between a (dOmega/ds of sign dir) and b (opposite sign), b at
 * offset sb along a's tangent: Illinois (modified regula falsi) on
 * g(s) = dOmega/ds at point_at(a, s), bracketed in [0, sb].  On a failed
 * evaluation the best bracket end is returned, so detection never fails.
 */
static void locate_fold(const ssi_cont *c, const ssi_cont_point *a,
                        const ssi_cont_point *b, ssi_real sb,
                        ssi_cont_point *fold)
{
    const int n = c->n;
    ssi_cont_point lo = *a, hi = *b, trial;
    ssi_real slo = SSI_C(0.0), shi = sb, glo = a->t[n], ghi = b->t[n];
    ssi_real s, g;
    int k, side = 0;

    for (k = 0; k < c->o.max_locate; k++) {
        if (SSI_FABS(glo) <= c->o.fold_tol || SSI_FABS(ghi) <= c->o.fold_tol)
            break;
        if (shi - slo <= SSI_C(4.0) * SSI_EPS * (SSI_C(1.0) + SSI_FABS(shi)))
            break;
        s = shi - ghi * (shi - slo) / (ghi - glo);
        if (!(s > slo && s < shi))
            s = SSI_C(0.5) * (slo + shi);
        if (ssi_cont_point_at(c, a, s, &trial) != SSI_SUCCESS)
            break;
        g = trial.t[n];
        if ((g > SSI_C(0.0)) == (glo > SSI_C(0.0))) {
            slo = s;
            glo = g;
            lo = trial;
            if (side == -1)
                ghi *= SSI_C(0.5);
            side = -1;
        } else {
            shi = s;
            ghi = g;
            hi = trial;
            if (side == 1)
                glo *= SSI_C(0.5);
            side = 1;
        }
    }
    /* glo/ghi may have been halved by Illinois: compare true values. */
    *fold = SSI_FABS(lo.t[n]) <= SSI_FABS(hi.t[n]) ? lo : hi;
    fold->kind = SSI_CONT_FOLD;
    fold->branch = a->branch;
}

int ssi_cont_test(const ssi_cont *c)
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
static int outside(const ssi_cont *c, ssi_real omega)
{
    return omega > c->o.omega_max || omega < c->o.omega_min;
}

/* END point at the boundary crossed between a (inside) and b (outside):
 * the fixed-Omega corrector from the linear interpolant. */
static int end_point(ssi_cont *c, const ssi_cont_point *a,
                     const ssi_cont_point *b, ssi_cont_point *out)
{
    const int n = c->n;
    ssi_real wb = b->omega > c->o.omega_max ? c->o.omega_max : c->o.omega_min;
    ssi_real th, z[SSI_NZ_MAX], up[NU], nv[NU], u[NU];
    ssi_real J[SSI_NZ_MAX * SSI_NZ_MAX], dF[SSI_NZ_MAX], fnorm = SSI_C(0.0);
    int i, rc, iters = 0;

    th = (b->omega != a->omega) ? (wb - a->omega) / (b->omega - a->omega)
                                : SSI_C(1.0);
    if (!(th >= SSI_C(0.0)))
        th = SSI_C(0.0);
    if (th > SSI_C(1.0))
        th = SSI_C(1.0);
    for (i = 0; i < n; i++) {
        z[i] = a->z[i] + th * (b->z[i] - a->z[i]);
        up[i] = z[i];
        nv[i] = SSI_C(0.0);
    }
    up[n] = wb;
    nv[n] = SSI_C(1.0);
    rc = corrector(c->m, c->p, &c->o, n, up, nv, SSI_BIG, u, J, dF, &fnorm,
                   &iters);
    if (rc != SSI_SUCCESS)
        return rc;
    rc = make_point(n, u, J, dF, a->t, fnorm, iters, out);
    if (rc != SSI_SUCCESS)
        return rc;
    out->s = a->s + th * (b->s - a->s);
    out->kind = SSI_CONT_END;
    out->branch = a->branch;
    return SSI_SUCCESS;
}

/* Across the yield kink (|delta| = 1, where the quadrature part of the
 * describing function has a corner) the arclength corrector can fail at
 * every step size: the tangent of one piece points off the other.  A
 * fixed-Omega Newton solve just beyond the corner, started from the
 * tangent's prediction, still converges (the residual is piecewise smooth,
 * so Newton is semismooth there).  Tries a few small Omega steps; accepts a
 * point only if it lies close to the prediction, so that it cannot jump to
 * another branch.  *dist receives the arclength covered. */
static int kink_hop(const ssi_cont *c, const ssi_cont_point *a,
                    ssi_cont_point *b, ssi_real *dist)
{
    static const ssi_real hs[4] = {SSI_C(1e-7), SSI_C(1e-6), SSI_C(1e-5),
                                   SSI_C(1e-4)};
    ssi_real zp[SSI_NZ_MAX] = {SSI_C(0.0)}, d[NU], scale;
    int i, k, n = c->n, rc;

    if (SSI_FABS(a->t[n]) < SSI_C(1e-3))
        return SSI_ENOPROG;   /* near a fold: not a kink crossing */
    scale = SSI_C(1.0) + ssi_maxabs(n, a->z);
    for (k = 0; k < 4; k++) {
        ssi_real h = hs[k] * (SSI_C(1.0) + SSI_FABS(a->omega));
        ssi_real dw = (ssi_real)c->omega_dir * h, dsp = dw / a->t[n];
        for (i = 0; i < n; i++)
            zp[i] = a->z[i] + dsp * a->t[i];
        rc = ssi_cont_point_fixed(c->m, c->p, &c->o, a->omega + dw, zp,
                                  c->omega_dir, b);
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

int ssi_cont_step(ssi_cont *c, ssi_cont_point *out)
{
    const ssi_cont_point *a;
    ssi_cont_point b, f;
    ssi_real ua[NU], up[NU], u[NU], J[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real dF[SSI_NZ_MAX], fnorm = SSI_C(0.0), ds, cosang = SSI_C(1.0);
    int i, n, rc, iters = 0, tries;

    if (c == 0 || out == 0)
        return SSI_EBADPARAM;
    rc = ssi_cont_test(c);
    if (rc != SSI_CONTINUE)
        return rc == SSI_SUCCESS ? SSI_EBADPARAM : rc;
    n = c->n;
    a = &c->last;
    pack(n, a, ua);
    ds = c->ds;
    if (c->o.domega_max > SSI_C(0.0) &&
        SSI_FABS(a->t[n]) * ds > c->o.domega_max)
        ds = c->o.domega_max / SSI_FABS(a->t[n]);
    if (ds < c->o.ds_min)
        ds = c->o.ds_min;

    for (tries = 0;; tries++) {
        for (i = 0; i <= n; i++)
            up[i] = ua[i] + ds * a->t[i];
        /* A corrector moving further than the step suggests a jump to
         * another branch, except across a corner, where the hyperplane meets
         * the far piece at ds / cos(corner angle): allow 10 ds_corner. */
        rc = corrector(c->m, c->p, &c->o, n, up, a->t,
                       ds > SSI_C(10.0) * c->o.ds_corner
                           ? ds : SSI_C(10.0) * c->o.ds_corner,
                       u, J, dF, &fnorm, &iters);
        if (rc == SSI_SUCCESS)
            rc = make_point(n, u, J, dF, a->t, fnorm, iters, &b);
        if (rc == SSI_SUCCESS) {
            cosang = dot(n + 1, a->t, b.t);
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
            if (kink_hop(c, a, &b, &ds) != SSI_SUCCESS)
                return SSI_ESTEP;
            cosang = dot(n + 1, a->t, b.t);
            iters = c->o.fast_iter + 1;   /* keep the next step cautious */
            break;
        }
    }
    b.s = a->s + ds;
    b.kind = SSI_CONT_REGULAR;
    b.branch = a->branch;

    /* Next step: grow when the corrector was fast and the curve straight,
     * shrink when either was slow or sharp (peaks, folds, the yield kink). */
    if (iters <= c->o.fast_iter && cosang >= c->o.cos_grow)
        c->ds = ds * c->o.grow;
    else if (iters > c->o.fast_iter + 2 ||
             cosang < SSI_C(0.5) * (c->o.cos_grow + c->o.cos_min))
        c->ds = ds * c->o.shrink;
    else
        c->ds = ds;
    {
        /* ds_max is relative to the solution's size: the arclength is
         * measured in z, whose scale grows with the amplitude (A ~ 1e2 at
         * alpha = 0, large G_a), while domega_max keeps Omega resolved. */
        ssi_real zs = ssi_maxabs(n, b.z), cap = c->o.ds_max;
        if (zs > SSI_C(1.0))
            cap *= zs;
        if (c->ds > cap)
            c->ds = cap;
    }
    if (c->ds < c->o.ds_min)
        c->ds = c->o.ds_min;

    if ((b.t[n] > SSI_C(0.0) ? 1 : -1) != c->omega_dir &&
        b.t[n] != SSI_C(0.0)) {
        locate_fold(c, a, &b, ds, &f);
        if (outside(c, f.omega)) {
            rc = end_point(c, a, &f, out);
            if (rc != SSI_SUCCESS)
                return rc;
            c->done = 1;
        } else {
            *out = f;
            c->nfolds++;
            c->omega_dir = -c->omega_dir;
            /* Force the fold's tangent onto the new branch's side so the
             * next predictor leaves the fold in the right direction. */
            c->last = f;
            c->last.branch = c->nfolds;
            c->npoints++;
            return SSI_SUCCESS;
        }
    } else if (outside(c, b.omega)) {
        rc = end_point(c, a, &b, out);
        if (rc != SSI_SUCCESS)
            return rc;
        c->done = 1;
    } else {
        *out = b;
    }
    c->last = *out;
    c->npoints++;
    return SSI_SUCCESS;
}

int ssi_cont_run(ssi_cont *c, ssi_cont_point *buf, int cap, int *count,
                 ssi_cont_callback cb, void *user)
{
    ssi_cont_point pt;
    int k = 0, rc, guard;

    if (count != 0)
        *count = 0;
    if (c == 0 || c->npoints < 1)
        return SSI_EBADPARAM;
    pt = c->last;
    /* Bounded: one iteration per emitted point, at most max_points. */
    for (guard = 0; guard <= c->o.max_points; guard++) {
        if (buf != 0 && k < cap)
            buf[k] = pt;
        k++;
        if (count != 0)
            *count = k;
        if (cb != 0 && cb(&pt, user) != 0)
            return SSI_CONTINUE;
        rc = ssi_cont_test(c);
        if (rc != SSI_CONTINUE)
            return rc;
        rc = ssi_cont_step(c, &pt);
        if (rc != SSI_SUCCESS)
            return rc;
    }
    return SSI_EMAXITER;
}
