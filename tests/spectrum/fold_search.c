/*
 * ssi_fold_search: searches the paper's parameter box for folds of the
 * building model's frequency response (docs/folds.md).  A Latin hypercube
 * of cases, each continued over Omega in [0.05, 3]; every located fold is
 * confirmed independently by a sign change of det J between its neighbours.
 * Usage: ssi_fold_search [--cases N] [--seed S] [--variant NAME] [--check]
 *        [--list] [--corners]   (--check: exit 1 if a continuation failed
 *        or a fold is not confirmed; --list: one line per case; --corners:
 *        the 2^7 vertices of the box instead of the hypercube)
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_linalg.h>

#include "spectest.h"
#include "spectrum.h"

/* The box (brief; zeta is not bounded there: 0.02..0.10 covers the paper's
 * 0.05 with a factor 2.5 either way, zeta_x = zeta_theta). */
#define NDIM 7
static const char *const dim_name[NDIM] = {"alpha", "zeta", "ga", "ebar",
                                           "omega_theta", "chi", "h_ratio"};
static const double lo[NDIM] = {0.0, 0.02, 0.25, 0.0, 0.5, 3.0, 1.0};
static const double hi[NDIM] = {1.0, 0.10, 4.0, 0.3, 1.5, 100.0, 4.0};

static uint64_t rng;
static double uni01(void)
{
    uint64_t z = (rng += UINT64_C(0x9E3779B97F4A7C15));
    z = (z ^ (z >> 30)) * UINT64_C(0xBF58476D1CE4E5B9);
    z = (z ^ (z >> 27)) * UINT64_C(0x94D049BB133111EB);
    z ^= z >> 31;
    return (double)(z >> 11) / 9007199254740992.0;
}

static double det4(const double *J)
{
    double a[16];
    gsl_matrix_view m = gsl_matrix_view_array(a, 4, 4);
    gsl_permutation *p = gsl_permutation_alloc(4);
    int s;
    double d;

    memcpy(a, J, sizeof a);
    gsl_linalg_LU_decomp(&m.matrix, p, &s);
    d = gsl_linalg_LU_det(&m.matrix, s);
    gsl_permutation_free(p);
    return d;
}

struct ctx {
    const ssi_model *m;
    const double *p;
    double prev_det, fold_det_before;
    int have_prev, pending_fold, confirmed, unconfirmed;
    int unstable_points;
};

static int row_cb(const ssi_spec_row *r, void *user)
{
    struct ctx *c = (struct ctx *)user;
    double F[4], J[16], d;

    if (r->status != SSI_SUCCESS)
        return 0;
    c->m->residual(r->omega, r->z, c->p, F, J, NULL);
    d = det4(J);
    c->unstable_points += r->stable == 0;
    if (r->kind == SSI_CONT_FOLD) {
        c->pending_fold = 1;
        c->fold_det_before = c->prev_det;
        return 0;
    }
    if (c->pending_fold) {
        /* det J changes sign across a simple fold. */
        if ((d > 0.0) != (c->fold_det_before > 0.0))
            c->confirmed++;
        else
            c->unconfirmed++;
        c->pending_fold = 0;
    }
    c->prev_det = d;
    c->have_prev = 1;
    return 0;
}

int main(int argc, char **argv)
{
    int ncases = 200, check = 0, list = 0, corners = 0, i, k, d;
    unsigned long seed = 1;
    const ssi_model *m = &ssi_model_paper;
    double (*u)[NDIM];
    int *perm;
    long total_points = 0;
    int total_folds = 0, cases_with_folds = 0, failures = 0, unconfirmed = 0;
    int unstable_cases = 0;

    for (i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--cases") == 0 && i + 1 < argc)
            ncases = atoi(argv[++i]);
        else if (strcmp(argv[i], "--seed") == 0 && i + 1 < argc)
            seed = strtoul(argv[++i], NULL, 10);
        else if (strcmp(argv[i], "--variant") == 0 && i + 1 < argc) {
            const char *n = argv[++i];
            m = NULL;
            for (k = 0; k < ssi_model_count; k++)
                if (strcmp(ssi_models[k]->name, n) == 0)
                    m = ssi_models[k];
            if (m == NULL) {
                fprintf(stderr, "ssi_fold_search: --variant: unknown '%s'\n", n);
                return 2;
            }
        } else if (strcmp(argv[i], "--check") == 0)
            check = 1;
        else if (strcmp(argv[i], "--list") == 0)
            list = 1;
        else if (strcmp(argv[i], "--corners") == 0)
            corners = 1;
        else {
            fprintf(stderr, "usage: ssi_fold_search [--cases N] [--seed S] "
                            "[--variant NAME] [--check] [--list]\n");
            return 2;
        }
    }
    if (ncases < 1 || ncases > 100000) {
        fprintf(stderr, "ssi_fold_search: --cases: expected 1..100000\n");
        return 2;
    }
    if (corners)
        ncases = 1 << NDIM;
    rng = seed;
    /* Latin hypercube: per dimension a random permutation of the strata. */
    u = malloc(sizeof *u * (size_t)ncases);
    perm = malloc(sizeof *perm * (size_t)ncases);
    if (u == NULL || perm == NULL)
        return 1;
    for (d = 0; d < NDIM; d++) {
        for (k = 0; k < ncases; k++)
            perm[k] = k;
        for (k = ncases - 1; k > 0; k--) {
            int j = (int)(uni01() * (k + 1)), t;
            if (j > k)
                j = k;
            t = perm[k];
            perm[k] = perm[j];
            perm[j] = t;
        }
        for (k = 0; k < ncases; k++)
            u[k][d] = corners ? ((k >> d) & 1 ? hi[d] : lo[d])
                              : lo[d] + (hi[d] - lo[d]) *
                                            (perm[k] + uni01()) / ncases;
    }

    if (corners)
        printf("fold search: the %d vertices of the box, variant %s, "
               "Omega in [0.05, 3]\n", ncases, m->name);
    else
        printf("fold search: %d cases (Latin hypercube, seed %lu), variant "
               "%s, Omega in [0.05, 3]\n", ncases, seed, m->name);
    for (k = 0; k < ncases; k++) {
        ssi_inputs in;
        double p[SSI_NP];
        ssi_spec_opts o;
        ssi_spec_summary sum;
        struct ctx c;
        int rc;

        ssi_inputs_default(&in);
        in.alpha = u[k][0];
        in.zeta_x = in.zeta_theta = u[k][1];
        in.ga = u[k][2];
        in.ebar = u[k][3];
        in.omega_theta = u[k][4];
        in.chi = u[k][5];
        in.h_ratio = u[k][6];
        rc = ssi_constants(m, &in, p);
        if (rc != SSI_SUCCESS) {
            printf("case %d: constants: %s\n", k, ssi_strerror(rc));
            failures++;
            continue;
        }
        memset(&c, 0, sizeof c);
        c.m = m;
        c.p = p;
        ssi_spec_opts_default(&o);
        rc = ssi_spectrum_cont(m, p, &o, NULL, row_cb, &c, &sum);
        total_points += sum.points;
        total_folds += sum.folds;
        cases_with_folds += sum.folds > 0;
        unconfirmed += c.unconfirmed + c.pending_fold;
        unstable_cases += c.unstable_points > 0;
        if (rc != SSI_SUCCESS)
            failures++;
        if (list || sum.folds > 0 || rc != SSI_SUCCESS) {
            printf("case %3d:", k);
            for (d = 0; d < NDIM; d++)
                printf(" %s=%.17g", dim_name[d], u[k][d]);
            printf(": %d points, %d folds", sum.points, sum.folds);
            for (i = 0; i < sum.folds && i < SSI_SPEC_MAX_FOLDS; i++)
                printf("%s%.6f", i ? ", " : " at Omega = ", sum.fold_omega[i]);
            printf(", %d unstable points", c.unstable_points);
            if (rc != SSI_SUCCESS)
                printf(", FAILED: %s after Omega = %.10g",
                       ssi_status_name(rc), sum.omega_reached);
            printf("\n");
        }
    }
    printf("summary: %d cases, %ld points, %d failed, %d cases with folds, "
           "%d folds (%d not confirmed by det J), %d cases with unstable "
           "points\n", ncases, total_points, failures, cases_with_folds,
           total_folds, unconfirmed, unstable_cases);
    free(u);
    free(perm);
    if (check && (failures > 0 || unconfirmed > 0))
        return 1;
    return 0;
}
