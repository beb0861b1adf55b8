// The generic derivation of a declared model (reduce.cpp): the frequency-
// domain elimination of its `eliminate` DOFs into the reduced dynamic
// stiffness H(Omega), forcing and element coupling; the Kryloff-Bogoliuboff
// averaged residual in Cartesian unknowns with its Jacobian and dF/dOmega;
// the element kinematics; and the uneliminated time-domain matrices the
// tests assemble independently.  emit_model.cpp writes it out as C.
#ifndef SSI_REDUCE_H
#define SSI_REDUCE_H

#include "modelfile.h"

#include <string>
#include <utility>
#include <vector>

namespace ssi {

// A hysteretic law: its name in model files, its argument count and the C
// function of generated/ that evaluates its describing function
// out = (c, s, dc/dQ, ds/dQ) at Q = (amplitude/yield)^2.  A new law is one
// row here plus that function, and the runtime's exact periodic form of the
// law for harmonic balance (runtime/core/ssi_hb_law.h) under c_enum.
struct LawRow {
    const char *name;
    int nargs;
    const char *c_function;
    const char *c_enum;   // enum ssi_law of runtime/core/ssi_dmodel.h
};
const LawRow &law_row(const std::string &name);
const std::vector<LawRow> &law_table();

struct ReducedModel {
    const ModelDecl *m = nullptr;
    int ns = 0, ne = 0, nf = 0;
    std::vector<int> sidx;          // structure DOFs, indices into m->dofs
    // p[] layout: inputs, then constants.
    std::vector<symbol> psyms;
    // Per-frequency temporaries: entries of the full frequency-domain
    // matrix (real and imaginary parts), polynomials in Omega and p, and
    // their Omega-derivatives.
    symbol Omega{"Omega"};
    std::vector<std::pair<symbol, ex>> entries, dentries;
    // Then, in order: each eliminated group's determinant and the solved
    // columns Y = A_gg^{-1} B_g (values over the entries), and their
    // Omega-derivatives (over entries, dentries, yvals).
    std::vector<std::pair<symbol, ex>> yvals, dyvals;
    // Complex coefficients, layout H (ns x ns, row-major), G (ns), C (ns x ne):
    // E_i = sum_j H_ij Gamma_j + G_i + sum_e C_ie N_e (kappa_e . Gamma).
    // Real and imaginary parts over the entry symbols; d* over the entry
    // symbols, their derivatives and the coefficient symbols cs.
    std::vector<ex> cr, ci, dcr, dci;
    std::vector<bool> czero;        // identically zero coefficient
    std::vector<symbol> cs;         // 2 per coefficient: re, im (value symbols)
    std::vector<symbol> dcs;        // their Omega-derivatives
    // Residual over cs, dcs, z, Q, the element force phasors fvals
    // (N_e delta_e, values over z and the law functions) and, for J, their
    // z-derivatives pvals.
    std::vector<symbol> z, Q;
    std::vector<std::pair<symbol, ex>> fvals, pvals;
    std::vector<ex> Qz;             // Q_e in z
    std::vector<ex> F, J, dF;
    std::vector<std::vector<ex>> kappa;   // ne x ns, delta_e/yield_e = kappa_e . Gamma
    std::vector<ex> dlt_r, dlt_i;        // delta_e/yield_e in z (re, im)
    std::vector<ex> dQ;                  // ne x nz
    // Linear forms of the amp/phase outputs in z (re, im), one per output
    // of those kinds, in declaration order.
    std::vector<ex> form_r, form_i;
    // Uneliminated time-domain matrices, rows divided by the equation
    // scales: M q'' + C q' + K q + G0 g + G1 g' + G2 g'' + E R = 0, with
    // R_e = ky_e f_e (f_e the unit law) and delta_e/yield_e = D_e . q.
    std::vector<ex> Mm, Cm, Km, G0, G1, G2, Em, Dm, ky, dofscale;
    ex acc;                              // ground acceleration amplitude
};

ReducedModel reduce_model(const ModelDecl &m);

} // namespace ssi

#endif
