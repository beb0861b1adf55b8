/*
 * ssi host: steady-state time histories of the generic first-order system
 * (ssi_th_sys) with exact bilinear elements: GSL odeiv2 with implicit
 * steppers and the composed Jacobian, reversal location, the steady-state
 * criterion, Fourier projection of the first harmonics, true peaks and
 * means; see timehistory.h.  The harmonic balance and initial states are in
 * th_harmonic.c, the KB side in th_kb.c.
 */
#include "timehistory.h"

#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include "hysteresis.h"

#define NY SSI_TH_NY_MAX
#define NE SSI_TH_NE_MAX
#define NH SSI_TH_NH_MAX
#define TH_PI 3.14159265358979323846
/* Sub-segments after a located reversal: every element can reverse inside
 * one segment, so ne splits are needed at most; the rest is margin. */
#define TH_MAX_SPLITS (NE + 2)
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

/* ---- the integration ---------------------------------------------------- */
typedef struct th_ctx {
    const ssi_th_sys *S;
    double omega;
    /* Forcing Re(F e^{i Omega tau}) = fc cos(Omega tau) + fs sin(Omega tau). */
    double fc[NY], fs[NY];
    ssi_hyst el[NE];
    long nfev, njev;
} th_ctx;

/* y = a x for the rows x cols row-major a. */
static void matvec(const double *a, int rows, int cols, const double *x,
                   double *y)
{
    int k, j;

    for (k = 0; k < rows; ++k) {
        y[k] = 0.0;
        for (j = 0; j < cols; ++j)
            y[k] += a[k * cols + j] * x[j];
    }
}

/* delta = D y. */
static void th_delta(const ssi_th_sys *S, const double *y, double *delta)
{
    matvec(S->D, S->ne, S->ny, y, delta);
}

static int th_rhs(double t, const double y[], double dydt[], void *params)
{
    th_ctx *c = (th_ctx *)params;
    const ssi_th_sys *S = c->S;
    const double co = cos(c->omega * t), si = sin(c->omega * t);
    double delta[NE], f[NE];
    int i, j, n = S->ny;

    c->nfev++;
    th_delta(S, y, delta);
    for (i = 0; i < S->ne; ++i)
        f[i] = ssi_hyst_force(&c->el[i], delta[i], 0, 0);
    for (i = 0; i < n; ++i) {
        double v = c->fc[i] * co + c->fs[i] * si;
        for (j = 0; j < n; ++j)
            v += S->A[i * n + j] * y[j];
        for (j = 0; j < S->ne; ++j)
            v += S->B[i * S->ne + j] * f[j];
        dydt[i] = v;
        if (!isfinite(v))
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
    const ssi_th_sys *S = c->S;
    const double w = c->omega, co = cos(w * t), si = sin(w * t);
    double delta[NE], kt[NE];
    int i, j, k, n = S->ny;

    c->njev++;
    th_delta(S, y, delta);
    for (i = 0; i < S->ne; ++i)
        (void)ssi_hyst_force(&c->el[i], delta[i], &kt[i], 0);
    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            double v = S->A[i * n + j];
            for (k = 0; k < S->ne; ++k)
                v += S->B[i * S->ne + k] * kt[k] * S->D[k * n + j];
            dfdy[i * n + j] = v;
        }
        dfdt[i] = w * (c->fs[i] * co - c->fc[i] * si);
    }
    return GSL_SUCCESS;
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
    int n, ne, locate;
    double t;
    double y[NY];
    double delta[NE], v[NE];  /* at t */
    double hi[NE], lo[NE];    /* running max, min of delta in the cycle */
    long relocations;
} th_run;

static void th_extreme(th_run *R, int k, double d)
{
    if (d > R->hi[k])
        R->hi[k] = d;
    if (d < R->lo[k])
        R->lo[k] = d;
}

/* delta and its rate D y' at R->t. */
static int th_eval_at(th_run *R)
{
    double dydt[NY];
    int rc = th_rhs(R->t, R->y, dydt, &R->c);

    if (rc != GSL_SUCCESS)
        return SSI_TH_ENONFINITE;
    th_delta(R->c.S, R->y, R->delta);
    th_delta(R->c.S, dydt, R->v);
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
 * elastic range), the segment is redone up to the first such reversal, the
 * states are committed there and the rest follows as a new segment.
 */
static int th_segment(th_run *R, double tb)
{
    double ta, ya[NY], da[NE], va[NE];
    int split, k, rc;

    for (split = 0;; ++split) {
        double tr = tb;
        int need = 0;

        ta = R->t;
        memcpy(ya, R->y, sizeof ya);
        memcpy(da, R->delta, sizeof da);
        memcpy(va, R->v, sizeof va);
        rc = th_advance(R, tb);
        if (rc != SSI_TH_OK)
            return rc;
        for (k = 0; k < R->ne; ++k) {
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
        for (k = 0; k < R->ne; ++k) {
            th_extreme(R, k, R->delta[k]);
            (void)ssi_hyst_commit(&R->c.el[k], da[k], R->delta[k], 0);
        }
        /* The driver's step history ends at tr: the next leg starts fresh. */
        gsl_odeiv2_driver_reset(R->drv);
    }
    for (k = 0; k < R->ne; ++k) {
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

/* Relative change of the nh complex harmonics between two cycles;
 * components far below the largest (e.g. Gamma_theta of a symmetric
 * building) are measured against 1e-6 of it rather than their own size. */
static double th_change(int nh, const double *ar, const double *ai,
                        const double *br, const double *bi)
{
    double big = 0.0, worst = 0.0;
    int k;

    for (k = 0; k < nh; ++k)
        if (hypot(ar[k], ai[k]) > big)
            big = hypot(ar[k], ai[k]);
    for (k = 0; k < nh; ++k) {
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

/* Tracked values at y: (Qm y, D y). */
static void th_tracked(const ssi_th_sys *S, const double *y, double *q)
{
    matvec(S->Qm, S->nq, S->ny, y, q);
    th_delta(S, y, q + S->nq);
}

static int sys_ok(const ssi_th_sys *s)
{
    int e;

    if (s == 0 || s->ny < 1 || s->ny > NY || s->ne < 0 || s->ne > NE ||
        s->nq < 0 || s->nq > SSI_TH_NQ_MAX || !isfinite(s->acc))
        return 0;
    for (e = 0; e < s->ne; ++e)
        if (!(s->alpha[e] >= 0.0 && s->alpha[e] <= 1.0))
            return 0;
    return 1;
}

#define TH_AVG_MAX 64

int ssi_th_run_sys(const ssi_th_sys *S, double omega, const ssi_th_opts *o,
                   const ssi_th_init *init, ssi_th_result *r)
{
    th_run R;
    const int nseg = o->segments;
    const double T = 2.0 * TH_PI / omega, h = T / (double)nseg;
    double hr[TH_AVG_MAX][NH], hi[TH_AVG_MAX][NH];
    double prev_change = HUGE_VAL;
    int cyc, k, j, rc = SSI_TH_OK, navg, steady = 0, nh;
    gsl_error_handler_t *old;

    if (!sys_ok(S))
        return ssi_th_fail(r, SSI_TH_EBADMODEL);
    ssi_th_fail(r, SSI_TH_EBADPARAM);
    r->nq = S->nq;
    r->ne = S->ne;
    nh = S->nq + S->ne;
    if (!(omega > 0.0) || !isfinite(omega) || nseg < 16 ||
        !(o->rtol > 0.0) || !(o->atol > 0.0) || !(o->ss_tol > 0.0) ||
        o->min_cycles < 2 || o->max_cycles < o->min_cycles ||
        o->avg_cycles < 1 || o->avg_cycles > TH_AVG_MAX ||
        o->avg_cycles > o->min_cycles)
        return r->status;

    memset(&R, 0, sizeof R);
    R.c.S = S;
    R.c.omega = omega;
    /* F = acc (G2 - i G1/Omega - G0/Omega^2): fc = Re F, fs = -Im F. */
    for (j = 0; j < S->ny; ++j) {
        R.c.fc[j] = S->acc * (S->G2[j] - S->G0[j] / (omega * omega));
        R.c.fs[j] = S->acc * S->G1[j] / omega;
    }
    for (k = 0; k < S->ne; ++k) {
        ssi_hyst_init(&R.c.el[k], S->alpha[k]);
        R.c.el[k].xp = init->xp[k];
    }
    R.n = S->ny;
    R.ne = S->ne;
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
        double sr[NH] = {0}, si[NH] = {0}, mean[NE] = {0};
        double *cr = hr[cyc % o->avg_cycles], *ci = hi[cyc % o->avg_cycles];
        double change;
        int finite = 1;

        for (j = 0; j < R.ne; ++j)
            R.hi[j] = R.lo[j] = R.delta[j];
        for (k = 1; k <= nseg && rc == SSI_TH_OK; ++k) {
            /* Segment ends from the integer count: no drift in phase. */
            const double tb = ((double)cyc * nseg + k) * h;
            double q[NH], c, s;
            rc = th_segment(&R, tb);
            if (rc != SSI_TH_OK)
                break;
            th_tracked(S, R.y, q);
            c = cos(omega * tb);
            s = sin(omega * tb);
            /* Periodic trapezoid rule: q = Re(Q e^{i W tau}) gives
             * Q = (2/N) sum q e^{-i W tau_k}. */
            for (j = 0; j < nh; ++j) {
                sr[j] += q[j] * c;
                si[j] -= q[j] * s;
            }
            for (j = 0; j < R.ne; ++j)
                mean[j] += q[S->nq + j];
        }
        if (rc != SSI_TH_OK)
            break;
        for (j = 0; j < nh; ++j) {
            cr[j] = 2.0 * sr[j] / nseg;
            ci[j] = 2.0 * si[j] / nseg;
        }
        /* r->qr, r->qi still hold the previous cycle here. */
        change = cyc > 0 ? th_change(nh, cr, ci, r->qr, r->qi) : HUGE_VAL;
        memcpy(r->qr, cr, sizeof r->qr);
        memcpy(r->qi, ci, sizeof r->qi);
        for (j = 0; j < R.ne; ++j) {
            r->peak[j] = fmax(R.hi[j], -R.lo[j]);
            r->half[j] = 0.5 * (R.hi[j] - R.lo[j]);
            r->mean[j] = mean[j] / nseg;
            if (!isfinite(r->peak[j]))
                finite = 0;
        }
        r->change = change;
        r->cycles = cyc + 1;
        if (!finite) {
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
    memcpy(r->x, R.y, sizeof r->x);
    for (k = 0; k < R.ne; ++k)
        r->xp[k] = R.c.el[k].xp;
    r->nfev = R.c.nfev;
    r->njev = R.c.njev;
    r->relocations = R.relocations;
    gsl_odeiv2_driver_free(R.drv);
    gsl_set_error_handler(old);

    if (rc == SSI_TH_OK && !steady)
        rc = SSI_TH_NOSTEADY;
    /* Final harmonics: mean over the last avg_cycles cycles. */
    navg = r->cycles < o->avg_cycles ? r->cycles : o->avg_cycles;
    for (j = 0; j < nh; ++j) {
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

int ssi_th_fail(ssi_th_result *r, int status)
{
    memset(r, 0, sizeof *r);
    r->status = status;
    return status;
}

int ssi_th_run(const ssi_model *m, const ssi_real *p, double omega,
               const ssi_th_opts *o, const ssi_th_init *init,
               ssi_th_result *r)
{
    ssi_th_sys S;

    if (ssi_th_sys_variant(m, p, &S) != SSI_TH_OK)
        return ssi_th_fail(r, SSI_TH_EBADMODEL);
    return ssi_th_run_sys(&S, omega, o, init, r);
}
