// The C99 printer and the CSE'd function-body writer shared by the
// emitters (emit.cpp for the built-in variants, emit_model.cpp for declared
// models), and byte-exact file reading and writing.
#ifndef SSI_CWRITER_H
#define SSI_CWRITER_H

#include "ssi_derive.h"

#include <cstdio>
#include <fstream>
#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

namespace ssi {

using namespace GiNaC;

using Names = std::map<ex, std::string, ex_is_less>;

inline std::string literal(const numeric &n) {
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

inline void collect_symbols(const ex &e, std::set<ex, ex_is_less> &out) {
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

inline void write_file(const std::string &path, const std::string &text) {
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


} // namespace ssi

#endif
