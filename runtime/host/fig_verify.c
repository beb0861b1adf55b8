/*
 * ssi host: KB, HB(H) and time-history overlays of the documented
 * verification cases (fig_verify.h).  The rows are `ssi verify
 * --harmonics H`'s (verify_sweep.h), behind the columns curve,label.
 */
#define _POSIX_C_SOURCE 200809L

#include <stdio.h>
#include <string.h>

#include "fig_verify.h"
#include "hb_commands.h"
#include "options.h"
#include "output.h"
#include "verify_sweep.h"

/* Columns of a row: curve, label, then ssi_verify_header's with H > 1:
 * omega, and per amplitude X_kb, X_hb, X_th, err_X, err_X_hb. */
#define COL_OMEGA 3
#define COL_A1_KB 4
#define COL_STRIDE 5

static const double alphas[3] = {1.0, 0.1, 0.0};
static const double heights[2] = {4.0, 1.0};
static const double chis[2] = {100.0, 5.0};

/* One case into panel id; its failed points are counted, not fatal. */
static int verify_case(ssi_plot *pl, const char *id, const char *title, const ssi_model *m,
                       const ssi_inputs *in, const ssi_figures_opts *o, ssi_figures_stats *st)
{
    static const char *const an[4] = {"A_1", "A_2", "A_3", "A_4"};
    ssi_cli_model mo;
    ssi_th_opts to;
    ssi_verify_case vc;
    ssi_vgrid g = {SSI_FIG_VERIFY_OMEGA_MIN, SSI_FIG_VERIFY_OMEGA_MAX, 0};
    ssi_plot_line l[12];
    ssi_real dp[SSI_DM_NP_MAX];
    const ssi_dmodel *dm;
    ssi_out out;
    char cap[512];
    long failed;
    int j, k;

    memset(&mo, 0, sizeof mo);
    mo.model = m;
    mo.in = *in;
    g.n = o->verify_points;
    if (ssi_constants(m, in, mo.p) != SSI_SUCCESS ||
        ssi_hb_variant_model("figures", &mo, &dm, dp) != 0 || ssi_plot_csv(pl, id, &out) != 0) {
        ssi_plot_fail(pl);
        return -1;
    }
    ssi_th_opts_default(&to);
    vc.m = m;
    vc.p = mo.p;
    vc.o = &to;
    vc.start = SSI_TH_START_KB;
    vc.H = o->harmonics;
    vc.odd = 0;
    vc.dm = dm;
    vc.dp = dp;
    vc.tail = 0;
    fputs("curve,label,", out.fp);
    ssi_verify_header(out.fp, vc.H, 0);
    failed = ssi_verify_rows(out.fp, "0,case,", &vc, &g);
    if (failed < 0 || ssi_out_commit(&out) != 0) {
        if (failed < 0)
            ssi_out_abort(&out);
        ssi_plot_fail(pl);
        return -1;
    }
    st->spectra++;
    st->points += g.n;
    st->failures += failed;
    if (failed > 0 && !o->quiet)
        fprintf(stderr, "ssi: figures: %s: %ld of %ld points without KB, HB or steady "
                        "state (status column)\n", id, failed, g.n);
    for (j = 0; j < 4; j++)
        for (k = 0; k < 3; k++) {
            ssi_plot_line *x = &l[3 * j + k];
            memset(x, 0, sizeof *x);
            x->col_x = COL_OMEGA;
            x->col_y = COL_A1_KB + COL_STRIDE * j + k;
            x->color = j;
            x->dash = k == 1 ? 1 : 0;
            x->points = k == 2 ? SSI_PLOT_POINTS : SSI_PLOT_LINES;
            snprintf(x->key, sizeof x->key, "%s %s", an[j],
                     k == 0 ? "KB" : k == 1 ? "HB" : "time history");
        }
    snprintf(cap, sizeof cap, "%s: A<sub>1</sub>..A<sub>4</sub> of KB (solid), HB with H = %d "
                              "(dashed) and the time history (points).", title, o->harmonics);
    return ssi_plot_panel(pl, id, NULL, title, "Ω = ω/ω_x", "first-harmonic amplitude / δ_y",
                          SSI_FIG_VERIFY_OMEGA_MIN, SSI_FIG_VERIFY_OMEGA_MAX, l, 12, cap);
}

int ssi_fig_verify(ssi_plot *pl, const ssi_model *m, const ssi_inputs *base,
                   const ssi_figures_opts *o, ssi_figures_stats *st)
{
    char cap[1024], id[64], title[160];
    int a, h, c;

    snprintf(cap, sizeof cap,
             "The twelve cases of docs/verification.md (&alpha; = 1, 0.1, 0; h<sub>1</sub>/R "
             "= 4, 1; &chi; = 100, 5; the other inputs as above): KB, harmonic balance with "
             "H = %d and the steady-state time history started from KB, at %d frequencies "
             "from %g to %g (the rows of <code>ssi verify --harmonics %d</code>, errors "
             "included).  Where the elements yield HB follows the time history and KB "
             "does not; docs/verification.md gives HB's error against H.",
             o->harmonics, o->verify_points, SSI_FIG_VERIFY_OMEGA_MIN,
             SSI_FIG_VERIFY_OMEGA_MAX, o->harmonics);
    snprintf(title, sizeof title, "Verification: KB, HB(%d) and the time history",
             o->harmonics);
    ssi_plot_group(pl, title, cap);
    for (a = 0; a < 3; a++)
        for (h = 0; h < 2; h++)
            for (c = 0; c < 2; c++) {
                ssi_inputs in = *base;

                if (ssi_plot_failed(pl))
                    return -1;
                in.alpha = alphas[a];
                in.h_ratio = heights[h];
                in.chi = chis[c];
                snprintf(id, sizeof id, "verification-hb%d-a%g-%s-%s", o->harmonics, alphas[a],
                         h ? "short" : "tall", c ? "soft" : "stiff");
                snprintf(title, sizeof title, "α = %g, %s (h_1/R = %g), %s soil (χ = %g)",
                         alphas[a], h ? "short" : "tall", heights[h], c ? "soft" : "stiff",
                         chis[c]);
                if (verify_case(pl, id, title, m, &in, o, st) != 0)
                    return -1;
            }
    return 0;
}
