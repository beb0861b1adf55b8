/*
 * ssi core: response quantities (amplitudes and phases) from the production
 * unknowns, the inverse polar map, and the linear and elastic initial
 * guesses.
 */
#include "ssi_core.h"

/* sqrt(a^2 + b^2) scaled by the larger magnitude, so large amplitudes near
 * resonance do not overflow (float builds especially). */
static ssi_real ssi_hypot(ssi_real a, ssi_real b)
{
    ssi_real x = SSI_FABS(a), y = SSI_FABS(b), t;

    if (isnan(x) || isnan(y))
        return x + y;
    if (isinf(x) || isinf(y))
        return x > y ? x : y;
    if (x < y) {
        t = x;
        x = y;
        y = t;
    }
    if (x == SSI_C(0.0))
        return SSI_C(0.0);
    t = y / x;
    return x * SSI_SQRT(SSI_C(1.0) + t * t);
}

/*
 * z = (A1 cos Phi1, A1 sin Phi1, A2 cos Phi2, A2 sin Phi2) per eq. (21);
 * the element amplitudes A3, A4 (eq. (23a,b)) are |delta_e|/delta_y from the
 * model's generated kinematics, so no deformation is written here.
 */
void ssi_response(const ssi_model *m, const ssi_real *p, const ssi_real *z,
                  ssi_real *out)
{
    ssi_real Q[2] = { SSI_C(0.0), SSI_C(0.0) };
    int e;

    out[0] = ssi_hypot(z[0], z[1]);
    out[1] = SSI_ATAN2(z[1], z[0]);
    out[2] = ssi_hypot(z[2], z[3]);
    out[3] = SSI_ATAN2(z[3], z[2]);
    if (m != 0 && m->kinematics != 0 && m->ne == 2)
        m->kinematics(z, p, 0, Q, 0);
    for (e = 0; e < 2; e++)
        out[4 + e] = (m != 0 && m->kinematics != 0 && m->ne == 2)
                         ? SSI_SQRT(Q[e]) : (ssi_real)NAN;
}

void ssi_polar_to_z(const ssi_real *y, ssi_real *z)
{
    z[0] = y[0] * SSI_COS(y[1]);
    z[1] = y[0] * SSI_SIN(y[1]);
    z[2] = y[2] * SSI_COS(y[3]);
    z[3] = y[2] * SSI_SIN(y[3]);
}

/*
 * With alpha = 1 the bilinear springs are linear, so the residual is affine
 * in z and one Newton step from z = 0 is exact.  Using the model's own
 * residual keeps this free of hand-typed formulas.
 */
int ssi_model_is_builtin(const ssi_model *m)
{
    return m != 0 && m->np == SSI_NP && m->param_names == ssi_building_param_names;
}

int ssi_linear_guess(const ssi_model *m, const ssi_real *p, ssi_real omega,
                     ssi_real *z)
{
    ssi_real pl[SSI_NP];
    ssi_real zero[4] = { SSI_C(0.0), SSI_C(0.0), SSI_C(0.0), SSI_C(0.0) };
    ssi_real F[4], J[16];
    int i, rc;

    if (!ssi_model_is_builtin(m) || m->residual == 0 || m->nz != 4)
        return SSI_EBADMODEL;
    if (p == 0 || z == 0)
        return SSI_EBADPARAM;
    for (i = 0; i < SSI_NP; i++)
        pl[i] = p[i];
    pl[SSI_P_ALPHA] = SSI_C(1.0);

    m->residual(omega, zero, pl, F, J, 0);
    for (i = 0; i < 16; i++)
        if (!isfinite(J[i]))
            return SSI_ENONFINITE;
    for (i = 0; i < 4; i++) {
        if (!isfinite(F[i]))
            return SSI_ENONFINITE;
        F[i] = -F[i];
    }
    rc = ssi_lu_solve(4, J, F);
    if (rc != SSI_SUCCESS)
        return rc;
    for (i = 0; i < 4; i++) {
        if (!isfinite(F[i]))
            return SSI_ENONFINITE;
        z[i] = F[i];
    }
    return SSI_SUCCESS;
}

int ssi_elastic_guess(const ssi_model *m, const ssi_real *p, ssi_real omega,
                      ssi_real *z)
{
    ssi_real zero[SSI_NZ_MAX], F[SSI_NZ_MAX], J[SSI_NZ_MAX * SSI_NZ_MAX];
    int i, rc, n;

    if (m == 0 || m->residual == 0 || m->nz < 1 || m->nz > SSI_NZ_MAX)
        return SSI_EBADMODEL;
    if (p == 0 || z == 0)
        return SSI_EBADPARAM;
    n = m->nz;
    for (i = 0; i < n; i++)
        zero[i] = SSI_C(0.0);
    m->residual(omega, zero, p, F, J, 0);
    for (i = 0; i < n; i++)
        F[i] = -F[i];
    rc = ssi_lu_solve(n, J, F);
    if (rc != SSI_SUCCESS)
        return rc;
    for (i = 0; i < n; i++) {
        if (!isfinite(F[i]))
            return SSI_ENONFINITE;
        z[i] = F[i];
    }
    return SSI_SUCCESS;
}
