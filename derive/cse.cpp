// Common-subexpression elimination on GiNaC trees (GiNaC has none) and the
// operation counts recorded in the generated banner.
#include "ssi_derive.h"

#include <algorithm>
#include <functional>
#include <sstream>

using namespace GiNaC;

namespace ssi {

static bool atomic(const ex &e) {
    return is_a<symbol>(e) || is_a<numeric>(e) || is_a<constant>(e);
}

// Cost of one node as the emitter prints it (emit.cpp): n-ary sums and
// products, integer powers by repeated multiplication, 1/x as a division,
// x^(1/2) as sqrt, functions as calls.
OpCount count_ops(const ex &e) {
    OpCount c;
    if (atomic(e)) return c;
    if (is_a<add>(e)) {
        c.add += static_cast<long>(e.nops()) - 1;
    } else if (is_a<mul>(e)) {
        long num = 0, den = 0;
        for (size_t i = 0; i < e.nops(); ++i) {
            const ex &f = e.op(i);
            if (is_a<numeric>(f) && (f.is_equal(-1) || f.is_equal(1))) continue;
            if (is_a<power>(f) && is_a<numeric>(f.op(1))
                && ex_to<numeric>(f.op(1)).is_negative())
                ++den;
            else
                ++num;
        }
        c.mul += (num > 0 ? num - 1 : 0) + (den > 1 ? den - 1 : 0);
        c.div += den > 0 ? 1 : 0;
        // a lone denominator factor prints as its positive power
        for (size_t i = 0; i < e.nops(); ++i) {
            const ex &f = e.op(i);
            if (is_a<power>(f) && is_a<numeric>(f.op(1))
                && ex_to<numeric>(f.op(1)).is_negative()) {
                c += count_ops(pow(f.op(0), -f.op(1)));
                continue;
            }
            c += count_ops(f);
        }
        return c;
    } else if (is_a<power>(e)) {
        const ex &x = e.op(1);
        if (is_a<numeric>(x) && ex_to<numeric>(x).is_integer()) {
            long n = ex_to<numeric>(x).to_long();
            if (n < 0) { c.div += 1; n = -n; }
            c.mul += n - 1;
        } else if (is_a<numeric>(x) && ex_to<numeric>(x).denom().is_equal(2)) {
            long n = ex_to<numeric>(x).numer().to_long();
            c.call += 1;   // sqrt
            if (n < 0) { c.div += 1; n = -n; }
            c.mul += (n - 1) / 2;
        } else {
            c.call += 1;   // pow()
        }
        c += count_ops(e.op(0));
        return c;
    } else if (is_a<function>(e)) {
        c.call += 1;
    }
    for (size_t i = 0; i < e.nops(); ++i) c += count_ops(e.op(i));
    return c;
}

ex conj_real(const ex &e) {
    if (is_a<numeric>(e)) return ex_to<numeric>(e).conjugate();
    if (is_a<symbol>(e) || is_a<constant>(e) || is_a<function>(e)) return e;
    struct Fn : map_function {
        ex operator()(const ex &x) override { return conj_real(x); }
    } fn;
    return e.map(fn);
}

ex re_part(const ex &e) { return expand((e + conj_real(e)) / 2); }
ex im_part(const ex &e) { return expand((e - conj_real(e)) / (2 * I)); }

std::string canon_key(const ex &e) {
    static std::map<ex, std::string, ex_is_less> memo;
    auto it = memo.find(e);
    if (it != memo.end()) return it->second;
    std::string k;
    if (is_a<symbol>(e)) {
        k = "s:" + ex_to<symbol>(e).get_name();
    } else if (is_a<numeric>(e) || is_a<constant>(e)) {
        std::ostringstream os;
        os << e;
        k = "n:" + os.str();
    } else {
        std::vector<std::string> ch;
        for (size_t i = 0; i < e.nops(); ++i) ch.push_back(canon_key(e.op(i)));
        std::string head;
        if (is_a<add>(e)) { head = "+"; std::sort(ch.begin(), ch.end()); }
        else if (is_a<mul>(e)) { head = "*"; std::sort(ch.begin(), ch.end()); }
        else if (is_a<power>(e)) head = "^";
        else if (is_a<function>(e)) head = "f:" + ex_to<function>(e).get_name();
        else if (is_a<lst>(e)) head = "lst";
        else {
            std::ostringstream os;
            os << e;
            head = "?" + os.str();
        }
        k = head + "(";
        for (size_t i = 0; i < ch.size(); ++i) k += (i ? "," : "") + ch[i];
        k += ")";
    }
    memo.emplace(e, k);
    return k;
}

std::pair<ex, ex> canon_rational(const ex &e) {
    ex nd = e.numer_denom();
    ex N = expand(nd.op(0)), D = expand(nd.op(1));
    // leading term of D by key, and its numeric coefficient
    ex lead = D;
    if (is_a<add>(D)) {
        std::string best;
        for (size_t i = 0; i < D.nops(); ++i) {
            std::string k = canon_key(D.op(i) / D.op(i).integer_content());
            if (i == 0 || k < best) { best = k; lead = D.op(i); }
        }
    }
    ex coef = 1;
    if (is_a<numeric>(lead)) coef = lead;
    else if (is_a<mul>(lead))
        for (size_t i = 0; i < lead.nops(); ++i)
            if (is_a<numeric>(lead.op(i))) coef = lead.op(i);
    if (coef.is_zero()) coef = 1;
    return {expand(N / coef), expand(D / coef)};
}

namespace {
using Counts = std::map<ex, int, ex_is_less>;

void count_uses(const ex &e, Counts &n) {
    if (atomic(e)) return;
    if (++n[e] > 1) return;   // children counted once per distinct parent
    for (size_t i = 0; i < e.nops(); ++i) count_uses(e.op(i), n);
}

// A node worth a temporary: anything that is not atomic and not the mere
// negation or numeric multiple of an atom.
bool worth(const ex &e) {
    if (atomic(e)) return false;
    if (is_a<mul>(e) && e.nops() == 2
        && (is_a<numeric>(e.op(0)) || is_a<numeric>(e.op(1)))
        && (atomic(e.op(0)) && atomic(e.op(1))))
        return false;
    return true;
}
} // namespace

std::vector<ex> Cse::run(const std::vector<ex> &outputs,
                         std::vector<std::pair<ex, ex>> &new_temps, bool persist) {
    Counts uses;
    for (const ex &o : outputs) count_uses(o, uses);

    // Post-order rewrite: a node used twice or more (or already a
    // temporary from an earlier block) becomes a temporary.  Children are
    // visited in canon_key order so temporaries are numbered the same way
    // whatever GiNaC's internal term order is.
    std::map<ex, ex, ex_is_less> memo;
    std::function<ex(const ex &)> rewrite = [&](const ex &e) -> ex {
        if (atomic(e)) return e;
        auto d = done_.find(e);
        if (d != done_.end()) return d->second;
        auto mm = memo.find(e);
        if (mm != memo.end()) return mm->second;
        ex r = e;
        if (e.nops() > 0) {
            std::vector<std::pair<std::string, size_t>> order;
            for (size_t i = 0; i < e.nops(); ++i) order.emplace_back(canon_key(e.op(i)), i);
            std::sort(order.begin(), order.end());
            for (auto &o : order) rewrite(e.op(o.second));
            struct Fn : map_function {
                std::function<ex(const ex &)> *f;
                ex operator()(const ex &c) override { return (*f)(c); }
            } fn;
            fn.f = &rewrite;
            r = e.map(fn);
        }
        auto u = uses.find(e);
        if (u != uses.end() && u->second > 1 && worth(e)) {
            symbol t(prefix_ + std::to_string(next_++));
            new_temps.emplace_back(t, r);
            done_.emplace(e, t);
            return t;
        }
        memo.emplace(e, r);
        return r;
    };
    std::vector<ex> out;
    out.reserve(outputs.size());
    for (const ex &o : outputs) out.push_back(rewrite(o));
    if (!persist)   // temporaries of a conditional block are out of scope later
        for (auto it = done_.begin(); it != done_.end();) {
            bool mine = false;
            for (const auto &t : new_temps) mine |= it->second.is_equal(t.first);
            it = mine ? done_.erase(it) : std::next(it);
        }
    return out;
}

} // namespace ssi
