// Impact of each erratum on the spectra (audit_internal.h): the derived and
// printed forms compiled into flat double programs, the foundation chain of
// (28), and a 300-point Newton sweep of the averaged equations (24).
#include "audit_internal.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>

using namespace GiNaC;

namespace ssi {
namespace audit_detail {

namespace {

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

} // namespace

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
        for (auto &r : rs) if (r.desc == byl.at(l)->reading) return to_ex(r.node, ctx);
        return to_ex(rs[0].node, ctx);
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
    // One verdict; any failure (a printed form the solver cannot evaluate)
    // is reported as the impact, never thrown on.
    auto one = [&](Verdict &v) {
        const std::string &l = v.label;
        bool wrong = v.status == "differs";
        if (!wrong) {
            v.used_by_solver = false;
            v.impact_reason = v.status == "unparsed" ? "not solved: the transcription does not parse"
                            : "no numeric impact (" + std::string(v.status == "equivalent" ? "equivalent" : "equivalent after the reading") + ")";
            return;
        }
        bool algebra_ok = v.detector == "dimension";
        if (algebra_ok) {
            v.impact_reason = "no numeric impact in the solver's units M1 = w_x = 1 (K1 = 1), where the dimensional slip vanishes; wrong in any other units";
            return;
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
        if (!used) return;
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
    };
    for (Verdict &v : vs) {
        try {
            one(v);
        } catch (const std::exception &e) {
            v.used_by_solver = false;
            v.impact.clear();
            v.impact_reason = std::string("not solved: ") + one_line(e.what());
        }
    }
}

// Notes on the describing function: continuity at A = 1 and the limits

} // namespace audit_detail
} // namespace ssi
