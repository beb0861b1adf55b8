// The audit of the printed algebra: parses the transcriptions (printed.cpp),
// builds a reference for each from the derivation (model.cpp) or from first
// principles, decides equivalence exactly, finds corrections, checks
// dimensions, measures each erratum's impact on the spectra and writes the
// JSON and markdown reports (docs/audit.md).
#include "audit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

using namespace GiNaC;

namespace ssi {

namespace {

// =============================================================================
// 1. The transcription language: AST, parser, printer
// =============================================================================
struct Node {
    enum Kind { NUM, SYM, ADD, MUL, POW, FUNC } k = NUM;
    numeric num;                 // NUM value, POW exponent
    std::string name;            // SYM name, FUNC name
    std::vector<Node> kids;
    std::vector<int> flag;       // ADD: sign (+1/-1) per kid; MUL: 1 = divide
    int id = -1;                 // preorder index, for edits
};

class Parser {
public:
    explicit Parser(const std::string &s) : s_(s) {}
    Node parse() {
        Node n = expr();
        skip();
        if (i_ != s_.size()) fail("unexpected '" + s_.substr(i_, 1) + "'");
        return n;
    }
private:
    const std::string &s_;
    size_t i_ = 0;
    [[noreturn]] void fail(const std::string &why) {
        throw std::runtime_error("transcription parse error at " + std::to_string(i_) +
                                 ": " + why + " in '" + s_ + "'");
    }
    void skip() { while (i_ < s_.size() && s_[i_] == ' ') ++i_; }
    bool eat(char c) { skip(); if (i_ < s_.size() && s_[i_] == c) { ++i_; return true; } return false; }
    Node expr() {
        Node a; a.k = Node::ADD;
        int sign = 1;
        if (eat('-')) sign = -1; else eat('+');
        a.kids.push_back(term()); a.flag.push_back(sign);
        for (;;) {
            if (eat('+')) sign = 1; else if (eat('-')) sign = -1; else break;
            a.kids.push_back(term()); a.flag.push_back(sign);
        }
        if (a.kids.size() == 1 && a.flag[0] == 1) return a.kids[0];
        return a;
    }
    Node term() {
        Node m; m.k = Node::MUL;
        m.kids.push_back(power()); m.flag.push_back(0);
        for (;;) {
            int inv;
            if (eat('*')) inv = 0; else if (eat('/')) inv = 1; else break;
            m.kids.push_back(power()); m.flag.push_back(inv);
        }
        if (m.kids.size() == 1) return m.kids[0];
        return m;
    }
    Node power() {
        Node b = primary();
        if (eat('^')) {
            // exponent: an integer, or a signed rational in parentheses
            Node p; p.k = Node::POW;
            bool paren = eat('(');
            bool neg = eat('-');
            skip();
            size_t j = i_;
            while (i_ < s_.size() && (isdigit((unsigned char)s_[i_]) || (paren && s_[i_] == '/'))) ++i_;
            if (j == i_) fail("exponent must be a number");
            p.num = numeric(s_.substr(j, i_ - j).c_str());
            if (neg) p.num = -p.num;
            if (paren && !eat(')')) fail("missing ')' in exponent");
            p.kids.push_back(b);
            return p;
        }
        return b;
    }
    Node primary() {
        skip();
        if (i_ >= s_.size()) fail("unexpected end");
        char ch = s_[i_];
        if (ch == '(') { ++i_; Node n = expr(); if (!eat(')')) fail("missing ')'"); return n; }
        if (isdigit((unsigned char)ch) || ch == '.') {
            size_t j = i_;
            while (i_ < s_.size() && (isdigit((unsigned char)s_[i_]) || s_[i_] == '.')) ++i_;
            std::string t = s_.substr(j, i_ - j);
            Node n; n.k = Node::NUM;
            size_t dot = t.find('.');
            if (dot == std::string::npos) n.num = numeric(t.c_str());
            else {   // decimal -> exact rational
                std::string digits = t.substr(0, dot) + t.substr(dot + 1);
                std::string den = "1" + std::string(t.size() - dot - 1, '0');
                n.num = numeric(digits.c_str()) / numeric(den.c_str());
            }
            return n;
        }
        if (isalpha((unsigned char)ch)) {
            size_t j = i_;
            while (i_ < s_.size() && (isalnum((unsigned char)s_[i_]) || s_[i_] == '_')) ++i_;
            std::string id = s_.substr(j, i_ - j);
            skip();
            if (i_ < s_.size() && s_[i_] == '(') {
                ++i_;
                Node f; f.k = Node::FUNC; f.name = id;
                f.kids.push_back(expr());
                if (!eat(')')) fail("missing ')' after " + id);
                return f;
            }
            Node n; n.k = Node::SYM; n.name = id;
            return n;
        }
        fail(std::string("unexpected '") + ch + "'");
    }
};

void number(Node &n, int &next) {
    n.id = next++;
    for (Node &k : n.kids) number(k, next);
}

Node parse(const std::string &s) {
    Node n = Parser(s).parse();
    int next = 0;
    number(n, next);
    return n;
}

std::string num_text(const numeric &v) {
    std::ostringstream o; o << v; return o.str();
}

// Prints in the transcription language (re-parseable).
std::string text(const Node &n, int prec = 0) {
    std::string r;
    switch (n.k) {
    case Node::NUM: {
        r = num_text(n.num);
        bool complex_form = r.find('/') != std::string::npos || r[0] == '-';
        return complex_form && prec > 0 ? "(" + r + ")" : r;
    }
    case Node::SYM: return n.name;
    case Node::FUNC: return n.name + "(" + text(n.kids[0]) + ")";
    case Node::POW: return text(n.kids[0], 3) + "^" +
                           (n.num.is_negative() || !n.num.is_integer() ? "(" + num_text(n.num) + ")"
                                                                      : num_text(n.num));
    case Node::ADD:
        for (size_t i = 0; i < n.kids.size(); ++i) {
            if (i == 0) r += n.flag[i] < 0 ? "-" : "";
            else r += n.flag[i] < 0 ? " - " : " + ";
            r += text(n.kids[i], 1);
        }
        return prec > 0 ? "(" + r + ")" : r;
    case Node::MUL:
        for (size_t i = 0; i < n.kids.size(); ++i) {
            if (i > 0) r += n.flag[i] ? "/" : "*";
            r += text(n.kids[i], n.flag[i] ? 3 : 2);
        }
        return prec > 2 ? "(" + r + ")" : r;
    }
    return r;
}

const Node *find_id(const Node &n, int id) {
    if (n.id == id) return &n;
    for (const Node &k : n.kids)
        if (const Node *f = find_id(k, id)) return f;
    return nullptr;
}

void collect(const Node &n, std::vector<const Node *> &out) {
    out.push_back(&n);
    for (const Node &k : n.kids) collect(k, out);
}

// =============================================================================
// 2. Conversion to GiNaC
// =============================================================================
// Angles are rationalised: an angle symbol carries (cos, sin) as rational
// functions of a parameter (Weierstrass t, or w for theta*); sin and cos of
// integer combinations of angles follow from the addition theorems, so the
// exact checks never meet a transcendental function.
struct Ctx {
    std::map<std::string, ex> sym;
    std::map<std::string, std::pair<ex, ex>> angle;
};

std::pair<ex, ex> to_angle(const Node &n, const Ctx &c);
ex to_ex(const Node &n, const Ctx &c);

std::pair<ex, ex> to_angle(const Node &n, const Ctx &c) {
    switch (n.k) {
    case Node::SYM: {
        auto it = c.angle.find(n.name);
        if (it == c.angle.end()) throw std::runtime_error("not an angle: " + n.name);
        return it->second;
    }
    case Node::ADD: {
        ex co = 1, si = 0;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            auto [c2, s2] = to_angle(n.kids[i], c);
            if (n.flag[i] < 0) s2 = -s2;
            ex nc = co * c2 - si * s2, ns = si * c2 + co * s2;
            co = nc; si = ns;
        }
        return {co, si};
    }
    case Node::MUL: {
        numeric k = 1;
        const Node *a = nullptr;
        for (size_t i = 0; i < n.kids.size(); ++i) {
            if (n.kids[i].k == Node::NUM && !n.flag[i]) k *= n.kids[i].num;
            else if (!a && !n.flag[i]) a = &n.kids[i];
            else throw std::runtime_error("angle: unsupported product");
        }
        if (!a || !k.is_pos_integer()) throw std::runtime_error("angle: need n*angle");
        auto [c1, s1] = to_angle(*a, c);
        ex co = 1, si = 0;
        for (long j = 0; j < k.to_long(); ++j) {
            ex nc = co * c1 - si * s1, ns = si * c1 + co * s1;
            co = nc; si = ns;
        }
        return {co, si};
    }
    default: throw std::runtime_error("angle: unsupported argument " + text(n));
    }
}

ex to_ex(const Node &n, const Ctx &c) {
    switch (n.k) {
    case Node::NUM: return n.num;
    case Node::SYM: {
        if (n.name == "pi") return Pi;
        auto it = c.sym.find(n.name);
        if (it == c.sym.end()) throw std::runtime_error("no value for symbol " + n.name);
        return it->second;
    }
    case Node::POW: return pow(to_ex(n.kids[0], c), n.num);
    case Node::ADD: {
        ex r = 0;
        for (size_t i = 0; i < n.kids.size(); ++i) r += n.flag[i] * to_ex(n.kids[i], c);
        return r;
    }
    case Node::MUL: {
        ex r = 1;
        for (size_t i = 0; i < n.kids.size(); ++i)
            r = n.flag[i] ? r / to_ex(n.kids[i], c) : r * to_ex(n.kids[i], c);
        return r;
    }
    case Node::FUNC: {
        const Node &a = n.kids[0];
        if (n.name == "sin" || n.name == "cos") {
            try {
                auto cs = to_angle(a, c);
                return n.name == "cos" ? cs.first : cs.second;
            } catch (const std::runtime_error &) {
                ex x = to_ex(a, c);   // not a rationalisable angle: keep the function
                return n.name == "cos" ? cos(x) : sin(x);
            }
        }
        if (n.name == "sqrt") return sqrt(to_ex(a, c));
        if (n.name == "acos") return acos(to_ex(a, c));
        if (n.name == "tan") return tan(to_ex(a, c));
        throw std::runtime_error("unknown function " + n.name);
    }
    }
    return 0;
}

// =============================================================================
// 3. Dimensions (mass, length, time; exponents doubled so sqrt stays integral)
// =============================================================================
struct Dim {
    int m = 0, l = 0, t = 0;
    bool operator==(const Dim &o) const { return m == o.m && l == o.l && t == o.t; }
    bool operator!=(const Dim &o) const { return !(*this == o); }
    bool operator<(const Dim &o) const { return std::tie(m, l, t) < std::tie(o.m, o.l, o.t); }
    Dim operator+(const Dim &o) const { return {m + o.m, l + o.l, t + o.t}; }
    Dim operator-(const Dim &o) const { return {m - o.m, l - o.l, t - o.t}; }
    Dim scale(const numeric &q) const {
        numeric a = q * m, b = q * l, c = q * t;
        if (!a.is_integer() || !b.is_integer() || !c.is_integer())
            throw std::runtime_error("dimension: fractional exponent");
        return {(int)a.to_int(), (int)b.to_int(), (int)c.to_int()};
    }
};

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

struct DimIssue {
    int node_id;
    std::string term;
    Dim got, want;
};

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

// =============================================================================
// 4. Exact equivalence
// =============================================================================
struct Spec;   // the reference of one label

void symbols_of(const ex &e, std::set<ex, ex_is_less> &out) {
    if (is_a<symbol>(e)) { out.insert(e); return; }
    for (size_t i = 0; i < e.nops(); ++i) symbols_of(e.op(i), out);
}

struct Points {
    std::mt19937_64 rng{20240611};
    bool squares = false;   // every value a rational square (radicands of (28))
    numeric draw() {
        std::uniform_int_distribution<int> num(1, 997), den(1, 991);
        numeric v = numeric(num(rng), den(rng));
        return squares ? v * v : v;
    }
    exmap point(const ex &e) {
        std::set<ex, ex_is_less> s;
        symbols_of(e, s);
        exmap m;
        for (const ex &x : s) m[x] = draw();
        return m;
    }
};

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
struct Spec {
    std::string label;
    ex R;                       // reference, in the units of the check
    Ctx ctx;                    // printed names -> reference symbols/values
    bool equation = false;
    bool squares = false;       // radicands: draw squares
    bool square_compare = false;// compare P^2 with R^2 (both positive)
    std::vector<std::string> carriers;   // unit carriers for dimension fixes
    std::string derivation;     // how R was built, one line
};

struct Refs {
    std::map<std::string, Spec> spec;
    std::vector<std::string> normalisation_notes;
    std::map<std::string, ex> aux;     // a b c d alpha1 alpha2 Delta (paper variant)
    std::map<std::string, ex> aux_rot; // the same from the rotary matrix
};

symbol &S_(const std::string &n) {
    static std::map<std::string, std::unique_ptr<symbol>> m;
    auto &p = m[n];
    if (!p) p = std::make_unique<symbol>(n);
    return *p;
}

// Expanded sum -> monomial -> coefficient.
using TermMap = std::map<ex, ex, ex_is_less>;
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
    // about the base (M1 h1^2 + I1), I_theta = J1 (runtime/core/foundation.c).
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
// 6. Readings, edits and detectors
// =============================================================================
const std::vector<std::vector<std::string>> &confusable() {
    static const std::vector<std::vector<std::string>> c = {
        {"Kphi", "Ktheta", "Kv"}, {"Cphi", "Ctheta", "Cv"}, {"a", "b", "c", "d"},
        {"alpha1", "alpha2"}, {"nu", "gamma"}, {"I1", "J1", "Iphi"}, {"Dv", "Dphi", "Dtheta"},
        {"Bv", "Bphi", "Btheta"}, {"A1", "A2"}, {"Phi1", "Phi2"}, {"Phi3", "Phi4"},
        {"C3", "S3"}, {"C4", "S4"}, {"sigma1", "sigma2"}, {"sigma3", "sigma4"},
        {"zeta_x", "zeta_theta"}};
    return c;
}

struct Edit {
    enum Kind { SUB, EXCHANGE, FUNC_SWAP, FUNC_DROP, BRACKET } k;
    int id = -1;              // target node
    std::string a, b;         // SUB: new name; EXCHANGE: a <-> b; FUNC_SWAP: new name
    int prefix = 0;           // BRACKET: leading factors extended over the sum
};

void apply_rec(Node &n, const Edit &e) {
    if (e.k == Edit::EXCHANGE && n.k == Node::SYM) {
        if (n.name == e.a) n.name = e.b; else if (n.name == e.b) n.name = e.a;
    }
    if (n.id == e.id) {
        switch (e.k) {
        case Edit::SUB: n.name = e.a; break;
        case Edit::FUNC_SWAP: n.name = e.a; break;
        case Edit::FUNC_DROP: { Node k = n.kids[0]; n = k; n.id = -2; return; }
        case Edit::BRACKET: {
            // ADD whose first term is MUL(f1..fk): f1..fp * (rest of t1 + t2 + ...)
            Node &t1 = n.kids[0];
            Node outer; outer.k = Node::MUL;
            Node rest = t1;
            rest.kids.assign(t1.kids.begin() + e.prefix, t1.kids.end());
            rest.flag.assign(t1.flag.begin() + e.prefix, t1.flag.end());
            if (rest.flag[0]) {   // leading division: 1/x
                Node one; one.k = Node::NUM; one.num = 1;
                rest.kids.insert(rest.kids.begin(), one); rest.flag.insert(rest.flag.begin(), 0);
            }
            if (rest.kids.size() == 1) { Node k = rest.kids[0]; rest = k; }
            for (int i = 0; i < e.prefix; ++i) { outer.kids.push_back(t1.kids[i]); outer.flag.push_back(t1.flag[i]); }
            Node sum = n;
            sum.kids[0] = rest;
            outer.kids.push_back(sum); outer.flag.push_back(0);
            n = outer; n.id = -2;
            return;
        }
        default: break;
        }
    }
    for (Node &k : n.kids) apply_rec(k, e);
}

Node apply_edits(const Node &n, const std::vector<Edit> &es) {
    Node r = n;
    for (const Edit &e : es) apply_rec(r, e);
    return r;
}

// The smallest term of a sum (or factor of a product) that holds node id and
// is more than the node itself: how a reader finds the place in the print.
std::string context_of(const Node &root, int id) {
    // Terms of sums that hold the node, innermost first; the first whose
    // text occurs once in the formula names the place unambiguously.
    std::vector<const Node *> chain;
    std::function<void(const Node &)> rec = [&](const Node &n) {
        for (const Node &k : n.kids) {
            if (!find_id(k, id)) continue;
            if (n.k == Node::ADD && k.id != id) chain.push_back(&k);
            if (root.k == Node::MUL && &n == &root && k.id != id && k.k != Node::ADD) chain.push_back(&k);
            rec(k);
        }
    };
    rec(root);
    std::reverse(chain.begin(), chain.end());
    std::string whole = text(root);
    for (const Node *t : chain) {
        std::string s = text(*t, 2);
        size_t first = whole.find(s);
        if (first != std::string::npos && whole.find(s, first + 1) == std::string::npos)
            return (t->k == Node::ADD ? "the factor " : "the term ") + s;
    }
    return "the formula";
}

std::string describe(const Node &orig, const Edit &e) {
    const Node *t = find_id(orig, e.id);
    switch (e.k) {
    case Edit::SUB: return "replace " + t->name + " by " + e.a + " in " + context_of(orig, e.id);
    case Edit::EXCHANGE: return "exchange " + e.a + " and " + e.b + " throughout";
    case Edit::FUNC_SWAP: return "replace " + text(*t) + " by " + e.a + "(" + text(t->kids[0]) + ")";
    case Edit::FUNC_DROP: return "replace " + text(*t) + " by " + text(t->kids[0]);
    case Edit::BRACKET: {
        Node pre; pre.k = Node::MUL;
        for (int i = 0; i < e.prefix; ++i) { pre.kids.push_back(t->kids[0].kids[i]); pre.flag.push_back(t->kids[0].flag[i]); }
        if (pre.kids.size() == 1) { Node child = pre.kids[0]; pre = std::move(child); }
        return "the bracket opened by " + text(pre, 2) + " extends over the whole sum";
    }
    }
    return "";
}

std::vector<Edit> candidate_edits(const Node &P) {
    std::vector<const Node *> all;
    collect(P, all);
    std::vector<Edit> out;
    std::set<std::string> present;
    for (const Node *n : all) if (n->k == Node::SYM) present.insert(n->name);
    for (const Node *n : all) {
        if (n->k == Node::SYM)
            for (auto &set : confusable())
                if (std::find(set.begin(), set.end(), n->name) != set.end())
                    for (auto &o : set) if (o != n->name) out.push_back({Edit::SUB, n->id, o, "", 0});
        if (n->k == Node::FUNC && (n->name == "sin" || n->name == "cos")) {
            out.push_back({Edit::FUNC_SWAP, n->id, n->name == "sin" ? "cos" : "sin", "", 0});
            out.push_back({Edit::FUNC_DROP, n->id, "", "", 0});
        }
        if (n->k == Node::ADD && n->kids[0].k == Node::MUL && n->flag[0] > 0)
            for (size_t p = 1; p < n->kids[0].kids.size(); ++p)
                if (!n->kids[0].flag[p - 1]) out.push_back({Edit::BRACKET, n->id, "", "", (int)p});
    }
    for (auto &set : confusable())
        for (size_t i = 0; i < set.size(); ++i)
            for (size_t j = i + 1; j < set.size(); ++j)
                if (present.count(set[i]) && present.count(set[j]))
                    out.push_back({Edit::EXCHANGE, -1, set[i], set[j], 0});
    return out;
}

struct Audit {
    const Spec &spec;
    Points pts;
    // Screening points: the reference and every context value evaluated once,
    // so a candidate costs one walk of its AST in exact rationals.  Point 2
    // is point 0 scaled by 4 (the monomial-ratio test of the factor detector).
    struct Pt { Ctx c; ex R; };
    std::vector<Pt> pt;
    explicit Audit(const Spec &s) : spec(s) {
        pts.squares = s.squares;
        std::set<ex, ex_is_less> all;
        symbols_of(s.R, all);
        for (auto &[k, e] : s.ctx.sym) symbols_of(e, all);
        for (auto &[k, e] : s.ctx.angle) { symbols_of(e.first, all); symbols_of(e.second, all); }
        exmap m0;
        for (int k = 0; k < 2; ++k) {
            for (int tries = 0; tries < 20; ++tries) {
                exmap m;
                for (const ex &x : all) m[x] = pts.draw();
                Pt p;
                if (!numeric_ctx(m, p)) continue;
                pt.push_back(p);
                if (k == 0) m0 = m;
                break;
            }
        }
        exmap m2;
        for (auto &[x, v] : m0) m2[x] = 4 * v;
        Pt p2;
        if (pt.size() == 2 && numeric_ctx(m2, p2)) pt.push_back(p2);
        if (pt.size() < 2) throw std::runtime_error("no evaluable screening point for " + s.label);
    }
    bool numeric_ctx(const exmap &m, Pt &p) {
        try {
            for (auto &[k, e] : spec.ctx.sym) p.c.sym[k] = expand(e.subs(m, subs_options::no_pattern));
            for (auto &[k, e] : spec.ctx.angle)
                p.c.angle[k] = {expand(e.first.subs(m, subs_options::no_pattern)),
                                expand(e.second.subs(m, subs_options::no_pattern))};
            p.R = expand(spec.R.subs(m, subs_options::no_pattern));
            return true;
        } catch (const std::exception &) { return false; }
    }
    bool val(const Node &n, const Pt &p, ex &v) const {
        try {
            v = expand(to_ex(n, p.c));
            if (spec.square_compare) v = expand(v * v);
            return true;
        } catch (const std::exception &) { return false; }
    }
    // One-point-pair screen; sign = -1 tests P = -R.
    bool screen(const Node &n, int sign = 1) const {
        ex v0, v1;
        if (!val(n, pt[0], v0) || !val(n, pt[1], v1)) return false;
        if (!spec.equation) return expand(v0 - sign * pt[0].R).is_zero() && expand(v1 - sign * pt[1].R).is_zero();
        if (pt[0].R.is_zero() || v0.is_zero()) return false;
        ex lam = v0 / pt[0].R;
        return expand(v1 - lam * pt[1].R).is_zero();
    }
    // Whether printed/reference can be a monomial: its value must scale by a
    // power of 2 when every variable is scaled by 4.
    bool ratio_may_be_monomial(const Node &n) const {
        if (pt.size() < 3) return true;
        ex v0, v2;
        if (!val(n, pt[0], v0) || !val(n, pt[2], v2) || pt[0].R.is_zero() || pt[2].R.is_zero() || v0.is_zero())
            return false;
        ex q = (v2 / pt[2].R) / (v0 / pt[0].R);
        if (!is_a<numeric>(q) || !ex_to<numeric>(q).is_rational()) return false;
        numeric qn = ex_to<numeric>(q);
        for (int j = -60; j <= 60; ++j) if (qn == GiNaC::pow(numeric(2), j)) return true;
        return false;
    }
    ex conv(const Node &n) const {
        ex e = to_ex(n, spec.ctx);
        return spec.square_compare ? ex(pow(e, 2)) : e;
    }
    // printed == reference (equations: up to a nonzero constant factor)
    bool same(const ex &P, bool full) {
        if (!spec.equation) return is_zero_exact(P - spec.R, pts, full);
        for (int tries = 0; tries < 12; ++tries) {
            exmap m = pts.point(P - spec.R);
            ex vp, vr;
            if (!value_at(P, m, vp) || !value_at(spec.R, m, vr) || vr.is_zero()) continue;
            ex lam = vp / vr;
            if (!is_a<numeric>(lam) || lam.is_zero()) return false;
            return is_zero_exact(P - lam * spec.R, pts, full);
        }
        return false;
    }
    // Screen, then the full decision (random points and normal()).
    bool same_node(const Node &n) {
        if (!screen(n)) return false;
        try { return same(conv(n), true); } catch (const std::runtime_error &) { return false; }
    }
};

// All readings of the undefined symbols of P, in the order of reading_rules().
std::vector<std::pair<Node, std::string>> readings(const Node &P) {
    std::vector<const Node *> all;
    collect(P, all);
    std::vector<std::pair<int, const ReadingRule *>> slots;
    for (const Node *n : all)
        if (n->k == Node::SYM)
            for (const ReadingRule &r : reading_rules())
                if (r.symbol == n->name) slots.push_back({n->id, &r});
    std::vector<std::pair<Node, std::string>> out;
    size_t total = 1;
    for (auto &s : slots) total *= s.second->candidates.size();
    for (size_t code = 0; code < total; ++code) {
        size_t c = code;
        std::vector<Edit> es;
        std::map<std::string, std::vector<std::string>> chosen;
        std::vector<Edit> rev;
        for (auto it = slots.rbegin(); it != slots.rend(); ++it) {
            auto &s = *it;
            size_t nc = s.second->candidates.size();
            const std::string &name = s.second->candidates[c % nc];
            c /= nc;
            rev.push_back({Edit::SUB, s.first, name, "", 0});
        }
        for (auto it = rev.rbegin(); it != rev.rend(); ++it) {
            es.push_back(*it);
            chosen[find_id(P, it->id)->name].push_back(it->a);
        }
        std::string desc;
        for (auto &[sym, names] : chosen) {
            if (!desc.empty()) desc += "; ";
            desc += sym + " read as ";
            bool alleq = std::all_of(names.begin(), names.end(), [&](const std::string &x) { return x == names[0]; });
            if (alleq) desc += names[0];
            else for (size_t i = 0; i < names.size(); ++i) desc += (i ? ", " : "") + names[i];
            if (!alleq) desc += " (in order of appearance)";
        }
        out.push_back({apply_edits(P, es), desc});
    }
    return out;
}

std::string ex_text(const ex &e) { std::ostringstream o; o << e; return o.str(); }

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

bool term_map_has_ref(const ex &R, const ex &mono) {
    TermMap r;
    return term_map(R, r) && r.count(mono);
}

// A monomial as numerator/denominator, factors in name order (Omega first),
// times optional unit carriers, e.g. -Omega^2*Cv*Ctheta/(Ktheta*Kv).
std::string monomial_text(const ex &coef, const ex &mono, const std::string &carriers) {
    std::vector<std::pair<std::string, numeric>> f;
    auto add = [&](const ex &x) {
        if (is_a<power>(x)) f.push_back({ex_text(x.op(0)), ex_to<numeric>(x.op(1))});
        else f.push_back({ex_text(x), numeric(1)});
    };
    if (is_a<mul>(mono)) for (size_t i = 0; i < mono.nops(); ++i) add(mono.op(i));
    else if (!mono.is_equal(1)) add(mono);
    if (!carriers.empty()) {
        Node c = parse(carriers);
        std::vector<const Node *> all;
        collect(c, all);
        for (const Node *n : all) {
            if (n->k == Node::POW) f.push_back({n->kids[0].name, n->num});
            else if (n->k == Node::SYM && (all.size() == 1 || n == all[0] || true)) {
                bool under_pow = false;
                for (const Node *m : all) if (m->k == Node::POW && &m->kids[0] == n) under_pow = true;
                if (!under_pow) f.push_back({n->name, numeric(1)});
            }
        }
    }
    std::map<std::string, numeric> merged;
    for (auto &[n, e] : f) merged[n] += e;
    std::vector<std::pair<std::string, numeric>> fs(merged.begin(), merged.end());
    std::stable_sort(fs.begin(), fs.end(), [](const auto &a, const auto &b) {
        return (a.first == "Omega") > (b.first == "Omega");
    });
    numeric c = ex_to<numeric>(coef);
    std::string num, den;
    auto put = [](std::string &s, const std::string &n, const numeric &e) {
        if (!s.empty()) s += "*";
        s += n;
        if (e != 1) s += "^" + num_text(e);
    };
    for (auto &[n, e] : fs) {
        if (e.is_zero()) continue;
        if (e.is_positive()) put(num, n, e); else put(den, n, -e);
    }
    numeric cn = c.numer(), cd = c.denom();
    std::string r = cn.is_negative() ? "-" : "";
    numeric an = abs(cn);
    if (an != 1 || num.empty()) r += num_text(an) + (num.empty() ? "" : "*");
    r += num;
    if (cd != 1) den = num_text(cd) + (den.empty() ? "" : "*" + den);
    if (!den.empty()) r += "/" + (den.find('*') != std::string::npos ? "(" + den + ")" : den);
    return r;
}

Verdict audit_one(const Spec &spec, const PrintedFormula &pf, const std::string &text_in) {
    Verdict v;
    v.label = pf.label;
    v.quantity = pf.quantity;
    v.printed_text = text_in;
    v.derived_text = ex_text(spec.R);
    Audit au(spec);
    Node P0 = parse(text_in);

    // ---- readings ----------------------------------------------------------
    auto rs = readings(P0);
    size_t pick = 0;
    bool right = false;
    for (size_t i = 0; i < rs.size(); ++i) {
        if (au.same_node(rs[i].first)) {
            pick = i; right = true; break;
        }
    }
    Node P = rs[pick].first;
    v.reading = rs[pick].second;
    if (rs.size() > 1 && right) {
        int nright = 0;
        for (auto &r : rs) if (au.screen(r.first)) ++nright;
        v.notes.push_back(std::to_string(nright) + " of " + std::to_string(rs.size()) +
                          " candidate readings make the formula right; the first in the order of the reading rules is reported");
    } else if (rs.size() > 1) {
        v.notes.push_back("none of the " + std::to_string(rs.size()) + " candidate readings makes the formula right");
    }

    // ---- dimensions of the formula as read ----------------------------------
    std::vector<DimIssue> issues;
    dim_of(P, issues);
    v.dimension_ok = issues.empty();
    for (auto &is : issues) {
        if (!v.dimension_note.empty()) v.dimension_note += "; ";
        v.dimension_note += "term " + is.term + " has dimension " + dim_text(is.got) + ", the other terms of its sum " + dim_text(is.want);
    }
    if (issues.empty()) v.dimension_note = "every term of every sum has the same dimension";

    Node C = P;   // the corrected formula
    std::vector<std::string> fixes;
    if (right) {
        v.detector = "none";
    } else {
        ex Pe = au.conv(P);
        bool found = false;
        // -- overall sign
        if (!spec.equation && au.screen(P, -1) && is_zero_exact(Pe + spec.R, au.pts, true)) {
            v.detector = "sign";
            fixes.push_back("overall sign: the formula is the negative of the derived one");
            Node neg; neg.k = Node::ADD; neg.kids = {P}; neg.flag = {-1};
            C = neg; found = true;
        }
        // -- single edits, then pairs
        std::vector<Edit> eds = candidate_edits(P);
        if (!found) {
            for (const Edit &e : eds) {
                Node Q = apply_edits(P, {e});
                if (au.same_node(Q)) {
                    v.detector = e.k == Edit::BRACKET ? "bracket" : "swap";
                    fixes.push_back(describe(P, e));
                    C = Q; found = true; break;
                }
            }
        }
        bool laurent = false;
        if (!found) {
            TermMap a, b;
            laurent = term_map(Pe, a) && term_map(spec.R, b);
        }
        if (!found && (!laurent || eds.size() <= 40)) {
            for (size_t i = 0; i < eds.size() && !found; ++i)
                for (size_t j = i + 1; j < eds.size() && !found; ++j) {
                    if (eds[i].k == Edit::EXCHANGE || eds[j].k == Edit::EXCHANGE) continue;
                    if (eds[i].id == eds[j].id) continue;
                    Node Q = apply_edits(P, {eds[i], eds[j]});
                    if (au.same_node(Q)) {
                        v.detector = (eds[i].k == Edit::BRACKET || eds[j].k == Edit::BRACKET) ? "bracket+swap" : "swap (two)";
                        fixes.push_back(describe(P, eds[i]));
                        fixes.push_back(describe(P, eds[j]));
                        C = Q; found = true;
                    }
                }
        }
        // -- missing or extra factor
        std::vector<const Node *> nodes;
        collect(P, nodes);
        if (!found && !spec.equation && (au.ratio_may_be_monomial(P) || nodes.size() < 80)) {
            // A simple factor: numerator and denominator of printed/derived
            // each a monomial or a binomial such as (1 - nu).
            ex ratio = normal(Pe / spec.R);
            ex nd = ratio.numer_denom();
            std::function<bool(const ex &)> simple = [&](const ex &x) -> bool {
                if (is_a<symbol>(x) || is_a<numeric>(x)) return true;
                if (is_a<power>(x)) return simple(x.op(0));
                if (is_a<mul>(x)) { for (size_t i = 0; i < x.nops(); ++i) if (!simple(x.op(i))) return false; return true; }
                if (is_a<add>(x) && x.nops() <= 2) {
                    for (size_t i = 0; i < x.nops(); ++i)
                        if (x.op(i).has(Pi) || is_a<add>(x.op(i)) || (is_a<mul>(x.op(i)) && x.op(i).nops() > 2)) return false;
                    return true;
                }
                return false;
            };
            if (simple(nd.op(0)) && simple(nd.op(1)) && !ratio.is_equal(1) &&
                !(is_a<numeric>(ratio) && ratio.is_equal(-1))) {
                v.detector = "factor";
                ex inv = normal(1 / ratio);
                fixes.push_back("the printed formula carries an extra factor " + ex_text(ratio) +
                                "; multiply by " + ex_text(inv));
                std::string t = "(" + text(P) + ")*(" + ex_text(inv) + ")";
                C = parse(t); found = true;
            }
        }
        // -- missing/extra terms, after the edits that most reduce them
        if (!found && laurent) {
            auto diff_count = [&](const Node &Q, TermMap &miss) {
                miss.clear();
                TermMap d;
                try { if (!term_map(spec.R - au.conv(Q), d)) return 1 << 20; } catch (const std::runtime_error &) { return 1 << 20; }
                miss = d;
                return (int)d.size();
            };
            TermMap miss;
            int cur = diff_count(P, miss);
            Node Q = P;
            std::vector<std::string> edits_done;
            for (int round = 0; round < 3; ++round) {
                int bestc = cur; const Edit *be = nullptr;
                TermMap tmp;
                auto eq = candidate_edits(Q);
                for (const Edit &e : eq) {
                    int c = diff_count(apply_edits(Q, {e}), tmp);
                    if (c < bestc) { bestc = c; be = &e; }
                }
                if (!be) break;
                edits_done.push_back(describe(Q, *be));
                Q = apply_edits(Q, {*be});
                cur = bestc;
            }
            diff_count(Q, miss);
            for (auto &e : edits_done) fixes.push_back(e);
            TermMap pm;
            term_map(au.conv(Q), pm);
            std::string add_text = text(Q);
            for (auto &[mono, coef] : miss) {
                bool extra = !pm.count(mono) ? false : !term_map_has_ref(spec.R, mono);
                std::string dimfix;
                Dim got = dim_ex(mono);
                std::string t = monomial_text(coef, mono, "");
                if (got != Dim{} && dimension_fix(got, Dim{}, spec.carriers, dimfix))
                    t = monomial_text(coef, mono, dimfix);
                std::string plain = monomial_text(extra ? -coef : coef, mono, "");
                fixes.push_back(std::string(extra ? "extra term " : pm.count(mono) ? "wrong coefficient, add " : "missing term ") +
                                plain + (dimfix.empty() ? "" : " (dimensional form " + monomial_text(extra ? -coef : coef, mono, dimfix) + ")"));
                add_text += " + (" + t + ")";
            }
            v.detector = edits_done.empty() ? "terms" : "swap+terms";
            C = parse(add_text);
            found = true;
        }
        if (!found) {
            v.detector = "none found";
            fixes.push_back("no correction found by the detectors");
        }
    }
    // ---- dimension fix of what remains --------------------------------------
    {
        Node Cn = C;
        int dummy = 0;
        number(Cn, dummy);
        std::vector<DimIssue> ci;
        dim_of(Cn, ci);
        bool fixed_any = false;
        std::string t;
        for (auto &is : ci) {
            std::string f;
            if (!dimension_fix(is.got, is.want, spec.carriers, f)) continue;
            const Node *tn = find_id(Cn, is.node_id);
            std::string old = text(*tn, 2);
            fixes.push_back("dimension: multiply the term " + old + " by " + f);
            // rebuild by textual replacement of the node
            Node rep = parse("(" + old + ")*" + f);
            std::function<void(Node &)> rp = [&](Node &n) {
                if (n.id == is.node_id) { n = rep; n.id = -3; return; }
                for (Node &k : n.kids) rp(k);
            };
            rp(Cn);
            fixed_any = true;
        }
        if (fixed_any) {
            C = Cn;
            if (v.detector == "none") v.detector = "dimension";
        }
    }
    bool changed = text(C) != text(P);
    if (right && !changed) {
        v.status = (rs.size() == 1 && rs[0].second.empty()) ? "equivalent" : "equivalent_after_reading";
        v.correction = "none";
    } else {
        v.status = "differs";
        for (size_t i = 0; i < fixes.size(); ++i) v.correction += (i ? "; " : "") + fixes[i];
    }
    v.corrected = text(C);
    if (v.reading.empty()) v.reading = "";
    return v;
}

// =============================================================================
// 7. Fast numeric evaluation (impact)
// =============================================================================
// A GiNaC expression walked once into a flat register program over doubles;
// leaves are slots.  Shared subtrees are emitted once.
class Prog {
public:
    using Leaf = std::function<int(const ex &)>;   // slot index or -1
    Prog(const ex &e, const Leaf &leaf) : leaf_(leaf) { out_ = emit(e); }
    double run(const double *slot) const {
        double *r = regs_.data();
        for (const Ins &i : code_) {
            switch (i.op) {
            case CONST: r[i.dst] = i.c; break;
            case LOAD: r[i.dst] = slot[i.a]; break;
            case ADD: r[i.dst] = r[i.a] + r[i.b]; break;
            case MUL: r[i.dst] = r[i.a] * r[i.b]; break;
            case POWI: { double x = r[i.a], y = 1; long n = std::labs(i.n);
                         while (n) { if (n & 1) y *= x; x *= x; n >>= 1; }
                         r[i.dst] = i.n < 0 ? 1 / y : y; break; }
            case POWD: r[i.dst] = std::pow(r[i.a], i.c); break;
            case SIN: r[i.dst] = std::sin(r[i.a]); break;
            case COS: r[i.dst] = std::cos(r[i.a]); break;
            case ACOS: r[i.dst] = std::acos(std::max(-1.0, std::min(1.0, r[i.a]))); break;
            case ATAN2: r[i.dst] = std::atan2(r[i.a], r[i.b]); break;
            }
        }
        return r[out_];
    }
    size_t size() const { return code_.size(); }
private:
    enum Op { CONST, LOAD, ADD, MUL, POWI, POWD, SIN, COS, ACOS, ATAN2 };
    struct Ins { Op op; int dst, a, b; long n; double c; };
    std::vector<Ins> code_;
    mutable std::vector<double> regs_;
    std::map<ex, int, ex_is_less> memo_;
    Leaf leaf_;
    int out_;
    int put(Op op, int a = 0, int b = 0, long n = 0, double c = 0) {
        int d = (int)regs_.size();
        regs_.push_back(0);
        code_.push_back({op, d, a, b, n, c});
        return d;
    }
    int emit(const ex &e) {
        auto it = memo_.find(e);
        if (it != memo_.end()) return it->second;
        int r;
        int s = leaf_(e);
        if (s >= 0) r = put(LOAD, s);
        else if (is_a<numeric>(e)) {
            if (!ex_to<numeric>(e).is_real()) throw std::runtime_error("complex constant in a real program");
            r = put(CONST, 0, 0, 0, ex_to<numeric>(e).to_double());
        } else if (e.is_equal(Pi)) r = put(CONST, 0, 0, 0, 3.14159265358979323846);
        else if (is_a<add>(e) || is_a<mul>(e)) {
            r = emit(e.op(0));
            for (size_t i = 1; i < e.nops(); ++i) r = put(is_a<add>(e) ? ADD : MUL, r, emit(e.op(i)));
        } else if (is_a<power>(e)) {
            const numeric &x = ex_to<numeric>(e.op(1));
            if (x.is_integer()) r = put(POWI, emit(e.op(0)), 0, x.to_long());
            else r = put(POWD, emit(e.op(0)), 0, 0, x.to_double());
        } else if (is_ex_the_function(e, sin)) r = put(SIN, emit(e.op(0)));
        else if (is_ex_the_function(e, cos)) r = put(COS, emit(e.op(0)));
        else if (is_ex_the_function(e, acos)) r = put(ACOS, emit(e.op(0)));
        else if (is_ex_the_function(e, atan2)) r = put(ATAN2, emit(e.op(0)), emit(e.op(1)));
        else throw std::runtime_error("Prog: unsupported " + ex_text(e));
        memo_[e] = r;
        return r;
    }
};

// Slot layout shared by the programs.
enum { SL_Z = 0, SL_OMEGA = 4, SL_P = 5, SL_SIG = 20, SL_DF = 24, SL_Q3 = 28, SL_Q4 = 29,
       SL_W = 30, SL_A = 31, SL_N = 32 };

int leaf_slot(const ex &e) {
    const Symbols &S = syms();
    for (int k = 0; k < 4; ++k) if (e.is_equal(S.z[k])) return SL_Z + k;
    if (e.is_equal(S.Omega)) return SL_OMEGA;
    auto ps = S.params();
    for (size_t i = 0; i < ps.size(); ++i) if (e.is_equal(ps[i].first)) return SL_P + (int)i;
    ex W = S.Omega;
    ex sf[4] = {sig1(W), sig2(W), sig3(W), sig4(W)};
    for (int k = 0; k < 4; ++k) if (e.is_equal(sf[k])) return SL_SIG + k;
    if (e.is_equal(df_c(S.Q3, S.alpha))) return SL_DF + 0;
    if (e.is_equal(df_s(S.Q3, S.alpha))) return SL_DF + 1;
    if (e.is_equal(df_c(S.Q4, S.alpha))) return SL_DF + 2;
    if (e.is_equal(df_s(S.Q4, S.alpha))) return SL_DF + 3;
    if (e.is_equal(S.Q3)) return SL_Q3;
    if (e.is_equal(S.Q4)) return SL_Q4;
    if (e.is_equal(describing_function().w)) return SL_W;
    if (e.is_equal(S_("A_df"))) return SL_A;
    if (is_a<symbol>(e)) throw std::runtime_error("Prog: no slot for " + ex_text(e));
    return -1;
}

struct Model {
    std::vector<std::unique_ptr<Prog>> F, sigma;   // residual (4), sigma (4)
    std::unique_ptr<Prog> c, s;    // describing function: in w (derived) or A (printed)
    bool df_in_A = false;
};

struct Scenario {
    std::string name;
    double h;
};

struct Peaks { bool ok = false; int failed = 0; double v[5] = {0, 0, 0, 0, 0}; };

// Spectrum over ~300 Omega points by Newton with a finite-difference
// Jacobian, warm-started; peaks refined by a parabola through three points.
Peaks sweep(const Model &m, const double *p) {
    double sl[SL_N] = {0};
    for (int i = 0; i < 15; ++i) sl[SL_P + i] = p[i];
    const int N = 300;
    std::vector<double> Om(N), a[4];
    for (auto &x : a) x.assign(N, NAN);
    double z[4] = {0, 0, 0, 0};
    auto resid = [&](const double *zz, double *F) {
        for (int k = 0; k < 4; ++k) sl[SL_Z + k] = zz[k];
        double q3 = std::pow(zz[0] + zz[2], 2) + std::pow(zz[1] + zz[3], 2);
        double q4 = std::pow(zz[0] - zz[2], 2) + std::pow(zz[1] - zz[3], 2);
        sl[SL_Q3] = q3; sl[SL_Q4] = q4;
        double q[2] = {q3, q4};
        for (int e = 0; e < 2; ++e) {
            double A = std::sqrt(q[e]);
            double cv = 1, sv = 0;
            if (A > 1) {
                sl[SL_W] = std::sqrt(A - 1);
                sl[SL_A] = A;
                cv = m.c->run(sl); sv = m.s->run(sl);
            }
            sl[SL_DF + 2 * e] = cv; sl[SL_DF + 2 * e + 1] = sv;
        }
        for (int i = 0; i < 4; ++i) F[i] = m.F[i]->run(sl);
    };
    auto norm = [](const double *F) { double r = 0; for (int i = 0; i < 4; ++i) r = std::max(r, std::fabs(F[i])); return r; };
    Peaks pk;
    for (int k = 0; k < N; ++k) {
        Om[k] = 0.05 + (3.0 - 0.05) * k / (N - 1);
        sl[SL_OMEGA] = Om[k];
        for (int j = 0; j < 4; ++j) sl[SL_SIG + j] = m.sigma[j]->run(sl);
        bool conv = false;
        for (int attempt = 0; attempt < 2 && !conv; ++attempt) {
            double x[4];
            for (int i = 0; i < 4; ++i) x[i] = attempt ? 0.0 : z[i];
            double F[4];
            resid(x, F);
            for (int it = 0; it < 60; ++it) {
                double f0 = norm(F);
                if (f0 < 1e-11) { conv = true; break; }
                double J[4][5];
                for (int j = 0; j < 4; ++j) {
                    double xh[4] = {x[0], x[1], x[2], x[3]}, Fh[4];
                    double h = 1e-7 * std::max(1.0, std::fabs(x[j]));
                    xh[j] += h;
                    resid(xh, Fh);
                    for (int i = 0; i < 4; ++i) J[i][j] = (Fh[i] - F[i]) / h;
                }
                for (int i = 0; i < 4; ++i) J[i][4] = -F[i];
                bool sing = false;
                for (int c = 0; c < 4; ++c) {   // Gauss with partial pivoting
                    int pr = c;
                    for (int r = c + 1; r < 4; ++r) if (std::fabs(J[r][c]) > std::fabs(J[pr][c])) pr = r;
                    if (std::fabs(J[pr][c]) < 1e-300) { sing = true; break; }
                    for (int q = 0; q < 5; ++q) std::swap(J[c][q], J[pr][q]);
                    for (int r = c + 1; r < 4; ++r) {
                        double f = J[r][c] / J[c][c];
                        for (int q = c; q < 5; ++q) J[r][q] -= f * J[c][q];
                    }
                }
                if (sing) break;
                double dx[4];
                for (int r = 3; r >= 0; --r) {
                    double sum = J[r][4];
                    for (int q = r + 1; q < 4; ++q) sum -= J[r][q] * dx[q];
                    dx[r] = sum / J[r][r];
                }
                double lam = 1;
                bool stepped = false;
                for (int hv = 0; hv < 12; ++hv, lam /= 2) {
                    double xn[4], Fn[4];
                    for (int i = 0; i < 4; ++i) xn[i] = x[i] + lam * dx[i];
                    resid(xn, Fn);
                    if (std::isfinite(norm(Fn)) && norm(Fn) < f0) {
                        for (int i = 0; i < 4; ++i) { x[i] = xn[i]; F[i] = Fn[i]; }
                        stepped = true; break;
                    }
                }
                if (!stepped) { conv = norm(F) < 1e-9; break; }
            }
            if (conv) for (int i = 0; i < 4; ++i) z[i] = x[i];
        }
        if (!conv) { pk.failed++; continue; }
        a[0][k] = std::hypot(z[0], z[1]);
        a[1][k] = std::hypot(z[2], z[3]);
        a[2][k] = std::hypot(z[0] + z[2], z[1] + z[3]);
        a[3][k] = std::hypot(z[0] - z[2], z[1] - z[3]);
    }
    if (pk.failed == N) return pk;
    for (int q = 0; q < 4; ++q) {
        int b = -1;
        for (int k = 0; k < N; ++k) if (std::isfinite(a[q][k]) && (b < 0 || a[q][k] > a[q][b])) b = k;
        double val = a[q][b], om = Om[b];
        if (b > 0 && b < N - 1 && std::isfinite(a[q][b - 1]) && std::isfinite(a[q][b + 1])) {
            double y0 = a[q][b - 1], y1 = a[q][b], y2 = a[q][b + 1];
            double den = y0 - 2 * y1 + y2;
            if (den < 0) {
                double t = 0.5 * (y0 - y2) / den;
                val = y1 - 0.25 * (y0 - y2) * t;
                om = Om[b] + t * (Om[1] - Om[0]);
            }
        }
        pk.v[q] = val;
        if (q == 0) pk.v[4] = om;
    }
    pk.ok = true;
    return pk;
}

} // namespace

// =============================================================================
// 8. Driver
// =============================================================================
namespace {

struct Session {
    const std::vector<Derived> &ds;
    std::vector<Node> ast;
    std::map<std::string, int> index;
    Refs refs;
    explicit Session(const std::vector<Derived> &d) : ds(d) {
        const auto &pf = printed_formulas();
        for (size_t i = 0; i < pf.size(); ++i) { ast.push_back(parse(pf[i].text)); index[pf[i].label] = (int)i; }
        refs = build_refs(ds, ast, index);
    }
    const PrintedFormula &pf(const std::string &l) const { return printed_formulas()[index.at(l)]; }
};

// Inputs of Table 1 at chi = 5, alpha = 0.1 (runtime/core/params.c
// defaults otherwise) -> p[] of enum ssi_param and the foundation chain.
struct Inputs { double h; double nu = 0.33, dens = 0.15, ebar = 0.2, omt = 1.0, zx = 0.05, zt = 0.05,
                alpha = 0.1, ga = 1.0, gyr = 0.70710678118654752440, fgyr = 0.5, chi = 5.0; };

// Foundation constants by the (28) chain, each formula the reference or,
// for the label replaced, the printed one (as read).
bool foundation(const Session &se, const Inputs &in, const std::string &replaced, const ex &printed,
                std::map<std::string, double> &out) {
    const Spec &any = se.refs.spec.at("28.Kv");
    double rho = 1.0 / (3.14159265358979323846 * in.h * in.dens), vs = in.chi * in.h / (2 * 3.14159265358979323846);
    std::map<std::string, double> val = {{"G", rho * vs * vs}, {"R", 1}, {"rho", rho}, {"nu", in.nu},
                                         {"M1", 1}, {"I1", in.fgyr * in.fgyr}, {"J1", in.gyr * in.gyr},
                                         {"Iphi", in.h * in.h}};   // paper variant: M1 h1^2
    const char *order[12] = {"28.Kv", "28.Bv", "28.Dv", "28.Cv", "28.Kphi", "28.Bphi", "28.Dphi",
                             "28.Cphi", "28.Ktheta", "28.Btheta", "28.Dtheta", "28.Ctheta"};
    for (const char *l : order) {
        ex e = l == replaced ? printed : se.refs.spec.at(l).R;
        exmap m;
        for (auto &[n, x] : val) m[any.ctx.sym.at(n)] = x;
        ex r = evalf(e.subs(m));
        if (!is_a<numeric>(r) || !ex_to<numeric>(r).is_real()) return false;
        double d = ex_to<numeric>(r).to_double();
        if (!std::isfinite(d)) return false;
        val[std::string(l).substr(3)] = d;
    }
    out = val;
    return true;
}

void set_params(const Inputs &in, const std::map<std::string, double> &f, double *p) {
    p[0] = in.h; p[1] = in.gyr * in.gyr; p[2] = in.fgyr * in.fgyr;
    p[3] = f.at("Kv"); p[4] = f.at("Cv"); p[5] = f.at("Kphi"); p[6] = f.at("Cphi");
    p[7] = f.at("Ktheta"); p[8] = f.at("Ctheta"); p[9] = in.zx; p[10] = in.zt; p[11] = in.omt;
    p[12] = 2 * in.ebar / (in.omt - in.ebar);   // eq. (27) solved for eta
    p[13] = in.alpha; p[14] = in.ga;
}

void impacts(Session &se, std::vector<Verdict> &vs) {
    const Symbols &S = syms();
    const Derived *paper = nullptr;
    for (const Derived &d : se.ds) if (d.v.name == "paper") paper = &d;
    const DescribingFunction &df = describing_function();
    auto prog = [](const ex &e) { return std::make_unique<Prog>(e, leaf_slot); };
    auto base_model = [&]() {
        Model m;
        for (int i = 0; i < 4; ++i) m.F.push_back(prog(paper->F[i]));
        for (int i = 0; i < 4; ++i) m.sigma.push_back(prog(paper->sigma[i]));
        m.c = prog(df.c); m.s = prog(df.s);
        return m;
    };
    // The foundation constants of the generated code's p[] are the model
    // symbols; the auxiliaries of the Appendix are expressions in them.
    std::map<std::string, const Verdict *> byl;
    for (const Verdict &v : vs) byl[v.label] = &v;
    auto corrected_ex = [&](const std::string &l, const Ctx &ctx) { return to_ex(parse(byl.at(l)->corrected), ctx); };
    auto printed_ex = [&](const std::string &l, const Ctx &ctx) {
        Node n = parse(byl.at(l)->printed_text);
        auto rs = readings(n);
        for (auto &r : rs) if (r.second == byl.at(l)->reading) return to_ex(r.first, ctx);
        return to_ex(rs[0].first, ctx);
    };
    std::vector<Scenario> sc = {{"tall (h1/R = 4)", 4.0}, {"short (h1/R = 1)", 1.0}};
    std::map<double, Peaks> base;
    Model bm = base_model();
    for (auto &s : sc) {
        Inputs in; in.h = s.h;
        std::map<std::string, double> f;
        foundation(se, in, "", 0, f);
        double p[15];
        set_params(in, f, p);
        base[s.h] = sweep(bm, p);
    }
    for (Verdict &v : vs) {
        const std::string &l = v.label;
        bool wrong = v.status == "differs";
        if (!wrong) {
            v.used_by_solver = false;
            v.impact_reason = "no numeric impact (" + std::string(v.status == "equivalent" ? "equivalent" : "equivalent after the reading") + ")";
            continue;
        }
        bool algebra_ok = v.detector == "dimension";
        if (algebra_ok) {
            v.impact_reason = "no numeric impact in the solver's units M1 = w_x = 1 (K1 = 1), where the dimensional slip vanishes; wrong in any other units";
            continue;
        }
        Model m = base_model();
        bool used = true;
        std::string why;
        std::string repl28;
        ex pr28;
        if (l == "A2a" || l == "A2b" || l == "A1.Delta" || l.rfind("A1.", 0) == 0 || l.rfind("A3", 0) == 0) {
            Ctx ctx = se.refs.spec.at("A3a").ctx;   // reference auxiliaries
            if (l.rfind("A3", 0) != 0) {
                std::string q = byl.at(l)->quantity;
                ctx.sym[q] = printed_ex(l, se.refs.spec.at(l).ctx);
                if (q == "alpha1" || q == "alpha2") {
                    ex a1 = ctx.sym["alpha1"], a2 = ctx.sym["alpha2"];
                    ctx.sym["Delta"] = pow(a1, 2) + pow(S.Omega, 2) * pow(a2, 2);
                }
                const char *sl[4] = {"A3a", "A3b", "A3c", "A3d"};
                for (int k = 0; k < 4; ++k) m.sigma[k] = prog(corrected_ex(sl[k], ctx));
                why = "sigma_1..4 from the corrected (A3) with the printed " + q;
            } else {
                int k = l[2] - 'a';
                m.sigma[k] = prog(printed_ex(l, ctx));
                why = "sigma_" + std::to_string(k + 1) + " from the printed (A3) with the derived auxiliaries";
            }
        } else if (l == "25a" || l == "25b") {
            ex A = S_("A_df");
            Ctx c;
            c.sym = {{"A", A}, {"alpha", S.alpha}, {"thstar", acos((A - 2) / A)}};
            ex pe = printed_ex(l, c) / A;
            if (l == "25a") m.c = prog(pe); else m.s = prog(pe);
            m.df_in_A = true;
            why = "the printed describing-function component in place of the derived one";
        } else if (l.rfind("28.", 0) == 0) {
            repl28 = l;
            pr28 = printed_ex(l, se.refs.spec.at(l).ctx);
            why = "the printed foundation coefficient in the (28) chain, the others as Richart-Hall-Woods";
        } else {
            used = false;
            why = "not used by the solver";
        }
        v.used_by_solver = used;
        v.impact_reason = why;
        if (!used) continue;
        for (auto &s : sc) {
            Inputs in; in.h = s.h;
            ImpactCase ic;
            ic.structure = s.name;
            std::map<std::string, double> f;
            const Peaks &b = base[s.h];
            ic.failed_ref = b.failed;
            for (int q = 0; q < 5; ++q) ic.ref[q] = b.v[q];
            if (!foundation(se, in, repl28, pr28, f)) { ic.ok = false; ic.failed_printed = 300; v.impact.push_back(ic); continue; }
            double p[15];
            set_params(in, f, p);
            Peaks pk = sweep(m, p);
            ic.failed_printed = pk.failed;
            ic.ok = b.ok && pk.ok;
            for (int q = 0; q < 5; ++q) ic.printed[q] = pk.v[q];
            v.impact.push_back(ic);
        }
    }
}

// Notes on the describing function: continuity at A = 1 and the limits
// alpha = 1 (linear) and alpha = 0 (elasto-plastic, |first harmonic| -> 4/pi).
std::vector<std::string> df_checks(const Spec &sp, const std::string &txt) {
    std::vector<std::string> out;
    const DescribingFunction &df = describing_function();
    const Symbols &S = syms();
    ex P = to_ex(parse(txt), sp.ctx);
    bool is_c = sp.label == "25a";
    ex th = S_("thstar");
    // A = 1: w = 0, theta* = pi; the elastic branch gives C = A = 1, S = 0.
    ex at1 = normal(P.subs(lst{df.w == 0, th == Pi}));
    bool cont = (at1 - (is_c ? 1 : 0)).is_zero();
    out.push_back(std::string("A = 1: ") + ex_text(at1) + (cont ? " (continuous with the elastic branch)" : " (discontinuous: the elastic branch gives " + std::string(is_c ? "1" : "0") + ")"));
    ex a1 = normal(P.subs(S.alpha == 1));
    bool lin = (a1 - (is_c ? ex(1 + df.w * df.w) : ex(0))).is_zero();
    out.push_back(std::string("alpha = 1: ") + ex_text(a1) + (lin ? " (linear, as it must be)" : " (not linear: should be " + std::string(is_c ? "A" : "0") + ")"));
    // alpha = 0, A -> infinity: w = 1/e, theta* = 2 atan(e).
    symbol e("e");
    ex P0 = P.subs(S.alpha == 0).subs(lst{th == 2 * atan(e)}).subs(df.w == 1 / e);
    ex ser = series(P0, e == 0, 2);
    ex poly = series_to_poly(ser);
    int ld = poly.ldegree(e);
    ex limv = ld < 0 ? ex(0) : normal(poly.coeff(e, 0));
    bool good = ld >= 0 && normal(limv - (is_c ? ex(0) : ex(-4 / Pi))).is_zero();
    std::string want = is_c ? "0" : "-4/Pi";
    out.push_back("alpha = 0, A -> infinity: " + (ld < 0 ? std::string("unbounded") : ex_text(limv)) +
                  (good ? " (the elasto-plastic square wave, first harmonic 4/pi)" : " (should tend to " + want + ")"));
    return out;
}

} // namespace

static std::vector<Verdict> audit_session(Session &se, bool impact) {
    const std::vector<Derived> &ds = se.ds;
    std::vector<Verdict> vs;
    for (const PrintedFormula &pf : printed_formulas()) {
        const Spec &sp = se.refs.spec.at(pf.label);
        Verdict v = audit_one(sp, pf, pf.text);
        v.notes.push_back("reference: " + sp.derivation);
        if (pf.label == "25a" || pf.label == "25b") {
            for (auto &n : df_checks(sp, pf.text)) v.notes.push_back("as printed, " + n);
            for (auto &n : df_checks(sp, v.corrected)) v.notes.push_back("corrected, " + n);
            // theta* = acos[(A - 2)/A]: its cosine against the parametrisation.
            Node t = parse(printed_theta_star());
            ex arg = to_ex(t.kids[0], sp.ctx);
            ex cw = sp.ctx.angle.at("thstar").first;
            v.notes.push_back(std::string("theta* = ") + printed_theta_star() + ": cos theta* " +
                              (normal(arg - cw).is_zero() ? "equals" : "differs from") +
                              " the loop's (w^2 - 1)/(w^2 + 1) in w = sqrt(A - 1); acos gives theta* in [0, pi], "
                              "the branch of 2 atan2(1, w) (sin theta* = 2w/(1 + w^2) >= 0)");
            v.notes.push_back("elastic branch A < 1: C = A, S = 0 as printed, equal to the derived c = 1, s = 0");
        }
        if (pf.label == "A3a" || pf.label == "A2b" || pf.label == "A2a") {
            // Variant: the paper's matrix without I1, or with the floor's rotary inertia.
            const Derived *rot = nullptr;
            for (const Derived &d : ds) if (d.v.name == "rotary") rot = &d;
            Spec s2 = sp;
            for (auto &[k, e] : se.refs.aux_rot) s2.ctx.sym[k] = e;
            if (pf.label == "A3a") s2.R = rot->sigma[0];
            else s2.R = se.refs.aux_rot.at(pf.label == "A2a" ? "alpha1" : "alpha2");
            Audit au(s2);
            bool eq_rot = au.same_node(parse(v.corrected));
            v.notes.push_back(std::string("variant: the corrected formula ") + (eq_rot ? "also equals" : "differs from") +
                              " the rotary variant (I1 kept in (2)); it is the paper variant (I1 = 0)");
        }
        vs.push_back(v);
    }
    if (impact) impacts(se, vs);
    return vs;
}

std::vector<Verdict> audit_all(const std::vector<Derived> &ds, bool impact) {
    Session se(ds);
    return audit_session(se, impact);
}

Verdict audit_text(const std::vector<Derived> &ds, const std::string &label, const std::string &text_) {
    Session se(ds);
    return audit_one(se.refs.spec.at(label), se.pf(label), text_);
}

// ---- reports --------------------------------------------------------------------
namespace {

std::string jstr(const std::string &s) {
    std::string r = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') { r += '\\'; r += c; }
        else if (c == '\n') r += "\\n";
        else if ((unsigned char)c < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); r += b; }
        else r += c;
    }
    return r + "\"";
}
std::string jnum(double x) {
    if (!std::isfinite(x)) return "null";
    char b[32]; std::snprintf(b, sizeof b, "%.6g", x); return b;
}
std::string fnum(double x) { char b[32]; std::snprintf(b, sizeof b, "%.4g", x); return b; }

const char *qname[5] = {"peak_A1", "peak_A2", "peak_A3", "peak_A4", "Omega_peak_A1"};

std::string json(const std::vector<Verdict> &vs) {
    std::ostringstream o;
    o << "[\n";
    for (size_t i = 0; i < vs.size(); ++i) {
        const Verdict &v = vs[i];
        o << "  {\"label\": " << jstr(v.label) << ", \"quantity\": " << jstr(v.quantity)
          << ", \"status\": " << jstr(v.status) << ", \"reading\": " << jstr(v.reading)
          << ", \"detector\": " << jstr(v.detector) << ", \"correction\": " << jstr(v.correction)
          << ", \"corrected\": " << jstr(v.corrected)
          << ", \"dimension_ok\": " << (v.dimension_ok ? "true" : "false")
          << ", \"dimension_note\": " << jstr(v.dimension_note)
          << ", \"impact\": {\"used_by_solver\": " << (v.used_by_solver ? "true" : "false")
          << ", \"reason\": " << jstr(v.impact_reason) << ", \"cases\": [";
        for (size_t k = 0; k < v.impact.size(); ++k) {
            const ImpactCase &c = v.impact[k];
            o << (k ? ", " : "") << "{\"structure\": " << jstr(c.structure) << ", \"converged\": " << (c.ok ? "true" : "false")
              << ", \"failed_points_derived\": " << c.failed_ref << ", \"failed_points_printed\": " << c.failed_printed;
            for (int q = 0; q < 5; ++q)
                o << ", \"" << qname[q] << "\": {\"derived\": " << jnum(c.ref[q]) << ", \"printed\": "
                  << (c.ok ? jnum(c.printed[q]) : "null") << "}";
            o << "}";
        }
        o << "]}}" << (i + 1 < vs.size() ? "," : "") << "\n";
    }
    o << "]\n";
    return o.str();
}

std::string markdown(const std::vector<Verdict> &vs, const std::vector<std::string> &norm) {
    std::ostringstream o;
    o << "<!-- DO NOT EDIT. Generated by ssi-derive --audit-md from derive/printed.cpp and derive/audit.cpp. -->\n"
         "# Audit of the printed algebra\n\n"
         "Every formula of the paper's Appendix and Sections 3-4 that the toolchain relies on, as transcribed in\n"
         "`derive/printed.cpp`, checked against the derivation of `derive/model.cpp`. Equivalence is decided\n"
         "exactly: the difference is normalised with GiNaC (`normal()`) and evaluated at random rational points in\n"
         "exact (CLN) arithmetic; no floating-point tolerance is involved. Trigonometric functions of the phase\n"
         "angles are rationalised (cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2)); theta* is parametrised by\n"
         "w = sqrt(A - 1) (cos theta* = (w^2 - 1)/(w^2 + 1)) and, where it appears bare, kept as a free symbol.\n\n"
         "## Conventions\n\n"
         "- Units of the algebraic checks: M1 = 1, w_x = 1, R = 1 (those of the derivation). The printed\n"
         "  formulas are dimensional; their w_x, M1 and K1 are checked separately by the dimension check\n"
         "  (mass M, length L, time T assigned to every symbol; every term of every sum must agree).\n"
         "- K_1 is not defined in the paper. It is read as k_1x + k_2x = M1 w_x^2 (K1 = 1 in the units above);\n"
         "  with that reading the Appendix is dimensionally consistent except where reported below.\n"
         "- Undefined symbols are transcription ambiguities and are tried as candidate readings (status\n"
         "  `equivalent_after_reading` when one makes the formula right): K_0 in (A3a) as K_theta, K_phi or K_v\n"
         "  (each occurrence independently), W_x as w_x, gamma as nu, beta_theta as B_theta, u_g as u_g hat.\n"
         "- The auxiliaries a, b, c, d, Delta, alpha1, alpha2 are not quantities of the derivation. Their\n"
         "  reference is reconstructed from the foundation equations (1)-(3) in harmonic form, with\n"
         "  k_j = K_j + i Omega C_j; the normalisation matching most printed terms was chosen automatically:\n";
    for (auto &n : norm) o << "  - " << n << "\n";
    o << "  The (A3) checks close the loop: with these auxiliaries the corrected sigma_k equal the derived ones.\n"
         "- In (28), I_phi (`Iphi`) is the rocking inertia about the base, M1 h1^2 + I1 (M1 h1^2 in the paper\n"
         "  variant), the inertia of Richart-Hall-Woods' rocking mass ratio; the reference coefficients are\n"
         "  those of Richart, Hall & Woods (1970), as in runtime/core/foundation.c.\n"
         "- Variant: the Appendix corresponds to the `paper` variant (eq. (2) without the floor's rotary\n"
         "  inertia I1); see the variant notes under (A2a), (A2b) and (A3a).\n"
         "- Detectors, in order: overall sign; symbol swap within confusable sets ({K_phi, K_theta, K_v},\n"
         "  {C_phi, C_theta, C_v}, {a, b, c, d}, {alpha1, alpha2}, {sin, cos}, {nu, gamma}, {I1, J1, I_phi}, ...),\n"
         "  one edit or two, where an edit may also be a misplaced bracket or a spurious function; missing or\n"
         "  extra factor (printed/derived a monomial or a product of binomials such as (1 - nu)); missing or\n"
         "  extra terms listed from the expanded difference after the swaps that most reduce them; then dimension\n"
         "  fixes with powers of K1 and w_x for any term whose dimension still disagrees with its sum.\n"
         "- Impact: the spectrum is solved over 300 points of Omega in [0.05, 3] (Newton, warm-started, finite-\n"
         "  difference Jacobian, peaks refined by a parabola) with the printed form in place of the derived one,\n"
         "  for the tall (h1/R = 4) and short (h1/R = 1) structures at chi = 5, alpha = 0.1 and Table 1's\n"
         "  defaults (nu = 0.33, density ratio 0.15, ebar = 0.2, Omega_theta = 1, zeta = 0.05, G_a = 1, J1 = 1/2,\n"
         "  I1 = 1/4). Peak ductilities are the maxima of A3 and A4 (element displacements over delta_y).\n"
         "  A sweep point without convergence is skipped and counted.\n\n"
         "## Summary\n\n| label | quantity | status | detector | dimensions | impact |\n|---|---|---|---|---|---|\n";
    for (const Verdict &v : vs) {
        std::string imp = v.used_by_solver ? "solved" : "none";
        if (v.used_by_solver && !v.impact.empty()) {
            const ImpactCase &c = v.impact[0];
            imp = c.ok ? "tall peak A1 " + fnum(c.ref[0]) + " -> " + fnum(c.printed[0]) : "printed form: no converged spectrum";
        }
        o << "| " << v.label << " | " << v.quantity << " | " << v.status << " | " << v.detector << " | "
          << (v.dimension_ok ? "ok" : "inconsistent") << " | " << imp << " |\n";
    }
    o << "\n## Findings\n\n";
    for (const Verdict &v : vs)
        if (v.status != "equivalent")
            o << "- **" << v.label << "** (" << v.quantity << "): " << v.status
              << (v.reading.empty() ? "" : "; reading: " + v.reading)
              << (v.status == "differs" ? "; " + v.correction : "") << "\n";
    for (const Verdict &v : vs) {
        o << "\n## (" << v.label << ") " << v.quantity << "\n\n"
          << "As printed (transcription):\n\n```\n" << v.printed_text << "\n```\n\n"
          << "As derived (units M1 = w_x = R = 1 unless the quantity is dimensional):\n\n```\n" << v.derived_text << "\n```\n\n"
          << "- Verdict: **" << v.status << "**" << (v.reading.empty() ? "" : " (reading: " + v.reading + ")") << "\n"
          << "- Correction: " << v.correction << "\n";
        if (v.status == "differs") o << "- Corrected formula:\n\n  ```\n  " << v.corrected << "\n  ```\n";
        o << "- Dimension check: " << (v.dimension_ok ? "consistent; " : "INCONSISTENT; ") << v.dimension_note << "\n";
        for (auto &n : v.notes) o << "- Note: " << n << "\n";
        o << "- Impact: " << v.impact_reason << "\n";
        if (!v.impact.empty()) {
            o << "\n  | structure | quantity | derived | printed | change |\n  |---|---|---:|---:|---:|\n";
            const char *qn[5] = {"peak A1", "peak A2", "peak ductility A3", "peak ductility A4", "Omega at peak A1"};
            for (const ImpactCase &c : v.impact) {
                for (int q = 0; q < 5; ++q) {
                    o << "  | " << c.structure << " | " << qn[q] << " | " << fnum(c.ref[q]) << " | ";
                    if (c.ok) o << fnum(c.printed[q]) << " | " << (c.ref[q] != 0 ? fnum(100 * (c.printed[q] - c.ref[q]) / c.ref[q]) + " %" : "-") << " |\n";
                    else o << "- | no converged spectrum |\n";
                }
                if (c.failed_ref || c.failed_printed)
                    o << "  | " << c.structure << " | unconverged Omega points | " << c.failed_ref << " | " << c.failed_printed << " | |\n";
            }
        }
    }
    return o.str();
}

bool write_file(const std::string &path, const std::string &s) {
    std::string tmp = path + ".tmp";
    {
        std::ofstream f(tmp, std::ios::binary);
        if (!f) return false;
        f << s;
        if (!f.good()) return false;
    }
    return std::rename(tmp.c_str(), path.c_str()) == 0;
}

} // namespace

int run_audit(const std::vector<Derived> &ds, const std::string &json_path, const std::string &md_path) {
    Session se(ds);
    std::vector<Verdict> vs = audit_session(se, true);
    if (!json_path.empty() && !write_file(json_path, json(vs))) {
        std::fprintf(stderr, "ssi-derive: cannot write %s\n", json_path.c_str());
        return 1;
    }
    if (!md_path.empty() && !write_file(md_path, markdown(vs, se.refs.normalisation_notes))) {
        std::fprintf(stderr, "ssi-derive: cannot write %s\n", md_path.c_str());
        return 1;
    }
    return 0;
}

} // namespace ssi
