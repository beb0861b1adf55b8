/*
 * test_cont_fold: pseudo-arclength continuation through the generic API on
 * the generated Duffing model (ssi_model_duffing), which folds: both folds
 * detected and located against their closed form, the three branches
 * traced with the right stability, every point cross-checked by HYBRD; and
 * a run that leaves through omega-min (from the upper branch between the
 * folds) ends exactly there.
 */
#include <stdint.h>

#include <gsl/gsl_poly.h>

#include "slowflow.h"
#include "spectest.h"

/*
 * Closed form.  With q = A^2 and kappa = 3 gamma/4 the first-harmonic
 * frequency response is G(q, W) = q [u^2 + (2 zeta W)^2] - F^2 = 0,
 * u = 1 + kappa q - W^2.  The curve turns in W where dG/dq = 0:
 *   u^2 + 4 zeta^2 W^2 + 2 kappa q u = 0  (= det J of the residual).
 * Subtracting from G/q gives u = -F^2/(2 kappa q^2), hence
 *   W^2 = 1 + kappa q + F^2/(2 kappa q^2),                         (a)
 * and substituting back, q is a positive root of the quintic
 *   4 zeta^2 kappa q^5 + 4 zeta^2 q^4 - F^2 q^3 + (2 zeta^2 F^2/kappa) q^2
 *   + F^4/(4 kappa^2) = 0.                                          (b)
 */
#define ZETA 0.05
#define GAMMA 1.0
#define FAMP 0.3
#define WMIN 0.2
#define WMAX 3.0

/*
 * Tolerances.  Continuation accepts max|F| <= ftol = 1e-11 and locates a
 * fold to |dW/ds| <= 1e-11.  Near a fold W - W_f ~ c (s - s_f)^2, so the
 * locator's error in W is ~ (1e-11)^2/c, negligible; the corrector's
 * residual moves W_f by ~ ftol/|dF/dW| ~ 1e-11/0.1 and A by
 * ~ sqrt(ftol/c) only along the (singular) fold direction, i.e. <= ~1e-6
 * for c ~ 1e-1... but the locator pins s, not the residual, so A is set by
 * the located s: |dA/ds| * ds_f ~ 1e-11/c.  TOL_W = 1e-8 and TOL_A = 1e-7
 * leave three orders of margin for the observed ~1e-11.
 */
#define TOL_W 1e-8
#define TOL_A 1e-7
/* Every point must satisfy the closed-form G = 0 relative to F^2. */
#define TOL_G 1e-9
/* HYBRD vs continuation (brief: 1e-9). */
#define TOL_HYBRD 1e-9

static int closed_form_folds(double *wf, double *af, int cap)
{
    const double k = 0.75 * GAMMA, z2 = ZETA * ZETA, F2 = FAMP * FAMP;
    /* gsl_poly: a[0] + a[1] q + ... + a[5] q^5 */
    double a[6] = {F2 * F2 / (4 * k * k), 0.0, 2 * z2 * F2 / k, -F2, 4 * z2,
                   4 * z2 * k};
    double r[10];
    gsl_poly_complex_workspace *w = gsl_poly_complex_workspace_alloc(6);
    int i, it, nf = 0;

    gsl_poly_complex_solve(a, 6, w, r);
    gsl_poly_complex_workspace_free(w);
    for (i = 0; i < 5; i++) {
        double q = r[2 * i], W2;
        if (fabs(r[2 * i + 1]) > 1e-9 * fabs(q) || q <= 0.0)
            continue;
        /* Polish the root by Newton on (b) (two or three steps suffice). */
        for (it = 0; it < 20; it++) {
            double p = a[5], dp = 0.0;
            int j;
            for (j = 4; j >= 0; j--) {
                dp = dp * q + p;
                p = p * q + a[j];
            }
            q -= p / dp;
        }
        W2 = 1.0 + k * q + F2 / (2 * k * q * q); /* (a) */
        if (W2 <= 0.0 || nf >= cap)
            continue;
        wf[nf] = sqrt(W2);
        af[nf] = sqrt(q);
        nf++;
    }
    /* ascending in W */
    if (nf == 2 && wf[0] > wf[1]) {
        double t = wf[0]; wf[0] = wf[1]; wf[1] = t;
        t = af[0]; af[0] = af[1]; af[1] = t;
    }
    return nf;
}

/* HYBRD on the fold system (Re E, Im E, det J) = 0 in (Xr, Xi, W): regular
 * at a simple fold, where the fixed-W problem is singular. */
static int fold_f(const gsl_vector *x, void *params, gsl_vector *f)
{
    const double *p = (const double *)params;
    double z[2] = {gsl_vector_get(x, 0), gsl_vector_get(x, 1)};
    double F[2], J[4];

    ssi_model_duffing.residual(gsl_vector_get(x, 2), z, p, F, J, NULL);
    gsl_vector_set(f, 0, F[0]);
    gsl_vector_set(f, 1, F[1]);
    gsl_vector_set(f, 2, J[0] * J[3] - J[1] * J[2]);
    return GSL_SUCCESS;
}

static double hybrd_fold(const double *p, const ssi_cont_point *start,
                         const ssi_cont_point *pt)
{
    gsl_multiroot_function fn = {fold_f, 3, (void *)(uintptr_t)p};
    gsl_multiroot_fsolver *s =
        gsl_multiroot_fsolver_alloc(gsl_multiroot_fsolver_hybrid, 3);
    gsl_vector *x = gsl_vector_alloc(3);
    double d;
    int it;

    gsl_vector_set(x, 0, start->z[0]);
    gsl_vector_set(x, 1, start->z[1]);
    gsl_vector_set(x, 2, start->omega);
    gsl_multiroot_fsolver_set(s, &fn, x);
    for (it = 0; it < 500; it++) {
        if (gsl_multiroot_test_residual(s->f, 1e-14) == GSL_SUCCESS)
            break;
        if (gsl_multiroot_fsolver_iterate(s) != GSL_SUCCESS)
            break;
    }
    d = fabs(gsl_vector_get(s->x, 0) - pt->z[0]);
    if (!(fabs(gsl_vector_get(s->x, 1) - pt->z[1]) <= d))
        d = fabs(gsl_vector_get(s->x, 1) - pt->z[1]);
    if (!(fabs(gsl_vector_get(s->x, 2) - pt->omega) <= d))
        d = fabs(gsl_vector_get(s->x, 2) - pt->omega);
    gsl_vector_free(x);
    gsl_multiroot_fsolver_free(s);
    return d;
}

#define CAP 4000

int main(void)
{
    static ssi_cont_point pts[CAP];
    const ssi_model *m = &ssi_model_duffing;
    double p[SSI_DUFFING_NP];
    ssi_cont_opts o;
    ssi_cont c;
    double wf[5], af[5], z0[2] = {0.0, 0.0};
    double worst_g = 0.0, worst_h = 0.0;
    sf_stats sfs;
    int nf, n = 0, rc, i, k, nb[3] = {0, 0, 0}, badstab[3] = {0, 0, 0};
    int folds_seen = 0, hybrd_checked = 0;
    st_tally t = {0, 0};

    p[SSI_DUFFING_ZETA] = ZETA;
    p[SSI_DUFFING_GAMMA] = GAMMA;
    p[SSI_DUFFING_F] = FAMP;

    sf_stats_init(&sfs);
    nf = closed_form_folds(wf, af, 5);
    st_check(&t, nf == 2, "closed form: expected 2 folds, got %d", nf);
    if (nf != 2)
        return 1;
    printf("closed form folds: W = %.12f (A = %.12f), W = %.12f (A = %.12f)\n",
           wf[0], af[0], wf[1], af[1]);

    ssi_cont_opts_default(&o);
    o.omega_min = WMIN;
    o.omega_max = WMAX;
    rc = ssi_cont_init(&c, m, p, &o, WMIN, z0, +1, NULL);
    st_check(&t, rc == SSI_SUCCESS, "init: %s", ssi_strerror(rc));
    if (rc != SSI_SUCCESS)
        return 1;
    rc = ssi_cont_run(&c, pts, CAP, &n, NULL, NULL);
    st_check(&t, rc == SSI_SUCCESS && n <= CAP, "run: %s after %d points",
             ssi_strerror(rc), n);
    if (n > CAP)
        n = CAP;
    st_check(&t, pts[n - 1].kind == SSI_CONT_END &&
                     fabs(pts[n - 1].omega - WMAX) < 1e-14,
             "last point is not an END at W = %g (kind %d, W = %.17g)", WMAX,
             pts[n - 1].kind, pts[n - 1].omega);
    printf("points %d, folds %d, rejected attempts %d\n", n, c.pac.nfolds,
           c.pac.nretries);
    st_check(&t, c.pac.nfolds == 2, "expected 2 folds, continuation found %d",
             c.pac.nfolds);

    for (i = 0; i < n; i++) {
        const ssi_cont_point *pt = &pts[i];
        double q = pt->z[0] * pt->z[0] + pt->z[1] * pt->z[1];
        double u = 1.0 + 0.75 * GAMMA * q - pt->omega * pt->omega;
        double G = q * (u * u + 4 * ZETA * ZETA * pt->omega * pt->omega) -
                   FAMP * FAMP;
        double zh[2], fnorm;
        const double *zs;

        if (fabs(G) / (FAMP * FAMP) > worst_g)
            worst_g = fabs(G) / (FAMP * FAMP);
        if (pt->kind == SSI_CONT_FOLD) {
            printf("fold %d: W = %.12f, A = %.12f, |dW/ds| = %.1e, "
                   "stable %d\n", folds_seen, pt->omega, sqrt(q),
                   fabs(pt->t[2]), pt->stable);
            {
                double d = hybrd_fold(p, &pts[i - 1], pt);
                printf("  HYBRD on the fold system differs by %.2e\n", d);
                st_check(&t, d <= TOL_HYBRD,
                         "fold %d: HYBRD (F, det J) differs by %.2e", folds_seen,
                         d);
            }
            folds_seen++;
            continue;
        }
        if (pt->branch >= 0 && pt->branch < 3) {
            /* Hardening: the upper branch (0) folds forward at the higher
             * W, the middle branch (1) runs back to the lower fold, the
             * lower branch (2) continues: stable, unstable, stable. */
            int want = pt->branch == 1 ? 0 : 1;
            nb[pt->branch]++;
            if (pt->stable != want)
                badstab[pt->branch]++;
        }
        /* The core's verdict against the independent slow flow
         * (slowflow.h: finite differences of the residual, GSL). */
        {
            int before = sfs.mismatches;
            sf_check_point(m, p, pt->omega, pt->z, pt->stable, &sfs);
            if (sfs.mismatches > before)
                printf("stability mismatch at W = %.6f: core %d\n",
                       pt->omega, pt->stable);
        }
        /* HYBRD from the previous point's z (the continuation's own start
         * for this step) at this point's W. */
        zs = i > 0 ? pts[i - 1].z : z0;
        if (st_hybrd(m, p, pt->omega, zs, zh, 1e-12, &fnorm) != 0) {
            st_check(&t, 0, "HYBRD did not converge at W = %.10f (|F| %.2e)",
                     pt->omega, fnorm);
            continue;
        }
        hybrd_checked++;
        if (st_maxdiff(2, zh, pt->z) > worst_h)
            worst_h = st_maxdiff(2, zh, pt->z);
        if (st_maxdiff(2, zh, pt->z) > TOL_HYBRD)
            printf("  HYBRD differs by %.2e at W = %.10f (branch %d)\n",
                   st_maxdiff(2, zh, pt->z), pt->omega, pt->branch);
    }

    for (k = 0; k < 2 && k < folds_seen; k++) {
        int j, cnt = 0;
        for (j = 0; j < n; j++)
            if (pts[j].kind == SSI_CONT_FOLD) {
                if (cnt == k) {
                    double A = hypot(pts[j].z[0], pts[j].z[1]);
                    /* Traversal goes up the upper branch first: the first
                     * fold met is the one at the higher W. */
                    int ref = k == 0 ? 1 : 0;
                    st_check(&t, fabs(pts[j].omega - wf[ref]) <= TOL_W,
                             "fold %d at W = %.12f, closed form %.12f", k,
                             pts[j].omega, wf[ref]);
                    st_check(&t, fabs(A - af[ref]) <= TOL_A,
                             "fold %d at A = %.12f, closed form %.12f", k, A,
                             af[ref]);
                    st_check(&t, pts[j].branch == k,
                             "fold %d ends branch %d", k, pts[j].branch);
                }
                cnt++;
            }
    }
    for (k = 0; k < 3; k++) {
        printf("branch %d: %d points, %d with the wrong stability\n", k, nb[k],
               badstab[k]);
        st_check(&t, nb[k] >= 5, "branch %d has only %d points", k, nb[k]);
        st_check(&t, badstab[k] == 0, "branch %d: %d points wrongly flagged",
                 k, badstab[k]);
    }
    printf("worst |G|/F^2 %.2e, worst HYBRD difference %.2e over %d points\n",
           worst_g, worst_h, hybrd_checked);
    st_check(&t, worst_g <= TOL_G, "closed-form residual %.2e > %.0e", worst_g,
             TOL_G);
    st_check(&t, worst_h <= TOL_HYBRD, "HYBRD difference %.2e > %.0e", worst_h,
             TOL_HYBRD);
    st_check(&t, hybrd_checked == n - folds_seen, "HYBRD checked %d of %d",
             hybrd_checked, n - folds_seen);
    printf("slow flow: %d of %d points compared, %d mismatches, "
           "eigenvalues within %.1e kappa|A|\n", sfs.compared, sfs.points,
           sfs.mismatches, sfs.worst_eig);
    st_check(&t, sfs.failed == 0 && sfs.mismatches == 0 &&
                     sfs.compared >= sfs.points * 4 / 5,
             "slow flow: %d mismatches, %d failed, %d of %d compared",
             sfs.mismatches, sfs.failed, sfs.compared, sfs.points);
    st_check(&t, sfs.worst_eig <= SF_TOL,
             "slow-flow eigenvalues differ by %.2e kappa|A|", sfs.worst_eig);

    /* The exit through omega-min: from the upper branch at a W between the
     * two folds, the curve turns at the upper fold and the middle branch
     * runs down past omega-min before it reaches the lower fold, so the
     * run must end there, on the closed-form curve, after one fold. */
    {
        static ssi_cont_point q[CAP];
        const double w0 = 0.5 * (wf[0] + wf[1]);
        double zu[2] = {0.0, 0.0}, best = INFINITY, G, qq, u;
        int nq = 0, j, nfq = 0;

        for (j = 0; j < n; j++)
            if (pts[j].branch == 0 && pts[j].kind != SSI_CONT_FOLD &&
                fabs(pts[j].omega - w0) < best) {
                best = fabs(pts[j].omega - w0);
                zu[0] = pts[j].z[0];
                zu[1] = pts[j].z[1];
            }
        o.omega_min = w0;
        rc = ssi_cont_init(&c, m, p, &o, w0, zu, +1, NULL);
        st_check(&t, rc == SSI_SUCCESS, "init at W = %.6f: %s", w0, ssi_strerror(rc));
        rc = rc == SSI_SUCCESS ? ssi_cont_run(&c, q, CAP, &nq, NULL, NULL) : rc;
        if (nq > CAP)
            nq = CAP;
        /* the start is the upper branch's (the first run's point nearest
         * w0 is within one step of it), above the middle branch */
        st_check(&t, nq > 0 && fabs(hypot(q[0].z[0], q[0].z[1]) - hypot(zu[0], zu[1])) <
                                   1e-2 * hypot(zu[0], zu[1]) && q[0].stable == 1,
                 "start at W = %.6f not on the upper branch (A = %.6f, upper %.6f)", w0,
                 nq > 0 ? hypot(q[0].z[0], q[0].z[1]) : NAN, hypot(zu[0], zu[1]));
        for (j = 0; j < nq; j++)
            nfq += q[j].kind == SSI_CONT_FOLD;
        qq = nq > 0 ? q[nq - 1].z[0] * q[nq - 1].z[0] + q[nq - 1].z[1] * q[nq - 1].z[1] : 0.0;
        u = nq > 0 ? 1.0 + 0.75 * GAMMA * qq - q[nq - 1].omega * q[nq - 1].omega : 0.0;
        G = nq > 0 ? qq * (u * u + 4 * ZETA * ZETA * q[nq - 1].omega * q[nq - 1].omega) -
                         FAMP * FAMP
                   : INFINITY;
        printf("from W = %.6f on the upper branch: %d points, %d fold, end at W = %.15f "
               "(stable %d), |G|/F^2 %.1e\n", w0, nq, nfq,
               nq > 0 ? q[nq - 1].omega : NAN, nq > 0 ? q[nq - 1].stable : -9,
               fabs(G) / (FAMP * FAMP));
        st_check(&t, rc == SSI_SUCCESS && nq > 1 && q[nq - 1].kind == SSI_CONT_END &&
                         fabs(q[nq - 1].omega - w0) < 1e-14,
                 "exit through omega-min: kind %d at W = %.17g (omega-min %.17g)",
                 nq > 0 ? q[nq - 1].kind : -1, nq > 0 ? q[nq - 1].omega : NAN, w0);
        st_check(&t, nfq == 1 && fabs(G) / (FAMP * FAMP) <= TOL_G && q[nq - 1].stable == 0,
                 "exit through omega-min: %d folds, |G|/F^2 %.2e, stable %d (the middle "
                 "branch is unstable)", nfq, fabs(G) / (FAMP * FAMP), q[nq - 1].stable);
    }

    printf("test_cont_fold: %s (%d checks, %d failed)\n",
           t.failures ? "FAIL" : "PASS", t.checks, t.failures);
    return t.failures ? 1 : 0;
}
