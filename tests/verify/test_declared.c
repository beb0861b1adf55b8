/*
 * verify_declared: the time domain of every declared model
 * (generated/ssi_models.h; adding a model file adds its cases), at its
 * defaults and at every check point of its model file:
 *
 *  - the first-order reduction (runtime/host/dm_timedomain.c) reproduces
 *    the frequency-domain system: (i Omega I - A - B D)^{-1} F against a
 *    direct GSL complex-LU solve of the uneliminated
 *    (-Omega^2 M + i Omega C + K + E diag(ky) D) q = -(ground terms),
 *    every DOF and its rate, at a non-default Omega;
 *  - the harmonic state of the reduced system with KB's describing
 *    functions reproduces KB's unknowns (eq. (25) is the harmonic balance
 *    of the same equations);
 *  - the linear (alpha = 1) time history against the exact linear steady
 *    state (ssi_dm_elastic_guess) to 1e-4 on the named amplitude outputs,
 *    the first harmonics of delta_e and the true peaks, from the KB start
 *    and from rest;
 *  - a nonlinear point (the inputs' own alpha): a steady state is reached
 *    and KB's named amplitudes lie within the documented KB error band;
 *  - a model that `reduces-to` another at some inputs (massive-footing at
 *    m0 = 0, three-element at s = 0) gives that model's time history there,
 *    and massive-footing with a tiny footing mass approaches it;
 *  - a null-space motion without damping and a wrong `massless`
 *    declaration fail with their statuses and messages, never a NaN.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_complex.h>
#include <gsl/gsl_complex_math.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>

#include "dm_timedomain.h"

#define NF SSI_TD_NF_MAX
#define NE SSI_TH_NE_MAX
#define NY SSI_TH_NY_MAX
#define NZ SSI_NZ_MAX

/* The first-order form against the direct solve: both are backward-stable
 * LU solves of systems with condition up to ~1e4 near resonance. */
#define TOL_FREQ 1e-10
/* Harmonic state against KB: as verify_harmonic (Newton stops at 1e-11). */
#define TOL_HARM 1e-8
/* Linear time history against the exact linear solution (issue 10). */
#define TOL_LINEAR 1e-4
/* KB against the time history at a nonlinear point, (X_kb - X_th)/X_th:
 * the documented bounds of docs/verification.md (checked there by
 * verify_bilinear on the paper model): first harmonics 0.30, the bound for
 * Omega >= 0.5 over alpha in {0, 0.1}; KB's ductilities against the true
 * peaks 0.40, the bound over all Omega at alpha = 0.1 (the peaks carry the
 * higher harmonics KB leaves out, also in an element that stays elastic
 * while another yields).  Values below 10 % of the largest of their kind
 * are held to the band times that 10 % (a near-symmetric building's
 * torsion).  A sanity bound: KB errs by tens of per cent. */
#define TOL_BAND 0.30
#define TOL_BAND_PEAK 0.40
/* A model at its reduces-to inputs against the target model: the same
 * equations, so only the steady-state tolerance (1e-7) and rounding. */
#define TOL_REDUCE 1e-6
/* A steady run continued from its end state: the accuracy of the reference
 * (docs/verification.md, about 1e-5): the criterion stops at a change of
 * 1e-7 per cycle, and a slowly contracting transient is farther than that
 * from its limit (rigid torsional: 75 cycles, 2.6e-6). */
#define TOL_RESTART 1e-5
/* A footing mass of 1e-4 M1 (full rank, a stiff extra mode: its time
 * constant m0/C_v is ~1e-6 of the period) against the massless footing:
 * the motion differs by O(m0 Omega^2/K_v), far below the tolerance. */
#define TINY_MASS 1e-4
#define TOL_TINY_MASS 1e-4

/* Frequencies: a non-default one for the frequency check; the linear runs,
 * one below the first resonance (also from rest) and one above; the
 * nonlinear point.  --long (ctest -L long, configured with
 * -DSSI_LONG_TESTS=ON): both on Omega = 0.5, 0.6, ..., 2.4, every linear
 * one from rest too, the nonlinear ones as a survey (check_nonlinear). */
#define OMEGA_FREQ 0.73
static const double omega_linear[] = {0.5, 1.7};
static const double omega_nonlinear[] = {1.1};
#define LONG_N 20
#define LONG_W0 0.5
#define LONG_DW 0.1

static int failures;
/* CPU seconds per kind of check, for the summary. */
static double t_linear, t_nonlinear, t_reduce;
static double worst_freq, worst_harm, worst_lin, worst_band, worst_peak, worst_red,
    worst_restart;

static void fail(const char *fmt, const char *model, const char *where,
                 double err, double tol)
{
    ++failures;
    printf("FAIL %s (%s): ", model, where);
    printf(fmt, err, tol);
    putchar('\n');
}

static void note(double *worst, double e)
{
    if (!(e <= *worst))
        *worst = e;
}

/* ---- the frequency-domain check ----------------------------------------- */
/* Direct solve of the uneliminated system with linear elements:
 * (-W^2 M + i W C + K + E diag(ky) D) q = -(G0 + i W G1 - W^2 G2) ghat,
 * ghat = -acc/W^2 the phasor of g.  q (re, im) of nf DOFs. */
static int direct_solve(const ssi_td_matrices *t, double w, double *qr,
                        double *qi)
{
    const int n = t->nf;
    gsl_matrix_complex *a = gsl_matrix_complex_alloc((size_t)n, (size_t)n);
    gsl_vector_complex *b = gsl_vector_complex_alloc((size_t)n);
    gsl_vector_complex *x = gsl_vector_complex_alloc((size_t)n);
    gsl_permutation *pm = gsl_permutation_alloc((size_t)n);
    const double gh = -t->acc / (w * w);
    int i, j, e, sig, rc;

    for (i = 0; i < n; ++i) {
        for (j = 0; j < n; ++j) {
            double re = -w * w * t->M[i * n + j] + t->K[i * n + j];
            for (e = 0; e < t->ne; ++e)
                re += t->E[i * t->ne + e] * t->ky[e] * t->D[e * n + j];
            gsl_matrix_complex_set(a, (size_t)i, (size_t)j,
                                   gsl_complex_rect(re, w * t->C[i * n + j]));
        }
        gsl_vector_complex_set(b, (size_t)i,
                               gsl_complex_rect(-(t->G0[i] - w * w * t->G2[i]) * gh,
                                                -w * t->G1[i] * gh));
    }
    rc = gsl_linalg_complex_LU_decomp(a, pm, &sig);
    if (rc == 0)
        rc = gsl_linalg_complex_LU_solve(a, pm, b, x);
    for (i = 0; i < n; ++i) {
        qr[i] = GSL_REAL(gsl_vector_complex_get(x, (size_t)i));
        qi[i] = GSL_IMAG(gsl_vector_complex_get(x, (size_t)i));
    }
    gsl_permutation_free(pm);
    gsl_vector_complex_free(x);
    gsl_vector_complex_free(b);
    gsl_matrix_complex_free(a);
    return rc;
}

static void check_freq(const ssi_dmodel *m, const ssi_td_matrices *t,
                       const ssi_dm_td *td, const char *where)
{
    const double w = OMEGA_FREQ;
    double qr[NF], qi[NF], N[2 * NE], big = 0.0, e = 0.0, ebig = 0.0;
    double yr[NY], yi[NY], pr[NF], pi_[NF], dr[NF], di[NF];
    double fr[NE], fi[NE], g3r[3], g3i[3];
    ssi_th_harm h;
    int i, k, rc;

    for (k = 0; k < t->ne; ++k) {
        N[2 * k] = 1.0;
        N[2 * k + 1] = 0.0;
    }
    rc = ssi_th_harmonic_sys(&td->sys, w, N, &h);
    if (rc != SSI_TH_OK || direct_solve(t, w, qr, qi) != 0) {
        fail("harmonic solve failed (%g %g)", m->base.name, where, 0, 0);
        return;
    }
    /* Every DOF q = Tq X and its rate i W q = Tv X + Tvf f + Tvg g3. */
    for (i = 0; i < h.ny; ++i) {
        yr[i] = h.xr[i];
        yi[i] = h.xi[i];
    }
    for (k = 0; k < t->ne; ++k) {
        fr[k] = h.qr[h.nq + k];
        fi[k] = h.qi[h.nq + k];
    }
    g3r[0] = -t->acc / (w * w); /* g = Re(ghat e^{i W tau}) */
    g3i[0] = 0.0;
    g3r[1] = 0.0;               /* g' = i W g             */
    g3i[1] = -t->acc / w;
    g3r[2] = t->acc;            /* g'' = acc              */
    g3i[2] = 0.0;
    ssi_dm_td_dofs(td, yr, fr, g3r, pr, dr);
    ssi_dm_td_dofs(td, yi, fi, g3i, pi_, di);
    for (i = 0; i < t->nf; ++i)
        big = fmax(big, hypot(qr[i], qi[i]));
    for (i = 0; i < t->nf; ++i) {
        e = fmax(e, hypot(pr[i] - qr[i], pi_[i] - qi[i]) / big);
        /* i W (qr + i qi) = -W qi + i W qr */
        e = fmax(e, hypot(dr[i] + w * qi[i], di[i] - w * qr[i]) / (w * big));
    }
    /* Structure amplitudes and element deformations through Qm and D. */
    for (i = 0; i < t->ns; ++i) {
        const int d = t->structure[i];
        ebig = fmax(ebig, hypot(qr[d], qi[d]) / fabs(t->scale[d]));
    }
    for (i = 0; i < t->ns; ++i) {
        const int d = t->structure[i];
        e = fmax(e, hypot(h.qr[i] - qr[d] / t->scale[d],
                          h.qi[i] - qi[d] / t->scale[d]) / ebig);
    }
    note(&worst_freq, e);
    if (!(e <= TOL_FREQ))
        fail("first-order form vs direct solve: rel err %.3g > %.3g",
             m->base.name, where, e, TOL_FREQ);
}

/* ---- KB and the time history ------------------------------------------- */
static int kb_at(const ssi_dmodel *m, const ssi_real *p, double w, ssi_real *z)
{
    ssi_th_kb kb;
    int st = ssi_th_kb_start(&kb, &m->base, p, 0.05);

    if (st == SSI_SUCCESS)
        st = ssi_th_kb_advance(&kb, w, NULL);
    if (st == SSI_SUCCESS)
        memcpy(z, kb.z, sizeof kb.z);
    return st;
}

/* The harmonic state with KB's describing functions against KB's z. */
static void check_harmonic(const ssi_dmodel *m, const ssi_dm_td *td,
                           const ssi_real *p, double w, const ssi_real *z,
                           const char *where)
{
    ssi_real Q[NE];
    double N[2 * NE], big = 0.0, e = 0.0;
    ssi_th_harm h;
    int j;

    m->base.kinematics(z, p, 0, Q, 0);
    for (j = 0; j < m->base.ne; ++j)
        ssi_th_describing(td->sys.alpha[j], sqrt((double)Q[j]), N + 2 * j);
    if (ssi_th_harmonic_sys(&td->sys, w, N, &h) != SSI_TH_OK) {
        fail("harmonic state failed (%g %g)", m->base.name, where, 0, 0);
        return;
    }
    for (j = 0; j < m->ns; ++j)
        big = fmax(big, hypot(z[2 * j], z[2 * j + 1]));
    for (j = 0; j < m->ns; ++j)
        e = fmax(e, hypot(h.qr[j] - z[2 * j], h.qi[j] - z[2 * j + 1]) / big);
    note(&worst_harm, e);
    if (!(e <= TOL_HARM))
        fail("harmonic state vs KB: rel err %.3g > %.3g", m->base.name, where,
             e, TOL_HARM);
}

/* Relative errors of KB's amplitudes against the time history's,
 * (X_kb - X_th)/X_th as `ssi verify` prints them: amplitude outputs (the
 * model's forms on the harmonics) and the first harmonics of delta_e in
 * *eh, the true peaks against KB's ductilities in *ep (nullable); a value
 * below floor_frac of the largest of its kind is measured against
 * floor_frac of that largest. */
static void amp_errors(const ssi_dmodel *m, const ssi_real *p,
                       const ssi_real *z, const ssi_th_result *r,
                       double floor_frac, double *eh, double *ep)
{
    ssi_real okb[SSI_DM_NOUT_MAX], oth[SSI_DM_NOUT_MAX], zth[NZ];
    double bigA = 0.0, bigD = 0.0, bigP = 0.0;
    int i, j;

    *eh = 0.0;
    if (ep != 0)
        *ep = 0.0;
    for (j = 0; j < m->ns; ++j) {
        zth[2 * j] = (ssi_real)r->qr[j];
        zth[2 * j + 1] = (ssi_real)r->qi[j];
    }
    ssi_dm_outputs(m, z, p, okb);
    ssi_dm_outputs(m, zth, p, oth);
    for (i = 0; i < m->nout; ++i) {
        if (m->outputs[i].kind == SSI_OUT_AMP)
            bigA = fmax(bigA, (double)oth[i]);
        if (m->outputs[i].kind == SSI_OUT_DUCTILITY) {
            bigD = fmax(bigD, r->amp[r->nq + m->outputs[i].index]);
            bigP = fmax(bigP, r->peak[m->outputs[i].index]);
        }
    }
    for (i = 0; i < m->nout; ++i) {
        const ssi_output_spec *o = &m->outputs[i];
        const double kb = (double)okb[i];
        double th;
        if (o->kind == SSI_OUT_PHASE)
            continue;
        th = o->kind == SSI_OUT_AMP ? (double)oth[i] : r->amp[r->nq + o->index];
        *eh = fmax(*eh, fabs(kb - th) /
                            fmax(th, floor_frac * (o->kind == SSI_OUT_AMP ? bigA : bigD)));
        if (o->kind == SSI_OUT_DUCTILITY && ep != 0) {
            th = r->peak[o->index];
            *ep = fmax(*ep, fabs(kb - th) / fmax(th, floor_frac * bigP));
        }
    }
}

/* At every ws[] from KB's start; from rest too at the first (all: at
 * every one). */
static void check_linear(const ssi_dmodel *m, const ssi_dm_td *td,
                         const ssi_real *p, const char *where,
                         const double *ws, int nw, int all)
{
    ssi_th_opts o;
    int wi, start;

    ssi_th_opts_default(&o);
    for (wi = 0; wi < nw; ++wi)
        for (start = 0; start < (wi == 0 || all ? 2 : 1); ++start) {
            ssi_real z[NZ];
            ssi_th_result r;
            char at[200];
            double e;
            snprintf(at, sizeof at, "%s, alpha=1, W=%g, start=%s", where,
                     ws[wi], start ? "rest" : "kb");
            if (ssi_dm_elastic_guess(m, p, (ssi_real)ws[wi], z) != SSI_SUCCESS) {
                fail("elastic guess failed (%g %g)", m->base.name, at, 0, 0);
                continue;
            }
            ssi_th_verify_point_sys(&td->sys, &m->base, p, ws[wi], z,
                                    start ? SSI_TH_START_REST : SSI_TH_START_KB,
                                    &o, &r);
            {
                double ep;
                amp_errors(m, p, z, &r, 0.0, &e, &ep);
                e = fmax(e, ep); /* linear: the peak is the amplitude */
            }
            note(&worst_lin, e);
            printf("  %-16s %s: max rel err %.2e (%d cycles)\n", m->base.name, at, e, r.cycles);
            if (r.status != SSI_TH_OK || !(e <= TOL_LINEAR)) {
                ++failures;
                printf("FAIL %s (%s): %s, rel err %.3g > %.3g\n", m->base.name,
                       at, ssi_th_status_name(r.status), e, TOL_LINEAR);
            }
        }
}

static double result_diff(const ssi_dmodel *ma, const ssi_th_result *a,
                          const ssi_dmodel *mb, const ssi_th_result *b);

/* A steady state continued from the run's end state and plastic offsets
 * (tau = cycles T, the forcing's phase 0) stays there: the start-from-a-
 * state API that perturbation and stability runs use. */
static void check_restart(const ssi_dmodel *m, const ssi_dm_td *td, double w,
                          const ssi_th_result *r, const char *where)
{
    ssi_th_opts o;
    ssi_th_init init;
    ssi_th_result r2;
    double e;

    ssi_th_opts_default(&o);
    memcpy(init.x, r->x, sizeof init.x);
    memcpy(init.xp, r->xp, sizeof init.xp);
    ssi_th_run_sys(&td->sys, w, &o, &init, &r2);
    e = result_diff(m, &r2, m, r);
    note(&worst_restart, e);
    if (r2.status != SSI_TH_OK || r2.cycles > r->cycles || !(e >= 0.0 && e <= TOL_RESTART))
        fail("restart from the end state: rel diff %.3g > %.3g (or slower than the first run)",
             m->base.name, where, e, TOL_RESTART);
}

/* strict: the band and a steady state are required; else (the --long
 * survey over Omega, where no band is documented for every model and a
 * response need not be periodic) only a run without integration failure,
 * with exceedances reported as notes. */
static void check_nonlinear(const ssi_dmodel *m, const ssi_dm_td *td,
                            const ssi_real *p, const char *where,
                            const double *ws, int nw, int strict)
{
    ssi_th_opts o;
    ssi_th_kb kb;
    int wi;

    ssi_th_opts_default(&o);
    if (ssi_th_kb_start(&kb, &m->base, p, 0.05) != SSI_SUCCESS) {
        fail("KB start failed (%g %g)", m->base.name, where, 0, 0);
        return;
    }
    for (wi = 0; wi < nw; ++wi) {
        ssi_th_result r;
        double e, ep;
        if (ssi_th_kb_advance(&kb, ws[wi], NULL) != SSI_SUCCESS) {
            fail("KB continuation failed (%g %g)", m->base.name, where, 0, 0);
            return;
        }
        check_harmonic(m, td, p, ws[wi], kb.z, where);
        ssi_th_verify_point_sys(&td->sys, &m->base, p, ws[wi], kb.z,
                                SSI_TH_START_KB, &o, &r);
        amp_errors(m, p, kb.z, &r, 0.1, &e, &ep);
        note(&worst_band, e);
        note(&worst_peak, ep);
        printf("  %-16s %-24s W=%g: KB error, first harmonics %.3g, true "
               "peaks %.3g (%d cycles, %s)\n", m->base.name, where, ws[wi], e,
               ep, r.cycles, ssi_th_status_name(r.status));
        if (strict && wi == 0 && r.status == SSI_TH_OK)
            check_restart(m, td, ws[wi], &r, where);
        if (r.status != SSI_TH_OK || !(e <= TOL_BAND) || !(ep <= TOL_BAND_PEAK)) {
            const int hard = strict || (r.status != SSI_TH_OK && r.status != SSI_TH_NOSTEADY);
            failures += hard;
            printf("%s %s (%s, W=%g): %s, KB error %.3g (band %.3g), vs "
                   "true peaks %.3g (band %.3g)\n", hard ? "FAIL" : "note",
                   m->base.name, where, ws[wi], ssi_th_status_name(r.status),
                   e, TOL_BAND, ep, TOL_BAND_PEAK);
        }
    }
}

/* ---- reductions to another model ---------------------------------------- */
/* in2 = the inputs of m2 taking the values of the same name in in1. */
static void map_inputs(const ssi_dmodel *m1, const double *in1,
                       const ssi_dmodel *m2, double *in2)
{
    int i;

    ssi_dm_defaults(m2, in2);
    for (i = 0; i < m2->n_in; ++i) {
        int k = ssi_dm_input_index(m1, m2->inputs[i].name);
        if (k >= 0)
            in2[i] = in1[k];
    }
}

/* Time history of m at in from KB's start at w (nullable out: td). */
static int run_at(const ssi_dmodel *m, const double *in, double w,
                  ssi_th_result *r, ssi_dm_td *td)
{
    ssi_real p[SSI_DM_NP_MAX], z[NZ];
    ssi_th_opts o;
    int bad;

    ssi_th_opts_default(&o);
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS ||
        ssi_dm_td_build(m, p, td) != SSI_TH_OK || kb_at(m, p, w, z) != SSI_SUCCESS)
        return -1;
    return ssi_th_verify_point_sys(&td->sys, &m->base, p, w, z,
                                   SSI_TH_START_KB, &o, r);
}

/* Largest difference of the structure harmonics and of the harmonics and
 * peaks of b's elements (matched by name in a), relative to the largest;
 * -1 when b has an element a lacks or the structures differ. */
static double result_diff(const ssi_dmodel *ma, const ssi_th_result *a,
                          const ssi_dmodel *mb, const ssi_th_result *b)
{
    double big = 0.0, e = 0.0;
    int k, j;

    if (a->nq != b->nq)
        return -1.0;
    for (k = 0; k < b->nq + b->ne; ++k)
        big = fmax(big, b->amp[k]);
    for (k = 0; k < b->nq; ++k)
        e = fmax(e, hypot(a->qr[k] - b->qr[k], a->qi[k] - b->qi[k]) / big);
    for (k = 0; k < b->ne; ++k) {
        const int ka = b->nq + k;
        for (j = 0; j < ma->base.ne; ++j)
            if (strcmp(ma->element_names[j], mb->element_names[k]) == 0)
                break;
        if (j == ma->base.ne)
            return -1.0;
        e = fmax(e, hypot(a->qr[a->nq + j] - b->qr[ka],
                          a->qi[a->nq + j] - b->qi[ka]) / big);
        e = fmax(e, fabs(a->peak[j] - b->peak[k]) / big);
    }
    return e;
}

static void check_reduction(const ssi_dmodel *m)
{
    const ssi_dmodel *t = ssi_dm_find(m->reduces_to);
    double in2[SSI_DM_NIN_MAX];
    ssi_th_result ra, rb;
    ssi_dm_td ta, tb;
    double e;
    int mi;

    if (t == 0) {
        fail("reduces-to model missing (%g %g)", m->base.name, m->reduces_to, 0, 0);
        return;
    }
    map_inputs(m, m->reduce_in, t, in2);
    if (run_at(m, m->reduce_in, 0.8, &ra, &ta) != SSI_TH_OK ||
        run_at(t, in2, 0.8, &rb, &tb) != SSI_TH_OK) {
        fail("time history at the reduces-to inputs failed (%g %g)",
             m->base.name, m->reduces_to, 0, 0);
        return;
    }
    e = result_diff(m, &ra, t, &rb);
    note(&worst_red, e < 0.0 ? HUGE_VAL : e);
    printf("  %-16s at its reduces-to inputs (rank %d of %d, ny %d) vs %s "
           "(rank %d, ny %d): max rel diff %.3g\n", m->base.name, ta.rank,
           ta.nf, ta.sys.ny, t->base.name, tb.rank, tb.sys.ny, e);
    if (!(e >= 0.0 && e <= TOL_REDUCE))
        fail("time history vs the reduced-to model: %.3g > %.3g",
             m->base.name, m->reduces_to, e, TOL_REDUCE);
    /* A tiny footing mass: full rank, a stiff extra mode, and the same
     * motion to O(m0).  Only for a model whose reduces-to input is a mass. */
    mi = ssi_dm_input_index(m, "footing-mass-ratio");
    if (mi >= 0) {
        double in[SSI_DM_NIN_MAX];
        ssi_th_result rc;
        ssi_dm_td tc;
        memcpy(in, m->reduce_in, (size_t)m->n_in * sizeof in[0]);
        in[mi] = TINY_MASS;
        if (run_at(m, in, 0.8, &rc, &tc) != SSI_TH_OK) {
            fail("time history with a tiny footing mass failed (%g %g)", m->base.name,
                 "tiny mass", 0, 0);
            return;
        }
        e = result_diff(m, &rc, t, &rb);
        printf("  %-16s with footing mass %g (rank %d, ny %d) vs %s: max "
               "rel diff %.3g\n", m->base.name, TINY_MASS, tc.rank, tc.sys.ny,
               t->base.name, e);
        if (tc.rank <= ta.rank || !(e >= 0.0 && e <= TOL_TINY_MASS))
            fail("tiny footing mass: rel diff %.3g > %.3g (or rank not full)",
                 m->base.name, "tiny mass", e, TOL_TINY_MASS);
    }
}

/* ---- failures that must be reported, not integrated -------------------- */
static void check_refusals(void)
{
    const ssi_dmodel *m = ssi_dm_find("paper");
    double in[SSI_DM_NIN_MAX];
    ssi_real p[SSI_DM_NP_MAX];
    ssi_td_matrices t, u;
    ssi_dm_td td;
    int bad, i, rc, named = 0;

    if (m == 0) {
        printf("note: no declared paper model; refusal checks skipped\n");
        return;
    }
    ssi_dm_defaults(m, in);
    if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS ||
        ssi_td_matrices_get(m, p, &t, 0, 0) != SSI_TH_OK) {
        fail("paper matrices (%g %g)", "paper", "refusals", 0, 0);
        return;
    }
    /* No damping on theta_0 and theta (columns of C zero): the null-space
     * motion theta_0 = -theta (the floor's twist fixed, no inertia) is
     * undamped. */
    u = t;
    for (i = 0; i < u.nf; ++i)
        if (strcmp(u.dof_names[i], "theta_0") == 0 || strcmp(u.dof_names[i], "theta") == 0) {
            int j;
            for (j = 0; j < u.nf; ++j)
                u.C[j * u.nf + i] = 0.0;
            named++;
        }
    rc = ssi_td_reduce(&u, &td);
    printf("  undamped twist: %s: %s\n", ssi_th_status_name(rc), td.msg);
    if (named != 2 || rc != SSI_TH_ESINGULAR || strstr(td.msg, "theta_0") == 0 ||
        (strstr(td.msg, "theta 1") == 0 && strstr(td.msg, "theta -1") == 0))
        fail("undamped massless motion not refused by name (%g %g)", "paper",
             "refusals", 0, 0);
    /* Every DOF declared massless contradicts M's rank. */
    u = t;
    for (i = 0; i < u.nf; ++i)
        u.massless[i] = 1;
    rc = ssi_td_reduce(&u, &td);
    printf("  all massless: %s: %s\n", ssi_th_status_name(rc), td.msg);
    if (rc != SSI_TH_EBADMODEL || strstr(td.msg, "declared massless") == 0)
        fail("wrong massless declaration not refused (%g %g)", "paper",
             "refusals", 0, 0);
}

int main(int argc, char **argv)
{
    const int lng = argc > 1 && strcmp(argv[1], "--long") == 0;
    double grid[LONG_N];
    const double *wl = lng ? grid : omega_linear, *wn = lng ? grid : omega_nonlinear;
    const int nl = lng ? LONG_N : (int)(sizeof omega_linear / sizeof omega_linear[0]);
    const int nn = lng ? LONG_N : (int)(sizeof omega_nonlinear / sizeof omega_nonlinear[0]);
    int k, c;

    for (k = 0; k < LONG_N; ++k)
        grid[k] = LONG_W0 + LONG_DW * k;

    for (k = 0; k < ssi_dmodel_count; ++k) {
        const ssi_dmodel *m = ssi_dmodels[k];
        const int ia = ssi_dm_input_index(m, "alpha");

        for (c = -1; c < m->n_check; ++c) {
            double in[SSI_DM_NIN_MAX];
            ssi_real p[SSI_DM_NP_MAX];
            ssi_td_matrices t;
            ssi_dm_td td;
            char where[160];
            clock_t t0;
            int bad, rc;

            if (c < 0) {
                ssi_dm_defaults(m, in);
                snprintf(where, sizeof where, "defaults");
            } else {
                memcpy(in, m->checks + c * m->n_in, (size_t)m->n_in * sizeof in[0]);
                snprintf(where, sizeof where, "check %s", m->check_names[c]);
            }
            if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS ||
                ssi_td_matrices_get(m, p, &t, 0, 0) != SSI_TH_OK) {
                fail("constants or matrices (%g %g)", m->base.name, where, 0, 0);
                continue;
            }
            rc = ssi_td_reduce(&t, &td);
            if (rc != SSI_TH_OK) {
                ++failures;
                printf("FAIL %s (%s): reduction %s: %s\n", m->base.name, where,
                       ssi_th_status_name(rc), td.msg);
                continue;
            }
            printf("%-16s %-24s nf %d, rank(M) %d, ny %d, damping rcond %.2g\n",
                   m->base.name, where, td.nf, td.rank, td.sys.ny, td.damp_rcond);
            check_freq(m, &t, &td, where);
            t0 = clock();
            check_nonlinear(m, &td, p, where, wn, nn, !lng);
            t_nonlinear += (double)(clock() - t0) / CLOCKS_PER_SEC;
            if (ia < 0) {
                printf("note: %s has no input 'alpha': linear time history "
                       "skipped\n", m->base.name);
                continue;
            }
            in[ia] = 1.0;
            if (ssi_dm_constants(m, in, p, &bad) != SSI_SUCCESS ||
                ssi_dm_td_build(m, p, &td) != SSI_TH_OK) {
                fail("alpha = 1 constants (%g %g)", m->base.name, where, 0, 0);
                continue;
            }
            t0 = clock();
            check_linear(m, &td, p, where, wl, nl, lng);
            t_linear += (double)(clock() - t0) / CLOCKS_PER_SEC;
        }
        if (m->reduces_to != 0) {
            clock_t t0 = clock();
            check_reduction(m);
            t_reduce += (double)(clock() - t0) / CLOCKS_PER_SEC;
        }
    }
    check_refusals();
    printf("verify_declared: worst first-order vs direct %.2e (tol %g), "
           "harmonic vs KB %.2e (tol %g), linear time history %.2e (tol %g), "
           "KB vs nonlinear time history %.3g (band %g), vs true peaks %.3g "
           "(band %g), reduces-to %.2e (tol %g), restart %.2e (tol %g)\n",
           worst_freq, TOL_FREQ, worst_harm, TOL_HARM, worst_lin, TOL_LINEAR,
           worst_band, TOL_BAND, worst_peak, TOL_BAND_PEAK, worst_red,
           TOL_REDUCE, worst_restart, TOL_RESTART);
    printf("verify_declared: CPU s: linear time histories %.1f, nonlinear %.1f, "
           "reduces-to %.1f\n", t_linear, t_nonlinear, t_reduce);
    printf("verify_declared: %s\n", failures == 0 ? "PASS" : "FAIL");
    return failures != 0;
}
