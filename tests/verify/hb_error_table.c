/*
 * hb_error_table: the error of harmonic balance against the converged time
 * history, per order H, over docs/verification.md's twelve documented cases
 * (alpha 1, 0.1, 0; h1/R 4 and 1; chi 100 and 5; Omega = 0.2:2.4:23), for
 * docs/harmonic-balance.md.  Not a test: it prints a Markdown table.
 *
 * Error at a point: the largest relative error over the complex first
 * harmonics of Gamma_x, Gamma_theta, delta_1, delta_2 and the elements'
 * true peaks, or their half ranges (max - min)/2 where the peak depends
 * on the history (alpha = 0, or an element that stays elastic:
 * docs/harmonic-balance.md, "Gauge").  Points
 * where the time history is not periodic (no steady state) are left out.
 *
 *   build/hb_error_table
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "hb_point.h"
#include "ssi_declared.h"
#include "ssi_hb.h"
#include "timehistory.h"

#define NH 7

int main(void)
{
    static const double alphas[] = {1.0, 0.1, 0.0}, hs[] = {4.0, 1.0}, chis[] = {100.0, 5.0};
    static const int orders[NH] = {1, 3, 7, 15, 31, 47, 63};
    const ssi_dmodel *dm = ssi_dm_find("paper");
    const ssi_model *lm = ssi_models[0];
    long len = ssi_hb_buf_len(dm, 63);
    ssi_real *buf = malloc(sizeof *buf * (size_t)len);
    double all[NH] = {0}, above[NH] = {0};
    int ai, hi, ci, k, oi;
    ssi_th_opts o;

    if (!buf || !dm)
        return 1;
    ssi_th_opts_default(&o);
    printf("| alpha | h1/R | chi | points |");
    for (oi = 0; oi < NH; oi++)
        printf(" H = %d |", orders[oi]);
    printf("\n|---|---|---|---|");
    for (oi = 0; oi < NH; oi++)
        printf("---|");
    printf("\n");
    for (ai = 0; ai < 3; ai++)
        for (hi = 0; hi < 2; hi++)
            for (ci = 0; ci < 2; ci++) {
                ssi_inputs in;
                ssi_real lp[SSI_NP], p[SSI_DM_NP_MAX];
                double din[SSI_DM_NIN_MAX], worst[NH] = {0};
                ssi_th_kb kb;
                int bad, points = 0;

                ssi_inputs_default(&in);
                in.alpha = alphas[ai];
                in.h_ratio = hs[hi];
                in.chi = chis[ci];
                ssi_dm_defaults(dm, din);
                din[ssi_dm_input_index(dm, "alpha")] = alphas[ai];
                din[ssi_dm_input_index(dm, "h-ratio")] = hs[hi];
                din[ssi_dm_input_index(dm, "chi")] = chis[ci];
                if (ssi_constants(lm, &in, lp) != SSI_SUCCESS ||
                    ssi_dm_constants(dm, din, p, &bad) != SSI_SUCCESS ||
                    ssi_th_kb_start(&kb, lm, lp, 0.05) != SSI_SUCCESS)
                    return 1;
                for (k = 0; k < 23; k++) {
                    const double w = (0.2 * (22 - k) + 2.4 * k) / 22.0;
                    ssi_th_result r;
                    int j;

                    if (ssi_th_kb_advance(&kb, w, NULL) != SSI_SUCCESS)
                        return 1;
                    ssi_th_verify_point(lm, lp, w, kb.z, SSI_TH_START_KB, &o, &r);
                    if (r.status != SSI_TH_OK)
                        continue;
                    points++;
                    for (oi = 0; oi < NH; oi++) {
                        static ssi_real X[SSI_HB_NS_MAX * SSI_HB_NC(63)];
                        double q[8], peak[2], e = 0.0;
                        ssi_hb s;
                        int el, hist[SSI_HB_NE_MAX];

                        ssi_hb_init(&s, dm, p, orders[oi], 0, buf, len);
                        ssi_hb_from_kb(&s, kb.z, X);
                        if (ssi_hb_solve(&s, w, X, 1e-11, 60) != SSI_SUCCESS) {
                            worst[oi] = INFINITY;
                            continue;
                        }
                        /* history-dependent peaks (alpha = 0, or an
                         * element that stays elastic): the half range */
                        ssi_hb_observe(&s, w, X, q, peak, hist);
                        for (el = 0; el < 2; el++) {
                            const double ref = hist[el] ? r.half[el] : r.peak[el];

                            e = fmax(e, fabs(peak[el] - ref) / ref);
                        }
                        for (j = 0; j < 4; j++)
                            e = fmax(e, hypot(q[2 * j] - r.qr[j], q[2 * j + 1] - r.qi[j]) /
                                            hypot(r.qr[j], r.qi[j]));
                        worst[oi] = fmax(worst[oi], e);
                        all[oi] = fmax(all[oi], e);
                        if (w >= 0.5)
                            above[oi] = fmax(above[oi], e);
                    }
                }
                printf("| %g | %g | %g | %d |", alphas[ai], hs[hi], chis[ci], points);
                for (oi = 0; oi < NH; oi++)
                    printf(" %.2e |", worst[oi]);
                printf("\n");
            }
    printf("| all | | | |");
    for (oi = 0; oi < NH; oi++)
        printf(" %.2e |", all[oi]);
    printf("\n| Omega >= 0.5 | | | |");
    for (oi = 0; oi < NH; oi++)
        printf(" %.2e |", above[oi]);
    printf("\n");
    free(buf);
    return 0;
}
