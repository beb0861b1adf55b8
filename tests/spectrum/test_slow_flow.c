/*
 * test_slow_flow: the core's stability verdict (Routh-Hurwitz on the slow
 * flow, continuation.c) against an independent path (slowflow.h: the slow
 * flow linearised by finite differences of the residual alone, its inertia
 * measured, eigenvalues by GSL), and the eigenvalues of the core's slow-flow
 * matrix against the independent ones, at every continuation point of
 * branches that fold or change stability, and of physical building cases.
 */
#include <stdio.h>

#include "spectest.h"
#include "slowflow.h"

#define CAP 20000

struct scase {
    const char *what;
    const ssi_model *m;
    /* Duffing: zeta, gamma, F.  Buildings: alpha, chi, h_ratio, ebar, ga,
     * and zeta (< 0: negative viscous damping written into p past
     * ssi_inputs_validate, a test device that makes the building fold and
     * change stability; 0.05 is the default). */
    double a[6];
    int folds;       /* folds the continuation must find                  */
    int changes;     /* independent verdict changes at least this often   */
};

static int setup(const struct scase *c, double *p, double *z0, double *wmin,
                 double *wmax)
{
    int i;

    for (i = 0; i < SSI_NZ_MAX; i++)
        z0[i] = 0.0;
    if (c->m == &ssi_model_duffing) {
        p[SSI_DUFFING_ZETA] = c->a[0];
        p[SSI_DUFFING_GAMMA] = c->a[1];
        p[SSI_DUFFING_F] = c->a[2];
        *wmin = 0.2;
        *wmax = 3.0;
        return SSI_SUCCESS;
    } else {
        ssi_inputs in;
        int rc;
        ssi_inputs_default(&in);
        in.alpha = c->a[0];
        in.chi = c->a[1];
        in.h_ratio = c->a[2];
        in.ebar = c->a[3];
        in.ga = c->a[4];
        if (c->a[5] >= 0.0)
            in.zeta_x = in.zeta_theta = c->a[5];
        rc = ssi_constants(c->m, &in, p);
        if (rc != SSI_SUCCESS)
            return rc;
        if (c->a[5] < 0.0)
            p[SSI_P_ZETA_X] = p[SSI_P_ZETA_THETA] = c->a[5];
        *wmin = 0.05;
        *wmax = 3.0;
        return ssi_linear_guess(c->m, p, 0.05, z0);
    }
}

static void run(const struct scase *c, st_tally *t)
{
    static ssi_cont_point pts[CAP];
    static int verdict[CAP];
    double p[SSI_NP + (int)SSI_DUFFING_NP]; /* room for either model */
    double z0[SSI_NZ_MAX], wmin, wmax;
    ssi_cont_opts o;
    ssi_cont cont;
    sf_stats s;
    int n = 0, i, rc, changes = 0, last = -1, fold_ok = 0, folds = 0;

    rc = setup(c, p, z0, &wmin, &wmax);
    st_check(t, rc == SSI_SUCCESS, "%s: setup %s", c->what, ssi_strerror(rc));
    if (rc != SSI_SUCCESS)
        return;
    ssi_cont_opts_default(&o);
    o.omega_min = wmin;
    o.omega_max = wmax;
    rc = ssi_cont_init(&cont, c->m, p, &o, wmin, z0, +1, NULL);
    if (rc == SSI_SUCCESS)
        rc = ssi_cont_run(&cont, pts, CAP, &n, NULL, NULL);
    st_check(t, rc == SSI_SUCCESS && n <= CAP, "%s: continuation %s",
             c->what, ssi_strerror(rc));
    if (n > CAP)
        n = CAP;
    sf_stats_init(&s);
    for (i = 0; i < n; i++) {
        verdict[i] = sf_check_point(c->m, p, pts[i].omega, pts[i].z,
                                    pts[i].stable, &s);
        if (verdict[i] >= 0) {
            changes += last >= 0 && verdict[i] != last;
            last = verdict[i];
        }
    }
    /* Across each fold the verdict must flip: the nearest compared points
     * before and after it disagree. */
    for (i = 0; i < n; i++) {
        int b = i - 1, a = i + 1;
        if (pts[i].kind != SSI_CONT_FOLD)
            continue;
        folds++;
        while (b >= 0 && verdict[b] < 0)
            b--;
        while (a < n && verdict[a] < 0)
            a++;
        if (b >= 0 && a < n && verdict[a] != verdict[b]) {
            fold_ok++;
            printf("  fold at W = %.6f: %s at W - %.1e, %s at W + %.1e "
                   "along the branch\n", pts[i].omega,
                   verdict[b] ? "stable" : "unstable",
                   fabs(pts[i].omega - pts[b].omega),
                   verdict[a] ? "stable" : "unstable",
                   fabs(pts[a].omega - pts[i].omega));
        }
    }
    printf("%-44s %4d points, %d folds: %d compared (%d stable, %d "
           "unstable), %d marginal, %d at the kink; %d mismatches; "
           "verdict changes %d; eigenvalues within %.1e kappa|A|; "
           "closest compared |max Re| %.1e kappa|A|\n",
           c->what, n, folds, s.compared, s.stable, s.unstable, s.marginal,
           s.kink, s.mismatches, changes, s.worst_eig, s.closest);
    st_check(t, s.failed == 0, "%s: the independent path failed at %d points",
             c->what, s.failed);
    st_check(t, s.mismatches == 0, "%s: %d verdicts differ from the core's",
             c->what, s.mismatches);
    st_check(t, s.worst_eig <= SF_TOL,
             "%s: eigenvalues differ by %.2e kappa|A| > %.0e", c->what,
             s.worst_eig, SF_TOL);
    /* Most points are compared: the kink and the marginal band are a few
     * points of a branch, not most of it. */
    st_check(t, s.compared >= n * 4 / 5, "%s: only %d of %d points compared",
             c->what, s.compared, n);
    st_check(t, folds == c->folds, "%s: %d folds, expected %d", c->what,
             folds, c->folds);
    st_check(t, fold_ok == folds, "%s: the verdict flips at %d of %d folds",
             c->what, fold_ok, folds);
    st_check(t, changes >= c->changes, "%s: %d verdict changes, expected >= %d",
             c->what, changes, c->changes);
}

int main(void)
{
    const struct scase cases[] = {
        /* The fold test model of test_cont_fold: stable, unstable middle
         * branch, stable; and a second, weaker-damped parameter set. */
        {"duffing zeta 0.05 gamma 1 F 0.3", &ssi_model_duffing,
         {0.05, 1.0, 0.3, 0, 0, 0}, 2, 2},
        {"duffing zeta 0.02 gamma 0.5 F 0.15", &ssi_model_duffing,
         {0.02, 0.5, 0.15, 0, 0, 0}, 2, 2},
        /* Physical buildings (never fold, docs/folds.md): stable. */
        {"paper alpha 0.1 chi 5", &ssi_model_paper,
         {0.1, 5.0, 4.0, 0.2, 1.0, 0.05}, 0, 0},
        {"paper alpha 0.02 chi 3 h 1 ga 4", &ssi_model_paper,
         {0.02, 3.0, 1.0, 0.3, 4.0, 0.03}, 0, 0},
        {"rotary alpha 0.1 chi 10 h 3", &ssi_model_rotary,
         {0.1, 10.0, 3.0, 0.1, 1.0, 0.05}, 0, 0},
        /* Negative viscous damping: unstable below yield, stabilised by
         * the hysteretic damping, and a fold pair near resonance. */
        {"rigid alpha 0.1 zeta -0.01", &ssi_model_rigid,
         {0.1, 100.0, 4.0, 0.2, 1.0, -0.01}, 2, 4},
        {"paper alpha 0.1 chi 100 zeta -0.01", &ssi_model_paper,
         {0.1, 100.0, 4.0, 0.2, 1.0, -0.01}, 2, 4},
        {"paper alpha 0.5 chi 20 ebar 0 ga 2 zeta -0.01", &ssi_model_paper,
         {0.5, 20.0, 4.0, 0.0, 2.0, -0.01}, 0, 2},
    };
    st_tally t = {0, 0};
    size_t k;

    for (k = 0; k < sizeof cases / sizeof cases[0]; k++)
        run(&cases[k], &t);
    printf("test_slow_flow: %s (%d checks, %d failed)\n",
           t.failures ? "FAIL" : "PASS", t.checks, t.failures);
    return t.failures ? 1 : 0;
}
