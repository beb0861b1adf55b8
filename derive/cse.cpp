// Common-subexpression elimination on GiNaC trees (GiNaC has none) and the
// operation counts recorded in the generated banner.
#include "ssi_derive.h"

#include <functional>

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
        } else if (x.is_equal(numeric(1, 2)) || x.is_equal(numeric(-1, 2))) {
            c.call += 1;
            if (x.is_equal(numeric(-1, 2))) c.div += 1;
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
    // temporary from an earlier block) becomes a temporary.
    std::function<ex(const ex &)> rewrite = [&](const ex &e) -> ex {
        if (atomic(e)) return e;
        auto d = done_.find(e);
        if (d != done_.end()) return d->second;
        ex r = e;
        if (e.nops() > 0) {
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
