/*
 * Harmonic balance (runtime/core/ssi_hb.h) of every declared model, at its
 * defaults, its check points and random inputs, at frequencies away from
 * the defaults.  Adding a model file adds its cases.
 *
 *  - H = 1 is the KB solution: its residual at the KB point and the
 *    solved first harmonics agree to rounding;
 *  - every harmonic of an H = 5 solution satisfies the full, uneliminated
 *    frequency-domain system (tests/full_system.h, GSL complex LU) with the
 *    element forces as loads: an independent path around the elimination;
 *  - J and dR/dOmega against central differences, at the solution and at
 *    perturbed points, entries that straddle an element event excepted;
 *  - ssi_hb_element_top against the same ratio from sampled coefficients
 *    (the half range not from the event search);
 *  - odd-only against the full set (half-wave symmetry), the gauge of
 *    alpha = 0 (from KB, and from shifted means and broken symmetry, with
 *    the pinned J against differences), bad orders.
 * The comparison with time histories is tests/verify/test_hb_th.c.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "full_system.h"
#include "ssi_declared.h"
#include "ssi_hb.h"
#include "testutil.h"

#define NS SSI_HB_NS_MAX
#define NCMAX SSI_HB_NC(SSI_HB_H_MAX)
#define NMAX (NS * NCMAX)

static int failures, cases, skipped_kb;
#define NWORST 8
static double worst[NWORST];
static const char *const worst_name[NWORST] = {
    "H=1 vs KB", "full system per harmonic", "J vs FD", "dR/dOmega vs FD",
    "odd vs full", "gauge neutrality", "element top vs sampled",
    "tail vs order 2H+1"};

static void record(int k, double err, double tol, const char *model, const char *where)
{
    if (err / tol > worst[k])
        worst[k] = err / tol;
    if (!(err <= tol)) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): %s err %.3g > tol %.3g\n", model, where,
                worst_name[k], err, tol);
    }
}

static tu_rng rng_ = {0x4862};

static ssi_real *buf;
static long buflen;

static double maxabs(int n, const double *v)
{
    double m = 0.0;
    int i;

    for (i = 0; i < n; i++)
        m = fmax(m, fabs(v[i]));
    return m;
}

/* KB solution at w from the elastic guess; 0 when Newton fails. */
static int kb(const ssi_dmodel *m, const ssi_real *p, double w, ssi_real *z)
{
    int it;

    if (ssi_dm_elastic_guess(m, p, w, z) != SSI_SUCCESS)
        return 0;
    /* ftol below rounding: the solve ends at the rounding level of F */
    return ssi_newton_solve(&m->base, p, w, z, 1e-14, 60, &it) == SSI_SUCCESS;
}

/* Each harmonic k >= 1 of X solves the full system at k w with the element
 * forces of X as loads; returns the worst relative structure mismatch. */
static double full_check(ssi_hb *s, const full *f, double w, const ssi_real *X)
{
    const ssi_dmodel *m = s->m;
    const int nc = s->nc;
    double err = 0.0;
    int k, i, j, e;

    ssi_hb_residual(s, w, X, s->R, 0, 0);
    for (k = 1; k <= s->H; k++) {
        gsl_complex b[FS_NF], x[FS_NF];
        double scale = 0.0;

        if (s->odd && k % 2 == 0)
            continue;
        if (k == 1)
            ground_rhs(f, w, b);
        else
            for (i = 0; i < f->nf; i++)
                b[i] = gsl_complex_rect(0.0, 0.0);
        for (i = 0; i < f->nf; i++)
            for (e = 0; e < f->ne; e++) {
                const ssi_real *F = s->Fe + e * nc;
                double c = f->E[i * f->ne + e] * f->ky[e];

                b[i] = gsl_complex_sub(b[i], gsl_complex_rect(c * F[2 * k - 1], -c * F[2 * k]));
            }
        full_solve(f, k * w, 0, b, x);
        for (j = 0; j < m->ns; j++)
            scale = fmax(scale, hypot(X[j * nc + 2 * k - 1], X[j * nc + 2 * k]));
        for (j = 0; j < m->ns; j++) {
            int q = m->structure[j];
            gsl_complex g = gsl_complex_div_real(x[q], f->scale[q]);
            double d = hypot(GSL_REAL(g) - X[j * nc + 2 * k - 1], GSL_IMAG(g) + X[j * nc + 2 * k]);

            /* relative to the first harmonic's size: high harmonics are
             * small and their absolute error is what the solve controls */
            err = fmax(err, d / fmax(scale, 1e-3 * hypot(X[j * nc + 1], X[j * nc + 2])));
        }
    }
    return err;
}

typedef int (*residual_fn)(ssi_hb *, ssi_real, const ssi_real *, ssi_real *, ssi_real *,
                           ssi_real *);

/* J and dR/dOmega of res (ssi_hb_residual, or ssi_hb_residual_pinned: its
 * call with J reads the gauge directions, the differences reuse them)
 * against central differences at X. */
static void fd_check_of(residual_fn res, ssi_hb *s, double w, const ssi_real *X,
                        const char *model, const char *where)
{
    static ssi_real J[NMAX * NMAX], R0[NMAX], Rp[NMAX], Rm[NMAX], Rp2[NMAX], Rm2[NMAX],
        dw[NMAX], Y[NMAX];
    const int n = s->n, nfull = s->m->ns * s->nc;
    double jmax, err = 0.0, errw = 0.0, h, hw = 1e-6 * w;
    int c, col = 0, r, skip = 0, tot = 0;

    res(s, w, X, R0, J, dw);
    jmax = maxabs(n * n, J);
    h = 1e-6 * fmax(1.0, maxabs(nfull, X));
    for (c = 0; c < nfull; c++) {
        if (s->odd && ((c % s->nc + 1) / 2) % 2 == 0)
            continue;
        memcpy(Y, X, sizeof(ssi_real) * (size_t)nfull);
        Y[c] = X[c] + h;
        res(s, w, Y, Rp, 0, 0);
        Y[c] = X[c] - h;
        res(s, w, Y, Rm, 0, 0);
        Y[c] = X[c] + 0.5 * h;
        res(s, w, Y, Rp2, 0, 0);
        Y[c] = X[c] - 0.5 * h;
        res(s, w, Y, Rm2, 0, 0);
        for (r = 0; r < n; r++) {
            double fd = (Rp[r] - Rm[r]) / (2 * h), fd2 = (Rp2[r] - Rm2[r]) / h;

            tot++;
            /* an element event inside [X - h, X + h] makes the two
             * differences disagree: the entry is not differentiable there */
            if (fabs(fd - fd2) > 1e-7 * jmax) {
                skip++;
                continue;
            }
            err = fmax(err, fabs(fd - J[r * n + col]) / jmax);
        }
        col++;
    }
    /* Richardson on steps hw and hw/2: the coefficients at k Omega can vary
     * fast in Omega (near a resonance of the soil at random inputs dR/dOmega
     * reaches 1e7), where the h^2 truncation of one central difference
     * alone exceeds the tolerance */
    res(s, w + hw, X, Rp, 0, 0);
    res(s, w - hw, X, Rm, 0, 0);
    res(s, w + 0.5 * hw, X, Rp2, 0, 0);
    res(s, w - 0.5 * hw, X, Rm2, 0, 0);
    for (r = 0; r < n; r++) {
        const double d1 = (Rp[r] - Rm[r]) / (2 * hw), d2 = (Rp2[r] - Rm2[r]) / hw;

        errw = fmax(errw, fabs((4.0 * d2 - d1) / 3.0 - dw[r]) / fmax(1.0, maxabs(n, dw)));
    }
    /* central differences: truncation h^2 |R'''| and rounding eps |R|/h,
     * about 1e-10 of max|J| here; 1e-6 leaves room and still fails on a
     * wrong entry (errors of order 1) */
    record(2, err, 1e-6, model, where);
    record(3, errw, 1e-6, model, where);
    if (skip * 10 > tot) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): %d of %d Jacobian entries straddle an event\n", model,
                where, skip, tot);
    }
}

static void fd_check(ssi_hb *s, double w, const ssi_real *X, const char *model,
                     const char *where)
{
    fd_check_of(ssi_hb_residual, s, w, X, model, where);
}

/* ssi_hb_element_top at the solution X of s against the same ratio
 * computed another way: the element's coefficients evaluated on 8192
 * angles for its half range (not the event search's dmax, dmin), the
 * band k = H - H/4 .. H by hand.  The sampled extrema err by about
 * (pi/8192)^2 D2/2 (D2 = sum k^2 |c_k|), below 1e-5 of the half range at
 * H = 5 here. */
static void check_element_top(ssi_hb *s, const ssi_real *X, const char *model, const char *at)
{
    ssi_real c[NCMAX];
    int e, i, k;

    for (e = 0; e < s->m->base.ne; e++) {
        double lo = INFINITY, hi = -INFINITY, top = 0.0, ref, got;

        ssi_hb_element_coefs(s, X, e, c);
        for (i = 0; i < 8192; i++) {
            ssi_real d;

            ssi_hb_eval(s->H, c, (ssi_real)(2.0 * SSI_PI * i / 8192.0), &d, NULL);
            lo = fmin(lo, (double)d);
            hi = fmax(hi, (double)d);
        }
        for (k = s->H - s->H / 4; k <= s->H; k++)
            top = fmax(top, hypot((double)c[2 * k - 1], (double)c[2 * k]));
        ref = hi > lo ? top / (0.5 * (hi - lo)) : 0.0;
        got = (double)ssi_hb_element_top(s, X, e);
        record(6, fabs(got - ref) / fmax(ref, 1e-300), 1e-4, model, at);
    }
    record(6, ssi_hb_element_top(s, X, s->m->base.ne) == 0.0 &&
                      ssi_hb_element_top(s, X, -1) == 0.0 && ssi_hb_element_top(0, X, 0) == 0.0
                  ? 0.0
                  : 1.0,
           1e-4, model, "element top: bad arguments give 0");
}

static void check_omega(const ssi_dmodel *m, const ssi_real *p, double w, const char *where)
{
    ssi_hb s;
    full f;
    ssi_real z[2 * NS], z1[2 * NS], X[NMAX], Y[NMAX];
    char at[256];
    double zs;
    int st, j, i;

    snprintf(at, sizeof at, "%s, omega %g", where, w);
    if (!kb(m, p, w, z)) {
        skipped_kb++;
        return;
    }
    cases++;
    zs = maxabs(2 * m->ns, z);
    /* H = 1 */
    if (ssi_hb_init(&s, m, p, 1, 0, buf, buflen) != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s: ssi_hb_init\n", m->base.name);
        return;
    }
    /* from a start 2 % off, so that the solve has work to do */
    for (j = 0; j < 2 * m->ns; j++)
        z1[j] = 1.02 * z[j];
    ssi_hb_from_kb(&s, z1, X);
    st = ssi_hb_solve(&s, w, X, 1e-14, 30);
    ssi_hb_first(&s, X, z1);
    {
        double e = 0.0;

        for (j = 0; j < 2 * m->ns; j++)
            e = fmax(e, fabs(z1[j] - z[j]) / zs);
        /* the same equations: describing function (closed form, eq. (25))
         * against the exact element integrals, both to rounding */
        record(0, st == SSI_SUCCESS ? e : 1.0, 1e-12, m->base.name, at);
        record(0, maxabs(s.nc * m->ns, X) > 0 && fabs(X[0]) <= 1e-12 * zs ? 0.0 : 1.0, 1.0,
               m->base.name, at);
    }
    /* H = 5 */
    full_get(m, p, &f);
    if (ssi_hb_init(&s, m, p, 5, 0, buf, buflen) != SSI_SUCCESS)
        return;
    ssi_hb_from_kb(&s, z, X);
    st = ssi_hb_solve(&s, w, X, 1e-11, 60);
    if (st != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): H = 5 solve %s\n", m->base.name, at, ssi_status_name(st));
        return;
    }
    /* the full nf-DOF solve at k omega is conditioned like the soil
     * (up to ~1e5 for soft soils): rounding there reaches ~1e-10 */
    record(1, full_check(&s, &f, w, X), 1e-8, m->base.name, at);
    /* the elements' states of the last residual are X's (full_check
     * evaluates it there) */
    ssi_hb_residual(&s, w, X, s.R, 0, 0);
    check_element_top(&s, X, m->base.name, at);
    fd_check(&s, w, X, m->base.name, at);
    /* a perturbed, non-solution point with every harmonic present */
    for (i = 0; i < m->ns * s.nc; i++)
        Y[i] = X[i] + 0.05 * zs * tu_uniform(&rng_, -1.0, 1.0);
    /* there the even harmonics are not 0 (at a half-wave-symmetric X they
     * are), so the band holds two nonzero ones */
    ssi_hb_residual(&s, w, Y, s.R, 0, 0);
    check_element_top(&s, Y, m->base.name, at);
    fd_check(&s, w, Y, m->base.name, at);
}

static void check_inputs(const ssi_dmodel *m, const double *in, const char *where)
{
    static const double ws[] = {0.6, 1.05, 1.7};
    ssi_real p[SSI_DM_NP_MAX];
    int bad, k;

    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): constants\n", m->base.name, where);
        return;
    }
    for (k = 0; k < 3; k++)
        check_omega(m, p, ws[k], where);
}

/* Paper at alpha = 0: the means are neutral; the gauge pins them at 0 and
 * any shift of them leaves the (ungauged) residual unchanged. */
static void check_gauge(void)
{
    const ssi_dmodel *m = ssi_dm_find("paper");
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX], z[2 * NS], X[NMAX], R1[NMAX], R2[NMAX];
    ssi_hb s;
    int bad, r;
    double e = 0.0;

    ssi_dm_defaults(m, in);
    in[ssi_dm_input_index(m, "alpha")] = 0.0;
    ssi_dm_constants(m, in, p, &bad);
    if (!kb(m, p, 0.9, z) || ssi_hb_init(&s, m, p, 7, 0, buf, buflen) != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL gauge: setup\n");
        return;
    }
    ssi_hb_from_kb(&s, z, X);
    if (ssi_hb_solve(&s, 0.9, X, 1e-11, 60) != SSI_SUCCESS || s.ngauge != 2) {
        failures++;
        fprintf(stderr, "FAIL gauge: solve or %d neutral directions (expected 2)\n", s.ngauge);
        return;
    }
    record(5, fmax(fabs(X[0]), fabs(X[s.nc])), 1e-12, "paper", "alpha 0, gauge means");
    ssi_hb_residual(&s, 0.9, X, R1, 0, 0);
    X[0] += 0.3;
    X[s.nc] -= 0.2;
    ssi_hb_residual(&s, 0.9, X, R2, 0, 0);
    for (r = 0; r < s.n; r++)
        e = fmax(e, fabs(R1[r] - R2[r]));
    record(5, e, 1e-13, "paper", "alpha 0, shifted means");
}

/* The gauge at work, for every model at alpha = 0 (inputs in): from a
 * start whose means are shifted off the pinned member and whose even
 * harmonics break the half-wave symmetry, the solve must come back to the
 * solution from KB's start (the pinned member, means v . Gamma_0 = 0 along
 * every neutral direction v); and the pinned residual's J, with its gauge
 * term, against central differences at that asymmetric start.  With KB's
 * start the means stay 0 and the gauge term is 0, so the other checks do
 * not exercise it. */
static void check_gauge_pin(const ssi_dmodel *m, double *in, double w, const char *where)
{
    ssi_real p[SSI_DM_NP_MAX], z[2 * NS], X[NMAX], Y[NMAX];
    ssi_hb s;
    char at[256];
    int bad, i, j, q, st;
    double zs, e = 0.0, pin = 0.0;

    in[ssi_dm_input_index(m, "alpha")] = 0.0;
    snprintf(at, sizeof at, "%s, alpha 0, omega %g, shifted means", where, w);
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS || !kb(m, p, w, z)) {
        skipped_kb++;
        return;
    }
    cases++;
    zs = maxabs(2 * m->ns, z);
    ssi_hb_init(&s, m, p, 5, 0, buf, buflen);
    ssi_hb_from_kb(&s, z, X);
    if (ssi_hb_solve(&s, w, X, 1e-11, 60) != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): solve from KB\n", m->base.name, at);
        return;
    }
    for (j = 0; j < m->ns; j++) {
        Y[j * s.nc] = X[j * s.nc] + 0.3 * zs * tu_uniform(&rng_, -1.0, 1.0);
        for (i = 1; i < s.nc; i++)
            Y[j * s.nc + i] = X[j * s.nc + i] +
                              ((i + 1) / 2 % 2 == 0 ? 0.03 : 0.01) * zs * tu_uniform(&rng_, -1.0, 1.0);
    }
    fd_check_of(ssi_hb_residual_pinned, &s, w, Y, m->base.name, at);
    st = ssi_hb_solve(&s, w, Y, 1e-11, 60);
    if (st != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): solve %s\n", m->base.name, at, ssi_status_name(st));
        return;
    }
    for (i = 0; i < m->ns * s.nc; i++)
        e = fmax(e, fabs(Y[i] - X[i]) / zs);
    for (q = 0; q < s.ngauge; q++) {
        double vg = 0.0;

        for (j = 0; j < m->ns; j++)
            vg += s.gv[q * m->ns + j] * Y[j * s.nc];
        pin = fmax(pin, fabs(vg) / zs);
    }
    record(5, fmax(e, pin), 1e-9, m->base.name, at);
}

/* The slaved tail (ssi_hb_tail) of an order-7 solution against the order-15
 * solution it approximates: over all harmonics and over the solved ones
 * 0..7 the tail must bring the state 50 times closer (measured: at least
 * 65 times over every model at defaults and random inputs; 27 times with
 * the rounds stopped at a drop of 0.05 instead of SSI_HB_TAIL_DROP; the
 * blocks' mean tangent changes only how many rounds reach the fixed
 * point, 31 over these points with it and 37 without); where the
 * elements add no harmonics (elastic) Y is the order-15 solution.  The
 * order-15 equations' max|R| at Y must be 50 times below that at X
 * (measured 190 to 10^4 times).  Where the rounds settle,
 * ssi_hb_tail_solve must be ssi_hb_tail bit for bit. */
#define TAIL_GAIN 0.02
static ssi_real tbuf_[SSI_HB_BUF_LEN(NS, SSI_HB_NE_MAX, SSI_DM_NSIGMA_MAX, 15)];
static void check_tail(const ssi_dmodel *m, const double *in, double w, const char *where)
{
    ssi_real p[SSI_DM_NP_MAX], z[2 * NS], X[NMAX], XK[NMAX], Y[NMAX], Y2[NMAX];
    ssi_hb s, t;
    char at[256];
    int bad, j, mm, st;
    double zs, eh = 0.0, et = 0.0, ehl = 0.0, etl = 0.0;

    snprintf(at, sizeof at, "%s, omega %g, tail 7 -> 15", where, w);
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS || !kb(m, p, w, z)) {
        skipped_kb++;
        return;
    }
    cases++;
    zs = maxabs(2 * m->ns, z);
    ssi_hb_init(&t, m, p, 15, 0, tbuf_, (long)(sizeof tbuf_ / sizeof *tbuf_));
    st = ssi_hb_solve_kb(&t, w, z, XK, 1e-12, 60);
    ssi_hb_init(&s, m, p, 7, 0, buf, buflen);
    ssi_hb_from_kb(&s, z, X);
    if (st == SSI_SUCCESS)
        st = ssi_hb_solve(&s, w, X, 1e-12, 60);
    if (st == SSI_SUCCESS)
        st = ssi_hb_tail(&s, &t, w, X, Y);
    if (st != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): %s\n", m->base.name, at, ssi_status_name(st));
        return;
    }
    /* where the rounds settle, the host's ssi_hb_tail_solve is ssi_hb_tail */
    if (ssi_hb_tail_solve(&s, &t, w, X, Y2, 1e-12, 60) != SSI_SUCCESS || t.tail_newton ||
        memcmp(Y, Y2, sizeof(ssi_real) * (size_t)(m->ns * t.nc)) != 0) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): ssi_hb_tail_solve is not ssi_hb_tail\n", m->base.name, at);
    }
    for (j = 0; j < m->ns; j++)
        for (mm = 0; mm < t.nc; mm++) {
            const double x = mm < s.nc ? X[j * s.nc + mm] : 0.0, xk = XK[j * t.nc + mm];
            const double dh = fabs(x - xk) / zs, dt = fabs(Y[j * t.nc + mm] - xk) / zs;

            eh = fmax(eh, dh);
            et = fmax(et, dt);
            if (mm < s.nc) {
                ehl = fmax(ehl, dh);
                etl = fmax(etl, dt);
            }
        }
    if (eh <= 1e-12) {
        record(7, et, 1e-10, m->base.name, at);
        return;
    }
    record(7, et, TAIL_GAIN * eh, m->base.name, at);
    record(7, etl, TAIL_GAIN * ehl, m->base.name, at);
    {   /* the order-15 equations' residual: at Y against X's (padded) */
        static ssi_real RK[NMAX], XP[NMAX];
        double ry = 0.0, rx = 0.0;

        ssi_hb_residual(&t, w, Y, RK, 0, 0);
        for (j = 0; j < t.n; j++)
            ry = fmax(ry, fabs(RK[j]));
        for (j = 0; j < m->ns; j++)
            for (mm = 0; mm < t.nc; mm++)
                XP[j * t.nc + mm] = mm < s.nc ? X[j * s.nc + mm] : 0.0;
        ssi_hb_residual(&t, w, XP, RK, 0, 0);
        for (j = 0; j < t.n; j++)
            rx = fmax(rx, fabs(RK[j]));
        record(7, ry, TAIL_GAIN * rx, m->base.name, at);
    }
}

/* Where a tail harmonic k Omega lies near a mode the rounds need not
 * settle: the first such Omega on 0.05:0.01:0.3 (order 7, tail 15, at
 * inputs in) has ssi_hb_tail fail, and ssi_hb_tail_solve must return the
 * order-15 solution by Newton (tail_newton), equal to the one solved from
 * KB through the coarse start to 1e-9 of the KB state (both to max|R| <=
 * 1e-12).  Returns whether such an Omega was found. */
static int check_tail_newton(const ssi_dmodel *m, const double *in, const char *where)
{
    ssi_real p[SSI_DM_NP_MAX], z[2 * NS], X[NMAX], XK[NMAX], Y[NMAX];
    ssi_hb s, t;
    char at[256];
    int bad, i, k, st;
    double w, zs, e = 0.0;

    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS)
        return 0;
    for (k = 0; k <= 25; k++) {
        w = 0.05 + 0.01 * k;
        if (!kb(m, p, w, z))
            continue;
        ssi_hb_init(&s, m, p, 7, 0, buf, buflen);
        ssi_hb_init(&t, m, p, 15, 0, tbuf_, (long)(sizeof tbuf_ / sizeof *tbuf_));
        ssi_hb_from_kb(&s, z, X);
        if (ssi_hb_solve(&s, w, X, 1e-12, 60) != SSI_SUCCESS ||
            ssi_hb_tail(&s, &t, w, X, Y) == SSI_SUCCESS)
            continue;
        snprintf(at, sizeof at, "%s, omega %g, tail 7 -> 15 by Newton", where, w);
        /* the rounds end early only on a step above round 0's */
        if (t.iters < SSI_HB_TAIL_ROUNDS && !(t.tail_ratio > 1.0)) {
            failures++;
            fprintf(stderr, "FAIL %s (%s): rounds failed after %d with a drop of %g\n",
                    m->base.name, at, t.iters, t.tail_ratio);
        }
        st = ssi_hb_tail_solve(&s, &t, w, X, Y, 1e-12, 60);
        if (st != SSI_SUCCESS || !t.tail_newton || !(t.rnorm <= 1e-12)) {
            failures++;
            fprintf(stderr, "FAIL %s (%s): %s, tail_newton %d\n", m->base.name, at,
                    ssi_status_name(st), t.tail_newton);
            return 1;
        }
        ssi_hb_init(&t, m, p, 15, 0, tbuf_, (long)(sizeof tbuf_ / sizeof *tbuf_));
        if (ssi_hb_solve_kb(&t, w, z, XK, 1e-12, 60) != SSI_SUCCESS)
            return 0;
        zs = maxabs(2 * m->ns, z);
        for (i = 0; i < m->ns * t.nc; i++)
            e = fmax(e, fabs(Y[i] - XK[i]) / zs);
        record(7, e, 1e-9, m->base.name, at);
        return 1;
    }
    return 0;
}

/* Half-wave symmetry: the full set's even harmonics vanish and its odd ones
 * are the odd-only solution, from KB and from a start with even harmonics;
 * from KB every Newton step is by parity blocks, from the other not all. */
static void check_odd(const ssi_dmodel *m)
{
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX], z[2 * NS], X[NMAX], Xo[NMAX], Y[NMAX];
    ssi_hb s;
    int bad, i;
    double e = 0.0, sc;

    ssi_dm_defaults(m, in);
    ssi_dm_constants(m, in, p, &bad);
    if (!kb(m, p, 1.1, z))
        return;
    ssi_hb_init(&s, m, p, 7, 0, buf, buflen);
    ssi_hb_from_kb(&s, z, X);
    if (ssi_hb_solve(&s, 1.1, X, 1e-11, 60) != SSI_SUCCESS)
        goto fail;
    /* from KB the state stays half-wave symmetric: every step by parity
     * blocks (ssi_hb_step) */
    if (s.iters > 0 && s.nsplit != s.iters) {
        failures++;
        fprintf(stderr, "FAIL %s: %d of %d steps by parity blocks from KB\n", m->base.name,
                s.nsplit, s.iters);
    }
    /* a start with even harmonics (second harmonic 0.05 of the first, the
     * mean 0.02) couples the parities: the whole J until they have decayed,
     * then the blocks; the end is the symmetric solution */
    ssi_hb_from_kb(&s, z, Y);
    for (i = 0; i < m->ns; i++) {
        Y[i * s.nc] = 0.02 * (i + 1);
        Y[i * s.nc + 3] = 0.05 * Y[i * s.nc + 1];
        Y[i * s.nc + 4] = -0.05 * Y[i * s.nc + 2];
    }
    if (ssi_hb_solve(&s, 1.1, Y, 1e-11, 60) != SSI_SUCCESS || s.iters < 1 ||
        s.nsplit >= s.iters) {
        failures++;
        fprintf(stderr, "FAIL %s: symmetry-broken start (%d of %d steps split)\n", m->base.name,
                s.nsplit, s.iters);
        return;
    }
    sc = maxabs(m->ns * s.nc, X);
    for (i = 0; i < m->ns * s.nc; i++)
        e = fmax(e, fabs(X[i] - Y[i]) / sc);
    record(4, e, 1e-9, m->base.name, "H 7, omega 1.1, from even harmonics");
    e = 0.0;
    ssi_hb_init(&s, m, p, 7, 1, buf, buflen);
    ssi_hb_from_kb(&s, z, Xo);
    if (ssi_hb_solve(&s, 1.1, Xo, 1e-11, 60) != SSI_SUCCESS)
        goto fail;
    sc = maxabs(m->ns * s.nc, X);
    for (i = 0; i < m->ns * s.nc; i++)
        e = fmax(e, fabs(X[i] - Xo[i]) / sc);
    record(4, e, 1e-9, m->base.name, "H 7, omega 1.1");
    return;
fail:
    failures++;
    fprintf(stderr, "FAIL %s: odd/full solve\n", m->base.name);
}

static void lu_check(int ok, const char *what, int v)
{
    if (!ok) {
        failures++;
        fprintf(stderr, "FAIL %s (%d)\n", what, v);
    }
}

/* ssi_lu_factor_w + ssi_lu_apply_w against ssi_lu_solve_w, bit for bit,
 * on random systems of sizes 1..8, 21..125 by 13 and 254 (the full
 * unknowns of two DOFs at H = 63; odd and even numbers of rows below a
 * panel, panels of fewer than 4 columns at the end), many interchanges
 * (entries uniform in [-1, 1]), two right-hand sides per factorisation;
 * and their statuses. */
#define LU_NMAX 254
static void test_lu_factor(void)
{
    static double a[LU_NMAX * LU_NMAX], f[LU_NMAX * LU_NMAX], b[LU_NMAX], c[LU_NMAX], d[LU_NMAX];
    static double rd[LU_NMAX], rd2[LU_NMAX];
    static int piv[LU_NMAX];
    tu_rng r;
    int n, i, same = 1, ok = 1, swaps = 0;

    tu_seed(&r, 77);
    for (n = 1; n <= LU_NMAX; n = n < 8 ? n + 1 : n < 125 ? n + 13 : n == 125 ? LU_NMAX : LU_NMAX + 1) {
        for (i = 0; i < n * n; i++)
            a[i] = f[i] = tu_uniform(&r, -1.0, 1.0);
        for (i = 0; i < n; i++)
            b[i] = c[i] = tu_uniform(&r, -1.0, 1.0);
        ok &= ssi_lu_solve_w(n, a, b, rd) == SSI_SUCCESS;
        ok &= ssi_lu_factor_w(n, f, piv, rd2) == SSI_SUCCESS;
        ok &= ssi_lu_apply_w(n, f, piv, rd2, c) == SSI_SUCCESS;
        same &= memcmp(a, f, sizeof(double) * (size_t)(n * n)) == 0 &&
                memcmp(b, c, sizeof(double) * (size_t)n) == 0;
        for (i = 0; i < n; i++)
            swaps += piv[i] != i;
        /* a second right-hand side on the same factors: A x = e_0 */
        for (i = 0; i < n; i++)
            d[i] = i == 0 ? 1.0 : 0.0;
        ok &= ssi_lu_apply_w(n, f, piv, rd2, d) == SSI_SUCCESS;
    }
    lu_check(same, "factor + apply differ from ssi_lu_solve_w", 0);
    lu_check(ok, "factor/apply failed on a regular system", 0);
    lu_check(swaps > 100, "too few row interchanges exercised", swaps);
    {   /* singular, bad arguments, a corrupt pivot, a non-finite b */
        double s2[4] = {1.0, 2.0, 2.0, 4.0}, e2[4] = {2.0, 0.0, 0.0, 1.0}, b2[2] = {1.0, NAN};
        int p2[2] = {0, 0}, bad[2] = {1, 0};
        lu_check(ssi_lu_factor_w(2, s2, p2, rd) == SSI_ESINGULAR, "singular 2x2 factored", 0);
        lu_check(ssi_lu_factor_w(0, s2, p2, rd) == SSI_EBADPARAM, "n = 0 factored", 0);
        lu_check(ssi_lu_factor_w(2, e2, p2, rd) == SSI_SUCCESS, "diag(2, 1) refused", 0);
        lu_check(ssi_lu_apply_w(2, e2, bad, rd, c) == SSI_EBADPARAM, "bad pivot index applied", 0);
        lu_check(ssi_lu_apply_w(2, e2, p2, rd, b2) == SSI_ENONFINITE, "NaN right-hand side applied", 0);
        lu_check(ssi_lu_apply_w(2, e2, p2, NULL, c) == SSI_EBADPARAM, "NULL rdiag applied", 0);
    }
    /* rank 6 of 11: the loss shows inside the second panel of columns */
    for (n = 0; n < 11 * 11; n++)
        a[n] = f[n] = n / 11 < 6 ? tu_uniform(&r, -1.0, 1.0) : 0.0;
    for (n = 6 * 11; n < 11 * 11; n++)   /* row r = row r-6 / 2 + row r-5 / 4 */
        a[n] = f[n] = a[n - 6 * 11] * 0.5 + a[n - 5 * 11] * 0.25;
    for (i = 0; i < 11; i++)
        b[i] = 1.0;
    lu_check(ssi_lu_solve_w(11, a, b, rd) == SSI_ESINGULAR, "rank-6 11x11 solved", 0);
    lu_check(ssi_lu_factor_w(11, f, piv, rd2) == SSI_ESINGULAR, "rank-6 11x11 factored", 0);
    printf("ssi_lu_factor_w + ssi_lu_apply_w (hb_lu.c): equal to ssi_lu_solve_w bit for bit, "
           "n = 1..%d, %d interchanges\n", LU_NMAX, swaps);
}

static void check_bad(void)
{
    const ssi_dmodel *m = ssi_dmodels[0];
    ssi_real p[SSI_DM_NP_MAX];
    double in[SSI_DM_NIN_MAX];
    ssi_hb s;
    int bad;

    ssi_dm_defaults(m, in);
    ssi_dm_constants(m, in, p, &bad);
    if (ssi_hb_init(&s, m, p, 0, 0, buf, buflen) != SSI_EBADPARAM ||
        ssi_hb_init(&s, m, p, SSI_HB_H_MAX + 1, 0, buf, buflen) != SSI_EBADPARAM ||
        ssi_hb_init(&s, m, p, 3, 0, buf, ssi_hb_buf_len(m, 3) - 1) != SSI_EBADPARAM ||
        ssi_hb_buf_len(m, 0) != -1) {
        failures++;
        fprintf(stderr, "FAIL bad orders or buffer accepted\n");
    }
    {   /* a tail order not above the solve's, the other parity, a bad omega */
        static ssi_real X[NMAX], Y[NMAX];
        ssi_hb t;
        int rc[4];

        ssi_hb_init(&s, m, p, 7, 0, buf, buflen);
        ssi_hb_init(&t, m, p, 7, 0, tbuf_, (long)(sizeof tbuf_ / sizeof *tbuf_));
        rc[0] = ssi_hb_tail(&s, &t, 0.9, X, Y);
        ssi_hb_init(&t, m, p, 15, 1, tbuf_, (long)(sizeof tbuf_ / sizeof *tbuf_));
        rc[1] = ssi_hb_tail(&s, &t, 0.9, X, Y);
        ssi_hb_init(&t, m, p, 15, 0, tbuf_, (long)(sizeof tbuf_ / sizeof *tbuf_));
        rc[2] = ssi_hb_tail(&s, &t, -1.0, X, Y);
        rc[3] = ssi_hb_tail(&s, &t, 0.9, X, NULL);
        if (rc[0] != SSI_EBADPARAM || rc[1] != SSI_EBADPARAM || rc[2] != SSI_EBADPARAM ||
            rc[3] != SSI_EBADPARAM) {
            failures++;
            fprintf(stderr, "FAIL bad tail accepted: %d %d %d %d\n", rc[0], rc[1], rc[2], rc[3]);
        }
    }
    {   /* finite X whose deformations, residual or pinning term overflow
         * (found by fuzz_hb): a status, never a success with inf or NaN */
        static ssi_real X[NS * SSI_HB_NC(3)], R[NS * SSI_HB_NC(3)];
        static ssi_real J[NS * SSI_HB_NC(3) * NS * SSI_HB_NC(3)], dw[NS * SSI_HB_NC(3)];
        int j, rc1, rc2;

        ssi_hb_init(&s, m, p, 3, 0, buf, buflen);
        for (j = 0; j < m->ns * s.nc; j++)
            X[j] = j % s.nc == 0 ? 0.0 : 1e-3;
        for (j = 0; j < m->ns; j++)
            X[j * s.nc + 1] = 1.5e308;
        rc1 = ssi_hb_residual(&s, 0.9, X, R, J, dw);
        for (j = 0; j < m->ns; j++)
            X[j * s.nc + 1] = 1e-3;
        X[0] = 1e306;   /* a mean near the end of the range */
        rc2 = ssi_hb_residual(&s, 0.9, X, R, NULL, dw);
        if (rc1 != SSI_ENONFINITE || !(rc2 == SSI_ENONFINITE || rc2 == SSI_SUCCESS) ||
            (rc2 == SSI_SUCCESS && !(isfinite(R[0]) && isfinite(dw[0])))) {
            failures++;
            fprintf(stderr, "FAIL overflowing X: statuses %d, %d\n", rc1, rc2);
        }
    }
}

int main(void)
{
    int k, c, i, tail_newton = 0;

    buflen = SSI_HB_BUF_LEN((long)NS, (long)SSI_HB_NE_MAX, (long)SSI_DM_NSIGMA_MAX,
                            (long)SSI_HB_H_MAX);
    buf = malloc(sizeof *buf * (size_t)buflen);
    if (!buf)
        return 1;
    for (k = 0; k < ssi_dmodel_count; k++) {
        const ssi_dmodel *m = ssi_dmodels[k];
        double in[SSI_DM_NIN_MAX];
        char where[64];

        if (m->ns > NS || m->base.ne > SSI_HB_NE_MAX)
            continue;
        ssi_dm_defaults(m, in);
        check_inputs(m, in, "defaults");
        for (c = 0; c < m->n_check; c++)
            check_inputs(m, m->checks + c * m->n_in, m->check_names[c]);
        for (i = 0; i < 2; i++) {
            fs_random_inputs(&rng_, m, in);
            snprintf(where, sizeof where, "random %d", i);
            check_inputs(m, in, where);
        }
        check_odd(m);
        ssi_dm_defaults(m, in);
        check_tail(m, in, 0.9, "defaults");
        check_tail(m, in, 1.6, "defaults");
        for (i = 0; i < 3; i++) {
            fs_random_inputs(&rng_, m, in);
            snprintf(where, sizeof where, "random %d", i);
            check_tail(m, in, tu_uniform(&rng_, 0.4, 2.2), where);
        }
        ssi_dm_defaults(m, in);
        tail_newton += check_tail_newton(m, in, "defaults");
        fs_random_inputs(&rng_, m, in);
        tail_newton += check_tail_newton(m, in, "random");
        ssi_dm_defaults(m, in);
        check_gauge_pin(m, in, 0.9, "defaults");
        fs_random_inputs(&rng_, m, in);
        check_gauge_pin(m, in, 1.3, "random");
    }
    /* the Newton path of ssi_hb_tail_solve was taken somewhere */
    if (tail_newton == 0) {
        failures++;
        fprintf(stderr, "FAIL no model's tail rounds failed on Omega 0.05..0.3\n");
    }
    printf("  tail by Newton (rounds unsettled): %d of %d input sets\n", tail_newton,
           2 * ssi_dmodel_count);
    check_gauge();
    check_bad();
    test_lu_factor();
    for (k = 0; k < NWORST; k++)
        printf("  worst err/tol %-26s %.3g\n", worst_name[k], worst[k]);
    printf("%d cases (%d skipped: no KB solution from the elastic guess), %d failures\n", cases,
           skipped_kb, failures);
    free(buf);
    return failures ? 1 : (cases > 0 ? 0 : 1);
}
