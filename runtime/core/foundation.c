/*
 * ssi core: Richart-Hall-Woods (1970) lumped springs and dashpots of a rigid
 * circular footing on an elastic half-space, in the units M1 = w_x = R = 1.
 */
#include "ssi_core.h"

/*
 * Paper eq. (28), corrected (see docs/model.md): the dashpots come from the
 * RHW damping ratios D = f(B) through C = 2 D sqrt(K * inertia), with the mass
 * ratios B built from the soil density; G = rho Vs^2 and R = 1 throughout.
 */
int ssi_foundation_rhw(double nu, double rho, double vs, double i_phi,
                       double j, ssi_foundation *out)
{
    double g, bv, dv, bphi, dphi, btheta, dtheta;
    const double m1 = 1.0;

    if (out == 0)
        return SSI_EBADPARAM;
    /* The negated comparisons also reject NaN. */
    if (!isfinite(nu) || !isfinite(rho) || !isfinite(vs) ||
        !isfinite(i_phi) || !isfinite(j))
        return SSI_EBADPARAM;
    if (!(rho > 0.0) || !(vs > 0.0) || !(i_phi > 0.0) || !(j > 0.0) ||
        !(nu >= 0.0) || !(nu < 0.5))
        return SSI_EBADPARAM;

    g = rho * vs * vs;

    /* horizontal (sliding) */
    out->kv = 32.0 * (1.0 - nu) * g / (7.0 - 8.0 * nu);
    bv = (7.0 - 8.0 * nu) * m1 / (32.0 * (1.0 - nu) * rho);
    dv = 0.288 / sqrt(bv);
    out->cv = 2.0 * dv * sqrt(out->kv * m1);

    /* rocking about the base */
    out->kphi = 8.0 * g / (3.0 * (1.0 - nu));
    bphi = 3.0 * (1.0 - nu) * i_phi / (8.0 * rho);
    dphi = 0.15 / ((1.0 + bphi) * sqrt(bphi));
    out->cphi = 2.0 * dphi * sqrt(out->kphi * i_phi);

    /* torsion */
    out->ktheta = 16.0 * g / 3.0;
    btheta = j / rho;
    dtheta = 0.5 / (1.0 + 2.0 * btheta);
    out->ctheta = 2.0 * dtheta * sqrt(out->ktheta * j);

    if (!isfinite(out->kv) || !isfinite(out->cv) || !isfinite(out->kphi) ||
        !isfinite(out->cphi) || !isfinite(out->ktheta) ||
        !isfinite(out->ctheta))
        return SSI_EBADPARAM;
    return SSI_SUCCESS;
}
