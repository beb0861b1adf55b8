/*
 * test_any_scale: every point converges at any scale of the forcing
 * (issue 12, "Solves at any scale").  Over G_a = 1e-3 .. 1e6 (one value
 * per decade), alpha in {0, 0.1, 1} and chi in {3, 100} (and 5, the
 * issue's failing `ssi spectrum --grid 0.05:3:300 --ga 1000 --chi 5`), on
 * that 300-point grid, three paths are checked:
 *   - the grid spectrum (continuation + Newton polish, runtime/host);
 *   - a warm-started sweep of ssi_newton_resolve from secant starts, which
 *     is ssi-bench's path and uses the step test (no trailing evaluation),
 *     also on ssi-bench's 10,000-point grid at G_a = 1;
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

/* The bench's path: a reference sweep, then secant starts through it and
 * ssi_newton_resolve at each point, on a grid of ngrid <= NFINE points. */
#define NFINE 10000
static double sweep_check(const ssi_model *m, const ssi_real *p, double ga,
                          double alpha, double chi, int ngrid)
{
    static double ref[NFINE][SSI_NZ_MAX], w[NFINE];
    ssi_real z[SSI_NZ_MAX];
    ssi_newton s;
    double worst = 0.0;
    int i, k, it, rc, n = m->nz;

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
            ref[i][k] = (double)z[k];
    }
    for (k = 0; k < n; k++)
        z[k] = (ssi_real)ref[0][k];
    rc = ssi_newton_init(&s, m, p, (ssi_real)w[0], z);
    if (rc != SSI_SUCCESS) {
        fail("newton init", ga, alpha, chi, w[0], (double)rc);
        return INFINITY;
    }
    for (i = 1; i < ngrid; i++) {
        double zd[SSI_NZ_MAX], r;
        for (k = 0; k < n; k++)
            z[k] = (ssi_real)(i >= 2 ? 2.0 * ref[i - 1][k] - ref[i - 2][k]
                                     : ref[i - 1][k]);
        rc = ssi_newton_resolve(&s, (ssi_real)w[i], z, (ssi_real)1e-10, 50,
                                &it);
        if (rc != SSI_SUCCESS) {
            fail("resolve sweep, status", ga, alpha, chi, w[i], (double)rc);
            continue;
        }
        for (k = 0; k < n; k++)
            zd[k] = (double)z[k];
        r = rel_residual(m, p, ga, w[i], zd);
        worst = fmax(worst, r);
        /* The step test promises max|F| <= max(1e-10, rounding): */
        if (!(r <= fmax(1e-10 / fmax(1.0, ga), TOL_REL)))
            fail("resolve sweep residual/S", ga, alpha, chi, w[i], r);
    }
    return worst;
}

int main(void)
{
    static const double alphas[3] = {0.0, 0.1, 1.0};
    static const double chis[3] = {3.0, 5.0, 100.0};
    const ssi_model *m = &ssi_model_paper;
    double worst_grid = 0.0, worst_sweep = 0.0, worst_solve = 0.0;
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
                double zd[SSI_NZ_MAX], r;
                int rc, it, k;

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
                                               NGRID));
                /* ssi-bench's grid, where most points end on the step
                 * test without a trailing evaluation. */
                if (e == 0)
                    worst_sweep = fmax(worst_sweep,
                                       sweep_check(m, p, ga, in.alpha, in.chi,
                                                   NFINE));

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
    if (cases != 90)
        failures++;
    printf("%s (%d failures)\n", failures ? "FAIL" : "PASS", failures);
    return failures ? 1 : 0;
}
