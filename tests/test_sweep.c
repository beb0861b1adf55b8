/*
 * test_sweep: warm-started Newton must converge at all 2000 evenly spaced
 * Omega in [0.05, 3] for every combination of alpha, chi, h_ratio and ebar
 * (paper model; rotary and rigid at the defaults, rotary also at alpha = 0,
 * chi = 3, h_ratio = 4).  Prints iteration counts per combination.
 */
#include "testutil.h"

/*
 * Convergence criterion max|F| <= 1e-10, re-checked here by evaluating the
 * model's residual at the returned z (so a solver that reports success
 * without meeting it fails).  1e-10 is ~1e4 above the round-off floor of F
 * (terms of size <= ~1e2 at resonance times eps), so a healthy Newton meets
 * it; the limit of 100 iterations is far above the few that quadratic
 * convergence from a warm start needs, so hitting it is a real failure.
 */
#define FTOL 1e-10
#define MAX_ITER 100
#define NPTS 2000
#define MAX_REPORT 10 /* failures listed per combination */

struct combo {
    const ssi_model *m;
    double alpha, chi, h_ratio, ebar;
};

static int run(const struct combo *c, int *total_fail)
{
    ssi_inputs in;
    ssi_real p[SSI_NP];
    double z[4], zgood[4];
    long sum_it = 0;
    int max_it = 0, max_it_k = 0, nfail = 0, k, rc, have;
    double worst_f = 0.0, amax = 0.0;

    ssi_inputs_default(&in);
    in.alpha = c->alpha;
    in.chi = c->chi;
    in.h_ratio = c->h_ratio;
    in.ebar = c->ebar;
    rc = ssi_constants(c->m, &in, p);
    if (rc != SSI_SUCCESS) {
        printf("FAIL %s: ssi_constants: %s\n", c->m->name, ssi_strerror(rc));
        ++*total_fail;
        return 1;
    }
    rc = ssi_linear_guess(c->m, p, 0.05, z);
    if (rc != SSI_SUCCESS) {
        printf("FAIL %s: ssi_linear_guess: %s\n", c->m->name, ssi_strerror(rc));
        ++*total_fail;
        return 1;
    }
    have = 1;
    memcpy(zgood, z, sizeof z);
    for (k = 0; k < NPTS; ++k) {
        double w = 0.05 + (3.0 - 0.05) * k / (NPTS - 1), f[4], fn;
        int iters = 0;
        if (!have) /* after a failure continue from the last good point */
            memcpy(z, zgood, sizeof z);
        rc = ssi_newton_solve(c->m, p, w, z, FTOL, MAX_ITER, &iters);
        c->m->residual(w, z, p, f, NULL, NULL);
        fn = tu_maxabs(4, f);
        sum_it += iters;
        if (iters > max_it) {
            max_it = iters;
            max_it_k = k;
        }
        if (rc != SSI_SUCCESS || !(fn <= FTOL)) {
            if (nfail < MAX_REPORT)
                printf("  FAIL %s alpha=%g chi=%g h_ratio=%g ebar=%g: point %d "
                       "W=%.10g status=%s iters=%d max|F|=%.3g\n", c->m->name,
                       c->alpha, c->chi, c->h_ratio, c->ebar, k, w,
                       ssi_strerror(rc), iters, fn);
            ++nfail;
            have = 0;
            continue;
        }
        have = 1;
        memcpy(zgood, z, sizeof z);
        if (fn > worst_f)
            worst_f = fn;
        amax = fmax(amax, fmax(hypot(z[0], z[1]), hypot(z[2], z[3])));
    }
    printf("%-6s alpha=%-4g chi=%-4g h_ratio=%g ebar=%-4g: mean %.2f max %2d "
           "(at W=%.4f) iterations/point, max|F| %.2g, max A %.3g, failed %d/%d\n",
           c->m->name, c->alpha, c->chi, c->h_ratio, c->ebar,
           (double)sum_it / NPTS, max_it,
           0.05 + (3.0 - 0.05) * max_it_k / (NPTS - 1), worst_f, amax, nfail, NPTS);
    if (nfail > MAX_REPORT)
        printf("  ... %d more failed points not listed\n", nfail - MAX_REPORT);
    *total_fail += nfail;
    return nfail != 0;
}

int main(void)
{
    static const double alphas[3] = {1.0, 0.1, 0.0};
    static const double chis[3] = {100.0, 5.0, 3.0};
    static const double hrs[2] = {1.0, 4.0};
    static const double ebars[2] = {0.0, 0.2};
    ssi_inputs def;
    struct combo c;
    int total_fail = 0, bad_combos = 0, ncombo = 0, ia, ic, ih, ie;

    gsl_set_error_handler_off();
    for (ia = 0; ia < 3; ++ia)
        for (ic = 0; ic < 3; ++ic)
            for (ih = 0; ih < 2; ++ih)
                for (ie = 0; ie < 2; ++ie) {
                    c.m = &ssi_model_paper;
                    c.alpha = alphas[ia];
                    c.chi = chis[ic];
                    c.h_ratio = hrs[ih];
                    c.ebar = ebars[ie];
                    bad_combos += run(&c, &total_fail);
                    ++ncombo;
                }
    ssi_inputs_default(&def);
    c.alpha = def.alpha;
    c.chi = def.chi;
    c.h_ratio = def.h_ratio;
    c.ebar = def.ebar;
    c.m = &ssi_model_rotary;
    bad_combos += run(&c, &total_fail);
    c.m = &ssi_model_rigid;
    bad_combos += run(&c, &total_fail);
    /* and the rotary variant on the softest, most plastic combination */
    c.m = &ssi_model_rotary;
    c.alpha = 0.0;
    c.chi = 3.0;
    c.h_ratio = 4.0;
    c.ebar = 0.2;
    bad_combos += run(&c, &total_fail);
    ncombo += 3;
    printf("%d combinations x %d points: %d failed points in %d combinations\n",
           ncombo, NPTS, total_fail, bad_combos);
    return tu_finish("test_sweep", total_fail);
}
