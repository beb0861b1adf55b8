/*
 * ssi core: the harmonic-balance equations of a declared model, their
 * Jacobian and the gauge of neutral means (ssi_hb.h); hb_newton.c solves
 * them.  Per structure DOF i and harmonic k,
 *   E_ik = sum_j H_ij(k Omega) X_jk + [k = 1] G_i + sum_e C_ie(k Omega) F_ek,
 * the model's reduced equations (ssi_dmodel.h) applied to harmonic k, with
 * F_ek the k-th complex Fourier coefficient of element e's exact periodic
 * force (ssi_hb_law.h) and X_jk = a - i b the complex harmonic.  The real
 * residual rows are (Re E, -Im E), and Re E at k = 0.  At H = 1, F_e1 is
 * the describing function times delta_e (eq. (25)), so the equations are
 * the KB ones.
 */
#include "ssi_hb.h"
#include "hb_internal.h"
#include "ssi_internal.h"

#include <float.h>
#include <stddef.h>
#include <math.h>

#ifdef SSI_SINGLE
#define SSI_HB_EPS FLT_EPSILON
#else
#define SSI_HB_EPS DBL_EPSILON
#endif

long ssi_hb_buf_len(const ssi_dmodel *m, int H)
{
    if (m == 0 || H < 1 || H > SSI_HB_H_MAX)
        return -1;
    return (long)SSI_HB_BUF_LEN((long)m->ns, (long)m->base.ne,
                                (long)m->base.nsigma, (long)H);
}

int ssi_hb_init(ssi_hb *s, const ssi_dmodel *m, const ssi_real *p, int H,
                int odd, ssi_real *buf, long buf_len)
{
    int ns, ne, nc, j, e;
    ssi_real z[2 * SSI_HB_NS_MAX], dl[2 * SSI_HB_NE_MAX];
    ssi_real *b = buf;

    if (s == 0 || m == 0 || p == 0 || buf == 0)
        return SSI_EBADPARAM;
    if (H < 1 || H > SSI_HB_H_MAX || buf_len < ssi_hb_buf_len(m, H))
        return SSI_EBADPARAM;
    ns = m->ns;
    ne = m->base.ne;
    if (ns < 1 || ns > SSI_HB_NS_MAX || ne < 0 || ne > SSI_HB_NE_MAX ||
        m->base.sigma == 0 || m->base.kinematics == 0 ||
        (ne > 0 && (m->laws == 0 || m->law_args == 0)))
        return SSI_EBADMODEL;
    for (e = 0; e < ne; e++)
        if (m->laws[e] != SSI_LAW_BILINEAR)
            return SSI_EBADMODEL;
    nc = SSI_HB_NC(H);
    s->m = m;
    s->p = p;
    s->H = H;
    s->odd = odd ? 1 : 0;
    s->nc = nc;
    s->na = 0;
    for (j = 0; j < nc; j++)
        s->na += ssi_hb_active(s, j);
    s->n = ns * s->na;
    s->omega = SSI_C(-1.0);
    s->have_dsg = 0;
    s->sg = b;
    b += (ptrdiff_t)(H + 1) * m->base.nsigma;
    s->dsg = b;
    b += (ptrdiff_t)(H + 1) * m->base.nsigma;
    s->kappa = b;
    b += (ptrdiff_t)ne * ns;
    s->X = b;
    b += (ptrdiff_t)ns * nc;
    s->R = b;
    b += (ptrdiff_t)ns * nc;
    s->dx = b;
    b += (ptrdiff_t)ns * nc;
    s->Xt = b;
    b += (ptrdiff_t)ns * nc;
    s->rdiag = b;
    b += (ptrdiff_t)ns * nc;
    s->Rr = b;
    b += (ptrdiff_t)ns * nc;
    s->bs = b;
    b += (ptrdiff_t)ns * nc;
    s->J = b;
    b += (ptrdiff_t)ns * nc * ns * nc;
    s->ce = b;
    b += (ptrdiff_t)ne * nc;
    s->Fe = b;
    b += (ptrdiff_t)ne * nc;
    s->dFe = b;
    b += (ptrdiff_t)ne * nc * nc;
    s->lawp = b;
    b += ne;
    s->T = b;
    b += (ptrdiff_t)nc * nc;
    s->Jo = b;
    s->iters = 0;
    s->iters_coarse = 0;
    s->nsplit = 0;
    s->lu_ok = 0;
    s->rnorm = SSI_C(0.0);
    s->buf = buf;
    s->buf_len = buf_len;
    for (e = 0; e < SSI_HB_NE_MAX; e++)
        s->kept[e].H = 0;
    /* delta_e/yield_e is linear in Gamma with real weights: read them off
     * the generated kinematics at the unit vectors (re Gamma_j = 1). */
    for (j = 0; j < ns; j++) {
        for (e = 0; e < 2 * ns; e++)
            z[e] = e == 2 * j ? SSI_C(1.0) : SSI_C(0.0);
        m->base.kinematics(z, p, dl, 0, 0);
        for (e = 0; e < ne; e++) {
            if (!(dl[(ptrdiff_t)2 * e + 1] == SSI_C(0.0)) || !isfinite(dl[(ptrdiff_t)2 * e]))
                return SSI_EBADMODEL;
            s->kappa[(ptrdiff_t)e * ns + j] = dl[(ptrdiff_t)2 * e];
        }
    }
    if (ne > 0) {
        m->law_args(p, s->lawp);
        for (e = 0; e < ne; e++)
            if (!(s->lawp[e] >= SSI_C(0.0) && s->lawp[e] <= SSI_C(1.0)))
                return SSI_EBADPARAM;
    }
    return SSI_SUCCESS;
}

/* The coefficients at k omega, k = 0..H (and d/dOmega when asked). */
static int ssi_hb_coefs(ssi_hb *s, ssi_real omega, int with_d)
{
    const int ns = s->m->base.nsigma;
    int k;

    if (omega == s->omega && (s->have_dsg || !with_d))
        return SSI_SUCCESS;
    for (k = 0; k <= s->H; k++)
        if (k == 0 ? !s->odd : ssi_hb_active(s, 2 * k - 1))
            s->m->base.sigma((ssi_real)k * omega, s->p, s->sg + (ptrdiff_t)k * ns,
                         with_d ? s->dsg + (ptrdiff_t)k * ns : 0);
    for (k = 0; k <= s->H; k++) {
        if (!(k == 0 ? !s->odd : ssi_hb_active(s, 2 * k - 1)))
            continue;
        if (!ssi_all_finite(ns, s->sg + (ptrdiff_t)k * ns) ||
            (with_d && !ssi_all_finite(ns, s->dsg + (ptrdiff_t)k * ns)))
            return SSI_ENONFINITE;
    }
    s->omega = omega;
    s->have_dsg = with_d;
    return SSI_SUCCESS;
}

void ssi_hb_element_coefs(const ssi_hb *s, const ssi_real *X, int e,
                          ssi_real *c)
{
    const int ns = s->m->ns, nc = s->nc;
    int j, mm;

    for (mm = 0; mm < nc; mm++) {
        ssi_real v = SSI_C(0.0);

        for (j = 0; j < ns; j++)
            v += s->kappa[e * ns + j] * X[j * nc + mm];
        c[mm] = v;
    }
}

/* Row mm of the real map of complex multiplication by w = (wr, wi) on the
 * (a, b) coefficients of harmonic k: (Re, -Im) of w (a - i b). */
static void ssi_hb_cmul_row(int mm, ssi_real wr, ssi_real wi, ssi_real *ca,
                            ssi_real *cb)
{
    if (mm == 0) {
        *ca = wr;
        *cb = SSI_C(0.0);
    } else if (mm % 2 == 1) {
        *ca = wr;
        *cb = wi;
    } else {
        *ca = -wi;
        *cb = wr;
    }
}

/* (Re, -Im) row mm of w (v[a] - i v[b]) for the harmonic of mm. */
static ssi_real ssi_hb_cmul(int mm, ssi_real wr, ssi_real wi,
                            const ssi_real *v)
{
    ssi_real ca, cb;

    ssi_hb_cmul_row(mm, wr, wi, &ca, &cb);
    if (mm == 0)
        return ca * v[0];
    {
        const int k = ssi_hb_k(mm);

        return ca * v[(ptrdiff_t)2 * k - 1] + cb * v[(ptrdiff_t)2 * k];
    }
}

/* J = dR/dX over the active unknowns from the coefficients at s->omega and
 * the element Jacobians in s->dFe: the linear part, block diagonal in the
 * harmonics, plus C_ie (row of dF_e) kappa_ej for every element.  sym
 * (all harmonics, a half-wave-symmetric state, see ssi_hb_symmetric): only
 * what its Newton step and gauge read, the odd rows' odd columns into s->Jo
 * (in the odd unknowns' order) and every row's mean columns into J as an
 * n x ns array. */
static int ssi_hb_jac_assemble(ssi_hb *s, ssi_real *J, int sym)
{
    const ssi_dmodel *m = s->m;
    const int ns = m->ns, ne = m->base.ne, nc = s->nc, nsig = m->base.nsigma, n = s->n;
    const int na = s->na;
    /* act[a]: the a-th active coefficient; pos[mm]: its index a, or -1;
     * cl: the columns of one DOF a row needs, all of them or (sym) the
     * mean and the odd ones, qpos[a] the index of a in that list */
    int act[SSI_HB_NC(SSI_HB_H_MAX)], pos[SSI_HB_NC(SSI_HB_H_MAX)];
    int cl[SSI_HB_NC(SSI_HB_H_MAX)], qpos[SSI_HB_NC(SSI_HB_H_MAX)];
    int i, j, e, mm, m2, r, a, q, ncl = 0, no, ro = 0;

    if (J == s->J)
        s->lu_ok = 0;
    for (mm = 0; mm < SSI_HB_NC(SSI_HB_H_MAX); mm++)
        act[mm] = pos[mm] = cl[mm] = qpos[mm] = 0;
    for (mm = 0, a = 0; mm < nc; mm++) {
        pos[mm] = ssi_hb_active(s, mm) ? a : -1;
        if (pos[mm] >= 0)
            act[a++] = mm;
    }
    for (a = 0; a < na; a++)
        if (!sym || act[a] == 0 || ssi_hb_k(act[a]) % 2 == 1) {
            qpos[a] = ncl;
            cl[ncl++] = a;
        }
    /* sym: odd unknowns per DOF ncl - 1, in all no */
    no = ns * (ncl - 1);
    if (sym) {
        for (r = 0; r < no * no; r++)
            s->Jo[r] = SSI_C(0.0);
        for (r = 0; r < n * ns; r++)
            J[r] = SSI_C(0.0);
    } else {
        for (r = 0; r < n * n; r++)
            J[r] = SSI_C(0.0);
    }
    r = 0;
    for (i = 0; i < ns; i++) {
        for (mm = 0; mm < nc; mm++) {
            const int k = ssi_hb_k(mm);
            const ssi_real *sg = s->sg + (ptrdiff_t)k * nsig;
            const int even_row = sym && k % 2 == 0, nq = even_row ? 1 : ncl;
            ssi_real *Jr = J + (ptrdiff_t)r * (sym ? ns : n);
            ssi_real *Jor = s->Jo + (ptrdiff_t)ro * no;

            if (pos[mm] < 0)
                continue;
            /* linear part: block diagonal in the harmonics; the mean and
             * the cosine take ca, the sine cb */
            for (j = 0; j < ns; j++) {
                const int h = SSI_DM_H(m, i, j);
                ssi_real ca, cb;

                ssi_hb_cmul_row(mm, sg[h], sg[h + 1], &ca, &cb);
                if (k == 0) {
                    Jr[sym ? j : j * na + pos[0]] += ca;
                } else if (!sym) {
                    Jr[j * na + pos[2 * k - 1]] += ca;
                    Jr[j * na + pos[2 * k - 1] + 1] += cb;
                } else if (!even_row) {
                    const int c0 = j * (ncl - 1) + qpos[pos[2 * k - 1]] - 1;

                    Jor[c0] += ca;
                    Jor[c0 + 1] += cb;
                }
            }
            /* elements: C_ie (row mm of dF_e) kappa_ej, over the columns
             * the row needs */
            for (e = 0; e < ne; e++) {
                const int ci = SSI_DM_C(m, i, e);
                const ssi_real *dF = s->dFe + (ptrdiff_t)e * nc * nc;
                const ssi_real *d1 = dF + (ptrdiff_t)(mm == 0 ? 0 : 2 * k - 1) * nc;
                const ssi_real *d2 = dF + (ptrdiff_t)(2 * k) * nc;
                ssi_real ca, cb;

                ssi_hb_cmul_row(mm, sg[ci], sg[ci + 1], &ca, &cb);
                for (q = 0; q < nq; q++) {
                    m2 = act[cl[q]];
                    s->T[q] = mm == 0 ? ca * d1[m2] : ca * d1[m2] + cb * d2[m2];
                }
                for (j = 0; j < ns; j++) {
                    const ssi_real kap = s->kappa[e * ns + j];
                    /* sym: the mean (q = 0) to the n x ns array, the odd
                     * columns q >= 1 to Jo */
                    ssi_real *Jj = sym ? Jor + (ptrdiff_t)j * (ncl - 1) : Jr + (ptrdiff_t)j * na;
                    const int off = sym ? 1 : 0;

                    if (kap == SSI_C(0.0))
                        continue;
                    if (sym)
                        Jr[j] += kap * s->T[0];
                    for (q = off; q < nq; q++)
                        Jj[q - off] += kap * s->T[q];
                }
            }
            ro += sym && !even_row;
            r++;
        }
    }
    return sym ? ssi_all_finite_long(no * no, s->Jo) && ssi_all_finite_long(n * ns, J)
                     ? SSI_SUCCESS
                     : SSI_ENONFINITE
               : ssi_all_finite_long(n * n, J) ? SSI_SUCCESS : SSI_ENONFINITE;
}

/* R (and dRdw) over the rows from the element forces in s->Fe, with the
 * coefficients at omega evaluated (ssi_hb_residual). */
static int ssi_hb_rows(ssi_hb *s, const ssi_real *X, ssi_real *R, ssi_real *dRdw)
{
    const ssi_dmodel *m = s->m;
    const int ns = m->ns, ne = m->base.ne, nc = s->nc, nsig = m->base.nsigma, n = s->n;
    int i, j, e, mm, r = 0;

    for (i = 0; i < ns; i++) {
        for (mm = 0; mm < nc; mm++) {
            const int k = ssi_hb_k(mm);
            const ssi_real *sg = s->sg + (ptrdiff_t)k * nsig;
            const ssi_real *dsg = s->dsg + (ptrdiff_t)k * nsig;
            ssi_real v = SSI_C(0.0), dv = SSI_C(0.0);

            if (!ssi_hb_active(s, mm))
                continue;
            for (j = 0; j < ns; j++) {
                const int h = SSI_DM_H(m, i, j);

                v += ssi_hb_cmul(mm, sg[h], sg[h + 1], X + (ptrdiff_t)j * nc);
                if (dRdw)
                    dv += ssi_hb_cmul(mm, dsg[h], dsg[h + 1], X + (ptrdiff_t)j * nc);
            }
            if (k == 1) {
                const int g = SSI_DM_G(m, i);
                const ssi_real one[3] = {SSI_C(0.0), SSI_C(1.0), SSI_C(0.0)};

                v += ssi_hb_cmul(mm, sg[g], sg[g + 1], one);
                if (dRdw)
                    dv += ssi_hb_cmul(mm, dsg[g], dsg[g + 1], one);
            }
            for (e = 0; e < ne; e++) {
                const int ci = SSI_DM_C(m, i, e);

                v += ssi_hb_cmul(mm, sg[ci], sg[ci + 1], s->Fe + (ptrdiff_t)e * nc);
                if (dRdw)
                    dv += ssi_hb_cmul(mm, dsg[ci], dsg[ci + 1], s->Fe + (ptrdiff_t)e * nc);
            }
            R[r] = v;
            /* d(coefficient at k Omega)/dOmega = k times its derivative */
            if (dRdw)
                dRdw[r] = (ssi_real)k * dv;
            r++;
        }
    }
    if (!ssi_all_finite(n, R) || (dRdw && !ssi_all_finite(n, dRdw)))
        return SSI_ENONFINITE;
    return SSI_SUCCESS;
}

/* Element e's deformation coefficients at X into s->ce (returned through
 * *ce); SSI_ENONFINITE where they overflow. */
static int hb_elem_coefs(ssi_hb *s, const ssi_real *X, int e, ssi_real **ce)
{
    *ce = s->ce + (ptrdiff_t)e * s->nc;
    ssi_hb_element_coefs(s, X, e, *ce);
    return ssi_all_finite(s->nc, *ce) ? SSI_SUCCESS : SSI_ENONFINITE;
}

/* Element e's force (and with dF its Jacobian) from its coefficients in
 * s->ce, events located afresh, into s->Fe and info; its pieces kept. */
static int hb_elem_eval(ssi_hb *s, int e, ssi_real *dF, ssi_hb_elem_info *info)
{
    const int nc = s->nc;
    int st;

    st = ssi_hb_bilinear(s->H, s->ce + (ptrdiff_t)e * nc, s->lawp[e],
                         s->Fe + (ptrdiff_t)e * nc, dF, info, &s->ews);
    if (st == SSI_SUCCESS)
        ssi_hb_bilinear_keep(&s->ews, &s->kept[e]);
    return st;
}

int ssi_hb_residual(ssi_hb *s, ssi_real omega, const ssi_real *X,
                    ssi_real *R, ssi_real *J, ssi_real *dRdw)
{
    int ns, ne, nc, e, st;

    if (s == 0 || X == 0 || R == 0 || !isfinite(omega) || omega < SSI_C(0.0))
        return SSI_EBADPARAM;
    ns = s->m->ns;
    ne = s->m->base.ne;
    nc = s->nc;
    if (!ssi_all_finite(ns * nc, X))
        return SSI_ENONFINITE;
    st = ssi_hb_coefs(s, omega, dRdw != 0);
    if (st != SSI_SUCCESS)
        return st;
    for (e = 0; e < ne; e++) {
        ssi_real *ce;

        st = hb_elem_coefs(s, X, e, &ce);
        if (st == SSI_SUCCESS)
            st = hb_elem_eval(s, e, J ? s->dFe + (ptrdiff_t)e * nc * nc : 0, &s->info[e]);
        if (st != SSI_SUCCESS)
            return st;
    }
    st = ssi_hb_rows(s, X, R, dRdw);
    if (st != SSI_SUCCESS || J == 0)
        return st;
    return ssi_hb_jac_assemble(s, J, 0);
}

int ssi_hb_residual_raised(ssi_hb *t, const ssi_hb *s, ssi_real omega, const ssi_real *Y,
                           ssi_real *R)
{
    const int nc = t->nc;
    int e, st, raised;

    st = ssi_hb_coefs(t, omega, 0);
    if (st != SSI_SUCCESS)
        return st;
    for (e = 0; e < t->m->base.ne; e++) {
        ssi_hb_elem_info *in = &t->info[e];
        ssi_real *ce;

        st = hb_elem_coefs(t, Y, e, &ce);
        if (st != SSI_SUCCESS)
            return st;
        /* s's pieces are those of Y's deformation where they were kept at
         * the same coefficients (ssi_hb_bilinear_raise checks it) */
        raised = 0;
        if (s->kept[e].H == s->H)
            raised = ssi_hb_bilinear_raise(t->H, ce, t->lawp[e], &s->kept[e],
                                           t->Fe + (ptrdiff_t)e * nc, &in->yield_frac,
                                           &t->ews) == SSI_SUCCESS;
        if (raised) {
            /* what the tail reads of the state (the rest is the next
             * full evaluation's) */
            in->yielding = s->kept[e].yielding;
            in->dmax = in->dmin = in->peak = in->offset_mean = SSI_C(0.0);
            in->nevents = 0;
            t->kept[e].H = 0;
            continue;
        }
        st = hb_elem_eval(t, e, 0, in);
        if (st != SSI_SUCCESS)
            return st;
    }
    return ssi_hb_rows(t, Y, R, 0);
}

int ssi_hb_residual_lifted(ssi_hb *s, ssi_real omega, const ssi_real *X, ssi_real *R)
{
    const int nc = s->nc;
    int e, i, st;

    if (!ssi_all_finite(s->m->ns * nc, X))
        return SSI_ENONFINITE;
    st = ssi_hb_coefs(s, omega, 0);
    if (st != SSI_SUCCESS)
        return st;
    for (e = 0; e < s->m->base.ne; e++) {
        ssi_hb_elem_kept *kp = &s->kept[e];
        ssi_real *ce;

        st = hb_elem_coefs(s, X, e, &ce);
        if (st != SSI_SUCCESS)
            return st;
        if (kp->H >= 1 && kp->H < s->H &&
            ssi_hb_bilinear_raise(s->H, ce, s->lawp[e], kp, s->Fe + (ptrdiff_t)e * nc,
                                  &s->info[e].yield_frac, &s->ews) == SSI_SUCCESS) {
            /* the same pieces, now of the order-H coefficients */
            for (i = 0; i < nc; i++)
                kp->c[i] = ce[i];
            kp->H = s->H;
            continue;
        }
        st = hb_elem_eval(s, e, 0, &s->info[e]);
        if (st != SSI_SUCCESS)
            return st;
    }
    return ssi_hb_rows(s, X, R, 0);
}

void ssi_hb_from_kb(const ssi_hb *s, const ssi_real *z, ssi_real *X)
{
    const int ns = s->m->ns, nc = s->nc;
    int j, mm;

    for (j = 0; j < ns; j++) {
        for (mm = 0; mm < nc; mm++)
            X[j * nc + mm] = SSI_C(0.0);
        X[(ptrdiff_t)j * nc + 1] = z[(ptrdiff_t)2 * j];
        X[j * nc + 2] = -z[2 * j + 1];
    }
}

void ssi_hb_first(const ssi_hb *s, const ssi_real *X, ssi_real *z)
{
    const int ns = s->m->ns, nc = s->nc;
    int j;

    for (j = 0; j < ns; j++) {
        z[(ptrdiff_t)2 * j] = X[(ptrdiff_t)j * nc + 1];
        z[2 * j + 1] = -X[j * nc + 2];
    }
}

ssi_real ssi_hb_top_harmonic(const ssi_hb *s, const ssi_real *X)
{
    const int ns = s->m->ns, nc = s->nc;
    int j, top = s->H;
    ssi_real a1 = SSI_C(0.0), at = SSI_C(0.0);

    if (s->odd && top % 2 == 0)
        top--;
    if (top <= 1)
        return SSI_C(0.0);
    for (j = 0; j < ns; j++) {
        const ssi_real *x = X + (ptrdiff_t)j * nc;
        ssi_real v1 = SSI_SQRT(x[1] * x[1] + x[2] * x[2]);
        const int t = 2 * top;
        ssi_real vt = SSI_SQRT(x[t - 1] * x[t - 1] + x[t] * x[t]);

        if (v1 > a1)
            a1 = v1;
        if (vt > at)
            at = vt;
    }
    return a1 > SSI_C(0.0) ? at / a1 : SSI_C(0.0);
}

ssi_real ssi_hb_element_top(const ssi_hb *s, const ssi_real *X, int e)
{
    ssi_real c[SSI_HB_NC(SSI_HB_H_MAX)], top = SSI_C(0.0), half;
    int k;

    if (s == 0 || X == 0 || e < 0 || e >= s->m->base.ne || s->H < 2)
        return SSI_C(0.0);
    half = SSI_C(0.5) * (s->info[e].dmax - s->info[e].dmin);
    if (!(half > SSI_C(0.0)))
        return SSI_C(0.0);
    ssi_hb_element_coefs(s, X, e, c);
    for (k = s->H - s->H / 4; k <= s->H; k++) {
        const int i = 2 * k;
        const ssi_real a = c[i - 1], b = c[i], v = SSI_SQRT(a * a + b * b);

        if (ssi_hb_active(s, i) && v > top)
            top = v;
    }
    return top / half;
}

/* Gather the active unknowns of X into a[n]. */
void ssi_hb_gather(const ssi_hb *s, const ssi_real *X, ssi_real *a)
{
    int t = 0, i;

    for (i = 0; i < s->m->ns * s->nc; i++)
        if (ssi_hb_active(s, i % s->nc))
            a[t++] = X[i];
}

/* X += t dx[n] over the active unknowns, into Y. */
void ssi_hb_axpy(const ssi_hb *s, const ssi_real *X, ssi_real t,
                 const ssi_real *dx, ssi_real *Y)
{
    int a = 0, i;

    for (i = 0; i < s->m->ns * s->nc; i++) {
        if (ssi_hb_active(s, i % s->nc))
            Y[i] = X[i] + t * dx[a++];
        else
            Y[i] = SSI_C(0.0);
    }
}

/* Symmetric eigenvectors of the ns x ns matrix A (destroyed: its diagonal
 * ends as the eigenvalues) into V, by cyclic Jacobi rotations. */
static void ssi_hb_jacobi(int ns, ssi_real *A, ssi_real *V)
{
    int sweep, p, q, k;

    for (p = 0; p < ns * ns; p++)
        V[p] = (p % (ns + 1)) == 0 ? SSI_C(1.0) : SSI_C(0.0);
    for (sweep = 0; sweep < 32; sweep++) {
        ssi_real off = SSI_C(0.0), diag = SSI_C(0.0);

        for (p = 0; p < ns; p++) {
            diag += A[p * ns + p] * A[p * ns + p];
            for (q = p + 1; q < ns; q++)
                off += A[p * ns + q] * A[p * ns + q];
        }
        if (!(off > SSI_HB_EPS * SSI_HB_EPS * diag))
            return;
        for (p = 0; p < ns; p++) {
            for (q = p + 1; q < ns; q++) {
                ssi_real apq = A[p * ns + q], th, t, c, sn;

                if (apq == SSI_C(0.0))
                    continue;
                th = (A[q * ns + q] - A[p * ns + p]) / (SSI_C(2.0) * apq);
                t = (th >= SSI_C(0.0) ? SSI_C(1.0) : SSI_C(-1.0)) /
                    (SSI_FABS(th) + SSI_SQRT(th * th + SSI_C(1.0)));
                c = SSI_C(1.0) / SSI_SQRT(t * t + SSI_C(1.0));
                sn = t * c;
                for (k = 0; k < ns; k++) {
                    ssi_real akp = A[k * ns + p], akq = A[k * ns + q];

                    A[k * ns + p] = c * akp - sn * akq;
                    A[k * ns + q] = sn * akp + c * akq;
                }
                for (k = 0; k < ns; k++) {
                    ssi_real apk = A[p * ns + k], aqk = A[q * ns + k];

                    A[p * ns + k] = c * apk - sn * aqk;
                    A[q * ns + k] = sn * apk + c * aqk;
                }
                for (k = 0; k < ns; k++) {
                    ssi_real vkp = V[k * ns + p], vkq = V[k * ns + q];

                    V[k * ns + p] = c * vkp - sn * vkq;
                    V[k * ns + q] = sn * vkp + c * vkq;
                }
            }
        }
    }
}

/*
 * The gauge of neutral means.  Where a combination v of the structure
 * means changes no equation (the k = 0 columns of J are null along v:
 * alpha = 0 elements that yield have a mean force independent of their
 * mean deformation), the steady states form a family along v.  Adding
 * mu (v . Gamma_0) v to the k = 0 rows pins the member with v . Gamma_0 = 0
 * and leaves every solution of that member exact: the term vanishes there.
 * ssi_hb_gauge_find reads the directions off J; ssi_hb_gauge_apply adds
 * the term to R (and J when non-NULL).
 */
/* The neutral directions from J's mean columns: column a at
 * M[r ld + a cs] for the rows r, scaled by jmax (max |J|). */
void ssi_hb_gauge_find_cols(ssi_hb *s, const ssi_real *M, int ld, int cs,
                            ssi_real jmax)
{
    const int ns = s->m->ns, n = s->n;
    ssi_real G[SSI_HB_NS_MAX * SSI_HB_NS_MAX], V[SSI_HB_NS_MAX * SSI_HB_NS_MAX];
    int a, b, r, q;

    s->ngauge = 0;
    if (s->odd || !(jmax > SSI_C(0.0)))
        return;
    for (a = 0; a < ns; a++)
        for (b = 0; b < ns; b++) {
            ssi_real v = SSI_C(0.0);

            for (r = 0; r < n; r++)
                v += (M[r * ld + a * cs] / jmax) * (M[r * ld + b * cs] / jmax);
            G[a * ns + b] = v;
        }
    ssi_hb_jacobi(ns, G, V);
    s->gmu = jmax;
    for (q = 0; q < ns; q++) {
        /* null to rounding: |J0 v| below 1e-9 of the largest entry */
        if (!(G[q * ns + q] <= SSI_C(1e-18)))
            continue;
        for (a = 0; a < ns; a++)
            s->gv[s->ngauge * ns + a] = V[a * ns + q];
        s->ngauge++;
    }
}

void ssi_hb_gauge_find(ssi_hb *s, const ssi_real *J)
{
    ssi_hb_gauge_find_cols(s, J, s->n, s->na, s->odd ? SSI_C(0.0) : ssi_maxabs_long(s->n * s->n, J));
}

void ssi_hb_gauge_apply(const ssi_hb *s, const ssi_real *X,
                        ssi_real *R, ssi_real *J)
{
    const int ns = s->m->ns, na = s->na, n = s->n, nc = s->nc;
    int q, a, b;

    for (q = 0; q < s->ngauge; q++) {
        const ssi_real *v = s->gv + (ptrdiff_t)q * ns;
        ssi_real vg = SSI_C(0.0);

        for (a = 0; a < ns; a++)
            vg += v[a] * X[(ptrdiff_t)a * nc];
        for (a = 0; a < ns; a++) {
            R[(ptrdiff_t)a * na] += s->gmu * vg * v[a];
            if (J)
                for (b = 0; b < ns; b++)
                    J[(a * na) * n + b * na] += s->gmu * v[a] * v[b];
        }
    }
}

int ssi_hb_residual_pinned(ssi_hb *s, ssi_real omega, const ssi_real *X,
                           ssi_real *R, ssi_real *J, ssi_real *dRdw)
{
    int st = ssi_hb_residual(s, omega, X, R, J, dRdw);

    if (st != SSI_SUCCESS)
        return st;
    if (J)
        ssi_hb_gauge_find(s, J);
    ssi_hb_gauge_apply(s, X, R, J);
    /* the pinning term of means near the end of the range overflows */
    if (s->ngauge > 0 && (!ssi_all_finite(s->n, R) || (J && !ssi_all_finite_long(s->n * s->n, J))))
        return SSI_ENONFINITE;
    return SSI_SUCCESS;
}

void ssi_hb_unknowns(const ssi_hb *s, const ssi_real *X, ssi_real *x)
{
    ssi_hb_gather(s, X, x);
}

void ssi_hb_set_unknowns(const ssi_hb *s, const ssi_real *x, ssi_real *X)
{
    int a = 0, i;

    for (i = 0; i < s->m->ns * s->nc; i++)
        X[i] = ssi_hb_active(s, i % s->nc) ? x[a++] : SSI_C(0.0);
}

/* J at the X of the last ssi_hb_residual call, from the pieces each
 * element left in its workspace (no new event search); sym as for
 * ssi_hb_jac_assemble. */
int ssi_hb_jacobian_last(ssi_hb *s, ssi_real *J, int sym)
{
    const int nc = s->nc;
    int e, st;

    for (e = 0; e < s->m->base.ne; e++) {
        const ssi_real *ce = s->ce + (ptrdiff_t)e * nc;
        ssi_real *dF = s->dFe + (ptrdiff_t)e * nc * nc;

        /* a period with more pieces than kept: locate its events again */
        st = s->kept[e].H == s->H
                 ? ssi_hb_bilinear_jac(s->H, ce, s->lawp[e], &s->kept[e], sym, dF, &s->ews)
                 : ssi_hb_bilinear(s->H, ce, s->lawp[e], s->T, dF, 0, &s->ews);
        if (st != SSI_SUCCESS)
            return st;
    }
    return ssi_hb_jac_assemble(s, J, sym);
}

/* The neutral directions at a symmetric X without J: its mean columns are
 * nonzero in the mean rows alone, H(0) + sum_e C_e(0) slope_e kappa_e
 * (ssi_hb_bilinear_mean_slope: dF_e's column 0 is slope_e e_0), scaled by
 * their own largest entry.  Into J as the n x ns array of the sym layout. */
void ssi_hb_gauge_means(ssi_hb *s)
{
    const ssi_dmodel *m = s->m;
    const int ns = m->ns, ne = m->base.ne, n = s->n;
    const ssi_real *sg = s->sg;
    int i, j, e;

    s->lu_ok = 0;
    for (i = 0; i < n * ns; i++)
        s->J[i] = SSI_C(0.0);
    for (i = 0; i < ns; i++)
        for (j = 0; j < ns; j++) {
            const int h = SSI_DM_H(m, i, j);
            ssi_real v = sg[h];

            for (e = 0; e < ne; e++) {
                const int ci = SSI_DM_C(m, i, e);

                v += sg[ci] * ssi_hb_bilinear_mean_slope(&s->kept[e]) * s->kappa[e * ns + j];
            }
            s->J[(ptrdiff_t)i * s->na * ns + j] = v;
        }
    ssi_hb_gauge_find_cols(s, s->J, ns, 1, ssi_maxabs_long(n * ns, s->J));
}
