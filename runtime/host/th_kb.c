/*
 * ssi host: the KB side of a verification, natural-parameter continuation
 * of the KB solution (eq. (21) unknowns) up a frequency list with fold
 * jumps, for the built-in variants and declared models alike, and one
 * verification point (the time history started on KB's harmonic state or
 * from rest); see timehistory.h.
 */
#include "timehistory.h"

#include <math.h>
#include <string.h>

#define KB_MAX_STEP 0.005
#define KB_MAX_HALVINGS 12
#define KB_FTOL 1e-11
#define KB_MAX_ITER 60

/* The linear (elastic) solution at omega: ssi_linear_guess for the building
 * variants, ssi_elastic_guess (one Newton step from z = 0, where every
 * element is elastic) for any other model. */
static int kb_elastic(const ssi_model *m, const ssi_real *p, double omega,
                      ssi_real *z)
{
    return ssi_model_is_builtin(m) && m->nz == 4
               ? ssi_linear_guess(m, p, (ssi_real)omega, z)
               : ssi_elastic_guess(m, p, (ssi_real)omega, z);
}

static int kb_solve(const ssi_th_kb *k, double omega, ssi_real *z)
{
    int i, st = ssi_newton_solve(k->m, k->p, (ssi_real)omega, z,
                                 (ssi_real)KB_FTOL, KB_MAX_ITER, 0);
    if (st == SSI_SUCCESS)
        for (i = 0; i < k->m->nz; ++i)
            if (!isfinite((double)z[i]))
                st = SSI_ENONFINITE;
    return st;
}

int ssi_th_kb_start(ssi_th_kb *k, const ssi_model *m, const ssi_real *p,
                    double omega0)
{
    int st;

    k->m = m;
    k->p = p;
    k->jumps = 0;
    k->omega = omega0;
    if (m == 0 || m->nz < 1 || m->nz > SSI_NZ_MAX || m->residual == 0 ||
        m->kinematics == 0 || m->ne < 1 || m->ne > SSI_TH_NE_MAX)
        return SSI_EBADMODEL;
    st = kb_elastic(m, p, omega0, k->z);
    if (st == SSI_SUCCESS)
        st = kb_solve(k, omega0, k->z);
    return st;
}

/* Sum of the element amplitudes |delta_e|/yield_e (A3 + A4 for the
 * building variants). */
static double kb_size(const ssi_th_kb *k, const ssi_real *z)
{
    ssi_real Q[SSI_TH_NE_MAX];
    double s = 0.0;
    int e;

    k->m->kinematics(z, k->p, 0, Q, 0);
    for (e = 0; e < k->m->ne; ++e)
        s += sqrt((double)Q[e]);
    return s;
}

int ssi_th_kb_advance(ssi_th_kb *k, double omega, int *jumped)
{
    double cur = k->omega, hstep = KB_MAX_STEP;
    ssi_real z[SSI_NZ_MAX], trial[SSI_NZ_MAX];
    int halvings = 0, st, jumps = 0;

    if (jumped != 0)
        *jumped = 0;
    if (!(omega >= cur))
        return SSI_EBADPARAM;
    memcpy(z, k->z, sizeof z);
    while (cur < omega) {
        double next = omega - cur <= hstep * (1.0 + 1e-9) ? omega : cur + hstep;
        memcpy(trial, z, sizeof trial);
        st = kb_solve(k, next, trial);
        if (st == SSI_SUCCESS) {
            memcpy(z, trial, sizeof z);
            cur = next;
            halvings = 0;
            hstep = KB_MAX_STEP;
            continue;
        }
        if (halvings < KB_MAX_HALVINGS) {
            ++halvings;
            hstep *= 0.5;
            continue;
        }
        {
            /* A fold: jump down to the lower branch at the next point. */
            static const double scale[] = {0.9, 0.75, 0.6, 0.45, 0.3, 0.2, 0.1};
            const double size = kb_size(k, z);
            size_t i;
            int found = 0;
            next = omega - cur <= KB_MAX_STEP ? omega : cur + KB_MAX_STEP;
            for (i = 0; i <= sizeof scale / sizeof scale[0] && !found; ++i) {
                int j;
                if (i < sizeof scale / sizeof scale[0]) {
                    for (j = 0; j < k->m->nz; ++j)
                        trial[j] = (ssi_real)(scale[i] * (double)z[j]);
                } else if (kb_elastic(k->m, k->p, next, trial) !=
                           SSI_SUCCESS) {
                    break;
                }
                if (kb_solve(k, next, trial) == SSI_SUCCESS &&
                    kb_size(k, trial) < size)
                    found = 1;
            }
            if (!found)
                return st;
            memcpy(z, trial, sizeof z);
            cur = next;
            halvings = 0;
            hstep = KB_MAX_STEP;
            ++jumps;
        }
    }
    memcpy(k->z, z, sizeof z);
    k->omega = omega;
    k->jumps += jumps;
    if (jumped != 0)
        *jumped = jumps > 0;
    return SSI_SUCCESS;
}

int ssi_th_verify_point_sys(const ssi_th_sys *s, const ssi_model *m,
                            const ssi_real *p, double omega, const ssi_real *z,
                            int start, const ssi_th_opts *o, ssi_th_result *r)
{
    ssi_th_init init;

    if (start == SSI_TH_START_KB) {
        ssi_real Q[SSI_TH_NE_MAX];
        double N[2 * SSI_TH_NE_MAX];
        ssi_th_harm h;
        int st = SSI_TH_OK, e;

        if (z == 0 || m == 0 || m->kinematics == 0 || m->ne != s->ne)
            st = z == 0 ? SSI_TH_EBADPARAM : SSI_TH_EBADMODEL;
        if (st == SSI_TH_OK) {
            m->kinematics(z, p, 0, Q, 0);
            for (e = 0; e < s->ne; ++e)
                ssi_th_describing(s->alpha[e], sqrt((double)Q[e]), N + 2 * e);
            st = ssi_th_harmonic_sys(s, omega, N, &h);
        }
        if (st != SSI_TH_OK)
            return ssi_th_fail(r, st);
        ssi_th_init_harmonic_sys(s, &h, &init);
    } else {
        ssi_th_init_rest(m, &init);
    }
    return ssi_th_run_sys(s, omega, o, &init, r);
}

int ssi_th_verify_point(const ssi_model *m, const ssi_real *p, double omega,
                        const ssi_real *z, int start, const ssi_th_opts *o,
                        ssi_th_result *r)
{
    ssi_th_sys s;

    if (ssi_th_sys_variant(m, p, &s) != SSI_TH_OK)
        return ssi_th_fail(r, SSI_TH_EBADMODEL);
    return ssi_th_verify_point_sys(&s, m, p, omega, z, start, o, r);
}
