/*
 * ssi host: steady-state time histories of the generated time-domain
 * equations with exact bilinear elements (GSL odeiv2, implicit steppers with
 * the composed Jacobian), Fourier projection of the first harmonics, true
 * peaks, and the harmonic balance of the same equations; see timehistory.h.
 */
#include "timehistory.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_permutation.h>
#include <gsl/gsl_vector.h>

#include "hysteresis.h"

#define NY SSI_NY_MAX
#define TH_PI 3.14159265358979323846
/* Sub-segments after a located reversal: both elements can reverse inside
 * one segment, so two splits are needed at most; the rest is margin. */
#define TH_MAX_SPLITS 4
/* odeiv2 steps per segment before the driver gives up. */
#define TH_NMAX_PER_SEGMENT 200000

const char *ssi_th_status_name(int status)
{
    switch (status) {
    case SSI_TH_OK:         return "ok";
    case SSI_TH_NOSTEADY:   return "no_steady_state";
    case SSI_TH_EINTEG:     return "integration_failed";
    case SSI_TH_ENONFINITE: return "nonfinite";
    case SSI_TH_EBADMODEL:  return "bad_model";
    case SSI_TH_EBADPARAM:  return "bad_param";
    case SSI_TH_ENOMEM:     return "no_memory";
    case SSI_TH_ESINGULAR:  return "singular";
    default:                return "error";
    }
}

const char *ssi_th_stepper_name(int stepper)
{
    switch (stepper) {
    case SSI_TH_RK4IMP: return "rk4imp";
    case SSI_TH_BSIMP:  return "bsimp";
    case SSI_TH_MSBDF:  return "msbdf";
    default:            return 0;
    }
}

void ssi_th_opts_default(ssi_th_opts *o)
{
    o->segments = 256;
    o->rtol = 1e-10;
    o->atol = 1e-12;
    o->ss_tol = 1e-7;
    o->min_cycles = 4;
    o->max_cycles = 4000;
    o->avg_cycles = 2;
    o->locate = 1;
    o->stepper = SSI_TH_RK4IMP;
}

static int model_ok(const ssi_model *m)
{
    return m != 0 && m->ny > 0 && m->ny <= NY && m->td_rhs != 0 &&
           m->td_jac != 0 && m->td_delta != 0 && m->np == SSI_NP;
}

/* The constant matrices of the time-domain form: A = d rhs/dx at fixed f,
 * B = d rhs/df, D = d delta/dx (all from td_jac), and g = d rhs/d ug_acc,
 * the column of td_rhs that the ground acceleration multiplies (the
 * equations are linear in x, f and ug_acc, so one evaluation gives it). */
typedef struct th_mats {
    int ny;
    double A[NY * NY], B[NY * 2], D[2 * NY], g[NY];
} th_mats;

static void th_mats_get(const ssi_model *m, const ssi_real *p, th_mats *M)
{
    ssi_real a[NY * NY], b[NY * 2], d[2 * NY], x0[NY], dx[NY], f0[2];
    int i, n = m->ny;

    M->ny = n;
    m->td_jac(p, a, b, d);
    for (i = 0; i < n * n; ++i)
        M->A[i] = (double)a[i];
    for (i = 0; i < n * 2; ++i) {
        M->B[i] = (double)b[i];
        M->D[i] = (double)d[i];
    }
    for (i = 0; i < n; ++i)
        x0[i] = 0;
    f0[0] = f0[1] = 0;
    m->td_rhs(x0, (ssi_real)1, f0, p, dx);
    for (i = 0; i < n; ++i)
        M->g[i] = (double)dx[i];
}

void ssi_th_describing(double alpha, double a, double *out)
{
    ssi_real df[4];

    ssi_gen_df((ssi_real)(a * a), (ssi_real)alpha, df);
    out[0] = (double)df[0];   /* c = C(A)/A  */
    out[1] = -(double)df[1];  /* -s = -S(A)/A: N = c - i s, eq. (25) */
}

int ssi_th_harmonic(const ssi_model *m, const ssi_real *p, double omega,
                    const double *N, ssi_th_harm *h)
{
    th_mats M;
    gsl_matrix_complex *a;
    gsl_vector_complex *b, *x;
    gsl_permutation *perm;
    ssi_real xs[NY] = {0}, dl[2], gm[2];
    int i, j, k, n, sig, rc = SSI_TH_OK;

    if (!model_ok(m))
        return SSI_TH_EBADMODEL;
    if (!(omega > 0.0) || !isfinite(omega))
        return SSI_TH_EBADPARAM;
    th_mats_get(m, p, &M);
    n = M.ny;
    a = gsl_matrix_complex_alloc((size_t)n, (size_t)n);
    b = gsl_vector_complex_alloc((size_t)n);
    x = gsl_vector_complex_alloc((size_t)n);
    perm = gsl_permutation_alloc((size_t)n);
    if (a == 0 || b == 0 || x == 0 || perm == 0) {
        rc = SSI_TH_ENOMEM;
        goto done;
    }
    /* i Omega X = A X + B diag(N) D X + g G_a (forcing G_a cos(Omega tau)). */
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            double re = -M.A[i * n + j], im = 0.0;
            for (k = 0; k < 2; ++k) {
                re -= M.B[i * 2 + k] * N[2 * k] * M.D[k * n + j];
                im -= M.B[i * 2 + k] * N[2 * k + 1] * M.D[k * n + j];
            }
            if (i == j)
                im += omega;
            gsl_matrix_complex_set(a, (size_t)i, (size_t)j,
                                   gsl_complex_rect(re, im));
        }
        gsl_vector_complex_set(b, (size_t)i,
                               gsl_complex_rect(M.g[i] * (double)p[SSI_P_GA], 0.0));
    }
    {
        gsl_error_handler_t *old = gsl_set_error_handler_off();
        int e = gsl_linalg_complex_LU_decomp(a, perm, &sig);
        if (e == 0)
            e = gsl_linalg_complex_LU_solve(a, perm, b, x);
        gsl_set_error_handler(old);
        if (e != 0) {
            rc = SSI_TH_ESINGULAR;
            goto done;
        }
    }
    h->ny = n;
    for (i = 0; i < n; ++i) {
        gsl_complex v = gsl_vector_complex_get(x, (size_t)i);
        h->xr[i] = GSL_REAL(v);
        h->xi[i] = GSL_IMAG(v);
        if (!isfinite(h->xr[i]) || !isfinite(h->xi[i]))
            rc = SSI_TH_ESINGULAR;
    }
    /* td_delta is linear in x: apply it to the real and imaginary parts. */
    for (k = 0; k < 2; ++k) {
        const double *src = k == 0 ? h->xr : h->xi;
        double *q = k == 0 ? h->qr : h->qi;
        for (i = 0; i < n; ++i)
            xs[i] = (ssi_real)src[i];
        m->td_delta(xs, p, dl, gm);
        q[0] = (double)gm[0];
        q[1] = (double)gm[1];
        q[2] = (double)dl[0];
        q[3] = (double)dl[1];
    }
done:
    if (perm != 0)
        gsl_permutation_free(perm);
    if (x != 0)
        gsl_vector_complex_free(x);
    if (b != 0)
        gsl_vector_complex_free(b);
    if (a != 0)
        gsl_matrix_complex_free(a);
    return rc;
}

void ssi_th_init_rest(const ssi_model *m, ssi_th_init *init)
{
    int i;

    (void)m;
    for (i = 0; i < NY; ++i)
        init->x[i] = 0.0;
    init->xp[0] = init->xp[1] = 0.0;
}

void ssi_th_init_harmonic(const ssi_model *m, const ssi_real *p,
                          const ssi_th_harm *h, ssi_th_init *init)
{
    int i, k;

    ssi_th_init_rest(m, init);
    for (i = 0; i < h->ny && i < NY; ++i)
        init->x[i] = h->xr[i];
    for (k = 0; k < 2; ++k) {
        /* delta_k(tau) = a cos(Omega tau + phi): the element comes from
         * rest to +a, goes round -a -> +a (a kinematic-hardening loop is
         * stable after one reversal) and then to its value at tau = 0,
         * each leg monotone so the return mapping is exact. */
        double a = hypot(h->qr[2 + k], h->qi[2 + k]);
        double phi = atan2(h->qi[2 + k], h->qr[2 + k]);
        ssi_hyst e;

        ssi_hyst_init(&e, (double)p[SSI_P_ALPHA]);
        if (phi < 0.0)
            phi += 2.0 * TH_PI;
        ssi_hyst_commit(&e, 0.0, a, 0);
        ssi_hyst_commit(&e, a, -a, 0);
        ssi_hyst_commit(&e, -a, a, 0);
        if (phi <= TH_PI) {
            ssi_hyst_commit(&e, a, a * cos(phi), 0);
        } else {
            ssi_hyst_commit(&e, a, -a, 0);
            ssi_hyst_commit(&e, -a, a * cos(phi), 0);
        }
        init->xp[k] = e.xp;
    }
}

/* ---- the integration ---------------------------------------------------- */
typedef struct th_ctx {
    const ssi_model *m;
    const ssi_real *p;
    th_mats M;
    double omega, ga;
    ssi_hyst el[2];
    long nfev, njev;
} th_ctx;

static void th_delta(const th_ctx *c, const double *y, double *delta,
                     double *gam)
{
    ssi_real xs[NY] = {0}, dl[2], gm[2];
    int i;

    for (i = 0; i < c->M.ny; ++i)
        xs[i] = (ssi_real)y[i];
    c->m->td_delta(xs, c->p, dl, gam != 0 ? gm : 0);
    delta[0] = (double)dl[0];
    delta[1] = (double)dl[1];
    if (gam != 0) {
        gam[0] = (double)gm[0];
        gam[1] = (double)gm[1];
    }
}

static int th_rhs(double t, const double y[], double dydt[], void *params)
{
    th_ctx *c = (th_ctx *)params;
    ssi_real xs[NY], dx[NY], f[2];
    double delta[2];
    int i, n = c->M.ny;

    c->nfev++;
    th_delta(c, y, delta, 0);
    for (i = 0; i < 2; ++i)
        f[i] = (ssi_real)ssi_hyst_force(&c->el[i], delta[i], 0, 0);
    for (i = 0; i < n; ++i)
        xs[i] = (ssi_real)y[i];
    c->m->td_rhs(xs, (ssi_real)(c->ga * cos(c->omega * t)), f, c->p, dx);
    for (i = 0; i < n; ++i) {
        dydt[i] = (double)dx[i];
        if (!isfinite(dydt[i]))
            return GSL_EBADFUNC;
    }
    return GSL_SUCCESS;
}

/* J = A + B diag(kt) D with kt the element tangents of the return mapping at
 * the current displacement; df/dt from the forcing alone. */
static int th_jac(double t, const double y[], double *dfdy, double dfdt[],
                  void *params)
{
    th_ctx *c = (th_ctx *)params;
    double delta[2], kt[2];
    const double dug = -c->ga * c->omega * sin(c->omega * t);
    int i, j, n = c->M.ny;

    c->njev++;
    th_delta(c, y, delta, 0);
    for (i = 0; i < 2; ++i)
        (void)ssi_hyst_force(&c->el[i], delta[i], &kt[i], 0);
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j)
            dfdy[i * n + j] = c->M.A[i * n + j] +
                              c->M.B[i * 2] * kt[0] * c->M.D[j] +
                              c->M.B[i * 2 + 1] * kt[1] * c->M.D[n + j];
        dfdt[i] = c->M.g[i] * dug;
    }
    return GSL_SUCCESS;
}

/* Element displacement rates d delta/d tau = D x'. */
static void th_rates(const th_ctx *c, const double *dydt, double *v)
{
    int k, j, n = c->M.ny;

    for (k = 0; k < 2; ++k) {
        v[k] = 0.0;
        for (j = 0; j < n; ++j)
            v[k] += c->M.D[k * n + j] * dydt[j];
    }
}

/* Cubic Hermite interpolant of delta on a step of length h from values
 * d0, d1 and rates v0, v1: the s in (0, 1) where its derivative vanishes
 * (v0 v1 < 0 brackets one), by bisection, and the value there. */
static double hermite_extremum(double d0, double d1, double v0, double v1,
                               double h, double *value)
{
    const double c2 = 6.0 * d0 + 3.0 * h * v0 - 6.0 * d1 + 3.0 * h * v1;
    const double c1 = -6.0 * d0 - 4.0 * h * v0 + 6.0 * d1 - 2.0 * h * v1;
    const double c0 = h * v0;
    double lo = 0.0, hi = 1.0, s = 0.5, s2, s3;
    int it;

    for (it = 0; it < 60; ++it) {
        double fm;
        s = 0.5 * (lo + hi);
        fm = (c2 * s + c1) * s + c0;
        if ((fm > 0.0) == (c0 > 0.0))
            lo = s;
        else
            hi = s;
    }
    s2 = s * s;
    s3 = s2 * s;
    *value = (2.0 * s3 - 3.0 * s2 + 1.0) * d0 + (s3 - 2.0 * s2 + s) * h * v0 +
             (-2.0 * s3 + 3.0 * s2) * d1 + (s3 - s2) * h * v1;
    return s;
}

typedef struct th_run {
    th_ctx c;
    gsl_odeiv2_system sys;
    gsl_odeiv2_driver *drv;
    int n, locate;
    double t;
    double y[NY];
    double delta[2], v[2];  /* at t */
    double hi[2], lo[2];    /* running max, min of delta in the cycle */
    long relocations;
} th_run;

static void th_extreme(th_run *R, int k, double d)
{
    if (d > R->hi[k])
        R->hi[k] = d;
    if (d < R->lo[k])
        R->lo[k] = d;
}

static int th_eval_at(th_run *R)
{
    double dydt[NY];
    int rc = th_rhs(R->t, R->y, dydt, &R->c);

    if (rc != GSL_SUCCESS)
        return SSI_TH_ENONFINITE;
    th_delta(&R->c, R->y, R->delta, 0);
    th_rates(&R->c, dydt, R->v);
    return SSI_TH_OK;
}

static int th_advance(th_run *R, double t1)
{
    int rc = gsl_odeiv2_driver_apply(R->drv, &R->t, t1, R->y);
    int i;

    if (rc == GSL_EBADFUNC)
        return SSI_TH_ENONFINITE;
    if (rc != GSL_SUCCESS)
        return SSI_TH_EINTEG;
    for (i = 0; i < R->n; ++i)
        if (!isfinite(R->y[i]))
            return SSI_TH_ENONFINITE;
    return th_eval_at(R);
}

/*
 * One segment [R->t, tb].  Forces inside are return-mapped from the states
 * committed at the segment start, exact while each element moves
 * monotonically.  If a yielding element reverses inside (its rate changes
 * sign and the return mapping at the interpolated extremum leaves the
 * elastic range), the segment is redone up to the reversal, the states are
 * committed there and the rest follows as a new segment.
 */
static int th_segment(th_run *R, double tb)
{
    double ta, ya[NY], da[2], va[2];
    int split, k, rc;

    for (split = 0;; ++split) {
        double tr = tb;
        int need = 0;

        ta = R->t;
        memcpy(ya, R->y, sizeof ya);
        da[0] = R->delta[0];
        da[1] = R->delta[1];
        va[0] = R->v[0];
        va[1] = R->v[1];
        rc = th_advance(R, tb);
        if (rc != SSI_TH_OK)
            return rc;
        for (k = 0; k < 2; ++k) {
            if (va[k] * R->v[k] < 0.0) {
                double dpk, xpn, s;
                s = hermite_extremum(da[k], R->delta[k], va[k], R->v[k],
                                     tb - ta, &dpk);
                th_extreme(R, k, dpk);
                (void)ssi_hyst_force(&R->c.el[k], dpk, 0, &xpn);
                if (R->locate && R->c.el[k].alpha != 1.0 &&
                    xpn != R->c.el[k].xp && split < TH_MAX_SPLITS) {
                    double tk = ta + s * (tb - ta);
                    if (tk > ta && tk < tb && tk < tr) {
                        tr = tk;
                        need = 1;
                    }
                }
            }
        }
        if (!need)
            break;
        /* Redo [ta, tr] from the saved state, commit at the reversal. */
        R->relocations++;
        memcpy(R->y, ya, sizeof ya);
        R->t = ta;
        gsl_odeiv2_driver_reset(R->drv);
        rc = th_advance(R, tr);
        if (rc != SSI_TH_OK)
            return rc;
        for (k = 0; k < 2; ++k) {
            th_extreme(R, k, R->delta[k]);
            (void)ssi_hyst_commit(&R->c.el[k], da[k], R->delta[k], 0);
        }
        /* The driver's step history ends at tr: the next leg starts fresh. */
        gsl_odeiv2_driver_reset(R->drv);
    }
    for (k = 0; k < 2; ++k) {
        th_extreme(R, k, R->delta[k]);
        (void)ssi_hyst_commit(&R->c.el[k], da[k], R->delta[k], 0);
    }
    return SSI_TH_OK;
}

static const gsl_odeiv2_step_type *th_step_type(int stepper)
{
    switch (stepper) {
    case SSI_TH_BSIMP: return gsl_odeiv2_step_bsimp;
    case SSI_TH_MSBDF: return gsl_odeiv2_step_msbdf;
    default:           return gsl_odeiv2_step_rk4imp;
    }
}

/* Relative change of the complex harmonics between two cycles; components
 * far below the largest (e.g. Gamma_theta of a symmetric building) are
 * measured against 1e-6 of it rather than their own size. */
static double th_change(const double *ar, const double *ai, const double *br,
                        const double *bi)
{
    double big = 0.0, worst = 0.0;
    int k;

    for (k = 0; k < 4; ++k)
        if (hypot(ar[k], ai[k]) > big)
            big = hypot(ar[k], ai[k]);
    for (k = 0; k < 4; ++k) {
        double den = hypot(ar[k], ai[k]);
        double e;
        if (den < 1e-6 * big)
            den = 1e-6 * big;
        if (!(den > 0.0))
            continue;
        e = hypot(ar[k] - br[k], ai[k] - bi[k]) / den;
        if (!(e <= worst))
            worst = e;
    }
    return worst;
}

#define TH_AVG_MAX 64

int ssi_th_run(const ssi_model *m, const ssi_real *p, double omega,
               const ssi_th_opts *o, const ssi_th_init *init,
               ssi_th_result *r)
{
    th_run R;
    const int nseg = o->segments;
    const double T = 2.0 * TH_PI / omega, h = T / (double)nseg;
    double hr[TH_AVG_MAX][4], hi[TH_AVG_MAX][4];
    double prev_change = HUGE_VAL;
    int cyc, k, j, rc = SSI_TH_OK, navg, steady = 0;
    gsl_error_handler_t *old;

    memset(r, 0, sizeof *r);
    r->status = SSI_TH_EBADPARAM;
    if (!model_ok(m)) {
        r->status = SSI_TH_EBADMODEL;
        return r->status;
    }
    if (!(omega > 0.0) || !isfinite(omega) || nseg < 16 ||
        !(o->rtol > 0.0) || !(o->atol > 0.0) || !(o->ss_tol > 0.0) ||
        o->min_cycles < 2 || o->max_cycles < o->min_cycles ||
        o->avg_cycles < 1 || o->avg_cycles > TH_AVG_MAX ||
        o->avg_cycles > o->min_cycles)
        return r->status;

    memset(&R, 0, sizeof R);
    R.c.m = m;
    R.c.p = p;
    th_mats_get(m, p, &R.c.M);
    R.c.omega = omega;
    R.c.ga = (double)p[SSI_P_GA];
    for (k = 0; k < 2; ++k) {
        ssi_hyst_init(&R.c.el[k], (double)p[SSI_P_ALPHA]);
        R.c.el[k].xp = init->xp[k];
    }
    R.n = m->ny;
    R.locate = o->locate;
    for (j = 0; j < R.n; ++j)
        R.y[j] = init->x[j];
    R.sys.function = th_rhs;
    R.sys.jacobian = th_jac;
    R.sys.dimension = (size_t)R.n;
    R.sys.params = &R.c;

    old = gsl_set_error_handler_off();
    R.drv = gsl_odeiv2_driver_alloc_y_new(&R.sys, th_step_type(o->stepper),
                                          0.1 * h, o->atol, o->rtol);
    if (R.drv == 0) {
        gsl_set_error_handler(old);
        r->status = SSI_TH_ENOMEM;
        return r->status;
    }
    gsl_odeiv2_driver_set_nmax(R.drv, TH_NMAX_PER_SEGMENT);
    R.t = 0.0;
    rc = th_eval_at(&R);

    for (cyc = 0; rc == SSI_TH_OK && cyc < o->max_cycles; ++cyc) {
        double sr[4] = {0, 0, 0, 0}, si[4] = {0, 0, 0, 0}, mean[2] = {0, 0};
        double *cr = hr[cyc % o->avg_cycles], *ci = hi[cyc % o->avg_cycles];
        double change;

        for (j = 0; j < 2; ++j)
            R.hi[j] = R.lo[j] = R.delta[j];
        for (k = 1; k <= nseg && rc == SSI_TH_OK; ++k) {
            /* Segment ends from the integer count: no drift in phase. */
            const double tb = ((double)cyc * nseg + k) * h;
            double q[4], c, s;
            rc = th_segment(&R, tb);
            if (rc != SSI_TH_OK)
                break;
            th_delta(&R.c, R.y, q + 2, q);
            c = cos(omega * tb);
            s = sin(omega * tb);
            /* Periodic trapezoid rule: q = Re(Q e^{i W tau}) gives
             * Q = (2/N) sum q e^{-i W tau_k}. */
            for (j = 0; j < 4; ++j) {
                sr[j] += q[j] * c;
                si[j] -= q[j] * s;
            }
            mean[0] += q[2];
            mean[1] += q[3];
        }
        if (rc != SSI_TH_OK)
            break;
        for (j = 0; j < 4; ++j) {
            cr[j] = 2.0 * sr[j] / nseg;
            ci[j] = 2.0 * si[j] / nseg;
        }
        /* r->qr, r->qi still hold the previous cycle here. */
        change = cyc > 0 ? th_change(cr, ci, r->qr, r->qi) : HUGE_VAL;
        memcpy(r->qr, cr, sizeof r->qr);
        memcpy(r->qi, ci, sizeof r->qi);
        for (j = 0; j < 2; ++j) {
            r->peak[j] = fmax(R.hi[j], -R.lo[j]);
            r->half[j] = 0.5 * (R.hi[j] - R.lo[j]);
        }
        r->mean[0] = mean[0] / nseg;
        r->mean[1] = mean[1] / nseg;
        r->change = change;
        r->cycles = cyc + 1;
        if (!isfinite(r->peak[0]) || !isfinite(r->peak[1])) {
            rc = SSI_TH_ENONFINITE;
            break;
        }
        /* Steady state: two consecutive cycle-to-cycle changes below
         * ss_tol (one alone can be a coincidence of a beating transient). */
        if (cyc + 1 >= o->min_cycles && change < o->ss_tol &&
            prev_change < o->ss_tol) {
            steady = 1;
            break;
        }
        prev_change = change;
    }
    r->nfev = R.c.nfev;
    r->njev = R.c.njev;
    r->relocations = R.relocations;
    gsl_odeiv2_driver_free(R.drv);
    gsl_set_error_handler(old);

    if (rc == SSI_TH_OK && !steady)
        rc = SSI_TH_NOSTEADY;
    /* Final harmonics: mean over the last avg_cycles cycles. */
    navg = r->cycles < o->avg_cycles ? r->cycles : o->avg_cycles;
    for (j = 0; j < 4; ++j) {
        double ar = 0.0, ai = 0.0;
        for (k = 0; k < navg; ++k) {
            ar += hr[k][j];
            ai += hi[k][j];
        }
        if (navg > 0) {
            r->qr[j] = ar / navg;
            r->qi[j] = ai / navg;
        }
        r->amp[j] = hypot(r->qr[j], r->qi[j]);
    }
    r->status = rc;
    return rc;
}

/* ---- KB continuation and the verification point ------------------------- */
#define KB_MAX_STEP 0.005
#define KB_MAX_HALVINGS 12
#define KB_FTOL 1e-11
#define KB_MAX_ITER 60

static int kb_solve(const ssi_th_kb *k, double omega, ssi_real *z)
{
    int i, st = ssi_newton_solve(k->m, k->p, (ssi_real)omega, z,
                                 (ssi_real)KB_FTOL, KB_MAX_ITER, 0);
    if (st == SSI_SUCCESS)
        for (i = 0; i < k->m->nz; ++i)
            if (!isfinite((double)z[i]))
                st = SSI_ENONFINITE;
    return st;
}

int ssi_th_kb_start(ssi_th_kb *k, const ssi_model *m, const ssi_real *p,
                    double omega0)
{
    int st;

    k->m = m;
    k->p = p;
    k->jumps = 0;
    k->omega = omega0;
    if (m == 0 || m->nz != 4 || m->residual == 0)
        return SSI_EBADMODEL;
    st = ssi_linear_guess(m, p, (ssi_real)omega0, k->z);
    if (st == SSI_SUCCESS)
        st = kb_solve(k, omega0, k->z);
    return st;
}

static double kb_size(const ssi_th_kb *k, const ssi_real *z)
{
    ssi_real out[6];

    ssi_response(k->m, k->p, z, out);
    return (double)out[4] + (double)out[5];
}

int ssi_th_kb_advance(ssi_th_kb *k, double omega, int *jumped)
{
    double cur = k->omega, hstep = KB_MAX_STEP;
    ssi_real z[SSI_NZ_MAX], trial[SSI_NZ_MAX];
    int halvings = 0, st, jumps = 0;

    if (jumped != 0)
        *jumped = 0;
    if (!(omega >= cur))
        return SSI_EBADPARAM;
    memcpy(z, k->z, sizeof z);
    while (cur < omega) {
        double next = omega - cur <= hstep * (1.0 + 1e-9) ? omega : cur + hstep;
        memcpy(trial, z, sizeof trial);
        st = kb_solve(k, next, trial);
        if (st == SSI_SUCCESS) {
            memcpy(z, trial, sizeof z);
            cur = next;
            halvings = 0;
            hstep = KB_MAX_STEP;
            continue;
        }
        if (halvings < KB_MAX_HALVINGS) {
            ++halvings;
            hstep *= 0.5;
            continue;
        }
        {
            /* A fold: jump down to the lower branch at the next point. */
            static const double scale[] = {0.9, 0.75, 0.6, 0.45, 0.3, 0.2, 0.1};
            const double size = kb_size(k, z);
            size_t i;
            int found = 0;
            next = omega - cur <= KB_MAX_STEP ? omega : cur + KB_MAX_STEP;
            for (i = 0; i <= sizeof scale / sizeof scale[0] && !found; ++i) {
                int j;
                if (i < sizeof scale / sizeof scale[0]) {
                    for (j = 0; j < 4; ++j)
                        trial[j] = (ssi_real)(scale[i] * (double)z[j]);
                } else if (ssi_linear_guess(k->m, k->p, (ssi_real)next,
                                            trial) != SSI_SUCCESS) {
                    break;
                }
                if (kb_solve(k, next, trial) == SSI_SUCCESS &&
                    kb_size(k, trial) < size)
                    found = 1;
            }
            if (!found)
                return st;
            memcpy(z, trial, sizeof z);
            cur = next;
            halvings = 0;
            hstep = KB_MAX_STEP;
            ++jumps;
        }
    }
    memcpy(k->z, z, sizeof z);
    k->omega = omega;
    k->jumps += jumps;
    if (jumped != 0)
        *jumped = jumps > 0;
    return SSI_SUCCESS;
}

int ssi_th_verify_point(const ssi_model *m, const ssi_real *p, double omega,
                        const ssi_real *z, int start, const ssi_th_opts *o,
                        ssi_th_result *r)
{
    ssi_th_init init;

    if (start == SSI_TH_START_KB) {
        ssi_real out[6];
        double N[4];
        ssi_th_harm h;
        int st;

        if (z == 0) {
            memset(r, 0, sizeof *r);
            r->status = SSI_TH_EBADPARAM;
            return r->status;
        }
        ssi_response(m, p, z, out);
        ssi_th_describing((double)p[SSI_P_ALPHA], (double)out[4], N);
        ssi_th_describing((double)p[SSI_P_ALPHA], (double)out[5], N + 2);
        st = ssi_th_harmonic(m, p, omega, N, &h);
        if (st != SSI_TH_OK) {
            memset(r, 0, sizeof *r);
            r->status = st;
            return st;
        }
        ssi_th_init_harmonic(m, p, &h, &init);
    } else {
        ssi_th_init_rest(m, &init);
    }
    return ssi_th_run(m, p, omega, o, &init, r);
}
