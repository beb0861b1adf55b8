/*
 * test_linear: for alpha = 1 (linear elements) the production Newton solution,
 * from ssi_linear_guess and from perturbed guesses, must equal the direct
 * solution of the full 5x5 complex system (1)-(5) (rigid: (4)-(5)) by GSL LU.
 */
#include "testutil.h"

/*
 * Tolerance 1e-10 relative (max-norm of z over max-norm of the reference).
 * The reference is a backward-stable complex LU of a system whose condition
 * number is at most ~1e2 here (1/(2 zeta) at resonance), so it is good to
 * ~1e-14.  Newton stops at max|F| <= FTOL = 1e-12; with |dz| <= |J^-1| |F|
 * and |z| ~ |J^-1| Ga this is ~1e-12 relative.  1e-10 keeps 1e2 of margin
 * and would catch any wrong coefficient (including the ground-motion
 * forcing, which scales z as a whole).
 */
#define TOL_Z 1e-10
#define FTOL 1e-12
#define MAX_ITER 50
/* alpha = 1 makes F affine in z: one full Newton step solves it; allow one
 * more for round-off and one for the final test. */
#define MAX_LINEAR_ITERS 3
#define NSCAN 600

static double zerr(const double *z, const double *zref)
{
    double d[4];
    int i;
    for (i = 0; i < 4; ++i)
        d[i] = z[i] - zref[i];
    return tu_maxabs(4, d) / tu_maxabs(4, zref);
}

int main(void)
{
    const ssi_model *models[3];
    static const double ebars[2] = {0.0, 0.2};
    static const double chis[2] = {100.0, 3.0};
    static const double hrs[2] = {1.0, 4.0};
    static const double fixed_w[] = {0.05, 0.3, 0.6, 0.9, 1.0, 1.1, 1.5, 2.0, 3.0};
    const int nfixed = (int)(sizeof fixed_w / sizeof fixed_w[0]);
    static const char *const starts[4] = {"linear_guess itself", "Newton from linear_guess",
                                          "Newton from perturbed guess",
                                          "Newton from z = 0"};
    tu_worst worst[4];
    int failures = 0, ncase = 0, max_iters = 0;
    int im, ie, ic, ih, s;
    tu_rng rng;

    gsl_set_error_handler_off();
    models[0] = &ssi_model_paper;
    models[1] = &ssi_model_rotary;
    models[2] = &ssi_model_rigid;
    tu_seed(&rng, UINT64_C(314159));
    for (s = 0; s < 4; ++s)
        tu_worst_init(&worst[s]);

    for (im = 0; im < 3; ++im)
        for (ie = 0; ie < 2; ++ie)
            for (ic = 0; ic < 2; ++ic)
                for (ih = 0; ih < 2; ++ih) {
                    const ssi_model *m = models[im];
                    ssi_inputs in;
                    ssi_real p[SSI_NP];
                    double ws[32], best = -1.0, peak2 = -1.0, prev2 = 0.0, prev1 = 0.0;
                    double wbest = 1.0, wpeak2 = 1.0;
                    int nw = 0, k, rc;

                    ssi_inputs_default(&in);
                    in.alpha = 1.0;
                    in.ebar = ebars[ie];
                    in.chi = chis[ic];
                    in.h_ratio = hrs[ih];
                    rc = ssi_constants(m, &in, p);
                    if (rc != SSI_SUCCESS) {
                        printf("FAIL %s: ssi_constants: %s\n", m->name, ssi_strerror(rc));
                        ++failures;
                        continue;
                    }
                    /* Locate the two largest resonance peaks of the reference
                     * response (max of A1, A2) on a fine grid. */
                    for (k = 0; k < NSCAN; ++k) {
                        double w = 0.05 + (3.0 - 0.05) * k / (NSCAN - 1), z[4], a;
                        if (tu_ref_linear(m, p, w, z) != 0)
                            continue;
                        a = fmax(hypot(z[0], z[1]), hypot(z[2], z[3]));
                        if (k >= 2 && prev1 >= prev2 && prev1 >= a) {
                            double wp = 0.05 + (3.0 - 0.05) * (k - 1) / (NSCAN - 1);
                            if (prev1 > best) {
                                peak2 = best;
                                wpeak2 = wbest;
                                best = prev1;
                                wbest = wp;
                            } else if (prev1 > peak2) {
                                peak2 = prev1;
                                wpeak2 = wp;
                            }
                        }
                        prev2 = prev1;
                        prev1 = a;
                    }
                    for (k = 0; k < nfixed; ++k)
                        ws[nw++] = fixed_w[k];
                    if (best > 0.0) {
                        ws[nw++] = wbest;
                        ws[nw++] = wbest * (1.0 + 1e-3);
                    }
                    if (peak2 > 0.0)
                        ws[nw++] = wpeak2;

                    for (k = 0; k < nw; ++k) {
                        double w = ws[k], zref[4], zl[4], z[4];
                        int j;
                        if (tu_ref_linear(m, p, w, zref) != 0) {
                            printf("FAIL %s: GSL reference singular at W = %g\n", m->name, w);
                            ++failures;
                            continue;
                        }
                        rc = ssi_linear_guess(m, p, w, zl);
                        if (rc != SSI_SUCCESS) {
                            printf("FAIL %s W=%g: ssi_linear_guess: %s\n", m->name, w,
                                   ssi_strerror(rc));
                            ++failures;
                            continue;
                        }
                        ++ncase;
                        for (s = 0; s < 4; ++s) {
                            double e;
                            int iters = -1;
                            if (s == 0) {
                                memcpy(z, zl, sizeof z);
                            } else {
                                if (s == 1)
                                    memcpy(z, zl, sizeof z);
                                else if (s == 2)
                                    for (j = 0; j < 4; ++j)
                                        z[j] = zl[j] + 0.5 * tu_maxabs(4, zl) *
                                                           tu_uniform(&rng, -1.0, 1.0);
                                else
                                    for (j = 0; j < 4; ++j)
                                        z[j] = 0.0;
                                rc = ssi_newton_solve(m, p, w, z, FTOL, MAX_ITER, &iters);
                                if (iters > max_iters)
                                    max_iters = iters;
                                if (rc != SSI_SUCCESS || iters > MAX_LINEAR_ITERS) {
                                    printf("FAIL %s ebar=%g chi=%g h=%g W=%.10g %s: "
                                           "status %s, %d iterations\n",
                                           m->name, in.ebar, in.chi, in.h_ratio, w,
                                           starts[s], ssi_strerror(rc), iters);
                                    ++failures;
                                }
                            }
                            e = zerr(z, zref);
                            tu_worst_update(&worst[s], e,
                                            "%s ebar=%g chi=%g h_ratio=%g W=%.10g "
                                            "(|z_ref| = %.4g)",
                                            m->name, in.ebar, in.chi, in.h_ratio, w,
                                            tu_maxabs(4, zref));
                            if (!tu_ok(e, TOL_Z)) {
                                printf("FAIL %s ebar=%g chi=%g h=%g W=%.10g %s: rel err "
                                       "%.3g\n  z   = %.15g %.15g %.15g %.15g\n"
                                       "  ref = %.15g %.15g %.15g %.15g\n",
                                       m->name, in.ebar, in.chi, in.h_ratio, w,
                                       starts[s], e, z[0], z[1], z[2], z[3], zref[0],
                                       zref[1], zref[2], zref[3]);
                                ++failures;
                            }
                        }
                    }
                }
    printf("%d (model, inputs, Omega) cases; max Newton iterations %d (limit %d)\n",
           ncase, max_iters, MAX_LINEAR_ITERS);
    for (s = 0; s < 4; ++s)
        printf("%-28s: worst rel err %.3g (tol %.0e) at %s\n", starts[s],
               worst[s].err, TOL_Z, worst[s].where);
    return tu_finish("test_linear", failures);
}
