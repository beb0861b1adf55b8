/*
 * Generic tests of every declared model (generated/ssi_models.h), at its
 * defaults, at every check point of its model file and at random inputs
 * inside its ranges.  Adding a model file adds its tests here.
 *
 *  - H, G, C (the reduced dynamic stiffness, forcing and element coupling)
 *    against GSL complex-LU solves of the full, uneliminated system
 *    assembled from the model's time-domain matrices;
 *  - the elastic steady state against the same full solve with the
 *    elements as linear springs;
 *  - dsigma, J and dF/dOmega against central differences, on both sides
 *    of the yield kink; the element kinematics against differences;
 *  - the Newton solution against GSL's hybridsj from the same start;
 *  - a model that declares `reduces-to` against that model.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multiroots.h>

#include "ssi_declared.h"
#include "full_system.h"
#include "testutil.h"

#define NZ SSI_DM_NZ_MAX
#define NF SSI_DM_NF_MAX
#define NE SSI_DM_NE_MAX
#define NP SSI_DM_NP_MAX
#define NS (SSI_DM_NZ_MAX / 2)

static int failures;
#define NCHECK 9
static double worst[NCHECK];
static const char *const worst_name[NCHECK] = {
    "H vs full solve", "G vs full solve", "C vs full solve", "elastic vs full",
    "dsigma vs FD", "J vs FD", "dF/dOmega vs FD", "dQ vs FD", "delta_e vs full"};

static void record(int k, double err, double tol, const char *model, const char *where)
{
    if (err / tol > worst[k])
        worst[k] = err / tol;
    if (!(err <= tol)) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): %s err %.3g > tol %.3g\n", model, where, worst_name[k], err, tol);
    }
}

/* the suite's seeded RNG (tests/testutil.h), one stream per test */
static tu_rng rng_ = {0x5eed};
static double uni(double lo, double hi) { return tu_uniform(&rng_, lo, hi); }

/* |H Gamma + extra - b_s| relative to |H||Gamma| + |extra| + |b_s|. */
static double reduced_residual(const ssi_dmodel *m, const ssi_real *sg, const full *f,
                               const gsl_complex *x, const gsl_complex *extra,
                               const gsl_complex *b)
{
    int i, j, ns = m->ns;
    double err = 0.0, scale = 0.0;

    for (i = 0; i < ns; i++) {
        gsl_complex r = extra ? extra[i] : gsl_complex_rect(0, 0);
        double mag = gsl_complex_abs(r);
        for (j = 0; j < ns; j++) {
            int q = m->structure[j];
            gsl_complex g = gsl_complex_div_real(x[q], f->scale[q]);
            gsl_complex t = gsl_complex_mul(cx(&sg[SSI_DM_H(m, i, j)]), g);
            r = gsl_complex_add(r, t);
            mag += gsl_complex_abs(t);
        }
        r = gsl_complex_sub(r, b[m->structure[i]]);
        mag += gsl_complex_abs(b[m->structure[i]]);
        if (gsl_complex_abs(r) > err)
            err = gsl_complex_abs(r);
        if (mag > scale)
            scale = mag;
    }
    return scale > 0 ? err / scale : err;
}

static void check_linear(const ssi_dmodel *m, const ssi_real *p, double w, const char *where)
{
    full f;
    ssi_real sg[SSI_DM_NSIGMA_MAX], z[NZ];
    gsl_complex b[NF], x[NF], extra[NS];
    int i, e, ns = m->ns;
    /* Relative residual of the reduced equations: the full solves are
     * backward stable (~1e-16 kappa); 1e-11 leaves room for kappa ~ 1e4. */
    const double tol = 1e-11;

    full_get(m, p, &f);
    m->base.sigma((ssi_real)w, p, sg, 0);
    /* H: unit loads on each structure row, nothing elsewhere. */
    for (i = 0; i < ns; i++) {
        int k;
        for (k = 0; k < f.nf; k++)
            b[k] = gsl_complex_rect(k == m->structure[i] ? 1.0 : 0.0, 0.0);
        full_solve(&f, w, 0, b, x);
        record(0, reduced_residual(m, sg, &f, x, 0, b), tol, m->base.name, where);
    }
    /* G: the ground motion alone. */
    ground_rhs(&f, w, b);
    full_solve(&f, w, 0, b, x);
    for (i = 0; i < ns; i++)
        extra[i] = cx(&sg[SSI_DM_G(m, i)]);
    {
        gsl_complex zero[NF];
        int k;
        for (k = 0; k < f.nf; k++)
            zero[k] = gsl_complex_rect(0, 0);
        record(1, reduced_residual(m, sg, &f, x, extra, zero), tol, m->base.name, where);
        /* C: a unit force amplitude in each element. */
        for (e = 0; e < m->base.ne; e++) {
            for (k = 0; k < f.nf; k++)
                b[k] = gsl_complex_rect(-f.E[k * f.ne + e], 0.0);
            full_solve(&f, w, 0, b, x);
            for (i = 0; i < ns; i++)
                extra[i] = gsl_complex_div_real(cx(&sg[SSI_DM_C(m, i, e)]), f.ky[e]);
            record(2, reduced_residual(m, sg, &f, x, extra, zero), tol, m->base.name, where);
        }
    }
    /* The elastic steady state: elements as linear springs R_e = ky_e delta_e/yield_e. */
    ground_rhs(&f, w, b);
    full_solve(&f, w, 1, b, x);
    if (ssi_dm_elastic_guess(m, p, (ssi_real)w, z) != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): elastic guess failed\n", m->base.name, where);
        return;
    }
    {
        double err = 0, mag = 0;
        for (i = 0; i < ns; i++) {
            int q = m->structure[i];
            gsl_complex g = gsl_complex_div_real(x[q], f.scale[q]);
            double d = hypot(GSL_REAL(g) - z[2 * i], GSL_IMAG(g) - z[2 * i + 1]);
            if (d > err)
                err = d;
            if (gsl_complex_abs(g) > mag)
                mag = gsl_complex_abs(g);
        }
        record(3, err / mag, 1e-10, m->base.name, where);
    }
    /* Element deformations: the generated kinematics at the reduced
     * solution against D . q of the full solution (the model file's
     * deformation through the uneliminated matrices). */
    {
        ssi_real dl[2 * NE];
        double err = 0, mag = 0;
        m->base.kinematics(z, p, dl, 0, 0);
        for (e = 0; e < m->base.ne; e++) {
            gsl_complex d = gsl_complex_rect(0, 0);
            int q;
            for (q = 0; q < f.nf; q++)
                d = gsl_complex_add(d, gsl_complex_mul_real(x[q], f.D[e * f.nf + q]));
            err = fmax(err, hypot(GSL_REAL(d) - dl[2 * e], GSL_IMAG(d) - dl[2 * e + 1]));
            mag = fmax(mag, gsl_complex_abs(d));
        }
        if (m->base.ne > 0)
            record(8, err / mag, 1e-10, m->base.name, where);
    }
}

static void check_derivatives(const ssi_dmodel *m, const ssi_real *p, double w, const ssi_real *z0,
                              const char *where)
{
    int n = m->base.nz, ns = m->base.nsigma, i, j, k;
    ssi_real sg[SSI_DM_NSIGMA_MAX], dsg[SSI_DM_NSIGMA_MAX], s1[SSI_DM_NSIGMA_MAX], s2[SSI_DM_NSIGMA_MAX];
    ssi_real F[NZ], J[NZ * NZ], dF[NZ], Fp[NZ], Fm[NZ], zp[NZ];
    ssi_real Q[NE], dQ[NE * NZ], Qp[NE], Qm[NE];
    double hw = 1e-6 * w;

    m->base.sigma((ssi_real)w, p, sg, dsg);
    m->base.sigma((ssi_real)(w + hw), p, s1, 0);
    m->base.sigma((ssi_real)(w - hw), p, s2, 0);
    for (k = 0; k < ns; k++) {
        double fd = (s1[k] - s2[k]) / (2 * hw);
        /* central difference: truncation ~ h^2 |s'''|, rounding ~ eps |s|/h */
        record(4, fabs(fd - dsg[k]), 1e-6 * (1.0 + fabs(dsg[k]) + fabs(sg[k]) / w), m->base.name, where);
    }
    m->base.residual((ssi_real)w, z0, p, F, J, dF);
    for (j = 0; j < n; j++) {
        double h = 1e-7 * (1.0 + fabs(z0[j]));
        for (i = 0; i < n; i++)
            zp[i] = z0[i];
        zp[j] = z0[j] + h;
        m->base.residual((ssi_real)w, zp, p, Fp, 0, 0);
        zp[j] = z0[j] - h;
        m->base.residual((ssi_real)w, zp, p, Fm, 0, 0);
        for (i = 0; i < n; i++) {
            double fd = (Fp[i] - Fm[i]) / (2 * h);
            record(5, fabs(fd - J[i * n + j]), 1e-5 * (1.0 + fabs(J[i * n + j])), m->base.name, where);
        }
    }
    m->base.residual((ssi_real)(w + hw), z0, p, Fp, 0, 0);
    m->base.residual((ssi_real)(w - hw), z0, p, Fm, 0, 0);
    for (i = 0; i < n; i++)
        record(6, fabs((Fp[i] - Fm[i]) / (2 * hw) - dF[i]), 1e-5 * (1.0 + fabs(dF[i]) + fabs(F[i])), m->base.name, where);
    m->base.kinematics(z0, p, 0, Q, dQ);
    for (j = 0; j < n; j++) {
        double h = 1e-6 * (1.0 + fabs(z0[j]));
        for (i = 0; i < n; i++)
            zp[i] = z0[i];
        zp[j] = z0[j] + h;
        m->base.kinematics(zp, p, 0, Qp, 0);
        zp[j] = z0[j] - h;
        m->base.kinematics(zp, p, 0, Qm, 0);
        for (k = 0; k < m->base.ne; k++)
            record(7, fabs((Qp[k] - Qm[k]) / (2 * h) - dQ[k * n + j]), 1e-7 * (1.0 + fabs(dQ[k * n + j])), m->base.name, where);
    }
}

/* z scaled so that element e sits at Q_e = q (one side of its kink). */
static void at_kink(const ssi_dmodel *m, const ssi_real *p, const ssi_real *z, int e, double q, ssi_real *out)
{
    ssi_real Q[NE];
    double s;
    int i;

    m->base.kinematics(z, p, 0, Q, 0);
    s = Q[e] > 0 ? sqrt(q / Q[e]) : 1.0;
    for (i = 0; i < m->base.nz; i++)
        out[i] = (ssi_real)(z[i] * s);
}

/* GSL hybridsj on the same residual, from the same start. */
typedef struct gsl_ctx {
    const ssi_dmodel *m;
    const ssi_real *p;
    double w;
} gsl_ctx;

static int g_f(const gsl_vector *x, void *v, gsl_vector *f)
{
    gsl_ctx *c = v;
    ssi_real z[NZ] = {0}, F[NZ];
    int i;
    for (i = 0; i < c->m->base.nz; i++)
        z[i] = gsl_vector_get(x, (size_t)i);
    c->m->base.residual(c->w, z, c->p, F, 0, 0);
    for (i = 0; i < c->m->base.nz; i++)
        gsl_vector_set(f, (size_t)i, F[i]);
    return GSL_SUCCESS;
}

static int g_fdf(const gsl_vector *x, void *v, gsl_vector *f, gsl_matrix *jm)
{
    gsl_ctx *c = v;
    ssi_real z[NZ] = {0}, F[NZ], J[NZ * NZ];
    int i, j, n = c->m->base.nz;
    for (i = 0; i < n; i++)
        z[i] = gsl_vector_get(x, (size_t)i);
    c->m->base.residual(c->w, z, c->p, F, J, 0);
    for (i = 0; i < n; i++) {
        gsl_vector_set(f, (size_t)i, F[i]);
        for (j = 0; j < n; j++)
            gsl_matrix_set(jm, (size_t)i, (size_t)j, J[i * n + j]);
    }
    return GSL_SUCCESS;
}

static int g_df(const gsl_vector *x, void *v, gsl_matrix *jm)
{
    gsl_vector *f = gsl_vector_alloc(x->size);
    int rc = g_fdf(x, v, f, jm);
    gsl_vector_free(f);
    return rc;
}

static void check_solve(const ssi_dmodel *m, const ssi_real *p, double w, ssi_real *zsol, const char *where)
{
    ssi_real z[NZ];
    int it = 0, rc, i, n = m->base.nz;
    gsl_ctx c = {m, p, w};
    gsl_multiroot_function_fdf fdf = {g_f, g_df, g_fdf, (size_t)n, &c};
    gsl_multiroot_fdfsolver *s = gsl_multiroot_fdfsolver_alloc(gsl_multiroot_fdfsolver_hybridsj, (size_t)n);
    gsl_vector *x0 = gsl_vector_alloc((size_t)n);
    double err = 0, mag = 0;

    for (i = 0; i < n; i++)
        z[i] = 0;
    ssi_dm_elastic_guess(m, p, (ssi_real)w, z);
    for (i = 0; i < n; i++)
        gsl_vector_set(x0, (size_t)i, z[i]);
    rc = ssi_newton_solve(&m->base, p, (ssi_real)w, z, 1e-11, 100, &it);
    if (rc != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): Newton %s at omega %g\n", m->base.name, where, ssi_status_name(rc), w);
    }
    gsl_multiroot_fdfsolver_set(s, &fdf, x0);
    for (i = 0; i < 200; i++) {
        if (gsl_multiroot_fdfsolver_iterate(s))
            break;
        if (gsl_multiroot_test_residual(s->f, 1e-12) == GSL_SUCCESS)
            break;
    }
    for (i = 0; i < n; i++) {
        double d = fabs(gsl_vector_get(s->x, (size_t)i) - z[i]);
        if (d > err)
            err = d;
        if (fabs(z[i]) > mag)
            mag = fabs(z[i]);
    }
    /* both stop at |F| ~ 1e-11..1e-12; J is O(1), so z agrees to ~1e-9 */
    if (!(err <= 1e-8 * (1.0 + mag))) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): Newton and hybridsj differ by %.3g at omega %g\n", m->base.name, where, err, w);
    }
    for (i = 0; i < n; i++)
        zsol[i] = z[i];
    gsl_multiroot_fdfsolver_free(s);
    gsl_vector_free(x0);
}

/* This model at its reduce_in against the model it reduces to. */
static void check_reduction(const ssi_dmodel *m)
{
    const ssi_dmodel *r = ssi_dm_find(m->reduces_to);
    double rin[SSI_DM_NIN_MAX];
    ssi_real p[NP], pr[NP], z[NZ], F[NZ], Fr[NZ], J[NZ * NZ], Jr[NZ * NZ], out[SSI_DM_NOUT_MAX], outr[SSI_DM_NOUT_MAX];
    int i, j, k, n = m->base.nz, trial;

    if (r == 0 || r->base.nz != n) {
        failures++;
        fprintf(stderr, "FAIL %s: reduces-to model %s missing or of another size\n", m->base.name, m->reduces_to);
        return;
    }
    ssi_dm_defaults(r, rin);
    for (i = 0; i < r->n_in; i++) {
        k = ssi_dm_input_index(m, r->inputs[i].name);
        if (k >= 0)
            rin[i] = m->reduce_in[k];
    }
    if (ssi_dm_constants(m, m->reduce_in, p, 0) || ssi_dm_constants(r, rin, pr, 0)) {
        failures++;
        fprintf(stderr, "FAIL %s: constants at the reduction point\n", m->base.name);
        return;
    }
    for (trial = 0; trial < 20; trial++) {
        double w = uni(0.2, 2.5), err = 0, mag = 0;
        for (i = 0; i < n; i++)
            z[i] = uni(-3.0, 3.0);
        m->base.residual(w, z, p, F, J, 0);
        r->base.residual(w, z, pr, Fr, Jr, 0);
        for (i = 0; i < n; i++) {
            err = fmax(err, fabs(F[i] - Fr[i]));
            mag = fmax(mag, fabs(Fr[i]));
            for (j = 0; j < n; j++) {
                err = fmax(err, fabs(J[i * n + j] - Jr[i * n + j]));
                mag = fmax(mag, fabs(Jr[i * n + j]));
            }
        }
        /* the same equations through different but exact eliminations */
        if (!(err <= 1e-12 * mag)) {
            failures++;
            fprintf(stderr, "FAIL %s vs %s: residual differs by %.3g (scale %.3g) at omega %g\n",
                    m->base.name, r->base.name, err, mag, w);
        }
        /* named outputs common to both */
        ssi_dm_outputs(m, z, p, out);
        ssi_dm_outputs(r, z, pr, outr);
        for (i = 0; i < m->nout; i++)
            for (j = 0; j < r->nout; j++)
                if (strcmp(m->outputs[i].name, r->outputs[j].name) == 0 &&
                    !(fabs(out[i] - outr[j]) <= 1e-12 * (1.0 + fabs(outr[j])))) {
                    failures++;
                    fprintf(stderr, "FAIL %s vs %s: output %s %.17g vs %.17g\n", m->base.name,
                            r->base.name, m->outputs[i].name, out[i], outr[j]);
                }
    }
    printf("  %s reduces to %s: residual, Jacobian and outputs agree at 20 points\n", m->base.name, r->base.name);
}

static void check_point(const ssi_dmodel *m, const double *in, const char *where)
{
    static const double omegas[] = {0.35, 0.9, 1.3, 2.2};
    ssi_real p[NP], z[NZ], zk[NZ];
    int bad = 0, rc, k, e;

    rc = ssi_dm_constants(m, in, p, &bad);
    if (rc != SSI_SUCCESS) {
        failures++;
        fprintf(stderr, "FAIL %s (%s): constants rejected (input %d)\n", m->base.name, where, bad);
        return;
    }
    for (k = 0; k < 4; k++) {
        double w = omegas[k];
        check_linear(m, p, w, where);
        check_solve(m, p, w, z, where);
        check_derivatives(m, p, w, z, where);
        for (e = 0; e < m->base.ne; e++) {
            at_kink(m, p, z, e, 1.0 + 1e-3, zk);
            check_derivatives(m, p, w, zk, where);
            at_kink(m, p, z, e, 1.0 - 1e-3, zk);
            check_derivatives(m, p, w, zk, where);
        }
    }
}

int main(void)
{
    int k, c, t;
    double in[SSI_DM_NIN_MAX];

    gsl_set_error_handler_off();
    for (k = 0; k < ssi_dmodel_count; k++) {
        const ssi_dmodel *m = ssi_dmodels[k];
        int f0 = failures;

        ssi_dm_defaults(m, in);
        check_point(m, in, "defaults");
        for (c = 0; c < m->n_check; c++)
            check_point(m, m->checks + c * m->n_in, m->check_names[c]);
        for (t = 0; t < 6; t++) {
            fs_random_inputs(&rng_, m, in);
            check_point(m, in, "random");
        }
        if (m->reduces_to != 0)
            check_reduction(m);
        printf("%-16s ns %d ne %d nf %d, %d check points: %s\n", m->base.name, m->ns, m->base.ne, m->nf,
               m->n_check, failures == f0 ? "ok" : "FAILED");
    }
    for (k = 0; k < NCHECK; k++)
        printf("  worst err/tol %-20s %.3g\n", worst_name[k], worst[k]);
    if (failures)
        printf("%d failures\n", failures);
    return failures ? 1 : 0;
}
