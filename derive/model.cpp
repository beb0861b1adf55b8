// The model, declared once: eqs. (1)-(7) of the paper in the time domain,
// and everything derived from it — the frequency-domain elimination of the
// foundation DOFs (u_b, phi, theta_0), sigma_1..4 in the sense of eqs.
// (9)-(10), the bilinear describing function from the hysteresis loop,
// the averaged equations in Cartesian and polar (24a-d) form, and their
// derivatives.  Nothing here is a typed-in result of the paper.
#include "ssi_derive.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

using namespace GiNaC;

namespace ssi {

// ---- opaque functions ------------------------------------------------------
static ex real_self(const ex &x, const ex &) { (void)x; return 0; }
static ex df_c_d(const ex &q, const ex &a, unsigned k) {
    if (k != 0) throw std::logic_error("df_c: no derivative in alpha");
    return df_dc(q, a);
}
static ex df_s_d(const ex &q, const ex &a, unsigned k) {
    if (k != 0) throw std::logic_error("df_s: no derivative in alpha");
    return df_ds(q, a);
}
static ex no_deriv2(const ex &, const ex &, unsigned) {
    throw std::logic_error("second derivative of the describing function requested");
}
static ex df_c_conj(const ex &q, const ex &a) { return df_c(q, a).hold(); }
static ex df_s_conj(const ex &q, const ex &a) { return df_s(q, a).hold(); }
static ex df_dc_conj(const ex &q, const ex &a) { return df_dc(q, a).hold(); }
static ex df_ds_conj(const ex &q, const ex &a) { return df_ds(q, a).hold(); }
static ex df_c_re(const ex &q, const ex &a) { return df_c(q, a).hold(); }
static ex df_s_re(const ex &q, const ex &a) { return df_s(q, a).hold(); }
static ex df_dc_re(const ex &q, const ex &a) { return df_dc(q, a).hold(); }
static ex df_ds_re(const ex &q, const ex &a) { return df_ds(q, a).hold(); }

REGISTER_FUNCTION(df_c, derivative_func(df_c_d).conjugate_func(df_c_conj)
                            .real_part_func(df_c_re).imag_part_func(real_self))
REGISTER_FUNCTION(df_s, derivative_func(df_s_d).conjugate_func(df_s_conj)
                            .real_part_func(df_s_re).imag_part_func(real_self))
REGISTER_FUNCTION(df_dc, derivative_func(no_deriv2).conjugate_func(df_dc_conj)
                             .real_part_func(df_dc_re).imag_part_func(real_self))
REGISTER_FUNCTION(df_ds, derivative_func(no_deriv2).conjugate_func(df_ds_conj)
                             .real_part_func(df_ds_re).imag_part_func(real_self))

static ex real_self1(const ex &) { return 0; }
#define SSI_SIG(n)                                                            \
    static ex sig##n##_d(const ex &w, unsigned) { return dsig##n(w); }       \
    static ex sig##n##_self(const ex &w) { return sig##n(w).hold(); }        \
    static ex dsig##n##_self(const ex &w) { return dsig##n(w).hold(); }      \
    static ex dsig##n##_d(const ex &, unsigned) {                            \
        throw std::logic_error("second derivative of sigma requested");      \
    }                                                                         \
    REGISTER_FUNCTION(sig##n, derivative_func(sig##n##_d)                    \
                                  .conjugate_func(sig##n##_self)             \
                                  .real_part_func(sig##n##_self)             \
                                  .imag_part_func(real_self1))               \
    REGISTER_FUNCTION(dsig##n, derivative_func(dsig##n##_d)                  \
                                   .conjugate_func(dsig##n##_self)           \
                                   .real_part_func(dsig##n##_self)           \
                                   .imag_part_func(real_self1))
SSI_SIG(1)
SSI_SIG(2)
SSI_SIG(3)
SSI_SIG(4)
#undef SSI_SIG

// ---- symbols ---------------------------------------------------------------
Symbols::Symbols()
    : Omega("Omega", "\\Omega"), h1("h1", "h_1"), J1("J1", "J_1"),
      I1("I1", "I_1"), Kv("Kv", "K_v"), Cv("Cv", "C_v"),
      Kphi("Kphi", "K_\\phi"), Cphi("Cphi", "C_\\phi"),
      Ktheta("Ktheta", "K_\\theta"), Ctheta("Ctheta", "C_\\theta"),
      zeta_x("zeta_x", "\\zeta_x"), zeta_theta("zeta_theta", "\\zeta_\\theta"),
      Omega_theta("Omega_theta", "\\Omega_\\theta"), eta("eta", "\\eta"),
      alpha("alpha", "\\alpha"), Ga("Ga", "G_a"), M1("M1", "M_1"),
      w_x("w_x", "w_x"), omega("omega", "\\omega"),
      delta_y("delta_y", "\\delta_y"), k1x("k1x", "k_{1x}"),
      k2x("k2x", "k_{2x}"), C1("C1", "C_1"), Cthp("Cthp", "C'_\\theta"),
      pe("p", "p"), ug_hat("ug_hat", "\\hat u_g"),
      z{symbol("z0"), symbol("z1"), symbol("z2"), symbol("z3")},
      A1("A1", "A_1"), Phi1("Phi1", "\\Phi_1"), A2("A2", "A_2"),
      Phi2("Phi2", "\\Phi_2"), Q3("Q3", "A_3^2"), Q4("Q4", "A_4^2"),
      A3("A3", "A_3"), Phi3("Phi3", "\\Phi_3"), A4("A4", "A_4"), Phi4("Phi4", "\\Phi_4"),
      x{symbol("x0"), symbol("x1"), symbol("x2"), symbol("x3"),
        symbol("x4"), symbol("x5"), symbol("x6"), symbol("x7")},
      ug_acc("ug_acc"), f1("f1"), f2("f2"), d_zeta("zeta"), d_gamma("gamma"),
      d_F("F") {}

std::vector<std::pair<ex, std::string>> Symbols::params() const {
    return {{h1, "SSI_P_H1"},         {J1, "SSI_P_J1"},
            {I1, "SSI_P_I1"},         {Kv, "SSI_P_KV"},
            {Cv, "SSI_P_CV"},         {Kphi, "SSI_P_KPHI"},
            {Cphi, "SSI_P_CPHI"},     {Ktheta, "SSI_P_KTHETA"},
            {Ctheta, "SSI_P_CTHETA"}, {zeta_x, "SSI_P_ZETA_X"},
            {zeta_theta, "SSI_P_ZETA_THETA"},
            {Omega_theta, "SSI_P_OMEGA_THETA"},
            {eta, "SSI_P_ETA"},       {alpha, "SSI_P_ALPHA"},
            {Ga, "SSI_P_GA"}};
}

const Symbols &syms() {
    static const Symbols s;
    return s;
}

const std::vector<Variant> &variants() {
    static const std::vector<Variant> v = {
        {"paper", "eq. (2) without the floor's rotary inertia I1, as the Appendix assumes", true, false},
        {"rotary", "eq. (2) with the floor's rotary inertia I1", true, true},
        {"rigid", "rigid base: no soil-structure interaction (sigma = 0)", false, false},
    };
    return v;
}

// ---- time-domain signals ---------------------------------------------------
// A DOF is a symbol per derivative order; D() differentiates an expression
// that is linear in the DOFs by shifting each symbol to the next order.
namespace {
struct Dof {
    std::string name;
    symbol d[3];
    symbol amp;  // complex first-harmonic amplitude
    explicit Dof(const std::string &n)
        : name(n), d{symbol(n), symbol(n + "_t"), symbol(n + "_tt")},
          amp(n + "_hat") {}
};

struct TimeModel {
    Dof ub{"u_b"}, phi{"phi"}, th0{"theta_0"}, u1{"u_1"}, th{"theta"}, ug{"u_g"};
    symbol R1x{"R1x"}, R2x{"R2x"};   // hysteretic forces, eq. (6): symbols
    std::vector<Dof *> all() { return {&ub, &phi, &th0, &u1, &th, &ug}; }

    ex D(const ex &e) {
        ex r = 0;
        for (Dof *q : all()) {
            if (e.has(q->d[2]))
                throw std::logic_error("D: third derivative of " + q->name);
            r += e.diff(q->d[0]) * q->d[1] + e.diff(q->d[1]) * q->d[2];
        }
        return r;
    }
    ex D2(const ex &e) { return D(D(e)); }
};
} // namespace

// ---- helpers ---------------------------------------------------------------
static ex re(const ex &e) { return re_part(e); }
static ex im(const ex &e) { return im_part(e); }

static void require_zero(const ex &e, const std::string &what) {
    if (!normal(e).is_zero())
        throw std::logic_error("derivation check failed: " + what);
}

// ---- the describing function -----------------------------------------------
// One half cycle psi in [0, pi] of x = A cos psi on the bilinear loop with
// unit yield displacement and force, slopes 1 and alpha (Figure 3):
// elastic unloading from the tip, then the lower yield branch.  The
// first-harmonic components follow by integrating f cos psi and f sin psi;
// the other half cycle doubles them by odd symmetry f(psi + pi) = -f(psi).
static ex antiderivative(const ex &integrand, const symbol &psi) {
    // integrand: polynomial of degree <= 2 in cos psi, sin psi.
    symbol c("c"), s("s");
    ex p = expand(integrand.subs(lst{cos(psi) == c, sin(psi) == s}));
    if (p.has(psi)) throw std::logic_error("antiderivative: psi outside trig");
    // Table of antiderivatives of the monomials, each checked below.
    const std::vector<std::pair<ex, ex>> table = {
        {1, psi},
        {c, sin(psi)},
        {s, -cos(psi)},
        {c * c, psi / 2 + sin(psi) * cos(psi) / 2},
        {c * s, pow(sin(psi), 2) / 2},
        {s * s, psi / 2 - sin(psi) * cos(psi) / 2},
    };
    ex r = 0, rest = p;
    for (const auto &t : table) {
        ex mono = t.first;
        ex coef;
        if (is_a<numeric>(mono)) {
            coef = p.subs(lst{c == 0, s == 0});
        } else {
            int dc = mono.degree(c), ds = mono.degree(s);
            coef = p.coeff(c, dc).coeff(s, ds);
            if (dc == 0) coef = coef.subs(c == 0);
            if (ds == 0) coef = coef.subs(s == 0);
        }
        r += coef * t.second;
        rest -= coef * mono;
        // d/dpsi of the entry equals the monomial (checked numerically
        // because GiNaC does not apply sin^2 + cos^2 = 1).
        ex check = t.second.diff(psi) - mono.subs(lst{c == cos(psi), s == sin(psi)});
        for (double x : {0.3, 1.1, 2.9}) {
            ex v = evalf(check.subs(psi == x));
            if (abs(ex_to<numeric>(v)).to_double() > 1e-14)
                throw std::logic_error("antiderivative table entry wrong");
        }
    }
    if (!expand(rest).is_zero())
        throw std::logic_error("antiderivative: integrand has degree > 2");
    return r;
}

static ex definite(const ex &F, const symbol &psi, const ex &a, const ex &b) {
    return F.subs(psi == b) - F.subs(psi == a);
}

static DescribingFunction build_df() {
    const Symbols &S = syms();
    DescribingFunction r{symbol("w"), 0, 0, 0, 0};
    symbol A("A"), psi("psi"), th("thstar"), ct("cos_thstar"), st("sin_thstar");
    ex al = S.alpha;
    ex x = A * cos(psi);
    ex ftip = 1 + al * (A - 1);                 // on the skeleton at x = A
    ex f_unload = ftip - (A - x);               // slope 1 back from the tip
    ex f_lower = -1 + al * (x + 1);             // lower yield branch
    // theta*: where unloading meets the lower branch (continuity of f).
    ex sol = lsolve(f_unload.subs(cos(psi) == ct) == f_lower.subs(cos(psi) == ct), ct);
    // sol = (A - 2)/A, the printed theta* = acos[(A - 2)/A] of (25).
    ex C = 0, S_ = 0;
    for (int k = 0; k < 2; ++k) {
        ex weight = k == 0 ? cos(psi) : sin(psi);
        ex Fu = antiderivative(expand(f_unload * weight), psi);
        ex Fl = antiderivative(expand(f_lower * weight), psi);
        ex I = definite(Fu, psi, 0, th) + definite(Fl, psi, th, Pi);
        I = I.subs(lst{cos(th) == ct, sin(th) == st});
        (k == 0 ? C : S_) = 2 * I / Pi;   // (1/pi) * 2 half cycles
    }
    // Parametrise A > 1 by w = sqrt(A - 1) >= 0: cos theta* = (w^2-1)/(w^2+1),
    // sin theta* = 2w/(w^2+1) >= 0 (theta* in [0, pi]), theta* = 2 atan2(1, w).
    ex Aw = 1 + pow(r.w, 2);
    ex ctw = sol.subs(A == Aw);
    ex stw = 2 * r.w / Aw;
    require_zero(pow(stw, 2) + pow(ctw, 2) - 1, "sin^2 + cos^2 of theta*");
    require_zero(ctw - (Aw - 2) / Aw, "theta* from loop continuity");
    ex thw = 2 * atan2(1, r.w);
    auto to_w = [&](const ex &e) {
        return canon(normal(e.subs(lst{ct == ctw, st == stw}).subs(A == Aw)))
            .subs(th == thw);
    };
    r.c = to_w(C / A);
    r.s = to_w(S_ / A);
    // Q = A^2 = (1 + w^2)^2, dQ/dw = 4 w (1 + w^2).
    ex dQdw = 4 * r.w * Aw;
    r.dc_dQ = canon(r.c.diff(r.w) / dQdw);
    r.ds_dQ = canon(r.s.diff(r.w) / dQdw);
    // Limits: A -> 1 (w = 0) gives the elastic c = 1, s = 0; alpha = 1 is
    // linear everywhere.
    require_zero(r.c.subs(r.w == 0) - 1, "C(A)/A continuous at A = 1");
    require_zero(r.s.subs(r.w == 0), "S(A)/A continuous at A = 1");
    require_zero(r.c.subs(S.alpha == 1) - 1, "alpha = 1 is linear (C)");
    require_zero(r.s.subs(S.alpha == 1), "alpha = 1 is linear (S)");
    return r;
}

const DescribingFunction &describing_function() {
    static const DescribingFunction d = build_df();
    return d;
}


// ---- time domain -------------------------------------------------------------
// First-order form of eqs. (1)-(5) with no frequency-domain step, for the
// independent time-history check.  The floor DOFs are re-expressed through
// s = u_b + h1 phi + u1 (floor displacement relative to the ground) and
// theta_t = theta_0 + theta, so the massless base leaves first-order
// equations for u_b, theta_0 (and phi unless I1 is kept).  For each DOF the
// highest derivative present is an unknown; the rest are states.
static void derive_time_domain(const Variant &v, TimeModel &m,
                               const std::vector<ex> &feqs, const ex &eq4,
                               const ex &eq5, Derived &out) {
    const Symbols &S = syms();
    Dof s("s"), tht("theta_t");
    lst sub;
    for (int n = 0; n < 3; ++n) {
        ex fnd = v.foundation ? ex(m.ub.d[n] + S.h1 * m.phi.d[n]) : ex(0);
        ex fth = v.foundation ? ex(m.th0.d[n]) : ex(0);
        sub.append(m.u1.d[n] == s.d[n] - fnd);
        sub.append(m.th.d[n] == tht.d[n] - fth);
    }
    std::vector<ex> eqs;
    for (const ex &e : feqs) eqs.push_back(expand(e.subs(sub)));
    eqs.push_back(expand(eq4.subs(sub)));
    eqs.push_back(expand(eq5.subs(sub)));
    std::vector<Dof *> dofs = {&s};
    if (v.foundation) { dofs.push_back(&m.ub); dofs.push_back(&m.phi); }
    dofs.push_back(&tht);
    if (v.foundation) dofs.push_back(&m.th0);

    lst unknowns;
    std::vector<ex> state;            // symbols of the state, in order
    std::vector<ex> rate;             // d/dtau of each state (symbol)
    int k = 0;
    for (Dof *q : dofs) {
        int order = 0;
        for (const ex &e : eqs)
            for (int n = 0; n < 3; ++n)
                if (e.has(q->d[n])) order = std::max(order, n);
        if (order == 0) throw std::logic_error("time domain: DOF without dynamics: " + q->name);
        for (int n = 0; n < order; ++n) {
            state.push_back(q->d[n]);
            rate.push_back(q->d[n + 1]);
            out.x_names.push_back(n == 0 ? q->name : q->name + "_t");
            ++k;
        }
        unknowns.append(q->d[order]);
    }
    if (k > 8) throw std::logic_error("time domain: state larger than SSI_NY_MAX");
    lst eql;
    for (const ex &e : eqs) eql.append(e == 0);
    ex sol = lsolve(eql, unknowns);
    if (sol.nops() != unknowns.nops())
        throw std::logic_error("time domain: singular mass-damping system");

    // Nondimensional: M1 = w_x = delta_y = 1, tau = t; element forces
    // R_ix = k_ix f_i (eq. (6)); p = Omega_theta sqrt(J1) (eq. (17)).
    lst nd{S.M1 == 1, S.w_x == 1, S.delta_y == 1,
           S.k1x == 1 / (2 + S.eta), S.k2x == (1 + S.eta) / (2 + S.eta),
           S.C1 == 2 * S.zeta_x, S.Cthp == 2 * S.zeta_theta * S.J1 * S.Omega_theta,
           S.pe == S.Omega_theta * sqrt(S.J1)};
    lst forces{m.R1x == S.k1x * S.f1, m.R2x == S.k2x * S.f2, m.ug.d[2] == S.ug_acc};
    lst tox;
    for (size_t i = 0; i < state.size(); ++i) tox.append(state[i] == S.x[i]);
    auto finish = [&](const ex &e) {
        return canon(e.subs(forces).subs(nd).subs(tox));
    };
    lst sl = ex_to<lst>(sol);
    for (size_t i = 0; i < state.size(); ++i) {
        ex r = rate[i];
        for (size_t j = 0; j < sl.nops(); ++j)
            if (sl.op(j).lhs().is_equal(r)) r = sl.op(j).rhs();
        out.rhs.push_back(finish(r));
        for (int j = 0; j < 3; ++j)
            for (Dof *q : dofs)
                if (out.rhs.back().has(q->d[j]))
                    throw std::logic_error("time domain: rhs not closed in the state");
    }
    // eq. (7) and eq. (14): delta_{1,2} = u1 +/- p theta, Gamma_theta = p theta.
    ex u1 = ex(m.u1.d[0]).subs(sub), th = ex(m.th.d[0]).subs(sub);
    out.delta[0] = finish(u1 + S.pe * th);
    out.delta[1] = finish(u1 - S.pe * th);
    out.gam[0] = finish(u1);
    out.gam[1] = finish(S.pe * th);
}

// ---- Duffing -----------------------------------------------------------------
// First harmonic of x^3 by expanding x = (X e + conj(X)/e)/2 in e = e^{i psi}
// and keeping twice the e^1 coefficient; D -> i Omega on the linear part.
DerivedDuffing derive_duffing() {
    const Symbols &S = syms();
    DerivedDuffing d;
    symbol X("X"), Xb("Xbar"), e("e");
    ex x = (X * e + Xb / e) / 2;
    ex h3 = 2 * expand(pow(x, 3)).coeff(e, 1);
    const ex W = S.Omega;
    ex E = (-pow(W, 2) + 2 * I * S.d_zeta * W + 1) * X + S.d_gamma * h3 - S.d_F;
    ex Ez = expand(E.subs(lst{X == S.z[0] + I * S.z[1], Xb == S.z[0] - I * S.z[1]}));
    d.F[0] = re(Ez);
    d.F[1] = im(Ez);
    for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) d.J[2 * i + j] = d.F[i].diff(S.z[j]);
        d.dF[i] = d.F[i].diff(S.Omega);
    }
    return d;
}

// ---- the building ----------------------------------------------------------
Derived derive_variant(const Variant &v) {
    const Symbols &S = syms();
    TimeModel m;
    Derived out;
    out.v = v;

    const ex ub = v.foundation ? ex(m.ub.d[0]) : ex(0);
    const ex phi = v.foundation ? ex(m.phi.d[0]) : ex(0);
    const ex th0 = v.foundation ? ex(m.th0.d[0]) : ex(0);
    const ex I1 = v.rotary ? ex(S.I1) : ex(0);

    // Declaration, eqs. (1)-(7).  u_t and theta_t are the total floor
    // displacement and twist; the printed slips (u_i for u_t in (2),
    // theta_1 for theta_t in (3)) are written as the physics says.
    const ex u_t = m.ug.d[0] + ub + S.h1 * phi + m.u1.d[0];
    const ex th_t = th0 + m.th.d[0];
    std::vector<ex> foundation_eqs;
    std::vector<ex> foundation_amps;
    if (v.foundation) {
        foundation_eqs = {
            S.M1 * m.D2(u_t) + S.Cv * m.D(ub) + S.Kv * ub,                       // (1)
            I1 * m.D2(phi) + S.M1 * S.h1 * m.D2(u_t) + S.Cphi * m.D(phi)
                + S.Kphi * phi,                                                   // (2)
            S.J1 * m.D2(th_t) + S.Ctheta * m.D(th0) + S.Ktheta * th0,             // (3)
        };
        foundation_amps = {m.ub.amp, m.phi.amp, m.th0.amp};
    }
    const ex eq4 = S.M1 * m.D2(u_t) + S.C1 * m.D(m.u1.d[0]) + m.R1x + m.R2x;  // (4)
    const ex eq5 = S.J1 * m.D2(th_t) + S.Cthp * m.D(m.th.d[0])
                   + (m.R1x - m.R2x) * S.pe;                                 // (5)

    // Harmonic motion: q^(n) -> (i omega)^n q_hat.  R1x, R2x -> their
    // first-harmonic amplitudes.
    symbol R1h("R1_hat"), R2h("R2_hat");
    lst harm;
    for (Dof *q : m.all())
        for (int n = 0; n < 3; ++n)
            harm.append(q->d[n] == pow(I * S.omega, n) * q->amp);
    harm.append(m.R1x == R1h);
    harm.append(m.R2x == R2h);

    lst eqs, unknowns;
    for (size_t k = 0; k < foundation_eqs.size(); ++k) {
        eqs.append(expand(foundation_eqs[k].subs(harm)) == 0);
        unknowns.append(foundation_amps[k]);
    }
    ex E4 = eq4.subs(harm), E5 = eq5.subs(harm);
    // The same elimination once more with every entry of the foundation
    // matrix replaced by an opaque complex symbol ar + i ai: sigma built on
    // that form evaluates like Cramer's rule on the matrix (well conditioned),
    // where the fully expanded polynomial in Omega and the soil constants
    // loses up to ~1e-11 relative near the foundation's resonances.
    ex E4a = E4, E5a = E5;
    std::vector<std::pair<ex, ex>> adefs;   // entry symbol -> its value
    if (v.foundation) {
        ex sol = lsolve(eqs, unknowns);   // u_b, phi, theta_0 in u_1, theta, u_g
        E4 = E4.subs(ex_to<lst>(sol));
        E5 = E5.subs(ex_to<lst>(sol));
        lst eqs_a;
        for (size_t i = 0; i < eqs.nops(); ++i) {
            ex lhs = expand(eqs.op(i).lhs()), row = 0, rest = lhs;
            for (size_t j = 0; j < unknowns.nops(); ++j) {
                ex c = lhs.coeff(unknowns.op(j), 1);
                if (c.is_zero()) continue;
                std::string ij = std::to_string(i) + std::to_string(j);
                symbol ar("ar" + ij), ai("ai" + ij);
                adefs.emplace_back(ar, re_part(c));
                adefs.emplace_back(ai, im_part(c));
                row += (ar + I * ai) * unknowns.op(j);
                rest -= c * unknowns.op(j);
            }
            eqs_a.append(row + expand(rest) == 0);
        }
        ex sola = lsolve(eqs_a, unknowns);
        E4a = E4a.subs(ex_to<lst>(sola));
        E5a = E5a.subs(ex_to<lst>(sola));
    }

    // Nondimensional form (eqs. (11)-(20)): Gamma_x = u1/delta_y,
    // Gamma_theta = theta/theta_y with theta_y = delta_y/p; tau = w_x t so
    // omega = Omega w_x; u_g = -ug_hat/omega^2 for ground acceleration
    // ug_hat cos(omega t), ug_hat = G_a delta_y w_x^2; k1x + k2x = M1 w_x^2
    // and k2x = (1+eta) k1x; C1 = 2 zeta_x M1 w_x, C'_theta = 2 zeta_theta
    // J1 w_theta with w_theta = Omega_theta w_x; p = beta_2 r = Omega_theta
    // sqrt(J1/M1) (eq. (17), docs/model.md).
    symbol X("X"), TH("Theta");   // complex amplitudes of Gamma_x, Gamma_theta
    ex pe = S.Omega_theta * sqrt(S.J1 / S.M1);
    lst nd{m.u1.amp == S.delta_y * X, m.th.amp == S.delta_y * TH / S.pe,
           m.ug.amp == -S.ug_hat / pow(S.omega, 2)};
    lst nd2{S.k1x == S.M1 * pow(S.w_x, 2) / (2 + S.eta),
            S.k2x == (1 + S.eta) * S.M1 * pow(S.w_x, 2) / (2 + S.eta),
            S.C1 == 2 * S.zeta_x * S.M1 * S.w_x,
            S.Cthp == 2 * S.zeta_theta * S.J1 * S.Omega_theta * S.w_x,
            S.ug_hat == S.Ga * S.delta_y * pow(S.w_x, 2),
            S.omega == S.Omega * S.w_x};
    // Element forces: R_i = k_ix delta_y f_i, first harmonic of f_i is
    // N(A) delta_i/delta_y with N = c - i s (eqs. (6), (7), (18), (22)).
    symbol N3("N3"), N4("N4");
    ex D1 = X + TH, D2 = X - TH;
    lst rf{R1h == S.k1x * S.delta_y * N3 * D1, R2h == S.k2x * S.delta_y * N4 * D2};
    auto nondim = [&](const ex &e, const ex &scale) {
        ex r = e.subs(nd).subs(rf).subs(nd2).subs(S.pe == pe);
        r = r / scale.subs(nd2).subs(S.pe == pe);
        // No normal() over the whole equation: the element terms stay apart
        // from the foundation's common denominator.
        return r.subs(lst{S.M1 == 1, S.w_x == 1, S.delta_y == 1});
    };
    // eq. (4)/(M1 w_x^2 delta_y) and eq. (5) p/(J1 w_x^2 delta_y).
    ex E1 = nondim(E4, S.M1 * pow(S.w_x, 2) * S.delta_y);
    ex E2 = nondim(E5, S.J1 * pow(S.w_x, 2) * S.delta_y / S.pe);
    ex E1a = nondim(E4a, S.M1 * pow(S.w_x, 2) * S.delta_y);
    ex E2a = nondim(E5a, S.J1 * pow(S.w_x, 2) * S.delta_y / S.pe);
    lst adef;   // entry symbols in the nondimensional units
    for (const auto &d : adefs)
        adef.append(d.first == d.second.subs(nd2).subs(S.pe == pe)
                                   .subs(lst{S.M1 == 1, S.w_x == 1, S.delta_y == 1}));

    // Coefficients of the complex averaged equations.
    ex aX = normal(E1.diff(X).subs(lst{N3 == 0, N4 == 0}));
    ex aT = normal(E2.diff(TH).subs(lst{N3 == 0, N4 == 0}));
    ex ag = normal(E1.diff(S.Ga));
    const symbol &W = S.Omega;
    // Definitions of sigma, eqs. (9)-(10) / (19)-(20):
    //   X coefficient  = -W^2 + i W (2 zeta_x + W^2 sigma1) + W^2 sigma2,
    //   Theta coefficient = -W^2 + i W (2 zeta_theta Omega_theta + sigma3) + sigma4.
    // sigma2 + i Omega sigma1 = -H and sigma4 + i Omega sigma3 = K with
    // H, K the foundation parts of those coefficients.  Each is emitted as
    // a quotient of complex polynomials N/D evaluated through their real and
    // imaginary parts, so the generated code never forms the expanded |D|^2
    // polynomial (which loses digits to cancellation near the foundation's
    // resonances).
    ex H = normal(-(aX + pow(W, 2) - 2 * I * S.zeta_x * W) / pow(W, 2));
    ex K = normal(aT + pow(W, 2) - 2 * I * S.zeta_theta * S.Omega_theta * W);
    // The same on the matrix-entry form (see above); entries substituted
    // back below, unexpanded.
    ex aXa = normal(E1a.diff(X).subs(lst{N3 == 0, N4 == 0}));
    ex aTa = normal(E2a.diff(TH).subs(lst{N3 == 0, N4 == 0}));
    ex Ha = normal(-(aXa + pow(W, 2) - 2 * I * S.zeta_x * W) / pow(W, 2));
    ex Ka = normal(aTa + pow(W, 2) - 2 * I * S.zeta_theta * S.Omega_theta * W);
    auto parts = [&](const ex &q, ex &nr, ex &ni, ex &dr, ex &di) {
        auto nd = canon_rational(q);
        ex n = nd.first, dd = nd.second;
        nr = collect(re(n), W); ni = collect(im(n), W);
        dr = collect(re(dd), W); di = collect(im(dd), W);
    };
    ex Nr, Ni, Dr, Di, Mr, Mi, Er, Ei;
    parts(Ha, Nr, Ni, Dr, Di);
    parts(Ka, Mr, Mi, Er, Ei);
    for (ex *q : {&Nr, &Ni, &Dr, &Di, &Mr, &Mi, &Er, &Ei}) *q = q->subs(adef);
    out.sigma[1] = H.is_zero() ? ex(0) : -(Nr * Dr + Ni * Di) / (pow(Dr, 2) + pow(Di, 2));
    out.sigma[0] = H.is_zero() ? ex(0) : -(Ni * Dr - Nr * Di) / ((pow(Dr, 2) + pow(Di, 2)) * W);
    out.sigma[3] = K.is_zero() ? ex(0) : (Mr * Er + Mi * Ei) / (pow(Er, 2) + pow(Ei, 2));
    out.sigma[2] = K.is_zero() ? ex(0) : (Mi * Er - Mr * Ei) / ((pow(Er, 2) + pow(Ei, 2)) * W);
    // Exact checks at random rational points: the structured sigma equals
    // the one read off the fully eliminated equations.
    for (int trial = 0; trial < 4; ++trial) {
        lst pt;
        int q = 5;
        for (const auto &pr : S.params()) pt.append(pr.first == numeric(q++ * 3 + trial, 7 + trial));
        pt.append(W == numeric(3 + 2 * trial, 5));
        require_zero((out.sigma[1] + I * W * out.sigma[0] + H).subs(pt), "sigma1, sigma2 from H");
        require_zero((out.sigma[3] + I * W * out.sigma[2] - K).subs(pt), "sigma3, sigma4 from K");
    }
    for (int k = 0; k < 4; ++k) {
        if (out.sigma[k].has(S.zeta_x) || out.sigma[k].has(S.zeta_theta)
            || out.sigma[k].has(S.eta) || out.sigma[k].has(S.Ga))
            throw std::logic_error("sigma depends on structural parameters");
        if (!v.rotary && out.sigma[k].has(S.I1))
            throw std::logic_error("I1 left in a variant without it");
    }
    // d sigma/d Omega through the quotient rule in complex form,
    // Q' = (N' - Q D')/D, so no |D|^4 appears: the plain derivative of the
    // real quotient has one, which overflows in a float build.
    auto dquot = [&](const ex &nr, const ex &ni, const ex &dr, const ex &di,
                     const ex &qr, const ex &qi, ex &dqr, ex &dqi) {
        ex ddr = dr.diff(W), ddi = di.diff(W);
        ex a = nr.diff(W) - (qr * ddr - qi * ddi);
        ex b = ni.diff(W) - (qr * ddi + qi * ddr);
        ex den = pow(dr, 2) + pow(di, 2);
        dqr = (a * dr + b * di) / den;
        dqi = (b * dr - a * di) / den;
    };
    if (H.is_zero()) {
        out.dsigma[0] = out.dsigma[1] = 0;
    } else {
        ex Hr = -out.sigma[1], Hi = -W * out.sigma[0], dHr, dHi;
        dquot(Nr, Ni, Dr, Di, Hr, Hi, dHr, dHi);
        out.dsigma[1] = -dHr;
        out.dsigma[0] = -dHi / W + Hi / pow(W, 2);
    }
    if (K.is_zero()) {
        out.dsigma[2] = out.dsigma[3] = 0;
    } else {
        ex Kr = out.sigma[3], Ki = W * out.sigma[2], dKr, dKi;
        dquot(Mr, Mi, Er, Ei, Kr, Ki, dKr, dKi);
        out.dsigma[3] = dKr;
        out.dsigma[2] = dKi / W - Ki / pow(W, 2);
    }
    // Exact check against plain differentiation at random rational points.
    for (int k = 0; k < 4; ++k) {
        ex diffd = out.dsigma[k] - out.sigma[k].diff(W);
        for (int trial = 0; trial < 3; ++trial) {
            lst pt;
            int q = 3;
            for (const auto &pr : S.params()) pt.append(pr.first == numeric(q++ * 7 + trial, 11 + trial));
            pt.append(W == numeric(5 + trial, 7));
            if (!diffd.subs(pt).eval().is_zero() && !normal(diffd.subs(pt)).is_zero())
                throw std::logic_error("derivation check failed: d sigma/d Omega");
        }
    }
    // The paper's structure of (9)-(10), checked exactly against the
    // elimination: forcing G_a [(1 - sigma2) - i W sigma1], no torsional
    // forcing, and the translational and torsional parts decoupled except
    // through the elements.
    require_zero(ag - ((1 - out.sigma[1]) - I * W * out.sigma[0]), "forcing term of (9)");
    require_zero(E1.diff(TH).subs(lst{N3 == 0, N4 == 0}), "no Theta in (9) apart from elements");
    require_zero(E2.diff(X).subs(lst{N3 == 0, N4 == 0}), "no X in (10) apart from elements");
    require_zero(E2.diff(S.Ga), "no forcing in (10)");

    // Rebuild on opaque sigma_k(Omega) so the residual stays compact and the
    // Omega-derivative follows by the chain rule through dsigma_k.
    ex sg[4] = {sig1(W), sig2(W), sig3(W), sig4(W)};
    ex aXs = -pow(W, 2) + I * W * (2 * S.zeta_x + pow(W, 2) * sg[0]) + pow(W, 2) * sg[1];
    ex aTs = -pow(W, 2) + I * W * (2 * S.zeta_theta * S.Omega_theta + sg[2]) + sg[3];
    ex ags = (1 - sg[1]) - I * W * sg[0];
    // Element terms: E is linear in N3 and N4 (and in X, Theta, G_a).
    ex el1 = normal(E1.diff(N3)) * N3 + normal(E1.diff(N4)) * N4;
    ex el2 = normal(E2.diff(N3)) * N3 + normal(E2.diff(N4)) * N4;
    require_zero(E1 - aX * X - ag * S.Ga - el1, "(9) linear in X, G_a and the elements");
    require_zero(E2 - aT * TH - el2, "(10) linear in Theta and the elements");
    for (const ex &e : {el1, el2})
        if (e.has(W)) throw std::logic_error("element terms depend on Omega");
    ex E1s = aXs * X + el1 + ags * S.Ga;
    ex E2s = aTs * TH + el2;
    // The sigma form equals the elimination once the derived sigma are put back.
    lst back;
    for (int k = 0; k < 4; ++k) back.append(sg[k] == out.sigma[k]);
    if (v.foundation) {
        require_zero(E1s.subs(back) - E1.subs(S.I1 == (v.rotary ? ex(S.I1) : ex(0))),
                     "(9) in sigma form");
        require_zero(E2s.subs(back) - E2.subs(S.I1 == (v.rotary ? ex(S.I1) : ex(0))),
                     "(10) in sigma form");
    }

    // Production (Cartesian) unknowns: X = z0 + i z1, Theta = z2 + i z3.
    ex Xz = S.z[0] + I * S.z[1], Tz = S.z[2] + I * S.z[3];
    // Element deformations delta_i/delta_y in z, from D1, D2 above (eq. (22));
    // Q = A^2, eq. (23a,b).
    {
        lst xz{X == Xz, TH == Tz};
        ex d1 = expand(D1.subs(xz)), d2 = expand(D2.subs(xz));
        out.delta_z[0] = re(d1);
        out.delta_z[1] = im(d1);
        out.delta_z[2] = re(d2);
        out.delta_z[3] = im(d2);
    }
    out.Q3 = pow(out.delta_z[0], 2) + pow(out.delta_z[1], 2);   // A3^2, (23a)
    out.Q4 = pow(out.delta_z[2], 2) + pow(out.delta_z[3], 2);   // A4^2, (23b)
    lst cart{X == Xz, TH == Tz,
             N3 == df_c(S.Q3, S.alpha) - I * df_s(S.Q3, S.alpha),
             N4 == df_c(S.Q4, S.alpha) - I * df_s(S.Q4, S.alpha)};
    out.E1 = E1s;
    out.E2 = E2s;
    ex F1 = expand(E1s.subs(cart)), F2 = expand(E2s.subs(cart));
    out.F[0] = re(F1);
    out.F[1] = im(F1);
    out.F[2] = re(F2);
    out.F[3] = im(F2);
    for (int i = 0; i < 4; ++i) {
        if (out.F[i].has(I)) throw std::logic_error("residual not real");
        // Chain rule through Q3 = A3^2 and Q4 = A4^2.
        ex dQ3 = out.F[i].diff(S.Q3), dQ4 = out.F[i].diff(S.Q4);
        for (int j = 0; j < 4; ++j)
            out.J[4 * i + j] = out.F[i].diff(S.z[j]) + dQ3 * out.Q3.diff(S.z[j])
                               + dQ4 * out.Q4.diff(S.z[j]);
        out.dF[i] = out.F[i].diff(W);
    }

    // Polar form (24a-d) with (23): Gamma_x = A1 cos(Omega tau + Phi1),
    // delta_1/delta_y = A3 cos(Omega tau + Phi3), N3 D1 = (C3 - i S3)
    // e^{i Phi3}.  Project (9) on e^{-i Phi1} and (10) on e^{-i Phi2}:
    // (24a) = Im, (24b) = -Re of the first; (24c) = Im, (24d) = -Re of the
    // second (signs chosen so each reads as printed, LHS - RHS).
    ex Q3p = pow(S.A1, 2) + pow(S.A2, 2) + 2 * S.A1 * S.A2 * cos(S.Phi1 - S.Phi2);
    ex Q4p = pow(S.A1, 2) + pow(S.A2, 2) - 2 * S.A1 * S.A2 * cos(S.Phi1 - S.Phi2);
    out.Q3p = Q3p;
    out.Q4p = Q4p;
    // Phi3, Phi4 of (23c,d), with atan2 for the quadrant that tan loses.
    // They enter as real symbols A3, Phi3, A4, Phi4 (computed as locals).
    out.Phi3p = atan2(S.A1 * sin(S.Phi1) + S.A2 * sin(S.Phi2), S.A1 * cos(S.Phi1) + S.A2 * cos(S.Phi2));
    out.Phi4p = atan2(S.A1 * sin(S.Phi1) - S.A2 * sin(S.Phi2), S.A1 * cos(S.Phi1) - S.A2 * cos(S.Phi2));
    const ex &Phi3 = S.Phi3, &Phi4 = S.Phi4, &A3 = S.A3, &A4 = S.A4;
    ex C3 = A3 * df_c(S.Q3, S.alpha), S3 = A3 * df_s(S.Q3, S.alpha);
    ex C4 = A4 * df_c(S.Q4, S.alpha), S4 = A4 * df_s(S.Q4, S.alpha);
    // N D = (C - i S) e^{i Phi} expressed through D's polar angle; E is
    // linear in X, Theta, N3 D1, N4 D2, so substitute those products.
    symbol ND1("ND1"), ND2("ND2");
    auto split_nd = [&](const ex &e) {
        ex r = expand(e);
        ex c3 = r.coeff(N3, 1), c4 = r.coeff(N4, 1);
        ex rest = expand(r - c3 * N3 - c4 * N4);
        // c3 = k (X + Theta) for some k independent of X, Theta
        ex k3 = normal(c3.diff(X)), k4 = normal(c4.diff(X));
        require_zero(c3 - k3 * (X + TH), "element 1 acts on delta_1");
        require_zero(c4 - k4 * (X - TH), "element 2 acts on delta_2");
        return rest + k3 * ND1 + k4 * ND2;
    };
    ex P1 = split_nd(E1s), P2 = split_nd(E2s);
    ex eP1 = cos(S.Phi1) + I * sin(S.Phi1), eP2 = cos(S.Phi2) + I * sin(S.Phi2);
    lst pol{X == S.A1 * eP1, TH == S.A2 * eP2,
            ND1 == (C3 - I * S3) * (cos(Phi3) + I * sin(Phi3)),
            ND2 == (C4 - I * S4) * (cos(Phi4) + I * sin(Phi4))};
    ex R1 = expand(P1.subs(pol) * (cos(S.Phi1) - I * sin(S.Phi1)));
    ex R2 = expand(P2.subs(pol) * (cos(S.Phi2) - I * sin(S.Phi2)));
    out.P[0] = im(R1);
    out.P[1] = -re(R1);
    out.P[2] = im(R2);
    out.P[3] = -re(R2);

    derive_time_domain(v, m, foundation_eqs, eq4, eq5, out);
    return out;
}

} // namespace ssi
