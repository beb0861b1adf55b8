// Tests of the auditor itself (derive/audit.cpp): every reported correction,
// substituted back, is exactly equivalent; and corruptions of formulas that
// are right are caught by the right detector, whose correction undoes them.
// Usage: test_audit corrections | mutations
#include "audit.h"

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const std::string &what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

std::vector<ssi::Derived> derive_all() {
    std::vector<ssi::Derived> ds;
    for (const ssi::Variant &v : ssi::variants()) ds.push_back(ssi::derive_variant(v));
    return ds;
}

// Each differing verdict's corrected formula, audited afresh as if it were
// the print, must be decided exactly equivalent with consistent dimensions.
void corrections(const std::vector<ssi::Derived> &ds) {
    int n = 0;
    for (const ssi::Verdict &v : ssi::audit_all(ds, false)) {
        if (v.status != "differs") continue;
        ++n;
        ssi::Verdict w = ssi::audit_text(ds, v.label, v.corrected);
        check(w.status != "differs" && w.dimension_ok,
              v.label + ": corrected form is " + w.status + (w.dimension_ok ? "" : " (dimensions: " + w.dimension_note + ")"));
    }
    // The audit reports 10 errata; fewer would mean a detector went silent.
    check(n == 10, "number of differing formulas is 10 (got " + std::to_string(n) + ")");
}

struct Mutation {
    const char *label, *kind, *text, *detector;
};

// Copies of formulas the audit finds right, each corrupted once.
const Mutation mutations_[] = {
    // flip a sign
    {"A1.a", "sign flip", "-(Omega^2*(J1*Kphi + Cphi*Ctheta) - Kphi*Ktheta/w_x^2)", "sign"},
    {"28.Kphi", "sign flip", "-8*G*R^3/(3*(1 - nu))", "sign"},
    // drop a term
    {"A1.a", "term dropped", "Omega^2*J1*Kphi - Kphi*Ktheta/w_x^2", "terms"},
    {"A2b", "term dropped",
     "(Omega^4*K1*h1^2/Kphi)*(J1*Cphi*w_x^3/(Ktheta*Kv*h1^2) + J1*Cv*w_x^3/(Ktheta*Kv))"
     " - (Omega^2*K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*Kv*h1^2) + Ctheta*w_x/Ktheta"
     " + Cphi*w_x/(Kv*h1^2) + J1*Cphi*w_x^3/(Ktheta*K1*h1^2) + Cv*w_x/Kv"
     " + J1*Kphi*Cv*w_x^3/(Ktheta*Kv*K1*h1^2))"
     " + (K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*K1*h1^2) + Cphi*w_x/(K1*h1^2)"
     " + Kphi*Cv*w_x/(Kv*K1*h1^2))", "terms"},
    // swap two symbols
    {"A1.c", "symbols swapped", "Omega^2*(J1*Kv + Cv*Ctheta) - Kv*Kphi/w_x^2", "swap"},
    {"24c", "symbols swapped",
     "(2*zeta_theta*Omega_theta + sigma3)*Omega*A2"
     " - beta2^2*(S3*cos(Phi3 - Phi2) - C3*sin(Phi3 - Phi2))/(2 + eta)"
     " + (1 + eta)*beta2^2*(S4*cos(Phi4 - Phi2) - C4*cos(Phi4 - Phi2))/(2 + eta)", "swap"},
    {"23a", "symbols swapped", "A1^2 + A2^2 + 2*A1*A2*sin(Phi1 - Phi2)", "swap"},
    // drop a factor
    {"28.Bv", "factor dropped", "(7 - 8*nu)/(32*(1 - nu)*rho*R^3)", "factor"},
    {"28.Kphi", "factor dropped", "8*G*R^3/3", "factor"},
    // w_x dropped from one term of a sum: invisible at w_x = 1, caught by the
    // dimension check, which names that term (the majority of the sum agrees).
    {"A2b", "factor w_x dropped (seen only by the dimensions)",
     "(Omega^4*K1*h1^2/Kphi)*(J1*Cphi*w_x^3/(Ktheta*Kv*h1^2) + J1*Cv*w_x^3/(Ktheta*Kv))"
     " - (Omega^2*K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*Kv*h1^2) + Ctheta/Ktheta"
     " + Cphi*w_x/(Kv*h1^2) + J1*Cphi*w_x^3/(Ktheta*K1*h1^2) + Cv*w_x/Kv"
     " + J1*Kphi*Cv*w_x^3/(Ktheta*Kv*K1*h1^2) + Cv*Cphi*Ctheta*w_x^3/(K1*Ktheta*Kv*h1^2))"
     " + (K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*K1*h1^2) + Cphi*w_x/(K1*h1^2)"
     " + Kphi*Cv*w_x/(Kv*K1*h1^2))", "dimension"},
};

void mutations(const std::vector<ssi::Derived> &ds) {
    for (const Mutation &m : mutations_) {
        ssi::Verdict v = ssi::audit_text(ds, m.label, m.text);
        std::string what = std::string(m.label) + " " + m.kind + ": ";
        check(v.status == "differs", what + "flagged (status " + v.status + ")");
        check(v.detector == m.detector, what + "detector " + v.detector + " (want " + m.detector + ")");
        ssi::Verdict w = ssi::audit_text(ds, m.label, v.corrected);
        check(w.status == "equivalent" && w.dimension_ok,
              what + "correction undoes it (" + w.status + "): " + v.correction);
        if (std::string(m.detector) == "dimension")
            check(v.correction.find("Ctheta/Ktheta by w_x") != std::string::npos,
                  what + "the dimension fix names the corrupted term");
    }
}

} // namespace

int main(int argc, char **argv) {
    if (argc != 2 || (std::strcmp(argv[1], "corrections") && std::strcmp(argv[1], "mutations"))) {
        std::fprintf(stderr, "usage: test_audit corrections|mutations\n");
        return 2;
    }
    std::vector<ssi::Derived> ds = derive_all();
    if (!std::strcmp(argv[1], "corrections")) corrections(ds);
    else mutations(ds);
    std::printf("%d failure(s)\n", failures);
    return failures ? 1 : 0;
}
