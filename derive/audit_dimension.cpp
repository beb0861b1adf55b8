// Dimensions for the audit (audit_internal.h): mass, length and time of every
// printed symbol, the dimension of a transcription term by term, of a
// reference monomial, the unit-carrier fix of a term and the dimension each
// audited quantity must have as a whole.
#include "audit_internal.h"

#include <cstdlib>

using namespace GiNaC;

namespace ssi {
namespace audit_detail {

// 3. Dimensions (mass, length, time; exponents doubled so sqrt stays integral)
// =============================================================================
Dim Dim::scale(const numeric &q) const {
    numeric a = q * m, b = q * l, c = q * t;
    if (!a.is_integer() || !b.is_integer() || !c.is_integer())
        throw std::runtime_error("dimension: fractional exponent");
    return {(int)a.to_int(), (int)b.to_int(), (int)c.to_int()};
}

std::string dim_text(const Dim &d) {
    if (d == Dim{}) return "1";
    std::string r;
    auto one = [&](const char *u, int e) {
        if (!e) return;
        if (!r.empty()) r += " ";
        r += u;
        if (e != 2) r += "^" + (e % 2 ? std::to_string(e) + "/2" : std::to_string(e / 2));
    };
    one("M", d.m); one("L", d.l); one("T", d.t);
    return r;
}

const std::map<std::string, Dim> &dims() {
    // Doubled exponents: {2,0,0} is M.
    static const std::map<std::string, Dim> d = {
        {"Omega", {}}, {"w_x", {0, 0, -2}}, {"W_x", {0, 0, -2}}, {"K1", {2, 0, -4}},
        {"M1", {2, 0, 0}}, {"h1", {0, 2, 0}}, {"J1", {2, 4, 0}}, {"I1", {2, 4, 0}},
        {"Iphi", {2, 4, 0}}, {"Kv", {2, 0, -4}}, {"Kphi", {2, 4, -4}}, {"Ktheta", {2, 4, -4}},
        {"Cv", {2, 0, -2}}, {"Cphi", {2, 4, -2}}, {"Ctheta", {2, 4, -2}},
        {"a", {4, 8, -4}}, {"b", {4, 8, -4}}, {"c", {4, 4, -4}}, {"d", {4, 4, -4}},
        {"alpha1", {}}, {"alpha2", {}}, {"Delta", {}},
        {"sigma1", {}}, {"sigma2", {}}, {"sigma3", {}}, {"sigma4", {}},
        {"zeta_x", {}}, {"zeta_theta", {}}, {"Omega_theta", {}}, {"eta", {}}, {"beta2", {}},
        {"A1", {}}, {"A2", {}}, {"A3", {}}, {"A4", {}}, {"Phi1", {}}, {"Phi2", {}},
        {"Phi3", {}}, {"Phi4", {}}, {"C3", {}}, {"S3", {}}, {"C4", {}}, {"S4", {}},
        {"u_g", {0, 2, 0}}, {"ug_hat", {0, 2, -4}}, {"delta_y", {0, 2, 0}},
        {"A", {}}, {"thstar", {}}, {"alpha", {}}, {"pi", {}},
        {"G", {2, -2, -4}}, {"R", {0, 2, 0}}, {"rho", {2, -6, 0}}, {"nu", {}}, {"gamma", {}},
        {"Dv", {}}, {"Bv", {}}, {"Dphi", {}}, {"Bphi", {}}, {"Dtheta", {}}, {"Btheta", {}},
        {"beta_theta", {}},
    };
    return d;
}

Dim dim_of(const Node &n, std::vector<DimIssue> &issues) {
    switch (n.k) {
    case Node::NUM: return {};
    case Node::SYM: {
        auto it = dims().find(n.name);
        if (it == dims().end()) throw std::runtime_error("no dimension for " + n.name);
        return it->second;
    }
    case Node::POW: return dim_of(n.kids[0], issues).scale(n.num);
    case Node::FUNC: {
        Dim a = dim_of(n.kids[0], issues);
        if (n.name == "sqrt") return a.scale(numeric(1, 2));
        if (a != Dim{}) issues.push_back({n.id, text(n), a, Dim{}});
        return {};
    }
    case Node::MUL: {
        Dim r;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            Dim k = dim_of(n.kids[i], issues);
            r = n.flag[i] ? r - k : r + k;
        }
        return r;
    }
    case Node::ADD: {
        std::vector<Dim> ds;
        std::map<Dim, int> count;
        for (const Node &k : n.kids) { ds.push_back(dim_of(k, issues)); count[ds.back()]++; }
        // The majority dimension is taken as intended (ties: the first term's).
        Dim want = ds[0];
        for (auto &[d, c] : count) if (c > count[want]) want = d;
        for (size_t i = 0; i < ds.size(); ++i)
            if (ds[i] != want) issues.push_back({n.kids[i].id, text(n.kids[i]), ds[i], want});
        return want;
    }
    }
    return {};
}

// Names the unit carriers' powers that give a term the wanted dimension.
bool dimension_fix(const Dim &got, const Dim &want, const std::vector<std::string> &carriers,
                   std::string &factor) {
    if (carriers.size() != 2) return false;
    Dim c1 = dims().at(carriers[0]), c2 = dims().at(carriers[1]);
    int bestcost = 99;
    for (int a = -4; a <= 4; ++a)
        for (int b = -6; b <= 6; ++b) {
            Dim d = got;
            for (int i = 0; i < std::abs(a); ++i) d = a > 0 ? d + c1 : d - c1;
            for (int i = 0; i < std::abs(b); ++i) d = b > 0 ? d + c2 : d - c2;
            if (d == want && std::abs(a) + std::abs(b) < bestcost && (a || b)) {
                bestcost = std::abs(a) + std::abs(b);
                factor.clear();
                auto part = [&](const std::string &n, int e) {
                    if (!e) return;
                    if (!factor.empty()) factor += "*";
                    factor += n + (e != 1 ? "^" + (e < 0 ? "(" + std::to_string(e) + ")" : std::to_string(e)) : "");
                };
                part(carriers[0], a); part(carriers[1], b);
            }
        }
    return bestcost < 99;
}

Dim dim_ex(const ex &e) {
    // dimension of a monomial of reference symbols named like the printed ones
    if (is_a<numeric>(e)) return {};
    if (is_a<symbol>(e)) {
        std::string n = ex_to<symbol>(e).get_name();
        if (n.rfind("f_", 0) == 0) n = n.substr(2);   // the (28) reference symbols
        auto it = dims().find(n);
        if (it == dims().end()) throw std::runtime_error("no dimension for " + n);
        return it->second;
    }
    if (is_a<power>(e)) return dim_ex(e.op(0)).scale(ex_to<numeric>(e.op(1)));
    if (is_a<mul>(e)) { Dim d; for (size_t i = 0; i < e.nops(); ++i) d = d + dim_ex(e.op(i)); return d; }
    throw std::runtime_error("dim_ex: not a monomial");
}


// The dimension of each audited quantity: the symbol it defines (a, alpha1,
// sigma1, K_v, ...) or, for (23), (25) and (27), a ratio; the "= 0" forms of
// (24) may carry any common factor.
bool expected_dim(const std::string &label, Dim &d) {
    static const std::map<std::string, std::string> quantity = {
        {"A1.a", "a"}, {"A1.b", "b"}, {"A1.c", "c"}, {"A1.d", "d"}, {"A1.Delta", "Delta"},
        {"A2a", "alpha1"}, {"A2b", "alpha2"},
        {"A3a", "sigma1"}, {"A3b", "sigma2"}, {"A3c", "sigma3"}, {"A3d", "sigma4"},
        {"23a", "1"}, {"23b", "1"}, {"23c", "1"}, {"23d", "1"}, {"25a", "1"}, {"25b", "1"}, {"27", "1"}};
    auto it = quantity.find(label);
    std::string q;
    if (it != quantity.end()) q = it->second;
    else if (label.rfind("28.", 0) == 0) q = label.substr(3);
    else return false;
    if (q == "1") { d = Dim{}; return true; }
    auto di = dims().find(q);
    if (di == dims().end()) return false;
    d = di->second;
    return true;
}

} // namespace audit_detail
} // namespace ssi
