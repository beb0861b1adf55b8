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
 * docs/harmonic-balance.md, "Gauge").  A second table takes the
 * amplitudes of those harmonics (A1..A4, what `ssi solve` prints) in place
 * of the complex harmonics, which also carry the phases.  Points where the
 * time history is not periodic (no steady state) are left out.  About 30 s.
 *
 *   build/hb_error_table
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "hb_point.h"
#include "ssi_declared.h"
#include "ssi_hb.h"
#include "timehistory.h"

#define NH 10
/* the two error measures: complex first harmonics, or their amplitudes */
#define NM 2

/* order H, and with the slaved tail (ssi_hb_tail_solve, as the host takes
 * it) to order tails[]: at every point, or with autos[] only where the
 * order-H state is truncated (--auto-tail): ssi_hb_tail_wanted */
static const int orders[NH] = {1, 3, 7, 15, 31, 47, 63, 15, 31, 15};
static const int tails[NH] = {0, 0, 0, 0, 0, 0, 0, 31, 63, 31};
static const int autos[NH] = {0, 0, 0, 0, 0, 0, 0, 0, 0, 1};

static void print_header(void)
{
    int oi;

    printf("| alpha | h1/R | chi | points |");
    for (oi = 0; oi < NH; oi++)
        if (tails[oi])
            printf(" H = %d, %stail %d |", orders[oi], autos[oi] ? "auto " : "", tails[oi]);
        else
            printf(" H = %d |", orders[oi]);
    printf("\n|---|---|---|---|");
    for (oi = 0; oi < NH; oi++)
        printf("---|");
    printf("\n");
}

int main(void)
{
    static const double alphas[] = {1.0, 0.1, 0.0}, hs[] = {4.0, 1.0}, chis[] = {100.0, 5.0};
    const ssi_dmodel *dm = ssi_dm_find("paper");
    const ssi_model *lm = ssi_models[0];
    long len = ssi_hb_buf_len(dm, 63);
    ssi_real *buf = malloc(sizeof *buf * (size_t)len), *tbuf = malloc(sizeof *buf * (size_t)len);
    double all[NM][NH] = {{0}}, above[NM][NH] = {{0}};
    /* each case's row of each table, printed after the sweep */
    static double rows[NM][12][NH];
    static int npts[12];
    int ai, hi, ci, k, oi, mi, cs = 0, nauto = 0, nall = 0;
    ssi_th_opts o;

    if (!buf || !tbuf || !dm)
        return 1;
    /* The converged reference: with ssi_th_opts_default (256 segments,
     * rtol 1e-10, ss_tol 1e-7) the time history itself errs by up to 1e-5
     * in the stiff-soil yielding cases, the floor H = 47 and 63 reached;
     * with these settings the linear rows are at 4e-12 and that floor
     * below 8.3e-7 (docs/verification.md). */
    ssi_th_opts_default(&o);
    o.ss_tol = 1e-10;
    o.segments = 1024;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    for (ai = 0; ai < 3; ai++)
        for (hi = 0; hi < 2; hi++)
            for (ci = 0; ci < 2; ci++) {
                ssi_inputs in;
                ssi_real lp[SSI_NP], p[SSI_DM_NP_MAX];
                double din[SSI_DM_NIN_MAX], worst[NM][NH] = {{0}};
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
                        static ssi_real X[SSI_HB_NS_MAX * SSI_HB_NC(63)], Y[SSI_HB_NS_MAX * SSI_HB_NC(63)];
                        double q[8], peak[2], e[NM] = {0.0, 0.0};
                        ssi_hb s, t;
                        int el, hist[SSI_HB_NE_MAX], wanted;
                        const int mode = !tails[oi]  ? SSI_HB_TAIL_NONE
                                         : autos[oi] ? SSI_HB_TAIL_AUTO
                                                     : SSI_HB_TAIL_ALL;

                        ssi_hb_init(&s, dm, p, orders[oi], 0, buf, len);
                        ssi_hb_from_kb(&s, kb.z, X);
                        if (ssi_hb_solve(&s, w, X, 1e-11, 60) != SSI_SUCCESS) {
                            worst[0][oi] = worst[1][oi] = INFINITY;
                            continue;
                        }
                        wanted = ssi_hb_tail_wanted(mode, &s, X);
                        if (autos[oi]) {
                            nall++;
                            nauto += wanted;
                        }
                        if (wanted) {
                            if (ssi_hb_init(&t, dm, p, tails[oi], 0, tbuf, len) != SSI_SUCCESS ||
                                ssi_hb_tail_solve(&s, &t, w, X, Y, 1e-11, 60) != SSI_SUCCESS) {
                                worst[0][oi] = worst[1][oi] = INFINITY;
                                continue;
                            }
                            s = t;
                            memcpy(X, Y, sizeof Y);
                        }
                        /* history-dependent peaks (alpha = 0, or an
                         * element that stays elastic): the half range */
                        ssi_hb_observe(&s, w, X, q, peak, hist);
                        for (el = 0; el < 2; el++) {
                            const double ref = hist[el] ? r.half[el] : r.peak[el];

                            e[0] = e[1] = fmax(e[0], fabs(peak[el] - ref) / ref);
                        }
                        for (j = 0; j < 4; j++) {
                            const double a = hypot(r.qr[j], r.qi[j]);

                            e[0] = fmax(e[0], hypot(q[2 * j] - r.qr[j], q[2 * j + 1] - r.qi[j]) / a);
                            e[1] = fmax(e[1], fabs(hypot(q[2 * j], q[2 * j + 1]) - a) / a);
                        }
                        for (mi = 0; mi < NM; mi++) {
                            worst[mi][oi] = fmax(worst[mi][oi], e[mi]);
                            all[mi][oi] = fmax(all[mi][oi], e[mi]);
                            if (w >= 0.5)
                                above[mi][oi] = fmax(above[mi][oi], e[mi]);
                        }
                    }
                }
                npts[cs] = points;
                for (mi = 0; mi < NM; mi++)
                    for (oi = 0; oi < NH; oi++)
                        rows[mi][cs][oi] = worst[mi][oi];
                cs++;
            }
    for (mi = 0; mi < NM; mi++) {
        printf(mi == 0 ? "Complex first harmonics and true peaks:\n\n"
                       : "\nAmplitudes of the first harmonics (A1..A4) and true peaks:\n\n");
        print_header();
        for (cs = 0; cs < 12; cs++) {
            printf("| %g | %g | %g | %d |", alphas[cs / 4], hs[cs / 2 % 2], chis[cs % 2], npts[cs]);
            for (oi = 0; oi < NH; oi++)
                printf(" %.2e |", rows[mi][cs][oi]);
            printf("\n");
        }
        printf("| all | | | |");
        for (oi = 0; oi < NH; oi++)
            printf(" %.2e |", all[mi][oi]);
        printf("\n| Omega >= 0.5 | | | |");
        for (oi = 0; oi < NH; oi++)
            printf(" %.2e |", above[mi][oi]);
        printf("\n");
    }
    printf("\nThe auto tail (H = 15) took the tail at %d of %d points.\n", nauto, nall);
    free(buf);
    free(tbuf);
    return 0;
}
