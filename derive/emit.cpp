// C99 emitter: prints GiNaC expressions as C over ssi_real, runs CSE per
// output block and writes generated/ (header, one source per variant, the
// describing function, the registry) plus generated/sigma.md (LaTeX).
#include "ssi_derive.h"

#include <cstdio>
#include <fstream>
#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>

using namespace GiNaC;

namespace ssi {

namespace {

using Names = std::map<ex, std::string, ex_is_less>;

std::string literal(const numeric &n) {
    if (n.is_integer()) {
        std::ostringstream os;
        os << n;
        return "SSI_C(" + os.str() + ".0)";
    }
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.17g", n.to_double());
    std::string s(buf);
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    return "SSI_C(" + s + ")";
}

// Prints e; *prec receives 0 for a sum or leading minus, 1 for a product or
// quotient, 2 for an atom or call.
class CPrinter {
public:
    explicit CPrinter(const Names &n) : names_(n) {}
    std::string operator()(const ex &e) { int p; return print(e, p); }

private:
    const Names &names_;

    std::string wrap(const ex &e, int need) {
        int p;
        std::string s = print(e, p);
        return p < need ? "(" + s + ")" : s;
    }

    static bool negative_term(const ex &t) {
        if (is_a<numeric>(t)) return ex_to<numeric>(t).is_negative();
        if (is_a<mul>(t)) {
            const ex &c = t.op(t.nops() - 1);
            return is_a<numeric>(c) && ex_to<numeric>(c).is_negative();
        }
        return false;
    }

    std::string print(const ex &e, int &prec) {
        auto nm = names_.find(e);
        if (nm != names_.end()) { prec = 2; return nm->second; }
        if (is_a<numeric>(e)) {
            const numeric &n = ex_to<numeric>(e);
            if (!n.is_real()) throw std::logic_error("complex literal in C output");
            if (n.is_negative()) { prec = 0; return "-" + literal(-n); }
            prec = 2;
            return literal(n);
        }
        if (is_a<constant>(e)) {
            if (e.is_equal(Pi)) { prec = 2; return "SSI_PI"; }
            throw std::logic_error("unknown constant in C output");
        }
        if (is_a<symbol>(e))
            throw std::logic_error("unmapped symbol in C output: " + ex_to<symbol>(e).get_name());
        if (is_a<add>(e)) {
            // Terms in a fixed order (positive ones first, each group sorted
            // by text) so the output does not follow GiNaC's hash order.
            std::vector<std::string> pos, neg;
            for (size_t i = 0; i < e.nops(); ++i) {
                const ex &t = e.op(i);
                if (negative_term(t)) neg.push_back(wrap(-t, 1));
                else pos.push_back(wrap(t, 1));
            }
            std::sort(pos.begin(), pos.end());
            std::sort(neg.begin(), neg.end());
            std::string s;
            for (const auto &t : pos) s += (s.empty() ? "" : " + ") + t;
            for (const auto &t : neg) s += (s.empty() ? "-" : " - ") + t;
            prec = 0;
            return s;
        }
        if (is_a<mul>(e)) {
            std::vector<ex> num, den;
            numeric coef = 1;
            for (size_t i = 0; i < e.nops(); ++i) {
                const ex &f = e.op(i);
                if (is_a<numeric>(f)) { coef *= ex_to<numeric>(f); continue; }
                if (is_a<power>(f) && is_a<numeric>(f.op(1))
                    && ex_to<numeric>(f.op(1)).is_negative())
                    den.push_back(pow(f.op(0), -f.op(1)));
                else
                    num.push_back(f);
            }
            bool neg = coef.is_negative();
            if (neg) coef = -coef;
            std::vector<std::string> ns, ds;
            for (const ex &f : num) ns.push_back(wrap(f, 2));
            for (const ex &f : den) ds.push_back(wrap(f, 2));
            std::sort(ns.begin(), ns.end());
            std::sort(ds.begin(), ds.end());
            std::string s;
            if (!coef.is_equal(1) || num.empty()) s = literal(coef);
            for (const auto &f : ns) s += (s.empty() ? "" : "*") + f;
            if (!ds.empty()) {
                std::string d;
                for (const auto &f : ds) d += (d.empty() ? "" : "*") + f;
                s += "/" + (ds.size() > 1 ? "(" + d + ")" : d);
            }
            if (neg) { prec = 0; return "-" + s; }
            prec = 1;
            return s;
        }
        if (is_a<power>(e)) {
            const ex &b = e.op(0), &x = e.op(1);
            if (is_a<numeric>(x) && ex_to<numeric>(x).is_integer()) {
                long n = ex_to<numeric>(x).to_long();
                if (n < 0) {
                    prec = 1;
                    return "SSI_C(1.0)/" + wrap(pow(b, -n), 2);
                }
                std::string bs = wrap(b, 2), s = bs;
                for (long k = 1; k < n; ++k) s += "*" + bs;
                prec = n > 1 ? 1 : 2;
                return s;
            }
            if (x.is_equal(numeric(1, 2))) { prec = 2; return "SSI_SQRT(" + (*this)(b) + ")"; }
            if (x.is_equal(numeric(-1, 2))) {
                prec = 1;
                return "SSI_C(1.0)/SSI_SQRT(" + (*this)(b) + ")";
            }
            if (is_a<numeric>(x) && ex_to<numeric>(x).denom().is_equal(2)) {
                // x^(n/2) = x^((n-1)/2) sqrt(x) for odd n
                numeric n = ex_to<numeric>(x).numer();
                bool negp = n.is_negative();
                if (negp) n = -n;
                ex whole = pow(b, (n - 1) / 2);
                std::string s = "SSI_SQRT(" + (*this)(b) + ")";
                if (!whole.is_equal(1)) s = wrap(whole, 2) + "*" + s;
                prec = 1;
                return negp ? "SSI_C(1.0)/(" + s + ")" : s;
            }
            throw std::logic_error("non-integer power in C output");
        }
        if (is_a<function>(e)) {
            prec = 2;
            if (is_ex_the_function(e, sin)) return "SSI_SIN(" + (*this)(e.op(0)) + ")";
            if (is_ex_the_function(e, cos)) return "SSI_COS(" + (*this)(e.op(0)) + ")";
            if (is_ex_the_function(e, atan2))
                return "SSI_ATAN2(" + (*this)(e.op(0)) + ", " + (*this)(e.op(1)) + ")";
            throw std::logic_error("function without C form: " + ex_to<function>(e).get_name());
        }
        throw std::logic_error("expression without C form");
    }
};

// One output block: CSE, then "const ssi_real tN = ...;" and assignments.
struct Block {
    std::vector<std::string> targets;  // e.g. "F[0]"
    std::vector<ex> values;
};

void collect_symbols(const ex &e, std::set<ex, ex_is_less> &out) {
    if (is_a<symbol>(e)) { out.insert(e); return; }
    for (size_t i = 0; i < e.nops(); ++i) collect_symbols(e.op(i), out);
}

class FunctionWriter {
public:
    FunctionWriter(std::ostream &os, Names names, std::string prefix, EmitStats &st)
        : os_(os), names_(std::move(names)), cse_(std::move(prefix)), st_(st) {}

    // Blocks at function level persist their temporaries; blocks inside an
    // `if` (deeper indent) do not.
    void block(const Block &b, const std::string &indent) {
        for (const ex &v : b.values) st_.before += count_ops(v);
        std::vector<std::pair<ex, ex>> temps;
        std::vector<ex> out = cse_.run(b.values, temps, indent.size() <= 4);
        for (auto &t : temps) names_[t.first] = ex_to<symbol>(t.first).get_name();
        CPrinter pr(names_);
        os_ << indent << "/* intermediate terms (" << temps.size() << ") */\n";
        for (auto &t : temps) {
            st_.after += count_ops(t.second);
            os_ << indent << "const ssi_real " << ex_to<symbol>(t.first).get_name()
                << " = " << pr(t.second) << ";\n";
        }
        for (size_t i = 0; i < out.size(); ++i) {
            st_.after += count_ops(out[i]);
            os_ << indent << b.targets[i] << " = " << pr(out[i]) << ";\n";
        }
    }

private:
    std::ostream &os_;
    Names names_;
    Cse cse_;
    EmitStats &st_;
};

const char *kBanner =
    "/*\n"
    " * DO NOT EDIT.  Generated by ssi-derive (derive/main.cpp, derive/model.cpp,\n"
    " * derive/cse.cpp, derive/emit.cpp) from the model declaration of eqs. (1)-(7)\n"
    " * in derive/model.cpp and the fixed text of derive/preamble.h.\n"
    " * Regenerate with: cmake --build build --target update-generated\n"
    " */\n";

std::string read_file(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void write_file(const std::string &path, const std::string &text) {
    std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out << text;
        if (!out) throw std::runtime_error("write failed: " + tmp);
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
        throw std::runtime_error("cannot rename " + tmp);
}

// Parameter and unknown declarations a body needs.
std::string declare_inputs(const std::set<ex, ex_is_less> &used, bool z, bool polar) {
    const Symbols &S = syms();
    std::ostringstream os;
    for (const auto &pr : S.params())
        if (used.count(pr.first))
            os << "    const ssi_real " << ex_to<symbol>(pr.first).get_name() << " = p["
               << pr.second << "];\n";
    if (z)
        for (int j = 0; j < 4; ++j)
            if (used.count(S.z[j]))
                os << "    const ssi_real z" << j << " = z[" << j << "];\n";
    if (polar) {
        const ex ys[4] = {S.A1, S.Phi1, S.A2, S.Phi2};
        for (int j = 0; j < 4; ++j)
            if (used.count(ys[j]))
                os << "    const ssi_real " << ex_to<symbol>(ys[j]).get_name() << " = y[" << j
                   << "];\n";
    }
    return os.str();
}

Names base_names() {
    const Symbols &S = syms();
    Names n;
    n[S.Omega] = "omega";
    for (const auto &pr : S.params()) n[pr.first] = ex_to<symbol>(pr.first).get_name();
    for (int j = 0; j < 4; ++j) n[S.z[j]] = "z" + std::to_string(j);
    n[S.A1] = "A1"; n[S.Phi1] = "Phi1"; n[S.A2] = "A2"; n[S.Phi2] = "Phi2";
    n[S.Q3] = "Q3"; n[S.Q4] = "Q4";
    n[S.A3] = "A3"; n[S.A4] = "A4"; n[S.Phi3] = "Phi3"; n[S.Phi4] = "Phi4";
    return n;
}

// Replace the opaque functions by the locals that hold their values.
ex opaque_to_symbols(const ex &e, Names &names) {
    const Symbols &S = syms();
    static const symbol sg[4] = {symbol("sg[0]"), symbol("sg[1]"), symbol("sg[2]"), symbol("sg[3]")};
    static const symbol dsg[4] = {symbol("dsg[0]"), symbol("dsg[1]"), symbol("dsg[2]"), symbol("dsg[3]")};
    static const symbol d3[4] = {symbol("d3[0]"), symbol("d3[1]"), symbol("d3[2]"), symbol("d3[3]")};
    static const symbol d4[4] = {symbol("d4[0]"), symbol("d4[1]"), symbol("d4[2]"), symbol("d4[3]")};
    const ex W = S.Omega;
    lst m{sig1(W) == sg[0], sig2(W) == sg[1], sig3(W) == sg[2], sig4(W) == sg[3],
          dsig1(W) == dsg[0], dsig2(W) == dsg[1], dsig3(W) == dsg[2], dsig4(W) == dsg[3],
          df_c(S.Q3, S.alpha) == d3[0], df_s(S.Q3, S.alpha) == d3[1],
          df_dc(S.Q3, S.alpha) == d3[2], df_ds(S.Q3, S.alpha) == d3[3],
          df_c(S.Q4, S.alpha) == d4[0], df_s(S.Q4, S.alpha) == d4[1],
          df_dc(S.Q4, S.alpha) == d4[2], df_ds(S.Q4, S.alpha) == d4[3]};
    for (int k = 0; k < 4; ++k) {
        names[sg[k]] = sg[k].get_name(); names[dsg[k]] = dsg[k].get_name();
        names[d3[k]] = d3[k].get_name(); names[d4[k]] = d4[k].get_name();
    }
    ex r = e.subs(m);
    if (r.has(df_c(wild(0), wild(1))) || r.has(df_s(wild(0), wild(1))) || r.has(sig1(wild()))
        || r.has(df_dc(wild(0), wild(1))) || r.has(sig2(wild())))
        throw std::logic_error("opaque function left in output");
    return r;
}

std::string emit_df(EmitStats &st) {
    const DescribingFunction &df = describing_function();
    const Symbols &S = syms();
    std::ostringstream os;
    os << kBanner
       << "/* Describing function of the bilinear hysteretic element (Caughey's\n"
          " * in-phase and quadrature components, the corrected eq. (25)), derived\n"
          " * by integrating the loop of Figure 3 over one cycle.  Argument Q = A^2.\n"
          " * out = (C/A, S/A, d(C/A)/dQ, d(S/A)/dQ); A <= 1 is elastic. */\n"
       << "#include \"ssi_gen.h\"\n\n"
       << "const char *const ssi_building_z_names[4] = {\n"
          "    \"A1cos(Phi1)\", \"A1sin(Phi1)\", \"A2cos(Phi2)\", \"A2sin(Phi2)\"};\n\n"
       << "const char *const ssi_building_param_names[SSI_NP] = {\n";
    for (const auto &pr : S.params()) os << "    \"" << ex_to<symbol>(pr.first).get_name() << "\",\n";
    os << "};\n\n"
       << "void ssi_gen_df(ssi_real Q, ssi_real alpha, ssi_real *out)\n{\n"
       << "    if (!(Q > SSI_C(1.0))) {\n"
          "        out[0] = SSI_C(1.0);\n        out[1] = SSI_C(0.0);\n"
          "        out[2] = SSI_C(0.0);\n        out[3] = SSI_C(0.0);\n        return;\n    }\n"
       << "    {\n"
          "        const ssi_real w = SSI_SQRT(SSI_SQRT(Q) - SSI_C(1.0)); /* sqrt(A - 1) */\n";
    Names n;
    n[df.w] = "w";
    n[S.alpha] = "alpha";
    FunctionWriter fw(os, n, "t", st);
    fw.block({{"out[0]", "out[1]", "out[2]", "out[3]"}, {df.c, df.s, df.dc_dQ, df.ds_dQ}},
             "        ");
    os << "    }\n}\n";
    return os.str();
}

std::string emit_variant(const Derived &d, EmitStats &st,
                         std::map<std::string, std::string> &shared_rsg,
                         std::string &rsg_name, std::string &polar_name) {
    const Symbols &S = syms();
    const std::string v = d.v.name;
    std::ostringstream os;
    os << kBanner << "/* Variant \"" << v << "\": " << d.v.description << ". */\n"
       << "#include \"ssi_gen.h\"\n\n";

    // sigma and d sigma/d Omega, eqs. (9)-(10).
    {
        std::set<ex, ex_is_less> used;
        for (int k = 0; k < 4; ++k) { collect_symbols(d.sigma[k], used); collect_symbols(d.dsigma[k], used); }
        os << "/* sigma_1..4 of eqs. (9)-(10) at Omega = omega; dsigma = d sigma/d Omega. */\n"
           << "void ssi_" << v << "_sigma(ssi_real omega, const ssi_real *p, ssi_real *sigma,\n"
           << "    ssi_real *dsigma)\n{\n";
        if (!used.count(S.Omega)) os << "    (void)omega;\n";
        bool any_p = false;
        for (const auto &pr : S.params()) any_p |= used.count(pr.first) > 0;
        if (!any_p) os << "    (void)p;\n";
        os << declare_inputs(used, false, false);
        FunctionWriter fw(os, base_names(), "s", st);
        fw.block({{"sigma[0]", "sigma[1]", "sigma[2]", "sigma[3]"},
                  {d.sigma[0], d.sigma[1], d.sigma[2], d.sigma[3]}}, "    ");
        os << "    if (dsigma) {\n";
        fw.block({{"dsigma[0]", "dsigma[1]", "dsigma[2]", "dsigma[3]"},
                  {d.dsigma[0], d.dsigma[1], d.dsigma[2], d.dsigma[3]}}, "        ");
        os << "    }\n}\n\n";
    }

    // Production residual, Jacobian and dF/dOmega.
    {
        Names names = base_names();
        std::vector<ex> F(4), J(16), dF(4);
        std::set<ex, ex_is_less> used;
        for (int i = 0; i < 4; ++i) {
            F[i] = opaque_to_symbols(d.F[i], names);
            dF[i] = opaque_to_symbols(d.dF[i], names);
            for (int j = 0; j < 4; ++j) J[4 * i + j] = opaque_to_symbols(d.J[4 * i + j], names);
        }
        for (const ex &e : F) collect_symbols(e, used);
        for (const ex &e : J) collect_symbols(e, used);
        for (const ex &e : dF) collect_symbols(e, used);
        collect_symbols(d.Q3, used);
        collect_symbols(d.Q4, used);
        used.insert(S.alpha);
        // The body depends on the variant only through sigma, so variants
        // usually share it: it is emitted once, by the first variant that
        // has it, and the others point to that function.
        std::ostringstream body;
        EmitStats st_saved = st;
        body << "    ssi_real d3[4], d4[4];\n"
             << declare_inputs(used, true, false);
        CPrinter pr(names);
        body << "    const ssi_real Q3 = " << pr(d.Q3) << "; /* A3^2, eq. (23a) */\n"
           << "    const ssi_real Q4 = " << pr(d.Q4) << "; /* A4^2, eq. (23b) */\n"
           << "    ssi_gen_df(Q3, alpha, d3);\n"
           << "    ssi_gen_df(Q4, alpha, d4);\n";
        if (!used.count(S.Omega)) body << "    (void)omega;\n";
        FunctionWriter fw(body, names, "t", st);
        fw.block({{"F[0]", "F[1]", "F[2]", "F[3]"}, F}, "    ");
        body << "    if (J) {\n";
        std::vector<std::string> jt;
        for (int k = 0; k < 16; ++k) jt.push_back("J[" + std::to_string(k) + "]");
        fw.block({jt, J}, "        ");
        body << "    }\n    if (dFdomega) {\n";
        fw.block({{"dFdomega[0]", "dFdomega[1]", "dFdomega[2]", "dFdomega[3]"}, dF}, "        ");
        body << "    }\n    (void)dsg;\n}\n\n";
        auto own = shared_rsg.find(body.str());
        if (own == shared_rsg.end()) {
            rsg_name = "ssi_" + v + "_residual_sg";
            shared_rsg.emplace(body.str(), rsg_name);
            os << "/* Averaged equations (9)-(10) in Cartesian amplitudes\n"
                  " * z = (A1 cos Phi1, A1 sin Phi1, A2 cos Phi2, A2 sin Phi2), with sigma and\n"
                  " * d sigma/d Omega given (sg, dsg; dsg read only for dFdomega):\n"
                  " * F = (Re E1, Im E1, Re E2, Im E2); J = dF/dz row-major; dFdomega = dF/dOmega.\n"
                  " * Shared by every variant whose averaged equations have this form. */\n"
               << "void " << rsg_name << "(ssi_real omega, const ssi_real *sg,\n"
               << "    const ssi_real *dsg, const ssi_real *z, const ssi_real *p, ssi_real *F,\n"
               << "    ssi_real *J, ssi_real *dFdomega)\n{\n"
               << body.str();
        } else {
            rsg_name = own->second;
            st.after = st_saved.after;   // emitted once: counted once after CSE
        }
        os << "/* Averaged equations (9)-(10) with this variant's sigma. */\n"
           << "void ssi_" << v << "_residual(ssi_real omega, const ssi_real *z, const ssi_real *p,\n"
           << "    ssi_real *F, ssi_real *J, ssi_real *dFdomega)\n{\n"
           << "    ssi_real sg[4], dsg[4];\n"
           << "    ssi_" << v << "_sigma(omega, p, sg, dFdomega ? dsg : 0);\n"
           << "    " << rsg_name << "(omega, sg, dsg, z, p, F, J, dFdomega);\n"
           << "}\n\n";
    }

    // Polar form (24a-d) with (23).
    {
        Names names = base_names();
        std::vector<ex> P(4);
        std::set<ex, ex_is_less> used;
        for (int i = 0; i < 4; ++i) {
            P[i] = opaque_to_symbols(d.P[i], names);
            collect_symbols(P[i], used);
        }
        collect_symbols(d.Q3p, used);
        collect_symbols(d.Phi3p, used);
        used.insert(S.alpha);
        // Like the residual, the body depends on the variant only through
        // sigma: emitted once, shared by the variants that have it.
        std::ostringstream body;
        EmitStats st_saved = st;
        body << "    ssi_real d3[4], d4[4];\n"
             << declare_inputs(used, false, true);
        CPrinter pr(names);
        body << "    const ssi_real Q3 = " << pr(d.Q3p) << "; /* eq. (23a) */\n"
             << "    const ssi_real Q4 = " << pr(d.Q4p) << "; /* eq. (23b) */\n"
             << "    const ssi_real A3 = SSI_SQRT(Q3);\n"
             << "    const ssi_real A4 = SSI_SQRT(Q4);\n"
             << "    const ssi_real Phi3 = " << pr(d.Phi3p) << "; /* eq. (23c) */\n"
             << "    const ssi_real Phi4 = " << pr(d.Phi4p) << "; /* eq. (23d) */\n"
             << "    ssi_gen_df(Q3, alpha, d3);\n"
             << "    ssi_gen_df(Q4, alpha, d4);\n";
        if (!used.count(S.Omega)) body << "    (void)omega;\n";
        FunctionWriter fw(body, names, "t", st);
        fw.block({{"F[0]", "F[1]", "F[2]", "F[3]"}, P}, "    ");
        body << "}\n\n";
        std::string key = "polar:" + body.str();
        auto own = shared_rsg.find(key);
        if (own == shared_rsg.end()) {
            polar_name = "ssi_" + v + "_residual_polar_sg";
            shared_rsg.emplace(key, polar_name);
            os << "/* The paper's polar form, eqs. (24a-d) with (23), y = (A1, Phi1, A2, Phi2),\n"
                  " * with sigma given.  Shared by every variant whose equations have this form. */\n"
               << "void " << polar_name << "(ssi_real omega, const ssi_real *sg,\n"
               << "    const ssi_real *y, const ssi_real *p, ssi_real *F)\n{\n"
               << body.str();
        } else {
            polar_name = own->second;
            st.after = st_saved.after;
        }
        os << "/* The paper's polar form with this variant's sigma. */\n"
           << "void ssi_" << v << "_residual_polar(ssi_real omega, const ssi_real *y,\n"
           << "    const ssi_real *p, ssi_real *F)\n{\n"
           << "    ssi_real sg[4];\n"
           << "    ssi_" << v << "_sigma(omega, p, sg, 0);\n"
           << "    " << polar_name << "(omega, sg, y, p, F);\n"
           << "}\n\n";
    }

    // Time domain, eqs. (1)-(7) without the frequency-domain elimination.
    const size_t ny = d.rhs.size();
    {
        Names names = base_names();
        for (size_t i = 0; i < ny; ++i) names[S.x[i]] = "x" + std::to_string(i);
        names[S.ug_acc] = "ug_acc";
        names[S.f1] = "f[0]";
        names[S.f2] = "f[1]";
        os << "static const char *const ssi_" << v << "_x_names[" << ny << "] = {";
        for (size_t i = 0; i < ny; ++i) os << (i ? ", " : "") << "\"" << d.x_names[i] << "\"";
        os << "};\n\n";
        std::set<ex, ex_is_less> used;
        for (const ex &r : d.rhs) collect_symbols(r, used);
        os << "/* Time-domain right-hand side dx/dtau of eqs. (1)-(5); x = (";
        for (size_t i = 0; i < ny; ++i) os << (i ? ", " : "") << d.x_names[i];
        os << "). */\n"
           << "void ssi_" << v << "_td_rhs(const ssi_real *x, ssi_real ug_acc, const ssi_real *f,\n"
           << "    const ssi_real *p, ssi_real *dxdt)\n{\n"
           << declare_inputs(used, false, false);
        for (size_t i = 0; i < ny; ++i)
            if (used.count(S.x[i])) os << "    const ssi_real x" << i << " = x[" << i << "];\n";
        FunctionWriter fw(os, names, "t", st);
        std::vector<std::string> tg;
        for (size_t i = 0; i < ny; ++i) tg.push_back("dxdt[" + std::to_string(i) + "]");
        fw.block({tg, d.rhs}, "    ");
        os << "}\n\n";

        // Constant Jacobians.
        std::vector<ex> dfdx, dfdf, ddel;
        std::vector<std::string> tx, tf, td;
        for (size_t i = 0; i < ny; ++i) {
            for (size_t j = 0; j < ny; ++j) {
                dfdx.push_back(d.rhs[i].diff(ex_to<symbol>(S.x[j])));
                tx.push_back("dfdx[" + std::to_string(ny * i + j) + "]");
            }
            dfdf.push_back(d.rhs[i].diff(S.f1));
            dfdf.push_back(d.rhs[i].diff(S.f2));
            tf.push_back("dfdf[" + std::to_string(2 * i) + "]");
            tf.push_back("dfdf[" + std::to_string(2 * i + 1) + "]");
        }
        for (int r = 0; r < 2; ++r)
            for (size_t j = 0; j < ny; ++j) {
                ddel.push_back(d.delta[r].diff(ex_to<symbol>(S.x[j])));
                td.push_back("ddelta[" + std::to_string(ny * r + j) + "]");
            }
        std::set<ex, ex_is_less> uj;
        for (const ex &r : dfdx) collect_symbols(r, uj);
        for (const ex &r : dfdf) collect_symbols(r, uj);
        for (const ex &r : ddel) collect_symbols(r, uj);
        for (const ex &r : dfdx) if (r.has(S.ug_acc) || r.has(S.f1) || r.has(S.f2)) throw std::logic_error("td: nonconstant Jacobian");
        os << "/* Constant Jacobians of the time-domain form: d rhs/dx, d rhs/df, d delta/dx. */\n"
           << "void ssi_" << v << "_td_jac(const ssi_real *p, ssi_real *dfdx, ssi_real *dfdf,\n"
           << "    ssi_real *ddelta)\n{\n"
           << declare_inputs(uj, false, false);
        FunctionWriter fj(os, names, "t", st);
        os << "    if (dfdx) {\n";
        fj.block({tx, dfdx}, "        ");
        os << "    }\n    if (dfdf) {\n";
        fj.block({tf, dfdf}, "        ");
        os << "    }\n    if (ddelta) {\n";
        fj.block({td, ddel}, "        ");
        os << "    }\n}\n\n";

        std::set<ex, ex_is_less> ud;
        for (int r = 0; r < 2; ++r) { collect_symbols(d.delta[r], ud); collect_symbols(d.gam[r], ud); }
        os << "/* Element displacements, eq. (7), and (Gamma_x, Gamma_theta), eq. (14). */\n"
           << "void ssi_" << v << "_td_delta(const ssi_real *x, const ssi_real *p, ssi_real *delta,\n"
           << "    ssi_real *gam)\n{\n"
           << declare_inputs(ud, false, false);
        for (size_t i = 0; i < ny; ++i)
            if (ud.count(S.x[i])) os << "    const ssi_real x" << i << " = x[" << i << "];\n";
        FunctionWriter fd(os, names, "t", st);
        fd.block({{"delta[0]", "delta[1]"}, {d.delta[0], d.delta[1]}}, "    ");
        os << "    if (gam) {\n";
        fd.block({{"gam[0]", "gam[1]"}, {d.gam[0], d.gam[1]}}, "        ");
        os << "    }\n}\n\n";
    }

    os << "const ssi_model ssi_model_" << v << " = {\n"
       << "    \"" << v << "\",\n    \"" << d.v.description << "\",\n"
       << "    4, SSI_NP, 4, ssi_building_z_names, ssi_building_param_names,\n"
       << "    ssi_" << v << "_sigma, ssi_" << v << "_residual, ssi_" << v << "_residual_polar,\n"
       << "    " << ny << ", ssi_" << v << "_x_names, ssi_" << v << "_td_rhs, ssi_" << v
       << "_td_jac, ssi_" << v << "_td_delta,\n    " << rsg_name << "};\n";
    return os.str();
}

std::string emit_duffing(const DerivedDuffing &d, EmitStats &st) {
    const Symbols &S = syms();
    std::ostringstream os;
    os << kBanner
       << "/* Test model: the Duffing oscillator x'' + 2 zeta x' + x + gamma x^3 =\n"
          " * F cos(Omega t) in first-harmonic balance, derived by the same pipeline.\n"
          " * Known to fold; used to test continuation.  z = (Re X, Im X). */\n"
       << "#include \"ssi_gen.h\"\n\n"
       << "static const char *const ssi_duffing_z_names[2] = {\"Re X\", \"Im X\"};\n"
       << "static const char *const ssi_duffing_param_names[SSI_DUFFING_NP] = {\n"
          "    \"zeta\", \"gamma\", \"F\"};\n\n"
       << "void ssi_duffing_residual(ssi_real omega, const ssi_real *z, const ssi_real *p,\n"
          "    ssi_real *F, ssi_real *J, ssi_real *dFdomega)\n{\n"
          "    const ssi_real zeta = p[SSI_DUFFING_ZETA];\n"
          "    const ssi_real gamma = p[SSI_DUFFING_GAMMA];\n"
          "    const ssi_real Fa = p[SSI_DUFFING_F];\n"
          "    const ssi_real z0 = z[0];\n    const ssi_real z1 = z[1];\n";
    Names n;
    n[S.Omega] = "omega";
    n[S.d_zeta] = "zeta";
    n[S.d_gamma] = "gamma";
    n[S.d_F] = "Fa";
    n[S.z[0]] = "z0";
    n[S.z[1]] = "z1";
    FunctionWriter fw(os, n, "t", st);
    fw.block({{"F[0]", "F[1]"}, {d.F[0], d.F[1]}}, "    ");
    os << "    if (J) {\n";
    fw.block({{"J[0]", "J[1]", "J[2]", "J[3]"}, {d.J[0], d.J[1], d.J[2], d.J[3]}}, "        ");
    os << "    }\n    if (dFdomega) {\n";
    fw.block({{"dFdomega[0]", "dFdomega[1]"}, {d.dF[0], d.dF[1]}}, "        ");
    os << "    }\n    (void)Fa;\n}\n\n"
       << "const ssi_model ssi_model_duffing = {\n"
          "    \"duffing\",\n"
          "    \"test model: Duffing oscillator in first-harmonic balance (folds)\",\n"
          "    2, SSI_DUFFING_NP, 0, ssi_duffing_z_names, ssi_duffing_param_names,\n"
          "    0, ssi_duffing_residual, 0, 0, 0, 0, 0, 0, 0};\n";
    return os.str();
}

std::string latex(const ex &e) {
    std::ostringstream os;
    os << GiNaC::latex << e;
    return os.str();
}

} // namespace

EmitStats emit_all(const std::string &dir, const std::vector<Derived> &ds,
                   const DerivedDuffing &duff, const std::string &preamble) {
    EmitStats total;
    std::vector<std::pair<std::string, std::string>> files;
    std::vector<std::pair<std::string, EmitStats>> per;

    EmitStats st_df;
    files.emplace_back("ssi_gen_df.c", emit_df(st_df));
    per.emplace_back("describing function", st_df);
    std::map<std::string, std::string> shared_rsg;
    std::map<std::string, std::string> rsg_of;   // variant -> its residual_sg
    std::map<std::string, std::string> polar_of; // variant -> its polar body
    for (const Derived &d : ds) {
        EmitStats st;
        std::string rsg, pol;
        files.emplace_back("ssi_gen_" + d.v.name + ".c",
                           emit_variant(d, st, shared_rsg, rsg, pol));
        rsg_of[d.v.name] = rsg;
        polar_of[d.v.name] = pol;
        per.emplace_back(d.v.name, st);
    }
    {
        EmitStats st;
        files.emplace_back("ssi_gen_duffing.c", emit_duffing(duff, st));
        per.emplace_back("duffing (test model)", st);
    }
    for (auto &p : per) { total.before += p.second.before; total.after += p.second.after; }

    std::ostringstream h;
    h << kBanner << "#ifndef SSI_GEN_H\n#define SSI_GEN_H\n\n" << preamble << "\n"
      << "/* Operation counts of the generated bodies (add + mul + div + call),\n"
         " * as expression trees before CSE and as emitted after CSE:\n";
    for (auto &p : per) {
        char line[160];
        std::snprintf(line, sizeof line, " *   %-20s %8ld -> %6ld\n", p.first.c_str(),
                      p.second.before.total(), p.second.after.total());
        h << line;
    }
    {
        char line[160];
        std::snprintf(line, sizeof line, " *   %-20s %8ld -> %6ld\n */\n\n", "total",
                      total.before.total(), total.after.total());
        h << line;
    }
    h << "#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n"
      << "extern const char *const ssi_building_z_names[4];\n"
      << "extern const char *const ssi_building_param_names[SSI_NP];\n"
      << "/* out = (C/A, S/A, d(C/A)/dQ, d(S/A)/dQ) of the bilinear element at Q = A^2. */\n"
      << "void ssi_gen_df(ssi_real Q, ssi_real alpha, ssi_real *out);\n\n";
    for (const Derived &d : ds) {
        const std::string v = d.v.name;
        h << "/* " << v << ": " << d.v.description << " */\n"
          << "void ssi_" << v << "_sigma(ssi_real omega, const ssi_real *p, ssi_real *sigma,\n"
          << "    ssi_real *dsigma);\n"
          << "void ssi_" << v << "_residual(ssi_real omega, const ssi_real *z, const ssi_real *p,\n"
          << "    ssi_real *F, ssi_real *J, ssi_real *dFdomega);\n"
          ;
        if (rsg_of[v] == "ssi_" + v + "_residual_sg")
            h << "void ssi_" << v << "_residual_sg(ssi_real omega, const ssi_real *sg,\n"
              << "    const ssi_real *dsg, const ssi_real *z, const ssi_real *p, ssi_real *F,\n"
              << "    ssi_real *J, ssi_real *dFdomega);\n";
        if (polar_of[v] == "ssi_" + v + "_residual_polar_sg")
            h << "void ssi_" << v << "_residual_polar_sg(ssi_real omega, const ssi_real *sg,\n"
              << "    const ssi_real *y, const ssi_real *p, ssi_real *F);\n";
        h
          << "void ssi_" << v << "_residual_polar(ssi_real omega, const ssi_real *y,\n"
          << "    const ssi_real *p, ssi_real *F);\n"
          << "void ssi_" << v << "_td_rhs(const ssi_real *x, ssi_real ug_acc, const ssi_real *f,\n"
          << "    const ssi_real *p, ssi_real *dxdt);\n"
          << "void ssi_" << v << "_td_jac(const ssi_real *p, ssi_real *dfdx, ssi_real *dfdf,\n"
          << "    ssi_real *ddelta);\n"
          << "void ssi_" << v << "_td_delta(const ssi_real *x, const ssi_real *p, ssi_real *delta,\n"
          << "    ssi_real *gam);\n"
          << "extern const ssi_model ssi_model_" << v << ";\n\n";
    }
    h << "/* Test model (not a building; not in ssi_models[]): Duffing oscillator\n"
         " * x'' + 2 zeta x' + x + gamma x^3 = F cos(Omega t), first-harmonic balance. */\n"
      << "enum ssi_duffing_param { SSI_DUFFING_ZETA, SSI_DUFFING_GAMMA, SSI_DUFFING_F, SSI_DUFFING_NP };\n"
      << "void ssi_duffing_residual(ssi_real omega, const ssi_real *z, const ssi_real *p,\n"
      << "    ssi_real *F, ssi_real *J, ssi_real *dFdomega);\n"
      << "extern const ssi_model ssi_model_duffing;\n\n";
    h << "/* Every registered building model, in declaration order. */\n"
      << "extern const ssi_model *const ssi_models[];\n"
      << "extern const int ssi_model_count;\n\n"
      << "#ifdef __cplusplus\n}\n#endif\n#endif\n";
    files.emplace(files.begin(), "ssi_gen.h", h.str());

    std::ostringstream r;
    r << kBanner << "/* Registry of the model variants declared in derive/model.cpp. */\n"
      << "#include \"ssi_gen.h\"\n\nconst ssi_model *const ssi_models[] = {\n";
    for (const Derived &d : ds) r << "    &ssi_model_" << d.v.name << ",\n";
    r << "};\n\nconst int ssi_model_count = " << ds.size() << ";\n";
    files.emplace_back("ssi_gen_registry.c", r.str());

    // LaTeX of sigma, for docs/derivation.md.
    std::ostringstream md;
    md << "<!-- DO NOT EDIT. Generated by ssi-derive from derive/model.cpp. -->\n"
       << "# sigma_1 ... sigma_4 as derived\n\n"
       << "Closed forms produced by ssi-derive from the elimination of u_b, phi and\n"
       << "theta_0 (see docs/derivation.md). Units: M_1 = 1, w_x = 1, R = 1, so the\n"
       << "stiffnesses are in units of M_1 w_x^2 (times R^2 for rocking and torsion),\n"
       << "the dashpots in M_1 w_x (times R^2), J_1 and I_1 in M_1 R^2 and h_1 in R.\n\n";
    for (const Derived &d : ds) {
        md << "## Variant `" << d.v.name << "`\n\n" << d.v.description << ".\n\n";
        for (int k = 0; k < 4; ++k) {
            ex n = numer(d.sigma[k]), de = denom(d.sigma[k]);
            md << "$$\\sigma_" << k + 1 << " = ";
            if (d.sigma[k].is_zero())
                md << "0";
            else
                md << "\\frac{" << latex(collect(expand(n), syms().Omega)) << "}{"
                   << latex(collect(expand(de), syms().Omega)) << "}";
            md << "$$\n\n";
        }
    }
    md << "## Operation counts (add + mul + div + call)\n\n"
       << "| block | before CSE | after CSE |\n|---|---:|---:|\n";
    for (auto &p : per)
        md << "| " << p.first << " | " << p.second.before.total() << " | "
           << p.second.after.total() << " |\n";
    md << "| total | " << total.before.total() << " | " << total.after.total() << " |\n";
    files.emplace_back("sigma.md", md.str());

    for (auto &f : files) write_file(dir + "/" + f.first, f.second);
    return total;
}

std::string read_text(const std::string &path);
std::string read_text(const std::string &path) { return read_file(path); }

} // namespace ssi
