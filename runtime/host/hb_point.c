/*
 * ssi host: one harmonic-balance point of a declared model (hb_point.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "dm_timedomain.h"
#include "hb_point.h"
#include "options.h"

/* Newton tolerance of the harmonic equations: the KB solver's (units of the
 * yield force; ssi_hb_solve also stops at the rounding level). */
#define SSI_HB_FTOL 1e-10
#define SSI_HB_MAX_ITER 60

void ssi_hb_point_start(ssi_hb_point *r, const ssi_dmodel *m, int H, int odd, double omega,
                        int status)
{
    memset(r, 0, sizeof *r);
    r->m = m;
    r->H = H;
    r->K = H;
    r->odd = odd;
    r->omega = omega;
    r->status = status;
    r->stable = -1;
    r->rho = NAN;
}

int ssi_hb_host_alloc(ssi_hb_host *w)
{
    w->len = SSI_HB_BUF_LEN((long)SSI_HB_NS_MAX, (long)SSI_HB_NE_MAX,
                            (long)SSI_DM_NSIGMA_MAX, (long)SSI_HB_H_MAX);
    w->buf = malloc((size_t)w->len * sizeof *w->buf);
    w->tbuf = malloc((size_t)w->len * sizeof *w->tbuf);
    w->td = malloc(sizeof *w->td);
    w->tail = 0;
    if (w->buf == NULL || w->tbuf == NULL || w->td == NULL) {
        ssi_hb_host_free(w);
        return -1;
    }
    return 0;
}

void ssi_hb_host_free(ssi_hb_host *w)
{
    free(w->buf);
    free(w->tbuf);
    free(w->td);
    w->buf = NULL;
    w->tbuf = NULL;
    w->td = NULL;
}

/* Solve at order H from X (in/out, layout of order Hfrom), re-laid out. */
static int solve_order(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                       double omega, int H, int odd, ssi_real *X, int Hfrom)
{
    ssi_real Y[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];
    int st, j, mm, nc = SSI_HB_NC(H), ncf = SSI_HB_NC(Hfrom);

    st = ssi_hb_init(&w->s, m, p, H, odd, w->buf, w->len);
    if (st != SSI_SUCCESS)
        return st;
    for (j = 0; j < m->ns; j++)
        for (mm = 0; mm < nc; mm++)
            Y[j * nc + mm] = mm < ncf ? X[j * ncf + mm] : 0.0;
    st = ssi_hb_solve(&w->s, omega, Y, SSI_HB_FTOL, SSI_HB_MAX_ITER);
    memcpy(X, Y, sizeof(ssi_real) * (size_t)(m->ns * nc));
    return st;
}

void ssi_hb_point_tail(ssi_hb_host *w, const ssi_real *p, ssi_hb_point *r)
{
    const ssi_dmodel *m = r->m;
    ssi_real Y[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)]; /* on the stack: one host per thread */
    const int K = SSI_HB_TAIL_K(r->H);
    ssi_hb t;

    r->tail_tried = 1;
    if (ssi_hb_init(&t, m, p, K, r->odd, w->tbuf, w->len) != SSI_SUCCESS ||
        ssi_hb_tail_solve(&w->s, &t, (ssi_real)r->omega, r->X, Y, SSI_HB_FTOL,
                          SSI_HB_MAX_ITER) != SSI_SUCCESS)
        return;
    if (t.tail_newton) {
        /* the order-K equations were solved, with their own gauge
         * (r->rnorm: ssi_hb_point_finish) */
        r->ngauge = t.ngauge;
    } else {
        t.rnorm = w->s.rnorm;
        t.ngauge = w->s.ngauge;
    }
    w->s = t;
    memcpy(r->X, Y, sizeof(ssi_real) * (size_t)(m->ns * SSI_HB_NC(K)));
    r->K = K;
}

int ssi_hb_state_truncated(const ssi_hb *s, const ssi_real *X)
{
    double top_peak = 0.0;
    int e;

    for (e = 0; e < s->m->base.ne; e++)
        top_peak = fmax(top_peak, (double)ssi_hb_element_top(s, X, e));
    return ssi_hb_truncated((double)ssi_hb_top_harmonic(s, X), top_peak);
}

int ssi_hb_tail_wanted(int mode, const ssi_hb *s, const ssi_real *X)
{
    if (mode == SSI_HB_TAIL_NONE || s->H < 2 || s->H >= SSI_HB_H_MAX)
        return 0;
    if (mode == SSI_HB_TAIL_ALL)
        return 1;
    return ssi_hb_state_truncated(s, X);
}

void ssi_hb_point_tail_if(ssi_hb_host *w, const ssi_real *p, ssi_hb_point *r)
{
    if (ssi_hb_tail_wanted(w->tail, &w->s, r->X))
        ssi_hb_point_tail(w, p, r);
}

static int point_solve(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                       double omega, const ssi_real *z_kb, int H, int odd,
                       ssi_hb_point *r, int floquet)
{
    static const int ladder[] = {3, 7, 15, 31};
    int st, k, Hprev;

    ssi_hb_point_start(r, m, H, odd, omega, SSI_SUCCESS);
    r->tail = w->tail;
    st = ssi_hb_init(&w->s, m, p, H, odd, w->buf, w->len);
    if (st == SSI_SUCCESS) {
        /* from KB through the coarse order (docs/harmonic-balance.md, "The
         * Newton solve") */
        st = ssi_hb_solve_kb(&w->s, omega, z_kb, r->X, SSI_HB_FTOL, SSI_HB_MAX_ITER);
    }
    if (st != SSI_SUCCESS && st != SSI_EBADPARAM && st != SSI_EBADMODEL) {
        /* the order ladder: each order starts from the last one's solution */
        ssi_hb_init(&w->s, m, p, 1, odd, w->buf, w->len);
        ssi_hb_from_kb(&w->s, z_kb, r->X);
        Hprev = 1;
        for (k = 0; k < 4 && ladder[k] < H; k++) {
            if (solve_order(w, m, p, omega, ladder[k], odd, r->X, Hprev) != SSI_SUCCESS)
                break;
            Hprev = ladder[k];
        }
        st = solve_order(w, m, p, omega, H, odd, r->X, Hprev);
    }
    r->status = st;
    r->iters = w->s.iters;
    r->rnorm = w->s.rnorm;
    r->ngauge = w->s.ngauge;
    if (st != SSI_SUCCESS)
        return st;
    ssi_hb_point_tail_if(w, p, r);
    return ssi_hb_point_finish(w, p, r, floquet);
}

int ssi_hb_point_finish(ssi_hb_host *w, const ssi_real *p, ssi_hb_point *r, int floquet)
{
    const ssi_dmodel *m = r->m;
    const double omega = r->omega;
    ssi_real z1[2 * SSI_HB_NS_MAX], c[SSI_HB_NC(SSI_HB_H_MAX)];
    int st, e, i;

    r->top = ssi_hb_top_harmonic(&w->s, r->X);
    r->top_peak = 0.0;
    ssi_hb_first(&w->s, r->X, z1);
    ssi_dm_outputs(m, z1, p, r->out);
    /* the element states at the solution */
    st = ssi_hb_residual(&w->s, omega, r->X, w->s.R, 0, 0);
    if (st == SSI_SUCCESS && r->K > r->H) {
        /* a tailed state: how far it is from solving the order-K equations */
        r->rnorm = 0.0;
        for (i = 0; i < w->s.n; i++)
            r->rnorm = fmax(r->rnorm, fabs((double)w->s.R[i]));
    }
    for (e = 0; st == SSI_SUCCESS && e < m->base.ne; e++) {
        const ssi_hb_elem_info *in = &w->s.info[e];

        ssi_hb_element_coefs(&w->s, r->X, e, c);
        r->mu[e] = in->peak;
        r->mean[e] = c[0];
        r->history[e] = ssi_hb_history_dependent(&w->s, e);
        r->top_el[e] = (double)ssi_hb_element_top(&w->s, r->X, e);
        r->top_peak = fmax(r->top_peak, r->top_el[e]);
    }
    r->status = st;
    if (st == SSI_SUCCESS && floquet) {
        /* the verdict from the model's own time-domain equations */
        ssi_floquet fl;

        if (ssi_dm_td_build(m, p, w->td) == SSI_TH_OK &&
            ssi_hb_floquet(&w->td->sys, &w->s, omega, r->X, &fl) == SSI_SUCCESS) {
            r->stable = fl.stable;
            r->rho = fl.rho;
        }
    }
    return st;
}

int ssi_hb_point_solve(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                       double omega, const ssi_real *z_kb, int H, int odd,
                       ssi_hb_point *r)
{
    return point_solve(w, m, p, omega, z_kb, H, odd, r, 1);
}

int ssi_hb_point_peaks(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                       double omega, const ssi_real *z_kb, int H, int odd,
                       ssi_hb_point *r)
{
    return point_solve(w, m, p, omega, z_kb, H, odd, r, 0);
}

int ssi_hb_history_dependent(const ssi_hb *s, int e)
{
    const ssi_real alpha = s->lawp[e];

    return alpha < SSI_C(1.0) && (!s->info[e].yielding || alpha == SSI_C(0.0));
}

int ssi_hb_observe(ssi_hb *s, double omega, const ssi_real *X, double *q, double *pk,
                   int *hist)
{
    ssi_real z[2 * SSI_HB_NS_MAX], c[SSI_HB_NC(SSI_HB_H_MAX)];
    const int ns = s->m->ns;
    int e, j, st;

    ssi_hb_first(s, X, z);
    for (j = 0; j < 2 * ns; j++)
        q[j] = (double)z[j];
    st = ssi_hb_residual(s, (ssi_real)omega, X, s->R, 0, 0);
    for (e = 0; e < s->m->base.ne; e++) {
        ssi_hb_element_coefs(s, X, e, c);
        q[2 * (ns + e)] = (double)c[1];
        q[2 * (ns + e) + 1] = -(double)c[2];
        pk[e] = (double)s->info[e].peak;
        if (hist != NULL) {
            hist[e] = ssi_hb_history_dependent(s, e);
            if (hist[e])
                pk[e] = 0.5 * (double)(s->info[e].dmax - s->info[e].dmin);
        }
    }
    return st;
}

static const char *tail_option(int mode)
{
    return mode == SSI_HB_TAIL_AUTO ? "--auto-tail" : "--tail";
}

int ssi_hb_opt_tail(long H, int mode)
{
    if (mode == SSI_HB_TAIL_NONE || (H >= 2 && H < SSI_HB_H_MAX))
        return 0;
    ssi_opt_error("%s: needs --harmonics H with H in [2, %d] (the tail's order "
                  "min(2H + 1, %d) must lie above H)", tail_option(mode), SSI_HB_H_MAX - 1,
                  SSI_HB_H_MAX);
    return -1;
}

int ssi_hb_opt_tail_mode(int *mode, int want)
{
    if (*mode != SSI_HB_TAIL_NONE && *mode != want) {
        ssi_opt_error("%s: not with %s (every point, or the truncated ones only: choose one)",
                      tail_option(want), tail_option(*mode));
        return -1;
    }
    *mode = want;
    return 0;
}

int ssi_hb_truncated(double top, double top_peak)
{
    return top > SSI_HB_TOP_WARN || top_peak > SSI_HB_TOP_WARN;
}

int ssi_hb_point_truncated(const ssi_hb_point *r)
{
    return ssi_hb_truncated(r->top, r->top_peak);
}

int ssi_hb_point_unsettled(const ssi_hb_point *r)
{
    return r->tail_tried && r->K == r->H;
}

void ssi_hb_warn_unsettled(const char *cmd, long n, long of)
{
    ssi_opt_error("%s: warning: at %ld of %ld points the slaved tail did not settle (its "
                  "harmonics lie near a mode): the order-H solution stands (warning "
                  "tail_unsettled); raise --harmonics",
                  cmd, n, of);
}

void ssi_hb_warn_truncation(const char *cmd, long n, long of, const char *unit)
{
    ssi_opt_error("%s: warning: at %ld of %ld %s a truncation indicator (top_harmonic, or an "
                  "element's top_peak) is above %g: raise --harmonics",
                  cmd, n, of, unit, SSI_HB_TOP_WARN);
}

static int named_like_peak(const ssi_dmodel *m, const char *name)
{
    int e;
    char buf[32];

    for (e = 0; e < m->base.ne; e++) {
        snprintf(buf, sizeof buf, "mu%d", e + 1);
        if (strcmp(buf, name) == 0)
            return 1;
        snprintf(buf, sizeof buf, "mean%d", e + 1);
        if (strcmp(buf, name) == 0)
            return 1;
    }
    return 0;
}

void ssi_hb_csv_header(FILE *fp, const ssi_dmodel *m, int tail)
{
    int i, e;

    fputs("omega", fp);
    for (i = 0; i < m->nout; i++)
        fprintf(fp, ",%s%s", m->outputs[i].name,
                named_like_peak(m, m->outputs[i].name) ? "_h1" : "");
    for (e = 0; e < m->base.ne; e++)
        fprintf(fp, ",mu%d", e + 1);
    for (e = 0; e < m->base.ne; e++)
        fprintf(fp, ",mean%d", e + 1);
    fputs(",top_harmonic,status,stable,floquet_rho,residual,neutral,history_dependent,"
          "top_peak,warning",
          fp);
    fputs(tail ? ",tail\n" : "\n", fp);
}

static void put(FILE *fp, double x)
{
    char buf[40];

    ssi_opt_format_double(buf, sizeof buf, x);
    fputc(',', fp);
    fputs(buf, fp);
}

void ssi_hb_csv_row(FILE *fp, const ssi_hb_point *r)
{
    const ssi_dmodel *m = r->m;
    const int ok = r->status == SSI_SUCCESS;
    char buf[40];
    int i, e, any = 0;

    ssi_opt_format_double(buf, sizeof buf, r->omega);
    fputs(buf, fp);
    for (i = 0; i < m->nout; i++)
        ok ? put(fp, r->out[i]) : (void)fputc(',', fp);
    for (e = 0; e < m->base.ne; e++)
        ok ? put(fp, r->mu[e]) : (void)fputc(',', fp);
    for (e = 0; e < m->base.ne; e++)
        ok ? put(fp, r->mean[e]) : (void)fputc(',', fp);
    ok ? put(fp, r->top) : (void)fputc(',', fp);
    fprintf(fp, ",%s,%s", ssi_status_name(r->status),
            !ok || r->stable < 0 ? "undetermined" : r->stable ? "stable" : "unstable");
    ok && isfinite(r->rho) ? put(fp, r->rho) : (void)fputc(',', fp);
    put(fp, r->rnorm);
    fprintf(fp, ",%d,", r->ngauge);
    for (e = 0; ok && e < m->base.ne; e++)
        if (r->history[e])
            fprintf(fp, "%s%s", any++ ? ";" : "", m->element_names[e]);
    if (!any)
        fputc('-', fp);
    ok ? put(fp, r->top_peak) : (void)fputc(',', fp);
    {
        const int tr = ok && ssi_hb_point_truncated(r), un = ok && ssi_hb_point_unsettled(r);

        fprintf(fp, ",%s%s%s", tr ? "truncation" : "", tr && un ? ";" : "",
                un ? "tail_unsettled" : tr ? "" : "-");
    }
    ssi_hb_csv_tail(fp, r);
    fputc('\n', fp);
}

void ssi_hb_csv_tail(FILE *fp, const ssi_hb_point *r)
{
    if (!r->tail)
        return;
    if (r->status == SSI_SUCCESS)
        fprintf(fp, ",%d", r->K);
    else
        fputc(',', fp);
}

void ssi_hb_csv_harmonics(FILE *fp, const ssi_hb_point *r)
{
    const ssi_dmodel *m = r->m;
    const int nc = SSI_HB_NC(r->K);
    int j, k;

    fputs("dof,k,cos,sin,amplitude\n", fp);
    for (j = 0; j < m->ns; j++) {
        for (k = 0; k <= r->K; k++) {
            const ssi_real *x = r->X + j * nc;
            double a = k ? x[2 * k - 1] : x[0], b = k ? x[2 * k] : 0.0;

            if (r->odd && k % 2 == 0)
                continue;
            fprintf(fp, "%s,%d", m->dof_names[m->structure[j]], k);
            put(fp, a);
            put(fp, b);
            put(fp, k ? sqrt(a * a + b * b) : fabs(a));
            fputc('\n', fp);
        }
    }
}
