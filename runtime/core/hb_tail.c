/*
 * ssi core: the slaved tail of a harmonic-balance solve (ssi_hb.h,
 * ssi_hb_tail; docs/hb-tail.md).  An order-H solution leaves out the
 * harmonics above H, and through the elements' event times that tail feeds
 * back on the low harmonics: with the massless footing's k^-3.2 decay the
 * first harmonics err by about the tail's sum, 3e-4 at H = 31 in the soft
 * tall cases.  Here the harmonics H+1..K are slaved to the solved ones,
 * one 2 ns x 2 ns solve per harmonic
 *   (H(k Omega) + sum_e C_e(k Omega) kbar_e kappa_e) dX_k = -E_k,
 * the linear part of harmonic k (hb.c) with each element's mean tangent
 * kbar_e = 1 - (1 - alpha_e) (fraction of the period yielding), exact for
 * an elastic element and off by the tangent's harmonics 2k and up for a
 * yielding one, which are small against k^2 Omega^2 at high k.  Round 0
 * takes the residual at X's own deformation from the pieces the solve kept
 * (ssi_hb_residual_raised); each later round takes the residual at the new
 * state, a chord step of the low harmonics on the Newton solve's factors
 * for what the tail leaves in their rows, and the tail's step again from
 * that residual.  That is the postprocessed Galerkin method
 * (Garcia-Archilla, Novo and Titi, SIAM J. Numer. Anal. 35, 1998) with
 * defect correction of the low modes.  Where a tail harmonic lies near a
 * mode the blocks miss the elements' coupling between harmonics and the
 * steps converge slowly or not at all: the rounds stop when the tail's
 * step has fallen to SSI_HB_TAIL_DROP of its first, or fail after
 * SSI_HB_TAIL_ROUNDS or as soon as a step exceeds the first; their fixed
 * point is the order-K solution.
 * ssi_hb_tail_solve then solves the order-K equations by Newton from X.
 */
#include "ssi_hb.h"
#include "hb_internal.h"
#include "ssi_internal.h"

#include <stddef.h>
#include <math.h>

/* Index of coefficient mm among one DOF's active ones (ssi_hb_active). */
static int hb_tail_pos(const ssi_hb *s, int mm)
{
    const int k = ssi_hb_k(mm);

    return s->odd ? mm - k : mm;
}

/* Y's harmonics H_s+1..t->H take the block solve above for t->R's rows;
 * *dmax gets the step's largest |dX|. */
static int hb_tail_step(const ssi_hb *s, ssi_hb *t, ssi_real *Y, ssi_real *dmax)
{
    const ssi_dmodel *m = t->m;
    const int ns = m->ns, ne = m->base.ne, nsig = m->base.nsigma, nk = t->nc;
    ssi_real a[4 * SSI_HB_NS_MAX * SSI_HB_NS_MAX], b[2 * SSI_HB_NS_MAX];
    ssi_real rd[2 * SSI_HB_NS_MAX], kbar[SSI_HB_NE_MAX];
    int k, i, j, e, r, st;

    *dmax = SSI_C(0.0);
    for (e = 0; e < ne; e++)
        kbar[e] = SSI_C(1.0) - (SSI_C(1.0) - t->lawp[e]) * t->info[e].yield_frac;
    for (k = s->H + 1; k <= t->H; k++) {
        const ssi_real *sg = t->sg + (ptrdiff_t)k * nsig;
        const int c0 = 2 * k - 1, n2 = 2 * ns;

        if (!ssi_hb_active(t, c0))
            continue;
        for (i = 0; i < ns; i++) {
            for (r = 0; r < 2; r++)
                b[2 * i + r] = -t->R[i * t->na + hb_tail_pos(t, c0 + r)];
            for (j = 0; j < ns; j++) {
                const int h = SSI_DM_H(m, i, j);
                ssi_real wr = sg[h], wi = sg[h + 1];

                for (e = 0; e < ne; e++) {
                    const int ci = SSI_DM_C(m, i, e);
                    const ssi_real g = kbar[e] * t->kappa[e * ns + j];

                    wr += sg[ci] * g;
                    wi += sg[ci + 1] * g;
                }
                /* (Re, -Im) of w (a - i b): rows (wr, wi) and (-wi, wr) */
                a[(2 * i) * n2 + 2 * j] = wr;
                a[(2 * i) * n2 + 2 * j + 1] = wi;
                a[(2 * i + 1) * n2 + 2 * j] = -wi;
                a[(2 * i + 1) * n2 + 2 * j + 1] = wr;
            }
        }
        st = ssi_lu_solve_w(n2, a, b, rd);
        if (st != SSI_SUCCESS)
            return st;
        for (j = 0; j < ns; j++) {
            Y[(ptrdiff_t)j * nk + c0] += b[(ptrdiff_t)2 * j];
            Y[(ptrdiff_t)j * nk + c0 + 1] += b[2 * j + 1];
        }
        for (j = 0; j < n2; j++)
            *dmax = SSI_FABS(b[j]) > *dmax ? SSI_FABS(b[j]) : *dmax;
    }
    return SSI_SUCCESS;
}

/* Y (t's layout) = X (s's) with the harmonics above s->H at 0. */
static void hb_tail_pad(const ssi_hb *s, const ssi_hb *t, const ssi_real *X, ssi_real *Y)
{
    const int nl = s->nc, nk = t->nc;
    int j, mm;

    for (j = 0; j < s->m->ns; j++)
        for (mm = 0; mm < nk; mm++)
            Y[(ptrdiff_t)j * nk + mm] = mm < nl ? X[(ptrdiff_t)j * nl + mm] : SSI_C(0.0);
}

int ssi_hb_tail(ssi_hb *s, ssi_hb *t, ssi_real omega, const ssi_real *X, ssi_real *Y)
{
    ssi_real d1 = SSI_C(0.0), d = SSI_C(0.0);
    int ns, nl, nk, i, j, mm, st, round;

    if (s == 0 || t == 0 || X == 0 || Y == 0 || t->m != s->m || t->p != s->p ||
        t->odd != s->odd || t->H <= s->H || !isfinite(omega) || omega < SSI_C(0.0))
        return SSI_EBADPARAM;
    ns = s->m->ns;
    nl = s->nc;
    nk = t->nc;
    t->iters = 0;
    t->tail_ratio = SSI_C(0.0);
    t->tail_newton = 0;
    hb_tail_pad(s, t, X, Y);
    /* round 0: the tail the solved harmonics drive (their rows are at the
     * solve's tolerance); then rounds of both steps from one residual */
    for (round = 0; round < SSI_HB_TAIL_ROUNDS; round++) {
        /* round 0 on s's pieces: Y is X's deformation still */
        st = round == 0 ? ssi_hb_residual_raised(t, s, omega, Y, t->R)
                        : ssi_hb_residual(t, omega, Y, t->R, 0, 0);
        if (st != SSI_SUCCESS)
            return st;
        if (round > 0) {
            st = ssi_hb_factors_at(s, omega, X);
            if (st != SSI_SUCCESS)
                return st;
            /* what the tail leaves in the low rows (the active ones of
             * harmonics <= H come first in each DOF's rows), with the
             * solve's gauge */
            for (i = 0; i < ns; i++)
                for (j = 0; j < s->na; j++)
                    s->R[i * s->na + j] = t->R[i * t->na + j];
            for (j = 0; j < ns; j++)
                for (mm = 0; mm < nl; mm++)
                    s->Xt[j * nl + mm] = Y[(ptrdiff_t)j * nk + mm];
            ssi_hb_gauge_apply(s, s->Xt, s->R, 0);
            st = ssi_hb_step_on_factors(s);
            if (st != SSI_SUCCESS)
                return st;
        }
        st = hb_tail_step(s, t, Y, &d);
        if (st != SSI_SUCCESS)
            return st;
        if (round > 0) {
            ssi_hb_axpy(s, s->Xt, SSI_C(1.0), s->dx, s->Xt);
            for (j = 0; j < ns; j++)
                for (mm = 0; mm < nl; mm++)
                    Y[(ptrdiff_t)j * nk + mm] = s->Xt[j * nl + mm];
        }
        if (!ssi_all_finite(ns * nk, Y))
            return SSI_ENONFINITE;
        t->iters = round + 1;
        /* elements that add no harmonics above H (elastic ones) leave
         * no tail: Y is the order-K solution */
        if (round == 0 && d == SSI_C(0.0))
            return SSI_SUCCESS;
        if (round == 0)
            d1 = d;
        t->tail_ratio = d1 > SSI_C(0.0) ? d / d1 : SSI_C(0.0);
        if (round > 0 && !(t->tail_ratio > SSI_HB_TAIL_DROP))
            return SSI_SUCCESS;
        /* a step above round 0's: the rounds diverge (near a mode) */
        if (round > 0 && t->tail_ratio > SSI_C(1.0))
            return SSI_EMAXITER;
    }
    return SSI_EMAXITER;
}

int ssi_hb_tail_solve(ssi_hb *s, ssi_hb *t, ssi_real omega, const ssi_real *X, ssi_real *Y,
                      ssi_real ftol, int max_iter)
{
    int st;

    st = ssi_hb_tail(s, t, omega, X, Y);
    if (st == SSI_SUCCESS || st == SSI_EBADPARAM)
        return st;
    /* near a mode: the order-K equations themselves, from X */
    hb_tail_pad(s, t, X, Y);
    st = ssi_hb_solve(t, omega, Y, ftol, max_iter);
    t->tail_newton = 1;
    return st;
}
