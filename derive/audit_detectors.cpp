// Readings and detectors of the audit (audit_internal.h): candidate readings
// of undefined symbols, the edits a transcription may need (swaps, brackets,
// functions), the factor and term detectors, and audit_one(), which re-audits
// every proposed correction exactly before it reports it.
#include "audit_internal.h"

#include <algorithm>
#include <functional>
#include <sstream>

using namespace GiNaC;

namespace ssi {
namespace audit_detail {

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
    enum Kind { SUB, EXCHANGE, FUNC_SWAP, FUNC_DROP, BRACKET, EXPONENT } k;
    int id = -1;              // target node
    std::string a, b;         // SUB: new name; EXCHANGE: a <-> b; FUNC_SWAP: new name
    int prefix = 0;           // BRACKET: leading factors extended over the sum
    numeric power = 1;        // EXPONENT: the new exponent of the node (1: none)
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
        case Edit::EXPONENT: {
            Node base = n.k == Node::POW ? n.kids[0] : n;
            if (e.power == 1) { n = base; n.id = -2; return; }
            Node p; p.k = Node::POW; p.num = e.power; p.kids = {base}; p.id = -2;
            n = p;
            return;
        }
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
    case Edit::EXPONENT: {
        Node q = apply_edits(*t, {e});
        return "replace " + text(*t, 3) + " by " + text(q, 3) + " in " + context_of(orig, e.id);
    }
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

// Changed exponents, tried as single edits only (they would multiply the
// pairs): a power raised or lowered by one or dropped, and a function
// (sin, cos, sqrt) or a bracket squared, as in sin(thstar)^2 of (25b).
std::vector<Edit> exponent_edits(const Node &P) {
    std::vector<const Node *> all;
    collect(P, all);
    std::vector<Edit> out;
    for (const Node *n : all) {
        Edit e{Edit::EXPONENT, n->id, "", "", 0, 1};
        if (n->k == Node::POW && n->num.is_integer()) {
            for (const numeric &q : {n->num + 1, n->num - 1, numeric(1)})
                if (!q.is_zero() && q != n->num && abs(q) <= kMaxExponent) { e.power = q; out.push_back(e); }
        } else if (n->k == Node::FUNC || n->k == Node::ADD) {
            e.power = 2;
            out.push_back(e);
        }
    }
    return out;
}

// Screening points: the reference and every context value evaluated once,
// so a candidate costs one walk of its AST in exact rationals.  Point 2 is
// point 0 scaled by 4 (the monomial-ratio test of the factor detector).
Audit::Audit(const Spec &s) : spec(s) {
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

bool Audit::numeric_ctx(const exmap &m, Pt &p) {
    try {
        for (auto &[k, e] : spec.ctx.sym) p.c.sym[k] = expand(e.subs(m, subs_options::no_pattern));
        for (auto &[k, e] : spec.ctx.angle)
            p.c.angle[k] = {expand(e.first.subs(m, subs_options::no_pattern)),
                            expand(e.second.subs(m, subs_options::no_pattern))};
        p.R = expand(spec.R.subs(m, subs_options::no_pattern));
        return true;
    } catch (const std::exception &) { return false; }
}

bool Audit::val(const Node &n, const Pt &p, ex &v) const {
    try {
        v = expand(to_ex(n, p.c));
        if (spec.square_compare) v = expand(v * v);
        return true;
    } catch (const std::exception &) { return false; }
}

// One-point-pair screen; sign = -1 tests P = -R.
bool Audit::screen(const Node &n, int sign) const {
    ex v0, v1;
    if (!val(n, pt[0], v0) || !val(n, pt[1], v1)) return false;
    if (!spec.equation) return expand(v0 - sign * pt[0].R).is_zero() && expand(v1 - sign * pt[1].R).is_zero();
    if (pt[0].R.is_zero() || v0.is_zero()) return false;
    ex lam = v0 / pt[0].R;
    return expand(v1 - lam * pt[1].R).is_zero();
}

// Whether printed/reference can be a monomial: its value must scale by a
// power of 2 when every variable is scaled by 4.
bool Audit::ratio_may_be_monomial(const Node &n) const {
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

ex Audit::conv(const Node &n) const {
    ex e = to_ex(n, spec.ctx);
    return spec.square_compare ? ex(pow(e, 2)) : e;
}

// printed == reference (equations: up to a nonzero constant factor)
bool Audit::same(const ex &P, bool full) {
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

// Screen, then the full decision (random points and normal()).  Any
// failure to evaluate (unknown symbol, zero denominator, unsupported
// function) is "not the same", never an exception.
bool Audit::same_node(const Node &n) {
    if (!screen(n)) return false;
    try { return same(conv(n), true); } catch (const std::exception &) { return false; }
}

// All readings of the undefined symbols of P.  Each occurrence may be read
// independently (K0 of (A3a) occurs five times: 3^5 = 243 readings), but a
// reading that treats one printed symbol alike everywhere is preferred: the
// consistent readings come first, each group in the order of reading_rules().
std::vector<Reading> readings(const Node &P) {
    std::vector<const Node *> all;
    collect(P, all);
    std::vector<std::pair<int, const ReadingRule *>> slots;
    for (const Node *n : all)
        if (n->k == Node::SYM)
            for (const ReadingRule &r : reading_rules())
                if (r.symbol == n->name) slots.push_back({n->id, &r});
    size_t total = 1;
    for (auto &s : slots) {
        total *= s.second->candidates.size();
        if (total > 4096) throw std::runtime_error("too many undefined symbols to read (more than 4096 readings)");
    }
    std::vector<Reading> consistent, inconsistent;
    for (size_t code = 0; code < total; ++code) {
        size_t c = code;
        std::vector<Edit> rev;
        for (auto it = slots.rbegin(); it != slots.rend(); ++it) {
            size_t nc = it->second->candidates.size();
            rev.push_back({Edit::SUB, it->first, it->second->candidates[c % nc], "", 0});
            c /= nc;
        }
        std::vector<Edit> es(rev.rbegin(), rev.rend());
        std::map<std::string, std::vector<std::string>> chosen;
        for (const Edit &e : es) chosen[find_id(P, e.id)->name].push_back(e.a);
        Reading r;
        for (auto &kv : chosen) {   // not a structured binding: clang 14 cannot capture one
            const std::string &sym = kv.first;
            const std::vector<std::string> &names = kv.second;
            if (!r.desc.empty()) r.desc += "; ";
            r.desc += sym + " read as ";
            bool alleq = std::all_of(names.begin(), names.end(), [&](const std::string &x) { return x == names[0]; });
            if (alleq) r.desc += names[0];
            else for (size_t i = 0; i < names.size(); ++i) r.desc += (i ? ", " : "") + names[i];
            if (!alleq) { r.desc += " (in order of appearance)"; r.consistent = false; }
        }
        r.node = apply_edits(P, es);
        (r.consistent ? consistent : inconsistent).push_back(std::move(r));
    }
    for (Reading &r : inconsistent) consistent.push_back(std::move(r));
    return consistent;
}

std::string ex_text(const ex &e) { std::ostringstream o; o << e; return o.str(); }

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

// The dimension check of a formula as a whole and term by term: issues
// within sums, and the whole against the quantity's dimension.  Returns
// false (with the reason in note) when a symbol has no dimension.
bool check_dims(const Node &P, const std::string &label, std::vector<DimIssue> &issues,
                std::string &note, Dim &whole, bool &whole_ok) {
    issues.clear();
    whole_ok = true;
    try {
        whole = dim_of(P, issues);
    } catch (const std::exception &e) {
        note = std::string("not checked: ") + e.what();
        return false;
    }
    note.clear();
    for (auto &is : issues) {
        if (!note.empty()) note += "; ";
        note += "term " + is.term + " has dimension " + dim_text(is.got) + ", the other terms of its sum " + dim_text(is.want);
    }
    Dim want;
    if (expected_dim(label, want) && whole != want) {
        whole_ok = false;
        if (!note.empty()) note += "; ";
        note += "the formula has dimension " + dim_text(whole) + ", the quantity " + dim_text(want);
    }
    if (issues.empty() && whole_ok)
        note = expected_dim(label, want) ? "every term of every sum has the same dimension, and the formula that of the quantity ("
                                               + dim_text(want) + ")"
                                         : "every term of every sum has the same dimension";
    return issues.empty() && whole_ok;
}

// Symbols and functions the reference of spec cannot evaluate.
std::vector<std::string> unknown_names(const Node &P, const Spec &spec) {
    std::vector<const Node *> all;
    collect(P, all);
    std::set<std::string> bad;
    static const std::set<std::string> funcs = {"sin", "cos", "sqrt", "acos", "tan"};
    for (const Node *n : all) {
        if (n->k == Node::FUNC && !funcs.count(n->name)) bad.insert(n->name + "()");
        if (n->k != Node::SYM || n->name == "pi" || spec.ctx.sym.count(n->name) || spec.ctx.angle.count(n->name))
            continue;
        bool readable = false;
        for (const ReadingRule &r : reading_rules())
            if (r.symbol == n->name)
                for (const std::string &c : r.candidates) readable |= spec.ctx.sym.count(c) > 0;
        if (!readable) bad.insert(n->name);
    }
    return {bad.begin(), bad.end()};
}

// An upper bound on the number of terms of expand() of the formula with the
// context's values in place of its symbols (alpha1 of (A1.Delta) is a sum
// of 16 terms, so alpha1^12 would expand to ~10^14): the detectors that
// expand (factor, terms) are skipped above kMaxExpandedTerms.
constexpr double kMaxExpandedTerms = 20000;
double expanded_terms(const Node &n, const Ctx &c) {
    switch (n.k) {
    case Node::NUM: case Node::FUNC: return 1;
    case Node::SYM: {
        auto it = c.sym.find(n.name);
        if (it == c.sym.end()) return 1;
        ex x = it->second;
        return is_a<add>(x) ? (double)x.nops() : 1;
    }
    case Node::POW: return n.num.is_pos_integer() ? std::pow(expanded_terms(n.kids[0], c), n.num.to_double()) : 1;
    case Node::ADD: { double t = 0; for (const Node &k : n.kids) t += expanded_terms(k, c); return t; }
    case Node::MUL: { double t = 1; for (size_t i = 0; i < n.kids.size(); ++i) if (!n.flag[i]) t *= expanded_terms(n.kids[i], c); return t; }
    }
    return 1;
}

// The term-by-term difference reference - printed, for a report.
std::string term_difference(Audit &au, const Node &P) {
    TermMap d;
    try {
        if (expanded_terms(P, au.spec.ctx) > kMaxExpandedTerms || !term_map(au.spec.R - au.conv(P), d))
            return "the difference is not a sum of monomials in the formula's symbols";
    } catch (const std::exception &e) {
        return std::string("the difference cannot be formed: ") + e.what();
    }
    TermMap pm;
    term_map(au.conv(P), pm);
    std::string r;
    int n = 0;
    for (auto &[mono, coef] : d) {
        if (n++ == 12) { r += "; ... (" + std::to_string(d.size()) + " terms in all)"; break; }
        bool in_p = pm.count(mono) > 0, in_r = term_map_has_ref(au.spec.R, mono);
        if (!r.empty()) r += "; ";
        r += (in_p && !in_r ? "extra term " + monomial_text(-coef, mono, "")
              : in_p ? "wrong coefficient, add " + monomial_text(coef, mono, "")
                     : "missing term " + monomial_text(coef, mono, ""));
    }
    return r.empty() ? "no difference of terms (the forms differ only where they are undefined)" : r;
}

// A simple factor: a monomial or a binomial such as (1 - nu), or products.
bool simple_factor(const ex &x) {
    if (is_a<symbol>(x) || is_a<numeric>(x)) return true;
    if (is_a<power>(x)) return simple_factor(x.op(0));
    if (is_a<mul>(x)) { for (size_t i = 0; i < x.nops(); ++i) if (!simple_factor(x.op(i))) return false; return true; }
    if (is_a<add>(x) && x.nops() <= 2) {
        for (size_t i = 0; i < x.nops(); ++i)
            if (x.op(i).has(Pi) || is_a<add>(x.op(i)) || (is_a<mul>(x.op(i)) && x.op(i).nops() > 2)) return false;
        return true;
    }
    return false;
}

// The square root of a factored square (exponents halved), for the labels
// compared as squares (27): their ratio is that of the squares, and the
// formula itself needs its root.  false when x is not visibly a square.
bool square_root_of(const ex &x, ex &r) {
    if (is_a<numeric>(x)) {
        numeric q = ex_to<numeric>(x);
        if (!q.is_rational() || q.is_negative()) return false;
        numeric a = isqrt(q.numer()), b = isqrt(q.denom());
        if (a * a != q.numer() || b * b != q.denom()) return false;
        r = a / b;
        return true;
    }
    if (is_a<power>(x) && is_a<numeric>(x.op(1))) {
        numeric e = ex_to<numeric>(x.op(1));
        if (!(e / 2).is_integer()) return false;
        r = pow(x.op(0), e / 2);
        return true;
    }
    if (is_a<mul>(x)) {
        ex acc = 1;
        for (size_t i = 0; i < x.nops(); ++i) {
            ex f;
            if (!square_root_of(x.op(i), f)) return false;
            acc *= f;
        }
        r = acc;
        return true;
    }
    return false;
}

namespace {

// Multiplies the terms whose dimension disagrees with their sum (or the
// whole formula, against the quantity) by powers of the unit carriers.
bool dimension_fixes(const Spec &spec, Node &C, std::vector<std::string> &fixes) {
    int dummy = 0;
    number(C, dummy);
    std::vector<DimIssue> ci;
    Dim whole;
    try { whole = dim_of(C, ci); } catch (const std::exception &) { return false; }
    bool fixed_any = false;
    for (auto &is : ci) {
        std::string f;
        if (!dimension_fix(is.got, is.want, spec.carriers, f)) continue;
        const Node *tn = find_id(C, is.node_id);
        std::string old = text(*tn, 2);
        fixes.push_back("dimension: multiply the term " + old + " by " + f);
        Node rep = parse("(" + old + ")*" + f);
        std::function<void(Node &)> rp = [&](Node &n) {
            if (n.id == is.node_id) { n = rep; n.id = -3; return; }
            for (Node &k : n.kids) rp(k);
        };
        rp(C);
        fixed_any = true;
    }
    Dim want;
    if (!fixed_any && expected_dim(spec.label, want) && whole != want) {
        std::string f;
        if (dimension_fix(whole, want, spec.carriers, f)) {
            fixes.push_back("dimension: multiply the formula by " + f);
            C = parse("(" + text(C) + ")*" + f);
            fixed_any = true;
        }
    }
    return fixed_any;
}

} // namespace

Verdict audit_one(const Spec &spec, const PrintedFormula &pf, const std::string &text_in) {
    Verdict v;
    v.label = pf.label;
    v.quantity = pf.quantity;
    v.printed_text = text_in;
    v.derived_text = ex_text(spec.R);
    Budget budget(kFormulaSeconds);
    Node P0;
    try {
        P0 = parse(text_in);
        std::string g = ginac_syntax_check(text_in);   // the grammar of a --printed file
        if (!g.empty()) throw ParseError(g);
    } catch (const std::exception &e) {
        v.status = "unparsed";
        v.detector = "none";
        v.correction = e.what();
        v.dimension_ok = false;
        v.dimension_note = "not checked: the transcription does not parse";
        return v;
    }
    try {
        std::vector<std::string> unknown = unknown_names(P0, spec);
        if (!unknown.empty()) {
            std::string names;
            for (auto &u : unknown) names += (names.empty() ? "" : ", ") + u;
            v.status = "differs";
            v.detector = "unknown symbol";
            v.correction = "differs, no single correction found: " + names +
                           (unknown.size() > 1 ? " are" : " is") + " not a symbol of this formula";
            std::vector<DimIssue> is; Dim whole; bool whole_ok;
            v.dimension_ok = check_dims(P0, spec.label, is, v.dimension_note, whole, whole_ok);
            return v;
        }
        Audit au(spec);

        // ---- readings ------------------------------------------------------
        std::vector<Reading> rs = readings(P0);
        size_t pick = 0;
        bool right = false;
        for (size_t i = 0; i < rs.size() && !budget.over(); ++i)
            if (au.same_node(rs[i].node)) { pick = i; right = true; break; }
        const Node &P = rs[pick].node;
        v.reading = rs[pick].desc;
        int nfit = 0, nfit_consistent = 0, nconsistent = 0;
        v.readings_tried = (int)rs.size();
        if (rs.size() > 1) {
            for (auto &r : rs) {
                nconsistent += r.consistent;
                if (au.screen(r.node)) { ++nfit; nfit_consistent += r.consistent; }
            }
            v.readings_fitting = nfit;
            v.readings_fitting_consistent = nfit_consistent;
            if (right)
                v.notes.push_back(std::to_string(nfit) + " of " + std::to_string(rs.size()) +
                                  " candidate readings make the formula right (" + std::to_string(nfit_consistent) + " of the " +
                                  std::to_string(nconsistent) + " that read each printed symbol alike everywhere); " +
                                  (rs[pick].consistent ? "the first consistent one in the order of the reading rules is reported"
                                                       : "only readings that give one printed symbol different meanings fit; "
                                                         "the first in the order of the reading rules is reported"));
            else
                v.notes.push_back("none of the " + std::to_string(rs.size()) + " candidate readings makes the formula right");
        }

        // ---- dimensions of the formula as read ------------------------------
        std::vector<DimIssue> issues;
        Dim whole;
        bool whole_ok = true;
        v.dimension_ok = check_dims(P, spec.label, issues, v.dimension_note, whole, whole_ok);

        Node C = P;   // the proposed corrected formula
        std::vector<std::string> fixes;
        std::vector<std::string> rejected;
        // A proposal survives only when the corrected text, parsed afresh,
        // is decided equivalent exactly and its dimensions are consistent.
        auto verified = [&](const Node &Q) {
            Node R;
            try { R = parse(text(Q)); } catch (const std::exception &) { return false; }
            if (!au.same_node(R)) return false;
            std::vector<DimIssue> is; std::string note; Dim w; bool wok;
            try { dim_of(R, is); } catch (const std::exception &) { return true; }   // no dimensions here (e.g. w)
            return check_dims(R, spec.label, is, note, w, wok);
        };
        bool found = right;
        if (right) v.detector = "none";
        ex Pe;
        bool expandable = expanded_terms(P, spec.ctx) <= kMaxExpandedTerms;
        if (!found) Pe = au.conv(P);
        // -- overall sign
        if (!found && !spec.equation && au.screen(P, -1) && is_zero_exact(Pe + spec.R, au.pts, true)) {
            Node neg; neg.k = Node::ADD; neg.kids = {P}; neg.flag = {-1};
            v.detector = "sign";
            fixes = {"overall sign: the formula is the negative of the derived one"};
            C = neg; found = true;
        }
        // -- single edits (with changed exponents), then pairs
        std::vector<Edit> eds = candidate_edits(P), singles = eds, ex_eds = exponent_edits(P);
        singles.insert(singles.end(), ex_eds.begin(), ex_eds.end());
        for (size_t i = 0; !found && i < singles.size() && !budget.over(); ++i) {
            Node Q = apply_edits(P, {singles[i]});
            if (au.same_node(Q)) {
                v.detector = singles[i].k == Edit::BRACKET ? "bracket" : singles[i].k == Edit::EXPONENT ? "exponent" : "swap";
                fixes = {describe(P, singles[i])};
                C = Q; found = true;
            }
        }
        bool laurent = false;
        if (!found && expandable && !budget.over()) {
            TermMap a, b;
            laurent = term_map(Pe, a) && term_map(spec.R, b);
        }
        if (!found && (!laurent || eds.size() <= 40)) {
            for (size_t i = 0; i < eds.size() && !found && !budget.over(); ++i)
                for (size_t j = i + 1; j < eds.size() && !found; ++j) {
                    if (eds[i].k == Edit::EXCHANGE || eds[j].k == Edit::EXCHANGE) continue;
                    if (eds[i].id == eds[j].id) continue;
                    Node Q = apply_edits(P, {eds[i], eds[j]});
                    if (au.same_node(Q)) {
                        v.detector = (eds[i].k == Edit::BRACKET || eds[j].k == Edit::BRACKET) ? "bracket+swap" : "swap (two)";
                        fixes = {describe(P, eds[i]), describe(P, eds[j])};
                        C = Q; found = true;
                    }
                }
        }
        // -- missing or extra factor: printed/derived simple.  For a label
        // compared as squares (27) the ratio is that of the squares, and the
        // formula is multiplied by its square root.
        std::vector<const Node *> nodes;
        collect(P, nodes);
        if (!found && !spec.equation && expandable && !budget.over() &&
            (au.ratio_may_be_monomial(P) || nodes.size() < 80)) {
            ex ratio = normal(Pe / spec.R);
            ex nd = ratio.numer_denom();
            ex root = ratio;
            bool rooted = !spec.square_compare || square_root_of(factor(ratio), root);
            if (rooted && simple_factor(nd.op(0)) && simple_factor(nd.op(1)) && !ratio.is_equal(1) &&
                !(is_a<numeric>(ratio) && ratio.is_equal(-1))) {
                ex inv = normal(1 / root);
                Node Q;
                try { Q = parse("(" + text(P) + ")*(" + ex_text(inv) + ")"); } catch (const std::exception &) { rooted = false; }
                if (rooted && verified(Q)) {
                    v.detector = "factor";
                    fixes = {"the printed formula carries an extra factor " + ex_text(normal(root)) +
                             "; multiply by " + ex_text(inv)};
                    C = Q; found = true;
                } else {
                    rejected.push_back("factor " + ex_text(inv) + " (re-audited: not equivalent)");
                }
            }
        }
        // -- missing/extra terms, after the edits that most reduce them
        if (!found && laurent && !budget.over()) {
            auto diff_count = [&](const Node &Q, TermMap &miss) {
                miss.clear();
                TermMap d;
                try { if (!term_map(spec.R - au.conv(Q), d)) return 1 << 20; } catch (const std::exception &) { return 1 << 20; }
                miss = d;
                return (int)d.size();
            };
            TermMap miss;
            int cur = diff_count(P, miss);
            Node Q = P;
            std::vector<std::string> edits_done;
            for (int round = 0; round < 3 && !budget.over(); ++round) {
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
            std::vector<std::string> tf = edits_done;
            TermMap pm;
            term_map(au.conv(Q), pm);
            std::string add_text = text(Q);
            for (auto &[mono, coef] : miss) {
                bool extra = !pm.count(mono) ? false : !term_map_has_ref(spec.R, mono);
                std::string dimfix;
                Dim got;
                bool has_dim = true;
                try { got = dim_ex(mono); } catch (const std::exception &) { has_dim = false; }
                std::string t = monomial_text(coef, mono, "");
                if (has_dim && got != Dim{} && dimension_fix(got, Dim{}, spec.carriers, dimfix))
                    t = monomial_text(coef, mono, dimfix);
                std::string plain = monomial_text(extra ? -coef : coef, mono, "");
                tf.push_back(std::string(extra ? "extra term " : pm.count(mono) ? "wrong coefficient, add " : "missing term ") +
                             plain + (dimfix.empty() ? "" : " (dimensional form " + monomial_text(extra ? -coef : coef, mono, dimfix) + ")"));
                add_text += " + (" + t + ")";
            }
            Node T;
            bool ok = true;
            try { T = parse(add_text); } catch (const std::exception &) { ok = false; }
            if (ok && au.same_node(T)) {
                v.detector = edits_done.empty() ? "terms" : "swap+terms";
                fixes = tf;
                C = T; found = true;
            } else {
                rejected.push_back("missing/extra terms (re-audited: not equivalent in the printed symbols)");
            }
        }
        // ---- dimension fix of what remains ----------------------------------
        if (found && dimension_fixes(spec, C, fixes) && v.detector == "none") v.detector = "dimension";

        bool changed = text(C) != text(P);
        if (right && !changed) {
            v.status = rs.size() == 1 && rs[0].desc.empty() ? "equivalent"
                     : rs[pick].consistent                 ? "equivalent_after_reading"
                                                           : "equivalent_after_inconsistent_reading";
            v.correction = "none";
            v.corrected = text(C);
        } else if (found && verified(C)) {
            // Every proposal is re-audited from its text, exactly, before it
            // is reported as the correction.
            v.status = "differs";
            for (size_t i = 0; i < fixes.size(); ++i) v.correction += (i ? "; " : "") + fixes[i];
            v.corrected = text(C);
        } else {
            if (found) rejected.push_back(v.detector + " (re-audited: not equivalent or dimensions inconsistent)");
            v.status = "differs";
            v.detector = "none found";
            v.correction = "differs, no single correction found; term by term (derived - printed): " + term_difference(au, P);
            if (budget.over()) v.correction += "; the time budget of " + std::to_string((int)kFormulaSeconds) + " s ran out";
            v.corrected = "";
        }
        for (auto &r : rejected) v.notes.push_back("rejected proposal: " + r);
    } catch (const std::exception &e) {
        v.status = "differs";
        v.detector = "none found";
        v.correction = std::string("differs, no single correction found: ") + e.what();
        v.corrected = "";
    }
    return v;
}

} // namespace audit_detail
} // namespace ssi
