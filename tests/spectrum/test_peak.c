/*
 * test_peak: peak ductility (ssi_peak_ductility, refined along the
 * continuation curve) against the maximum of a dense warm-started Newton
 * grid around the peak, for both elements and several building cases.
 */
#include "spectest.h"
#include "spectrum.h"

/*
 * The dense grid has spacing H = 1e-5 around the coarse argmax; its max
 * under-estimates the true max by <= |A''| H^2/8 ~ 1e4 * 1e-10/8 ~ 1e-7
 * for the sharpest peaks here (zeta 0.05, A ~ 10), so the refined value
 * must agree to TOL_MU = 1e-6 (the brief) and must not be below the grid
 * max by more than rounding (1e-10).  Its Omega must lie within 2 H of the
 * grid argmax.
 */
#define TOL_MU 1e-6
#define H_COARSE 1e-3
#define H_DENSE 1e-5

static double elem(const double *z, int e)
{
    return e == 0 ? hypot(z[0] + z[2], z[1] + z[3])
                  : hypot(z[0] - z[2], z[1] - z[3]);
}

/* Max of A3/A4 over a warm-started sweep [a, b] step h from z (in/out at
 * a). */
static int sweep_max(const ssi_model *m, const double *p, double a, double b,
                     double h, double *z, int e, double *mu, double *wmu)
{
    long k, n = (long)floor((b - a) / h + 0.5);
    double zz[4];
    int j;

    for (j = 0; j < 4; j++)
        zz[j] = z[j];
    *mu = -1.0;
    for (k = 0; k <= n; k++) {
        double w = a + (b - a) * (double)k / (double)n, v;
        if (ssi_newton_solve(m, p, w, zz, 1e-12, 100, NULL) != SSI_SUCCESS)
            return -1;
        v = elem(zz, e);
        if (v > *mu) {
            *mu = v;
            *wmu = w;
        }
    }
    return 0;
}

int main(void)
{
    struct { const ssi_model *m; double alpha, chi, h, ebar, ot; } cs[] = {
        {&ssi_model_paper, 0.1, 100, 4, 0.2, 1.0},
        {&ssi_model_paper, 0.1, 5, 4, 0.2, 1.0},
        {&ssi_model_paper, 0.3, 20, 2, 0.3, 0.8},
        {&ssi_model_paper, 1.0, 100, 1, 0.1, 1.2},
        {&ssi_model_rotary, 0.1, 10, 3, 0.1, 1.0},
    };
    st_tally t = {0, 0};
    size_t c;
    double worst = 0.0;

    for (c = 0; c < sizeof cs / sizeof cs[0]; c++) {
        ssi_inputs in;
        double p[SSI_NP];
        ssi_spec_opts o;
        ssi_peak pk;
        int e, rc;

        ssi_inputs_default(&in);
        in.alpha = cs[c].alpha;
        in.chi = cs[c].chi;
        in.h_ratio = cs[c].h;
        in.ebar = cs[c].ebar;
        in.omega_theta = cs[c].ot;
        ssi_constants(cs[c].m, &in, p);
        ssi_spec_opts_default(&o);
        rc = ssi_peak_ductility(cs[c].m, p, &o, &pk);
        st_check(&t, rc == SSI_SUCCESS, "case %zu: %s", c, ssi_strerror(rc));
        if (rc != SSI_SUCCESS)
            continue;
        for (e = 0; e < 2; e++) {
            double z[4], muc, wc, mud, wd, a, b;
            ssi_linear_guess(cs[c].m, p, 0.05, z);
            if (sweep_max(cs[c].m, p, 0.05, 3.0, H_COARSE, z, e, &muc, &wc)) {
                st_check(&t, 0, "case %zu: coarse sweep failed", c);
                continue;
            }
            /* Dense sweep around the coarse argmax, warm-started by a sweep
             * up to its left end. */
            a = wc - 2 * H_COARSE < 0.05 ? 0.05 : wc - 2 * H_COARSE;
            b = wc + 2 * H_COARSE > 3.0 ? 3.0 : wc + 2 * H_COARSE;
            ssi_linear_guess(cs[c].m, p, 0.05, z);
            if (sweep_max(cs[c].m, p, 0.05, a, H_COARSE / 4, z, e, &mud, &wd) ||
                ssi_newton_solve(cs[c].m, p, a, z, 1e-12, 100, NULL) ||
                sweep_max(cs[c].m, p, a, b, H_DENSE, z, e, &mud, &wd)) {
                st_check(&t, 0, "case %zu: dense sweep failed", c);
                continue;
            }
            printf("%-6s case %zu mu%d: refined %.12f at %.9f (%s), dense "
                   "grid %.12f at %.6f, diff %.2e, folds %d\n",
                   cs[c].m->name, c, e + 1, pk.mu[e], pk.omega[e],
                   pk.at_end[e] ? "range end" : "interior", mud, wd,
                   pk.mu[e] - mud, pk.folds);
            if (fabs(pk.mu[e] - mud) > worst)
                worst = fabs(pk.mu[e] - mud);
            st_check(&t, fabs(pk.mu[e] - mud) <= TOL_MU,
                     "case %zu mu%d: %.12f vs dense %.12f", c, e + 1, pk.mu[e],
                     mud);
            st_check(&t, pk.mu[e] >= mud - 1e-10,
                     "case %zu mu%d: refined below the grid max", c, e + 1);
            st_check(&t, fabs(pk.omega[e] - wd) <= 2 * H_DENSE,
                     "case %zu mu%d: omega %.9f vs dense %.9f", c, e + 1,
                     pk.omega[e], wd);
        }
    }
    printf("worst |mu - dense grid max| %.2e\n", worst);
    printf("test_peak: %s (%d checks, %d failed)\n",
           t.failures ? "FAIL" : "PASS", t.checks, t.failures);
    return t.failures ? 1 : 0;
}
