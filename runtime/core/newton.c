/*
 * ssi core: dense LU with partial pivoting and the damped Newton solver
 * (INIT / ITERATE / TEST) for the steady-state residual at fixed omega;
 * ssi_newton_solve and, for sweeps, ssi_newton_resolve around them: a
 * start that meets the tolerance returns on its first evaluation, a last
 * step the measured curvature expects to converge is checked by F alone,
 * and the convergence test holds at any scale of the forcing.
 */
#include "ssi_core.h"
#include "ssi_internal.h"

/* Armijo constant and the backtracking limit of the line search. */
#define SSI_ARMIJO SSI_C(1e-4)
#define SSI_MAX_HALVINGS 40

/* Rounding level of F: this many eps times the largest row sum of the
 * residual's terms (an evaluation of ~20 terms rounds to a few eps of the
 * largest; 64 leaves a margin).  A solve whose residual is below it and
 * stops shrinking has converged as far as the arithmetic allows, e.g. at
 * G_a = 1e6 where the terms are ~1e7 and ftol = 1e-10 is below rounding.
 * "Stops shrinking": a full step that does not halve max|F|, while Newton
 * near a root reduces it quadratically. */
#define SSI_FROUND_K SSI_C(64.0)

/* The last step of ssi_newton_solve/resolve: when kappa |dz|^2, the
 * remainder of the quadratic model measured on an earlier full step (at
 * most SSI_STEP_REL max|z| long, on the smooth piece of ssi_newton_regime),
 * is below the tolerance, the step is checked by evaluating F alone, not
 * F and J; success is declared only on that evaluated residual.  kappa is
 * re-measured at least every SSI_KAPPA_MAX_AGE solves of a sweep. */
#define SSI_STEP_REL SSI_C(1e-3)
#define SSI_KAPPA_MAX_AGE 16

static int ssi_lu_solve4(const ssi_real *a, ssi_real *b);

/* The elimination for any n (the 4 x 4 case has ssi_lu_solve4); rdiag[n]
 * is scratch. */
/* ssi_internal.h: the elimination and back substitution behind
 * ssi_lu_solve_w, shared with the factored LU of runtime/core/hb_lu.c. */
int ssi_lu_eliminate(int n, ssi_real *a, ssi_real *b, int *piv, ssi_real *rdiag)
{
    ssi_real amax = SSI_C(0.0), t;
    int i;

    if (!ssi_all_finite(n * n, a) || (b != 0 && !ssi_all_finite(n, b)))
        return SSI_ENONFINITE;
    for (i = 0; i < n * n; i++) {
        t = SSI_FABS(a[i]);
        amax = t > amax ? t : amax;
    }
    return ssi_lu_eliminate_scaled(n, a, b, piv, rdiag, amax);
}

int ssi_lu_eliminate_scaled(int n, ssi_real *a, ssi_real *b, int *piv, ssi_real *rdiag,
                            ssi_real amax)
{
    ssi_real tol, r;
    int i, j, k, p;

    /* Relative to the original matrix, so a badly scaled but regular system
     * is not rejected while rank loss to rounding is. */
    tol = (ssi_real)n * SSI_EPS * amax;

    for (k = 0; k < n; k++) {
        if (!ssi_lu_pivot(n, a, b, k, tol, &p))
            return SSI_ESINGULAR;
        if (piv != 0)
            piv[k] = p;
        /* One division per pivot, not one per eliminated entry. */
        r = SSI_C(1.0) / a[k * n + k];
        rdiag[k] = r;
        /* distinct rows: restrict lets the update vectorise */
        for (i = k + 1; i < n; i++) {
            ssi_real *restrict ai = a + (ptrdiff_t)i * n;
            const ssi_real *restrict ak = a + (ptrdiff_t)k * n;
            const ssi_real l = ai[k] * r;

            ai[k] = l;
            for (j = k + 1; j < n; j++)
                ai[j] -= l * ak[j];
            if (b != 0)
                b[i] -= l * b[k];
        }
    }
    return SSI_SUCCESS;
}

int ssi_lu_back(int n, const ssi_real *a, const ssi_real *rdiag, ssi_real *b)
{
    ssi_real t;
    int i, j;

    for (i = n - 1; i >= 0; i--) {
        t = b[i];
        for (j = i + 1; j < n; j++)
            t -= a[i * n + j] * b[j];
        b[i] = t * rdiag[i];
        /* a finite but badly scaled matrix can still overflow here */
        if (!isfinite(b[i]))
            return SSI_ENONFINITE;
    }
    return SSI_SUCCESS;
}

int ssi_lu_solve_w(int n, ssi_real *a, ssi_real *b, ssi_real *rdiag)
{
    int st;

    if (n < 1 || a == 0 || b == 0 || rdiag == 0)
        return SSI_EBADPARAM;
    st = ssi_lu_eliminate(n, a, b, 0, rdiag);
    return st != SSI_SUCCESS ? st : ssi_lu_back(n, a, rdiag, b);
}

int ssi_lu_solve(int n, ssi_real *a, ssi_real *b)
{
    if (n < 1 || n > SSI_NZ_MAX + 1 || a == 0 || b == 0)
        return SSI_EBADPARAM;
    if (n == 4) {
        if (!ssi_all_finite(16, a) || !ssi_all_finite(4, b))
            return SSI_ENONFINITE;
        return ssi_lu_solve4(a, b);
    }
    {
        ssi_real rdiag[SSI_NZ_MAX + 1];

        return ssi_lu_solve_w(n, a, b, rdiag);
    }
}

/* v_i * 0 is 0 for a finite v_i and NaN for an infinite or NaN one, so the
 * sum below is 0 exactly when every entry is finite: no branch per entry
 * (Newton checks 24 entries per evaluation). */
static inline int ssi_finite(int n, const ssi_real *v)
{
    ssi_real s0 = SSI_C(0.0);
    int i;

    for (i = 0; i < n; i++)
        s0 += v[i] * SSI_C(0.0);
    return s0 == SSI_C(0.0);
}

int ssi_all_finite(int n, const ssi_real *v)
{
    return ssi_finite(n, v);
}

/* The 4 x 4 case of Newton's direction: rows of the augmented matrix
 * [a | b] are addressed through pointers, so a pivot swaps two pointers,
 * and each elimination stage is its own call with a constant k, so that
 * the compiler unrolls it completely.  a, b finite (the caller checks
 * every evaluation); the same pivot rule, tolerance and arithmetic as
 * ssi_lu_solve_n, hence the same result. */
static inline int ssi_lu4_pivot(ssi_real **R, int k, ssi_real tol,
                                ssi_real *rdiag)
{
    ssi_real *t;
    int i, piv = k;

    for (i = k + 1; i < 4; i++)
        if (SSI_FABS(R[i][k]) > SSI_FABS(R[piv][k]))
            piv = i;
    t = R[piv];
    R[piv] = R[k];
    R[k] = t;
    if (!(SSI_FABS(t[k]) > tol))
        return SSI_ESINGULAR;
    rdiag[k] = SSI_C(1.0) / t[k];
    return SSI_SUCCESS;
}

static inline void ssi_lu4_elim(ssi_real **R, int k, ssi_real rd)
{
    ssi_real l;
    int i, j;

    for (i = k + 1; i < 4; i++) {
        l = R[i][k] * rd;
        for (j = k + 1; j < 5; j++)
            R[i][j] -= l * R[k][j];
    }
}

static int ssi_lu_solve4(const ssi_real *a, ssi_real *b)
{
    ssi_real r0[5], r1[5], r2[5], r3[5], rdiag[4];
    ssi_real *R[4], amax = SSI_C(0.0), tol, x;
    int i, j;

    R[0] = r0;
    R[1] = r1;
    R[2] = r2;
    R[3] = r3;
    for (i = 0; i < 4; i++) {
        for (j = 0; j < 4; j++) {
            x = a[i * 4 + j];
            R[i][j] = x;
            x = SSI_FABS(x);
            amax = x > amax ? x : amax;
        }
        R[i][4] = b[i];
    }
    tol = SSI_C(4.0) * SSI_EPS * amax;
    if (ssi_lu4_pivot(R, 0, tol, rdiag) != SSI_SUCCESS)
        return SSI_ESINGULAR;
    ssi_lu4_elim(R, 0, rdiag[0]);
    if (ssi_lu4_pivot(R, 1, tol, rdiag) != SSI_SUCCESS)
        return SSI_ESINGULAR;
    ssi_lu4_elim(R, 1, rdiag[1]);
    if (ssi_lu4_pivot(R, 2, tol, rdiag) != SSI_SUCCESS)
        return SSI_ESINGULAR;
    ssi_lu4_elim(R, 2, rdiag[2]);
    if (ssi_lu4_pivot(R, 3, tol, rdiag) != SSI_SUCCESS)
        return SSI_ESINGULAR;
    b[3] = R[3][4] * rdiag[3];
    b[2] = (R[2][4] - R[2][3] * b[3]) * rdiag[2];
    b[1] = (R[1][4] - R[1][2] * b[2] - R[1][3] * b[3]) * rdiag[1];
    b[0] = (R[0][4] - R[0][1] * b[1] - R[0][2] * b[2] - R[0][3] * b[3]) *
           rdiag[0];
    /* a finite but badly scaled matrix can still overflow here */
    return ssi_finite(4, b) ? SSI_SUCCESS : SSI_ENONFINITE;
}

ssi_real ssi_maxabs(int n, const ssi_real *v)
{
    ssi_real m = SSI_C(0.0), t;
    int i;

    for (i = 0; i < n; i++) {
        t = SSI_FABS(v[i]);
        if (t > m)
            m = t;
    }
    return m;
}

/* |F/scale|^2: the common scale keeps the merit function from overflowing
 * (float builds) without changing the comparison between trial points. */
static ssi_real ssi_merit(int n, const ssi_real *F, ssi_real scale)
{
    ssi_real s = SSI_C(0.0), t;
    int i;

    for (i = 0; i < n; i++) {
        t = F[i] / scale;
        s += t * t;
    }
    return s;
}

/* The sum bounds the size of the terms whose cancellation makes F. */
ssi_real ssi_fround(int n, const ssi_real *z, const ssi_real *F,
                    const ssi_real *J)
{
    ssi_real m = SSI_C(0.0), t;
    int i, j;

    for (i = 0; i < n; i++) {
        t = SSI_FABS(F[i]);
        for (j = 0; j < n; j++)
            t += SSI_FABS(J[i * n + j] * z[j]);
        if (t > m)
            m = t;
    }
    return SSI_FROUND_K * SSI_EPS * m;
}

/* Most elements whose yield corners the curvature memory tracks. */
#define SSI_NE_REGIME 8

/* A model's residual has corners where an element starts to yield,
 * Q_e = A_e^2 = 1 (for the paper, A3 = 1 or A4 = 1, eqs. (23a), (23b); the
 * describing function switches form there), read from the model's
 * generated kinematics.  A quadratic model measured on one side says
 * nothing about the other, and next to a corner the curvature grows like
 * (A - 1)^(-1/2).  So the step test needs to know which piece z is on:
 * bit k set when element k yields (Q_k >= 1).  Other models are smooth: 0. */
static int ssi_newton_regime(const ssi_newton *s, const ssi_real *z)
{
    ssi_real Q[SSI_NE_REGIME];
    int e, r = 0;

    if (s->m->kinematics == 0 || s->m->ne < 1 || s->m->ne > SSI_NE_REGIME)
        return 0;
    s->m->kinematics(z, s->p, 0, Q, 0);
    for (e = 0; e < s->m->ne; e++)
        if (Q[e] >= SSI_C(1.0))
            r |= 1 << e;
    return r;
}

/* A full step of size d from max|F| = f0 has just reached s->z, max|F| =
 * s->fnorm.  It measures kappa only in the asymptotic regime: a step small
 * against the unknowns (SSI_STEP_REL) that cut max|F| at least tenfold.
 * Far from the root the remainder is not quadratic (the describing
 * function's part of F is bounded), and kappa would be meaningless. */
static void ssi_newton_measured(ssi_newton *s, ssi_real f0, ssi_real d)
{
    ssi_real kappa;
    int regime;

    if (!(d > SSI_C(0.0)) || !(d <= SSI_STEP_REL * ssi_maxabs(s->n, s->z)) ||
        !(s->fnorm <= SSI_C(0.1) * f0)) {
        s->kappa = SSI_C(0.0);
        return;
    }
    kappa = s->fnorm / d / d;
    regime = ssi_newton_regime(s, s->z);
    /* One measurement sees the curvature along one step only: on the same
     * smooth piece, remember the earlier ones, halved per measurement. */
    if (s->kappa > SSI_C(0.0) && regime == s->regime &&
        SSI_C(0.5) * s->kappa > kappa)
        kappa = SSI_C(0.5) * s->kappa;
    s->kappa = kappa;
    s->kappa_age = 0;
    s->regime = regime;
}

/* F (and J when non-NULL) at z for the solve's fixed omega. */
static void ssi_newton_eval(const ssi_newton *s, const ssi_real *z,
                            ssi_real *F, ssi_real *J)
{
    if (s->have_sg)
        s->m->residual_sg(s->omega, s->sg, 0, z, s->p, F, J, 0);
    else
        s->m->residual(s->omega, z, s->p, F, J, 0);
}

int ssi_newton_init(ssi_newton *s, const ssi_model *m, const ssi_real *p,
                    ssi_real omega, const ssi_real *z0)
{
    int i, n;

    if (s == 0 || m == 0 || m->residual == 0 || m->nz < 1 ||
        m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (p == 0 || z0 == 0)
        return SSI_EBADPARAM;
    n = m->nz;
    s->m = m;
    s->p = p;
    s->omega = omega;
    s->n = n;
    s->iter = 0;
    for (i = 0; i < SSI_NZ_MAX; i++) {
        s->z[i] = i < n ? z0[i] : SSI_C(0.0);
        s->F[i] = SSI_C(0.0);
        s->dz[i] = SSI_C(0.0);
    }
    for (i = 0; i < SSI_NZ_MAX * SSI_NZ_MAX; i++)
        s->J[i] = SSI_C(0.0);
    if (!isfinite(omega) || !ssi_finite(n, s->z))
        return SSI_ENONFINITE;
    for (i = 0; i < SSI_NSIGMA_MAX; i++)
        s->sg[i] = SSI_C(0.0);
    /* omega is fixed for the whole solve: evaluate sigma once. */
    s->have_sg = m->residual_sg != 0 && m->sigma != 0 && m->nsigma > 0 &&
                 m->nsigma <= SSI_NSIGMA_MAX;
    if (s->have_sg)
        m->sigma(omega, p, s->sg, 0);
    s->kappa = SSI_C(0.0);
    s->kappa_age = 0;
    s->regime = 0;
    ssi_newton_eval(s, s->z, s->F, s->J);
    if (!ssi_finite(n, s->F) || !ssi_finite(n * n, s->J))
        return SSI_ENONFINITE;
    s->fnorm = ssi_maxabs(n, s->F);
    s->fround = SSI_C(0.0);
    s->stalled = 0;
    return SSI_SUCCESS;
}

/* After an accepted step from a residual of max|F| = f0: has the solve
 * stalled at the rounding level?  fround is computed only then. */
static void ssi_newton_check_stall(ssi_newton *s, ssi_real f0)
{
    s->stalled = 0;
    if (s->fnorm > SSI_C(0.5) * f0) {
        s->fround = ssi_fround(s->n, s->z, s->F, s->J);
        s->stalled = s->fnorm <= s->fround;
    }
}

/* The Newton direction dz = -J^-1 F at the current iterate. */
static int ssi_newton_direction(const ssi_newton *s, ssi_real *dz)
{
    ssi_real a[SSI_NZ_MAX * SSI_NZ_MAX];
    int i;

    /* Whole arrays (init fills them), so static analysis sees them set. */
    for (i = 0; i < SSI_NZ_MAX; i++)
        dz[i] = -s->F[i];
    /* F and J are finite (checked after every evaluation), and the back
     * substitution checks every entry of dz. */
    if (s->n == 4)
        return ssi_lu_solve4(s->J, dz);
    for (i = 0; i < SSI_NZ_MAX * SSI_NZ_MAX; i++)
        a[i] = s->J[i];
    return ssi_lu_solve(s->n, a, dz);
}

/* Backtracking along dz from the current iterate; F and J are current at
 * the accepted point afterwards.  A full step also measures kappa. */
static int ssi_newton_linesearch(ssi_newton *s, const ssi_real *dz)
{
    ssi_real zt[SSI_NZ_MAX], Ft[SSI_NZ_MAX];
    ssi_real Jt[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real scale, phi0, phit, lambda = SSI_C(1.0), d, f0 = s->fnorm;
    int i, k, n = s->n;

    scale = s->fnorm;
    phi0 = ssi_merit(n, s->F, scale);
    for (k = 0; k <= SSI_MAX_HALVINGS; k++) {
        /* Whole arrays: entries past n are 0 in z and dz. */
        for (i = 0; i < SSI_NZ_MAX; i++)
            zt[i] = s->z[i] + lambda * dz[i];
        /* The full step is nearly always accepted, and F with J costs
         * little more than F alone (they share sigma and the describing
         * function), so the first trial takes J too; backtracked trials
         * evaluate F only. */
        /* cppcheck-suppress legacyUninitvar ; Jt is an output buffer */
        ssi_newton_eval(s, zt, Ft, k == 0 ? Jt : 0);
        /* A non-finite trial value just means the step was too long. */
        if (ssi_finite(n, Ft)) {
            phit = ssi_merit(n, Ft, scale);
            if (phit <= (SSI_C(1.0) - SSI_ARMIJO * lambda) * phi0)
                break;
        }
        lambda *= SSI_C(0.5);
    }
    if (k > SSI_MAX_HALVINGS)
        return SSI_ENOPROG;

    /* A backtracked point pays for its Jacobian only once accepted. */
    for (i = 0; i < n; i++) {
        ssi_real step = zt[i] - s->z[i];
        s->z[i] = zt[i];
        s->dz[i] = step;
    }
    if (k == 0) {
        for (i = 0; i < n; i++)
            s->F[i] = Ft[i];
        for (i = 0; i < n * n; i++)
            s->J[i] = Jt[i];
    } else {
        ssi_newton_eval(s, s->z, s->F, s->J);
    }
    if (!ssi_finite(n, s->F) || !ssi_finite(n * n, s->J))
        return SSI_ENONFINITE;
    s->fnorm = ssi_maxabs(n, s->F);
    ssi_newton_check_stall(s, f0);
    /* After a full step F is the remainder of the linear model, so
     * |F|/|dz|^2 measures the curvature.  A backtracked step says the
     * model did not hold: forget kappa. */
    d = ssi_maxabs(n, dz);
    if (k == 0)
        ssi_newton_measured(s, f0, d);
    else
        s->kappa = SSI_C(0.0);
    s->iter++;
    return SSI_SUCCESS;
}

int ssi_newton_iterate(ssi_newton *s)
{
    ssi_real dz[SSI_NZ_MAX];
    int i, rc;

    if (s == 0 || s->m == 0 || s->m->residual == 0 || s->n < 1 ||
        s->n > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (s->fnorm == SSI_C(0.0)) {
        /* Exact root: nothing to improve, and the scale below would be 0. */
        for (i = 0; i < s->n; i++)
            s->dz[i] = SSI_C(0.0);
        s->iter++;
        return SSI_SUCCESS;
    }
    rc = ssi_newton_direction(s, dz);
    if (rc != SSI_SUCCESS)
        return rc;
    return ssi_newton_linesearch(s, dz);
}

int ssi_newton_test(const ssi_newton *s, ssi_real ftol)
{
    if (s == 0)
        return SSI_EBADMODEL;
    return s->fnorm <= ftol || (s->stalled && s->fnorm <= s->fround)
               ? SSI_SUCCESS : SSI_CONTINUE;
}

/* A step that the measured model expects to converge, but without the
 * margin of the step test: evaluate F alone after it (J would only be
 * wasted on a converged point).  1 when that point passes the test and is
 * taken; s->J then still belongs to the iterate before it.  0 leaves s as
 * it was, for the line search. */
static int ssi_newton_try_last(ssi_newton *s, const ssi_real *dz,
                               ssi_real ftol)
{
    ssi_real zt[SSI_NZ_MAX], Ft[SSI_NZ_MAX], d, fn, fn0, tol;
    int i, n = s->n;

    tol = ftol;
    d = ssi_maxabs(n, dz);
    if (!(s->kappa > SSI_C(0.0)) || !(s->kappa * d * d <= tol))
        return 0;
    for (i = 0; i < n; i++)
        zt[i] = s->z[i] + dz[i];
    ssi_newton_eval(s, zt, Ft, 0);
    if (!ssi_finite(n, Ft))
        return 0;
    fn = ssi_maxabs(n, Ft);
    if (!(fn <= tol))
        return 0;
    for (i = 0; i < n; i++) {
        s->z[i] = zt[i];
        s->dz[i] = dz[i];
        s->F[i] = Ft[i];
    }
    fn0 = s->fnorm;
    s->fnorm = fn;
    ssi_newton_measured(s, fn0, d);
    s->iter++;
    return 1;
}

/* The solve loop on an initialised s: test first, so a converged start
 * costs no iteration; success always rests on F evaluated at the returned
 * z (after ssi_newton_try_last, s->J belongs to the iterate before it). */
static int ssi_newton_run(ssi_newton *s, ssi_real *z, ssi_real ftol,
                          int max_iter, int *iters)
{
    ssi_real dz[SSI_NZ_MAX];
    int i, k, rc = SSI_EMAXITER;

    if (max_iter < 0)
        max_iter = 0;
    for (k = 0; k <= max_iter; k++) {
        if (ssi_newton_test(s, ftol) == SSI_SUCCESS) {
            rc = SSI_SUCCESS;
            break;
        }
        if (k == max_iter) {
            rc = SSI_EMAXITER;
            break;
        }
        rc = ssi_newton_direction(s, dz);
        if (rc != SSI_SUCCESS)
            break;
        /* A step the measured curvature expects to converge is checked by
         * one residual evaluation (no Jacobian): success always means
         * max|F| <= ftol at the returned z, never a prediction. */
        if (ssi_newton_try_last(s, dz, ftol)) {
            rc = SSI_SUCCESS;
            break;
        }
        rc = ssi_newton_linesearch(s, dz);
        if (rc == SSI_ENOPROG) {
            /* No descent left: if that is rounding, the exact rounding
             * level of F here says so (the carried one may be stale). */
            s->fround = ssi_fround(s->n, s->z, s->F, s->J);
            if (s->fnorm <= s->fround) {
                s->stalled = 1;
                rc = SSI_SUCCESS;
            }
        }
        if (rc != SSI_SUCCESS)
            break;
    }
    for (i = 0; i < s->n; i++)
        z[i] = s->z[i];
    if (iters != 0)
        *iters = s->iter;
    return rc;
}

/* z is written back on every return after a successful init: it is then the
 * last accepted iterate, whose residual is no larger than the start's. */
int ssi_newton_solve(const ssi_model *m, const ssi_real *p, ssi_real omega,
                     ssi_real *z, ssi_real ftol, int max_iter, int *iters)
{
    ssi_newton s;
    int rc;

    if (iters != 0)
        *iters = 0;
    if (z == 0 || !(ftol >= SSI_C(0.0)))
        return SSI_EBADPARAM;
    rc = ssi_newton_init(&s, m, p, omega, z);
    if (rc != SSI_SUCCESS)
        return rc;
    return ssi_newton_run(&s, z, ftol, max_iter, iters);
}

int ssi_newton_resolve(ssi_newton *s, ssi_real omega, ssi_real *z,
                       ssi_real ftol, int max_iter, int *iters)
{
    int i, n;

    if (iters != 0)
        *iters = 0;
    if (s == 0 || s->m == 0 || s->n < 1 || s->n > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (z == 0 || !(ftol >= SSI_C(0.0)))
        return SSI_EBADPARAM;
    /* What ssi_newton_init does, minus the model checks it already made
     * and minus forgetting kappa. */
    n = s->n;
    s->omega = omega;
    s->iter = 0;
    for (i = 0; i < n; i++) {
        s->z[i] = z[i];
        s->dz[i] = SSI_C(0.0);
    }
    if (!isfinite(omega) || !ssi_finite(n, s->z))
        return SSI_ENONFINITE;
    if (s->have_sg)
        s->m->sigma(omega, s->p, s->sg, 0);
    ssi_newton_eval(s, s->z, s->F, s->J);
    if (!ssi_finite(n, s->F) || !ssi_finite(n * n, s->J))
        return SSI_ENONFINITE;
    s->fnorm = ssi_maxabs(n, s->F);
    s->stalled = 0;
    if (s->kappa_age < SSI_KAPPA_MAX_AGE)
        s->kappa_age++;
    return ssi_newton_run(s, z, ftol, max_iter, iters);
}
