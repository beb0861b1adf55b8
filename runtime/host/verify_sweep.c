/*
 * ssi host: the verification rows of a built-in variant (verify_sweep.h).
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <string.h>

#include "options.h"
#include "output.h"
#include "verify_sweep.h"

double ssi_vgrid_value(const ssi_vgrid *g, long k)
{
    if (g->n == 1 || k == g->n - 1)
        return g->b;
    return (g->a * (double)(g->n - 1 - k) + g->b * (double)k) / (double)(g->n - 1);
}

void ssi_verify_put(FILE *fp, double x)
{
    fputc(',', fp);
    ssi_csv_num(fp, x);
}

double ssi_verify_relerr(double x, double th)
{
    return (x - th) / th;
}

const char *ssi_verify_kb_status(int st)
{
    switch (st) {
    case SSI_ESINGULAR:  return "kb_singular";
    case SSI_EMAXITER:   return "kb_no_convergence";
    case SSI_ENOPROG:    return "kb_no_progress";
    case SSI_ENONFINITE: return "kb_nonfinite";
    case SSI_EBADPARAM:  return "kb_bad_param";
    case SSI_EBADMODEL:  return "kb_bad_model";
    default:             return "kb_error";
    }
}

int ssi_verify_hb(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p, int H, int odd,
                  double omega, int kb_st, const ssi_real *z, ssi_hb_point *r)
{
    ssi_hb_point_start(r, m, H, odd, omega, kb_st);
    r->tail = w->tail;
    if (kb_st != SSI_SUCCESS)
        return kb_st;
    return ssi_hb_point_solve(w, m, p, omega, z, H, odd, r);
}

void ssi_verify_put_hb_tail(FILE *fp, const ssi_hb_point *r)
{
    const int ok = r->status == SSI_SUCCESS;

    ssi_verify_put(fp, ok ? r->top : NAN);
    ssi_verify_put(fp, ok ? r->top_peak : NAN);
    fprintf(fp, ",%s,%s", !ok || r->stable < 0 ? "undetermined" : r->stable ? "stable" : "unstable",
            ssi_status_name(r->status));
}

void ssi_verify_header(FILE *fp, int H, int tail)
{
    if (H > 1)
        fprintf(fp, "omega,A1_kb,A1_hb,A1_th,err_A1,err_A1_hb,A2_kb,A2_hb,A2_th,err_A2,err_A2_hb,"
                    "A3_kb,A3_hb,A3_th,err_A3,err_A3_hb,A4_kb,A4_hb,A4_th,err_A4,err_A4_hb,"
                    "mu1_hb,mu1_th,err_mu1,err_mu1_hb,mu2_hb,mu2_th,err_mu2,err_mu2_hb,"
                    "half1_th,err_half1,half2_th,err_half2,mean1_hb,mean1_th,mean2_hb,mean2_th,"
                    "top_harmonic,top_peak,hb_stable,hb_status,cycles,kb_jump,status%s\n",
                tail ? ",hb_tail" : "");
    else
        fputs("omega,A1_kb,A1_th,err_A1,A2_kb,A2_th,err_A2,A3_kb,A3_th,err_A3,"
              "A4_kb,A4_th,err_A4,mu1_th,err_mu1,mu2_th,err_mu2,half1_th,"
              "err_half1,half2_th,err_half2,mean1_th,"
              "mean2_th,cycles,kb_jump,status\n", fp);
}

/* A1..A4 of the declared model dm: its outputs of those names (the first
 * harmonics, as KB's).  0, or -1 after one line. */
static int hb_columns(const ssi_dmodel *dm, int *hidx)
{
    static const char *const an[4] = {"A1", "A2", "A3", "A4"};
    int i, j;

    for (j = 0; j < 4; ++j) {
        hidx[j] = -1;
        for (i = 0; i < dm->nout; ++i)
            if (strcmp(dm->outputs[i].name, an[j]) == 0)
                hidx[j] = i;
    }
    if (dm->base.ne != 2) {
        ssi_opt_error("verify: --harmonics: the declared model %s has %d elements, not 2",
                      dm->base.name, dm->base.ne);
        return -1;
    }
    return 0;
}

long ssi_verify_rows(FILE *fp, const char *key, const ssi_verify_case *v, const ssi_vgrid *g)
{
    const int hb = v->H > 1;
    ssi_hb_host hw;
    ssi_th_kb kb;
    int kb_st, hidx[4], j;
    long k, failures = 0;

    if (hb && hb_columns(v->dm, hidx) != 0)
        return -1;
    if (hb && ssi_hb_host_alloc(&hw) != 0) {
        ssi_opt_error("verify: out of memory for the harmonic-balance workspace");
        return -1;
    }
    if (hb)
        hw.tail = v->tail;
    kb_st = ssi_th_kb_start(&kb, v->m, v->p,
                            g->a < SSI_VERIFY_OMEGA_START ? g->a : SSI_VERIFY_OMEGA_START);
    for (k = 0; k < g->n; ++k) {
        const double omega = ssi_vgrid_value(g, k);
        ssi_th_result r;
        ssi_real resp[6];
        double A[4] = {NAN, NAN, NAN, NAN}, Ah[4] = {NAN, NAN, NAN, NAN};
        ssi_hb_point h;
        int jumped = 0, th_ok, hb_ok = 0;
        const char *status;

        memset(&h, 0, sizeof h);
        /* After a KB failure the sweep cannot go on from a solution: the
         * remaining points keep that status (and start from rest). */
        if (kb_st == SSI_SUCCESS)
            kb_st = ssi_th_kb_advance(&kb, omega, &jumped);
        if (kb_st == SSI_SUCCESS) {
            ssi_response(kb.m, kb.p, kb.z, resp);
            A[0] = (double)resp[0];
            A[1] = (double)resp[2];
            A[2] = (double)resp[4];
            A[3] = (double)resp[5];
        }
        ssi_th_verify_point(v->m, v->p, omega, kb_st == SSI_SUCCESS ? kb.z : NULL,
                            kb_st == SSI_SUCCESS ? v->start : SSI_TH_START_REST, v->o, &r);
        /* A run that stopped without a steady state still has its last
         * cycles; failures of the integration itself have no values. */
        th_ok = r.status == SSI_TH_OK || r.status == SSI_TH_NOSTEADY;
        status = kb_st != SSI_SUCCESS ? ssi_verify_kb_status(kb_st) : ssi_th_status_name(r.status);
        if (kb_st != SSI_SUCCESS || r.status != SSI_TH_OK)
            ++failures;
        if (hb) {
            hb_ok = ssi_verify_hb(&hw, v->dm, v->dp, v->H, v->odd, omega, kb_st, kb.z, &h) ==
                    SSI_SUCCESS;
            if (!hb_ok && kb_st == SSI_SUCCESS && r.status == SSI_TH_OK)
                ++failures;
            for (j = 0; hb_ok && j < 4; ++j)
                Ah[j] = hidx[j] >= 0 ? h.out[hidx[j]] : NAN;
        }

        fputs(key, fp);
        ssi_csv_num(fp, omega);
        for (j = 0; j < 4; ++j) {
            double th = th_ok ? r.amp[j] : NAN;
            ssi_verify_put(fp, A[j]);
            if (hb)
                ssi_verify_put(fp, Ah[j]);
            ssi_verify_put(fp, th);
            ssi_verify_put(fp, ssi_verify_relerr(A[j], th));
            if (hb)
                ssi_verify_put(fp, ssi_verify_relerr(Ah[j], th));
        }
        for (j = 0; j < 2; ++j) {
            double th = th_ok ? r.peak[j] : NAN, mh = hb_ok ? h.mu[j] : NAN;
            if (hb)
                ssi_verify_put(fp, mh);
            ssi_verify_put(fp, th);
            ssi_verify_put(fp, ssi_verify_relerr(A[2 + j], th));
            /* a history-dependent peak is not compared (left empty) */
            if (hb)
                ssi_verify_put(fp, hb_ok && h.history[j] ? NAN : ssi_verify_relerr(mh, th));
        }
        for (j = 0; j < 2; ++j) {
            double th = th_ok ? r.half[j] : NAN;
            ssi_verify_put(fp, th);
            ssi_verify_put(fp, ssi_verify_relerr(A[2 + j], th));
        }
        for (j = 0; j < 2; ++j) {
            if (hb)
                ssi_verify_put(fp, hb_ok ? h.mean[j] : NAN);
            ssi_verify_put(fp, th_ok ? r.mean[j] : NAN);
        }
        if (hb)
            ssi_verify_put_hb_tail(fp, &h);
        fprintf(fp, ",%d,%d,%s", r.cycles, jumped, status);
        if (hb)
            ssi_hb_csv_tail(fp, &h);
        fputc('\n', fp);
        if (ferror(fp))
            break;
    }
    if (hb)
        ssi_hb_host_free(&hw);
    return failures;
}
