// The paper's printed formulas, transcribed as printed from ../shared/paper.md
// (errors included), one entry per equation label, for the audit (audit.cpp).
// Only the solidus convention is made explicit: "x/3(1 - v)" -> x/(3*(1 - nu)).
#include "audit.h"

namespace ssi {

const std::vector<PrintedFormula> &printed_formulas() {
    // Symbol names: Omega, w_x (W_x where the print has a capital), K1, h1,
    // J1, I1, Kv Cv Kphi Cphi Ktheta Ctheta, K0 (subscript read as "0"),
    // a b c d alpha1 alpha2 Delta, sigma1..4, zeta_x zeta_theta Omega_theta,
    // eta beta2, A1..A4 Phi1..Phi4, C3 S3 C4 S4, u_g delta_y, A thstar,
    // G R rho nu gamma M1 Dv Bv Dphi Bphi Dtheta Btheta beta_theta.
    static const std::vector<PrintedFormula> f = {
        // ---- Appendix, (A1) ------------------------------------------------
        {"A1.a", "a", "Omega^2*(J1*Kphi + Cphi*Ctheta) - Kphi*Ktheta/w_x^2", false},
        {"A1.b", "b", "J1*w_x*Cphi*Omega^2 - (Kphi*Ctheta + Ktheta*Cphi)/w_x", false},
        {"A1.c", "c", "Omega^2*(J1*Kv + Cv*Ctheta) - Kv*Ktheta/w_x^2", false},
        {"A1.d", "d", "J1*Cv*w_x*Omega^2 - (Kv*Ctheta + Cv*Ktheta)/w_x", false},
        {"A1.Delta", "Delta", "alpha1^2 + Omega^2*alpha2^2", false},
        // ---- (A2a), (A2b) ----------------------------------------------------
        {"A2a", "alpha1",
         "1 - (Omega^2*K1*h1^2/Kphi)*(1 + Kphi/(Kv*h1^2) + J1*Kphi*w_x^2/(Ktheta*K1*h1^2)"
         " + Cphi*Ctheta*w_x^2/(Ktheta*K1*h1^2) + Cphi*Cv*w_x^2/(Ktheta*K1*h1^2))"
         " + (Omega^4*K1*h1^2/Kphi)*(J1*w_x^2/Ktheta + Kphi*J1*w_x^2/(Ktheta*Kv*h1^2)"
         " + W_x^2*Cv*Ctheta/(Ktheta*Kv))", false},
        {"A2b", "alpha2",
         "(Omega^4*K1*h1^2/Kphi)*(J1*Cphi*w_x^3/(Ktheta*Kv*h1^2) + J1*Cv*w_x^3/(Ktheta*Kv))"
         " - (Omega^2*K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*Kv*h1^2) + Ctheta*w_x/Ktheta"
         " + Cphi*w_x/(Kv*h1^2) + J1*Cphi*w_x^3/(Ktheta*K1*h1^2) + Cv*w_x/Kv"
         " + J1*Kphi*Cv*w_x^3/(Ktheta*Kv*h1^2) + Cv*Cphi*Ctheta*w_x^3/(K1*Ktheta*Kv*h1^2))"
         " + (K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*K1*h1^2) + Cphi*w_x/(K1*h1^2)"
         " + Kphi*Cv*w_x/(Kv*K1*h1^2))", false},
        // ---- (A3a-d) ----------------------------------------------------------
        {"A3a", "sigma1",
         "(Omega^2*K1*h1^2/(K0*Delta))*(alpha1*w_x^2*(b/h1^2 + d)/(K0*K0)"
         " - alpha2*w_x^2*(a/h1^2 + c)/(K0*K0))", false},
        {"A3b", "sigma2",
         "(Omega^2*K1*h1^2/(Ktheta*Delta))*(alpha1*w_x^2*(a/h1^2 + c)/(Ktheta*Kv)"
         " + Omega^2*alpha2*w_x^2*(a/h1^2 + d)/(Ktheta*Kv))", false},
        {"A3c", "sigma3",
         "(J1*Omega^4*w_x^2/(Kphi*Delta))*((alpha2/(Kphi*Kv))*(Kphi*Kv"
         " - Omega^2*(K1*Kphi + K1*Kv*h1^2 + w_x^2*Cphi*Cv))"
         " - (alpha1*w_x/(Ktheta*Kv))*((Kv*Cphi + Kphi*Cv) - Omega^2*(K1*Cphi + K1*h1^2*Cv)))",
         false},
        {"A3d", "sigma4",
         "(J1*Omega^4*w_x^2/(Kphi*Delta))*((alpha1/(Ktheta*Kv))*(Kphi*Kv"
         " - Omega^2*(K1*Kphi + K1*Kv*h1^2 + w_x^2*Cphi*Cv))"
         " + (alpha2*Omega^2*w_x/(Ktheta*Kv))*((Kv*Cphi + Kphi*Cv) - Omega^2*(K1*Cphi + K1*h1^2*Cv)))",
         false},
        // ---- (23a-d): element amplitudes and phases ----------------------------
        {"23a", "A3^2", "A1^2 + A2^2 + 2*A1*A2*cos(Phi1 - Phi2)", false},
        {"23b", "A4^2", "A1^2 + A2^2 - 2*A1*A2*cos(Phi1 - Phi2)", false},
        {"23c", "tan(Phi3)",
         "(A1*sin(Phi1) + A2*sin(Phi2))/(A1*cos(Phi1) + A2*cos(Phi2))", false},
        {"23d", "tan(Phi4)",
         "(A1*sin(Phi1) - A2*sin(Phi2))/(A1*cos(Phi1) - A2*cos(Phi2))", false},
        // ---- (24a-d): averaged equations, LHS - RHS -----------------------------
        {"24a", "averaged translation equation, sine part",
         "(2*zeta_x + Omega^2*sigma1)*Omega*A1"
         " - (S3*cos(Phi3 - Phi1) - C3*sin(Phi3 - Phi1))/(2 + eta)"
         " - (1 + eta)*(S4*cos(Phi4 - Phi1) - C4*sin(Phi4 - Phi1))/(2 + eta)"
         " - (u_g/(delta_y*w_x^2))*((1 - sigma2)*sin(Phi1) + Omega*sigma1*cos(Phi1))", true},
        {"24b", "averaged translation equation, cosine part",
         "(1 - sigma2)*Omega^2*A1"
         " - (C3*cos(Phi3 - Phi1) + S3*sin(Phi3 - Phi1))/(2 + eta)"
         " - (1 + eta)*(C4*cos(Phi4 - Phi1) + S4*sin(Phi4 - Phi1))/(2 + eta)"
         " - (u_g/(delta_y*w_x^2))*((1 - sigma2)*cos(Phi1) - Omega*sigma1*sin(Phi1))", true},
        {"24c", "averaged torsion equation, sine part",
         "(2*zeta_theta*Omega_theta + sigma3)*Omega*A2"
         " - beta2^2*(S3*cos(Phi3 - Phi2) - C3*sin(Phi3 - Phi2))/(2 + eta)"
         " + (1 + eta)*beta2^2*(S4*cos(Phi4 - Phi2) - C4*sin(Phi4 - Phi2))/(2 + eta)", true},
        {"24d", "averaged torsion equation, cosine part",
         "(Omega^2 - sigma4)*A2"
         " - beta2^2*(C3*cos(Phi3 - Phi2) + S3*sin(Phi3 - Phi2))/(2 + eta)"
         " + (1 + eta)*beta2^2*(C4*cos(Phi4 - Phi2) + S4*sin(Phi4 - Phi2))/(2 + eta)", true},
        // ---- (25a), (25b): describing function, branch A > 1 ---------------------
        {"25a", "C(A), A > 1",
         "(A/pi)*(1 - alpha)*cos(thstar) + alpha*pi - (1 - alpha)*sin(2*thstar)/2", false},
        {"25b", "S(A), A > 1", "-(A/pi)*(1 - alpha)*sin(thstar)^2", false},
        // ---- (27) ----------------------------------------------------------------
        {"27", "ebar", "eta*Omega_theta/(eta + 2)", false},
        // ---- (28): Richart-Hall foundation constants ------------------------------
        {"28.Kv", "K_v", "32*(1 - gamma)*G*R/(7 - 8*nu)", false},
        {"28.Cv", "C_v", "2*Dv*sqrt(Kv*M1)", false},
        {"28.Dv", "D_v", "0.288*sqrt(Bv)", false},
        {"28.Bv", "B_v", "(7 - 8*nu)*M1/(32*(1 - nu)*rho*R^3)", false},
        {"28.Kphi", "K_phi", "8*G*R^3/(3*(1 - nu))", false},
        {"28.Cphi", "C_phi", "2*Dphi*sqrt(Kphi*I1)", false},
        {"28.Dphi", "D_phi", "0.15/((1 + Bphi)*sqrt(Bphi))", false},
        {"28.Bphi", "B_phi", "3*(1 - nu)*I1/(8*rho*R^5)", false},
        {"28.Ktheta", "K_theta", "16*G*R^3/3", false},
        {"28.Ctheta", "C_theta", "2*Dtheta*sqrt(Ktheta*I1)", false},
        {"28.Dtheta", "D_theta", "0.5/(1 + 2*beta_theta)", false},
        {"28.Btheta", "B_theta", "J1/(rho*R^5)", false},
    };
    return f;
}

const std::string &printed_theta_star() {
    static const std::string t = "acos((A - 2)/A)";
    return t;
}

const std::vector<ReadingRule> &reading_rules() {
    static const std::vector<ReadingRule> r = {
        {"K0", {"Ktheta", "Kphi", "Kv"},
         "the subscript of K in (A3a) reads as 0; no K_0 is defined, theta, phi or v are"},
        {"W_x", {"w_x"}, "capital W_x in (A2a) is not defined; w_x is"},
        {"gamma", {"nu"}, "gamma in K_v of (28) is not defined; Poisson's ratio nu (printed v) is"},
        {"beta_theta", {"Btheta"}, "beta_theta in D_theta of (28) is not defined; the mass ratio B_theta is"},
        {"u_g", {"ug_hat"},
         "u_g/(delta_y w_x^2) in (24a,b): u_g is the ground displacement; the hat of "
         "the acceleration amplitude (G_a = u_g hat/(delta_y w_x^2)) was lost"},
    };
    return r;
}

} // namespace ssi
