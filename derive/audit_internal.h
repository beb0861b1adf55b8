// Internals shared by the audit's translation units (audit_*.cpp): the
// transcription AST and its parser, dimensions, exact equivalence, the
// references, the detectors and the session that ties them together.
// Nothing here is API; audit.h is.
#ifndef SSI_AUDIT_INTERNAL_H
#define SSI_AUDIT_INTERNAL_H

#include "audit.h"

#include <chrono>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ssi {
namespace audit_detail {

using GiNaC::ex;
using GiNaC::exmap;
using GiNaC::numeric;

// ---- the transcription language (audit_expr.cpp) ----------------------------
struct Node {
    enum Kind { NUM, SYM, ADD, MUL, POW, FUNC } k = NUM;
    numeric num;                 // NUM value, POW exponent
    std::string name;            // SYM name, FUNC name
    std::vector<Node> kids;
    std::vector<int> flag;       // ADD: sign (+1/-1) per kid; MUL: 1 = divide
    int id = -1;                 // preorder index, for edits
};

// Limits that bound the work of one formula (checked by the parser): a
// transcription longer, deeper or with larger exponents is refused with a
// parse error instead of letting expand()/normal() run unboundedly.
constexpr size_t kMaxTextLength = 4000;
constexpr int kMaxNodes = 600;
constexpr int kMaxDepth = 60;
constexpr int kMaxExponent = 12;      // |numerator| and denominator of an exponent

// Throws ParseError (one line, with the offending position).
struct ParseError : std::runtime_error { using std::runtime_error::runtime_error; };
Node parse(const std::string &s);
void number(Node &n, int &next);
std::string num_text(const numeric &v);
std::string text(const Node &n, int prec = 0);   // re-parseable
const Node *find_id(const Node &n, int id);
void collect(const Node &n, std::vector<const Node *> &out);
int count_nodes(const Node &n);
// The syntax check of a user's line by GiNaC::parser (the grammar of the
// --printed file); "" when GiNaC reads it and means the same as parse().
std::string ginac_syntax_check(const std::string &s);
std::string one_line(const std::string &s);   // printable, at most 120 characters

// Angles: a symbol carries (cos, sin) as rational functions of a parameter.
struct Ctx {
    std::map<std::string, ex> sym;
    std::map<std::string, std::pair<ex, ex>> angle;
};
std::pair<ex, ex> to_angle(const Node &n, const Ctx &c);
ex to_ex(const Node &n, const Ctx &c);
std::string ex_text(const ex &e);

// ---- dimensions (audit_dimension.cpp) ---------------------------------------
// Mass, length, time; exponents doubled so sqrt stays integral.
struct Dim {
    int m = 0, l = 0, t = 0;
    bool operator==(const Dim &o) const { return m == o.m && l == o.l && t == o.t; }
    bool operator!=(const Dim &o) const { return !(*this == o); }
    bool operator<(const Dim &o) const { return std::tie(m, l, t) < std::tie(o.m, o.l, o.t); }
    Dim operator+(const Dim &o) const { return {m + o.m, l + o.l, t + o.t}; }
    Dim operator-(const Dim &o) const { return {m - o.m, l - o.l, t - o.t}; }
    Dim scale(const numeric &q) const;
};
struct DimIssue {
    int node_id;
    std::string term;
    Dim got, want;
};
std::string dim_text(const Dim &d);
const std::map<std::string, Dim> &dims();
// Throws std::runtime_error for a symbol without a dimension.
Dim dim_of(const Node &n, std::vector<DimIssue> &issues);
Dim dim_ex(const ex &e);
bool dimension_fix(const Dim &got, const Dim &want, const std::vector<std::string> &carriers,
                   std::string &factor);
// The dimension the quantity of a label must have (false: any, e.g. "= 0").
bool expected_dim(const std::string &label, Dim &d);

// ---- exact equivalence and the references (audit_refs.cpp) ------------------
void symbols_of(const ex &e, std::set<ex, GiNaC::ex_is_less> &out);
struct Points {
    std::mt19937_64 rng{20240611};
    bool squares = false;   // every value a rational square (radicands of (28))
    numeric draw();
    exmap point(const ex &e);
};
bool value_at(const ex &e, const exmap &m, ex &out);
bool is_zero_exact(const ex &d, Points &pts, bool full);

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
GiNaC::symbol &S_(const std::string &n);
using TermMap = std::map<ex, ex, GiNaC::ex_is_less>;
bool term_map(const ex &e, TermMap &out);
Refs build_refs(const std::vector<Derived> &ds, const std::vector<Node> &printed_ast,
                const std::map<std::string, int> &index);

// ---- readings and detectors (audit_detectors.cpp) ---------------------------
// Screening points and the exact decision for one reference.
struct Audit {
    const Spec &spec;
    Points pts;
    struct Pt { Ctx c; ex R; };
    std::vector<Pt> pt;
    explicit Audit(const Spec &s);
    bool numeric_ctx(const exmap &m, Pt &p);
    bool val(const Node &n, const Pt &p, ex &v) const;
    bool screen(const Node &n, int sign = 1) const;
    bool ratio_may_be_monomial(const Node &n) const;
    ex conv(const Node &n) const;
    bool same(const ex &P, bool full);
    bool same_node(const Node &n);
};

// One reading of the undefined symbols of a formula.
struct Reading {
    Node node;
    std::string desc;         // "K0 read as Ktheta", "" when nothing to read
    bool consistent = true;   // every occurrence of a printed symbol read alike
};
std::vector<Reading> readings(const Node &P);

// Time budget of one formula: detectors past the deadline are skipped.
struct Budget {
    std::chrono::steady_clock::time_point end;
    explicit Budget(double seconds)
        : end(std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(seconds))) {}
    bool over() const { return std::chrono::steady_clock::now() > end; }
};
constexpr double kFormulaSeconds = 4.0;

Verdict audit_one(const Spec &spec, const PrintedFormula &pf, const std::string &text_in);

// ---- the session: references built once (audit_main.cpp) --------------------
struct Session {
    const std::vector<Derived> &ds;
    std::vector<Node> ast;
    std::map<std::string, int> index;
    Refs refs;
    explicit Session(const std::vector<Derived> &d);
    const PrintedFormula &pf(const std::string &l) const;
};

// ---- impact on the spectra (audit_impact.cpp) -------------------------------
void impacts(Session &se, std::vector<Verdict> &vs);

// ---- reports (audit_report.cpp) ---------------------------------------------
std::string json(const std::vector<Verdict> &vs);
std::string markdown(const std::vector<Verdict> &vs, const std::vector<std::string> &norm);
bool write_file(const std::string &path, const std::string &s);

} // namespace audit_detail
} // namespace ssi

#endif
