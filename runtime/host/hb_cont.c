/*
 * ssi host: HB continuation over Omega of a declared model (hb_cont.h).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hb_cont.h"

static int hb_residual(void *ctx, ssi_real omega, const ssi_real *z,
                       ssi_real *F, ssi_real *J, ssi_real *dF)
{
    ssi_hb_cont *c = (ssi_hb_cont *)ctx;

    ssi_hb_set_unknowns(&c->w->s, z, c->X);
    return ssi_hb_residual_pinned(&c->w->s, omega, c->X, F, J, dF);
}

/* The row of the curve point pt: the residual there (gauge refreshed) and
 * what hb_point.h reads off the solution. */
static int make_row(ssi_hb_cont *c, const ssi_pac_pt *pt, int floquet, ssi_hb_point *r)
{
    ssi_hb *s = &c->w->s;
    int st, i;

    ssi_hb_point_start(r, c->m, c->H, c->odd, pt->omega, SSI_SUCCESS);
    r->tail = c->w->tail;
    ssi_hb_set_unknowns(s, pt->z, r->X);
    st = ssi_hb_residual_pinned(s, pt->omega, r->X, s->R, s->J, 0);
    r->status = st;
    r->iters = pt->iters;
    if (st != SSI_SUCCESS)
        return st;
    r->rnorm = 0.0;
    for (i = 0; i < s->n; i++)
        r->rnorm = fmax(r->rnorm, fabs(s->R[i]));
    r->ngauge = s->ngauge;
    if (r->tail != SSI_HB_TAIL_NONE) {
        /* the curve goes on at order H: w->s comes back to it where the
         * tail was taken (its buffer is scratch between the corrector's
         * calls) */
        c->saved = *s;
        ssi_hb_point_tail_if(c->w, c->p, r);
        if (r->tail_tried) {
            st = ssi_hb_point_finish(c->w, c->p, r, floquet);
            *s = c->saved;
            return st;
        }
    }
    return ssi_hb_point_finish(c->w, c->p, r, floquet);
}

/* Count pt's row r in sum and hand both to cb. */
static int emit(ssi_hb_cont *c, const ssi_pac_pt *pt, const ssi_hb_point *r,
                ssi_spec_summary *sum, ssi_hb_cont_cb cb, void *user)
{
    sum->points++;
    if (r->status != SSI_SUCCESS) {
        if (sum->failures++ == 0)
            sum->status = r->status;
    } else {
        sum->omega_reached = r->omega;
    }
    if (pt != NULL && pt->kind == SSI_CONT_FOLD) {
        if (sum->folds < SSI_SPEC_MAX_FOLDS)
            sum->fold_omega[sum->folds] = pt->omega;
        sum->folds++;
    }
    return cb != NULL && cb(c, pt, r, user) != 0;
}

/* The HB solution at omega0 from the KB start there, as active unknowns
 * x of w->s bound at order H. */
static int start(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p, int H, int odd,
                 const ssi_cont_opts *co, ssi_real *x)
{
    ssi_real zkb[SSI_NZ_MAX];
    ssi_hb_point r0;
    const int tail = w->tail;
    int rc;

    rc = ssi_spec_start(&m->base, p, (double)co->omega_min, NULL, (double)co->ftol, zkb);
    /* the order-H solution itself (its row takes the tail in make_row) */
    w->tail = 0;
    if (rc == SSI_SUCCESS)
        rc = ssi_hb_point_peaks(w, m, p, (double)co->omega_min, zkb, H, odd, &r0);
    w->tail = tail;
    if (rc == SSI_SUCCESS)
        rc = ssi_hb_init(&w->s, m, p, H, odd, w->buf, w->len);
    if (rc == SSI_SUCCESS)
        ssi_hb_unknowns(&w->s, r0.X, x);
    return rc;
}

int ssi_hb_cont_run(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                    int H, int odd, const ssi_spec_opts *o, int floquet,
                    ssi_hb_cont_cb cb, void *user, ssi_spec_summary *sum)
{
    ssi_spec_summary local;
    ssi_hb_cont c;
    ssi_cont_opts co = o->cont;
    ssi_real x[SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX)];
    ssi_hb_point r;
    long len;
    int rc, stop = 0;

    if (sum == NULL)
        sum = &local;
    memset(sum, 0, sizeof *sum);
    sum->status = SSI_SUCCESS;
    sum->omega_reached = NAN;
    memset(&c, 0, sizeof c);
    c.w = w;
    c.m = m;
    c.p = p;
    c.H = H;
    c.odd = odd;
    co.omega_min = (ssi_real)o->omega_min;
    co.omega_max = (ssi_real)o->omega_max;
    rc = start(w, m, p, H, odd, &co, x);
    len = rc == SSI_SUCCESS ? ssi_pac_buf_len(w->s.n) : 0;
    if (rc == SSI_SUCCESS) {
        c.buf = malloc((size_t)len * sizeof *c.buf);
        rc = c.buf == NULL ? SSI_EBADPARAM : SSI_SUCCESS;
    }
    if (rc == SSI_SUCCESS)
        rc = ssi_pac_bind(&c.pac, w->s.n, hb_residual, NULL, &c, &co, c.buf, len);
    if (rc == SSI_SUCCESS)
        rc = ssi_pac_init(&c.pac, co.omega_min, x, +1);
    /* Bounded: ssi_pac_test stops at max_points. */
    while (rc == SSI_SUCCESS) {
        make_row(&c, &c.pac.out, floquet, &r);
        stop = emit(&c, &c.pac.out, &r, sum, cb, user);
        if (stop)
            break;
        rc = ssi_pac_test(&c.pac);
        if (rc != SSI_CONTINUE)
            break;
        rc = ssi_pac_step(&c.pac);
    }
    sum->retries = c.pac.nretries;
    if (!stop && rc != SSI_SUCCESS) {
        /* one marked row where the curve stopped */
        ssi_hb_point_start(&r, m, H, odd,
                           isnan(sum->omega_reached) ? o->omega_min : sum->omega_reached, rc);
        r.tail = w->tail;
        stop = emit(&c, NULL, &r, sum, cb, user);
        sum->status = rc;
    }
    free(c.buf);
    if (stop)
        return SSI_CONTINUE;
    return rc == SSI_SUCCESS ? sum->status : rc;
}
