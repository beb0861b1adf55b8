/*
 * verify_stability: the slow-flow stability verdict of KB points (the
 * core's, and the independent one of tests/spectrum/slowflow.h) against the
 * growth or decay of a perturbed time history started on the KB harmonic
 * state: buildings through runtime/host/timehistory.h, the folding Duffing
 * oscillator (the building never folds, docs/folds.md) through its own ODE,
 * integrated here with GSL odeiv2.
 *
 * Criterion.  Two time histories start on the harmonic state of the KB
 * point, one of them with every amplitude scaled by 1 + EPS.  D(n) is the
 * largest difference of their complex first harmonics (Gamma_x,
 * Gamma_theta, delta_1, delta_2 for a building; x for the Duffing) over
 * cycle n, relative to the largest harmonic.  The perturbation decays
 * when D(N1 + K)/D(N1) < 1/GROWTH and grows when it is > GROWTH; the test
 * fails when the sign disagrees with the verdict, or when neither holds.
 * K is chosen so that the slow flow's largest real part predicts a factor
 * e^2 over K cycles (capped at KMAX), so each case is measured where the
 * prediction says the change is clear.  The measured rate
 * ln(D(N1 + K)/D(N1))/(K T) must also be within a factor RATE of the slow
 * flow's max Re lambda: first-order averaging predicts the rate of the
 * slowest mode only roughly (it drops X'' and the damping's share of X',
 * docs/model.md), and the hysteretic element is not smooth, so RATE = 3
 * (measured ratios are printed).  For the unstable middle branch of the
 * fold, two starts scaled by 1 +- SPLIT must also end on different stable
 * branches: after FINAL cycles the 1 + SPLIT run is within FINAL_TOL of
 * the upper KB branch's amplitude and the 1 - SPLIT run within FINAL_TOL
 * of the lower one's.  SPLIT = 5 % exceeds the KB point's own distance
 * from the true saddle orbit, its one-harmonic error (with +-EPS both runs
 * fall the same way), and stays short of the other branches (11 % above,
 * 80 % below).  FINAL_TOL = 5 % covers that error for this Duffing
 * oscillator: the cubic term forces a third harmonic of
 * (gamma A^3/4)/(9 W^2 - 1), 2.5 % of A on the upper branch at W = 1.55
 * (measured 1.4 % off), and 5 % still separates the branches (A = 1.4
 * and 0.2).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>
#include <gsl/gsl_poly.h>

#include "slowflow.h"
#include "timehistory.h"

#define EPS 1e-3
#define N1 2
#define GROWTH 1.5
#define KMAX 60
#define RATE 3.0
#define SPLIT 0.05
#define FINAL 400
#define FINAL_TOL 0.05

static int failures = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        printf("FAIL: %s\n", what);
        failures++;
    }
}

/* Cycles K over which the slow flow predicts a factor e^2. */
static int horizon(double maxre, double omega)
{
    double T = 2.0 * M_PI / omega, k = 2.0 / (fabs(maxre) * T);
    return k > KMAX ? KMAX : k < 2.0 ? 2 : (int)ceil(k);
}

/* Growth factor and rate measured against the verdict; prints one line. */
static void judge(const char *what, int core, int indep, double maxre,
                  double omega, int K, double d1, double d2)
{
    const double T = 2.0 * M_PI / omega, g = d2 / d1;
    const double rate = log(g) / (K * T);
    char msg[200];
    int grows = g > GROWTH, decays = g < 1.0 / GROWTH;

    printf("%-40s W %.4f: core %s, independent %s (max Re %+.3e); "
           "D(%d) %.2e -> D(%d) %.2e: x%.3g, rate %+.3e (%.2f of "
           "predicted)\n",
           what, omega, core ? "stable" : "unstable",
           indep ? "stable" : "unstable", maxre, N1, d1, N1 + K, d2, g,
           rate, rate / maxre);
    snprintf(msg, sizeof msg, "%s W %.4f: core and independent verdicts "
             "differ", what, omega);
    check(core == indep, msg);
    snprintf(msg, sizeof msg, "%s W %.4f: perturbation %s but verdict %s",
             what, omega, grows ? "grows" : decays ? "decays" : "neither "
             "grows nor decays", indep ? "stable" : "unstable");
    check(indep ? decays : grows, msg);
    snprintf(msg, sizeof msg, "%s W %.4f: measured rate %.3e not within x%g "
             "of the slow flow's %.3e", what, omega, rate, RATE, maxre);
    check(rate / maxre >= 1.0 / RATE && rate / maxre <= RATE, msg);
}

/* ---- buildings, through timehistory.h ---------------------------------- */

/* First harmonics of cycle n from init (exactly n cycles run). */
static int th_cycle(const ssi_model *m, const ssi_real *p, double omega,
                    const ssi_th_init *init, int n, double *qr, double *qi)
{
    ssi_th_opts o;
    ssi_th_result r;

    ssi_th_opts_default(&o);
    o.min_cycles = o.max_cycles = n;
    o.avg_cycles = 1;
    o.ss_tol = 1e-300;   /* never steady early: run all n cycles */
    ssi_th_run(m, p, omega, &o, init, &r);
    /* (Gamma_x, Gamma_theta, delta_1, delta_2); r.qr holds up to
     * SSI_TH_NH_MAX for larger models */
    memcpy(qr, r.qr, 4 * sizeof *qr);
    memcpy(qi, r.qi, 4 * sizeof *qi);
    return r.status == SSI_TH_OK || r.status == SSI_TH_NOSTEADY ? 0 : -1;
}

static double th_dist(const double *ar, const double *ai, const double *br,
                      const double *bi)
{
    double d = 0.0, s = 0.0;
    int k;

    for (k = 0; k < 4; k++) {
        d = fmax(d, hypot(ar[k] - br[k], ai[k] - bi[k]));
        s = fmax(s, hypot(br[k], bi[k]));
    }
    return d / s;
}

static void building(const char *what, const ssi_model *m, ssi_inputs *in,
                     double zeta, double omega)
{
    ssi_real p[SSI_NP], out[6];
    double N[4], z[SSI_NZ_MAX], q0r[4], q0i[4], q1r[4], q1i[4], d1, d2;
    ssi_th_harm h, hp;
    ssi_th_init i0, i1;
    ssi_cont_opts co;
    ssi_cont_point pt;
    ssi_real zl[SSI_NZ_MAX];
    sf_result s;
    int k, K, ok;

    ok = ssi_constants(m, in, p) == SSI_SUCCESS;
    if (ok && zeta < 0.0)   /* negative damping: written past validation */
        p[SSI_P_ZETA_X] = p[SSI_P_ZETA_THETA] = (ssi_real)zeta;
    /* The response is single-valued at these omega: Newton from the
     * linear solution (exact below yield) finds the KB point. */
    ok = ok && ssi_linear_guess(m, p, (ssi_real)omega, zl) == SSI_SUCCESS;
    ssi_cont_opts_default(&co);
    ok = ok && ssi_cont_point_fixed(m, p, &co, omega, zl, 1, &pt) ==
                   SSI_SUCCESS;
    for (k = 0; ok && k < m->nz; k++)
        z[k] = pt.z[k];
    ok = ok && sf_slow_flow(m, p, omega, z, &s) == 0 && s.smooth;
    check(ok, what);
    if (!ok)
        return;
    ssi_response(m, p, pt.z, out);
    ssi_th_describing((double)p[SSI_P_ALPHA], (double)out[4], N);
    ssi_th_describing((double)p[SSI_P_ALPHA], (double)out[5], N + 2);
    ok = ssi_th_harmonic(m, p, omega, N, &h) == SSI_TH_OK;
    hp = h;
    for (k = 0; k < h.ny; k++) {
        hp.xr[k] *= 1.0 + EPS;
        hp.xi[k] *= 1.0 + EPS;
    }
    for (k = 0; k < 4; k++) {
        hp.qr[k] *= 1.0 + EPS;
        hp.qi[k] *= 1.0 + EPS;
    }
    ssi_th_init_harmonic(m, p, &h, &i0);
    ssi_th_init_harmonic(m, p, &hp, &i1);
    K = horizon(s.maxre, omega);
    ok = ok && th_cycle(m, p, omega, &i0, N1, q0r, q0i) == 0 &&
         th_cycle(m, p, omega, &i1, N1, q1r, q1i) == 0;
    d1 = th_dist(q1r, q1i, q0r, q0i);
    ok = ok && th_cycle(m, p, omega, &i0, N1 + K, q0r, q0i) == 0 &&
         th_cycle(m, p, omega, &i1, N1 + K, q1r, q1i) == 0;
    d2 = th_dist(q1r, q1i, q0r, q0i);
    check(ok, what);
    if (ok)
        judge(what, pt.stable == 1, s.maxre < 0.0, s.maxre, omega, K, d1, d2);
    printf("  A3 %.3f, A4 %.3f\n", (double)out[4], (double)out[5]);
}

/* ---- the Duffing oscillator: x'' + 2 zeta x' + x + gamma x^3 = F cos W t,
 * whose first-harmonic balance is ssi_model_duffing ----------------------- */
#define DZ 0.05
#define DG 1.0
#define DF 0.3
#define DSAMP 64

struct duff {
    double omega;
};

static int duff_rhs(double t, const double y[], double f[], void *params)
{
    const struct duff *d = (const struct duff *)params;

    f[0] = y[1];
    f[1] = DF * cos(d->omega * t) - 2.0 * DZ * y[1] - y[0] - DG * y[0] * y[0] * y[0];
    return GSL_SUCCESS;
}

/* Integrate cycles [0, n) from X (x = Re X e^{iWt}); q[c] = the complex
 * first harmonic of x over cycle c, for c < n. */
static int duff_run(double omega, double xr, double xi, int n, double *qr,
                    double *qi)
{
    struct duff d = {omega};
    gsl_odeiv2_system sys = {duff_rhs, NULL, 2, &d};
    gsl_odeiv2_driver *drv = gsl_odeiv2_driver_alloc_y_new(
        &sys, gsl_odeiv2_step_rk8pd, 1e-3, 1e-12, 1e-12);
    const double T = 2.0 * M_PI / omega;
    double y[2] = {xr, -omega * xi}, t = 0.0;
    int c, k, rc = 0;

    for (c = 0; c < n && rc == 0; c++) {
        double sr = 0.0, si = 0.0;
        for (k = 1; k <= DSAMP && rc == 0; k++) {
            const double tk = ((double)c * DSAMP + k) * T / DSAMP;
            rc = gsl_odeiv2_driver_apply(drv, &t, tk, y);
            sr += y[0] * cos(omega * tk);
            si -= y[0] * sin(omega * tk);
        }
        qr[c] = 2.0 * sr / DSAMP;
        qi[c] = 2.0 * si / DSAMP;
    }
    gsl_odeiv2_driver_free(drv);
    return rc == GSL_SUCCESS ? 0 : -1;
}

/* The three KB solutions at omega (closed form): q = A^2 solves
 * q [(1 + 3/4 gamma q - W^2)^2 + (2 zeta W)^2] = F^2, and
 * X = F/(1 - W^2 + 3/4 gamma q + 2 i zeta W).  Ascending in A. */
static int duff_kb(double omega, double z[3][2])
{
    const double k = 0.75 * DG, u = 1.0 - omega * omega, c = 2.0 * DZ * omega;
    double q[3];
    int n, i;

    /* k^2 q^3 + 2 u k q^2 + (u^2 + c^2) q - F^2 = 0 */
    n = gsl_poly_solve_cubic(2.0 * u / k, (u * u + c * c) / (k * k),
                             -DF * DF / (k * k), &q[0], &q[1], &q[2]);
    for (i = 0; i < n; i++) {
        double re = u + k * q[i], den = re * re + c * c;
        z[i][0] = DF * re / den;
        z[i][1] = -DF * c / den;
    }
    return n;
}

static void duffing(double omega)
{
    static const char *name[3] = {"duffing lower branch",
                                  "duffing middle branch",
                                  "duffing upper branch"};
    double p[SSI_DUFFING_NP], z[3][2], q0r[KMAX + FINAL], q0i[KMAX + FINAL];
    double q1r[KMAX + FINAL], q1i[KMAX + FINAL];
    ssi_cont_opts co;
    int b;

    p[SSI_DUFFING_ZETA] = DZ;
    p[SSI_DUFFING_GAMMA] = DG;
    p[SSI_DUFFING_F] = DF;
    check(duff_kb(omega, z) == 3, "duffing: three KB solutions");
    ssi_cont_opts_default(&co);
    for (b = 0; b < 3; b++) {
        ssi_cont_point pt;
        sf_result s;
        int K, ok;
        ok = ssi_cont_point_fixed(&ssi_model_duffing, p, &co, omega, z[b], 1,
                                  &pt) == SSI_SUCCESS &&
             sf_slow_flow(&ssi_model_duffing, p, omega, z[b], &s) == 0;
        check(ok, name[b]);
        if (!ok)
            continue;
        K = horizon(s.maxre, omega);
        ok = duff_run(omega, z[b][0], z[b][1], N1 + K + 1, q0r, q0i) == 0 &&
             duff_run(omega, (1.0 + EPS) * z[b][0], (1.0 + EPS) * z[b][1],
                      N1 + K + 1, q1r, q1i) == 0;
        check(ok, name[b]);
        if (ok) {
            double A = hypot(z[b][0], z[b][1]);
            judge(name[b], pt.stable == 1, s.maxre < 0.0, s.maxre, omega, K,
                  hypot(q1r[N1] - q0r[N1], q1i[N1] - q0i[N1]) / A,
                  hypot(q1r[N1 + K] - q0r[N1 + K],
                        q1i[N1 + K] - q0i[N1 + K]) / A);
        }
        if (b == 1) {
            /* The saddle separates the two stable branches. */
            double Ap, Am, Au = hypot(z[2][0], z[2][1]);
            double Al = hypot(z[0][0], z[0][1]);
            char msg[160];
            ok = duff_run(omega, (1.0 + SPLIT) * z[1][0],
                          (1.0 + SPLIT) * z[1][1], FINAL, q1r, q1i) == 0 &&
                 duff_run(omega, (1.0 - SPLIT) * z[1][0],
                          (1.0 - SPLIT) * z[1][1], FINAL, q0r, q0i) == 0;
            Ap = hypot(q1r[FINAL - 1], q1i[FINAL - 1]);
            Am = hypot(q0r[FINAL - 1], q0i[FINAL - 1]);
            printf("  middle branch A %.4f: 1 + SPLIT ends at A %.4f (upper "
                   "KB %.4f), 1 - SPLIT at A %.4f (lower KB %.4f)\n",
                   hypot(z[1][0], z[1][1]), Ap, Au, Am, Al);
            snprintf(msg, sizeof msg, "duffing: +-SPLIT from the middle branch "
                     "end at A %.4f and %.4f, not on the upper %.4f and lower "
                     "%.4f branches", Ap, Am, Au, Al);
            check(ok && fabs(Ap - Au) <= FINAL_TOL * Au &&
                      fabs(Am - Al) <= FINAL_TOL * Al, msg);
        }
    }
}

int main(void)
{
    ssi_inputs in;

    /* A physical building near and off resonance (stable, docs/folds.md):
     * tall, soft soil, alpha 0.1 (the fold case the issue suggested). */
    ssi_inputs_default(&in);
    in.alpha = 0.1;
    in.chi = 5.0;
    building("paper alpha 0.1 chi 5", &ssi_model_paper, &in, 0.05, 0.5);
    building("paper alpha 0.1 chi 5", &ssi_model_paper, &in, 0.05, 0.8);
    /* Negative viscous damping below yield (G_a = 0.01: A3, A4 < 1): the
     * elastic steady state is unstable, and KB is exact there. */
    ssi_inputs_default(&in);
    in.ga = 0.01;
    building("paper zeta -0.02 elastic", &ssi_model_paper, &in, -0.02, 0.9);
    building("rigid zeta -0.02 elastic", &ssi_model_rigid, &in, -0.02, 1.1);
    /* The fold: between its folds at W = 1.3236 and 1.7742. */
    duffing(1.55);
    printf("verify_stability: %s (%d failed)\n", failures ? "FAIL" : "PASS",
           failures);
    return failures ? 1 : 0;
}
