# Richart-Hall-Woods (1970) springs and dashpots of a rigid circular
# footing on an elastic half-space, eq. (28) as corrected in docs/audit.md:
# the dashpots follow from the damping ratios D = f(B) as C = 2 D sqrt(K m)
# with the mass ratios B built from the soil density, G = rho V_s^2, R = 1.
# Needs, declared before the include: Iphi, the rocking inertia about the
# base; Mb, the mass and Jb, the polar inertia that the footing carries.

const rho    [M L^-3]     = 1/(Pi*h1*density_ratio)  "soil density, from the density ratio"
const Vs     [L T^-1]     = chi*h1/(2*Pi)            "shear-wave velocity, from chi"
const G      [M L^-1 T^-2] = rho*Vs^2                "shear modulus"
const Kv     [M T^-2]     = 32*(1 - nu)*G/(7 - 8*nu) "horizontal stiffness"
const Bv     [1]          = (7 - 8*nu)*Mb/(32*(1 - nu)*rho) "horizontal mass ratio"
const Cv     [M T^-1]     = 2*(0.288/sqrt(Bv))*sqrt(Kv*Mb) "horizontal dashpot, D_v = 0.288/sqrt(B_v)"
const Kphi   [M L^2 T^-2] = 8*G/(3*(1 - nu))         "rocking stiffness"
const Bphi   [1]          = 3*(1 - nu)*Iphi/(8*rho)  "rocking mass ratio"
const Cphi   [M L^2 T^-1] = 2*(0.15/((1 + Bphi)*sqrt(Bphi)))*sqrt(Kphi*Iphi) "rocking dashpot"
const Ktheta [M L^2 T^-2] = 16*G/3                   "torsional stiffness"
const Btheta [1]          = Jb/rho                   "torsional mass ratio"
const Ctheta [M L^2 T^-1] = 2*(0.5/(1 + 2*Btheta))*sqrt(Ktheta*Jb) "torsional dashpot"
