// The audit's transcription language (audit_internal.h): the AST of a
// printed formula, its parser (bounded in size, depth and exponents), the
// re-parseable printer, GiNaC::parser's cross-check of a user's line and the
// conversion to GiNaC with rationalised angles.
#include "audit_internal.h"

#include <cctype>
#include <sstream>

using namespace GiNaC;

namespace ssi {
namespace audit_detail {

// 1. The transcription language: AST, parser, printer
// =============================================================================
// At most 120 printable characters, for a one-line message.
std::string one_line(const std::string &s) {
    std::string r;
    for (char c : s) r += (unsigned char)c < 0x20 || (unsigned char)c >= 0x7f ? '?' : c;
    return r.size() > 120 ? r.substr(0, 117) + "..." : r;
}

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
    int depth_ = 0;
    [[noreturn]] void fail(const std::string &why) {
        throw ParseError("transcription parse error at " + std::to_string(i_) + ": " + why +
                         " in '" + one_line(s_) + "'");
    }
    void skip() { while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t')) ++i_; }
    void enter() { if (++depth_ > kMaxDepth) fail("nested deeper than " + std::to_string(kMaxDepth)); }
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
            long num = digits(), den = 1;
            if (num < 0) fail("exponent must be a number");
            if (paren && eat('/')) { skip(); den = digits(); }
            if (den <= 0) fail("exponent denominator must be a positive integer");
            if (num > kMaxExponent || den > kMaxExponent)
                fail("exponent beyond +-" + std::to_string(kMaxExponent) + " (or denominator beyond " +
                     std::to_string(kMaxExponent) + ")");
            p.num = numeric(num, den);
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
        if (ch == '(') { ++i_; enter(); Node n = expr(); if (!eat(')')) fail("missing ')'"); --depth_; return n; }
        if (isdigit((unsigned char)ch) || ch == '.') {
            size_t j = i_;
            while (i_ < s_.size() && (isdigit((unsigned char)s_[i_]) || s_[i_] == '.')) ++i_;
            std::string t = s_.substr(j, i_ - j);
            Node n; n.k = Node::NUM;
            size_t dot = t.find('.');
            if (t == "." || (dot != std::string::npos && t.find('.', dot + 1) != std::string::npos))
                fail("malformed number '" + t + "'");
            if (t.size() > 30) fail("number longer than 30 characters");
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
                enter();
                f.kids.push_back(expr());
                --depth_;
                if (!eat(')')) fail("missing ')' after " + id);
                return f;
            }
            Node n; n.k = Node::SYM; n.name = id;
            return n;
        }
        fail(std::string("unexpected '") + one_line(std::string(1, ch)) + "'");
    }
    // A short unsigned integer at i_, or -1 when there is none.
    long digits() {
        size_t j = i_;
        while (i_ < s_.size() && isdigit((unsigned char)s_[i_]) && i_ - j < 6) ++i_;
        if (j == i_) return -1;
        if (i_ < s_.size() && isdigit((unsigned char)s_[i_])) fail("exponent too long");
        return std::stol(s_.substr(j, i_ - j));
    }
};

// The largest product of exponents along a path: (x^12)^12 is degree 144.
numeric degree(const Node &n) {
    numeric d = 1;
    for (const Node &k : n.kids) d = std::max(d, degree(k));
    return n.k == Node::POW ? d * abs(n.num) : d;
}

void number(Node &n, int &next) {
    n.id = next++;
    for (Node &k : n.kids) number(k, next);
}

Node parse(const std::string &s) {
    if (s.size() > kMaxTextLength)
        throw ParseError("transcription parse error: longer than " + std::to_string(kMaxTextLength) + " characters");
    Node n = Parser(s).parse();
    int next = 0;
    number(n, next);
    if (next > kMaxNodes)
        throw ParseError("transcription parse error: more than " + std::to_string(kMaxNodes) + " nodes in '" + one_line(s) + "'");
    if (degree(n) > 2 * kMaxExponent)
        throw ParseError("transcription parse error: nested powers of degree beyond " +
                         std::to_string(2 * kMaxExponent) + " in '" + one_line(s) + "'");
    return n;
}

int count_nodes(const Node &n) {
    int c = 1;
    for (const Node &k : n.kids) c += count_nodes(k);
    return c;
}

// GiNaC::parser reads the line (the grammar of a --printed file); the
// audit's own AST must mean the same, checked at a random rational point
// (functions stay symbolic, so both sides evaluate alike).
std::string ginac_syntax_check(const std::string &s) {
    Node n;
    try { n = parse(s); } catch (const std::exception &e) { return e.what(); }
    GiNaC::symtab table;
    table["pi"] = Pi;
    GiNaC::parser reader(table);
    ex g;
    try {
        g = reader(s);
    } catch (const std::exception &e) {
        return "GiNaC::parser: " + one_line(e.what()) + " in '" + one_line(s) + "'";
    }
    Ctx c;
    exmap pt;
    std::mt19937_64 rng(s.size());
    std::uniform_int_distribution<int> num(1, 997), den(1, 991);
    for (auto &[name, e] : reader.get_syms()) {
        c.sym[name] = e;
        if (is_a<symbol>(e)) pt[e] = numeric(num(rng), den(rng));
    }
    try {
        ex mine = to_ex(n, c);
        if (mine.is_equal(g)) return "";
        // GiNaC reads decimals as floats, the audit as exact rationals:
        // compare in floating point with a relative tolerance.
        ex a = evalf(mine.subs(pt, subs_options::no_pattern)), b = evalf(g.subs(pt, subs_options::no_pattern));
        if (!is_a<numeric>(a) || !is_a<numeric>(b)) return "";   // not decided here
        numeric da = ex_to<numeric>(a), db = ex_to<numeric>(b);
        if (abs(da - db) <= numeric(1, 1000000000) * std::max(numeric(1), abs(da))) return "";
    } catch (const std::exception &) {
        return "";   // not evaluable at the point (e.g. a zero denominator): GiNaC read it
    }
    return "GiNaC::parser reads '" + one_line(s) + "' differently (as " + one_line(ex_text(g)) + ")";
}

std::string num_text(const numeric &v) {
    std::ostringstream o; o << v; return o.str();
}

// Prints in the transcription language (re-parseable).
std::string text(const Node &n, int prec) {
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
        if (k > kMaxExponent) throw std::runtime_error("angle: multiple beyond " + std::to_string(kMaxExponent));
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

} // namespace audit_detail
} // namespace ssi
