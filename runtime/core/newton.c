/*
 * ssi core: dense LU with partial pivoting and the damped Newton solver
 * (INIT / ITERATE / TEST) for the steady-state residual at fixed omega.
 */
#include <float.h>
#include "ssi_core.h"
#include "ssi_internal.h"

#ifdef SSI_SINGLE
#define SSI_EPS FLT_EPSILON
#else
#define SSI_EPS DBL_EPSILON
#endif

/* Armijo constant and the backtracking limit of the line search. */
#define SSI_ARMIJO SSI_C(1e-4)
#define SSI_MAX_HALVINGS 40

/* The elimination for a given n.  static inline so that the call with the
 * constant n = SSI_NZ_MAX below is specialised and unrolled by the
 * compiler (the building models all have n = 4). */
static inline int ssi_lu_solve_n(int n, ssi_real *a, ssi_real *b)
{
    ssi_real amax = SSI_C(0.0), tol, t, r, rdiag[SSI_NZ_MAX + 1];
    int i, j, k, piv;

    for (i = 0; i < n * n; i++) {
        if (!isfinite(a[i]))
            return SSI_ENONFINITE;
        t = SSI_FABS(a[i]);
        if (t > amax)
            amax = t;
    }
    for (i = 0; i < n; i++)
        if (!isfinite(b[i]))
            return SSI_ENONFINITE;
    /* Relative to the original matrix, so a badly scaled but regular system
     * is not rejected while rank loss to rounding is. */
    tol = (ssi_real)n * SSI_EPS * amax;

    for (k = 0; k < n; k++) {
        piv = k;
        for (i = k + 1; i < n; i++)
            if (SSI_FABS(a[i * n + k]) > SSI_FABS(a[piv * n + k]))
                piv = i;
        if (!(SSI_FABS(a[piv * n + k]) > tol))
            return SSI_ESINGULAR;
        if (piv != k) {
            for (j = 0; j < n; j++) {
                t = a[k * n + j];
                a[k * n + j] = a[piv * n + j];
                a[piv * n + j] = t;
            }
            t = b[k];
            b[k] = b[piv];
            b[piv] = t;
        }
        /* One division per pivot, not one per eliminated entry. */
        r = SSI_C(1.0) / a[k * n + k];
        rdiag[k] = r;
        for (i = k + 1; i < n; i++) {
            ssi_real l = a[i * n + k] * r;
            a[i * n + k] = l;
            for (j = k + 1; j < n; j++)
                a[i * n + j] -= l * a[k * n + j];
            b[i] -= l * b[k];
        }
    }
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

int ssi_lu_solve(int n, ssi_real *a, ssi_real *b)
{
    if (n < 1 || n > SSI_NZ_MAX + 1 || a == 0 || b == 0)
        return SSI_EBADPARAM;
    if (n == SSI_NZ_MAX)
        return ssi_lu_solve_n(SSI_NZ_MAX, a, b);
    return ssi_lu_solve_n(n, a, b);
}

int ssi_all_finite(int n, const ssi_real *v)
{
    int i;

    for (i = 0; i < n; i++)
        if (!isfinite(v[i]))
            return 0;
    return 1;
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
    if (!isfinite(omega) || !ssi_all_finite(n, s->z))
        return SSI_ENONFINITE;
    for (i = 0; i < SSI_NSIGMA_MAX; i++)
        s->sg[i] = SSI_C(0.0);
    /* omega is fixed for the whole solve: evaluate sigma once. */
    s->have_sg = m->residual_sg != 0 && m->sigma != 0 && m->nsigma > 0 &&
                 m->nsigma <= SSI_NSIGMA_MAX;
    if (s->have_sg)
        m->sigma(omega, p, s->sg, 0);
    ssi_newton_eval(s, s->z, s->F, s->J);
    if (!ssi_all_finite(n, s->F) || !ssi_all_finite(n * n, s->J))
        return SSI_ENONFINITE;
    s->fnorm = ssi_maxabs(n, s->F);
    return SSI_SUCCESS;
}

int ssi_newton_iterate(ssi_newton *s)
{
    ssi_real a[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real dz[SSI_NZ_MAX], zt[SSI_NZ_MAX], Ft[SSI_NZ_MAX];
    ssi_real Jt[SSI_NZ_MAX * SSI_NZ_MAX];
    ssi_real scale, phi0, phit, lambda = SSI_C(1.0);
    int i, k, n, rc;

    if (s == 0 || s->m == 0 || s->m->residual == 0 || s->n < 1 ||
        s->n > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    n = s->n;
    if (s->fnorm == SSI_C(0.0)) {
        /* Exact root: nothing to improve, and the scale below would be 0. */
        for (i = 0; i < n; i++)
            s->dz[i] = SSI_C(0.0);
        s->iter++;
        return SSI_SUCCESS;
    }
    /* Whole arrays (init fills them), so static analysis sees them set. */
    for (i = 0; i < SSI_NZ_MAX * SSI_NZ_MAX; i++)
        a[i] = s->J[i];
    for (i = 0; i < SSI_NZ_MAX; i++)
        dz[i] = -s->F[i];
    rc = ssi_lu_solve(n, a, dz);
    if (rc != SSI_SUCCESS)
        return rc;
    if (!ssi_all_finite(n, dz))
        return SSI_ENONFINITE;

    scale = s->fnorm;
    phi0 = ssi_merit(n, s->F, scale);
    for (k = 0; k <= SSI_MAX_HALVINGS; k++) {
        for (i = 0; i < n; i++)
            zt[i] = s->z[i] + lambda * dz[i];
        /* The full step is nearly always accepted, and F with J costs
         * little more than F alone (they share sigma and the describing
         * function), so the first trial takes J too; backtracked trials
         * evaluate F only. */
        /* cppcheck-suppress legacyUninitvar ; Jt is an output buffer */
        ssi_newton_eval(s, zt, Ft, k == 0 ? Jt : 0);
        /* A non-finite trial value just means the step was too long. */
        if (ssi_all_finite(n, Ft)) {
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
    if (!ssi_all_finite(n, s->F) || !ssi_all_finite(n * n, s->J))
        return SSI_ENONFINITE;
    s->fnorm = ssi_maxabs(n, s->F);
    s->iter++;
    return SSI_SUCCESS;
}

int ssi_newton_test(const ssi_newton *s, ssi_real ftol)
{
    if (s == 0)
        return SSI_EBADMODEL;
    return s->fnorm <= ftol ? SSI_SUCCESS : SSI_CONTINUE;
}

/* z is written back on every return after a successful init: it is then the
 * last accepted iterate, whose residual is no larger than the start's. */
int ssi_newton_solve(const ssi_model *m, const ssi_real *p, ssi_real omega,
                     ssi_real *z, ssi_real ftol, int max_iter, int *iters)
{
    ssi_newton s;
    int i, k, rc;

    if (iters != 0)
        *iters = 0;
    if (z == 0 || !(ftol >= SSI_C(0.0)))
        return SSI_EBADPARAM;
    rc = ssi_newton_init(&s, m, p, omega, z);
    if (rc != SSI_SUCCESS)
        return rc;
    if (max_iter < 0)
        max_iter = 0;
    rc = SSI_EMAXITER;
    for (k = 0; k <= max_iter; k++) {
        /* Test first, so a converged start costs no iteration. */
        if (ssi_newton_test(&s, ftol) == SSI_SUCCESS) {
            rc = SSI_SUCCESS;
            break;
        }
        if (k == max_iter)
            break;
        rc = ssi_newton_iterate(&s);
        if (rc != SSI_SUCCESS)
            break;
        rc = SSI_EMAXITER;
    }
    for (i = 0; i < s.n; i++)
        z[i] = s.z[i];
    if (iters != 0)
        *iters = s.iter;
    return rc;
}
