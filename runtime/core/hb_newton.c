/*
 * ssi core: the damped Newton solve of the harmonic-balance equations
 * (hb.c): ssi_hb_solve, and ssi_hb_solve_kb from KB's solution through a
 * coarse order (docs/harmonic-balance.md, "The Newton solve").  Armijo
 * line search, chord steps on reused LU factors in the quadratic phase,
 * and the parity split of J at a half-wave-symmetric state.
 */
#include "ssi_hb.h"
#include "hb_internal.h"
#include "ssi_internal.h"

#include <stddef.h>
#include <math.h>

#define SSI_HB_ARMIJO SSI_C(1e-4)
#define SSI_HB_HALVINGS 30
/* A full Newton step that cuts max|R| by this factor or more lets the next
 * step reuse its factors (ssi_hb_solve). */
#define SSI_HB_REUSE SSI_C(1e-2)

/* |R/scale|^2 (scale keeps float builds from overflowing). */
static ssi_real ssi_hb_merit(int n, const ssi_real *R, ssi_real scale)
{
    ssi_real v = SSI_C(0.0);
    int i;

    for (i = 0; i < n; i++)
        v += (R[i] / scale) * (R[i] / scale);
    return v;
}

/* The parity of each active unknown's harmonic (the mean counts as even);
 * with all harmonics active coefficient a of a DOF is coefficient a. */
static void ssi_hb_parity(const ssi_hb *s, int *par)
{
    int i;

    for (i = 0; i < s->n; i++)
        par[i] = ssi_hb_k(i % s->na) % 2;
}

/* Factor J in place for the Newton steps.  With all harmonics, a
 * half-wave-symmetric state (the building's, see "Odd harmonics only")
 * leaves J with no coupling between the even harmonics (and the mean) and
 * the odd ones but rounding: when every such entry is below 1e-12 of
 * max |J| the two blocks are factored apart, a quarter of the flops of the
 * whole (the even block compacted in J, the odd one in Jo).  R itself is
 * always the full one, so the solution is that of the full equations to
 * ftol.  Otherwise, and with odd harmonics only, one LU. */
static int ssi_hb_factor(ssi_hb *s, int sym)
{
    const int n = s->n;
    int par[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];
    ssi_real jmax = SSI_C(0.0), cmax = SSI_C(0.0), t;
    int i, j, ne = 0, no = 0, st;

    s->lu_split = 0;
    if (s->odd || s->H < 2)
        return ssi_lu_factor_w(n, s->J, s->piv, s->rdiag);
    ssi_hb_parity(s, par);
    if (sym) {
        /* the odd block alone, assembled in Jo (ssi_hb_solve: the even
         * step is 0) */
        for (i = 0; i < n; i++)
            ne += !par[i];
        st = ssi_lu_factor_w(n - ne, s->Jo, s->piv + ne, s->rdiag + ne);
        s->lu_split = st == SSI_SUCCESS ? 2 : 0;
        s->lu_ne = ne;
        return st;
    }
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++) {
            t = SSI_FABS(s->J[(ptrdiff_t)i * n + j]);
            jmax = t > jmax ? t : jmax;
            if (par[i] != par[j])
                cmax = t > cmax ? t : cmax;
        }
    if (!(cmax <= SSI_C(1e-12) * jmax))
        return ssi_lu_factor_w(n, s->J, s->piv, s->rdiag);
    /* the odd block into Jo first, then the even one compacted in place
     * (each entry moves to an index no larger than its own) */
    for (i = 0; i < n; i++) {
        if (!par[i])
            continue;
        for (j = 0; j < n; j++)
            if (par[j])
                s->Jo[no++] = s->J[(ptrdiff_t)i * n + j];
    }
    for (i = 0; i < n; i++) {
        if (par[i])
            continue;
        for (j = 0; j < n; j++)
            if (!par[j])
                s->J[ne++] = s->J[(ptrdiff_t)i * n + j];
    }
    for (i = 0, ne = 0; i < n; i++)
        ne += !par[i];
    st = ssi_lu_factor_w(ne, s->J, s->piv, s->rdiag);
    if (st == SSI_SUCCESS)
        st = ssi_lu_factor_w(n - ne, s->Jo, s->piv + ne, s->rdiag + ne);
    s->lu_split = st == SSI_SUCCESS;
    s->lu_ne = ne;
    return st;
}

/* The Newton step dx = -J^-1 R on the factors of ssi_hb_factor. */
static int ssi_hb_apply(ssi_hb *s)
{
    const int n = s->n, ne = s->lu_ne;
    int par[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];
    int i, je, jo, st;

    for (i = 0; i < n; i++)
        s->dx[i] = -s->R[i];
    if (!s->lu_split)
        return ssi_lu_apply_w(n, s->J, s->piv, s->rdiag, s->dx);
    ssi_hb_parity(s, par);
    for (i = 0, je = 0, jo = ne; i < n; i++)
        s->bs[par[i] ? jo++ : je++] = s->dx[i];
    st = s->lu_split == 2 ? SSI_SUCCESS : ssi_lu_apply_w(ne, s->J, s->piv, s->rdiag, s->bs);
    if (st == SSI_SUCCESS)
        st = ssi_lu_apply_w(n - ne, s->Jo, s->piv + ne, s->rdiag + ne, s->bs + ne);
    if (s->lu_split == 2)
        for (i = 0; i < ne; i++)
            s->bs[i] = SSI_C(0.0);
    if (st != SSI_SUCCESS)
        return st;
    for (i = 0, je = 0, jo = ne; i < n; i++)
        s->dx[i] = s->bs[par[i] ? jo++ : je++];
    return SSI_SUCCESS;
}

int ssi_hb_factors_at(ssi_hb *s, ssi_real omega, const ssi_real *X)
{
    int st;

    if (s->lu_ok)
        return SSI_SUCCESS;
    /* R into dx, which the step overwrites anyway */
    st = ssi_hb_residual_pinned(s, omega, X, s->dx, s->J, 0);
    if (st == SSI_SUCCESS)
        st = ssi_hb_factor(s, 0);
    s->lu_ok = st == SSI_SUCCESS;
    return st;
}

int ssi_hb_step_on_factors(ssi_hb *s)
{
    return s->lu_ok ? ssi_hb_apply(s) : SSI_EBADPARAM;
}

/* The rounding level of R at X (ssi_fround on J, or under sym on the odd
 * block: the even rows are at rounding by ssi_hb_symmetric). */
static ssi_real ssi_hb_fround(ssi_hb *s, const ssi_real *X, int sym)
{
    int par[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];
    int i, o = 0;

    ssi_hb_gather(s, X, s->X);
    if (!sym)
        return ssi_fround(s->n, s->X, s->R, s->J);
    ssi_hb_parity(s, par);
    for (i = 0; i < s->n; i++)
        if (par[i]) {
            s->X[o] = s->X[i];
            s->bs[o++] = s->R[i];
        }
    return ssi_fround(o, s->X, s->bs, s->Jo);
}

/* A half-wave-symmetric state of the full harmonic set: every even
 * coefficient of X (the means among them) exactly 0, and the even rows of
 * the ungauged R at X below 1e-3 ftol (rounding: the element's even
 * harmonics of a symmetric period vanish, section "Odd harmonics only").
 * Then J couples the parities only through rounding, the even rows and
 * columns form a block whose right-hand side is rounding, and the Newton
 * step's even part is 0: the step is the odd block's, and X stays
 * symmetric.  The residual stays the full one. */
static int ssi_hb_symmetric(const ssi_hb *s, const ssi_real *X, ssi_real ftol)
{
    int j, mm, i;

    if (s->odd || s->H < 2)
        return 0;
    for (j = 0; j < s->m->ns; j++)
        for (mm = 0; mm < s->nc; mm++)
            if (ssi_hb_k(mm) % 2 == 0 && X[(ptrdiff_t)j * s->nc + mm] != SSI_C(0.0))
                return 0;
    for (i = 0; i < s->n; i++)
        if (ssi_hb_k(i % s->na) % 2 == 0 && !(SSI_FABS(s->Rr[i]) <= SSI_C(1e-3) * ftol))
            return 0;
    return 1;
}

/* ssi_hb_solve; want_gauge 0 (a coarse start) skips the neutral
 * directions at a start that already meets ftol; lifted: the start's
 * residual from the coarse order's kept pieces (ssi_hb_residual_lifted). */
static int ssi_hb_newton(ssi_hb *s, ssi_real omega, ssi_real *X, ssi_real ftol,
                         int max_iter, int want_gauge, int lifted)
{
    int it, i, h, st, n, have_rr = 0, reuse = 0, sym = 0;
    ssi_real rn, scale, f0, ft, t;

    if (s == 0 || X == 0 || !(ftol > SSI_C(0.0)) || max_iter < 1)
        return SSI_EBADPARAM;
    n = s->n;
    s->lu_ok = 0;
    s->iters = 0;
    s->nsplit = 0;
    s->nreuse = 0;
    for (i = 0; i < s->m->ns * s->nc; i++)
        if (!ssi_hb_active(s, i % s->nc))
            X[i] = SSI_C(0.0);
    rn = SSI_C(0.0);
    for (it = 0; it <= max_iter; it++) {
        /* R and J at X, pinned as ssi_hb_residual_pinned pins them.  R comes
         * first (after an accepted step the line search has left X's
         * ungauged R in s->Rr and the elements' pieces of X in their
         * workspaces); J is then assembled from those pieces, bit for bit
         * the J of a fresh evaluation.  With odd harmonics only there is
         * no gauge (no means), so a start whose R already meets ftol needs
         * no J at all. */
        if (!have_rr) {
            st = it == 0 && lifted ? ssi_hb_residual_lifted(s, omega, X, s->Rr)
                                   : ssi_hb_residual(s, omega, X, s->Rr, 0, 0);
            if (st != SSI_SUCCESS)
                return st;
            rn = ssi_maxabs(n, s->Rr);
            if (rn <= ftol && (s->odd || !want_gauge || ssi_hb_symmetric(s, X, ftol))) {
                for (i = 0; i < n; i++)
                    s->R[i] = s->Rr[i];
                s->rnorm = rn;
                s->ngauge = 0;
                if (!s->odd && want_gauge)
                    ssi_hb_gauge_means(s);
                return SSI_SUCCESS;
            }
        }
        if (!reuse) {
            sym = ssi_hb_symmetric(s, X, ftol);
            st = ssi_hb_jacobian_last(s, s->J, sym);
            if (st != SSI_SUCCESS)
                return st;
            for (i = 0; i < n; i++)
                s->R[i] = s->Rr[i];
            if (sym) {
                /* the means are 0: the gauge term is too, whatever v */
                const int no = SSI_HB_NODD(s->m->ns, s->H);
                const ssi_real jo = ssi_maxabs_long(no * no, s->Jo);
                const ssi_real jm = ssi_maxabs_long(n * s->m->ns, s->J);

                ssi_hb_gauge_find_cols(s, s->J, s->m->ns, 1, jo > jm ? jo : jm);
            } else {
                ssi_hb_gauge_find(s, s->J);
                ssi_hb_gauge_apply(s, X, s->R, s->J);
            }
            rn = ssi_maxabs(n, s->R);
            s->rnorm = rn;
            if (rn <= ftol)
                return SSI_SUCCESS;
            if (it > 0 && rn <= ssi_hb_fround(s, X, sym))
                return SSI_SUCCESS;
            if (it == max_iter)
                break;
            st = ssi_hb_factor(s, sym);
            if (st != SSI_SUCCESS)
                return st;
            s->lu_ok = 1;
        } else if (it == max_iter) {
            break;
        }
        st = ssi_hb_apply(s);
        if (st != SSI_SUCCESS)
            return st;
        s->nsplit += s->lu_split != 0;
        s->nreuse += reuse;
        scale = rn;
        f0 = ssi_hb_merit(n, s->R, scale);
        t = SSI_C(1.0);
        /* a step on reused factors gets the full step only: where it does
         * not descend, J is evaluated afresh at X */
        for (h = 0; h <= (reuse ? 0 : SSI_HB_HALVINGS); h++) {
            ssi_hb_axpy(s, X, t, s->dx, s->Xt);
            st = ssi_hb_residual(s, omega, s->Xt, s->Rr, 0, 0);
            if (st == SSI_SUCCESS) {
                for (i = 0; i < n; i++)
                    s->R[i] = s->Rr[i];
                ssi_hb_gauge_apply(s, s->Xt, s->R, 0);
                ft = ssi_hb_merit(n, s->R, scale);
                if (ft <= (SSI_C(1.0) - SSI_C(2.0) * SSI_HB_ARMIJO * t) * f0)
                    break;
            }
            t *= SSI_C(0.5);
        }
        if (reuse && h > 0) {
            reuse = 0;
            have_rr = 0;
            continue;
        }
        if (h > SSI_HB_HALVINGS)
            return SSI_ENOPROG;
        for (i = 0; i < s->m->ns * s->nc; i++)
            X[i] = s->Xt[i];
        have_rr = 1;
        s->iters = it + 1;
        /* the line search evaluated R at the new X: a converged point needs
         * no Jacobian there.  Where a full step cut max|R| by SSI_HB_REUSE
         * or more, Newton is in its quadratic phase and J has hardly moved:
         * the next step reuses the factors (a chord step), until one does
         * not cut it as much. */
        ft = ssi_maxabs(n, s->R);
        reuse = t == SSI_C(1.0) && ft <= SSI_HB_REUSE * rn;
        rn = ft;
        s->rnorm = rn;
        if (rn <= ftol)
            return SSI_SUCCESS;
    }
    return SSI_EMAXITER;
}

int ssi_hb_solve(ssi_hb *s, ssi_real omega, ssi_real *X, ssi_real ftol,
                 int max_iter)
{
    return ssi_hb_newton(s, omega, X, ftol, max_iter, 1, 0);
}

/* Whether every element stays elastic at the KB solution z (its
 * deformation there is harmonic 1 only: dmax - dmin = 2 |delta_e1|). */
static int ssi_hb_kb_elastic(const ssi_hb *s, const ssi_real *z)
{
    const int ns = s->m->ns;
    int e, j;

    for (e = 0; e < s->m->base.ne; e++) {
        ssi_real a = SSI_C(0.0), b = SSI_C(0.0);

        for (j = 0; j < ns; j++) {
            const ssi_real k = s->kappa[e * ns + j];
            const ssi_real *zj = z + (ptrdiff_t)2 * j;

            a += k * zj[0];
            b += k * zj[1];
        }
        if (!(a * a + b * b <= SSI_C(1.0)))
            return 0;
    }
    return 1;
}

int ssi_hb_solve_kb(ssi_hb *s, ssi_real omega, const ssi_real *z, ssi_real *X,
                    ssi_real ftol, int max_iter)
{
    const ssi_dmodel *m;
    const ssi_real *p;
    int H, odd, st, j, mm, nch, ncl, e, coarse = 0, kh[SSI_HB_NE_MAX] = {0};

    if (s == 0 || z == 0 || X == 0)
        return SSI_EBADPARAM;
    m = s->m;
    p = s->p;
    H = s->H;
    odd = s->odd;
    nch = s->nc;
    ncl = SSI_HB_NC(SSI_HB_COARSE_H);
    /* KB's state with every element elastic (first-harmonic amplitude <= 1,
     * the element's own test dmax - dmin <= 2) is already the solution at
     * every order: the elastic law adds no harmonics.  No coarse start. */
    if (H > SSI_HB_COARSE_H && !ssi_hb_kb_elastic(s, z) &&
        ssi_hb_init(s, m, p, SSI_HB_COARSE_H, odd, s->buf, s->buf_len) == SSI_SUCCESS) {
        /* the coarse harmonics in place, in the coarse layout */
        ssi_hb_from_kb(s, z, X);
        coarse = ssi_hb_newton(s, omega, X, SSI_HB_COARSE_TOL, max_iter, 0, 0) == SSI_SUCCESS;
        j = s->iters;
        /* the element pieces at the coarse solution (ssi_hb_init clears
         * their order alone): the start's residual at H lifts them */
        for (e = 0; e < m->base.ne; e++)
            kh[e] = s->kept[e].H;
        st = ssi_hb_init(s, m, p, H, odd, s->buf, s->buf_len);
        if (st != SSI_SUCCESS)
            return st;
        s->iters_coarse = j;
        for (e = 0; coarse && e < m->base.ne; e++)
            s->kept[e].H = kh[e];
        if (coarse) {
            /* spread the coarse layout out to order H, from the top */
            for (j = m->ns - 1; j >= 0; j--)
                for (mm = nch - 1; mm >= 0; mm--)
                    X[(ptrdiff_t)j * nch + mm] =
                        mm < ncl ? X[(ptrdiff_t)j * ncl + mm] : SSI_C(0.0);
        }
    }
    if (!coarse) {
        ssi_hb_from_kb(s, z, X);
        return ssi_hb_solve(s, omega, X, ftol, max_iter);
    }
    return ssi_hb_newton(s, omega, X, ftol, max_iter, 1, 1);
}
