/*
 * verify_hb_floquet: the Floquet multipliers of harmonic-balance orbits
 * (runtime/host/hb_floquet.h) against the growth or decay of perturbed
 * time histories.  At each point the time history runs from the KB start
 * to its steady state; from that state and from states perturbed in each
 * coordinate (the ODE state and every element's plastic offset) it runs
 * two more periods, and the differences give the monodromy by finite
 * differences of the nonlinear integration, an independent path (return
 * mapping, no event schedule, no matrix exponentials).  Its eigenvalues
 * must match the multipliers; the verdict must be "stable" where the time
 * history settled on the orbit.  The building has no unstable orbit in the
 * documented parameter box (docs/folds.md), so the unstable verdict is
 * checked on a damping made negative in the same system.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_eigen.h>
#include <gsl/gsl_matrix.h>

#include "hb_floquet.h"
#include "ssi_declared.h"
#include "timehistory.h"

static int cmp_desc(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;

    return (x < y) - (x > y);
}

/* Moduli of the eigenvalues of the finite-difference monodromy, descending. */
static int fd_monodromy(const ssi_th_sys *sys, double w, const ssi_th_result *steady,
                        double *mods)
{
    const int ny = sys->ny, ne = sys->ne, n = ny + ne;
    ssi_th_opts o;
    ssi_th_init in;
    ssi_th_result r0, r1;
    gsl_matrix *Phi = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_vector_complex *ev = gsl_vector_complex_alloc((size_t)n);
    gsl_eigen_nonsymm_workspace *ws = gsl_eigen_nonsymm_alloc((size_t)n);
    int j, k;

    ssi_th_opts_default(&o);
    /* the integrator runs at least two cycles: the map over two periods
     * has the squared multipliers */
    o.min_cycles = o.max_cycles = 2;
    o.avg_cycles = 1;
    o.rtol = 1e-12;
    o.atol = 1e-14;
    memset(&in, 0, sizeof in);
    memcpy(in.x, steady->x, sizeof(double) * (size_t)ny);
    memcpy(in.xp, steady->xp, sizeof(double) * (size_t)ne);
    ssi_th_run_sys(sys, w, &o, &in, &r0);
    for (j = 0; j < n; j++) {
        /* The step balances the O(h) error of the non-smooth flow against
         * the integrator's noise, rtol/h, which a near-defective cluster of
         * multipliers (alpha = 0.1, chi = 5, Omega = 0.6: 0.205, 0.205,
         * 0.196) amplifies like its square root.  Worst difference over the
         * 12 points, measured: 0.013 at h = 1e-4, 0.021 at 1e-5, 0.051 at
         * 1e-6, 0.6 at 1e-8. */
        double h = 1e-4 * fmax(1.0, j < ny ? fabs(in.x[j]) : 1.0);
        ssi_th_init p = in;

        if (j < ny)
            p.x[j] += h;
        else
            p.xp[j - ny] += h;
        ssi_th_run_sys(sys, w, &o, &p, &r1);
        for (k = 0; k < ny; k++)
            gsl_matrix_set(Phi, (size_t)k, (size_t)j, (r1.x[k] - r0.x[k]) / h);
        for (k = 0; k < ne; k++)
            gsl_matrix_set(Phi, (size_t)(ny + k), (size_t)j, (r1.xp[k] - r0.xp[k]) / h);
    }
    gsl_eigen_nonsymm(Phi, ev, ws);
    for (k = 0; k < n; k++)
        mods[k] = sqrt(gsl_complex_abs(gsl_vector_complex_get(ev, (size_t)k)));
    qsort(mods, (size_t)n, sizeof *mods, cmp_desc);
    gsl_matrix_free(Phi);
    gsl_vector_complex_free(ev);
    gsl_eigen_nonsymm_free(ws);
    return n;
}

int main(void)
{
    static const double chis[] = {100.0, 5.0}, ws[] = {0.6, 1.0, 1.6};
    static const double alphas[] = {0.1, 0.0};
    const ssi_dmodel *dm = ssi_dm_find("paper");
    const ssi_model *lm = ssi_models[0];
    long len = ssi_hb_buf_len(dm, 31);
    ssi_real *buf = malloc(sizeof *buf * (size_t)len);
    int failures = 0, points = 0, ci, wi, ai, k;
    double worst = 0.0;

    if (!buf || !dm)
        return 1;
    for (ai = 0; ai < 2; ai++)
        for (ci = 0; ci < 2; ci++) {
            ssi_inputs in;
            ssi_real lp[SSI_NP], p[SSI_DM_NP_MAX];
            double din[SSI_DM_NIN_MAX];
            ssi_th_kb kb;
            ssi_th_sys sys;
            ssi_th_opts o;
            int bad;

            ssi_inputs_default(&in);
            in.chi = chis[ci];
            in.alpha = alphas[ai];
            ssi_dm_defaults(dm, din);
            din[ssi_dm_input_index(dm, "chi")] = chis[ci];
            din[ssi_dm_input_index(dm, "alpha")] = alphas[ai];
            ssi_th_opts_default(&o);
            if (ssi_constants(lm, &in, lp) != SSI_SUCCESS ||
                ssi_dm_constants(dm, din, p, &bad) != SSI_SUCCESS ||
                ssi_th_sys_variant(lm, lp, &sys) != SSI_TH_OK ||
                ssi_th_kb_start(&kb, lm, lp, 0.05) != SSI_SUCCESS)
                return 1;
            for (wi = 0; wi < 3; wi++) {
                const double w = ws[wi];
                ssi_real X[SSI_HB_NS_MAX * SSI_HB_NC(31)];
                ssi_th_result r;
                ssi_floquet fl;
                ssi_hb s;
                double fd[SSI_FLQ_N_MAX], e = 0.0;
                int n, st;

                if (ssi_th_kb_advance(&kb, w, NULL) != SSI_SUCCESS)
                    return 1;
                ssi_th_verify_point(lm, lp, w, kb.z, SSI_TH_START_KB, &o, &r);
                if (r.status != SSI_TH_OK) {
                    printf("skip alpha=%g chi=%g W=%g: no periodic time history\n", alphas[ai],
                           chis[ci], w);
                    continue;
                }
                ssi_hb_init(&s, dm, p, 31, 0, buf, len);
                ssi_hb_from_kb(&s, kb.z, X);
                st = ssi_hb_solve(&s, w, X, 1e-11, 60);
                if (st == SSI_SUCCESS)
                    st = ssi_hb_floquet(&sys, &s, w, X, &fl);
                if (st != SSI_SUCCESS) {
                    printf("FAIL alpha=%g chi=%g W=%g: %s\n", alphas[ai], chis[ci], w,
                           ssi_status_name(st));
                    failures++;
                    continue;
                }
                points++;
                n = fd_monodromy(&sys, w, &r, fd);
                /* the largest three moduli.  Two errors meet here: H = 31
                 * places the events to ~1e-3 of a period at low Omega, and
                 * the finite differences of the non-smooth flow err by up
                 * to 1e-2 at alpha = 0 (its neutral multipliers come out as
                 * 1.010 and 0.998).  Measured: 1e-4 for alpha = 0.1 on stiff
                 * soil, 1.3e-2 at worst;
                 * a wrong piece matrix or saltation gives errors of order
                 * the multipliers themselves. */
                for (k = 0; k < 3 && k < n; k++)
                    e = fmax(e, fabs(fd[k] - hypot(fl.mr[k], fl.mi[k])));
                worst = fmax(worst, e);
                printf("alpha=%g chi=%-3g W=%.2f: |mu| %.6f %.6f %.6f (FD %.6f %.6f %.6f), "
                       "neutral %d, rho %.6f, %s, %d pieces\n", alphas[ai], chis[ci], w,
                       hypot(fl.mr[0], fl.mi[0]), hypot(fl.mr[1], fl.mi[1]),
                       hypot(fl.mr[2], fl.mi[2]), fd[0], fd[1], fd[2], fl.nneutral, fl.rho,
                       fl.stable == 1 ? "stable" : fl.stable == 0 ? "unstable" : "undetermined",
                       fl.npieces);
                if (!(e <= 0.05) || fl.stable != 1) {
                    printf("FAIL: multipliers against the perturbed time histories or verdict\n");
                    failures++;
                }
                /* negative damping in the same system: the orbit's
                 * perturbations must grow, and the verdict must say so */
                if (wi == 1 && ai == 0) {
                    ssi_th_sys neg = sys;
                    int j;

                    for (j = 0; j < neg.ny; j++)
                        neg.A[j * neg.ny + j] += 0.5;
                    if (ssi_hb_floquet(&neg, &s, w, X, &fl) != SSI_SUCCESS || fl.stable != 0) {
                        printf("FAIL: destabilised system not found unstable (rho %.4g)\n", fl.rho);
                        failures++;
                    }
                }
            }
        }
    printf("%d points, worst multiplier difference %.3g (tolerance 0.05), %d failures\n", points,
           worst, failures);
    free(buf);
    return failures || points < 6 ? 1 : 0;
}
