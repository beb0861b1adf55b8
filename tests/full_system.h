/*
 * Shared by the tests of declared models: random inputs inside a model's
 * ranges, and the full, uneliminated frequency-domain system of a model
 * (ssi_dmodel.td_matrices) with its GSL complex-LU solve, the independent
 * path that never uses the elimination of derive/.
 */
#ifndef SSI_FULL_SYSTEM_H
#define SSI_FULL_SYSTEM_H

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_linalg.h>

#include "ssi_declared.h"
#include "testutil.h"

#define FS_NF SSI_DM_NF_MAX
#define FS_NE SSI_DM_NE_MAX

/* Random inputs inside every range (finite stand-ins for infinite ends). */
static inline void fs_random_inputs(tu_rng *rng, const ssi_dmodel *m, double *in)
{
    int i;

    ssi_dm_defaults(m, in);
    for (i = 0; i < m->n_in; i++) {
        double lo, hi, d = m->inputs[i].def;

        ssi_dm_range(m, in, i, &lo, 0, &hi, 0);
        if (!isfinite(hi))
            hi = d > 0 ? 3.0 * d : 1.0;
        if (!isfinite(lo))
            lo = -hi;
        in[i] = lo + (hi - lo) * tu_uniform(rng, 0.05, 0.95);
    }
    /* an end that refers to an input sampled after it */
    for (i = 0; i < m->n_in; i++) {
        double lo, hi;
        int lc, hc;

        ssi_dm_range(m, in, i, &lo, &lc, &hi, &hc);
        if (!(in[i] < hi) || !(in[i] > lo))
            in[i] = lo + (hi - lo) * 0.5;
    }
}

/* Full system at omega: A = K + i omega C - omega^2 M (rows as declared). */
typedef struct full {
    int nf, ne;
    double M[FS_NF * FS_NF], C[FS_NF * FS_NF], K[FS_NF * FS_NF], G0[FS_NF], G1[FS_NF], G2[FS_NF];
    double E[FS_NF * FS_NE], D[FS_NE * FS_NF], ky[FS_NE], scale[FS_NF], acc;
} full;

static inline void full_get(const ssi_dmodel *m, const ssi_real *p, full *f)
{
    f->nf = m->nf;
    f->ne = m->base.ne;
    m->td_matrices(p, f->M, f->C, f->K, f->G0, f->G1, f->G2, f->E, f->D, f->ky, f->scale, &f->acc);
}

/* Solve A x = b for the full system (linear springs when springs != 0). */
static inline int full_solve(const full *f, double w, int springs, const gsl_complex *b, gsl_complex *x)
{
    int n = f->nf, i, j, e, s;
    gsl_matrix_complex *A = gsl_matrix_complex_alloc((size_t)n, (size_t)n);
    gsl_vector_complex *bv = gsl_vector_complex_alloc((size_t)n);
    gsl_vector_complex *xv = gsl_vector_complex_alloc((size_t)n);
    gsl_permutation *P = gsl_permutation_alloc((size_t)n);

    for (i = 0; i < n; i++) {
        for (j = 0; j < n; j++) {
            double re = f->K[i * n + j] - w * w * f->M[i * n + j], im = w * f->C[i * n + j];

            if (springs)
                for (e = 0; e < f->ne; e++)
                    re += f->E[i * f->ne + e] * f->ky[e] * f->D[e * n + j];
            gsl_matrix_complex_set(A, (size_t)i, (size_t)j, gsl_complex_rect(re, im));
        }
        gsl_vector_complex_set(bv, (size_t)i, b[i]);
    }
    gsl_linalg_complex_LU_decomp(A, P, &s);
    gsl_linalg_complex_LU_solve(A, P, bv, xv);
    for (i = 0; i < n; i++)
        x[i] = gsl_vector_complex_get(xv, (size_t)i);
    gsl_matrix_complex_free(A);
    gsl_vector_complex_free(bv);
    gsl_vector_complex_free(xv);
    gsl_permutation_free(P);
    return 0;
}

static inline gsl_complex cx(const ssi_real *v) { return gsl_complex_rect(v[0], v[1]); }

/* The ground's contribution -(G0 g + G1 g' + G2 g'') for g'' = acc e^{iwt}. */
static inline void ground_rhs(const full *f, double w, gsl_complex *b)
{
    int i;
    for (i = 0; i < f->nf; i++) {
        gsl_complex g = gsl_complex_rect(-f->acc / (w * w), 0.0);           /* g   */
        gsl_complex gd = gsl_complex_mul(gsl_complex_rect(0.0, w), g);     /* g'  */
        gsl_complex t = gsl_complex_mul_real(g, f->G0[i]);
        t = gsl_complex_add(t, gsl_complex_mul_real(gd, f->G1[i]));
        t = gsl_complex_add(t, gsl_complex_rect(f->G2[i] * f->acc, 0.0));
        b[i] = gsl_complex_negative(t);
    }
}

#endif
