/*
 * The declared paper, rotary and rigid models (derive/models/) against the
 * built-in variants of derive/model.cpp that they replace: sigma_1..4 read
 * off H (eqs. (9)-(10)), by hand here and by the model files' generated
 * sigma lines, the averaged residual and Jacobian at the same z,
 * and the response amplitudes, at Table 1's defaults and at random inputs.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ssi_declared.h"
#include "testutil.h"

static int failures;
static double worst_sigma, worst_gen, worst_F, worst_out;

/* the suite's seeded RNG (tests/testutil.h), one stream per test */
static tu_rng rng_ = {0xabcdef};
static double uni(double lo, double hi) { return tu_uniform(&rng_, lo, hi); }

/* The declared model's inputs from the legacy ones, by option name. */
static void map_inputs(const ssi_dmodel *m, const ssi_inputs *li, double *in)
{
    int id, k;
    ssi_dm_defaults(m, in);
    for (id = 0; id < SSI_IN_COUNT; id++) {
        const char *name = ssi_input_range(id, 0, 0, 0, 0);
        k = ssi_dm_input_index(m, name);
        if (k >= 0)
            in[k] = *ssi_inputs_at((ssi_inputs *)li, id);
    }
}

static void compare(const ssi_model *lm, const ssi_dmodel *dm, const ssi_inputs *li)
{
    double in[SSI_DM_NIN_MAX];
    ssi_real lp[SSI_NP], dp[SSI_DM_NP_MAX], sg[SSI_DM_NSIGMA_MAX], ls[4], z[4];
    ssi_real F1[4], J1[16], F2[4], J2[16], r1[6], r2[SSI_DM_NOUT_MAX];
    int t, i, bad;

    map_inputs(dm, li, in);
    if (ssi_constants(lm, li, lp) != SSI_SUCCESS || ssi_dm_constants(dm, in, dp, &bad) != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s: constants\n", dm->base.name);
        return;
    }
    for (t = 0; t < 12; t++) {
        double w = uni(0.15, 3.0), err = 0, mag = 0, s[4];
        const double zt = li->zeta_x, zth = li->zeta_theta, ot = li->omega_theta;

        lm->sigma(w, lp, ls, 0);
        dm->base.sigma(w, dp, sg, 0);
        /* eqs. (9)-(10): H_xx = -W^2 + iW(2 zeta_x + W^2 s1) + W^2 s2,
         * H_tt = -W^2 + iW(2 zeta_theta Omega_theta + s3) + s4 */
        s[0] = (sg[SSI_DM_H(dm, 0, 0) + 1] / w - 2 * zt) / (w * w);
        s[1] = (sg[SSI_DM_H(dm, 0, 0)] + w * w) / (w * w);
        s[2] = sg[SSI_DM_H(dm, 1, 1) + 1] / w - 2 * zth * ot;
        s[3] = sg[SSI_DM_H(dm, 1, 1)] + w * w;
        /* The model file's sigma lines (derive/models/sigma.inc), as
         * generated, are the same reading of H. */
        {
            ssi_real gs[4];
            if (dm->nsigmas != 4 || dm->sigmas == NULL) {
                failures++;
                fprintf(stderr, "FAIL %s: no sigma1..4 lines\n", dm->base.name);
            } else {
                const double hx = hypot(sg[SSI_DM_H(dm, 0, 0)], sg[SSI_DM_H(dm, 0, 0) + 1]);
                const double ht = hypot(sg[SSI_DM_H(dm, 1, 1)], sg[SSI_DM_H(dm, 1, 1) + 1]);
                /* in H, relative to |H|, as below */
                const double sc[4] = {w * w * w / hx, w * w / hx, w / ht, 1.0 / ht};
                dm->sigmas(w, dp, gs);
                for (i = 0; i < 4; i++) {
                    /* the lines are generated over H's own expressions, so
                     * nothing cancels: against the built-in sigma relative
                     * to sigma itself (0 on a rigid base, exactly) */
                    double e = fmax(fabs(gs[i] - s[i]) * sc[i],
                                    fabs(gs[i] - ls[i]) / fmax(fabs(ls[i]), 1e-300));
                    if (ls[i] == 0.0 && gs[i] == 0.0)
                        e = fabs(gs[i] - s[i]) * sc[i];
                    if (e > worst_gen)
                        worst_gen = e;
                    if (!(e <= 1e-12)) {
                        failures++;
                        fprintf(stderr, "FAIL %s: generated %s %.17g vs %.17g from H, %.17g "
                                "built-in (%.3g of |H|)\n", dm->base.name, dm->sigma_names[i],
                                gs[i], s[i], ls[i], e);
                    }
                }
            }
        }
        /* sigma enters the residual only through H_xx and H_tt, so it is
         * compared there, relative to |H|: sigma itself, read back by
         * subtracting the structural terms, carries eps |H|/|sigma|. */
        {
            const double hx = hypot(sg[SSI_DM_H(dm, 0, 0)], sg[SSI_DM_H(dm, 0, 0) + 1]);
            const double ht = hypot(sg[SSI_DM_H(dm, 1, 1)], sg[SSI_DM_H(dm, 1, 1) + 1]);
            const double ex[4] = {fabs(s[0] - ls[0]) * w * w * w / hx, fabs(s[1] - ls[1]) * w * w / hx,
                                  fabs(s[2] - ls[2]) * w / ht, fabs(s[3] - ls[3]) / ht};
            for (i = 0; i < 4; i++) {
                if (!(ex[i] <= 1e-13)) {
                    failures++;
                    fprintf(stderr, "FAIL %s: sigma%d %.17g vs %.17g at omega %g (%.3g of |H|)\n",
                            dm->base.name, i + 1, s[i], ls[i], w, ex[i]);
                }
                if (ex[i] > worst_sigma)
                    worst_sigma = ex[i];
            }
        }
        for (i = 0; i < 4; i++)
            z[i] = uni(-4.0, 4.0);
        lm->residual(w, z, lp, F1, J1, 0);
        dm->base.residual(w, z, dp, F2, J2, 0);
        for (i = 0; i < 16; i++) {
            if (i < 4) {
                err = fmax(err, fabs(F1[i] - F2[i]));
                mag = fmax(mag, fabs(F1[i]));
            }
            err = fmax(err, fabs(J1[i] - J2[i]));
            mag = fmax(mag, fabs(J1[i]));
        }
        if (err / mag > worst_F)
            worst_F = err / mag;
        if (!(err <= 1e-13 * mag)) {
            failures++;
            fprintf(stderr, "FAIL %s: residual differs by %.3g (scale %.3g)\n", dm->base.name, err, mag);
        }
        ssi_response(lm, lp, z, r1);
        ssi_dm_outputs(dm, z, dp, r2);
        for (i = 0; i < 6; i++) {
            double e = fabs(r1[i] - r2[i]) / (1.0 + fabs(r1[i]));
            if (e > worst_out)
                worst_out = e;
            if (!(e <= 1e-14)) {
                failures++;
                fprintf(stderr, "FAIL %s: output %s %.17g vs %.17g\n", dm->base.name, dm->outputs[i].name, r2[i], r1[i]);
            }
        }
    }
}

int main(void)
{
    static const char *const names[] = {"paper", "rotary", "rigid"};
    int k, t, j;

    for (k = 0; k < 3; k++) {
        const ssi_dmodel *dm = ssi_dm_find(names[k]);
        const ssi_model *lm = 0;
        ssi_inputs li;

        for (j = 0; j < ssi_model_count; j++)
            if (strcmp(ssi_models[j]->name, names[k]) == 0)
                lm = ssi_models[j];
        if (dm == 0 || lm == 0) {
            fprintf(stderr, "FAIL: model %s missing\n", names[k]);
            return 1;
        }
        ssi_inputs_default(&li);
        compare(lm, dm, &li);
        for (t = 0; t < 30; t++) {
            ssi_inputs_default(&li);
            li.h_ratio = uni(0.5, 6.0);
            li.chi = uni(2.0, 200.0);
            li.nu = uni(0.0, 0.49);
            li.density_ratio = uni(0.05, 0.5);
            li.omega_theta = uni(0.3, 2.0);
            li.ebar = uni(0.0, 0.9 * li.omega_theta);
            li.zeta_x = uni(0.0, 0.2);
            li.zeta_theta = uni(0.0, 0.2);
            li.alpha = uni(0.0, 1.0);
            li.ga = uni(0.1, 5.0);
            li.gyration_ratio = uni(0.3, 1.2);
            li.floor_gyration_ratio = uni(0.0, 1.0);
            compare(lm, dm, &li);
        }
    }
    printf("declared vs built-in (paper, rotary, rigid; 31 input sets x 12 points):\n"
           "  worst sigma (in H, relative to |H|) %.3g, generated sigma lines (relative) %.3g,\n"
           "  residual+J %.3g, outputs %.3g (relative)\n", worst_sigma, worst_gen, worst_F, worst_out);
    return failures ? 1 : 0;
}
