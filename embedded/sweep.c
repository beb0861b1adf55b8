/*
 * ssi embedded: the response-spectrum sweep of sweep.h.  Natural-parameter
 * continuation in Omega: each point is a Newton solve warm-started from the
 * last converged one, with sub-stepping when a step is too long.
 */
#include "sweep.h"
#include "ssi_continuation.h"

/*
 * Newton tolerances on max|F_i| (docs/embedded.md, "Tolerances").  The
 * residual's terms near resonance are O(1..10), so its round-off floor is a
 * few hundred ulps of 1: float 2e-6 stays above it without leaning on the
 * stall test of ssi_newton_test (which lets 3e-7 and 1e-7 converge too),
 * while 2e-5 would cost accuracy (2.8e-4 measured); in double 1e-12 is
 * ~1e3 above the floor.  Quadratic convergence means the solve
 * that meets ftol has driven the error in z close to the floor, which is
 * what the host/target comparison needs.
 */
#ifndef SSI_EMB_FTOL   /* -DSSI_EMB_FTOL=... for the tolerance study */
#ifdef SSI_SINGLE
#define SSI_EMB_FTOL SSI_C(2e-6)
#else
#define SSI_EMB_FTOL SSI_C(1e-12)
#endif
#endif

void ssi_emb_sweep_default(ssi_emb_sweep *sw)
{
    sw->omega_min = SSI_C(0.05);
    sw->omega_max = SSI_C(3.0);
    sw->npts = 120;
    sw->ftol = SSI_EMB_FTOL;
    sw->max_iter = 50;
    sw->max_halvings = 8;
    sw->omegas = 0;
}

static void copy4(ssi_real *dst, const ssi_real *src)
{
    int i;

    for (i = 0; i < 4; i++)
        dst[i] = src[i];
}

/* Advance z from omega0 (converged) to omega1 in n equal warm-started
 * sub-steps; z is only updated when every sub-step converged. */
static int substeps(const ssi_model *m, const ssi_real *p,
                    const ssi_emb_sweep *sw, ssi_real omega0, ssi_real omega1,
                    int n, ssi_real *z, int *iters)
{
    ssi_real zt[4];
    int j, it, rc = SSI_SUCCESS;

    copy4(zt, z);
    for (j = 1; j <= n; j++) {
        ssi_real w = j == n ? omega1
                            : omega0 + (omega1 - omega0) * (ssi_real)j /
                                           (ssi_real)n;
        it = 0;
        rc = ssi_newton_solve(m, p, w, zt, sw->ftol, sw->max_iter, &it);
        *iters += it;
        if (rc != SSI_SUCCESS)
            return rc;
    }
    copy4(z, zt);
    return rc;
}

int ssi_emb_sweep_run(const ssi_model *m, const ssi_real *p,
                      const ssi_emb_sweep *sw, ssi_emb_point_fn fn, void *ctx)
{
    ssi_emb_point pt;
    ssi_real z[4], zgood[4], wgood;
    int k, h, rc, nfail = 0, have_good;

    if (m == 0 || p == 0 || sw == 0 || fn == 0 || m->nz != 4 ||
        sw->npts < 2 || !(sw->omega_min > SSI_C(0.0)) ||
        !(sw->omega_max > sw->omega_min) || !(sw->ftol > SSI_C(0.0)) ||
        sw->max_iter < 1 || sw->max_halvings < 0)
        return -1;

    wgood = sw->omegas != 0 ? (ssi_real)sw->omegas[0] : sw->omega_min;
    rc = ssi_linear_guess(m, p, wgood, zgood);
    have_good = rc == SSI_SUCCESS;
    for (k = 0; k < sw->npts; k++) {
        pt.index = k;
        if (sw->omegas != 0)
            pt.omega = (ssi_real)sw->omegas[k];
        else if (k == sw->npts - 1)
            pt.omega = sw->omega_max;
        else
            pt.omega = sw->omega_min + (sw->omega_max - sw->omega_min) *
                                           (ssi_real)k /
                                           (ssi_real)(sw->npts - 1);
        pt.iters = 0;
        if (!have_good) {
            /* No converged point yet: restart from the linear solution. */
            rc = ssi_linear_guess(m, p, pt.omega, zgood);
            wgood = pt.omega;
            have_good = rc == SSI_SUCCESS;
        }
        if (have_good) {
            copy4(z, zgood);
            rc = SSI_EMAXITER;
            for (h = 0; h <= sw->max_halvings && rc != SSI_SUCCESS; h++)
                rc = substeps(m, p, sw, wgood, pt.omega, 1 << h, z,
                              &pt.iters);
        }
        pt.status = rc;
        if (rc == SSI_SUCCESS) {
            copy4(zgood, z);
            wgood = pt.omega;
            ssi_response(m, p, z, pt.resp);
        } else {
            for (h = 0; h < 6; h++)
                pt.resp[h] = SSI_C(0.0);
            nfail++;
        }
        fn(&pt, ctx);
    }
    return nfail;
}

struct cont_ctx {
    const ssi_model *m;
    const ssi_real *p;
    ssi_emb_point_fn fn;
    void *ctx;
    int count;
};

static int cont_point(const ssi_cont_point *cp, void *user)
{
    struct cont_ctx *cc = (struct cont_ctx *)user;
    ssi_emb_point pt;

    pt.index = cc->count++;
    pt.omega = cp->omega;
    ssi_response(cc->m, cc->p, cp->z, pt.resp);
    pt.status = SSI_SUCCESS;
    pt.iters = cp->iters;
    cc->fn(&pt, cc->ctx);
    return 0;
}

int ssi_emb_cont_run(const ssi_model *m, const ssi_real *p, int max_points,
                     ssi_emb_point_fn fn, void *ctx, int *npoints)
{
    struct cont_ctx cc;
    ssi_cont cs;
    ssi_cont_opts o;
    ssi_cont_point first;
    ssi_real z[4];
    int rc;

    if (npoints != 0)
        *npoints = 0;
    if (m == 0 || p == 0 || fn == 0 || max_points < 1 || m->nz != 4)
        return SSI_EBADPARAM;
    ssi_cont_opts_default(&o);
    o.max_points = max_points;
    cc.m = m;
    cc.p = p;
    cc.fn = fn;
    cc.ctx = ctx;
    cc.count = 0;
    rc = ssi_linear_guess(m, p, o.omega_min, z);
    if (rc == SSI_SUCCESS)
        rc = ssi_cont_init(&cs, m, p, &o, o.omega_min, z, 1, &first);
    if (rc == SSI_SUCCESS)
        rc = ssi_cont_run(&cs, 0, 0, 0, cont_point, &cc);
    if (npoints != 0)
        *npoints = cc.count;
    return rc;
}
