/*
 * HB continuation over Omega (runtime/host/hb_cont.h, through the core's
 * ssi_pac.h) of every declared model in generated/ssi_models.h, at each
 * model's first check point (non-default inputs):
 *
 *  - H = 1 follows the KB continuation of the same model (ssi_spectrum_cont,
 *    spectrum.h): the same points, folds and branches, the first harmonics
 *    and Omega to KB_TOL;
 *  - at H = 3 (and odd H = 3) every continuation point solves the gauged
 *    harmonic equations to RES_TOL and equals, to POINT_TOL, an independent
 *    fixed-Omega solve (ssi_hb_point_peaks from the KB solution at that
 *    Omega) at every POINT_EVERY-th point;
 *  - folds: the rigid and paper models with zeta = -0.01 (docs/folds.md's
 *    device: no physical building folds, and no fold was found at small
 *    zeta, small alpha and large G_a either, see docs/harmonic-balance.md)
 *    fold twice; at H = 1 and H = 3 each located fold lies between points
 *    whose dOmega/ds have opposite signs, and there the Jacobian J of the
 *    harmonic equations is singular by an independent measure (GSL SVD:
 *    sigma_min/sigma_max below SING_TOL, and 1e3 times below its value at
 *    the neighbours, whose det J, by GSL LU, differ in sign); at H = 1 the
 *    fold Omega equal KB's to KB_TOL.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include "hb_cont.h"
#include "spectrum.h"
#include "ssi_declared.h"
#include "ssi_models.h"
#include "testutil.h"

/* H = 1 is the KB Galerkin system with the means as extra unknowns (zero
 * by symmetry, or gauged): the same corrector iterations on the same
 * numbers up to rounding, so the same steps; measured 2.4e-14 (the
 * ill-conditioned peaks and folds of the zeta = -0.01 cases). */
#define KB_TOL 1e-12
/* max|R| of an accepted point: ftol 1e-11, or the rounding level the
 * corrector also accepts (64 eps max(|R| + |J||x|)); measured 1e-11. */
#define RES_TOL 1e-10
/* two Newton solves of the same equations to 1e-10 or rounding, relative
 * to 1 + max|X|; measured 9.6e-11 */
#define POINT_TOL 1e-9
#define POINT_EVERY 10
#define SING_TOL 1e-7
#define MAXPTS 4000
#define NMAX (SSI_HB_NS_MAX * SSI_HB_NC(SSI_HB_H_MAX))

static int failures;

static void check(int ok, const char *model, const char *what, double v)
{
    if (!ok) {
        failures++;
        fprintf(stderr, "FAIL %s: %s (%.3g)\n", model, what, v);
    }
}

typedef struct rec {
    double omega, tw;        /* Omega, dOmega/ds                       */
    int kind, branch, n;
    double z[NMAX];          /* HB: the active unknowns; KB: z         */
    double X[NMAX];          /* HB: full layout                        */
} rec;

typedef struct run {
    rec *r;
    int n;
} run;

static int kb_cb(const ssi_spec_row *row, void *user)
{
    run *u = (run *)user;
    rec *q;
    int i;

    if (u->n >= MAXPTS || row->status != SSI_SUCCESS)
        return 1;
    q = &u->r[u->n++];
    q->omega = row->omega;
    q->kind = row->kind;
    q->branch = row->branch;
    q->n = row->nz;
    for (i = 0; i < row->nz; i++)
        q->z[i] = row->z[i];
    return 0;
}

static int hb_cb(const ssi_hb_cont *c, const ssi_pac_pt *pt, const ssi_hb_point *r, void *user)
{
    run *u = (run *)user;
    rec *q;
    int i;

    if (u->n >= MAXPTS || pt == NULL)
        return 1;
    q = &u->r[u->n++];
    q->omega = pt->omega;
    q->tw = pt->t[c->pac.n];
    q->kind = pt->kind;
    q->branch = pt->branch;
    q->n = c->pac.n;
    for (i = 0; i < c->pac.n; i++)
        q->z[i] = pt->z[i];
    for (i = 0; i < c->m->ns * SSI_HB_NC(c->H); i++)
        q->X[i] = r->X[i];
    return 0;
}


/* H = 1 against KB, point by point: the same sequence of kinds and
 * branches, Omega and the first harmonics (ssi_hb_first) to KB_TOL. */
static void h1_vs_kb(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p,
                     const run *kb, const run *hb)
{
    double err = 0.0;
    int i, j, same = 1;

    check(kb->n == hb->n && kb->n > 10, m->base.name, "H = 1 and KB point counts",
          (double)(hb->n - kb->n));
    ssi_hb_init(&w->s, m, p, 1, 0, w->buf, w->len);
    for (i = 0; i < kb->n && i < hb->n; i++) {
        const rec *a = &kb->r[i], *b = &hb->r[i];
        ssi_real X[NMAX], z1[2 * SSI_HB_NS_MAX];
        double s = 1.0 + tu_maxabs(a->n, a->z);

        same = same && a->kind == b->kind && a->branch == b->branch;
        for (j = 0; j < m->ns * SSI_HB_NC(1); j++)
            X[j] = (ssi_real)b->X[j];
        ssi_hb_first(&w->s, X, z1);
        err = fmax(err, fabs(a->omega - b->omega));
        for (j = 0; j < a->n; j++)
            err = fmax(err, fabs(a->z[j] - (double)z1[j]) / s);
    }
    check(same, m->base.name, "H = 1 and KB kinds and branches", 0.0);
    check(err <= KB_TOL, m->base.name, "H = 1 vs KB, max |dOmega|, |dz|/(1+|z|)", err);
    printf("  H=1 vs KB: %d points, max difference %.2e\n", hb->n, err);
}

/* Every point of an H-run solves the harmonic equations, and every
 * POINT_EVERY-th equals an independent fixed-Omega solve. */
static void points_solve(ssi_hb_host *w, ssi_hb_host *w2, const ssi_dmodel *m,
                         const ssi_real *p, int H, int odd, const run *hb)
{
    double rmax = 0.0, dmax = 0.0;
    int i, j, nc = SSI_HB_NC(H), compared = 0;

    for (i = 0; i < hb->n; i++) {
        const rec *q = &hb->r[i];
        ssi_real X[NMAX], R[NMAX], z1[2 * SSI_HB_NS_MAX];
        ssi_real zk[SSI_NZ_MAX];
        ssi_hb_point r2;

        ssi_hb_init(&w->s, m, p, H, odd, w->buf, w->len);
        for (j = 0; j < m->ns * nc; j++)
            X[j] = (ssi_real)q->X[j];
        if (ssi_hb_residual_pinned(&w->s, (ssi_real)q->omega, X, R, w->s.J, NULL) !=
            SSI_SUCCESS) {
            check(0, m->base.name, "residual at a continuation point", q->omega);
            continue;
        }
        for (j = 0; j < w->s.n; j++)
            rmax = fmax(rmax, fabs((double)R[j]));
        if (i % POINT_EVERY != 0 || q->kind == SSI_CONT_FOLD)
            continue;
        /* the KB solution at this Omega (damped Newton from the first
         * harmonics), then HB from it as `ssi solve --harmonics` does */
        ssi_hb_first(&w->s, X, z1);
        if (ssi_spec_start(&m->base, p, q->omega, z1, 1e-12, zk) != SSI_SUCCESS ||
            ssi_hb_point_peaks(w2, m, p, q->omega, zk, H, odd, &r2) != SSI_SUCCESS) {
            check(0, m->base.name, "independent solve at a continuation Omega", q->omega);
            continue;
        }
        compared++;
        for (j = 0; j < m->ns * nc; j++)
            dmax = fmax(dmax, fabs(q->X[j] - (double)r2.X[j]) /
                                  (1.0 + tu_maxabs(m->ns * nc, q->X)));
    }
    check(rmax <= RES_TOL, m->base.name, "max |R| over the continuation points", rmax);
    check(dmax <= POINT_TOL, m->base.name, "continuation vs independent solve", dmax);
    check(compared > 0, m->base.name, "points compared", (double)compared);
    printf("  H=%d%s: %d points, max |R| %.2e, vs independent solve at %d: %.2e\n", H,
           odd ? " odd" : "", hb->n, rmax, compared, dmax);
}

/* sigma_min/sigma_max of J (GSL SVD) and the sign of det J (GSL LU). */
static double jac_measure(ssi_hb *s, double omega, const double *Xd, int *sign)
{
    const int n = s->n;
    gsl_matrix *A = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_matrix *V = gsl_matrix_alloc((size_t)n, (size_t)n);
    gsl_vector *S = gsl_vector_alloc((size_t)n), *wk = gsl_vector_alloc((size_t)n);
    gsl_permutation *perm = gsl_permutation_alloc((size_t)n);
    ssi_real X[NMAX], R[NMAX];
    double ratio;
    int i, j, sg;

    for (i = 0; i < s->m->ns * s->nc; i++)
        X[i] = (ssi_real)Xd[i];
    ssi_hb_residual_pinned(s, (ssi_real)omega, X, R, s->J, NULL);
    for (i = 0; i < n; i++)
        for (j = 0; j < n; j++)
            gsl_matrix_set(A, (size_t)i, (size_t)j, (double)s->J[i * n + j]);
    gsl_matrix_memcpy(V, A);
    gsl_linalg_LU_decomp(V, perm, &sg);
    *sign = gsl_linalg_LU_sgndet(V, sg);
    gsl_linalg_SV_decomp(A, V, S, wk);
    ratio = gsl_vector_get(S, (size_t)n - 1) / gsl_vector_get(S, 0);
    gsl_matrix_free(A);
    gsl_matrix_free(V);
    gsl_vector_free(S);
    gsl_vector_free(wk);
    gsl_permutation_free(perm);
    return ratio;
}

/* Each located fold: dOmega/ds of opposite signs at its neighbours, J
 * singular there and not at the neighbours, det J changing sign. */
static void folds_check(ssi_hb_host *w, const ssi_dmodel *m, const ssi_real *p, int H,
                        const run *hb, double *fold_omega, int *nf)
{
    int i;

    *nf = 0;
    ssi_hb_init(&w->s, m, p, H, 0, w->buf, w->len);
    for (i = 1; i + 1 < hb->n; i++) {
        const rec *a = &hb->r[i - 1], *f = &hb->r[i], *b = &hb->r[i + 1];
        double ra, rf, rb;
        int sa, sf, sb;

        if (f->kind != SSI_CONT_FOLD)
            continue;
        if (*nf < 8)
            fold_omega[*nf] = f->omega;
        (*nf)++;
        ra = jac_measure(&w->s, a->omega, a->X, &sa);
        rf = jac_measure(&w->s, f->omega, f->X, &sf);
        rb = jac_measure(&w->s, b->omega, b->X, &sb);
        check(a->tw * b->tw < 0.0, m->base.name, "dOmega/ds changes sign across the fold",
              a->tw * b->tw);
        check(rf <= SING_TOL, m->base.name, "J singular at the fold (sigma ratio)", rf);
        check(rf * 1e3 <= fmin(ra, rb), m->base.name,
              "J singular at the fold, not at its neighbours", fmin(ra, rb));
        check(sa != sb, m->base.name, "det J changes sign across the fold", (double)(sa * sb));
        printf("  H=%d fold at omega %.10f: sigma ratio %.1e (neighbours %.1e, %.1e), "
               "dOmega/ds %.1e | %.1e\n", H, f->omega, rf, ra, rb, a->tw, b->tw);
    }
}

/* The rigid and paper models at zeta = -0.01, alpha = 0.1 (the constants
 * past the input check, docs/folds.md). */
static void fold_cases(ssi_hb_host *w, run *kb, run *hb)
{
    static const char *const names[] = {"rigid", "paper"};
    int c, k, i;

    for (c = 0; c < 2; c++) {
        const ssi_dmodel *m = NULL;
        double in[SSI_DM_NIN_MAX], fk[8], fh[8], f3[8];
        ssi_real p[SSI_DM_NP_MAX];
        ssi_spec_opts so;
        int nk = 0, nh, n3;

        for (k = 0; k < ssi_dmodel_count; k++)
            if (strcmp(ssi_dmodels[k]->base.name, names[c]) == 0)
                m = ssi_dmodels[k];
        check(m != NULL, names[c], "model in the registry", 0.0);
        if (m == NULL)
            continue;
        for (i = 0; i < m->n_in; i++) {
            const char *nm = m->inputs[i].name;

            in[i] = m->inputs[i].def;
            if (strcmp(nm, "zeta-x") == 0 || strcmp(nm, "zeta-theta") == 0)
                in[i] = -0.01;
            if (strcmp(nm, "alpha") == 0)
                in[i] = 0.1;
            if (strcmp(nm, "chi") == 0)
                in[i] = 100.0;
        }
        m->constants(in, p);
        ssi_spec_opts_default(&so);
        printf("%s, zeta -0.01, alpha 0.1:\n", m->base.name);
        kb->n = hb->n = 0;
        ssi_spectrum_cont(&m->base, p, &so, NULL, kb_cb, kb, NULL);
        for (i = 0; i < kb->n; i++)
            if (kb->r[i].kind == SSI_CONT_FOLD && nk < 8)
                fk[nk++] = kb->r[i].omega;
        check(ssi_hb_cont_run(w, m, p, 1, 0, &so, 0, hb_cb, hb, NULL) == SSI_SUCCESS,
              m->base.name, "H = 1 continuation with folds", 0.0);
        h1_vs_kb(w, m, p, kb, hb);
        folds_check(w, m, p, 1, hb, fh, &nh);
        check(nh == 2 && nk == 2, m->base.name, "two folds at H = 1 and KB", (double)nh);
        for (i = 0; i < nh && i < nk; i++)
            check(fabs(fh[i] - fk[i]) <= KB_TOL, m->base.name, "H = 1 fold Omega vs KB",
                  fabs(fh[i] - fk[i]));
        hb->n = 0;
        check(ssi_hb_cont_run(w, m, p, 3, 0, &so, 0, hb_cb, hb, NULL) == SSI_SUCCESS,
              m->base.name, "H = 3 continuation with folds", 0.0);
        folds_check(w, m, p, 3, hb, f3, &n3);
        check(n3 >= 1, m->base.name, "a fold at H = 3", (double)n3);
    }
}

int main(void)
{
    ssi_hb_host w, w2;
    run kb, hb;
    int k;

    kb.r = malloc(MAXPTS * sizeof *kb.r);
    hb.r = malloc(MAXPTS * sizeof *hb.r);
    if (kb.r == NULL || hb.r == NULL || ssi_hb_host_alloc(&w) != 0 ||
        ssi_hb_host_alloc(&w2) != 0)
        return 1;
    for (k = 0; k < ssi_dmodel_count; k++) {
        const ssi_dmodel *m = ssi_dmodels[k];
        ssi_real p[SSI_DM_NP_MAX];
        ssi_spec_opts so;
        int rc;

        check(m->n_check > 0, m->base.name, "a check point", 0.0);
        if (m->n_check < 1)
            continue;
        m->constants(m->checks, p);
        ssi_spec_opts_default(&so);
        printf("%s at check point %s:\n", m->base.name, m->check_names[0]);
        kb.n = hb.n = 0;
        rc = ssi_spectrum_cont(&m->base, p, &so, NULL, kb_cb, &kb, NULL);
        check(rc == SSI_SUCCESS, m->base.name, "KB continuation", (double)rc);
        rc = ssi_hb_cont_run(&w, m, p, 1, 0, &so, 0, hb_cb, &hb, NULL);
        check(rc == SSI_SUCCESS, m->base.name, "H = 1 continuation", (double)rc);
        h1_vs_kb(&w, m, p, &kb, &hb);
        hb.n = 0;
        rc = ssi_hb_cont_run(&w, m, p, 3, 0, &so, 0, hb_cb, &hb, NULL);
        check(rc == SSI_SUCCESS, m->base.name, "H = 3 continuation", (double)rc);
        points_solve(&w, &w2, m, p, 3, 0, &hb);
        hb.n = 0;
        rc = ssi_hb_cont_run(&w, m, p, 3, 1, &so, 0, hb_cb, &hb, NULL);
        check(rc == SSI_SUCCESS, m->base.name, "odd H = 3 continuation", (double)rc);
        points_solve(&w, &w2, m, p, 3, 1, &hb);
    }
    fold_cases(&w, &kb, &hb);
    free(kb.r);
    free(hb.r);
    ssi_hb_host_free(&w);
    ssi_hb_host_free(&w2);
    return tu_finish("hb_cont", failures);
}
