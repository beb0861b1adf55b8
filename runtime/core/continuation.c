/*
 * ssi core: the continuation of any ssi_model's KB equations (INIT / STEP /
 * TEST of ssi_continuation.h) through the pseudo-arclength core of
 * ssi_pac.h, using the model's analytic J and dF/dOmega, and the
 * Routh-Hurwitz stability of the slow flow.
 */
#include "ssi_continuation.h"
#include "ssi_internal.h"

#define NU SSI_CONT_NU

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

/* ---- the KB equations through ssi_pac ---------------------------------- */

static int kb_residual(void *ctx, ssi_real omega, const ssi_real *z,
                       ssi_real *F, ssi_real *J, ssi_real *dF)
{
    const ssi_cont_kb *k = (const ssi_cont_kb *)ctx;

    k->m->residual(omega, z, k->p, F, J, dF);
    return SSI_SUCCESS;
}

static int kb_stable(void *ctx, ssi_real omega, const ssi_real *z,
                     const ssi_real *J)
{
    (void)z;
    return ssi_slow_flow_stable(((const ssi_cont_kb *)ctx)->m->nz, omega, J);
}

static int check_model(const ssi_model *m, const ssi_real *p)
{
    if (m == 0 || m->residual == 0 || m->nz < 1 || m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (p == 0)
        return SSI_EBADPARAM;
    return SSI_SUCCESS;
}

/* A core point over the storage of a KB point. */
static void view(ssi_cont_point *kp, ssi_pac_pt *v)
{
    v->omega = kp->omega;
    v->z = kp->z;
    v->t = kp->t;
    v->s = kp->s;
    v->fnorm = kp->fnorm;
    v->stable = kp->stable;
    v->kind = kp->kind;
    v->iters = kp->iters;
    v->branch = kp->branch;
}

/* The KB point of a core point of n unknowns (entries past n unset). */
static void to_kb(int n, const ssi_pac_pt *v, ssi_cont_point *kp)
{
    int i;

    for (i = 0; i < n; i++)
        kp->z[i] = v->z[i];
    for (i = 0; i <= n; i++)
        kp->t[i] = v->t[i];
    kp->omega = v->omega;
    kp->s = v->s;
    kp->fnorm = v->fnorm;
    kp->stable = v->stable;
    kp->kind = v->kind;
    kp->iters = v->iters;
    kp->branch = v->branch;
}

/* Bind pac to m's KB equations (k: the context, kept by the caller). */
static int kb_bind(ssi_pac *pac, ssi_cont_kb *k, const ssi_model *m,
                   const ssi_real *p, const ssi_cont_opts *o, ssi_real *buf)
{
    int rc = check_model(m, p);

    if (rc != SSI_SUCCESS)
        return rc;
    k->m = m;
    k->p = p;
    return ssi_pac_bind(pac, m->nz, kb_residual, kb_stable, k, o, buf,
                        SSI_PAC_BUF_LEN(SSI_NZ_MAX));
}

int ssi_cont_point_fixed(const ssi_model *m, const ssi_real *p,
                         const ssi_cont_opts *o, ssi_real omega,
                         const ssi_real *z, int direction,
                         ssi_cont_point *out)
{
    ssi_real buf[SSI_PAC_BUF_LEN(SSI_NZ_MAX)];
    ssi_pac pac;
    ssi_cont_kb k;
    int rc;

    rc = kb_bind(&pac, &k, m, p, o, buf);
    if (rc == SSI_SUCCESS)
        rc = ssi_pac_point_fixed(&pac, omega, z, direction, &pac.out);
    if (rc == SSI_SUCCESS)
        to_kb(m->nz, &pac.out, out);
    return rc;
}

int ssi_cont_init(ssi_cont *c, const ssi_model *m, const ssi_real *p,
                  const ssi_cont_opts *o, ssi_real omega0, const ssi_real *z0,
                  int direction, ssi_cont_point *first)
{
    int rc;

    if (c == 0)
        return SSI_EBADPARAM;
    rc = kb_bind(&c->pac, &c->kb, m, p, o, c->buf);
    if (rc == SSI_SUCCESS)
        rc = ssi_pac_init(&c->pac, omega0, z0, direction);
    if (rc == SSI_SUCCESS && first != 0)
        to_kb(m->nz, &c->pac.last, first);
    return rc;
}

int ssi_cont_point_at(const ssi_cont *c, const ssi_cont_point *a, ssi_real s,
                      ssi_cont_point *out)
{
    ssi_cont_point ac, oc;
    ssi_pac_pt va, vo;
    int rc;

    if (c == 0 || a == 0 || out == 0)
        return SSI_EBADPARAM;
    ac = *a;
    view(&ac, &va);
    vo.z = oc.z;
    vo.t = oc.t;
    rc = ssi_pac_point_at(&c->pac, &va, s, &vo);
    if (rc != SSI_SUCCESS)
        return rc;
    to_kb(c->pac.n, &vo, out);
    return SSI_SUCCESS;
}

int ssi_cont_test(const ssi_cont *c)
{
    return c == 0 ? SSI_EBADPARAM : ssi_pac_test(&c->pac);
}

int ssi_cont_step(ssi_cont *c, ssi_cont_point *out)
{
    int rc;

    if (c == 0 || out == 0)
        return SSI_EBADPARAM;
    rc = ssi_pac_step(&c->pac);
    if (rc == SSI_SUCCESS)
        to_kb(c->pac.n, &c->pac.out, out);
    return rc;
}

int ssi_cont_run(ssi_cont *c, ssi_cont_point *buf, int cap, int *count,
                 ssi_cont_callback cb, void *user)
{
    ssi_cont_point pt;
    int k = 0, rc, guard;

    if (count != 0)
        *count = 0;
    if (c == 0 || c->pac.npoints < 1)
        return SSI_EBADPARAM;
    to_kb(c->pac.n, &c->pac.last, &pt);
    /* Bounded: one iteration per emitted point, at most max_points. */
    for (guard = 0; guard <= c->pac.o.max_points; guard++) {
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
