/*
 * test_cont_building: continuation of the building models over Omega in
 * [0.05, 3] against a warm-started grid Newton sweep (where single-valued),
 * HYBRD at every point, the residual, GSL eigenvalues for stability, and
 * passage through the yield kink (|delta| crossing 1).
 */
#include <stdlib.h>

#include "slowflow.h"
#include "spectest.h"
#include "spectrum.h"

/*
 * Tolerances.  Continuation points satisfy max|F| <= 1e-11; grid points
 * are polished to 1e-12.  With the smallest singular value of J >= ~1e-2
 * (damping 0.05 at resonance, no folds), the solution error is <= ~1e-9:
 * TOL_Z = 1e-9 is the brief's HYBRD agreement and also bounds grid vs
 * sweep.  TOL_F re-checks the accepted residual with margin for the
 * residual being re-evaluated in a different order of operations.
 */
#define TOL_Z 1e-9
#define TOL_F 2e-11
#define NGRID 300

struct combo {
    const ssi_model *m;
    double alpha, chi, h_ratio, ebar, ga;
};

struct collect {
    ssi_spec_row *r;
    int n, cap;
};

static int collect_cb(const ssi_spec_row *row, void *user)
{
    struct collect *c = (struct collect *)user;
    if (c->n < c->cap)
        c->r[c->n] = *row;
    c->n++;
    return 0;
}

static int run(const struct combo *cb, st_tally *t)
{
    static ssi_spec_row rows[20000], grows[4 * NGRID];
    ssi_inputs in;
    double p[SSI_NP];
    ssi_spec_opts o;
    ssi_spec_summary sum, gsum;
    struct collect col = {rows, 0, 20000}, gcol = {grows, 0, 4 * NGRID};
    ssi_grid g = {0.05, 3.0, NGRID};
    double worst_h = 0.0, worst_f = 0.0, worst_sweep = 0.0, zs[4];
    int i, rc, below = 0, above = 0, hybrd_fail = 0;
    sf_stats sfs;
    int f0 = t->failures;

    sf_stats_init(&sfs);
    ssi_inputs_default(&in);
    in.alpha = cb->alpha;
    in.chi = cb->chi;
    in.h_ratio = cb->h_ratio;
    in.ebar = cb->ebar;
    in.ga = cb->ga;
    rc = ssi_constants(cb->m, &in, p);
    st_check(t, rc == SSI_SUCCESS, "constants: %s", ssi_strerror(rc));
    ssi_spec_opts_default(&o);
    rc = ssi_spectrum_cont(cb->m, p, &o, NULL, collect_cb, &col, &sum);
    st_check(t, rc == SSI_SUCCESS && sum.failures == 0,
             "%s alpha=%g chi=%g h=%g ebar=%g: continuation %s (%d failures)",
             cb->m->name, cb->alpha, cb->chi, cb->h_ratio, cb->ebar,
             ssi_strerror(rc), sum.failures);
    st_check(t, col.n <= col.cap, "too many points %d", col.n);
    if (col.n > col.cap)
        col.n = col.cap;
    st_check(t, col.n > 0 && rows[col.n - 1].kind == SSI_CONT_END &&
                    fabs(rows[col.n - 1].omega - 3.0) < 1e-14,
             "did not end at omega = 3");

    for (i = 0; i < col.n; i++) {
        const ssi_spec_row *r = &rows[i];
        double z[4], F[4], zh[4], fn, d;
        int j;
        if (r->status != SSI_SUCCESS)
            continue; /* counted by the continuation check above */
        for (j = 0; j < 4; j++)
            z[j] = r->z[j];
        cb->m->residual(r->omega, z, p, F, NULL, NULL);
        for (j = 0; j < 4; j++)
            if (!(fabs(F[j]) <= worst_f))
                worst_f = fabs(F[j]);
        below += r->resp[4] < 1.0 || r->resp[5] < 1.0;
        above += r->resp[4] > 1.0 || r->resp[5] > 1.0;
        sf_check_point(cb->m, p, r->omega, z, r->stable, &sfs);
        /* HYBRD from the previous point (the start this step used). */
        if (i > 0)
            for (j = 0; j < 4; j++)
                zs[j] = rows[i - 1].z[j];
        else
            ssi_linear_guess(cb->m, p, r->omega, zs);
        if (st_hybrd(cb->m, p, r->omega, zs, zh, 1e-12, &fn) != 0) {
            if (hybrd_fail++ == 0)
                printf("  HYBRD stopped at max|F| = %.2e at omega = %.6f "
                       "(A3 = %.3g, A4 = %.3g)\n", fn, r->omega, r->resp[4],
                       r->resp[5]);
            continue;
        }
        d = st_maxdiff(4, zh, z);
        if (d > worst_h)
            worst_h = d;
    }

    /* Grid spectrum vs warm-started Newton sweep at the same omegas, where
     * the curve is single-valued (no folds). */
    rc = ssi_spectrum_grid(cb->m, p, &o, NULL, &g, collect_cb, &gcol, &gsum);
    st_check(t, rc == SSI_SUCCESS && gsum.failures == 0, "grid: %s",
             ssi_strerror(rc));
    if (sum.folds == 0) {
        double z[4];
        st_check(t, gcol.n == NGRID, "grid rows %d != %d without folds",
                 gcol.n, NGRID);
        ssi_linear_guess(cb->m, p, 0.05, z);
        for (i = 0; i < gcol.n && i < NGRID; i++) {
            double w = ssi_grid_value(&g, i), d = 0.0;
            int j;
            rc = ssi_newton_solve(cb->m, p, w, z, 1e-12, 100, NULL);
            st_check(t, rc == SSI_SUCCESS, "sweep Newton at %g: %s", w,
                     ssi_strerror(rc));
            for (j = 0; j < 4; j++)
                if (fabs(z[j] - grows[i].z[j]) > d)
                    d = fabs(z[j] - grows[i].z[j]);
            if (!(d <= worst_sweep))
                worst_sweep = d;
            st_check(t, grows[i].omega == w, "grid omega %.17g != %.17g",
                     grows[i].omega, w);
        }
    }
    printf("%-6s alpha=%-4g chi=%-5g h=%-3g ebar=%-4g ga=%-3g: %4d points, "
           "%d folds, %d retries; max|F| %.1e, HYBRD %.1e (%d failed), "
           "sweep %.1e, kink %s, eig mismatches %d\n",
           cb->m->name, cb->alpha, cb->chi, cb->h_ratio, cb->ebar, cb->ga,
           col.n, sum.folds, sum.retries, worst_f, worst_h, hybrd_fail,
           sum.folds == 0 ? worst_sweep : NAN,
           below && above ? "crossed" : "not crossed", sfs.mismatches);
    st_check(t, worst_f <= TOL_F, "residual %.2e > %.0e", worst_f, TOL_F);
    st_check(t, worst_h <= TOL_Z, "HYBRD difference %.2e > %.0e", worst_h,
             TOL_Z);
    st_check(t, hybrd_fail == 0, "HYBRD failed at %d points", hybrd_fail);
    st_check(t, worst_sweep <= TOL_Z, "sweep difference %.2e > %.0e",
             worst_sweep, TOL_Z);
    st_check(t, cb->alpha == 1.0 || (below && above),
             "nonlinear case did not cross the yield kink |delta| = 1");
    st_check(t, sfs.mismatches == 0 && sfs.failed == 0,
             "%d stability verdicts differ from the independent slow flow "
             "(%d failed)", sfs.mismatches, sfs.failed);
    st_check(t, sfs.compared >= col.n * 4 / 5, "slow flow: %d of %d compared",
             sfs.compared, col.n);
    st_check(t, sfs.worst_eig <= SF_TOL,
             "slow-flow eigenvalues differ by %.2e kappa|A|", sfs.worst_eig);
    return t->failures == f0;
}

int main(void)
{
    const struct combo cases[] = {
        {&ssi_model_paper, 0.1, 100, 4, 0.2, 1},    /* defaults */
        {&ssi_model_paper, 0.1, 3, 4, 0.2, 1},      /* very soft soil */
        {&ssi_model_paper, 0.02, 10, 1, 0.1, 1},   /* nearly perfectly plastic */
        {&ssi_model_paper, 0.5, 20, 2, 0.3, 4},
        {&ssi_model_paper, 1.0, 100, 4, 0.2, 1},    /* linear */
        {&ssi_model_rotary, 0.1, 10, 3, 0.1, 1},
        {&ssi_model_rigid, 0.1, 100, 4, 0.2, 1},
    };
    st_tally t = {0, 0};
    size_t k;
    int kink_cases = 0;

    for (k = 0; k < sizeof cases / sizeof cases[0]; k++)
        kink_cases += run(&cases[k], &t);
    (void)kink_cases;
    printf("test_cont_building: %s (%d checks, %d failed)\n",
           t.failures ? "FAIL" : "PASS", t.checks, t.failures);
    return t.failures ? 1 : 0;
}
