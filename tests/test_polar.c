/*
 * test_polar: the paper's polar equations (24a-d) must vanish at the
 * production (Cartesian, complex first-harmonic) Newton solution, converted to
 * y = (A1, Phi1, A2, Phi2) with ssi_response; and must not vanish nearby.
 */
#include "testutil.h"

/*
 * Tolerance: max|residual_polar| <= TOL_POLAR * (1 + T), T = max(Ga, A1..A4)
 * max(1, W^2), the size of the largest term of (24a-d) (inertia ~ W^2 A,
 * element forces ~ A3, A4, forcing ~ Ga).  The polar equations are the
 * production equations rotated by Phi1 / Phi2 and scaled by O(1) factors
 * (beta2^2 <= 4, 1/(2+eta)), so at a Newton solution with max|F| <= 1e-12 they
 * are <= ~1e-11, plus round-off ~eps T in evaluating the terms.  1e-10 (1+T)
 * has ~10x margin; a transcription error in (24) leaves O(T) residuals.
 */
#define TOL_POLAR 1e-10
#define FTOL 1e-12
#define MAX_ITER 100
#define NMARCH 1000
#define CHECK_EVERY 25

int main(void)
{
    const ssi_model *models[3];
    static const double alphas[2] = {0.1, 0.0};
    static const double chis[2] = {5.0, 100.0};
    int failures = 0, nchecked = 0, im, ia, ic;
    tu_worst worst, sens;

    gsl_set_error_handler_off();
    models[0] = &ssi_model_paper;
    models[1] = &ssi_model_rotary;
    models[2] = &ssi_model_rigid;
    tu_worst_init(&worst);
    sens.err = HUGE_VAL;
    sens.where[0] = '\0';

    for (im = 0; im < 3; ++im) {
        const ssi_model *m = models[im];
        if (m->residual_polar == NULL) {
            if (tu_is(m, "rigid")) {
                printf("%s: no polar form (residual_polar = NULL), skipped\n", m->name);
                continue;
            }
            printf("FAIL %s: residual_polar is NULL\n", m->name);
            ++failures;
            continue;
        }
        for (ia = 0; ia < 2; ++ia)
            for (ic = 0; ic < 2; ++ic) {
                ssi_inputs in;
                ssi_real p[SSI_NP];
                double z[4];
                int k, rc, have = 0;

                ssi_inputs_default(&in);
                in.alpha = alphas[ia];
                in.chi = chis[ic];
                in.ebar = 0.2;
                rc = ssi_constants(m, &in, p);
                if (rc != SSI_SUCCESS) {
                    printf("FAIL %s: ssi_constants: %s\n", m->name, ssi_strerror(rc));
                    ++failures;
                    continue;
                }
                /* March in Omega, warm-started, to stay on the solution branch. */
                for (k = 0; k < NMARCH; ++k) {
                    double w = 0.05 + (3.0 - 0.05) * k / (NMARCH - 1);
                    double y[6], fp[4], yp[4], fq[4], t, e, tol, dev;
                    int iters;
                    if (!have && ssi_linear_guess(m, p, w, z) != SSI_SUCCESS) {
                        printf("FAIL %s: ssi_linear_guess failed at W = %g\n", m->name, w);
                        ++failures;
                        break;
                    }
                    rc = ssi_newton_solve(m, p, w, z, FTOL, MAX_ITER, &iters);
                    if (rc != SSI_SUCCESS) {
                        printf("FAIL %s alpha=%g chi=%g W=%.10g: Newton %s after %d "
                               "iterations\n", m->name, in.alpha, in.chi, w,
                               ssi_strerror(rc), iters);
                        ++failures;
                        have = 0;
                        continue;
                    }
                    have = 1;
                    if (k % CHECK_EVERY != 0 && k != NMARCH - 1)
                        continue;
                    ssi_response(m, p, z, y);
                    m->residual_polar(w, y, p, fp);
                    t = fmax(fmax(in.ga, fmax(y[0], y[2])), fmax(y[4], y[5])) *
                        fmax(1.0, w * w);
                    tol = TOL_POLAR * (1.0 + t);
                    e = tu_maxabs(4, fp);
                    tu_worst_update(&worst, e / (1.0 + t),
                                    "%s alpha=%g chi=%g W=%.10g A1=%.6g Phi1=%.6g A2=%.6g "
                                    "Phi2=%.6g (max|F_polar| = %.3g, T = %.3g)",
                                    m->name, in.alpha, in.chi, w, y[0], y[1], y[2], y[3],
                                    e, t);
                    if (!tu_ok(e, tol)) {
                        printf("FAIL %s alpha=%g chi=%g W=%.10g: max|F_polar| = %.3g > "
                               "%.3g: %.6g %.6g %.6g %.6g\n", m->name, in.alpha, in.chi,
                               w, e, tol, fp[0], fp[1], fp[2], fp[3]);
                        ++failures;
                    }
                    /* Sensitivity: a 1e-3 relative change of A1, and separately
                     * of Phi2, must leave a clearly nonzero residual. */
                    memcpy(yp, y, sizeof yp);
                    yp[0] = y[0] * (1.0 + 1e-3) + 1e-3;
                    m->residual_polar(w, yp, p, fq);
                    dev = tu_maxabs(4, fq);
                    memcpy(yp, y, sizeof yp);
                    yp[3] = y[3] + 1e-3;
                    m->residual_polar(w, yp, p, fq);
                    if (y[2] > 1e-3)
                        dev = fmin(dev, tu_maxabs(4, fq));
                    if (dev / (1.0 + t) < sens.err) {
                        sens.err = dev / (1.0 + t);
                        snprintf(sens.where, sizeof sens.where, "%s alpha=%g chi=%g W=%.6g",
                                 m->name, in.alpha, in.chi, w);
                    }
                    if (!(dev > 1e3 * tol)) {
                        printf("FAIL %s alpha=%g chi=%g W=%.10g: residual_polar is "
                               "insensitive to y (%.3g after a 1e-3 change)\n", m->name,
                               in.alpha, in.chi, w, dev);
                        ++failures;
                    }
                    ++nchecked;
                }
            }
    }
    printf("%d solutions checked; worst max|F_polar| / (1+T) = %.3g (tol %.0e) at %s\n",
           nchecked, worst.err, TOL_POLAR, worst.where);
    printf("smallest residual after a 1e-3 change of y, / (1+T): %.3g at %s\n", sens.err,
           sens.where);
    return tu_finish("test_polar", failures);
}
