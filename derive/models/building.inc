# The single-storey monosymmetric building of the paper: Table 1's structural inputs
# and the structural constants of eqs. (11)-(17) and (27), in the units
# M1 = 1, w_x = 1, R = 1, delta_y = 1 (docs/model.md).  Included by the
# building models; a model file adds its foundation and equations.

input omega-theta    1      (0, inf)   "w_theta/w_x, uncoupled torsional-to-lateral frequency ratio"
input ebar           0.2    [0, omega-theta) "e'/r, normalised stiffness eccentricity, eq. (27)"
input zeta-x         0.05   [0, inf)   "lateral damping ratio, eq. (11)"
input zeta-theta     0.05   [0, inf)   "torsional damping ratio, eq. (11)"
input alpha          0.1    [0, 1]     "post-yield stiffness ratio of the bilinear elements"
input ga             1      (0, inf)   "ground acceleration amplitude u_g/(delta_y w_x^2)"
input gyration-ratio 0.70710678118654752440 (0, inf) "r/R with J1 = M1 r^2 (1/sqrt 2: a uniform disc)"

const M1      [M]        = 1                "floor mass, the unit of mass"
const w_x     [T^-1]     = 1                "rigid-base lateral frequency, the unit of 1/time"
const delta_y [L]        = 1                "yield displacement, the unit of displacement"
const J1      [M L^2]    = gyration_ratio^2 "polar moment of inertia of the floor"
const eta     [1]        = 2*ebar/(omega_theta - ebar)   "eq. (27) solved for eta"
const k1x     [M T^-2]   = 1/(2 + eta)        "k1x + k2x = M1 w_x^2, k2x = (1 + eta) k1x"
const k2x     [M T^-2]   = (1 + eta)/(2 + eta)
const C1      [M T^-1]   = 2*zeta_x            "C1 = 2 zeta_x M1 w_x, eq. (11)"
const Cthp    [M L^2 T^-1] = 2*zeta_theta*J1*omega_theta "C'_theta = 2 zeta_theta J1 w_theta, eq. (11)"
const p       [L]        = omega_theta*sqrt(J1) "element offset: w_theta^2 = (k1x + k2x) p^2/J1, eq. (17)"
const Ga      [1]        = ga
