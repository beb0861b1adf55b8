/*
 * test_any_scale: every point converges at any scale of the forcing
 * (issue 12, "Solves at any scale").  Over G_a = 1e-3 .. 1e6 (one value
 * per decade), alpha in {0, 0.1, 1} and chi in {3, 100} (and 5, the
 * issue's failing `ssi spectrum --grid 0.05:3:300 --ga 1000 --chi 5`), on
 * that 300-point grid, three paths are checked:
 *   - the grid spectrum (continuation + Newton polish, runtime/host);
 *   - a warm-started sweep of ssi_newton_resolve from predicted starts,
 *     which is ssi-bench's path, also on ssi-bench's 10,000-point grid at
 *     G_a = 1, where it must return on its first evaluation at nearly
 *     every point (evaluations counted, F alone included);
 *   - ssi_newton_solve from the linear guess at Omega = 1 (`ssi solve`).
 * Each accepted point is re-evaluated here with the model's full residual
 * and must satisfy max|F| <= TOL_REL * S, with S an independent scale of
 * the equations' terms: max(1, G_a, (1 + Omega^2) max|z|).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "spectrum.h"
#include "ssi_core.h"
#include "sweep_predict.h"

#define NGRID 300
/* Polish and continuation stop at 1e-12 / 1e-11 absolute or at the
 * rounding level of the terms (64 eps ~ 1.4e-14 of S, times a row sum of
 * up to ~10 terms); 1e-11 relative leaves a margin and still fails a
 * solve that stops early (the failing case of the issue stopped at ~1e-7
 * relative). */
#define TOL_REL 1e-11

static int failures;

static void fail(const char *fmt, double ga, double alpha, double chi,
                 double omega, double x)
{
    if (failures < 20)
        printf("FAIL: G_a=%g alpha=%g chi=%g Omega=%.6g: %s %.3g\n", ga, alpha,
               chi, omega, fmt, x);
    failures++;
}

/* max|F| over S at (omega, z), from the full residual (sigma included). */
static double rel_residual(const ssi_model *m, const ssi_real *p, double ga,
                           double omega, const double *z)
{
    ssi_real zz[SSI_NZ_MAX], F[SSI_NZ_MAX];
    double fm = 0.0, zm = 0.0, s;
    int i;

    for (i = 0; i < m->nz; i++) {
        zz[i] = (ssi_real)z[i];
        zm = fmax(zm, fabs(z[i]));
    }
    m->residual((ssi_real)omega, zz, p, F, NULL, NULL);
    for (i = 0; i < m->nz; i++)
        fm = isnan(F[i]) ? INFINITY : fmax(fm, fabs((double)F[i]));
    s = fmax(1.0, fmax(ga, (1.0 + omega * omega) * zm));
    return fm / s;
}

struct grid_check {
    const ssi_model *m;
    const ssi_real *p;
    double ga, alpha, chi, worst;
    int rows, bad;
};

static int grid_cb(const ssi_spec_row *row, void *user)
{
    struct grid_check *g = (struct grid_check *)user;
    double r;

    g->rows++;
    if (row->status != SSI_SUCCESS) {
        g->bad++;
        fail("grid point failed, status", g->ga, g->alpha, g->chi, row->omega,
             (double)row->status);
        return 0;
    }
    r = rel_residual(g->m, g->p, g->ga, row->omega, row->z);
    g->worst = fmax(g->worst, r);
    if (!(r <= TOL_REL))
        fail("grid point residual/S", g->ga, g->alpha, g->chi, row->omega, r);
    return 0;
}

/* Evaluations of the model inside ssi_newton: F with J, and F alone. */
static const ssi_model *count_inner;
static long count_fj, count_f;

static void counting_residual(ssi_real omega, const ssi_real *z,
                              const ssi_real *p, ssi_real *F, ssi_real *J,
                              ssi_real *dFdomega)
{
    ++*(J != NULL ? &count_fj : &count_f);
    count_inner->residual(omega, z, p, F, J, dFdomega);
}

static void counting_residual_sg(ssi_real omega, const ssi_real *sg,
                                 const ssi_real *dsg, const ssi_real *z,
                                 const ssi_real *p, ssi_real *F, ssi_real *J,
                                 ssi_real *dFdomega)
{
    ++*(J != NULL ? &count_fj : &count_f);
    count_inner->residual_sg(omega, sg, dsg, z, p, F, J, dFdomega);
}

/* On ssi-bench's grid at G_a = 1 the predicted start meets ftol at 92-99 %
 * of the points (1.00 F+J and 0.01-0.08 F alone per point over alpha x
 * chi; docs/performance.md): a solve that spends a step or a verification
 * on a converged start (2.0), or a predictor of lower order (quadratic:
 * 1.6-1.8), exceeds this bound. */
#define FINE_EVALS_MAX 1.2

/* The bench's path: a reference sweep, then starts predicted through it
 * (sweep_predict.h, the bench's default order) and ssi_newton_resolve at
 * each point, on a grid of ngrid <= NFINE points.  With own != 0 the
 * starts come instead from the sweep's own Newton-corrected history
 * (ssi_predict_history), as a sweep without a reference runs.  *evals:
 * evaluations (F with J, plus F alone) per point of the resolve sweep. */
#define NFINE 10000
static double sweep_check(const ssi_model *m, const ssi_real *p, double ga,
                          double alpha, double chi, int ngrid, int own,
                          double *evals)
{
    static double ref[NFINE][SSI_NZ_MAX], hist[NFINE][SSI_NZ_MAX], w[NFINE];
    ssi_real z[SSI_NZ_MAX];
    ssi_model counted = *m;
    ssi_newton s;
    double worst = 0.0;
    int i, k, it, rc, n = m->nz;

    *evals = INFINITY;
    for (i = 0; i < ngrid; i++)
        w[i] = 0.05 + (3.0 - 0.05) * (double)i / (ngrid - 1);
    rc = ssi_linear_guess(m, p, (ssi_real)w[0], z);
    if (rc != SSI_SUCCESS) {
        fail("linear guess", ga, alpha, chi, w[0], (double)rc);
        return INFINITY;
    }
    for (i = 0; i < ngrid; i++) {
        rc = ssi_newton_solve(m, p, (ssi_real)w[i], z, (ssi_real)1e-10, 50,
                              &it);
        if (rc != SSI_SUCCESS) {
            fail("reference sweep, status", ga, alpha, chi, w[i], (double)rc);
            return INFINITY;
        }
        for (k = 0; k < n; k++)
            ref[i][k] = hist[i][k] = (double)z[k];
    }
    for (k = 0; k < n; k++)
        z[k] = (ssi_real)ref[0][k];
    counted.residual = counting_residual;
    if (counted.residual_sg != NULL)
        counted.residual_sg = counting_residual_sg;
    count_inner = m;
    count_fj = count_f = 0;
    rc = ssi_newton_init(&s, &counted, p, (ssi_real)w[0], z);
    if (rc != SSI_SUCCESS) {
        fail("newton init", ga, alpha, chi, w[0], (double)rc);
        return INFINITY;
    }
    count_fj = count_f = 0;
    for (i = 1; i < ngrid; i++) {
        double zd[SSI_NZ_MAX], r;
        int q = i - 1 < SSI_PREDICT_ORDER ? i - 1 : SSI_PREDICT_ORDER;

        ssi_predict(q, &w[i - 1 - q], own ? hist[i - 1 - q] : ref[i - 1 - q],
                    SSI_NZ_MAX, n, w[i], zd);
        for (k = 0; k < n; k++)
            z[k] = (ssi_real)zd[k];
        rc = ssi_newton_resolve(&s, (ssi_real)w[i], z, (ssi_real)1e-10, 50,
                                &it);
        if (rc != SSI_SUCCESS) {
            fail("resolve sweep, status", ga, alpha, chi, w[i], (double)rc);
            continue;
        }
        for (k = 0; k < n; k++)
            zd[k] = (double)z[k];
        if (own)
            ssi_predict_history(&s, z, hist[i]);
        r = rel_residual(m, p, ga, w[i], zd);
        worst = fmax(worst, r);
        /* Success means max|F| <= max(1e-10, rounding) evaluated at z: */
        if (!(r <= fmax(1e-10 / fmax(1.0, ga), TOL_REL)))
            fail("resolve sweep residual/S", ga, alpha, chi, w[i], r);
    }
    *evals = (double)(count_fj + count_f) / (double)(ngrid - 1);
    return worst;
}

int main(void)
{
    static const double alphas[3] = {0.0, 0.1, 1.0};
    static const double chis[3] = {3.0, 5.0, 100.0};
    const ssi_model *m = &ssi_model_paper;
    double worst_grid = 0.0, worst_sweep = 0.0, worst_solve = 0.0;
    double worst_evals = 0.0;
    int e, a, c, cases = 0;

    for (e = -3; e <= 6; e++)
        for (a = 0; a < 3; a++)
            for (c = 0; c < 3; c++) {
                double ga = pow(10.0, (double)e);
                ssi_inputs in;
                ssi_real p[SSI_NP], z[SSI_NZ_MAX];
                ssi_spec_opts o;
                ssi_spec_summary sum;
                ssi_grid g = {0.05, 3.0, NGRID};
                struct grid_check gc;
                double zd[SSI_NZ_MAX], r, ev;
                int rc, it, k, own;

                ssi_inputs_default(&in);
                in.ga = ga;
                in.alpha = alphas[a];
                in.chi = chis[c];
                if (ssi_constants(m, &in, p) != SSI_SUCCESS) {
                    fail("constants", ga, in.alpha, in.chi, 0.0, 0.0);
                    continue;
                }
                cases++;
                ssi_spec_opts_default(&o);
                gc.m = m;
                gc.p = p;
                gc.ga = ga;
                gc.alpha = in.alpha;
                gc.chi = in.chi;
                gc.worst = 0.0;
                gc.rows = gc.bad = 0;
                rc = ssi_spectrum_grid(m, p, &o, NULL, &g, grid_cb, &gc, &sum);
                if (rc != SSI_SUCCESS || sum.failures != 0 || gc.rows < NGRID)
                    fail("grid spectrum: failed rows", ga, in.alpha, in.chi,
                         sum.omega_reached, (double)sum.failures);
                worst_grid = fmax(worst_grid, gc.worst);
                worst_sweep = fmax(worst_sweep,
                                   sweep_check(m, p, ga, in.alpha, in.chi,
                                               NGRID, 0, &ev));
                /* ssi-bench's grid, where the solve returns on its first
                 * evaluation at most points, from the bench's starts and
                 * from a sweep's own corrected history alike. */
                for (own = 0; e == 0 && own < 2; own++) {
                    worst_sweep = fmax(worst_sweep,
                                       sweep_check(m, p, ga, in.alpha, in.chi,
                                                   NFINE, own, &ev));
                    worst_evals = fmax(worst_evals, ev);
                    if (!(ev <= FINE_EVALS_MAX))
                        fail(own ? "own-history sweep: evaluations/point"
                                 : "resolve sweep: evaluations/point",
                             ga, in.alpha, in.chi, 0.0, ev);
                }

                /* `ssi solve --omega 1`: Newton from the linear guess. */
                rc = ssi_linear_guess(m, p, (ssi_real)1.0, z);
                if (rc == SSI_SUCCESS)
                    rc = ssi_newton_solve(m, p, (ssi_real)1.0, z,
                                          (ssi_real)1e-10, 50, &it);
                if (rc != SSI_SUCCESS) {
                    fail("solve at Omega = 1, status", ga, in.alpha, in.chi,
                         1.0, (double)rc);
                    continue;
                }
                for (k = 0; k < m->nz; k++)
                    zd[k] = (double)z[k];
                r = rel_residual(m, p, ga, 1.0, zd);
                worst_solve = fmax(worst_solve, r);
                if (!(r <= TOL_REL))
                    fail("solve at Omega = 1: residual/S", ga, in.alpha,
                         in.chi, 1.0, r);
            }
    printf("any scale: %d cases (G_a 1e-3..1e6, alpha 0/0.1/1, chi 3/5/100), "
           "%d-point grid\n", cases, NGRID);
    printf("worst max|F|/S: grid %.3g, resolve sweep %.3g, solve %.3g "
           "(tol %.0e)\n", worst_grid, worst_sweep, worst_solve, TOL_REL);
    printf("evaluations per point on the %d-point grid: at most %.3f "
           "(bound %.1f)\n", NFINE, worst_evals, FINE_EVALS_MAX);
    if (cases != 90)
        failures++;
    printf("%s (%d failures)\n", failures ? "FAIL" : "PASS", failures);
    return failures ? 1 : 0;
}
