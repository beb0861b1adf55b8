/*
 * fuzz_hb: libFuzzer harness for harmonic balance in the core (issue 11):
 * the exact bilinear element (ssi_hb_bilinear, its kept Jacobian and odd
 * block) on any coefficients and slope, and every declared model's
 * harmonic equations (residual, Jacobian, dR/dOmega, the pinned residual,
 * the elements' top_peak, the Newton solve from X or from a KB state) at
 * any X, Omega and order.  The promises checked:
 * documented statuses only; success with finite results; the kept
 * Jacobian bit for bit the direct one (ssi_hb_law.h); the element's F the
 * same at order H and at 2H + 1 with zeros above H (another sampling
 * grid for its events) and raised to 2H + 1 from the order-H call's
 * pieces (ssi_hb_bilinear_raise); a solve's success
 * meeting ftol or the rounding level, recomputed here from the equations;
 * the slaved tail of a solution settled where it succeeds.
 */
#include "fuzz_checks.h"
#include "fuzz_common.h"
#include "ssi_declared.h"
#include "ssi_hb.h"

#define NCM SSI_HB_NC(SSI_HB_H_MAX)
/* Two computations of one element force F (of deformation c, |c|_1 = nc1)
 * that locate its events apart agree to this (rounding of the event
 * times, several hundred operations deep). */
#ifdef SSI_SINGLE
#define FZ_F_TOL(nc1) (2048.0 * (double)FLT_EPSILON * (nc1))
#else
#define FZ_F_TOL(nc1) (1e6 * DBL_EPSILON * (nc1))
#endif

/* The order: small most of the time (fast runs), any up to the maximum. */
static int fz_order(fz_reader *r, int hmax)
{
    const unsigned b = fz_byte(r);

    return 1 + (int)((b & 0x80u ? (unsigned)fz_byte(r) : b & 0x0fu) % (unsigned)hmax);
}

/* Coefficients of order H: typical sizes falling like k^-2, any of them
 * hostile.  Past the input's end fz_double returns NaN; the rest of the
 * input then decides nothing, so those entries are set to 0. */
static void fz_coefs(fz_reader *r, int H, ssi_real scale, ssi_real *c)
{
    int i;

    for (i = 0; i < SSI_HB_NC(H); i++) {
        const int k = (i + 1) / 2;

        c[i] = r->n > 0 ? (ssi_real)fz_double(r, (double)scale / (double)(1 + k * k))
                        : SSI_C(0.0);
    }
}

static void fuzz_element(fz_reader *r)
{
    static ssi_hb_elem_ws ws, ws2;
    static ssi_hb_elem_kept kp;
    static ssi_real c[NCM], F[NCM], dF[NCM * NCM], dK[NCM * NCM];
    ssi_hb_elem_info info;
    const int H = fz_order(r, SSI_HB_H_MAX), n = SSI_HB_NC(H);
    const unsigned sel = fz_byte(r);
    const ssi_real alpha = sel < 64    ? SSI_C(0.0)
                           : sel < 128 ? SSI_C(0.1)
                           : sel < 160 ? SSI_C(1.0)
                                       : (ssi_real)fz_double(r, 0.3);
    const int want_dF = (fz_byte(r) & 1u) != 0;
    int rc, i, fin, odd;

    fz_coefs(r, H, (ssi_real)fz_double(r, 3.0), c);
    fin = all_finite(n, c);
    rc = ssi_hb_bilinear(H, c, alpha, F, want_dF ? dF : NULL, &info, &ws);
    CHECK(rc == SSI_SUCCESS || rc == SSI_EBADPARAM || rc == SSI_ENONFINITE,
          "element: a documented status");
    if (!fin || !(alpha >= SSI_C(0.0) && alpha <= SSI_C(1.0))) {
        CHECK(rc == SSI_EBADPARAM, "element: non-finite c or alpha outside [0, 1] accepted");
        return;
    }
    if (rc != SSI_SUCCESS)
        return;
    CHECK(all_finite(n, F), "element: success with a non-finite F");
    CHECK(info.dmin <= info.dmax && info.peak >= info.dmax && info.peak >= -info.dmin,
          "element: info bounds out of order");
    CHECK(info.yielding == (info.dmax - info.dmin > SSI_C(2.0)), "element: yielding flag");
    if (2 * H + 1 <= SSI_HB_H_MAX && (sel & 1u)) {
        /* the same d at order 2H + 1 (zero harmonics above H): the
         * reversal search samples it on a grid at least twice as fine,
         * so an event one grid misses between its samples the other
         * finds; the exact F does not depend on the grid */
        static ssi_real c2[NCM], F2[NCM];
        static ssi_hb_elem_ws ws3;
        double nc1 = 0.0, e = 0.0;

        for (i = 0; i < SSI_HB_NC(2 * H + 1); i++)
            c2[i] = i < n ? c[i] : SSI_C(0.0);
        for (i = 0; i < n; i++)
            nc1 += fabs((double)c[i]);
        if (ssi_hb_bilinear(2 * H + 1, c2, alpha, F2, NULL, NULL, &ws3) == SSI_SUCCESS) {
            for (i = 0; i < n; i++)
                e = fmax(e, fabs((double)F[i] - (double)F2[i]));
            CHECK(e <= FZ_F_TOL(nc1), "element: F depends on the sampling grid");
            /* and raised from the order-H call's pieces to 2H + 1: the same
             * F at every harmonic, without the event search */
            if (ssi_hb_bilinear_keep(&ws, &kp)) {
                static ssi_real F3[NCM];
                ssi_real yf;

                rc = ssi_hb_bilinear_raise(2 * H + 1, c2, alpha, &kp, F3, &yf, &ws3);
                CHECK(rc == SSI_SUCCESS || rc == SSI_ENONFINITE, "element: raise refused its own call");
                for (i = 0, e = 0.0; rc == SSI_SUCCESS && i < SSI_HB_NC(2 * H + 1); i++)
                    e = fmax(e, fabs((double)F3[i] - (double)F2[i]));
                CHECK(e <= FZ_F_TOL(nc1), "element: raised F differs");
                CHECK(rc != SSI_SUCCESS || (yf >= SSI_C(0.0) && yf <= SSI_C(1.0) + 1e-6),
                      "element: raised yield fraction outside [0, 1]");
            }
        }
    }
    if (!want_dF)
        return;
    CHECK(all_finite(n * n, dF), "element: success with a non-finite dF");
    /* the kept pieces give the same dF without the event search, and the
     * odd block of it where asked */
    if (!ssi_hb_bilinear_keep(&ws, &kp))
        return;
    odd = (fz_byte(r) & 1u) != 0;
    rc = ssi_hb_bilinear_jac(H, c, alpha, &kp, odd, dK, &ws2);
    CHECK(rc == SSI_SUCCESS, "element: kept Jacobian refused its own call");
    for (i = 0; i < n * n; i++) {
        const int ri = i / n, cj = i % n;
        const int in_block = cj == 0 || (((ri + 1) / 2) % 2 == 1 && ((cj + 1) / 2) % 2 == 1);

        if (!odd || !info.yielding || in_block)
            CHECK(dK[i] == dF[i], "element: kept Jacobian differs from the direct one");
        else
            CHECK(dK[i] == SSI_C(0.0), "element: odd Jacobian outside its block not 0");
    }
}

/* The models' equations at orders up to 15 or the compiled maximum
 * (higher orders are the element part's; the equations' code does not
 * depend on the order). */
#define HMOD (SSI_HB_H_MAX < 15 ? SSI_HB_H_MAX : 15)
#define NMAX (SSI_HB_NS_MAX * SSI_HB_NC(HMOD))

/* Reals of the workspace buffer: every declared model fits at HMOD. */
#define BUFLEN (1L << 17)

/* The slaved tail of a solution X of s (ssi_hb_tail) to the host's order:
 * documented statuses; success with a finite Y whose tail settled (its
 * last step at most SSI_HB_TAIL_DROP of its first, or no tail at all);
 * where it did not, ssi_hb_tail_solve's Newton solve at K to ftol:
 * documented statuses, success only with a finite Y. */
static void fuzz_tail(ssi_hb *s, ssi_real omega, const ssi_real *X, ssi_real ftol)
{
    static ssi_real tbuf[BUFLEN], Y[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];
    const int K = SSI_HB_TAIL_K(s->H);
    ssi_hb t;
    int rc;

    if (K <= s->H || ssi_hb_buf_len(s->m, K) > BUFLEN ||
        ssi_hb_init(&t, s->m, s->p, K, s->odd, tbuf, BUFLEN) != SSI_SUCCESS)
        return;
    rc = ssi_hb_tail(s, &t, omega, X, Y);
    CHECK(rc == SSI_SUCCESS || rc == SSI_ENONFINITE || rc == SSI_ESINGULAR ||
              rc == SSI_EMAXITER,
          "tail: a documented status");
    if (rc != SSI_SUCCESS) {
        /* the host's path: the order-K equations by Newton from X */
        rc = ssi_hb_tail_solve(s, &t, omega, X, Y, ftol, 30);
        CHECK(rc == SSI_SUCCESS || rc == SSI_ENONFINITE || rc == SSI_ESINGULAR ||
                  rc == SSI_EMAXITER || rc == SSI_ENOPROG,
              "tail by Newton: a documented status");
        CHECK(rc != SSI_SUCCESS || (t.tail_newton && all_finite(s->m->ns * t.nc, Y)),
              "tail by Newton: success without a finite Y");
        return;
    }
    CHECK(all_finite(s->m->ns * t.nc, Y), "tail: success with a non-finite Y");
    CHECK(t.iters >= 1 && t.iters <= SSI_HB_TAIL_ROUNDS &&
              (t.iters == 1 || t.tail_ratio <= SSI_HB_TAIL_DROP),
          "tail: success without settling");
}

static void fuzz_model(fz_reader *r)
{
    static ssi_real buf[BUFLEN];
    static ssi_real X[NMAX], R[NMAX], J[NMAX * NMAX], dw[NMAX], x[NMAX];
    const ssi_dmodel *m;
    double in[SSI_DM_NIN_MAX], rmax, lvl;
    ssi_real p[SSI_DM_NP_MAX], omega, ftol;
    ssi_hb s;
    long len;
    int H, odd, rc, bad = -2, j, max_iter, nx;
    unsigned mask;

    if (ssi_dmodel_count < 1)
        return;
    m = ssi_dmodels[fz_byte(r) % (unsigned)ssi_dmodel_count];
    ssi_dm_defaults(m, in);
    /* inputs: some moved within or out of their ranges */
    mask = fz_byte(r);
    for (j = 0; j < m->n_in && j < 8; j++)
        if (mask & (1u << j))
            in[j] = fz_double(r, in[j]);
    if (ssi_dm_validate(m, in, &bad) != SSI_SUCCESS ||
        ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS)
        return;
    H = fz_order(r, HMOD);
    odd = (fz_byte(r) & 1u) != 0;
    len = ssi_hb_buf_len(m, H);
    CHECK(len >= 1 && len <= BUFLEN, "model: buffer length within the harness's bound");
    rc = ssi_hb_init(&s, m, p, H, odd, buf, len - 1);
    CHECK(rc == SSI_EBADPARAM || rc == SSI_EBADMODEL, "model: a short buffer accepted");
    rc = ssi_hb_init(&s, m, p, H, odd, buf, len);
    if (rc != SSI_SUCCESS) {
        CHECK(rc == SSI_EBADMODEL, "model: init refused a fitting buffer");
        return;
    }
    nx = m->ns * s.nc;
    CHECK(s.n >= 1 && s.n <= NMAX && nx <= NMAX, "model: unknowns within the bound");
    omega = (ssi_real)fz_double(r, 1.0);
    for (j = 0; j < nx; j++)
        X[j] = SSI_C(0.0);
    fz_coefs(r, H, (ssi_real)fz_double(r, 1.0), X);
    for (j = 1; j < m->ns; j++)
        fz_coefs(r, H, (ssi_real)fz_double(r, 1.0), X + (ptrdiff_t)j * s.nc);
    if (odd)   /* the layout's inactive entries are the caller's to zero */
        for (j = 0; j < nx; j++)
            if (((j % s.nc + 1) / 2) % 2 == 0)
                X[j] = SSI_C(0.0);

    rc = ssi_hb_residual(&s, omega, X, R, J, dw);
    CHECK(rc == SSI_SUCCESS || rc == SSI_EBADPARAM || rc == SSI_ENONFINITE,
          "model: residual, a documented status");
    if (rc == SSI_SUCCESS) {
        CHECK(all_finite(s.n, R) && all_finite(s.n * s.n, J) && all_finite(s.n, dw),
              "model: residual success with non-finite R, J or dR/dOmega");
        rc = ssi_hb_residual_pinned(&s, omega, X, R, J, NULL);
        CHECK(rc == SSI_SUCCESS || (rc == SSI_ENONFINITE && s.ngauge > 0),
              "model: pinned residual refused where the residual passed, with no gauge");
        if (rc == SSI_SUCCESS)
            CHECK(all_finite(s.n, R) && all_finite(s.n * s.n, J),
                  "model: pinned R or J non-finite");
        for (j = 0; j < m->base.ne; j++) {
            const ssi_real t = ssi_hb_element_top(&s, X, j);

            CHECK(t >= SSI_C(0.0), "model: an element's top_peak negative or NaN");
        }
    }
    if (!(omega > SSI_C(0.0)) || !all_finite(nx, X))
        return;
    ftol = (fz_byte(r) & 1u) ? (ssi_real)fz_double(r, 1e-10) : SSI_C(1e-10);
    max_iter = (int)(fz_byte(r) % 12u) - 1;
    if (fz_byte(r) & 1u) {
        rc = ssi_hb_solve(&s, omega, X, ftol, max_iter);
    } else {
        /* from a KB state: X's first harmonics, or any */
        ssi_real z[2 * SSI_HB_NS_MAX];

        ssi_hb_first(&s, X, z);
        if (fz_byte(r) & 1u)
            for (j = 0; j < 2 * m->ns; j++)
                z[j] = (ssi_real)fz_double(r, 1.0);
        rc = ssi_hb_solve_kb(&s, omega, z, X, ftol, max_iter);
        CHECK(s.H == H && s.nc == SSI_HB_NC(H), "model: solve_kb left the coarse order bound");
        if (!all_finite(2 * m->ns, z))
            CHECK(rc != SSI_SUCCESS, "model: solve_kb success from a non-finite z");
    }
    CHECK(rc == SSI_SUCCESS || rc == SSI_EBADPARAM || rc == SSI_ENONFINITE ||
              rc == SSI_ESINGULAR || rc == SSI_ENOPROG || rc == SSI_EMAXITER,
          "model: solve, a documented status");
    if (rc != SSI_SUCCESS)
        return;
    CHECK(ftol > SSI_C(0.0) && max_iter >= 1, "model: solve accepted a bad ftol or max_iter");
    CHECK(all_finite(nx, X), "model: solve success with a non-finite X");
    /* R pinned by the gauge the solve ended with (J = NULL keeps it: a
     * gauge read off J at X could differ in its scale), J for the level */
    rc = ssi_hb_residual_pinned(&s, omega, X, R, NULL, NULL);
    CHECK(rc == SSI_SUCCESS || (rc == SSI_ENONFINITE && s.ngauge > 0),
          "model: the solution's residual refused");
    if (rc != SSI_SUCCESS)
        return;
    rc = ssi_hb_residual(&s, omega, X, dw, J, NULL);
    CHECK(rc == SSI_SUCCESS, "model: the solution's Jacobian refused");
    ssi_hb_unknowns(&s, X, x);
    fz_levels(s.n, R, J, x, &rmax, &lvl);
    CHECK(rmax <= (double)ftol || rmax <= lvl, "model: solve success above ftol and rounding");
    fuzz_tail(&s, omega, X, ftol);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_reader r = {data, size};

    if (fz_byte(&r) & 1u)
        fuzz_element(&r);
    else
        fuzz_model(&r);
    return 0;
}
