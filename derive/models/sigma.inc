# The paper's foundation-interaction coefficients sigma_1..4, eqs. (9)-(10),
# read off the reduced dynamic stiffness H of the single-storey building
# models (docs/models.md): with the elements' forces apart,
#   H(u_1, u_1)     = -Omega^2 + i Omega (2 zeta_x + Omega^2 sigma1) + Omega^2 sigma2,
#   H(theta, theta) = -Omega^2 + i Omega (2 zeta_theta omega_theta + sigma3) + sigma4.
# They are defined for any foundation (0 on a rigid base); the forcing G
# follows from them only when the footing is massless (paper's (9)).

sigma sigma1 = (im(H(u_1, u_1))/Omega - 2*zeta_x)/Omega^2      "sigma_1, eq. (10): lateral, damping part"
sigma sigma2 = (re(H(u_1, u_1)) + Omega^2)/Omega^2              "sigma_2, eq. (10): lateral, stiffness part"
sigma sigma3 = im(H(theta, theta))/Omega - 2*zeta_theta*omega_theta "sigma_3, eq. (10): torsional, damping part"
sigma sigma4 = re(H(theta, theta)) + Omega^2                    "sigma_4, eq. (10): torsional, stiffness part"
