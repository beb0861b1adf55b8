/*
 * verify_harmonic: harmonic balance of the generated time-domain equations
 * (ssi_th_harmonic, no frequency-domain elimination) against the KB
 * solution of the generated residual: for alpha = 1 exactly the linear
 * steady state, for alpha < 1 the KB state with the elements replaced by
 * KB's describing functions at A3, A4.  Checks the sigma derivation.
 */
#include <math.h>
#include <stdio.h>

#include "timehistory.h"

static int failures;

static double zerr(const ssi_th_harm *h, const ssi_real *z)
{
    /* Relative to the largest of |Gamma_x|, |Gamma_theta|, as z is. */
    double big = fmax(hypot(z[0], z[1]), hypot(z[2], z[3]));
    double e = fmax(hypot(h->qr[0] - z[0], h->qi[0] - z[1]),
                    hypot(h->qr[1] - z[2], h->qi[1] - z[3]));
    return e / big;
}

int main(void)
{
    static const double chis[] = {100.0, 10.0, 5.0, 3.0};
    static const double hs[] = {1.0, 4.0};
    static const double ebars[] = {0.0, 0.2, 0.4};
    static const double alphas[] = {0.1, 0.0};
    double worst_lin = 0.0, worst_bil = 0.0;
    int mi, ci, hi, ei, ai, wi, cases = 0;

    for (mi = 0; mi < ssi_model_count; ++mi) {
        const ssi_model *m = ssi_models[mi];
        if (m->nz != 4 || m->ny <= 0)
            continue;
        for (ci = 0; ci < 4; ++ci)
            for (hi = 0; hi < 2; ++hi)
                for (ei = 0; ei < 3; ++ei) {
                    ssi_inputs in;
                    ssi_real p[SSI_NP], z[4];
                    ssi_inputs_default(&in);
                    in.chi = chis[ci];
                    in.h_ratio = hs[hi];
                    in.ebar = ebars[ei];
                    in.alpha = 1.0;
                    if (ssi_constants(m, &in, p) != SSI_SUCCESS) {
                        printf("FAIL constants %s\n", m->name);
                        ++failures;
                        continue;
                    }
                    /* Linear: X of (i W - A - B D) X = g G_a equals the
                     * generated linear solution; 1e-9 leaves room for the
                     * conditioning of two different 4x4 / ny x ny solves
                     * near resonance. */
                    for (wi = 1; wi <= 60; ++wi) {
                        const double w = 0.05 * wi;
                        const double N[4] = {1.0, 0.0, 1.0, 0.0};
                        ssi_th_harm h;
                        double e;
                        if (ssi_linear_guess(m, p, (ssi_real)w, z) != SSI_SUCCESS ||
                            ssi_th_harmonic(m, p, w, N, &h) != SSI_TH_OK) {
                            printf("FAIL solve %s w=%g\n", m->name, w);
                            ++failures;
                            continue;
                        }
                        e = zerr(&h, z);
                        ++cases;
                        if (!(e <= 1e-9)) {
                            printf("FAIL linear %s chi=%g h=%g ebar=%g w=%g: "
                                   "rel err %.3e > 1e-9\n", m->name, chis[ci],
                                   hs[hi], ebars[ei], w, e);
                            ++failures;
                        }
                        if (!(e <= worst_lin))
                            worst_lin = e;
                    }
                    /* Bilinear: KB along the sweep; the describing
                     * functions at KB's A3, A4 turn the time-domain
                     * equations into KB's averaged ones, so the harmonic
                     * state must reproduce z to the Newton tolerance. */
                    for (ai = 0; ai < 2; ++ai) {
                        ssi_th_kb kb;
                        in.alpha = alphas[ai];
                        if (ssi_constants(m, &in, p) != SSI_SUCCESS ||
                            ssi_th_kb_start(&kb, m, p, 0.05) != SSI_SUCCESS) {
                            printf("FAIL kb start %s\n", m->name);
                            ++failures;
                            continue;
                        }
                        for (wi = 2; wi <= 30; ++wi) {
                            const double w = 0.1 * wi;
                            ssi_real out[6];
                            double N[4], e;
                            ssi_th_harm h;
                            if (ssi_th_kb_advance(&kb, w, NULL) != SSI_SUCCESS) {
                                printf("FAIL kb %s chi=%g h=%g ebar=%g alpha=%g "
                                       "w=%g\n", m->name, chis[ci], hs[hi],
                                       ebars[ei], alphas[ai], w);
                                ++failures;
                                break;
                            }
                            ssi_response(kb.m, kb.p, kb.z, out);
                            ssi_th_describing(alphas[ai], out[4], N);
                            ssi_th_describing(alphas[ai], out[5], N + 2);
                            if (ssi_th_harmonic(m, p, w, N, &h) != SSI_TH_OK) {
                                printf("FAIL harmonic %s w=%g\n", m->name, w);
                                ++failures;
                                continue;
                            }
                            e = zerr(&h, kb.z);
                            ++cases;
                            if (!(e <= 1e-8)) {
                                printf("FAIL bilinear %s chi=%g h=%g ebar=%g "
                                       "alpha=%g w=%g: rel err %.3e > 1e-8\n",
                                       m->name, chis[ci], hs[hi], ebars[ei],
                                       alphas[ai], w, e);
                                ++failures;
                            }
                            if (!(e <= worst_bil))
                                worst_bil = e;
                        }
                    }
                }
    }
    printf("verify_harmonic: %d cases, worst linear %.2e (tol 1e-9), worst "
           "bilinear %.2e (tol 1e-8)\n", cases, worst_lin, worst_bil);
    printf("verify_harmonic: %s\n", failures == 0 ? "PASS" : "FAIL");
    return failures != 0;
}
