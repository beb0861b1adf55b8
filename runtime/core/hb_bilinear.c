/*
 * ssi core: the periodic steady state of the bilinear element of eq. (6)
 * driven by a trig polynomial deformation, exactly (issue 11, "Element
 * forces, exactly"): reversals and yield points located, one march of the
 * play operator from the global maximum, the force harmonics integrated in
 * closed form on each piece and their Jacobian through the events.
 * docs/hb-element.md has the derivation.
 */
#include <float.h>

#include "ssi_core.h"
#include "ssi_hb_law.h"
#include "ssi_internal.h"

/* Newton on an event stops after a step below HB_STEP_TOL: the error left
 * is about K step^2 (K = |g''/2g'|), at rounding for K up to ~1/step. */
#ifdef SSI_SINGLE
#define HB_EPS FLT_EPSILON
#define HB_STEP_TOL SSI_C(3e-4)
#define HB_BIG (FLT_MAX / 64)
#else
#define HB_EPS DBL_EPSILON
#define HB_STEP_TOL SSI_C(1e-9)
#define HB_BIG (DBL_MAX / 64)
#endif
/* Bisection alone halves 2 pi/SSI_HB_NSAMP down to HB_STEP_TOL in < 40. */
#define HB_NEWTON_MAX 80
#define HB_TWO_PI (SSI_C(2.0) * SSI_PI)
/* Sample angles (i + HB_GRID_OFF) h: an irrational offset, so that the
 * zeros of symmetric signals (cos k theta at multiples of pi/2k) do not
 * fall on sample points. */
#define HB_GRID_OFF SSI_C(0.3819660112501051)
/* Whether coefficient i (layout of ssi_hb_law.h) is of an odd harmonic. */
#define HB_ODD_INDEX(i) ((((i) + 1) / 2) % 2 == 1)

/* v = d, d', d'', d''' at theta (cos/sin k theta by rotation). */
static void hb_eval4(int H, const ssi_real *c, ssi_real th, ssi_real *v)
{
    const ssi_real c1 = SSI_COS(th), s1 = SSI_SIN(th);
    ssi_real ck = c1, sk = s1, t, u, w, kf;
    ssi_real d0 = c[0], d1 = SSI_C(0.0), d2 = SSI_C(0.0), d3 = SSI_C(0.0);
    int k;

    for (k = 1; k <= H; k++) {
        const int ia = 2 * k - 1;
        const ssi_real a = c[ia], b = c[ia + 1];
        kf = (ssi_real)k;
        u = a * ck + b * sk;
        w = b * ck - a * sk;
        d0 += u;
        d1 += kf * w;
        d2 -= kf * kf * u;
        d3 -= kf * kf * kf * w;
        t = ck * c1 - sk * s1;
        sk = sk * c1 + ck * s1;
        ck = t;
    }
    v[0] = d0;
    v[1] = d1;
    v[2] = d2;
    v[3] = d3;
}

int ssi_hb_eval(int H, const ssi_real *c, ssi_real theta, ssi_real *d, ssi_real *dd)
{
    ssi_real v[4];

    if (H < 0 || H > SSI_HB_H_MAX || c == 0 || d == 0)
        return SSI_EBADPARAM;
    hb_eval4(H, c, theta, v);
    *d = v[0];
    if (dd != 0)
        *dd = v[1];
    return SSI_SUCCESS;
}

/* A zero of v[which] - target (v from hb_eval4) in [a, b], where it takes
 * fa and fb of opposite signs, from x0 (regula falsi when x0 is not inside):
 * Halley on v[which + 1], v[which + 2] (which < 2; Newton for which = 2),
 * bisecting whenever a step leaves the shrinking bracket.  *dval
 * (nullable) gets d at the zero, from the last evaluation's Taylor
 * expansion when the last step was short, else evaluated. */
static ssi_real hb_zero(int H, const ssi_real *c, int which, ssi_real target,
                        ssi_real a, ssi_real b, ssi_real fa, ssi_real fb,
                        ssi_real x0, ssi_real *dval)
{
    ssi_real v[4], x, f, step = SSI_C(0.0), xn;
    const int neg_a = fa < SSI_C(0.0);
    int it, fresh = 0;

    if (fa == SSI_C(0.0) || fb == SSI_C(0.0)) {
        x = fa == SSI_C(0.0) ? a : b;
    } else {
        x = x0 > a && x0 < b ? x0 : a + (b - a) * fa / (fa - fb);
        if (!(x > a && x < b))
            x = SSI_C(0.5) * (a + b);
        for (it = 0; it < HB_NEWTON_MAX; it++) {
            hb_eval4(H, c, x, v);
            f = v[which] - target;
            if (f == SSI_C(0.0)) {
                step = SSI_C(0.0);
                fresh = 1;
                break;
            }
            if ((f < SSI_C(0.0)) == neg_a)
                a = x;
            else
                b = x;
            step = v[which + 1] != SSI_C(0.0) ? -f / v[which + 1] : b - a;
            if (which < 2 && v[which + 1] != SSI_C(0.0)) {
                /* Halley: the Newton step corrected by the curvature, kept
                 * where the correction is mild (|half the step's change in
                 * slope| below half the slope) */
                const ssi_real q = SSI_C(0.5) * step * v[which + 2] / v[which + 1];

                if (SSI_FABS(q) < SSI_C(0.5))
                    step /= SSI_C(1.0) + q;
            }
            if (SSI_FABS(step) <= HB_STEP_TOL) {
                /* converged: accepted even where x + step rounds onto an
                 * end of the bracket */
                xn = x + step;
                xn = xn < a ? a : (xn > b ? b : xn);
                step = xn - x;
                x = xn;
                fresh = 1;
                break;
            }
            xn = x + step;
            if (!(xn > a && xn < b))
                xn = SSI_C(0.5) * (a + b);
            step = xn - x;
            x = xn;
            if (b - a <= HB_STEP_TOL)
                break;
        }
    }
    if (dval != 0) {
        if (fresh && SSI_FABS(step) <= HB_STEP_TOL) {
            *dval = v[0] + step * (v[1] + SSI_C(0.5) * step * v[2]);
        } else {
            hb_eval4(H, c, x, v);
            *dval = v[0];
        }
    }
    return x;
}

/* z_i = d'(t_i) + i d''(t_i) at the m = SSI_HB_NSAMP(H) sample angles t_i
 * = (i + HB_GRID_OFF) h, h = 2 pi/m, into ws->sre, ws->sim: z is a complex
 * trig polynomial with coefficients (P_k + i Q_k)/2 at e^{ik theta} and
 * (conj P_k + i conj Q_k)/2 at e^{-ik theta}, P_k = ik X_k and Q_k =
 * -k^2 X_k (X_k = c_{2k-1} - i c_{2k}), so one radix-2 FFT of size m (m >
 * 2H, a power of two) gives all the samples.  Twiddles: the first octant
 * by rotation, the rest by symmetry.  With m >= 4H + 4 the coefficients
 * sit at k and m - k (k <= H), so each pair (i, i + m/2) of the first
 * butterflies holds one of them at most: they go straight to their
 * bit-reversed places, that pass done, (z, z) for i = k and (z, -z) for
 * i + m/2 = m - k (exactly what the butterfly with twiddle 1 gives). */
static void hb_sample_fft(ssi_hb_elem_ws *ws, int H, const ssi_real *c, int m)
{
    ssi_real *re = ws->sre, *im = ws->sim, *wr = ws->twr, *wi = ws->twi;
    const ssi_real h = HB_TWO_PI / (ssi_real)m, ph = HB_GRID_OFF * h;
    const ssi_real c1 = SSI_COS(ph), s1 = SSI_SIN(ph), ch = SSI_COS(h), sh = SSI_SIN(h);
    const int m2 = m / 2, m4 = m / 4, m8 = m / 8;
    ssi_real ck = c1, sk = s1, t, ur, ui, vr, vi, zr, zi;
    int k, i, j, bit, len, half, step, pp, pm;

    for (i = 0; i < m; i++)
        re[i] = im[i] = SSI_C(0.0);
    for (k = 1; k <= H; k++) {
        const int ia = 2 * k - 1;
        const ssi_real a = c[ia], b = c[ia + 1], kf = (ssi_real)k, k2 = kf * kf;
        const ssi_real pr = kf * b, pim = kf * a, qr = -k2 * a, qi = k2 * b;
        const ssi_real zpr = SSI_C(0.5) * (pr - qi), zpi = SSI_C(0.5) * (pim + qr);
        const ssi_real zmr = SSI_C(0.5) * (pr + qi), zmi = SSI_C(0.5) * (qr - pim);

        /* the bit-reversed places of k and m/2 - k (the pair of m - k) */
        for (pp = 0, pm = 0, bit = 1, j = m2; bit < m; bit <<= 1, j >>= 1) {
            pp |= (k & bit) ? j : 0;
            pm |= ((m2 - k) & bit) ? j : 0;
        }
        /* times e^{+-ik ph}: the grid's offset */
        zr = zpr * ck - zpi * sk;
        zi = zpr * sk + zpi * ck;
        re[pp] = re[pp + 1] = zr;
        im[pp] = im[pp + 1] = zi;
        zr = zmr * ck + zmi * sk;
        zi = zmi * ck - zmr * sk;
        re[pm] = zr;
        im[pm] = zi;
        re[pm + 1] = -zr;
        im[pm + 1] = -zi;
        t = ck * c1 - sk * s1;
        sk = sk * c1 + ck * s1;
        ck = t;
    }
    /* w_t = e^{2 pi i t/m}, t < m/2 */
    wr[0] = SSI_C(1.0);
    wi[0] = SSI_C(0.0);
    for (i = 1; i <= m8; i++) {
        wr[i] = wr[i - 1] * ch - wi[i - 1] * sh;
        wi[i] = wi[i - 1] * ch + wr[i - 1] * sh;
    }
    for (i = m8 + 1; i <= m4; i++) {
        wr[i] = wi[m4 - i];
        wi[i] = wr[m4 - i];
    }
    for (i = m4 + 1; i < m2; i++) {
        wr[i] = -wi[i - m4];
        wi[i] = wr[i - m4];
    }
    /* the butterflies after the first (decimation in time): the second,
     * its twiddles 1 and i, without multiplications (bit for bit the
     * general butterfly's), then the rest */
    for (i = 0; i < m; i += 4) {
        ur = re[i];
        ui = im[i];
        re[i] = ur + re[i + 2];
        im[i] = ui + im[i + 2];
        re[i + 2] = ur - re[i + 2];
        im[i + 2] = ui - im[i + 2];
        ur = re[i + 1];
        ui = im[i + 1];
        vr = -im[i + 3];
        vi = re[i + 3];
        re[i + 1] = ur + vr;
        im[i + 1] = ui + vi;
        re[i + 3] = ur - vr;
        im[i + 3] = ui - vi;
    }
    for (len = 8; len <= m; len <<= 1) {
        half = len / 2;
        step = m / len;
        for (i = 0; i < m; i += len) {
            for (j = 0; j < half; j++) {
                const int p = i + j, q = p + half, w = j * step;
                const ssi_real tr = wr[w], ti = wi[w];

                vr = re[q] * tr - im[q] * ti;
                vi = re[q] * ti + im[q] * tr;
                ur = re[p];
                ui = im[p];
                re[p] = ur + vr;
                im[p] = ui + vi;
                re[q] = ur - vr;
                im[q] = ui - vi;
            }
        }
    }
}

static void hb_add_rev(ssi_hb_elem_ws *ws, int H, const ssi_real *c,
                       ssi_real a, ssi_real b, ssi_real fa, ssi_real fb, ssi_real x0)
{
    ssi_real d;
    const ssi_real t = hb_zero(H, c, 1, SSI_C(0.0), a, b, fa, fb, x0, &d);

    if (ws->nrev >= SSI_HB_REV_MAX)
        return;
    ws->rev_theta[ws->nrev] = t;
    ws->rev_d[ws->nrev] = d;
    ws->rev_max[ws->nrev] = (signed char)(fa >= SSI_C(0.0));
    ws->nrev++;
}

/* The zero in (ta, tb) of the cubic through g and its slope g2 at both
 * ends (cubic Hermite, error O(h^4)), by Newton on the cubic from the
 * regula falsi point; ta when it does not settle inside: hb_zero's start. */
static ssi_real hb_hermite_root(ssi_real ta, ssi_real tb, ssi_real ga, ssi_real gb,
                                ssi_real g2a, ssi_real g2b)
{
    const ssi_real h = tb - ta, ma = h * g2a, mb = h * g2b;
    ssi_real u = ga / (ga - gb), p, dp, u2, u3;
    int it;

    for (it = 0; it < 6; it++) {
        u2 = u * u;
        u3 = u2 * u;
        p = (SSI_C(2.0) * u3 - SSI_C(3.0) * u2 + SSI_C(1.0)) * ga + (u3 - SSI_C(2.0) * u2 + u) * ma +
            (SSI_C(3.0) * u2 - SSI_C(2.0) * u3) * gb + (u3 - u2) * mb;
        dp = (SSI_C(6.0) * u2 - SSI_C(6.0) * u) * (ga - gb) +
             (SSI_C(3.0) * u2 - SSI_C(4.0) * u + SSI_C(1.0)) * ma + (SSI_C(3.0) * u2 - SSI_C(2.0) * u) * mb;
        if (!(dp != SSI_C(0.0)))
            return ta;
        u -= p / dp;
        if (!(u > SSI_C(0.0) && u < SSI_C(1.0)))
            return ta;
    }
    return ta + u * h;
}

/* The one reversal of [ta, tb], where d' changes sign once (ends ga, gb,
 * slopes g2a, g2b), refined from the Hermite cubic's zero. */
static void hb_add_one(ssi_hb_elem_ws *ws, int H, const ssi_real *c, ssi_real ta, ssi_real tb,
                       ssi_real ga, ssi_real gb, ssi_real g2a, ssi_real g2b)
{
    hb_add_rev(ws, H, c, ta, tb, ga, gb, hb_hermite_root(ta, tb, ga, gb, g2a, g2b));
}

/* Bounds on d's derivatives (hb_reversals): |d'''| <= d3, |d''''| <= d4,
 * and the rounding of the sampled d' (r1) and d'' (r2). */
typedef struct hb_bounds {
    ssi_real d3, d4, r1, r2;
} hb_bounds;

/* The bisection of a sampling interval (hb_interval) stops at width
 * h/2^HB_SUB_DEPTH, and after HB_SUB_BUDGET(m) midpoints in one call. */
#define HB_SUB_DEPTH 12
#define HB_SUB_BUDGET(m) (8 * (m))

/* The reversals of [ta, tb] by the sampling alone: a sign change of d' is
 * one; equal signs hold a pair where s d'' goes from - to + (an interior
 * minimum of s d') and d' changes sign there.  What the bisection falls
 * back on at its finest width or when its budget is spent. */
static void hb_interval_leaf(ssi_hb_elem_ws *ws, int H, const ssi_real *c, ssi_real thr,
                             ssi_real ta, ssi_real tb, ssi_real ga, ssi_real gb,
                             ssi_real g2a, ssi_real g2b)
{
    const ssi_real s = ga >= SSI_C(0.0) ? SSI_C(1.0) : SSI_C(-1.0);
    ssi_real v[4], rho;

    if ((ga >= SSI_C(0.0)) != (gb >= SSI_C(0.0))) {
        hb_add_one(ws, H, c, ta, tb, ga, gb, g2a, g2b);
    } else if (!(s * ga > thr && s * gb > thr) && s * g2a < SSI_C(0.0) &&
               s * g2b > SSI_C(0.0)) {
        rho = hb_zero(H, c, 2, SSI_C(0.0), ta, tb, g2a, g2b, ta, 0);
        hb_eval4(H, c, rho, v);
        if ((v[1] >= SSI_C(0.0)) != (ga >= SSI_C(0.0))) {
            hb_add_rev(ws, H, c, ta, rho, ga, v[1], ta);
            hb_add_rev(ws, H, c, rho, tb, v[1], gb, ta);
        }
    }
}

/* The thresholds of hb_decide's tests at width w: the dip bound of d'
 * (thr), the margin of d'' (thr2) and the change of d' that rules out a
 * zero of d'' (thr3), each with the samples' rounding. */
typedef struct hb_thr {
    ssi_real thr, thr2, thr3;
} hb_thr;

static void hb_thresholds(const hb_bounds *bd, ssi_real w, hb_thr *t)
{
    const ssi_real w2 = w * w / SSI_C(8.0);

    t->thr = bd->d3 * w2 + bd->r1;
    t->thr2 = bd->d4 * w2 + bd->r2;
    t->thr3 = SSI_C(4.0) * bd->d3 * w2 + SSI_C(2.0) * bd->r1;
}

/* How many reversals an interval [a, b] of width w holds, from d' (fa,
 * fb) and d'' (f2a, f2b) at its ends: 0, 1, or 2 for undecided.
 *  - Where d' keeps its sign s and s d' > d3 w^2/8 at both ends, no dip of
 *    d' reaches 0 (|d'''| <= d3): none.
 *  - Where d'' keeps one sign, d' is monotone: one reversal if d' changes
 *    sign, none otherwise.  d'' keeps its sign where it exceeds d4 w^2/8 at
 *    both ends with one sign (the most |d''''| <= d4 lets it fall inside),
 *    or where |d'(b) - d'(a)| > d3 w^2/2 (a zero of d'' inside would bound
 *    |d''| by d3 |theta - zero|, and the change of d' by d3 w^2/2).
 *  - Otherwise undecided: a sign change can hide three zeros and equal
 *    signs two, with d'' changing sign twice inside (a shallow dip next to
 *    a reversal). */
static int hb_decide(const hb_thr *t, ssi_real fa, ssi_real fb, ssi_real f2a, ssi_real f2b)
{
    const int change = (fa >= SSI_C(0.0)) != (fb >= SSI_C(0.0));

    /* the common case first: d' far from 0 at both ends, with one sign */
    if (!change && (fa >= SSI_C(0.0) ? fa > t->thr && fb > t->thr : fa < -t->thr && fb < -t->thr))
        return 0;
    /* d'' of one sign */
    if ((f2a > t->thr2 && f2b > t->thr2) || (f2a < -t->thr2 && f2b < -t->thr2) ||
        SSI_FABS(fb - fa) > t->thr3)
        return change;
    return 2;
}

/* The reversals of a sampling interval [ta, tb] that hb_decide leaves
 * undecided, in ascending order: the current interval is halved, its left
 * half decided first, then the right one, each halved again while
 * undecided, down to width (tb - ta)/2^HB_SUB_DEPTH or until the call's
 * budget is spent, where hb_interval_leaf decides. */
static void hb_interval(ssi_hb_elem_ws *ws, int H, const ssi_real *c, const hb_bounds *bd,
                        int *budget, ssi_real ta, ssi_real tb, ssi_real ga, ssi_real gb,
                        ssi_real g2a, ssi_real g2b)
{
    /* the right ends still ahead, nearest last (angle, d', d''): the
     * current interval is [a, et[top - 1]]; each one is half the width of
     * the one below it */
    ssi_real et[HB_SUB_DEPTH + 1], e1[HB_SUB_DEPTH + 1], e2[HB_SUB_DEPTH + 1], v[4];
    ssi_real a = ta, fa = ga, f2a = g2a;
    const ssi_real wmin = (tb - ta) / (ssi_real)(1L << HB_SUB_DEPTH);
    int top = 1, r, first = 1;
    hb_thr t;

    et[0] = tb;
    e1[0] = gb;
    e2[0] = g2b;
    while (top > 0) {
        const ssi_real b = et[top - 1], fb = e1[top - 1], f2b = e2[top - 1];

        hb_thresholds(bd, b - a, &t);
        r = first ? 2 : hb_decide(&t, fa, fb, f2a, f2b);
        first = 0;
        if (r == 2 && (b - a <= wmin || top > HB_SUB_DEPTH || *budget <= 0)) {
            hb_interval_leaf(ws, H, c, t.thr, a, b, fa, fb, f2a, f2b);
            r = 0;
        } else if (r == 1) {
            hb_add_one(ws, H, c, a, b, fa, fb, f2a, f2b);
        }
        if (r < 2) {
            /* on to the interval right of b */
            a = b;
            fa = fb;
            f2a = f2b;
            top--;
            continue;
        }
        (*budget)--;
        et[top] = SSI_C(0.5) * (a + b);
        hb_eval4(H, c, et[top], v);
        e1[top] = v[1];
        e2[top] = v[2];
        top++;
    }
}

/* All reversals: the zeros of d' where it changes sign, interval by
 * interval of the sampling grid (hb_interval), in ascending order.  The
 * bounds D3 = sum k^3 (|a_k| + |b_k|) >= |d'''| and D4 = sum k^4 (...) >=
 * |d''''| decide where an interval may hide zeros between its samples;
 * those intervals are bisected.  A zero is missed only inside an interval
 * of width h/2^HB_SUB_DEPTH where neither bound decides (or after the
 * budget is spent), a dip of depth below D3 (h/2^HB_SUB_DEPTH)^2/8. */
static void hb_reversals(ssi_hb_elem_ws *ws, int H, const ssi_real *c)
{
    const int m = SSI_HB_NSAMP(H);
    const ssi_real h = HB_TWO_PI / (ssi_real)m;
    ssi_real d2 = SSI_C(0.0), d1 = SSI_C(0.0), kf, t;
    ssi_real ta, tb, ga, gb, g2a, g2b;
    hb_bounds bd;
    hb_thr t0;
    int i, k, r, budget = HB_SUB_BUDGET(m);

    bd.d3 = bd.d4 = SSI_C(0.0);
    for (k = 1; k <= H; k++) {
        const int ia = 2 * k - 1;

        kf = (ssi_real)k;
        t = SSI_FABS(c[ia]) + SSI_FABS(c[ia + 1]);
        d1 += kf * t;
        d2 += kf * kf * t;
        bd.d3 += kf * kf * kf * t;
        bd.d4 += kf * kf * kf * kf * t;
    }
    /* + rounding of the sampled d' and d'' themselves (the FFT mixes d''
     * into d' and d' into d'') */
    bd.r1 = SSI_C(64.0) * HB_EPS * (d1 + d2);
    bd.r2 = SSI_C(64.0) * HB_EPS * (d1 + d2 + bd.d3);
    hb_thresholds(&bd, h, &t0);
    ws->nrev = 0;
    hb_sample_fft(ws, H, c, m);
    ta = HB_GRID_OFF * h;
    ga = ws->sre[0];
    g2a = ws->sim[0];
    for (i = 1; i <= m; i++) {
        tb = ((ssi_real)i + HB_GRID_OFF) * h;
        gb = ws->sre[i < m ? i : 0];
        g2b = ws->sim[i < m ? i : 0];
        /* most sampling intervals are decided by their samples */
        r = hb_decide(&t0, ga, gb, g2a, g2b);
        if (r == 1)
            hb_add_one(ws, H, c, ta, tb, ga, gb, g2a, g2b);
        else if (r == 2)
            hb_interval(ws, H, c, &bd, &budget, ta, tb, ga, gb, g2a, g2b);
        ta = tb;
        ga = gb;
        g2a = g2b;
    }
}

/* Where the cubic with zero slopes at both ends (d between two reversals,
 * d(ta) = da, d(tb) = db) takes the value y: hb_zero's start for a yield
 * point, 3u^2 - 2u^3 = (y - da)/(db - da) by Newton from the linear guess. */
static ssi_real hb_monotone_root(ssi_real ta, ssi_real tb, ssi_real da, ssi_real db, ssi_real y)
{
    const ssi_real r = (y - da) / (db - da);
    ssi_real u = r, dp;
    int it;

    if (!(r > SSI_C(0.0) && r < SSI_C(1.0)))
        return ta;
    for (it = 0; it < 6; it++) {
        dp = SSI_C(6.0) * u * (SSI_C(1.0) - u);
        if (!(dp > SSI_C(0.0)))
            return ta;
        u -= (u * u * (SSI_C(3.0) - SSI_C(2.0) * u) - r) / dp;
        if (!(u > SSI_C(0.0) && u < SSI_C(1.0)))
            return ta;
    }
    return ta + u * (tb - ta);
}

/* The play operator once around the period from the global maximum
 * (index imax), where the periodic state has xp = dmax - 1 when dmax -
 * dmin > 2: docs/hb-element.md shows that any state is mapped onto
 * it by one period.  Fills the pieces; returns the number of yield points. */
static int hb_march(ssi_hb_elem_ws *ws, int H, const ssi_real *c, int imax)
{
    const int nrev = ws->nrev;
    const ssi_real t0 = ws->rev_theta[imax];
    ssi_real xp = ws->rev_d[imax] - SSI_C(1.0), ta, tb, s, ty, dy;
    int i, cur, nxt, nseg = 1, nyield = 0;

    ws->seg_theta[0] = t0;
    ws->seg_val[0] = xp;
    for (i = 0; i < nrev; i++) {
        cur = (imax + i) % nrev;
        nxt = (cur + 1) % nrev;
        ta = ws->rev_theta[cur] + (cur < imax ? HB_TWO_PI : SSI_C(0.0));
        tb = i == nrev - 1 ? t0 + HB_TWO_PI
                           : ws->rev_theta[nxt] + (nxt < imax ? HB_TWO_PI : SSI_C(0.0));
        s = ws->rev_max[cur] ? SSI_C(-1.0) : SSI_C(1.0);
        if (s * (ws->rev_d[nxt] - xp) - SSI_C(1.0) > SSI_C(0.0) &&
            nseg + 2 <= SSI_HB_SEG_MAX) {
            dy = ws->rev_d[cur] - xp - s;
            ty = s * dy >= SSI_C(0.0)
                     ? ta
                     : hb_zero(H, c, 0, xp + s, ta, tb, dy, ws->rev_d[nxt] - xp - s,
                               hb_monotone_root(ta, tb, ws->rev_d[cur], ws->rev_d[nxt], xp + s),
                               0);
            ws->seg_theta[nseg] = ty;
            ws->seg_val[nseg] = s;
            nseg++;
            nyield++;
            xp = ws->rev_d[nxt] - s;
            if (i < nrev - 1) {
                ws->seg_theta[nseg] = tb;
                ws->seg_val[nseg] = xp;
                nseg++;
            }
        }
    }
    ws->seg_theta[nseg] = t0 + HB_TWO_PI;
    ws->nseg = nseg;
    return nyield;
}

/* tr[2m-2], tr[2m-1] = cos m theta, sin m theta for m = 1..mm (rotation:
 * its error, ~m eps, is below the m theta eps that the rounding of theta
 * itself leaves in cos m theta). */
static void hb_trig(int mm, ssi_real th, ssi_real *tr)
{
    const ssi_real c1 = SSI_COS(th), s1 = SSI_SIN(th);
    ssi_real ck = c1, sk = s1, t;
    int m;

    for (m = 1; m <= mm; m++) {
        tr[2 * m - 2] = ck;
        tr[2 * m - 1] = sk;
        t = ck * c1 - sk * s1;
        sk = sk * c1 + ck * s1;
        ck = t;
    }
}

/* F and dF (each nullable) from the pieces: the closed-form integrals of
 * f phi_i piece by piece (f = d - (1 - alpha) xp elastic, alpha d +
 * (1 - alpha) s yielding), as F = c - (1 - alpha) int_Y d phi_i/N_i + sum of
 * the constant parts; *xpm gets the mean offset.  odd: dF's column 0 and
 * its odd rows' odd columns only, the rest left 0 (ssi_hb_bilinear_jac). */
static void hb_assemble(ssi_hb_elem_ws *ws, int H, const ssi_real *c, ssi_real alpha,
                        ssi_real *F, ssi_real *dF, int odd, ssi_real *xpm)
{
    const int n = SSI_HB_NC(H), nseg = ws->nseg, h2 = 2 * H;
    const ssi_real om = SSI_C(1.0) - alpha, ipi = SSI_C(1.0) / SSI_PI;
    ssi_real *ta = ws->trig[0], *tb = ws->trig[1], *sw, *mu = ws->mu, *phi = ws->phi;
    /* yc[m] = int_Y cos m theta, ys[m] = int_Y sin m theta, m = -2H..2H,
     * summed as m yc[m], m ys[m] over the yield pieces, divided once */
    ssi_real *yc = ws->ymom[0] + h2, *ys = ws->ymom[1] + h2;
    ssi_real len, e, sd, xpint = SSI_C(0.0), mf[SSI_HB_H_MAX + 1];
    int i, j, k, l, m, seg;

    if (F != 0)
        for (i = 0; i < n; i++)
            F[i] = SSI_C(0.0);
    if (dF != 0)
        for (i = 0; i < n * n; i++)
            dF[i] = SSI_C(0.0);
    for (m = -h2; m <= h2; m++)
        yc[m] = ys[m] = SSI_C(0.0);
    for (m = 1; m <= H; m++)
        mf[m] = ipi / (ssi_real)m;
    hb_trig(h2, ws->seg_theta[0], ta);
    for (seg = 0; seg < nseg; seg++) {
        len = ws->seg_theta[seg + 1] - ws->seg_theta[seg];
        hb_trig(h2, ws->seg_theta[seg + 1], tb);
        /* mu_i = int_piece phi_i / N_i */
        mu[0] = len / HB_TWO_PI;
        for (m = 1; m <= H; m++) {
            const int im = 2 * m - 1;
            mu[im] = (tb[im] - ta[im]) * mf[m];
            mu[im + 1] = (ta[im - 1] - tb[im - 1]) * mf[m];
        }
        if (seg % 2 == 0) {
            e = -om * ws->seg_val[seg];
            xpint += ws->seg_val[seg] * len;
            if (dF != 0 && om != SSI_C(0.0)) {
                /* the offset's derivative phi_j at the piece's start */
                phi[0] = SSI_C(1.0);
                for (j = 1; j < n; j++)
                    phi[j] = ta[j - 1];
                for (i = 0; i < n; i++) {
                    const ssi_real w = om * mu[i];
                    const int i0 = i * n;

                    if (!odd) {
                        for (j = 0; j < n; j++)
                            dF[i0 + j] -= w * phi[j];
                        continue;
                    }
                    dF[i0] -= w * phi[0];
                    if (HB_ODD_INDEX(i))
                        for (j = 1; j < n; j += 4) {
                            dF[i0 + j] -= w * phi[j];
                            dF[i0 + j + 1] -= w * phi[j + 1];
                        }
                }
            }
        } else {
            e = om * ws->seg_val[seg];
            /* int_piece d = sum_i c_i N_i mu_i */
            sd = HB_TWO_PI * c[0] * mu[0];
            for (i = 1; i < n; i++)
                sd += SSI_PI * c[i] * mu[i];
            xpint += sd - ws->seg_val[seg] * len;
            yc[0] += len;
            for (m = 1; m <= h2; m++) {
                const int im = 2 * m - 1;
                yc[m] += tb[im] - ta[im];
                ys[m] += ta[im - 1] - tb[im - 1];
            }
        }
        if (F != 0)
            for (i = 0; i < n; i++)
                F[i] += e * mu[i];
        sw = ta;
        ta = tb;
        tb = sw;
    }
    /* int_Y phi_i phi_j by product-to-sum (phi_0 as cos 0 theta):
     *   cos k cos l: (C(k-l) + C(k+l))/2    sin k sin l: (C(k-l) - C(k+l))/2
     *   cos k sin l: (S(k+l) - S(k-l))/2    sin k cos l: (S(k+l) + S(k-l))/2
     * then F_i = c_i - (1 - alpha)/N_i int_Y d phi_i + (the sum above). */
    for (m = 1; m <= h2; m++) {
        yc[m] /= (ssi_real)m;
        ys[m] /= (ssi_real)m;
        yc[-m] = yc[m];
        ys[-m] = -ys[m];
    }
    for (k = 0; k <= H; k++) {
        const int rc = k == 0 ? 0 : 2 * k - 1, rs = rc + 1;
        const ssi_real wc = om / (k == 0 ? HB_TWO_PI : SSI_PI), wsn = om / SSI_PI;
        const ssi_real *yck = yc + k, *ysk = ys + k;
        const int r0 = rc * n, s0 = rs * n;
        /* odd: an even row takes column 0 alone, an odd one the odd l */
        const int l1 = odd && k % 2 == 0 ? H + 1 : 1, dl = odd ? 2 : 1;

        if (F != 0) {
            ssi_real accc = yck[0] * c[0], accs = ysk[0] * c[0];

            for (l = 1; l <= H; l++) {
                const int il = 2 * l - 1;
                const ssi_real cm = yck[-l], cp = yck[l], sm = ysk[-l], sp = ysk[l];
                accc += SSI_C(0.5) * ((cm + cp) * c[il] + (sp - sm) * c[il + 1]);
                accs += SSI_C(0.5) * ((sp + sm) * c[il] + (cm - cp) * c[il + 1]);
            }
            F[rc] += c[rc] - wc * accc;
            if (k > 0)
                F[rs] += c[rs] - wsn * accs;
        }
        if (dF == 0)
            continue;
        dF[r0] -= wc * yck[0];
        for (l = l1; l <= H; l += dl) {
            const int il = 2 * l - 1;
            dF[r0 + il] -= SSI_C(0.5) * wc * (yck[-l] + yck[l]);
            dF[r0 + il + 1] -= SSI_C(0.5) * wc * (ysk[l] - ysk[-l]);
        }
        if (k == 0)
            continue;
        dF[s0] -= wsn * ysk[0];
        for (l = l1; l <= H; l += dl) {
            const int il = 2 * l - 1;
            dF[s0 + il] -= SSI_C(0.5) * wsn * (ysk[l] + ysk[-l]);
            dF[s0 + il + 1] -= SSI_C(0.5) * wsn * (yck[-l] - yck[l]);
        }
    }
    if (dF != 0)
        for (i = 0; i < n; i++)
            if (!odd || i == 0 || HB_ODD_INDEX(i))
                dF[i * n + i] += SSI_C(1.0);
    *xpm = xpint / HB_TWO_PI;
}

/* dF of an element that stays elastic: the identity, less the gauge
 * offset's dependence on the extremum that sets it (has_src; section
 * "Gauge" of ssi_hb_law.h), at src_theta (has_angle; 0: d is constant). */
static void hb_elastic_dF(ssi_hb_elem_ws *ws, int H, ssi_real alpha, int has_src,
                          int has_angle, ssi_real src_theta, ssi_real *dF)
{
    const int n = SSI_HB_NC(H);
    int i, j;

    for (i = 0; i < n * n; i++)
        dF[i] = SSI_C(0.0);
    for (i = 0; i < n; i++)
        dF[i * n + i] = SSI_C(1.0);
    if (!has_src)
        return;
    dF[0] -= SSI_C(1.0) - alpha;
    if (!has_angle)
        return;
    hb_trig(H, src_theta, ws->trig[0]);
    for (j = 1; j < n; j++)
        dF[j] -= (SSI_C(1.0) - alpha) * ws->trig[0][j - 1];
}

int ssi_hb_bilinear(int H, const ssi_real *c, ssi_real alpha, ssi_real *F, ssi_real *dF,
                    ssi_hb_elem_info *info, ssi_hb_elem_ws *ws)
{
    ssi_real dmax, dmin, xp, lo, hi, bound, v[4];
    int n, i, imax = 0, imin = 0, nyield = 0, yielding;

    if (H < 1 || H > SSI_HB_H_MAX || c == 0 || F == 0 || ws == 0 ||
        !(alpha >= SSI_C(0.0) && alpha <= SSI_C(1.0)))
        return SSI_EBADPARAM;
    n = SSI_HB_NC(H);
    ws->last_H = 0;
    if (!ssi_all_finite(n, c))
        return SSI_EBADPARAM;
    /* sum (k+1)^3 |c_k| bounds d and its first three derivatives (D3 of
     * hb_reversals) and keeps the sampled search and the integrals in
     * range; beyond it they would overflow */
    for (i = 0, bound = SSI_C(0.0); i < n; i++) {
        const int k1 = (i + 3) / 2;

        bound += (ssi_real)(k1 * k1 * k1) * SSI_FABS(c[i]);
    }
    if (!(bound <= HB_BIG))
        return SSI_ENONFINITE;

    hb_reversals(ws, H, c);
    if (ws->nrev == 0) {
        hb_eval4(H, c, SSI_C(0.0), v);
        dmax = dmin = v[0];
    } else {
        for (i = 1; i < ws->nrev; i++) {
            if (ws->rev_d[i] > ws->rev_d[imax])
                imax = i;
            if (ws->rev_d[i] < ws->rev_d[imin])
                imin = i;
        }
        dmax = ws->rev_d[imax];
        dmin = ws->rev_d[imin];
    }
    yielding = dmax - dmin > SSI_C(2.0);

    if (yielding) {
        nyield = hb_march(ws, H, c, imax);
        hb_assemble(ws, H, c, alpha, F, dF, 0, &xp);
        ws->src = -1;
    } else {
        /* the gauge: the offset a virgin element (xp = 0) reaches */
        lo = dmax - SSI_C(1.0);
        hi = dmin + SSI_C(1.0);
        xp = lo > SSI_C(0.0) ? lo : (hi < SSI_C(0.0) ? hi : SSI_C(0.0));
        ws->src = lo > SSI_C(0.0) ? imax : (hi < SSI_C(0.0) ? imin : -1);
        for (i = 0; i < n; i++)
            F[i] = c[i];
        F[0] -= (SSI_C(1.0) - alpha) * xp;
        if (dF != 0)
            hb_elastic_dF(ws, H, alpha, ws->src >= 0, ws->nrev,
                          ws->src >= 0 && ws->nrev > 0 ? ws->rev_theta[ws->src] : SSI_C(0.0), dF);
        ws->nseg = 1;
        ws->seg_theta[0] = ws->nrev > 0 ? ws->rev_theta[imax] : SSI_C(0.0);
        ws->seg_theta[1] = ws->seg_theta[0] + HB_TWO_PI;
        ws->seg_val[0] = xp;
    }
    /* coefficients near the end of the range overflow d's extremes or the
     * integrals (dF is bounded by the basis alone) */
    v[0] = dmax;
    v[1] = dmin;
    if (!ssi_all_finite(n, F) || !ssi_all_finite(2, v))
        return SSI_ENONFINITE;
    ws->yielding = yielding;
    ws->last_alpha = alpha;
    for (i = 0; i < n; i++)
        ws->last_c[i] = c[i];
    ws->last_H = H;
    if (info != 0) {
        info->dmax = dmax;
        info->dmin = dmin;
        info->peak = SSI_FABS(dmax) > SSI_FABS(dmin) ? SSI_FABS(dmax) : SSI_FABS(dmin);
        info->offset_mean = xp;
        info->yielding = yielding;
        info->nevents = ws->nrev + nyield;
        info->yield_frac = SSI_C(0.0);
        for (i = 1; yielding && i < ws->nseg; i += 2)
            info->yield_frac += ws->seg_theta[i + 1] - ws->seg_theta[i];
        info->yield_frac /= HB_TWO_PI;
    }
    return SSI_SUCCESS;
}

int ssi_hb_bilinear_keep(const ssi_hb_elem_ws *ws, ssi_hb_elem_kept *kp)
{
    int i;

    if (kp == 0)
        return 0;
    kp->H = 0;
    if (ws == 0 || ws->last_H < 1 || ws->last_H > SSI_HB_H_MAX || ws->nseg > SSI_HB_KEEP_MAX)
        return 0;
    kp->nseg = ws->nseg;
    kp->yielding = ws->yielding;
    kp->has_src = ws->src >= 0;
    kp->has_angle = ws->src >= 0 && ws->nrev > 0;
    kp->src_theta = kp->has_angle ? ws->rev_theta[ws->src] : SSI_C(0.0);
    kp->alpha = ws->last_alpha;
    for (i = 0; i < SSI_HB_NC(ws->last_H); i++)
        kp->c[i] = ws->last_c[i];
    for (i = 0; i <= ws->nseg; i++)
        kp->seg_theta[i] = ws->seg_theta[i];
    for (i = 0; i < ws->nseg; i++)
        kp->seg_val[i] = ws->seg_val[i];
    kp->H = ws->last_H;
    return 1;
}

ssi_real ssi_hb_bilinear_mean_slope(const ssi_hb_elem_kept *kp)
{
    if (kp == 0 || kp->H < 1)
        return SSI_C(-1.0);
    return kp->yielding || kp->has_src ? kp->alpha : SSI_C(1.0);
}

int ssi_hb_bilinear_raise(int K, const ssi_real *c, ssi_real alpha, const ssi_hb_elem_kept *kp,
                          ssi_real *F, ssi_real *yield_frac, ssi_hb_elem_ws *ws)
{
    ssi_real xp, y = SSI_C(0.0);
    int i, n;

    if (ws == 0 || kp == 0 || c == 0 || F == 0 || yield_frac == 0 || kp->H < 1 || K < kp->H ||
        K > SSI_HB_H_MAX || !(alpha == kp->alpha))
        return SSI_EBADPARAM;
    n = SSI_HB_NC(K);
    for (i = 0; i < n; i++)
        if (!(c[i] == (i < SSI_HB_NC(kp->H) ? kp->c[i] : SSI_C(0.0))))
            return SSI_EBADPARAM;
    if (!kp->yielding) {
        for (i = 0; i < n; i++)
            F[i] = c[i];
        F[0] -= (SSI_C(1.0) - alpha) * kp->seg_val[0];
    } else {
        ws->nseg = kp->nseg;
        for (i = 0; i <= kp->nseg; i++)
            ws->seg_theta[i] = kp->seg_theta[i];
        for (i = 0; i < kp->nseg; i++)
            ws->seg_val[i] = kp->seg_val[i];
        hb_assemble(ws, K, c, alpha, F, 0, 0, &xp);
        for (i = 1; i < kp->nseg; i += 2)
            y += kp->seg_theta[i + 1] - kp->seg_theta[i];
    }
    *yield_frac = y / HB_TWO_PI;
    return ssi_all_finite(n, F) ? SSI_SUCCESS : SSI_ENONFINITE;
}

int ssi_hb_bilinear_jac(int H, const ssi_real *c, ssi_real alpha,
                        const ssi_hb_elem_kept *kp, int odd, ssi_real *dF, ssi_hb_elem_ws *ws)
{
    ssi_real xp;
    int i;

    if (ws == 0 || kp == 0 || c == 0 || dF == 0 || H < 1 || kp->H != H ||
        !(alpha == kp->alpha))
        return SSI_EBADPARAM;
    for (i = 0; i < SSI_HB_NC(H); i++)
        if (!(c[i] == kp->c[i]))
            return SSI_EBADPARAM;
    if (!kp->yielding) {
        hb_elastic_dF(ws, H, alpha, kp->has_src, kp->has_angle, kp->src_theta, dF);
        return SSI_SUCCESS;
    }
    ws->nseg = kp->nseg;
    for (i = 0; i <= kp->nseg; i++)
        ws->seg_theta[i] = kp->seg_theta[i];
    for (i = 0; i < kp->nseg; i++)
        ws->seg_val[i] = kp->seg_val[i];
    hb_assemble(ws, H, c, alpha, 0, dF, odd, &xp);
    return SSI_SUCCESS;
}
