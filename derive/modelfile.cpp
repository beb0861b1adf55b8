// Reads a derive/models/*.model file into a ModelDecl and checks it: syntax
// (GiNaC's own parser for every expression), undefined symbols, linearity
// of the equations and element deformations, dimensions, defaults inside
// their ranges.  Every problem is one ModelError naming file:line, what is
// wrong and what was expected.  docs/models.md is the format reference.
#include "modelfile.h"
#include "modelfile_text.h"
#include "reduce.h"

#include <cmath>
#include <cstdio>
#include <functional>
#include <regex>
#include <set>
#include <sstream>

using namespace GiNaC;

namespace ssi {

static ex no_eval_deriv(const ex &, unsigned) {
    throw std::logic_error("Dt/Dtt are resolved before differentiation");
}
REGISTER_FUNCTION(Dt, derivative_func(no_eval_deriv))
REGISTER_FUNCTION(Dtt, derivative_func(no_eval_deriv))

std::string Dim::str() const {
    static const char *base[3] = {"M", "L", "T"};
    std::string s;
    for (int k = 0; k < 3; ++k) {
        if (e[k].is_zero()) continue;
        std::ostringstream os;
        os << e[k];
        s += (s.empty() ? "" : " ") + std::string(base[k]) + (e[k] == 1 ? "" : "^" + os.str());
    }
    return "[" + (s.empty() ? "1" : s) + "]";
}

namespace {

using Line = ModelLine;

std::string fmt(double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

class Reader {
public:
    explicit Reader(const std::string &path) { m_.path = path; }
    ModelDecl run();

private:
    ModelDecl m_;
    symtab tab_;
    std::map<std::string, std::string> kind_;   // symbol name -> what declared it
    const Line *cur_ = nullptr;

    [[noreturn]] void fail(const std::string &msg) const {
        throw ModelError(cur_->file, cur_->no, msg);
    }
    ex parse(const std::string &text, const std::string &what) const {
        parser p(tab_, true);
        try {
            return p(model_exact_literals(text));
        } catch (const std::exception &e) {
            std::string w = e.what();
            const std::string nf = "find_or_insert_symbol: symbol \"";
            size_t k = w.find(nf);
            if (k != std::string::npos) {
                std::string name = w.substr(k + nf.size());
                name = name.substr(0, name.find('"'));
                fail("undefined symbol '" + name + "' in " + what
                     + "; expected an input, constant, DOF, ground or element declared above");
            }
            // GiNaC's message: "GiNaC: parse error at line 0, column 0: <what>\n[source]"
            w = w.substr(0, w.find('\n'));
            size_t c = w.find(": ", w.find("column"));
            if (w.rfind("GiNaC: parse error", 0) == 0 && c != std::string::npos) w = w.substr(c + 2);
            fail("cannot parse " + what + " '" + model_trim(text) + "': " + w);
        }
    }
    void declare(const std::string &name, const symbol &s, const std::string &kind) {
        if (name.empty() || !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_'))
            fail("bad name '" + name + "'; expected a letter then letters, digits or '_'");
        for (char c : name)
            if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                fail("bad name '" + name + "'; expected letters, digits or '_'");
        static const std::set<std::string> reserved = {
            "I", "Pi", "Euler", "Catalan", "Omega", "Dt", "Dtt", "sqrt", "sin", "cos", "exp", "log"};
        if (reserved.count(name))
            fail("'" + name + "' is reserved; expected another name");
        if (kind_.count(name)) fail("'" + name + "' is already declared as " + kind_[name]);
        kind_[name] = kind;
        tab_[name] = s;
    }
    static std::vector<std::string> words(const std::string &s) {
        std::istringstream is(s);
        std::vector<std::string> w;
        std::string t;
        while (is >> t) w.push_back(t);
        return w;
    }
    std::string quoted_tail(std::string &rest) const {
        size_t q = rest.find('"');
        if (q == std::string::npos) return "";
        size_t q2 = rest.find('"', q + 1);
        if (q2 == std::string::npos) fail("unterminated string; expected a closing '\"'");
        std::string doc = rest.substr(q + 1, q2 - q - 1);
        if (!model_trim(rest.substr(q2 + 1)).empty()) fail("text after the closing quote");
        rest = model_trim(rest.substr(0, q));
        return doc;
    }
    Dim parse_dim(const std::string &t) const;
    Dim dim_of(const ex &e, const std::string &what) const;
    double number(const std::string &t, const std::string &what) const;
    void input(std::string rest);
    void constant(std::string rest);
    void dof(std::string rest);
    void ground(std::string rest);
    void element(std::string rest);
    void equation(std::string rest);
    void output(std::string rest);
    void sigma(std::string rest);
    InputSet input_set(const std::string &name, const std::string &rest);
    ex resolve_time(const ex &e, const std::string &what);
    void check_all();
    std::map<std::string, int> input_index_;
};

Dim Reader::parse_dim(const std::string &t) const {
    if (t.size() < 2 || t.front() != '[' || t.back() != ']')
        fail("bad dimension '" + t + "'; expected e.g. [M L^2 T^-2] or [1]");
    Dim d;
    for (const std::string &w : words(t.substr(1, t.size() - 2))) {
        if (w == "1") continue;
        int k = w[0] == 'M' ? 0 : w[0] == 'L' ? 1 : w[0] == 'T' ? 2 : -1;
        if (k < 0) fail("bad dimension '" + t + "'; expected base dimensions M, L, T");
        numeric x = 1;
        if (w.size() > 1) {
            if (w[1] != '^') fail("bad dimension '" + t + "'; expected e.g. L^2");
            try {
                x = ex_to<numeric>(parser()(w.substr(2)));
            } catch (const std::exception &) {
                fail("bad exponent in dimension '" + t + "'");
            }
        }
        d.e[k] += x;
    }
    return d;
}

double Reader::number(const std::string &t, const std::string &what) const {
    if (t == "inf") return HUGE_VAL;
    if (t == "-inf") return -HUGE_VAL;
    ex e = parse(t, what);
    ex v = evalf(e);
    if (!is_a<numeric>(v) || !ex_to<numeric>(v).is_real())
        fail(what + " '" + t + "' is not a number; expected a number or inf");
    return ex_to<numeric>(v).to_double();
}

// Dimension of an expression; a sum needs terms of one dimension, a
// function other than sqrt a dimensionless argument.
Dim Reader::dim_of(const ex &e, const std::string &what) const {
    if (is_a<numeric>(e) || is_a<GiNaC::constant>(e)) return Dim{};
    if (is_a<symbol>(e)) {
        auto it = m_.dims.find(ex_to<symbol>(e).get_name());
        if (it == m_.dims.end()) fail("no dimension known for '" + ex_to<symbol>(e).get_name() + "'");
        return it->second;
    }
    if (is_a<add>(e)) {
        Dim d = dim_of(e.op(0), what);
        for (size_t i = 1; i < e.nops(); ++i) {
            Dim di = dim_of(e.op(i), what);
            if (di != d) {
                std::ostringstream a, b;
                a << e.op(0);
                b << e.op(i);
                fail("dimensional mismatch in " + what + ": '" + a.str() + "' is " + d.str()
                     + " but '" + b.str() + "' is " + di.str() + "; expected one dimension for every term");
            }
        }
        return d;
    }
    if (is_a<mul>(e)) {
        Dim d;
        for (size_t i = 0; i < e.nops(); ++i) d = d + dim_of(e.op(i), what);
        return d;
    }
    if (is_a<power>(e)) {
        Dim b = dim_of(e.op(0), what);
        if (b == Dim{}) return b;
        if (!is_a<numeric>(e.op(1)) || !ex_to<numeric>(e.op(1)).is_rational())
            fail("non-numeric power of a dimensional quantity in " + what);
        return b.scaled(ex_to<numeric>(e.op(1)));
    }
    if (is_a<function>(e)) {
        const std::string fn = ex_to<function>(e).get_name();
        Dim a = dim_of(e.op(0), what);
        if (fn == "Dt") return a + Dim{{0, 0, -1}};
        if (fn == "Dtt") return a + Dim{{0, 0, -2}};
        if (a != Dim{}) fail("argument of " + fn + " in " + what + " is " + a.str() + "; expected [1]");
        return Dim{};
    }
    fail("unsupported expression in " + what);
}

void Reader::input(std::string rest) {
    InputDecl d;
    d.line = cur_->no;
    d.doc = quoted_tail(rest);
    // name default range: range starts at the first '[' or '('.
    size_t r = rest.find_first_of("[(");
    if (r == std::string::npos) fail("input needs a range; expected e.g. 'input chi 100 (0, inf) \"doc\"'");
    std::vector<std::string> w = words(rest.substr(0, r));
    if (w.size() != 2) fail("input needs a name and a default before its range");
    d.name = w[0];
    d.sym = w[0];
    for (char &c : d.sym) if (c == '-') c = '_';
    d.def_text = w[1];
    std::string range = model_trim(rest.substr(r));
    if (range.size() < 5 || (range.back() != ']' && range.back() != ')'))
        fail("bad range '" + range + "'; expected e.g. [0, 1) or (0, inf)");
    size_t comma = range.find(',');
    if (comma == std::string::npos) fail("bad range '" + range + "'; expected two ends separated by ','");
    d.lo.closed = range.front() == '[';
    d.hi.closed = range.back() == ']';
    auto end = [&](const std::string &t, RangeEnd &e) {
        std::string s = model_trim(t);
        std::string key = s;
        for (char &c : key) if (c == '-') c = '_';
        auto it = input_index_.find(key);
        if (it != input_index_.end()) { e.ref = it->second; return; }
        e.value = number(s, "range end of input " + d.name);
    };
    end(range.substr(1, comma - 1), d.lo);
    end(range.substr(comma + 1, range.size() - comma - 2), d.hi);
    if ((d.lo.closed && d.lo.ref < 0 && std::isinf(d.lo.value))
        || (d.hi.closed && d.hi.ref < 0 && std::isinf(d.hi.value)))
        fail("range of " + d.name + " closed at infinity; expected ')' or '(' at inf");
    d.def = number(d.def_text, "default of input " + d.name);
    auto inside = [&](double v) {
        double lo = d.lo.ref >= 0 ? m_.inputs[static_cast<size_t>(d.lo.ref)].def : d.lo.value;
        double hi = d.hi.ref >= 0 ? m_.inputs[static_cast<size_t>(d.hi.ref)].def : d.hi.value;
        return std::isfinite(v) && (d.lo.closed ? v >= lo : v > lo) && (d.hi.closed ? v <= hi : v < hi);
    };
    if (!inside(d.def)) fail("default " + d.def_text + " of input " + d.name + " is outside its range " + range);
    input_index_[d.sym] = static_cast<int>(m_.inputs.size());
    declare(d.sym, d.s = symbol(d.sym), "an input");
    m_.dims[d.sym] = Dim{};
    m_.inputs.push_back(d);
}

// Splits "head key1 text key2 text ..." at the given keywords (whole words,
// outside parentheses).  Returns head; texts go to out[key].
static std::string split_keys(const std::string &s, const std::vector<std::string> &keys,
                              std::map<std::string, std::string> &out) {
    std::string head, *dst = &head;
    int depth = 0;
    size_t i = 0;
    while (i < s.size()) {
        char c = s[i];
        if (c == '(' || c == '[') ++depth;
        if (c == ')' || c == ']') --depth;
        bool boundary = i == 0 || s[i - 1] == ' ' || s[i - 1] == '\t';
        bool hit = false;
        if (depth == 0 && boundary) {
            for (const std::string &k : keys) {
                size_t e = i + k.size();
                if (s.compare(i, k.size(), k) == 0 && (e == s.size() || s[e] == ' ' || s[e] == '\t')) {
                    if (out.count(k)) throw std::invalid_argument("keyword '" + k + "' given twice");
                    dst = &out[k];
                    i = e;
                    hit = true;
                    break;
                }
            }
        }
        if (!hit) *dst += s[i++];
    }
    for (auto &kv : out) kv.second = model_trim(kv.second);
    return model_trim(head);
}

void Reader::constant(std::string rest) {
    ConstDecl c;
    c.line = cur_->no;
    c.doc = quoted_tail(rest);
    size_t eq = rest.find('=');
    if (eq == std::string::npos) fail("constant needs '='; expected 'const NAME [DIM] = EXPR'");
    std::vector<std::string> w = words(rest.substr(0, eq));
    if (w.empty()) fail("constant needs a name; expected 'const NAME [DIM] = EXPR'");
    std::string dim;
    for (size_t i = 1; i < w.size(); ++i) dim += (i > 1 ? " " : "") + w[i];
    c.dim = dim.empty() ? Dim{} : parse_dim(dim);
    c.name = w[0];
    c.value = parse(model_trim(rest.substr(eq + 1)), "the value of constant " + c.name);
    declare(c.name, c.s = symbol(c.name), "a constant");
    m_.dims[c.name] = c.dim;
    m_.constants.push_back(c);
}

void Reader::dof(std::string rest) {
    std::map<std::string, std::string> kv;
    std::string head;
    try {
        head = split_keys(rest, {"scale", "massless"}, kv);
    } catch (const std::exception &e) { fail(e.what()); }
    std::vector<std::string> w = words(head);
    if (w.size() < 2 || (w[1] != "structure" && w[1] != "eliminate"))
        fail("expected 'dof NAME structure|eliminate [DIM] [scale EXPR] [massless]'");
    DofDecl d;
    d.line = cur_->no;
    d.name = w[0];
    d.eliminate = w[1] == "eliminate";
    std::string dim;
    for (size_t i = 2; i < w.size(); ++i) dim += (i > 2 ? " " : "") + w[i];
    d.dim = dim.empty() ? Dim{} : parse_dim(dim);
    d.massless = kv.count("massless") > 0;
    if (d.massless && !kv["massless"].empty()) fail("'massless' takes no value");
    if (kv.count("scale")) {
        if (d.eliminate) fail("an eliminated DOF has no scale; expected scale only on structure DOFs");
        d.scale = parse(kv["scale"], "the scale of DOF " + d.name);
        Dim ds = dim_of(d.scale, "the scale of DOF " + d.name);
        if (ds != d.dim)
            fail("scale of DOF " + d.name + " is " + ds.str() + "; expected the DOF's dimension " + d.dim.str());
    } else if (!d.eliminate && d.dim != Dim{}) {
        fail("structure DOF " + d.name + " is " + d.dim.str() + " and needs 'scale EXPR' of that dimension");
    }
    d.s[0] = symbol(d.name);
    d.s[1] = symbol(d.name + "_t");
    d.s[2] = symbol(d.name + "_tt");
    d.amp = symbol(d.name + "_hat");
    declare(d.name, d.s[0], "a DOF");
    m_.dims[d.name] = d.dim;
    m_.dofs.push_back(d);
}

void Reader::ground(std::string rest) {
    std::map<std::string, std::string> kv;
    std::string head;
    try {
        head = split_keys(rest, {"acceleration"}, kv);
    } catch (const std::exception &e) { fail(e.what()); }
    std::vector<std::string> w = words(head);
    if (w.empty() || !kv.count("acceleration"))
        fail("expected 'ground NAME [DIM] acceleration EXPR'");
    if (!m_.grounds.empty()) fail("a second ground motion; expected one 'ground' line");
    GroundDecl g;
    g.line = cur_->no;
    g.name = w[0];
    std::string dim;
    for (size_t i = 1; i < w.size(); ++i) dim += (i > 1 ? " " : "") + w[i];
    g.dim = dim.empty() ? Dim{} : parse_dim(dim);
    g.acc = parse(kv["acceleration"], "the ground acceleration");
    Dim da = dim_of(g.acc, "the ground acceleration");
    if (da != g.dim + Dim{{0, 0, -2}})
        fail("ground acceleration is " + da.str() + "; expected " + (g.dim + Dim{{0, 0, -2}}).str());
    if (g.acc.has(Dt(wild())) || g.acc.has(Dtt(wild())))
        fail("the ground acceleration amplitude must be constant in time");
    g.s[0] = symbol(g.name);
    g.s[1] = symbol(g.name + "_t");
    g.s[2] = symbol(g.name + "_tt");
    declare(g.name, g.s[0], "the ground motion");
    m_.dims[g.name] = g.dim;
    m_.grounds.push_back(g);
}

void Reader::element(std::string rest) {
    std::map<std::string, std::string> kv;
    std::string head;
    try {
        head = split_keys(rest, {"deformation", "stiffness", "yield", "law"}, kv);
    } catch (const std::exception &e) { fail(e.what()); }
    std::vector<std::string> w = words(head);
    if (w.size() != 1 || kv.size() != 4)
        fail("expected 'element NAME deformation EXPR stiffness EXPR yield EXPR law LAW(ARGS)'");
    ElementDecl el;
    el.line = cur_->no;
    el.name = w[0];
    const std::string what = "element " + el.name;
    el.deformation = parse(kv["deformation"], "the deformation of " + what);
    el.stiffness = parse(kv["stiffness"], "the stiffness of " + what);
    el.yield = parse(kv["yield"], "the yield deformation of " + what);
    const std::string &law = kv["law"];
    size_t lp = law.find('(');
    if (lp == std::string::npos || law.back() != ')')
        fail("bad law '" + law + "'; expected e.g. bilinear(alpha)");
    el.law = model_trim(law.substr(0, lp));
    std::string known;
    const LawRow *row = nullptr;
    for (const LawRow &r : law_table()) {
        known += (known.empty() ? "" : ", ") + std::string(r.name);
        if (el.law == r.name) row = &r;
    }
    if (!row) fail("unknown law '" + el.law + "'; expected one of: " + known);
    el.law_args.push_back(parse(law.substr(lp + 1, law.size() - lp - 2), "the argument of law " + el.law));
    if (dim_of(el.law_args[0], "the law argument") != Dim{})
        fail("the argument of bilinear() is the post-yield stiffness ratio; expected [1]");
    Dim dd = dim_of(el.deformation, "the deformation of " + what);
    Dim dy = dim_of(el.yield, "the yield deformation of " + what);
    if (dd != dy)
        fail("deformation of " + what + " is " + dd.str() + " but its yield is " + dy.str()
             + "; expected the same dimension");
    // Linear in the structure DOFs, constant coefficients.
    for (const DofDecl &d : m_.dofs) {
        ex c = el.deformation.diff(d.s[0]);
        if (c.is_zero()) continue;
        if (d.eliminate)
            fail("deformation of " + what + " involves eliminated DOF " + d.name
                 + "; expected structure DOFs only");
        for (const DofDecl &d2 : m_.dofs)
            if (c.has(d2.s[0]))
                fail("deformation of " + what + " is not linear; expected a linear expression in the structure DOFs");
    }
    if (el.deformation.has(Dt(wild())) || el.deformation.has(Dtt(wild())))
        fail("deformation of " + what + " has a time derivative; expected DOFs only");
    ex rest0 = el.deformation;
    for (const DofDecl &d : m_.dofs) rest0 = rest0.subs(d.s[0] == 0);
    if (!normal(rest0).is_zero())
        fail("deformation of " + what + " has a term free of the DOFs; expected a linear form in them");
    declare(el.name, el.s = symbol(el.name), "an element force");
    m_.dims[el.name] = dim_of(el.stiffness, "the stiffness of " + what) + dy;
    m_.elements.push_back(el);
}

void Reader::equation(std::string rest) {
    size_t colon = rest.find(':');
    if (colon == std::string::npos) fail("expected 'equation DOF [TAG] [scale EXPR]: LHS = RHS'");
    std::map<std::string, std::string> kv;
    std::string head;
    try {
        head = split_keys(rest.substr(0, colon), {"scale"}, kv);
    } catch (const std::exception &e) { fail(e.what()); }
    std::vector<std::string> w = words(head);
    if (w.empty() || w.size() > 2) fail("expected 'equation DOF [TAG] [scale EXPR]: LHS = RHS'");
    EquationDecl q;
    q.line = cur_->no;
    q.dof = w[0];
    if (w.size() == 2) q.tag = w[1];
    bool found = false;
    for (const DofDecl &d : m_.dofs) found |= d.name == q.dof;
    if (!found) fail("equation for '" + q.dof + "', which is not a declared DOF");
    for (const EquationDecl &o : m_.equations)
        if (o.dof == q.dof) fail("a second equation for DOF " + q.dof + "; expected one per DOF");
    if (kv.count("scale")) q.scale = parse(kv["scale"], "the scale of the equation for " + q.dof);
    std::string body = rest.substr(colon + 1);
    size_t eq = body.find('=');
    const std::string what = "the equation for " + q.dof;
    if (eq == std::string::npos) {
        q.lhs = parse(body, what);
    } else {
        if (body.find('=', eq + 1) != std::string::npos) fail("two '=' in " + what);
        q.lhs = parse(body.substr(0, eq), what) - parse(body.substr(eq + 1), what);
    }
    dim_of(q.lhs, what);   // one dimension for every term
    q.lhs = resolve_time(q.lhs, what);
    // Linear in the DOFs (every derivative order), ground and element forces.
    std::vector<symbol> vars;
    for (const DofDecl &d : m_.dofs) vars.insert(vars.end(), {d.s[0], d.s[1], d.s[2]});
    for (const GroundDecl &g : m_.grounds) vars.insert(vars.end(), {g.s[0], g.s[1], g.s[2]});
    for (const ElementDecl &e : m_.elements) vars.push_back(e.s);
    ex lin = 0;
    for (const symbol &v : vars) {
        ex c = q.lhs.diff(v);
        for (const symbol &v2 : vars)
            if (c.has(v2)) {
                const std::string nm = v.get_name();
                fail(what + " is not linear in " + nm
                     + "; expected a linear combination of the DOFs, their derivatives, the ground and the element forces");
            }
        lin += c * v;
    }
    if (!normal(q.lhs - lin).is_zero())
        fail(what + " has a term free of the DOFs, ground and element forces; expected a homogeneous linear equation");
    m_.equations.push_back(q);
}

// Dt(x), Dtt(x) -> derivatives of a linear form x in the DOFs and ground.
ex Reader::resolve_time(const ex &e, const std::string &what) {
    if (is_a<function>(e)) {
        const std::string fn = ex_to<function>(e).get_name();
        if (fn == "Dt" || fn == "Dtt") {
            ex a = resolve_time(e.op(0), what);
            for (int k = 0; k < (fn == "Dt" ? 1 : 2); ++k) {
                ex r = 0;
                auto shift = [&](const symbol *s) {
                    for (int n = 0; n < 3; ++n) {
                        ex c = a.diff(s[n]);
                        if (c.is_zero()) continue;
                        if (n == 2) fail("third time derivative in " + what + "; expected at most Dtt()");
                        r += c * s[n + 1];
                    }
                };
                for (const DofDecl &d : m_.dofs) shift(d.s);
                for (const GroundDecl &g : m_.grounds) shift(g.s);
                for (const ElementDecl &el : m_.elements)
                    if (a.has(el.s)) fail("time derivative of element force " + el.name + " in " + what);
                a = r;
            }
            return a;
        }
    }
    if (e.nops() == 0) return e;
    struct Fn : map_function {
        Reader *r;
        const std::string *w;
        ex operator()(const ex &x) override { return r->resolve_time(x, *w); }
    } fn;
    fn.r = this;
    fn.w = &what;
    return e.map(fn);
}

void Reader::output(std::string rest) {
    OutputDecl o;
    o.line = cur_->no;
    o.doc = quoted_tail(rest);
    std::vector<std::string> w = words(rest);
    if (w.size() < 3) fail("expected 'output NAME amp|phase EXPR' or 'output NAME ductility ELEMENT'");
    o.name = w[0];
    o.kind = w[1];
    std::string text = model_trim(rest.substr(rest.find(w[1], w[0].size()) + w[1].size()));
    for (const OutputDecl &p : m_.outputs)
        if (p.name == o.name) fail("output " + o.name + " declared twice");
    if (o.kind == "ductility") {
        for (size_t e = 0; e < m_.elements.size(); ++e)
            if (m_.elements[e].name == text) o.element = static_cast<int>(e);
        if (o.element < 0) fail("'" + text + "' is not a declared element");
    } else if (o.kind == "amp" || o.kind == "phase") {
        o.expr = parse(text, "output " + o.name);
        Dim d = dim_of(o.expr, "output " + o.name);
        if (d != Dim{}) fail("output " + o.name + " is " + d.str() + "; expected a nondimensional [1] amplitude");
        ex rest0 = o.expr;
        for (const DofDecl &dd : m_.dofs) {
            if (dd.eliminate && o.expr.has(dd.s[0]))
                fail("output " + o.name + " uses eliminated DOF " + dd.name + "; expected structure DOFs");
            rest0 = rest0.subs(dd.s[0] == 0);
            for (const DofDecl &d2 : m_.dofs)
                if (o.expr.diff(dd.s[0]).has(d2.s[0])) fail("output " + o.name + " is not linear in the DOFs");
        }
        if (!normal(rest0).is_zero()) fail("output " + o.name + " is not a linear form in the DOFs");
    } else {
        fail("unknown output kind '" + o.kind + "'; expected amp, phase or ductility");
    }
    m_.outputs.push_back(o);
}

// sigma NAME = EXPR "doc": EXPR in Omega, inputs, constants and re(H(a, b)),
// im(H(a, b)) for structure DOFs a, b; real by construction.
void Reader::sigma(std::string rest) {
    SigmaDecl sd;
    sd.line = cur_->no;
    sd.doc = quoted_tail(rest);
    size_t eq = rest.find('=');
    std::vector<std::string> w = words(rest.substr(0, eq == std::string::npos ? 0 : eq));
    if (eq == std::string::npos || w.size() != 1)
        fail("expected 'sigma NAME = EXPR' with EXPR in Omega, inputs, constants, re(H(a, b)) and im(H(a, b))");
    sd.name = w[0];
    for (const SigmaDecl &o : m_.sigmas)
        if (o.name == sd.name) fail("sigma " + sd.name + " declared twice");
    std::vector<int> sidx;   // dof index -> structure index
    int ns = 0;
    for (const DofDecl &d : m_.dofs) sidx.push_back(d.eliminate ? -1 : ns++);
    auto structure = [&](const std::string &name) {
        for (size_t k = 0; k < m_.dofs.size(); ++k)
            if (m_.dofs[k].name == name) {
                if (sidx[k] < 0) fail("H(" + name + ", .) in sigma " + sd.name + ": " + name
                                      + " is eliminated; expected a structure DOF");
                return sidx[k];
            }
        fail("'" + name + "' in H(.) of sigma " + sd.name + " is not a DOF declared above");
    };
    // re(H(a, b)) -> a symbol of m_.hparts; the parser sees plain names.
    static const std::regex part(R"((re|im)\s*\(\s*H\s*\(\s*([A-Za-z_]\w*)\s*,\s*([A-Za-z_]\w*)\s*\)\s*\))");
    std::string text = model_trim(rest.substr(eq + 1)), out;
    symtab tab = tab_;
    tab["Omega"] = m_.omega_s;
    std::smatch mt;
    while (std::regex_search(text, mt, part)) {
        HPart hp;
        hp.imag = mt[1] == "im";
        hp.i = structure(mt[2]);
        hp.j = structure(mt[3]);
        std::string name = std::string("H_") + (hp.imag ? "im" : "re") + "_" + std::to_string(hp.i) + "_"
                           + std::to_string(hp.j);
        bool have = false;
        for (const HPart &o : m_.hparts)
            if (o.i == hp.i && o.j == hp.j && o.imag == hp.imag) { have = true; hp.s = o.s; }
        if (!have) {
            hp.s = symbol(name);
            m_.hparts.push_back(hp);
        }
        tab[name] = hp.s;
        out += mt.prefix().str() + name;
        text = mt.suffix().str();
    }
    out += text;
    if (out.find("H(") != std::string::npos || out.find("H (") != std::string::npos)
        fail("sigma " + sd.name + ": H(a, b) only inside re(...) or im(...)");
    parser p(tab, true);
    try {
        sd.expr = p(model_exact_literals(out));
    } catch (const std::exception &e) {
        std::string m = e.what();
        fail("cannot parse sigma " + sd.name + ": " + m.substr(0, m.find('\n'))
             + "; expected Omega, inputs, constants, re(H(a, b)) and im(H(a, b))");
    }
    for (const DofDecl &d : m_.dofs)
        for (const symbol &x : d.s)
            if (sd.expr.has(x)) fail("sigma " + sd.name + " uses DOF " + d.name + "; expected it through H(a, b)");
    m_.sigmas.push_back(sd);
}

InputSet Reader::input_set(const std::string &name, const std::string &rest) {
    InputSet s;
    s.name = name;
    s.line = cur_->no;
    for (const std::string &a : words(rest)) {
        size_t eq = a.find('=');
        if (eq == std::string::npos) fail("bad assignment '" + a + "'; expected INPUT=VALUE");
        std::string key = a.substr(0, eq);
        for (char &c : key) if (c == '-') c = '_';
        auto it = input_index_.find(key);
        if (it == input_index_.end()) fail("'" + a.substr(0, eq) + "' is not a declared input");
        s.set.push_back({it->second, number(a.substr(eq + 1), "value of " + key)});
    }
    return s;
}

void Reader::check_all() {
    const Line end{m_.path, "", cur_ ? cur_->no : 0};
    cur_ = &end;
    if (m_.name.empty()) fail("no 'model NAME \"description\"' line");
    int ns = 0;
    std::vector<EquationDecl> ordered;
    for (const DofDecl &d : m_.dofs) {
        ns += !d.eliminate;
        bool have = false;
        for (const EquationDecl &q : m_.equations)
            if (q.dof == d.name) { ordered.push_back(q); have = true; }
        if (!have) throw ModelError(m_.path, d.line, "DOF " + d.name + " has no equation; expected 'equation " + d.name + ": ...'");
    }
    if (ns == 0) fail("no structure DOF; expected at least one 'dof NAME structure'");
    if (m_.grounds.empty()) fail("no ground motion; expected 'ground NAME [DIM] acceleration EXPR'");
    m_.equations = ordered;
    // Values of the check and reduction sets inside the ranges.
    for (const InputSet *s : [&] {
             std::vector<const InputSet *> v;
             for (const InputSet &c : m_.checks) v.push_back(&c);
             if (!m_.reduces_to.empty()) v.push_back(&m_.reduce_set);
             return v;
         }()) {
        std::vector<double> val;
        for (const InputDecl &in : m_.inputs) val.push_back(in.def);
        for (auto &kv : s->set) val[static_cast<size_t>(kv.first)] = kv.second;
        for (size_t i = 0; i < m_.inputs.size(); ++i) {
            const InputDecl &in = m_.inputs[i];
            double lo = in.lo.ref >= 0 ? val[static_cast<size_t>(in.lo.ref)] : in.lo.value;
            double hi = in.hi.ref >= 0 ? val[static_cast<size_t>(in.hi.ref)] : in.hi.value;
            double v = val[i];
            if (!((in.lo.closed ? v >= lo : v > lo) && (in.hi.closed ? v <= hi : v < hi)))
                throw ModelError(m_.path, s->line, "input " + in.name + " = " + fmt(v)
                                 + " in set '" + s->name + "' is outside its range");
        }
    }
}

ModelDecl Reader::run() {
    std::vector<Line> lines;
    model_read_lines(m_.path, lines, m_.sources, 0, "", 0);
    for (const Line &l : lines) {
        cur_ = &l;
        size_t sp = l.text.find_first_of(" \t");
        std::string kw = l.text.substr(0, sp), rest = sp == std::string::npos ? "" : model_trim(l.text.substr(sp));
        if (kw == "model") {
            if (!m_.name.empty()) fail("a second 'model' line");
            m_.description = quoted_tail(rest);
            std::vector<std::string> w = words(rest);
            if (w.size() != 1) fail("expected 'model NAME \"description\"'");
            m_.name = w[0];
            for (char c : m_.name)
                if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_'))
                    fail("model name '" + m_.name + "' must be a C identifier; use '_' for '-'");
        } else if (kw == "input") {
            input(rest);
        } else if (kw == "const") {
            constant(rest);
        } else if (kw == "dof") {
            dof(rest);
        } else if (kw == "ground") {
            ground(rest);
        } else if (kw == "element") {
            element(rest);
        } else if (kw == "equation") {
            equation(rest);
        } else if (kw == "output") {
            output(rest);
        } else if (kw == "sigma") {
            sigma(rest);
        } else if (kw == "check") {
            std::vector<std::string> w = words(rest);
            if (w.empty()) fail("expected 'check NAME INPUT=VALUE ...'");
            m_.checks.push_back(input_set(w[0], model_trim(rest.substr(w[0].size()))));
        } else if (kw == "reduces-to") {
            std::map<std::string, std::string> kv;
            std::string head;
            try {
                head = split_keys(rest, {"when"}, kv);
            } catch (const std::exception &e) { fail(e.what()); }
            if (words(head).size() != 1 || !kv.count("when"))
                fail("expected 'reduces-to MODEL when INPUT=VALUE ...'");
            m_.reduces_to = head;
            m_.reduce_set = input_set("reduces-to " + head, kv["when"]);
        } else {
            fail("unknown statement '" + kw
                 + "'; expected model, input, const, dof, ground, element, equation, output, sigma, check, reduces-to or include");
        }
    }
    check_all();
    std::string stem = m_.path.substr(m_.path.rfind('/') + 1);
    stem = stem.substr(0, stem.rfind('.'));
    for (char &c : stem) if (c == '-') c = '_';
    if (stem != m_.name)
        throw ModelError(m_.path, 1, "model '" + m_.name + "' in a file named for '" + stem
                         + "'; expected the model name to be the file name with '-' as '_'");
    return m_;
}

} // namespace

ModelDecl parse_model_file(const std::string &path) {
    Reader r(path);
    return r.run();
}

} // namespace ssi
