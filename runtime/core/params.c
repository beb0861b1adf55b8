/*
 * ssi core: Table 1's nondimensional inputs, their valid ranges, and their
 * conversion to the model constants p[SSI_NP] (units M1 = w_x = R = 1).
 */
#include "ssi_core.h"

static const double ssi_pi_d = 3.14159265358979323846;

/* Room for the sigma outputs of a building model (nsigma == 4). */
#define SSI_SIGMA_MAX 4

struct ssi_range {
    const char *name;
    double lo, hi;
    int lo_closed, hi_closed;
};

/* Indexed by enum ssi_input_id.  ebar's true upper bound is omega_theta,
 * which is not a constant: hi = HUGE_VAL (+inf) here, and
 * ssi_inputs_validate adds the ebar < omega_theta check (eq. (27) needs it
 * for eta to be finite and non-negative). */
static const struct ssi_range ssi_ranges[SSI_IN_COUNT] = {
    { "h-ratio",              0.0, HUGE_VAL, 0, 0 },
    { "chi",                  0.0, HUGE_VAL, 0, 0 },
    { "nu",                   0.0, 0.5,      1, 0 },
    { "density-ratio",        0.0, HUGE_VAL, 0, 0 },
    { "ebar",                 0.0, HUGE_VAL, 1, 0 },
    { "omega-theta",          0.0, HUGE_VAL, 0, 0 },
    { "zeta-x",               0.0, HUGE_VAL, 1, 0 },
    { "zeta-theta",           0.0, HUGE_VAL, 1, 0 },
    { "alpha",                0.0, 1.0,      1, 1 },
    { "ga",                   0.0, HUGE_VAL, 0, 0 },
    { "gyration-ratio",       0.0, HUGE_VAL, 0, 0 },
    { "floor-gyration-ratio", 0.0, HUGE_VAL, 1, 0 }
};

void ssi_inputs_default(ssi_inputs *in)
{
    if (in == 0)
        return;
    in->h_ratio = 4.0;
    in->chi = 100.0;
    in->nu = 0.33;
    in->density_ratio = 0.15;
    in->ebar = 0.2;
    in->omega_theta = 1.0;
    in->zeta_x = 0.05;
    in->zeta_theta = 0.05;
    in->alpha = 0.1;
    in->ga = 1.0;
    in->gyration_ratio = 0.70710678118654752440; /* 1/sqrt(2) */
    in->floor_gyration_ratio = 0.5;
}

const char *ssi_input_range(int id, double *lo, int *lo_closed, double *hi,
                            int *hi_closed)
{
    const struct ssi_range *r;

    if (id < 0 || id >= SSI_IN_COUNT)
        return 0;
    r = &ssi_ranges[id];
    if (lo != 0)
        *lo = r->lo;
    if (lo_closed != 0)
        *lo_closed = r->lo_closed;
    if (hi != 0)
        *hi = r->hi;
    if (hi_closed != 0)
        *hi_closed = r->hi_closed;
    return r->name;
}

static double ssi_input_value(const ssi_inputs *in, int id)
{
    switch (id) {
    case SSI_IN_H_RATIO:              return in->h_ratio;
    case SSI_IN_CHI:                  return in->chi;
    case SSI_IN_NU:                   return in->nu;
    case SSI_IN_DENSITY_RATIO:        return in->density_ratio;
    case SSI_IN_EBAR:                 return in->ebar;
    case SSI_IN_OMEGA_THETA:          return in->omega_theta;
    case SSI_IN_ZETA_X:               return in->zeta_x;
    case SSI_IN_ZETA_THETA:           return in->zeta_theta;
    case SSI_IN_ALPHA:                return in->alpha;
    case SSI_IN_GA:                   return in->ga;
    case SSI_IN_GYRATION_RATIO:       return in->gyration_ratio;
    case SSI_IN_FLOOR_GYRATION_RATIO: return in->floor_gyration_ratio;
    default:                          return HUGE_VAL; /* fails isfinite */
    }
}

/* Finite and inside the constant range; written so that NaN fails. */
static int ssi_in_range(int id, double v)
{
    const struct ssi_range *r = &ssi_ranges[id];

    if (!isfinite(v))
        return 0;
    if (r->lo_closed ? !(v >= r->lo) : !(v > r->lo))
        return 0;
    if (r->hi_closed ? !(v <= r->hi) : !(v < r->hi))
        return 0;
    return 1;
}

int ssi_inputs_validate(const ssi_inputs *in, int *bad)
{
    int id;

    if (in == 0) {
        if (bad != 0)
            *bad = 0;
        return SSI_EBADPARAM;
    }
    for (id = 0; id < SSI_IN_COUNT; id++) {
        double v = ssi_input_value(in, id);
        int ok = ssi_in_range(id, v);

        /* Only blame ebar against omega_theta when omega_theta is itself
         * valid; otherwise omega_theta is the input to report. */
        if (ok && id == SSI_IN_EBAR &&
            ssi_in_range(SSI_IN_OMEGA_THETA, in->omega_theta) &&
            !(v < in->omega_theta))
            ok = 0;
        if (!ok) {
            if (bad != 0)
                *bad = id;
            return SSI_EBADPARAM;
        }
    }
    return SSI_SUCCESS;
}

/*
 * Whether the model reads p[SSI_P_I1], found by probing sigma rather than by
 * the model's name, so the runtime never lists variants.  Returns 1/0, or -1
 * when sigma is not finite at the probe point.
 */
static int ssi_model_uses_i1(const ssi_model *m, const ssi_real *p)
{
    ssi_real pl[SSI_NP];
    ssi_real s0[SSI_SIGMA_MAX], s1[SSI_SIGMA_MAX];
    const ssi_real omega = SSI_C(0.7);
    int i, differ = 0;

    for (i = 0; i < SSI_NP; i++)
        pl[i] = p[i];
    pl[SSI_P_I1] = SSI_C(0.0);
    m->sigma(omega, pl, s0, 0);
    pl[SSI_P_I1] = SSI_C(1.0);
    m->sigma(omega, pl, s1, 0);
    for (i = 0; i < m->nsigma; i++) {
        if (!isfinite(s0[i]) || !isfinite(s1[i]))
            return -1;
        if (s0[i] != s1[i])
            differ = 1;
    }
    return differ;
}

static int ssi_set_foundation(const ssi_inputs *in, double rho, double vs,
                              double i_phi, double j1, ssi_real *p)
{
    ssi_foundation f;
    int rc = ssi_foundation_rhw(in->nu, rho, vs, i_phi, j1, &f);

    if (rc != SSI_SUCCESS)
        return rc;
    p[SSI_P_KV] = (ssi_real)f.kv;
    p[SSI_P_CV] = (ssi_real)f.cv;
    p[SSI_P_KPHI] = (ssi_real)f.kphi;
    p[SSI_P_CPHI] = (ssi_real)f.cphi;
    p[SSI_P_KTHETA] = (ssi_real)f.ktheta;
    p[SSI_P_CTHETA] = (ssi_real)f.ctheta;
    return SSI_SUCCESS;
}

int ssi_constants(const ssi_model *m, const ssi_inputs *in, ssi_real *p)
{
    double h1, rho, vs, j1, i1;
    int rc, uses, i;

    rc = ssi_inputs_validate(in, 0);
    if (rc != SSI_SUCCESS)
        return rc;
    if (m == 0 || p == 0 || m->sigma == 0 || m->np != SSI_NP ||
        m->nsigma < 1 || m->nsigma > SSI_SIGMA_MAX)
        return SSI_EBADMODEL;

    h1 = in->h_ratio;
    /* Table 1: density ratio = M1/(pi R^2 h1 rho), chi = 2 pi Vs/(h1 w_x). */
    rho = 1.0 / (ssi_pi_d * h1 * in->density_ratio);
    vs = in->chi * h1 / (2.0 * ssi_pi_d);
    j1 = in->gyration_ratio * in->gyration_ratio;       /* J1 = M1 r^2 */
    i1 = in->floor_gyration_ratio * in->floor_gyration_ratio;

    p[SSI_P_H1] = (ssi_real)h1;
    p[SSI_P_J1] = (ssi_real)j1;
    /* Always set: variants without the floor's rotary inertia ignore it. */
    p[SSI_P_I1] = (ssi_real)i1;
    p[SSI_P_ZETA_X] = (ssi_real)in->zeta_x;
    p[SSI_P_ZETA_THETA] = (ssi_real)in->zeta_theta;
    p[SSI_P_OMEGA_THETA] = (ssi_real)in->omega_theta;
    /* Eq. (27), ebar = eta Omega_theta/(eta + 2), solved for eta. */
    p[SSI_P_ETA] = (ssi_real)(2.0 * in->ebar / (in->omega_theta - in->ebar));
    p[SSI_P_ALPHA] = (ssi_real)in->alpha;
    p[SSI_P_GA] = (ssi_real)in->ga;

    /* Rocking inertia about the base, eq. (2): M1 h1^2 (+ I1 when the model
     * carries the floor's rotary inertia).  The probe needs a complete p,
     * so fill the foundation without I1 first and redo it if needed. */
    rc = ssi_set_foundation(in, rho, vs, h1 * h1, j1, p);
    if (rc != SSI_SUCCESS)
        return rc;
    uses = ssi_model_uses_i1(m, p);
    if (uses < 0)
        return SSI_EBADPARAM;
    if (uses) {
        rc = ssi_set_foundation(in, rho, vs, h1 * h1 + i1, j1, p);
        if (rc != SSI_SUCCESS)
            return rc;
    }

    for (i = 0; i < SSI_NP; i++)
        if (!isfinite(p[i]))
            return SSI_EBADPARAM;
    return SSI_SUCCESS;
}
