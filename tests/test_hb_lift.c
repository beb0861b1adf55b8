/*
 * The coarse start of ssi_hb_solve_kb (runtime/core/hb_newton.c) for every
 * declared model, at its defaults and random inputs, at random yielding
 * frequencies: its first residual at H = 15 lifts the element pieces of
 * the order-7 solution (ssi_hb_residual_lifted, no event search).  Lifted
 * against a fresh ssi_hb_residual at the same state, R and the Jacobian
 * assembled from the lifted pieces against J of the fresh evaluation; and
 * ssi_hb_solve_kb against ssi_hb_solve from the same padded start.
 * Adding a model file adds its cases.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "full_system.h"
#include "hb_internal.h"
#include "ssi_declared.h"
#include "ssi_hb.h"
#include "testutil.h"

#define NS SSI_HB_NS_MAX
#define NMAX (NS * SSI_HB_NC(SSI_HB_H_MAX))
#define H_FINE 15

static int failures, cases, lifted;
static double worst_r, worst_j, worst_x;
static tu_rng rng_ = {0x11f7};
static ssi_real *buf;
static long buflen;
static ssi_real R1[NMAX], R2[NMAX], J1[NMAX * NMAX], J2[NMAX * NMAX];

static double maxdiff(long n, const ssi_real *a, const ssi_real *b)
{
    double m = 0.0;
    long i;

    for (i = 0; i < n; i++)
        m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

static void fail(const char *model, const char *at, const char *what)
{
    failures++;
    fprintf(stderr, "FAIL %s (%s): %s\n", model, at, what);
}

static void check_point(const ssi_dmodel *m, const ssi_real *p, double w, const char *where)
{
    ssi_real z[2 * NS], X[NMAX], Y[NMAX], Z[NMAX];
    int kh[SSI_HB_NE_MAX] = {0}, e, j, mm, it, any = 0;
    const int ncl = SSI_HB_NC(SSI_HB_COARSE_H), nch = SSI_HB_NC(H_FINE);
    char at[160];
    ssi_hb s;
    long n;

    snprintf(at, sizeof at, "%s, omega %.4g", where, w);
    if (ssi_dm_elastic_guess(m, p, w, z) != SSI_SUCCESS ||
        ssi_newton_solve(&m->base, p, w, z, 1e-14, 60, &it) != SSI_SUCCESS)
        return;
    /* the coarse solve as ssi_hb_solve_kb runs it */
    if (ssi_hb_init(&s, m, p, SSI_HB_COARSE_H, 0, buf, buflen) != SSI_SUCCESS) {
        fail(m->base.name, at, "ssi_hb_init");
        return;
    }
    ssi_hb_from_kb(&s, z, X);
    if (ssi_hb_solve(&s, w, X, SSI_HB_COARSE_TOL, 60) != SSI_SUCCESS)
        return;
    for (e = 0; e < m->base.ne; e++) {
        kh[e] = s.kept[e].H;
        any |= s.info[e].yielding;
    }
    if (!any)
        return;
    cases++;
    for (j = 0; j < m->ns; j++)
        for (mm = 0; mm < nch; mm++)
            Y[j * nch + mm] = mm < ncl ? X[j * ncl + mm] : 0.0;
    memcpy(Z, Y, sizeof Y);
    /* lifted: the coarse pieces carried over the re-binding to H */
    if (ssi_hb_init(&s, m, p, H_FINE, 0, buf, buflen) != SSI_SUCCESS) {
        fail(m->base.name, at, "ssi_hb_init at H");
        return;
    }
    for (e = 0; e < m->base.ne; e++)
        s.kept[e].H = kh[e];
    if (ssi_hb_residual_lifted(&s, w, Y, R1) != SSI_SUCCESS ||
        ssi_hb_jacobian_last(&s, J1, 0) != SSI_SUCCESS) {
        fail(m->base.name, at, "lifted residual or its Jacobian");
        return;
    }
    for (e = 0; e < m->base.ne; e++)
        if (s.kept[e].H == H_FINE && kh[e] == SSI_HB_COARSE_H)
            lifted++;
    n = s.n;
    /* fresh: every event located again at H */
    if (ssi_hb_residual(&s, w, Y, R2, J2, 0) != SSI_SUCCESS) {
        fail(m->base.name, at, "fresh residual");
        return;
    }
    /* The same force integrals over the same pieces; the event angles of
     * the two searches agree to their Halley tolerance (1e-9, in practice
     * to rounding) and the force is continuous at each event, so R and J
     * differ at rounding (measured below 1e-13 relative). */
    {
        const double er = maxdiff(n, R1, R2) / (1.0 + tu_maxabs((int)n, R2));
        const double ej = maxdiff(n * n, J1, J2) / (1.0 + tu_maxabs((int)(n * n), J2));

        worst_r = fmax(worst_r, er);
        worst_j = fmax(worst_j, ej);
        if (!(er <= 1e-11))
            fail(m->base.name, at, "lifted R against a fresh evaluation");
        if (!(ej <= 1e-11))
            fail(m->base.name, at, "J from lifted pieces against a fresh evaluation");
    }
    /* the whole start: ssi_hb_solve_kb against ssi_hb_solve from the
     * padded coarse solution (its start without the lifting) */
    if (ssi_hb_init(&s, m, p, H_FINE, 0, buf, buflen) != SSI_SUCCESS ||
        ssi_hb_solve_kb(&s, w, z, X, 1e-11, 60) != SSI_SUCCESS ||
        ssi_hb_init(&s, m, p, H_FINE, 0, buf, buflen) != SSI_SUCCESS ||
        ssi_hb_solve(&s, w, Z, 1e-11, 60) != SSI_SUCCESS) {
        fail(m->base.name, at, "ssi_hb_solve_kb or ssi_hb_solve");
        return;
    }
    {
        const double ex = maxdiff((long)m->ns * nch, X, Z) / tu_maxabs(m->ns * nch, Z);

        worst_x = fmax(worst_x, ex);
        /* two Newton solves to 1e-11 of a well-conditioned point */
        if (!(ex <= 1e-8))
            fail(m->base.name, at, "ssi_hb_solve_kb against ssi_hb_solve");
    }
}

int main(void)
{
    int k, i, r;

    buflen = SSI_HB_BUF_LEN((long)NS, (long)SSI_HB_NE_MAX, (long)SSI_DM_NSIGMA_MAX,
                            (long)SSI_HB_H_MAX);
    buf = malloc(sizeof *buf * (size_t)buflen);
    if (!buf)
        return 1;
    for (k = 0; k < ssi_dmodel_count; k++) {
        const ssi_dmodel *m = ssi_dmodels[k];
        double in[SSI_DM_NIN_MAX];
        ssi_real p[SSI_DM_NP_MAX];
        char where[64];
        int bad;

        if (m->ns > NS || m->base.ne > SSI_HB_NE_MAX)
            continue;
        for (r = 0; r < 3; r++) {
            if (r == 0)
                ssi_dm_defaults(m, in);
            else
                fs_random_inputs(&rng_, m, in);
            if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS)
                continue;
            snprintf(where, sizeof where, r == 0 ? "defaults" : "random %d", r);
            for (i = 0; i < 4; i++)
                check_point(m, p, tu_uniform(&rng_, 0.2, 1.6), where);
        }
    }
    if (lifted == 0) {
        failures++;
        fprintf(stderr, "FAIL no element's pieces were lifted\n");
    }
    printf("lifted start: %d yielding points, %d elements lifted; worst R %.2e, J %.2e "
           "(tol 1e-11), solve_kb vs solve %.2e (tol 1e-8)\n",
           cases, lifted, worst_r, worst_j, worst_x);
    free(buf);
    if (failures)
        printf("%d failure(s)\n", failures);
    return failures != 0;
}
