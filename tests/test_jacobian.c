/*
 * test_jacobian: the generated J = dF/dz and dF/dOmega of every model's
 * production residual against central finite differences of F, at random
 * points, at points on both sides of the yield kinks A3 = 1 and A4 = 1, and
 * with ebar = 0, for alpha in {0, 0.1, 0.5, 1}.
 */
#include "testutil.h"

#define NRANDOM 60   /* random points per (model, alpha)                    */
#define NKINK 12     /* points per side per kink (A3, A4) per (model, alpha) */
#define KINK_DIST 1e-6

/*
 * Steps and tolerance.  The describing functions of the bilinear element
 * have a kink at A = 1: S(A) has a jump in slope there and C''(A) ~ (A-1)^-1/2,
 * so a difference that straddles A = 1 is meaningless.  Away from a kink
 * (distance d = min|A3-1|,|A4-1| >= 1e-3) the step is h = 1e-6 max(1,|z_j|);
 * near one it is h = 1e-8 max(1,|z_j|), and in both cases it is cut to d/20
 * if needed so that even the 2h difference below stays on one side (changing
 * z_j by h moves A3, A4 by at most h).
 * The error of the central difference D(h) is round-off plus truncation:
 *  - round-off <= c eps T / h, T = 1 + max|F| + max|J| sum|z_j| bounding the
 *    terms whose rounding enters F (for d/dOmega, + Omega max|dF/dOmega|);
 *    c = 64 is a generous count of ulps;
 *  - truncation = k h^2 + O(h^4), and D(2h) - D(h) = 3 k h^2, so
 *    4 |D(2h) - D(h)| bounds it with margin (it also absorbs the round-off
 *    of D(2h)).
 * tol = 64 eps T / h + 4 |D(2h) - D(h)|.  Near the kink (h = 1e-8) that is
 * ~1e-6 T, away from it ~1e-8 T, while a wrong derivative term is O(T).
 * The test reports the worst ratio |J - D(h)| / tol (must be <= 1).
 */
#define HREL_FAR 1e-6
#define HREL_NEAR 1e-8
#define ROUND_ULPS 64.0

static const ssi_model *g_m;
static const ssi_real *g_p;

static void resid(double w, const double *z, double *f)
{
    g_m->residual(w, z, g_p, f, NULL, NULL);
}

static int check_point(const ssi_model *m, const ssi_inputs *in, const double *p,
                       double w, const double *z, int kind, tu_worst *wz,
                       tu_worst *ww, tu_worst *wabs)
{
    const int n = m->nz;
    double f[SSI_NZ_MAX], f2[SSI_NZ_MAX], f3[SSI_NZ_MAX];
    double jac[SSI_NZ_MAX * SSI_NZ_MAX], dfw[SSI_NZ_MAX];
    double fp[SSI_NZ_MAX], fm[SSI_NZ_MAX], fp2[SSI_NZ_MAX], fm2[SSI_NZ_MAX];
    double zz[SSI_NZ_MAX];
    double a3 = tu_a3(z), a4 = tu_a4(z);
    double dist = fmin(fabs(a3 - 1.0), fabs(a4 - 1.0));
    double hrel = dist >= 1e-3 ? HREL_FAR : HREL_NEAR;
    double t, sumz = 0.0;
    int i, j, bad = 0;
    static const char *const kinds[] = {"random", "A3 kink", "A4 kink"};

    g_m = m;
    g_p = p;
    for (i = 0; i < n * n; ++i)
        jac[i] = NAN;
    for (i = 0; i < n; ++i)
        dfw[i] = f[i] = NAN;
    m->residual(w, z, p, f, jac, dfw);
    /* nullable outputs must not change F */
    m->residual(w, z, p, f2, NULL, NULL);
    m->residual(w, z, p, f3, jac, NULL);
    for (i = 0; i < n; ++i)
        if (!(f2[i] == f[i]) || !(f3[i] == f[i])) {
            printf("FAIL %s: F[%d] depends on which outputs are requested\n",
                   m->name, i);
            ++bad;
        }
    m->residual(w, z, p, f, jac, dfw);

    for (i = 0; i < n; ++i)
        sumz += fabs(z[i]);
    t = 1.0 + tu_maxabs(n, f) + tu_maxabs(n * n, jac) * sumz;

    /* d/dz_j */
    for (j = 0; j < n; ++j) {
        double h = hrel * fmax(1.0, fabs(z[j]));
        if (2.0 * h > dist / 10.0)
            h = dist / 20.0;
        memcpy(zz, z, (size_t)n * sizeof zz[0]);
        zz[j] = z[j] + h;
        resid(w, zz, fp);
        zz[j] = z[j] - h;
        resid(w, zz, fm);
        zz[j] = z[j] + 2.0 * h;
        resid(w, zz, fp2);
        zz[j] = z[j] - 2.0 * h;
        resid(w, zz, fm2);
        for (i = 0; i < n; ++i) {
            double d1 = (fp[i] - fm[i]) / (2.0 * h);
            double d2 = (fp2[i] - fm2[i]) / (4.0 * h);
            double tol = ROUND_ULPS * DBL_EPSILON * t / h + 4.0 * fabs(d2 - d1);
            double err = fabs(jac[i * n + j] - d1);
            double ratio = err / tol;
            tu_worst_update(wz, ratio,
                            "%s alpha=%.2g ebar=%.3g W=%.6g dF%d/dz%d: J=%.15g "
                            "FD=%.15g err=%.3g tol=%.3g (A3=%.10g A4=%.10g h=%.2g)",
                            m->name, in->alpha, in->ebar, w, i + 1, j + 1,
                            jac[i * n + j], d1, err, tol, a3, a4, h);
            tu_worst_update(&wabs[kind], err / t, "%s %s", m->name, kinds[kind]);
            if (!tu_ok(ratio, 1.0))
                ++bad;
        }
    }

    /* d/dOmega: F is smooth in Omega (the kinks are in z only).  The terms
     * that vary with Omega are at least as large as Omega |dF/dOmega| (they
     * are polynomial in Omega, or sigma's resonances), which enters the
     * round-off bound: near a sharp soil mode it dominates T. */
    {
        double h = HREL_FAR * w;
        double tw = t + w * tu_maxabs(n, dfw);
        double wp[SSI_NZ_MAX], wm[SSI_NZ_MAX], wp2[SSI_NZ_MAX], wm2[SSI_NZ_MAX];
        resid(w + h, z, wp);
        resid(w - h, z, wm);
        resid(w + 2.0 * h, z, wp2);
        resid(w - 2.0 * h, z, wm2);
        for (i = 0; i < n; ++i) {
            double d1 = (wp[i] - wm[i]) / (2.0 * h);
            double d2 = (wp2[i] - wm2[i]) / (4.0 * h);
            double tol = ROUND_ULPS * DBL_EPSILON * tw / h + 4.0 * fabs(d2 - d1);
            double err = fabs(dfw[i] - d1);
            double ratio = err / tol;
            tu_worst_update(ww, ratio,
                            "%s alpha=%.2g ebar=%.3g W=%.6g dF%d/dW: an=%.15g "
                            "FD=%.15g err=%.3g tol=%.3g",
                            m->name, in->alpha, in->ebar, w, i + 1, dfw[i], d1,
                            err, tol);
            if (!tu_ok(ratio, 1.0))
                ++bad;
        }
    }
    return bad;
}

int main(void)
{
    const ssi_model *models[3];
    static const double alphas[4] = {0.0, 0.1, 0.5, 1.0};
    int failures = 0, im, ia;
    tu_rng rng;
    tu_worst wz, ww, wabs[3];

    gsl_set_error_handler_off();
    models[0] = &ssi_model_paper;
    models[1] = &ssi_model_rotary;
    models[2] = &ssi_model_rigid;
    tu_seed(&rng, UINT64_C(77001));
    tu_worst_init(&wz);
    tu_worst_init(&ww);
    for (im = 0; im < 3; ++im)
        tu_worst_init(&wabs[im]);

    for (im = 0; im < 3; ++im) {
        const ssi_model *m = models[im];
        int nbad = 0, npoints = 0, nkink[2] = {0, 0};
        if (m->nz != 4 || m->residual == NULL) {
            printf("FAIL %s: nz = %d, residual %s\n", m->name, m->nz,
                   m->residual ? "set" : "NULL");
            ++failures;
            continue;
        }
        for (ia = 0; ia < 4; ++ia) {
            int k;
            for (k = 0; k < NRANDOM + 4 * NKINK; ++k) {
                ssi_inputs in;
                ssi_real p[SSI_NP];
                double z[4], w, a1, a2, f1, f2;
                int kind = k < NRANDOM ? 0 : (k < NRANDOM + 2 * NKINK ? 1 : 2);
                int rc;

                tu_random_inputs(&rng, &in);
                in.alpha = alphas[ia];
                in.zeta_x = tu_uniform(&rng, 0.01, 0.2);
                in.zeta_theta = tu_uniform(&rng, 0.01, 0.2);
                in.ga = tu_uniform(&rng, 0.2, 3.0);
                if (k % 3 == 0)
                    in.ebar = 0.0; /* symmetric building: eta = 0 */
                w = tu_uniform(&rng, 0.05, 3.0);
                rc = ssi_constants(m, &in, p);
                if (rc != SSI_SUCCESS) {
                    printf("FAIL %s: ssi_constants: %s\n", m->name, ssi_strerror(rc));
                    ++nbad;
                    continue;
                }
                for (;;) {
                    a1 = tu_uniform(&rng, 0.0, 5.0);
                    a2 = tu_uniform(&rng, 0.0, 5.0);
                    f1 = tu_uniform(&rng, -SSI_PI, SSI_PI);
                    f2 = tu_uniform(&rng, -SSI_PI, SSI_PI);
                    z[0] = a1 * cos(f1);
                    z[1] = a1 * sin(f1);
                    z[2] = a2 * cos(f2);
                    z[3] = a2 * sin(f2);
                    if (kind != 0) {
                        /* rescale z so that A3 (or A4) = 1 +/- 1e-6 */
                        int above = (k % 2) == 0;
                        double target = above ? 1.0 + KINK_DIST : 1.0 - KINK_DIST;
                        double a = kind == 1 ? tu_a3(z) : tu_a4(z);
                        int j;
                        if (a < 1e-3)
                            continue;
                        for (j = 0; j < 4; ++j)
                            z[j] *= target / a;
                        a = kind == 1 ? tu_a3(z) : tu_a4(z);
                        if (fabs(fabs(a - 1.0) - KINK_DIST) > 1e-9)
                            continue;
                        ++nkink[kind - 1];
                    }
                    /* keep every point at least 5e-7 from both kinks */
                    if (fabs(tu_a3(z) - 1.0) >= 5e-7 && fabs(tu_a4(z) - 1.0) >= 5e-7)
                        break;
                    if (kind != 0)
                        --nkink[kind - 1];
                }
                nbad += check_point(m, &in, p, w, z, kind, &wz, &ww, wabs);
                ++npoints;
            }
        }
        printf("%-6s: %d points (%d at A3 = 1 +/- 1e-6, %d at A4 = 1 +/- 1e-6), "
               "%d failed checks\n", m->name, npoints, nkink[0], nkink[1], nbad);
        failures += nbad;
    }
    printf("dF/dz    : worst |J - FD| / tol = %.3g (must be <= 1) at %s\n", wz.err,
           wz.where);
    printf("dF/dOmega: worst |dF/dW - FD| / tol = %.3g (must be <= 1) at %s\n",
           ww.err, ww.where);
    printf("worst |J - FD| / T: random points %.3g, A3 kink %.3g, A4 kink %.3g "
           "(T = 1 + max|F| + max|J| sum|z|)\n",
           wabs[0].err, wabs[1].err, wabs[2].err);
    return tu_finish("test_jacobian", failures);
}
