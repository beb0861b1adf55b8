/*
 * verify_bilinear: the KB error against steady-state time histories for
 * alpha = 0.1 and 0 stays inside the bounds docs/verification.md states for
 * its documented cases (tall h1/R = 4 and short 1; stiff chi = 100 and soft
 * 5; Omega = 0.2:2.4:23), and vanishes where KB predicts no yielding.
 */
#include <math.h>
#include <stdio.h>

#include "timehistory.h"

/* docs/verification.md, "Bounds": largest |err| of A1..A4 over the whole
 * grid, and over Omega >= 0.5 (away from the superharmonic region). */
static const struct {
    double alpha, all, above;
} bounds[] = {
    {0.1, 0.40, 0.25},
    {0.0, 2.50, 0.30},
};

int main(void)
{
    static const double hs[] = {4.0, 1.0}, chis[] = {100.0, 5.0};
    int failures = 0, bi, hi, ci, k, j, points = 0;
    ssi_th_opts o;

    ssi_th_opts_default(&o);
    for (bi = 0; bi < 2; ++bi) {
        double worst_all = 0.0, worst_above = 0.0, worst_el = 0.0;
        char w_all[160] = "", w_above[160] = "";
        for (hi = 0; hi < 2; ++hi)
            for (ci = 0; ci < 2; ++ci) {
                ssi_inputs in;
                ssi_real p[SSI_NP];
                ssi_th_kb kb;
                const ssi_model *m = ssi_models[0]; /* paper */
                ssi_inputs_default(&in);
                in.alpha = bounds[bi].alpha;
                in.h_ratio = hs[hi];
                in.chi = chis[ci];
                if (ssi_constants(m, &in, p) != SSI_SUCCESS ||
                    ssi_th_kb_start(&kb, m, p, 0.05) != SSI_SUCCESS) {
                    printf("FAIL setup\n");
                    return 1;
                }
                for (k = 0; k < 23; ++k) {
                    const double w = (0.2 * (22 - k) + 2.4 * k) / 22.0;
                    ssi_real out[6];
                    ssi_th_result r;
                    double A[4], e = 0.0;
                    if (ssi_th_kb_advance(&kb, w, NULL) != SSI_SUCCESS) {
                        printf("FAIL kb alpha=%g h=%g chi=%g W=%g\n",
                               in.alpha, in.h_ratio, in.chi, w);
                        ++failures;
                        break;
                    }
                    ssi_response(kb.m, kb.p, kb.z, out);
                    A[0] = out[0];
                    A[1] = out[2];
                    A[2] = out[4];
                    A[3] = out[5];
                    ssi_th_verify_point(m, p, w, kb.z, SSI_TH_START_KB, &o, &r);
                    ++points;
                    if (r.status != SSI_TH_OK) {
                        printf("FAIL alpha=%g h=%g chi=%g W=%g: %s\n",
                               in.alpha, in.h_ratio, in.chi, w,
                               ssi_th_status_name(r.status));
                        ++failures;
                        continue;
                    }
                    for (j = 0; j < 4; ++j)
                        e = fmax(e, fabs(A[j] - r.amp[j]) / r.amp[j]);
                    if (!(e <= worst_all)) {
                        worst_all = e;
                        snprintf(w_all, sizeof w_all, "h=%g chi=%g W=%.3g",
                                 in.h_ratio, in.chi, w);
                    }
                    if (w >= 0.5 && !(e <= worst_above)) {
                        worst_above = e;
                        snprintf(w_above, sizeof w_above, "h=%g chi=%g W=%.3g",
                                 in.h_ratio, in.chi, w);
                    }
                    /* No yielding predicted or found: KB is then exact (the
                     * linear check's 1e-6 with margin for the Newton and
                     * steady-state tolerances). */
                    if (A[2] < 0.95 && A[3] < 0.95 && r.peak[0] < 1.0 &&
                        r.peak[1] < 1.0) {
                        worst_el = fmax(worst_el, e);
                        if (!(e <= 1e-6)) {
                            printf("FAIL elastic alpha=%g h=%g chi=%g W=%g: "
                                   "%.3e > 1e-6\n", in.alpha, in.h_ratio,
                                   in.chi, w, e);
                            ++failures;
                        }
                    }
                }
            }
        printf("alpha=%g: worst KB error %.4f at %s (bound %.2f); Omega >= 0.5: "
               "%.4f at %s (bound %.2f); elastic points %.1e (bound 1e-6)\n",
               bounds[bi].alpha, worst_all, w_all, bounds[bi].all, worst_above,
               w_above, bounds[bi].above, worst_el);
        if (!(worst_all <= bounds[bi].all) || !(worst_above <= bounds[bi].above)) {
            printf("FAIL alpha=%g: KB error above the documented bound\n",
                   bounds[bi].alpha);
            ++failures;
        }
    }
    printf("verify_bilinear: %d points: %s\n", points,
           failures == 0 ? "PASS" : "FAIL");
    return failures != 0;
}
