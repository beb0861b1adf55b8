// ssi-derive internals: the model declaration and its derived quantities
// (model.cpp), common-subexpression elimination and operation counts
// (cse.cpp), and the C99 emitter (emit.cpp).
#ifndef SSI_DERIVE_H
#define SSI_DERIVE_H

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ssi {

using GiNaC::ex;

// Describing-function components of the bilinear element as functions of
// Q = A^2 (eq. (25) in the sense of Caughey): c = C(A)/A, s = S(A)/A and
// their Q-derivatives.  Q rather than A keeps dA/dz = z/A out of the
// Jacobian, so z = 0 is regular.
DECLARE_FUNCTION_2P(df_c)
DECLARE_FUNCTION_2P(df_s)
DECLARE_FUNCTION_2P(df_dc)
DECLARE_FUNCTION_2P(df_ds)
// sigma_k(Omega) and d sigma_k/d Omega, k = 1..4, as opaque functions so the
// residual is built on them and differentiated by the chain rule.
DECLARE_FUNCTION_1P(sig1)
DECLARE_FUNCTION_1P(sig2)
DECLARE_FUNCTION_1P(sig3)
DECLARE_FUNCTION_1P(sig4)
DECLARE_FUNCTION_1P(dsig1)
DECLARE_FUNCTION_1P(dsig2)
DECLARE_FUNCTION_1P(dsig3)
DECLARE_FUNCTION_1P(dsig4)

// Real and imaginary parts and conjugate of an expression whose symbols
// and functions are all real.  ssi uses plain GiNaC symbols and these
// helpers rather than GiNaC's realsymbol: realsymbol's type-info name is
// emitted into the ssi-derive binary, so its hash seed (and with it GiNaC's
// term order) would move with the binary's layout.
ex conj_real(const ex &e);
ex re_part(const ex &e);
ex im_part(const ex &e);

// Every (real) symbol of the model, created once (creation order fixes
// GiNaC's term order, which keeps the output byte-stable).
struct Symbols {
    // Nondimensional model constants, the layout of p[] (enum ssi_param).
    GiNaC::symbol Omega, h1, J1, I1, Kv, Cv, Kphi, Cphi, Ktheta, Ctheta,
        zeta_x, zeta_theta, Omega_theta, eta, alpha, Ga;
    // Dimensional quantities of eqs. (1)-(7).
    GiNaC::symbol M1, w_x, omega, delta_y, k1x, k2x, C1, Cthp, pe, ug_hat;
    // Production unknowns z and polar unknowns y.
    GiNaC::symbol z[4];
    GiNaC::symbol A1, Phi1, A2, Phi2;
    // A3^2 and A4^2, computed once per evaluation (eq. (23a,b)).
    GiNaC::symbol Q3, Q4;
    // Element amplitudes and phases of (22), used by the polar form.
    GiNaC::symbol A3, Phi3, A4, Phi4;
    // Time domain: state x[], ground acceleration, element forces f1, f2.
    GiNaC::symbol x[8], ug_acc, f1, f2;
    // Duffing test model x'' + 2 zeta x' + x + gamma x^3 = F cos(Omega t).
    GiNaC::symbol d_zeta, d_gamma, d_F;
    Symbols();
    // (symbol, C name of p[] index) in enum ssi_param order.
    std::vector<std::pair<ex, std::string>> params() const;
};

const Symbols &syms();

struct Variant {
    std::string name;         // C identifier and run-time name
    std::string description;  // one line
    bool foundation;          // false: rigid base, no u_b, phi, theta_0
    bool rotary;              // keep I1 in eq. (2)
};

const std::vector<Variant> &variants();

// The describing function derived from the bilinear loop, in the variable
// w = sqrt(A - 1) (A > 1), with theta* = 2 atan2(1, w).
struct DescribingFunction {
    GiNaC::symbol w;
    ex c, s, dc_dQ, ds_dQ;   // functions of w and alpha
};
const DescribingFunction &describing_function();

struct Derived {
    Variant v;
    ex sigma[4];       // closed forms in Omega and p[]
    ex dsigma[4];      // d sigma/d Omega
    ex E1, E2;         // complex averaged equations on sig_k() and df_*()
    ex F[4];           // production residual (Re E1, Im E1, Re E2, Im E2)
    ex J[16];          // dF/dz, row-major
    ex dF[4];          // dF/dOmega
    ex P[4];           // polar residual (24a-d) with (23)
    ex delta_z[4];     // element deformations delta_1,2/delta_y in z (re, im)
    ex Q3, Q4;         // Symbols::Q3, Q4 in z (F, J, dF are built on the symbols)
    ex Q3p, Q4p;       // the same in the polar unknowns, eq. (23a,b)
    ex Phi3p, Phi4p;   // eq. (23c,d) with atan2
    // Time-domain first-order form of eqs. (1)-(7).
    std::vector<std::string> x_names;
    std::vector<ex> rhs;          // dx/dtau in x, ug_acc, f1, f2, p[]
    ex delta[2], gam[2];          // eq. (7) and eq. (14) in x
};

// The Duffing oscillator through the same harmonic-balance pipeline, as a
// model known to fold (continuation tests).
struct DerivedDuffing {
    ex F[2], J[4], dF[2];
};
DerivedDuffing derive_duffing();

Derived derive_variant(const Variant &v);

// ---- CSE and operation counts (cse.cpp) ----------------------------------
struct OpCount {
    long add = 0, mul = 0, div = 0, call = 0;
    long total() const { return add + mul + div + call; }
    OpCount &operator+=(const OpCount &o) {
        add += o.add; mul += o.mul; div += o.div; call += o.call;
        return *this;
    }
};
OpCount count_ops(const ex &e);

// A key for e that depends only on its mathematical structure and symbol
// names, never on GiNaC's hash-based term order (which varies with the
// address layout of the ssi-derive binary).  Children of sums and
// products are sorted by key.  Used to order output deterministically.
std::string canon_key(const ex &e);

// N/D with N and D expanded and scaled so that the denominator term with
// the smallest canon_key has coefficient 1: a normal form of a rational
// expression that does not depend on GiNaC's internal choices.
std::pair<ex, ex> canon_rational(const ex &e);
inline ex canon(const ex &e) {
    auto nd = canon_rational(e);
    return nd.first / nd.second;
}

class Cse {
public:
    explicit Cse(std::string prefix) : prefix_(std::move(prefix)) {}
    // Rewrites outputs over temporaries; temporaries made by earlier
    // persistent calls are reused.  New temporaries are appended to
    // new_temps; with persist == false (a block inside an `if`) they are not
    // offered to later calls.
    std::vector<ex> run(const std::vector<ex> &outputs,
                        std::vector<std::pair<ex, ex>> &new_temps, bool persist = true);
private:
    std::string prefix_;
    int next_ = 0;
    std::map<ex, ex, GiNaC::ex_is_less> done_;
};

// ---- C emission (emit.cpp) -----------------------------------------------
struct EmitStats {
    OpCount before, after;
};

// Writes every file of generated/ into dir.  Returns the op counts.
EmitStats emit_all(const std::string &dir, const std::vector<Derived> &ds,
                   const DerivedDuffing &duff);

} // namespace ssi

#endif
