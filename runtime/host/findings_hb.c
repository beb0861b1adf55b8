/*
 * ssi host: the spectra and peak ductilities of `ssi findings --harmonics H`
 * (findings.h): the paper's findings re-evaluated on the exact periodic
 * steady state of harmonic balance instead of KB's first harmonic.
 */
#include <math.h>
#include <string.h>

#include "findings.h"
#include "hb_commands.h"
#include "variant_model.h"

/* The declared model behind variant m at inputs in; 0 or -1. */
static int declared(const ssi_model *m, const ssi_inputs *in, const ssi_dmodel **dm,
                    ssi_real *dp)
{
    ssi_cli_model mo;
    double din[SSI_DM_NIN_MAX];

    memset(&mo, 0, sizeof mo);
    mo.model = m;
    mo.in = *in;
    if (ssi_variant_declared(&mo, dm, din, dp) != 0 || (*dm)->base.nz != m->nz ||
        (*dm)->base.ne != 2)
        return -1;
    return 0;
}

struct hb_collect {
    ssi_fig_curve *c;
    const ssi_dmodel *dm;
    const ssi_real *dp;
    int H, ia[2], oom;
    ssi_hb_host w;
    ssi_hb_tops top;
    long dropped;
};

/* spectrum.h callback: HB at every converged continuation point. */
static int hb_row(const ssi_spec_row *r, void *user)
{
    struct hb_collect *x = user;
    ssi_fig_curve *c = x->c;
    ssi_real z[SSI_NZ_MAX];
    ssi_hb_point h;
    double a[SSI_Q_COUNT];
    int i, q;

    if (r->status != SSI_SUCCESS) {
        ++c->failures;
        return 0;
    }
    for (i = 0; i < r->nz; i++)
        z[i] = (ssi_real)r->z[i];
    if (ssi_hb_point_peaks(&x->w, x->dm, x->dp, r->omega, z, x->H, 0, &h) != SSI_SUCCESS) {
        ++x->dropped;
        return 0;
    }
    a[SSI_Q_A1] = h.out[x->ia[0]];
    a[SSI_Q_A2] = h.out[x->ia[1]];
    a[SSI_Q_A3] = h.mu[0];
    a[SSI_Q_A4] = h.mu[1];
    for (q = 0; q < SSI_Q_COUNT; ++q)
        if (!isfinite(a[q])) {
            ++c->failures;
            return 0;
        }
    if (ssi_fig_curve_reserve(c, c->n + 1) != 0) {
        x->oom = 1;
        return 1;
    }
    c->omega[c->n] = r->omega;
    c->s[c->n] = r->s;
    for (q = 0; q < SSI_Q_COUNT; ++q)
        c->a[q][c->n] = a[q];
    c->stable[c->n] = -1;
    ++c->n;
    {
        const ssi_hb_tops t = {h.top, h.top_peak};

        ssi_hb_tops_raise(&x->top, t);
    }
    return 0;
}

int ssi_fig_curve_compute_hb(const ssi_model *m, const ssi_inputs *in, double omega_min,
                             double omega_max, int H, ssi_fig_curve *c, ssi_hb_tops *top,
                             long *dropped)
{
    ssi_real p[SSI_NP], dp[SSI_DM_NP_MAX];
    ssi_spec_opts o;
    struct hb_collect x;
    int st, i;

    st = ssi_constants(m, in, p);
    if (st == SSI_SUCCESS && declared(m, in, &x.dm, dp) != 0)
        st = SSI_EBADMODEL;
    if (st != SSI_SUCCESS) {
        c->status = st;
        return st;
    }
    x.ia[0] = x.ia[1] = -1;
    for (i = 0; i < x.dm->nout; i++) {
        if (strcmp(x.dm->outputs[i].name, "A1") == 0)
            x.ia[0] = i;
        if (strcmp(x.dm->outputs[i].name, "A2") == 0)
            x.ia[1] = i;
    }
    if (x.ia[0] < 0 || x.ia[1] < 0 || ssi_hb_host_alloc(&x.w) != 0) {
        c->status = x.ia[0] < 0 || x.ia[1] < 0 ? SSI_EBADMODEL : SSI_FIG_ENOMEM;
        return c->status;
    }
    ssi_spec_opts_default(&o);
    o.omega_min = omega_min;
    o.omega_max = omega_max;
    x.c = c;
    x.dp = dp;
    x.H = H;
    x.oom = 0;
    x.top.harmonic = x.top.peak = 0.0;
    x.dropped = 0;
    st = ssi_spectrum_cont(m, p, &o, NULL, hb_row, &x, NULL);
    ssi_hb_host_free(&x.w);
    if (x.oom)
        st = SSI_FIG_ENOMEM;
    if (st == SSI_SUCCESS && c->failures > 0)
        st = SSI_EMAXITER;
    ssi_hb_tops_raise(top, x.top);
    *dropped += x.dropped;
    c->status = st;
    return st;
}

int ssi_fig_ductility_hb(const ssi_model *m, const ssi_inputs *in, double omega_min,
                         double omega_max, int H, ssi_peak *out, ssi_hb_tops *top,
                         long *dropped)
{
    ssi_real p[SSI_NP], dp[SSI_DM_NP_MAX];
    const ssi_dmodel *dm;
    ssi_spec_opts o;
    ssi_peak_hb ph;
    int st, e;

    memset(out, 0, sizeof *out);
    st = ssi_constants(m, in, p);
    if (st == SSI_SUCCESS && declared(m, in, &dm, dp) != 0)
        st = SSI_EBADMODEL;
    if (st != SSI_SUCCESS) {
        out->status = st;
        return st;
    }
    ssi_spec_opts_default(&o);
    o.omega_min = omega_min;
    o.omega_max = omega_max;
    st = ssi_peak_hb_ductility(m, p, dm, dp, &o, H, 0, 0, &ph);
    out->ne = 2;
    for (e = 0; e < 2; e++) {
        out->mu[e] = ph.mu[e];
        out->omega[e] = ph.omega[e];
        out->at_end[e] = ph.at_end[e];
        out->stable[e] = -1;
        if (st == SSI_SUCCESS) {
            const ssi_hb_tops t = {ph.top[e], ph.top_peak[e]};

            ssi_hb_tops_raise(top, t);
        }
    }
    *dropped += ph.hb_failures;
    out->points = ph.points;
    if (st == SSI_SUCCESS && !(isfinite(out->mu[0]) && isfinite(out->mu[1]) &&
                               isfinite(out->omega[0]) && isfinite(out->omega[1])))
        st = SSI_ENONFINITE;
    out->status = st;
    return st;
}
