// References of the audit (audit_internal.h): exact equivalence by random
// rational points and normal(), and for every label the reference built from
// the derivation (model.cpp) or from first principles (eqs. (1)-(3), (18),
// (22), (26), Richart-Hall-Woods for (28)).
#include "audit_internal.h"

#include <memory>
#include <sstream>

using namespace GiNaC;

namespace ssi {
namespace audit_detail {

// 4. Exact equivalence
// =============================================================================
void symbols_of(const ex &e, std::set<ex, ex_is_less> &out) {
    if (is_a<symbol>(e)) { out.insert(e); return; }
    for (size_t i = 0; i < e.nops(); ++i) symbols_of(e.op(i), out);
}

numeric Points::draw() {
    std::uniform_int_distribution<int> num(1, 997), den(1, 991);
    numeric v = numeric(num(rng), den(rng));
    return squares ? v * v : v;
}

exmap Points::point(const ex &e) {
    std::set<ex, ex_is_less> s;
    symbols_of(e, s);
    exmap m;
    for (const ex &x : s) m[x] = draw();
    return m;
}

// Exact value of e at m; nullopt-like flag when a denominator vanishes.
bool value_at(const ex &e, const exmap &m, ex &out) {
    try {
        out = expand(e.subs(m, subs_options::no_pattern));
        return true;
    } catch (const std::exception &) {
        return false;
    }
}

// Exactly zero: k random rational points (CLN arithmetic through GiNaC's
// numerics; Pi stays a symbol, which is sound since it is transcendental)
// and then normal() of the whole difference.  full = false: one point only
// (the screen of the searches; a candidate is always confirmed by full).
bool is_zero_exact(const ex &d, Points &pts, bool full) {
    int tried = 0, good = 0;
    while (good < (full ? 3 : 1) && tried < 12) {
        ++tried;
        ex v;
        if (!value_at(d, pts.point(d), v)) continue;
        if (!v.is_zero()) return false;
        ++good;
    }
    if (good == 0) throw std::runtime_error("no evaluable random point");
    if (!full) return true;
    if (!normal(d).is_zero())
        throw std::logic_error("random points vanish but normal() does not: raise the point count");
    return true;
}

// =============================================================================
// 5. References
// =============================================================================
symbol &S_(const std::string &n) {
    static std::map<std::string, std::unique_ptr<symbol>> m;
    auto &p = m[n];
    if (!p) p = std::make_unique<symbol>(n);
    return *p;
}

// Expanded sum -> monomial -> coefficient.
bool term_map(const ex &e, TermMap &out) {
    ex x = expand(e);
    auto one = [&](const ex &t) {
        ex coef = 1, mono = 1;
        if (is_a<mul>(t)) {
            for (size_t i = 0; i < t.nops(); ++i) {
                if (is_a<numeric>(t.op(i))) coef *= t.op(i);
                else {
                    if (t.op(i).has(Pi) || is_a<add>(t.op(i))) return false;
                    if (is_a<power>(t.op(i)) && is_a<add>(t.op(i).op(0))) return false;
                    mono *= t.op(i);
                }
            }
        } else if (is_a<numeric>(t)) coef = t;
        else {
            if (is_a<power>(t) && is_a<add>(t.op(0))) return false;
            mono = t;
        }
        out[mono] += coef;
        return true;
    };
    if (is_a<add>(x)) {
        for (size_t i = 0; i < x.nops(); ++i) if (!one(x.op(i))) return false;
    } else if (!one(x)) return false;
    for (auto it = out.begin(); it != out.end();)
        it = it->second.is_zero() ? out.erase(it) : std::next(it);
    return true;
}

// Number of printed monomials that are also reference monomials (with the
// same coefficient): picks the normalisation of the auxiliaries.
int matched_terms(const ex &printed, const ex &ref) {
    TermMap a, b;
    if (!term_map(printed, a) || !term_map(ref, b)) return -1;
    int n = 0;
    for (auto &[m, c] : a) { auto it = b.find(m); if (it != b.end() && (it->second - c).is_zero()) ++n; }
    return n;
}

Ctx base_ctx_A(const Symbols &S) {
    Ctx c;
    // Units of the derivation: M1 = w_x = 1, and K1 = k1x + k2x = M1 w_x^2 = 1.
    c.sym = {{"Omega", S.Omega}, {"w_x", 1}, {"W_x", 1}, {"K1", 1}, {"M1", 1}, {"h1", S.h1},
             {"J1", S.J1}, {"I1", S.I1}, {"Kv", S.Kv}, {"Cv", S.Cv}, {"Kphi", S.Kphi},
             {"Cphi", S.Cphi}, {"Ktheta", S.Ktheta}, {"Ctheta", S.Ctheta}};
    return c;
}

// Real and imaginary part of a polynomial in real symbols and I.
std::pair<ex, ex> reim(const ex &e) {
    ex x = expand(e);
    return {re_part(x), im_part(x)};
}

Refs build_refs(const std::vector<Derived> &ds, const std::vector<Node> &printed_ast,
                const std::map<std::string, int> &index) {
    const Symbols &S = syms();
    const Derived *paper = nullptr, *rotary = nullptr;
    for (const Derived &d : ds) { if (d.v.name == "paper") paper = &d; if (d.v.name == "rotary") rotary = &d; }
    if (!paper || !rotary) throw std::logic_error("audit needs the paper and rotary variants");
    Refs r;
    const ex W = S.Omega;
    // Harmonic form of the foundation equations (1)-(3) in (u_b, phi,
    // theta_0), units M1 = w_x = 1: the dynamic-stiffness matrix whose
    // determinant the Appendix's alpha1 + i Omega alpha2 normalises.
    ex kv = S.Kv + I * W * S.Cv, kp = S.Kphi + I * W * S.Cphi, kt = S.Ktheta + I * W * S.Ctheta;
    auto matrix3 = [&](const ex &I1) {
        return matrix{{kv - W * W, -W * W * S.h1, 0},
                      {-W * W * S.h1, kp - W * W * (pow(S.h1, 2) + I1), 0},
                      {0, 0, kt - W * W * S.J1}};
    };
    ex det3 = expand(matrix3(0).determinant()), det3r = expand(matrix3(S.I1).determinant());
    ex det2 = expand((kv - W * W) * (kp - W * W * pow(S.h1, 2)) - pow(W * W * S.h1, 2));

    // Normalisation of alpha1 + i Omega alpha2 = det / N: the candidate
    // matching most printed terms of (A2a) and (A2b) wins.
    Ctx cA = base_ctx_A(S);
    ex pa1 = to_ex(printed_ast[index.at("A2a")], cA), pa2 = to_ex(printed_ast[index.at("A2b")], cA);
    struct Cand { std::string what; ex det, N; };
    std::vector<Cand> cands = {
        {"det3/(K_v K_phi K_theta)", det3, S.Kv * S.Kphi * S.Ktheta},
        {"det3/(K_v K_phi)", det3, S.Kv * S.Kphi},
        {"det2/(K_v K_phi)", det2, S.Kv * S.Kphi},
        {"det2", det2, 1},
        {"det3", det3, 1},
    };
    int best = -1, bestn = -1;
    std::ostringstream note;
    note << "alpha1 + i Omega alpha2 = det/N; printed terms of (A2a)+(A2b) matched:";
    for (size_t i = 0; i < cands.size(); ++i) {
        auto [re_, im_] = reim(cands[i].det);
        int n = matched_terms(pa1, expand(re_ / cands[i].N)) + matched_terms(pa2, expand(im_ / W / cands[i].N));
        note << " " << cands[i].what << ": " << n << ";";
        if (n > bestn) { bestn = n; best = (int)i; }
    }
    note << " chosen " << cands[best].what << " (det3 = determinant of the 3x3 foundation "
         << "dynamic stiffness of (1)-(3); det2 = its translation-rocking block)";
    r.normalisation_notes.push_back(note.str());
    auto aux_from = [&](const ex &det, const ex &N) {
        std::map<std::string, ex> a;
        auto [re_, im_] = reim(det);
        a["alpha1"] = expand(re_ / N);
        a["alpha2"] = expand(im_ / W / N);
        a["Delta"] = expand(pow(a["alpha1"], 2) + W * W * pow(a["alpha2"], 2));
        return a;
    };
    r.aux = aux_from(cands[best].det, cands[best].N);
    r.aux_rot = aux_from(det3r, cands[best].N);

    // a + i Omega b and c + i Omega d: the rocking and translational
    // impedances times the torsional one; the sign convention matching most
    // printed terms of (A1) wins.
    ex zt = W * W * S.J1 - kt;
    struct Cand2 { std::string what; ex f; };
    std::vector<Cand2> c2 = {{"k(Omega^2 J1 - k_theta)", zt}, {"k(k_theta - Omega^2 J1)", -zt}, {"k k_theta", kt}};
    best = -1; bestn = -1;
    std::ostringstream note2;
    note2 << "a + i Omega b = k_phi F, c + i Omega d = k_v F with k_j = K_j + i Omega C_j; printed terms of (A1) matched:";
    ex pa = to_ex(printed_ast[index.at("A1.a")], cA), pb = to_ex(printed_ast[index.at("A1.b")], cA);
    ex pc = to_ex(printed_ast[index.at("A1.c")], cA), pd = to_ex(printed_ast[index.at("A1.d")], cA);
    for (size_t i = 0; i < c2.size(); ++i) {
        auto [ar, ai] = reim(kp * c2[i].f);
        auto [cr, ci] = reim(kv * c2[i].f);
        int n = matched_terms(pa, ar) + matched_terms(pb, expand(ai / W)) + matched_terms(pc, cr) +
                matched_terms(pd, expand(ci / W));
        note2 << " F = " << c2[i].what << ": " << n << ";";
        if (n > bestn) { bestn = n; best = (int)i; }
    }
    note2 << " chosen F = " << c2[best].what.substr(1);
    r.normalisation_notes.push_back(note2.str());
    for (auto *m : {&r.aux, &r.aux_rot}) {
        auto [ar, ai] = reim(kp * c2[best].f);
        auto [cr, ci] = reim(kv * c2[best].f);
        (*m)["a"] = ar; (*m)["b"] = expand(ai / W); (*m)["c"] = cr; (*m)["d"] = expand(ci / W);
    }

    auto A_spec = [&](const std::string &label, const ex &R, const std::string &how) {
        Spec s; s.label = label; s.R = R; s.ctx = cA; s.carriers = {"K1", "w_x"}; s.derivation = how;
        for (auto &[k, v] : r.aux) s.ctx.sym[k] = v;
        r.spec[label] = s;
    };
    A_spec("A1.a", r.aux["a"], "Re[k_phi (Omega^2 J1 - k_theta)]");
    A_spec("A1.b", r.aux["b"], "Im[k_phi (Omega^2 J1 - k_theta)]/Omega");
    A_spec("A1.c", r.aux["c"], "Re[k_v (Omega^2 J1 - k_theta)]");
    A_spec("A1.d", r.aux["d"], "Im[k_v (Omega^2 J1 - k_theta)]/Omega");
    A_spec("A1.Delta", expand(re_part(expand(det3 * conj_real(det3))) / pow(S.Kv * S.Kphi * S.Ktheta, 2)),
           "|det3|^2/(K_v K_phi K_theta)^2");
    A_spec("A2a", r.aux["alpha1"], "Re[det3]/(K_v K_phi K_theta)");
    A_spec("A2b", r.aux["alpha2"], "Im[det3]/(Omega K_v K_phi K_theta)");
    const char *sl[4] = {"A3a", "A3b", "A3c", "A3d"};
    for (int k = 0; k < 4; ++k)
        A_spec(sl[k], paper->sigma[k], "sigma_" + std::to_string(k + 1) + " of variant paper (derive_variant)");

    // (23): geometry of delta_1/delta_y = Gamma_x + Gamma_theta, (18), (22).
    auto angle_t = [&](const std::string &tn) {
        ex t = S_(tn);
        return std::make_pair(ex((1 - t * t) / (1 + t * t)), ex(2 * t / (1 + t * t)));
    };
    Ctx cg;
    cg.sym = {{"A1", S.A1}, {"A2", S.A2}, {"A3", S.A3}, {"A4", S.A4}};
    const char *phin[4] = {"Phi1", "Phi2", "Phi3", "Phi4"};
    const char *tn[4] = {"t1", "t2", "t3", "t4"};
    for (int k = 0; k < 4; ++k) cg.angle[phin[k]] = angle_t(tn[k]);
    auto [c1, s1] = cg.angle["Phi1"];
    auto [c2_, s2] = cg.angle["Phi2"];
    for (int sgn : {1, -1}) {
        ex re_ = S.A1 * c1 + sgn * S.A2 * c2_, im_ = S.A1 * s1 + sgn * S.A2 * s2;
        Spec s; s.ctx = cg;
        s.label = sgn > 0 ? "23a" : "23b";
        s.R = re_ * re_ + im_ * im_;
        s.derivation = sgn > 0 ? "|A1 e^{i Phi1} + A2 e^{i Phi2}|^2" : "|A1 e^{i Phi1} - A2 e^{i Phi2}|^2";
        r.spec[s.label] = s;
        s.label = sgn > 0 ? "23c" : "23d";
        s.R = im_ / re_;
        s.derivation = sgn > 0 ? "Im/Re of A1 e^{i Phi1} + A2 e^{i Phi2}" : "Im/Re of A1 e^{i Phi1} - A2 e^{i Phi2}";
        r.spec[s.label] = s;
    }

    // (24): the derived polar residual Derived::P, on opaque sigma_k and the
    // describing function C_i = A_i c(A_i^2), S_i = A_i s(A_i^2).
    exmap opq;
    const char *sgn_[4] = {"sigma1", "sigma2", "sigma3", "sigma4"};
    ex sigf[4] = {sig1(W), sig2(W), sig3(W), sig4(W)};
    for (int k = 0; k < 4; ++k) opq[sigf[k]] = S_(sgn_[k]);
    opq[df_c(S.Q3, S.alpha)] = S_("c3"); opq[df_s(S.Q3, S.alpha)] = S_("s3");
    opq[df_c(S.Q4, S.alpha)] = S_("c4"); opq[df_s(S.Q4, S.alpha)] = S_("s4");
    for (int k = 0; k < 4; ++k) {
        const symbol *ph[4] = {&S.Phi1, &S.Phi2, &S.Phi3, &S.Phi4};
        auto cs = angle_t(tn[k]);
        opq[cos(*ph[k])] = cs.first;
        opq[sin(*ph[k])] = cs.second;
    }
    Ctx cp = cg;
    cp.sym.insert({{"zeta_x", S.zeta_x}, {"zeta_theta", S.zeta_theta}, {"Omega_theta", S.Omega_theta},
                   {"eta", S.eta}, {"Omega", W}, {"w_x", 1}, {"delta_y", 1}, {"ug_hat", S.Ga},
                   // beta2 = p/r = Omega_theta: (17) with p^2 = k_thetam/(k1x + k2x).
                   {"beta2", S.Omega_theta},
                   {"C3", S.A3 * S_("c3")}, {"S3", S.A3 * S_("s3")},
                   {"C4", S.A4 * S_("c4")}, {"S4", S.A4 * S_("s4")}});
    for (int k = 0; k < 4; ++k) cp.sym[sgn_[k]] = S_(sgn_[k]);
    const char *pl[4] = {"24a", "24b", "24c", "24d"};
    for (int k = 0; k < 4; ++k) {
        Spec s; s.label = pl[k]; s.ctx = cp; s.equation = true;
        s.R = paper->P[k].subs(opq, subs_options::no_pattern);
        if (s.R.has(S.Phi1) || s.R.has(S.Phi3)) throw std::logic_error("(24) reference not rationalised");
        s.derivation = "Derived::P[" + std::to_string(k) + "] (projection of (19)-(20) on e^{-i Phi})";
        r.spec[s.label] = s;
    }

    // (25): the derived describing function, c = C/A and s = S/A in
    // w = sqrt(A - 1); theta* = 2 atan2(1, w) stays a free symbol where it
    // appears bare (it is transcendental over Q(w)).
    const DescribingFunction &df = describing_function();
    ex th = S_("thstar");
    Ctx cd;
    cd.sym = {{"A", 1 + df.w * df.w}, {"alpha", S.alpha}, {"thstar", th}};
    cd.angle["thstar"] = {(df.w * df.w - 1) / (df.w * df.w + 1), 2 * df.w / (df.w * df.w + 1)};
    exmap bare{{atan2(1, df.w), th / 2}};
    for (int k = 0; k < 2; ++k) {
        Spec s; s.label = k ? "25b" : "25a"; s.ctx = cd;
        s.R = normal(((1 + df.w * df.w) * (k ? df.s : df.c)).subs(bare));
        s.derivation = k ? "A s(w), describing_function() (first harmonic of the loop, Figure 3)"
                         : "A c(w), describing_function() (first harmonic of the loop, Figure 3)";
        r.spec[s.label] = s;
    }

    // (27): ebar = e'/r with e' = p eta/(2 + eta) (26), p^2 = k_thetam/(k1x + k2x),
    // r^2 = J1/M1, Omega_theta^2 = k_thetam/(J1 w_x^2), w_x^2 = (k1x + k2x)/M1.
    {
        ex kth = S_("k_thetam"), kk = S_("k1x_k2x"), J = S_("J1d"), M = S_("M1d");
        Spec s; s.label = "27"; s.square_compare = true;
        s.ctx.sym = {{"eta", S.eta}, {"Omega_theta", sqrt(kth * M / (J * kk))}};
        ex p2 = kth / kk, r2 = J / M;
        s.R = p2 * pow(S.eta, 2) / (pow(2 + S.eta, 2) * r2);
        s.derivation = "(e'/r)^2 from (26), (17) and the definitions of p, r, w_theta, w_x";
        r.spec["27"] = s;
    }

    // (28): Richart, Hall & Woods (1970), lumped parameters of a rigid
    // circular footing: k_x = 32(1-nu)GR/(7-8nu), B_x = (7-8nu)m/(32(1-nu)rho R^3),
    // D_x = 0.288/sqrt(B_x); k_psi = 8GR^3/(3(1-nu)), B_psi = 3(1-nu)I_psi/(8 rho R^5),
    // D_psi = 0.15/((1+B_psi) sqrt(B_psi)); k_theta = 16GR^3/3, B_theta = I_theta/(rho R^5),
    // D_theta = 0.5/(1+2B_theta); c = 2D sqrt(k m).  I_psi is the rocking inertia
    // about the base (M1 h1^2 + I1), I_theta = J1 (derive/models/rhw.inc).
    {
        Ctx c;
        for (const char *n : {"G", "R", "rho", "nu", "M1", "I1", "J1", "Iphi", "Kv", "Cv", "Dv", "Bv",
                              "Kphi", "Cphi", "Dphi", "Bphi", "Ktheta", "Ctheta", "Dtheta", "Btheta"})
            c.sym[n] = S_(std::string(n));   // own symbols, printed names
        auto v = [&](const char *n) { return c.sym.at(n); };
        ex nu = v("nu");
        std::map<std::string, ex> R = {
            {"28.Kv", 32 * (1 - nu) * v("G") * v("R") / (7 - 8 * nu)},
            {"28.Cv", 2 * v("Dv") * sqrt(v("Kv") * v("M1"))},
            {"28.Dv", numeric(288, 1000) / sqrt(v("Bv"))},
            {"28.Bv", (7 - 8 * nu) * v("M1") / (32 * (1 - nu) * v("rho") * pow(v("R"), 3))},
            {"28.Kphi", 8 * v("G") * pow(v("R"), 3) / (3 * (1 - nu))},
            {"28.Cphi", 2 * v("Dphi") * sqrt(v("Kphi") * v("Iphi"))},
            {"28.Dphi", numeric(15, 100) / ((1 + v("Bphi")) * sqrt(v("Bphi")))},
            {"28.Bphi", 3 * (1 - nu) * v("Iphi") / (8 * v("rho") * pow(v("R"), 5))},
            {"28.Ktheta", 16 * v("G") * pow(v("R"), 3) / 3},
            {"28.Ctheta", 2 * v("Dtheta") * sqrt(v("Ktheta") * v("J1"))},
            {"28.Dtheta", numeric(1, 2) / (1 + 2 * v("Btheta"))},
            {"28.Btheta", v("J1") / (v("rho") * pow(v("R"), 5))},
        };
        for (auto &[k, e] : R) {
            Spec s; s.label = k; s.ctx = c; s.R = e; s.squares = true;
            s.derivation = "Richart, Hall & Woods (1970), rigid circular footing";
            r.spec[k] = s;
        }
    }
    return r;
}

// =============================================================================

} // namespace audit_detail
} // namespace ssi
