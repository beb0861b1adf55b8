/*
 * ssi host: `ssi solve --model NAME` and `ssi peak --model NAME` for any
 * declared model (declared_cli.h): the named outputs at one Omega, by KB
 * or harmonic balance, and the peak ductility of every element.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "declared_cli.h"
#include "hb_commands.h"
#include "hb_point.h"
#include "options.h"
#include "output.h"
#include "spectrum.h"

/* The harmonic-balance rows of `ssi solve --harmonics H` from the KB
 * solution z (status kb_st). */
static int solve_hb(const ssi_dmodel *m, const ssi_real *p, const ssi_dm_args *a, int kb_st,
                    const ssi_real *z)
{
    ssi_hb_host w;
    ssi_hb_point r;
    ssi_out ho;
    int st = kb_st;

    /* opened first: an unwritable FILE fails before any output */
    if (a->hout != NULL && ssi_out_open(&ho, a->hout) != 0)
        return SSI_EXIT_FAILURE;
    if (ssi_hb_host_alloc(&w) != 0) {
        ssi_opt_error("solve: out of memory for the harmonic-balance workspace");
        if (a->hout != NULL)
            ssi_out_abort(&ho);
        return SSI_EXIT_NOCONV;
    }
    w.tail = a->tail;
    ssi_hb_point_start(&r, m, (int)a->harmonics, a->odd, a->omega, st);
    r.tail = a->tail;
    if (st == SSI_SUCCESS)
        st = ssi_hb_point_solve(&w, m, p, a->omega, z, (int)a->harmonics, a->odd, &r);
    ssi_hb_host_free(&w);
    ssi_hb_csv_header(stdout, m, a->tail);
    ssi_hb_csv_row(stdout, &r);
    if (st != SSI_SUCCESS) {
        /* no harmonics of an unsolved point: FILE stays as it was */
        if (a->hout != NULL)
            ssi_out_abort(&ho);
        ssi_opt_error("solve: %s: harmonic balance with H = %ld %s: %s", ssi_status_name(st),
                      a->harmonics, kb_st == SSI_SUCCESS ? "did not converge" : "has no KB start",
                      ssi_strerror(st));
        return SSI_EXIT_NOCONV;
    }
    if (ssi_hb_point_unsettled(&r))
        ssi_hb_warn_unsettled("solve", 1, 1);
    if (r.top > SSI_HB_TOP_WARN)
        ssi_opt_error("solve: warning: the top harmonic is %.3g of the first (above %g): "
                      "raise --harmonics", r.top, SSI_HB_TOP_WARN);
    else if (r.top_peak > SSI_HB_TOP_WARN)
        ssi_opt_error("solve: warning: an element's top harmonics are %.3g of its half range "
                      "(top_peak, above %g): its true peak is truncated; raise --harmonics",
                      r.top_peak, SSI_HB_TOP_WARN);
    if (a->hout != NULL) {
        ssi_hb_csv_harmonics(ho.fp, &r);
        if (ssi_out_commit(&ho) != 0)
            return SSI_EXIT_FAILURE;
    }
    return SSI_EXIT_OK;
}

int ssi_dm_cmd_solve(const char *name, int argc, char **argv)
{
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    double in[SSI_DM_NIN_MAX], omega, reached;
    ssi_dm_args a = {"solve", 0, 0.0, 0.0, 0.0, 1, 0, NULL, NULL, NULL, 0};
    ssi_real p[SSI_DM_NP_MAX], z[SSI_NZ_MAX], out[SSI_DM_NOUT_MAX];
    int rc, bad = 0, halvings = 0, i, st;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    rc = ssi_dm_cli_parse_args(m, argc, argv, &a, in);
    if (rc >= 0)
        return rc;
    omega = a.omega;
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        ssi_opt_error("solve: the inputs of model %s give a non-finite model constant "
                      "(an extreme combination of in-range inputs)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    st = ssi_solve_continuation(&m->base, p, omega, z, &reached, &halvings);
    if (a.harmonics > 1)
        return solve_hb(m, p, &a, st, z);
    if (st == SSI_SUCCESS) {
        ssi_dm_outputs(m, z, p, out);
        for (i = 0; i < m->nout; ++i)
            if (!isfinite(out[i]))
                st = SSI_ENONFINITE;
    }
    fputs("omega", stdout);
    for (i = 0; i < m->nout; ++i)
        printf(",%s", m->outputs[i].name);
    puts(",status");
    ssi_csv_num(stdout, omega);
    for (i = 0; i < m->nout; ++i) {
        fputc(',', stdout);
        if (st == SSI_SUCCESS)
            ssi_csv_num(stdout, out[i]);
    }
    printf(",%s\n", ssi_status_name(st));
    if (st == SSI_SUCCESS)
        return SSI_EXIT_OK;
    if (isnan(reached))
        ssi_opt_error("solve: %s: no point solved: %s", ssi_status_name(st), ssi_strerror(st));
    else
        ssi_opt_error("solve: %s: continuation stalled at omega=%.10g after %d step halvings: %s",
                      ssi_status_name(st), reached, halvings, ssi_strerror(st));
    return SSI_EXIT_NOCONV;
}

void ssi_dm_peak_header(FILE *fp, const ssi_dmodel *m, int H, int tail)
{
    int e;

    for (e = 0; e < m->base.ne; e++)
        fprintf(fp, "%smu%d,omega_mu%d", e ? "," : "", e + 1, e + 1);
    fputs(H > 1 ? (tail ? ",top_harmonic,top_peak,hb_failed,tail_unsettled,status\n"
                        : ",top_harmonic,top_peak,hb_failed,status\n")
                 : ",status\n",
          fp);
}

int ssi_dm_peak_row(FILE *fp, const ssi_dmodel *m, const ssi_real *p, const ssi_spec_opts *so,
                    int H, int odd, int tail, int *truncated)
{
    ssi_peak pk;
    ssi_peak_hb ph;
    int rc, e, ok, hb_failed = 0, unsettled = 0;
    double top = NAN, tpk = NAN;

    if (H > 1) {
        /* the true peaks of the HB orbits (hb_commands.h) */
        rc = ssi_peak_hb_ductility(&m->base, p, m, p, so, H, odd, tail, &ph);
        hb_failed = ph.hb_failures;
        unsettled = ph.tail_unsettled;
        memset(&pk, 0, sizeof pk);
        for (e = 0; e < m->base.ne; e++) {
            pk.mu[e] = ph.mu[e];
            pk.omega[e] = ph.omega[e];
            top = e ? fmax(top, ph.top[e]) : ph.top[e];
            tpk = e ? fmax(tpk, ph.top_peak[e]) : ph.top_peak[e];
        }
    } else {
        rc = ssi_peak_ductility(&m->base, p, so, &pk);
    }
    ok = rc == SSI_SUCCESS;
    for (e = 0; ok && e < m->base.ne; e++)
        ok = isfinite(pk.mu[e]) && isfinite(pk.omega[e]);
    for (e = 0; e < m->base.ne; e++) {
        if (e)
            fputc(',', fp);
        if (ok)
            ssi_csv_num(fp, pk.mu[e]);
        fputc(',', fp);
        if (ok)
            ssi_csv_num(fp, pk.omega[e]);
    }
    if (H > 1) {
        fputc(',', fp);
        if (ok && isfinite(top))
            ssi_csv_num(fp, top);
        fputc(',', fp);
        if (ok && isfinite(tpk))
            ssi_csv_num(fp, tpk);
        fputc(',', fp);
        if (ok)
            fprintf(fp, "%d", hb_failed);
        if (tail) {
            fputc(',', fp);
            if (ok)
                fprintf(fp, "%d", unsettled);
        }
    }
    if (rc == SSI_SUCCESS && !ok)
        rc = SSI_ENONFINITE;
    fprintf(fp, ",%s\n", ssi_status_name(rc));
    if (truncated != NULL)
        *truncated = ok && ssi_hb_truncated(top, tpk);
    return rc;
}

int ssi_dm_cmd_peak(const char *name, int argc, char **argv)
{
    const ssi_dmodel *m = ssi_dm_cli_find(name);
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    ssi_spec_opts so;
    ssi_dm_args a;
    int rc, bad = 0, trunc = 0;

    if (m == NULL)
        return SSI_EXIT_USAGE;
    ssi_spec_opts_default(&so);
    memset(&a, 0, sizeof a);
    a.harmonics = 1;
    a.cmd = "peak";
    a.range = 1;
    a.omega = 0.0;
    a.omin = so.omega_min;
    a.omax = so.omega_max;
    a.x = NULL;
    rc = ssi_dm_cli_parse_args(m, argc, argv, &a, in);
    if (rc >= 0)
        return rc;
    if (m->base.ne < 1 || m->base.ne > SSI_PEAK_NE_MAX) {
        ssi_opt_error("peak: model %s has %d elements; peak handles 1 to %d", m->base.name,
                      m->base.ne, SSI_PEAK_NE_MAX);
        return SSI_EXIT_USAGE;
    }
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS) {
        ssi_opt_error("peak: the inputs of model %s give a non-finite model constant "
                      "(an extreme combination of in-range inputs)", m->base.name);
        return SSI_EXIT_USAGE;
    }
    so.omega_min = a.omin;
    so.omega_max = a.omax;
    ssi_dm_peak_header(stdout, m, (int)a.harmonics, a.tail);
    rc = ssi_dm_peak_row(stdout, m, p, &so, (int)a.harmonics, a.odd, a.tail, &trunc);
    if (trunc)
        ssi_hb_warn_truncation("peak", 1, 1, "rows");
    if (rc == SSI_SUCCESS)
        return SSI_EXIT_OK;
    ssi_opt_error("peak: %s: %s", ssi_status_name(rc), ssi_strerror(rc));
    return SSI_EXIT_NOCONV;
}
