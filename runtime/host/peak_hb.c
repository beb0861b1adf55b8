/*
 * ssi host: peak ductility under harmonic balance (hb_commands.h), for
 * `ssi peak --harmonics H` and `ssi findings --harmonics H`: the true peak
 * max|delta_e|/yield_e of the HB orbit, maximised over Omega -- sampled at
 * every KB continuation point, then refined by golden section in Omega
 * around the best sample.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "hb_commands.h"

typedef struct kb_pt {
    double omega;
    ssi_real z[SSI_NZ_MAX];
    int branch, ok;
    double mu[SSI_PEAK_NE_MAX], top, tpk[SSI_PEAK_NE_MAX];
} kb_pt;

typedef struct kb_curve {
    kb_pt *pt;
    int n, cap, nz;
} kb_curve;

static int collect(const ssi_spec_row *r, void *user)
{
    kb_curve *c = user;
    int i;

    if (c->n == c->cap) {
        int cap = c->cap ? 2 * c->cap : 256;
        kb_pt *np = realloc(c->pt, sizeof *np * (size_t)cap);
        if (np == NULL)
            return 1;
        c->pt = np;
        c->cap = cap;
    }
    memset(&c->pt[c->n], 0, sizeof c->pt[c->n]);
    c->pt[c->n].omega = r->omega;
    c->pt[c->n].branch = r->branch;
    c->pt[c->n].ok = r->status == SSI_SUCCESS;
    for (i = 0; i < c->nz; i++)
        c->pt[c->n].z[i] = (ssi_real)r->z[i];
    c->n++;
    return 0;
}

/* Context of one element's refinement. */
typedef struct refine {
    const ssi_model *km;
    const ssi_real *kp;
    const ssi_spec_opts *o;
    const ssi_dmodel *m;
    const ssi_real *p;
    int H, odd, e, nz;
    ssi_hb_host *w;
    const kb_pt *a, *b;       /* bracket ends, on one branch            */
    int evals;
} refine;

/* One trial of the golden section: element e's true peak at omega, the
 * point's top_harmonic and the element's top_peak there. */
typedef struct trial {
    double omega, mu, top, tpk;
} trial;

/* The trial at omega in [a, b]: the KB start polished at omega from the
 * ends' interpolation.  mu NAN when a solve fails. */
static trial mu_at(refine *x, double omega)
{
    trial tr = {omega, NAN, NAN, NAN};
    ssi_real z[SSI_NZ_MAX];
    ssi_cont_point pt;
    ssi_hb_point r;
    double t = (omega - x->a->omega) / (x->b->omega - x->a->omega);
    int i;

    for (i = 0; i < x->nz; i++)
        z[i] = (ssi_real)((1.0 - t) * (double)x->a->z[i] + t * (double)x->b->z[i]);
    if (ssi_cont_point_fixed(x->km, x->kp, &x->o->cont, (ssi_real)omega, z, 1, &pt) !=
        SSI_SUCCESS)
        return tr;
    x->evals++;
    if (ssi_hb_point_peaks(x->w, x->m, x->p, omega, pt.z, x->H, x->odd, &r) != SSI_SUCCESS)
        return tr;
    tr.mu = r.mu[x->e];
    tr.top = r.top;
    tr.tpk = r.top_el[x->e];
    return tr;
}

int ssi_peak_hb_ductility(const ssi_model *km, const ssi_real *kp, const ssi_dmodel *m,
                          const ssi_real *p, const ssi_spec_opts *o, int H, int odd, int tail,
                          ssi_peak_hb *out)
{
    static const double gr = 0.61803398874989484820;
    kb_curve c;
    ssi_hb_host w;
    ssi_spec_summary sum;
    int i, e, st;

    memset(out, 0, sizeof *out);
    for (e = 0; e < SSI_PEAK_NE_MAX; e++)
        out->mu[e] = out->omega[e] = out->top[e] = out->top_peak[e] = NAN;
    if (m->base.ne < 1 || m->base.ne > SSI_PEAK_NE_MAX || km->nz != m->base.nz) {
        out->status = SSI_EBADMODEL;
        return out->status;
    }
    memset(&c, 0, sizeof c);
    c.nz = km->nz;
    if (ssi_hb_host_alloc(&w) != 0) {
        out->status = SSI_ENONFINITE;
        return out->status;
    }
    w.tail = tail;
    st = ssi_spectrum_cont(km, kp, o, NULL, collect, &c, &sum);
    if (st == SSI_CONTINUE)
        st = SSI_ENONFINITE; /* only collect stops: no memory */
    out->ne = m->base.ne;
    for (i = 0; st == SSI_SUCCESS && i < c.n; i++) {
        ssi_hb_point r;

        if (!c.pt[i].ok)
            continue;
        out->points++;
        if (ssi_hb_point_peaks(&w, m, p, c.pt[i].omega, c.pt[i].z, H, odd, &r) != SSI_SUCCESS) {
            c.pt[i].ok = 0;
            out->hb_failures++;
            continue;
        }
        out->tail_unsettled += ssi_hb_point_unsettled(&r);
        for (e = 0; e < m->base.ne; e++) {
            c.pt[i].mu[e] = r.mu[e];
            c.pt[i].tpk[e] = r.top_el[e];
        }
        c.pt[i].top = r.top;
    }
    for (e = 0; st == SSI_SUCCESS && e < m->base.ne; e++) {
        int imax = -1, side;
        double best = -1.0;

        for (i = 0; i < c.n; i++)
            if (c.pt[i].ok && c.pt[i].mu[e] > best) {
                best = c.pt[i].mu[e];
                imax = i;
            }
        if (imax < 0) {
            st = SSI_EMAXITER;
            break;
        }
        out->mu[e] = best;
        out->omega[e] = c.pt[imax].omega;
        out->top[e] = c.pt[imax].top;
        out->top_peak[e] = c.pt[imax].tpk[e];
        out->at_end[e] = imax == 0 || imax == c.n - 1;
        /* golden section on each side's segment that stays on the branch */
        for (side = -1; !out->at_end[e] && side <= 1; side += 2) {
            const kb_pt *q = &c.pt[imax + side];
            refine x;
            double lo, hi;
            trial t1, t2;
            int k;

            if (!q->ok || q->branch != c.pt[imax].branch || q->omega == c.pt[imax].omega)
                continue;
            x.km = km;
            x.kp = kp;
            x.o = o;
            x.m = m;
            x.p = p;
            x.H = H;
            x.odd = odd;
            x.e = e;
            x.nz = c.nz;
            x.w = &w;
            x.a = &c.pt[imax];
            x.b = q;
            x.evals = 0;
            lo = fmin(q->omega, c.pt[imax].omega);
            hi = fmax(q->omega, c.pt[imax].omega);
            t1 = mu_at(&x, hi - gr * (hi - lo));
            t2 = mu_at(&x, lo + gr * (hi - lo));
            while (isfinite(t1.mu) && isfinite(t2.mu) &&
                   hi - lo > SSI_PEAK_HB_OMEGA_TOL * (1.0 + hi)) {
                if (t1.mu >= t2.mu) {
                    hi = t2.omega;
                    t2 = t1;
                    t1 = mu_at(&x, hi - gr * (hi - lo));
                } else {
                    lo = t1.omega;
                    t1 = t2;
                    t2 = mu_at(&x, lo + gr * (hi - lo));
                }
            }
            out->evals += x.evals;
            for (k = 0; k < 2; k++) {
                const trial *t = k ? &t2 : &t1;

                if (isfinite(t->mu) && t->mu > out->mu[e]) {
                    out->mu[e] = t->mu;
                    out->omega[e] = t->omega;
                    out->top[e] = t->top;
                    out->top_peak[e] = t->tpk;
                }
            }
        }
    }
    ssi_hb_host_free(&w);
    free(c.pt);
    out->status = st;
    return st;
}
