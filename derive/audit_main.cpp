// The audit's entry points (audit.h): the session (transcriptions parsed and
// references built once), the notes on the describing function (25), the
// per-label audit of the built-in or a user's transcription (--printed) and
// run_audit(), which writes the reports.
#include "audit_internal.h"

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

using namespace GiNaC;

namespace ssi {
namespace audit_detail {

Session::Session(const std::vector<Derived> &d) : ds(d) {
    const auto &pf = printed_formulas();
    for (size_t i = 0; i < pf.size(); ++i) { ast.push_back(parse(pf[i].text)); index[pf[i].label] = (int)i; }
    refs = build_refs(ds, ast, index);
}

const PrintedFormula &Session::pf(const std::string &l) const { return printed_formulas()[index.at(l)]; }

namespace {

// Notes on the describing function (25): continuity at A = 1 and the limits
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

// The audit of every label, with the text of overrides in place of the
// built-in transcription where it names the label.
std::vector<Verdict> audit_session(Session &se, const std::map<std::string, std::string> &overrides, bool impact) {
    const std::vector<Derived> &ds = se.ds;
    std::vector<Verdict> vs;
    for (const PrintedFormula &pf : printed_formulas()) {
        const Spec &sp = se.refs.spec.at(pf.label);
        auto ov = overrides.find(pf.label);
        const std::string &txt = ov == overrides.end() ? pf.text : ov->second;
        Verdict v = audit_one(sp, pf, txt);
        if (ov != overrides.end()) v.notes.push_back("transcription from --printed, in place of the built-in one");
        v.notes.push_back("reference: " + sp.derivation);
        if (v.status == "unparsed") { vs.push_back(v); continue; }
        try {
            if (pf.label == "25a" || pf.label == "25b") {
                for (auto &n : df_checks(sp, txt)) v.notes.push_back("as printed, " + n);
                if (!v.corrected.empty())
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
            if ((pf.label == "A3a" || pf.label == "A2b" || pf.label == "A2a") && !v.corrected.empty()) {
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
        } catch (const std::exception &e) {
            v.notes.push_back(std::string("further checks not possible: ") + one_line(e.what()));
        }
        vs.push_back(v);
    }
    if (impact) impacts(se, vs);
    return vs;
}

} // namespace audit_detail

// ---- audit.h ----------------------------------------------------------------
using namespace audit_detail;

struct Auditor::Impl {
    Session se;
    explicit Impl(const std::vector<Derived> &ds) : se(ds) {}
};

Auditor::Auditor(const std::vector<Derived> &ds) : impl_(std::make_unique<Impl>(ds)) {}
Auditor::~Auditor() = default;

bool Auditor::has_label(const std::string &label) const { return impl_->se.index.count(label) > 0; }

Verdict Auditor::audit(const std::string &label, const std::string &text) const {
    const Session &se = impl_->se;
    return audit_one(se.refs.spec.at(label), se.pf(label), text);
}

std::vector<Verdict> Auditor::audit_all(const std::map<std::string, std::string> &overrides, bool impact) const {
    return audit_session(impl_->se, overrides, impact);
}

const std::vector<std::string> &Auditor::normalisation_notes() const { return impl_->se.refs.normalisation_notes; }

std::vector<Verdict> audit_all(const std::vector<Derived> &ds, bool impact) {
    return Auditor(ds).audit_all({}, impact);
}

Verdict audit_text(const std::vector<Derived> &ds, const std::string &label, const std::string &text_) {
    return Auditor(ds).audit(label, text_);
}

// "label: expression" a line; blank lines and lines starting with '#' are
// skipped.  A line is kept whatever its expression (the audit reports a
// parse error as the verdict `unparsed`); a line without a known label is
// an error of the file.
PrintedFile read_printed(const std::string &content, const Auditor &au) {
    PrintedFile pf;
    std::istringstream in(content);
    std::string line;
    for (int no = 1; std::getline(in, line); ++no) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        size_t b = line.find_first_not_of(" \t");
        if (b == std::string::npos || line[b] == '#') continue;
        size_t colon = line.find(':');
        std::string label = colon == std::string::npos ? "" : line.substr(b, colon - b);
        while (!label.empty() && (label.back() == ' ' || label.back() == '\t')) label.pop_back();
        std::string where = "line " + std::to_string(no) + ": ";
        if (colon == std::string::npos) { pf.errors.push_back(where + "no 'label:' before the expression"); continue; }
        if (!au.has_label(label)) { pf.errors.push_back(where + "unknown label '" + one_line(label) + "'"); continue; }
        if (pf.text.count(label)) { pf.errors.push_back(where + "label '" + label + "' given twice; the later line is used"); }
        std::string expr = line.substr(colon + 1);
        size_t e0 = expr.find_first_not_of(" \t"), e1 = expr.find_last_not_of(" \t");
        pf.text[label] = e0 == std::string::npos ? "" : expr.substr(e0, e1 - e0 + 1);
    }
    return pf;
}

int run_audit(const std::vector<Derived> &ds, const std::string &json_path, const std::string &md_path,
              const std::string &printed_path) {
    Auditor au(ds);
    PrintedFile pf;
    if (!printed_path.empty()) {
        std::ifstream f(printed_path, std::ios::binary);
        if (!f) {
            std::fprintf(stderr, "ssi-derive: cannot read %s\n", printed_path.c_str());
            return 1;
        }
        std::ostringstream o;
        o << f.rdbuf();
        pf = read_printed(o.str(), au);
        for (auto &e : pf.errors) std::fprintf(stderr, "ssi-derive: %s:%s\n", printed_path.c_str(), e.c_str());
    }
    std::vector<Verdict> vs = au.audit_all(pf.text, true);
    if (!json_path.empty() && !write_file(json_path, json(vs))) {
        std::fprintf(stderr, "ssi-derive: cannot write %s\n", json_path.c_str());
        return 1;
    }
    if (!md_path.empty() && !write_file(md_path, markdown(vs, au.normalisation_notes()))) {
        std::fprintf(stderr, "ssi-derive: cannot write %s\n", md_path.c_str());
        return 1;
    }
    return pf.errors.empty() ? 0 : 1;
}

} // namespace ssi
