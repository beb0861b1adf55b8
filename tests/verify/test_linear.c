/*
 * verify_linear: steady-state time histories of the generated time-domain
 * equations (alpha = 1) against the KB solution, relative error <= 1e-4 on
 * A1..A4, chi in {100, 10, 5, 3} x h-ratio in {1, 4}, paper and rotary, 8
 * frequencies per case including both resonances; the resonances also run
 * from rest so the agreement does not rest on the KB-based start.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "timehistory.h"

/* Both resonances: the two largest local maxima of A3 + A4 (they carry
 * both coupled modes) on a fine linear sweep; fewer if soft soil damps the
 * second away (then its A1 or A2 maximum is used). */
static int resonances(const ssi_model *m, const ssi_real *p, double *res)
{
    double prev2 = 0.0, prev = 0.0, best[2] = {0.0, 0.0}, wbest[2] = {0, 0};
    int i, q, nres = 0;

    for (q = 0; q < 3 && nres < 2; ++q) {
        prev2 = prev = 0.0;
        for (i = 1; i <= 1500; ++i) {
            const double w = 0.002 * i;
            ssi_real z[4], out[6];
            double v;
            if (ssi_linear_guess(m, p, (ssi_real)w, z) != SSI_SUCCESS)
                return -1;
            ssi_response(m, p, z, out);
            v = q == 0 ? out[4] + out[5] : q == 1 ? out[0] : out[2];
            if (i >= 3 && prev > prev2 && prev >= v) {
                const double wp = w - 0.002;
                int k, dup = 0;
                for (k = 0; k < nres; ++k)
                    if (fabs(wbest[k] - wp) < 0.05)
                        dup = 1;
                if (!dup) {
                    if (nres < 2) {
                        wbest[nres] = wp;
                        best[nres++] = prev;
                    } else if (q == 0 && prev > fmin(best[0], best[1])) {
                        k = best[0] < best[1] ? 0 : 1;
                        wbest[k] = wp;
                        best[k] = prev;
                    }
                }
            }
            prev2 = prev;
            prev = v;
        }
    }
    res[0] = wbest[0];
    res[1] = wbest[1];
    return nres;
}

int main(void)
{
    static const double chis[] = {100.0, 10.0, 5.0, 3.0};
    static const double hs[] = {1.0, 4.0};
    static const double others[] = {0.2, 0.5, 1.3, 1.7, 2.2, 3.0};
    static const char *const names[] = {"paper", "rotary"};
    double worst = 0.0;
    char where[200] = "";
    int failures = 0, runs = 0, mi, ci, hi, wi, j;
    ssi_th_opts o;

    ssi_th_opts_default(&o);
    for (mi = 0; mi < 2; ++mi) {
        const ssi_model *m = 0;
        for (j = 0; j < ssi_model_count; ++j)
            if (strcmp(ssi_models[j]->name, names[mi]) == 0)
                m = ssi_models[j];
        if (m == 0) {
            printf("FAIL: no model %s\n", names[mi]);
            return 1;
        }
        for (ci = 0; ci < 4; ++ci)
            for (hi = 0; hi < 2; ++hi) {
                ssi_inputs in;
                ssi_real p[SSI_NP];
                double ws[8];
                int nres;
                ssi_inputs_default(&in);
                in.alpha = 1.0;
                in.chi = chis[ci];
                in.h_ratio = hs[hi];
                if (ssi_constants(m, &in, p) != SSI_SUCCESS) {
                    printf("FAIL constants\n");
                    return 1;
                }
                nres = resonances(m, p, ws);
                if (nres < 2) {
                    printf("FAIL %s chi=%g h=%g: found %d resonances\n",
                           m->name, chis[ci], hs[hi], nres);
                    ++failures;
                    continue;
                }
                for (j = 0; j < 6; ++j)
                    ws[2 + j] = others[j];
                for (wi = 0; wi < 8; ++wi) {
                    int start;
                    for (start = 0; start < (wi < 2 ? 2 : 1); ++start) {
                        ssi_real z[4], out[6];
                        ssi_th_result r;
                        double A[4], e = 0.0;
                        if (ssi_linear_guess(m, p, (ssi_real)ws[wi], z) !=
                            SSI_SUCCESS) {
                            ++failures;
                            continue;
                        }
                        ssi_response(m, p, z, out);
                        A[0] = out[0];
                        A[1] = out[2];
                        A[2] = out[4];
                        A[3] = out[5];
                        ssi_th_verify_point(m, p, ws[wi], z,
                                            start ? SSI_TH_START_REST
                                                  : SSI_TH_START_KB, &o, &r);
                        ++runs;
                        for (j = 0; j < 4; ++j)
                            e = fmax(e, fabs(r.amp[j] - A[j]) / A[j]);
                        if (r.status != SSI_TH_OK || !(e <= 1e-4)) {
                            printf("FAIL %s chi=%g h=%g W=%.4g start=%s: %s, "
                                   "max rel err %.3e (tol 1e-4)\n", m->name,
                                   chis[ci], hs[hi], ws[wi],
                                   start ? "rest" : "kb",
                                   ssi_th_status_name(r.status), e);
                            ++failures;
                        }
                        if (!(e <= worst)) {
                            worst = e;
                            snprintf(where, sizeof where,
                                     "%s chi=%g h=%g W=%.4g start=%s", m->name,
                                     chis[ci], hs[hi], ws[wi],
                                     start ? "rest" : "kb");
                        }
                    }
                }
            }
    }
    printf("verify_linear: %d runs, worst rel err %.2e at %s (tol 1e-4)\n",
           runs, worst, where);
    printf("verify_linear: %s\n", failures == 0 ? "PASS" : "FAIL");
    return failures != 0;
}
