// The generic derivation of a declared model.  Harmonic motion turns the
// time-domain equations (the model file's version of eqs. (1)-(5)) into a
// complex linear system; the `eliminate` DOFs are solved out by Cramer's
// rule on opaque matrix entries (the generalisation of eqs. (8)-(10)), which
// leaves the reduced dynamic stiffness H, the forcing G and the element
// coupling C as quotients of short polynomials in the entries.  The
// averaged residual (the generalisation of (9)-(10) with (22)) is built on
// those coefficients as opaque per-frequency values.  Every closed form is
// checked exactly against a direct elimination at rational points.
#include "reduce.h"
#include "ssi_derive.h"

#include <functional>
#include <sstream>
#include <stdexcept>

using namespace GiNaC;

namespace ssi {

const std::vector<LawRow> &law_table() {
    static const std::vector<LawRow> t = {
        // Caughey's describing function of the bilinear loop (eq. (25) as
        // corrected in docs/audit.md), derived in model.cpp.
        {"bilinear", 1, "ssi_gen_df", "SSI_LAW_BILINEAR"},
    };
    return t;
}

const LawRow &law_row(const std::string &name) {
    for (const LawRow &r : law_table())
        if (name == r.name) return r;
    throw std::logic_error("law '" + name + "' is not in the law table");
}

namespace {

void require_zero(const ex &e, const std::string &model, const std::string &what) {
    if (!normal(e).is_zero())
        throw std::logic_error("derivation check failed for model " + model + ": " + what);
}

// The symbol values of a rational check point: inputs and constants get
// distinct positive rationals (the closed forms are identities in them).
exmap check_point(const ReducedModel &r, int trial) {
    exmap pt;
    int q = 3;
    for (const symbol &s : r.psyms) pt[s] = numeric(q++ * 5 + trial, 7 + 2 * trial);
    pt[r.Omega] = numeric(4 + trial, 5);
    return pt;
}

// Exact rank of the columns cols of the mass matrix at a rational point.
unsigned mass_rank(const ReducedModel &r, const std::vector<int> &cols, const exmap &pt) {
    if (cols.empty()) return 0;
    matrix a(static_cast<unsigned>(r.nf), static_cast<unsigned>(cols.size()));
    for (int i = 0; i < r.nf; ++i)
        for (size_t c = 0; c < cols.size(); ++c)
            a(static_cast<unsigned>(i), static_cast<unsigned>(c)) =
                r.Mm[static_cast<size_t>(i * r.nf + cols[c])].subs(pt);
    return a.rank();
}

// A `massless` DOF carries no inertia of its own: its column of M (the
// coefficients of its second derivative in every equation) is a combination
// of the other DOFs' columns, the inertia of the bodies they describe.  So
// each massless DOF lowers the rank of M by one and M's null space can be
// parametrised by the massless DOFs: they obey first-order equations in the
// time domain (runtime/host/dm_timedomain.c).  Checked exactly at a
// generic rational point, where the rank is the largest over all inputs.
void check_massless(const ReducedModel &r) {
    const ModelDecl &m = *r.m;
    const exmap pt = check_point(r, 0);
    std::vector<int> massive;
    for (int j = 0; j < r.nf; ++j)
        if (!m.dofs[static_cast<size_t>(j)].massless) massive.push_back(j);
    const unsigned base = mass_rank(r, massive, pt);
    std::string bad;
    int line = 0;
    for (int j = 0; j < r.nf; ++j) {
        const DofDecl &d = m.dofs[static_cast<size_t>(j)];
        if (!d.massless) continue;
        std::vector<int> cols = massive;
        cols.push_back(j);
        if (mass_rank(r, cols, pt) == base) continue;
        bad += (bad.empty() ? "" : ", ") + d.name;
        if (line == 0) line = d.line;
    }
    if (!bad.empty())
        throw ModelError(m.path, line,
                         "massless DOFs " + bad + " carry inertia of their own (their columns of the mass "
                         "matrix are not combinations of the other DOFs' columns); expected 'massless' only "
                         "on DOFs whose Dtt() terms are those of the other DOFs' bodies");
}

} // namespace

ReducedModel reduce_model(const ModelDecl &m) {
    ReducedModel r;
    r.m = &m;
    const ex W = r.Omega;
    for (const InputDecl &in : m.inputs) r.psyms.push_back(in.s);
    for (const ConstDecl &c : m.constants) r.psyms.push_back(c.s);
    r.nf = static_cast<int>(m.dofs.size());
    r.ne = static_cast<int>(m.elements.size());
    std::vector<int> eidx;
    for (int j = 0; j < r.nf; ++j) (m.dofs[static_cast<size_t>(j)].eliminate ? eidx : r.sidx).push_back(j);
    r.ns = static_cast<int>(r.sidx.size());
    const int nf = r.nf, ns = r.ns, ne = r.ne, nel = static_cast<int>(eidx.size());
    const GroundDecl &g = m.grounds.at(0);
    // Constants with a plain numeric value (the units M1 = w_x = delta_y = 1)
    // are written into the formulas rather than read from p[].
    exmap inl;
    for (const ConstDecl &c : m.constants) {
        ex v = c.value.subs(inl);
        if (is_a<numeric>(v)) inl[c.s] = v;
    }
    auto fx = [&](const ex &e) { return e.subs(inl); };
    const ex acc = fx(g.acc);
    r.acc = acc;

    // Frequency-domain rows: q^(n) -> (i Omega)^n q_hat; the ground enters
    // through its acceleration amplitude, g = -acc/Omega^2.
    // Column layout of B: nf DOFs, the ground, ne element forces.
    const int nb = nf + 1 + ne;
    std::vector<std::vector<ex>> A(static_cast<size_t>(nf), std::vector<ex>(static_cast<size_t>(nb)));
    for (int i = 0; i < nf; ++i) {
        const EquationDecl &q = m.equations[static_cast<size_t>(i)];
        ex e = expand(fx(q.lhs / q.scale));
        auto &row = A[static_cast<size_t>(i)];
        for (int j = 0; j < nf; ++j) {
            const DofDecl &d = m.dofs[static_cast<size_t>(j)];
            ex k = e.diff(d.s[0]), c = e.diff(d.s[1]), mm = e.diff(d.s[2]);
            row[static_cast<size_t>(j)] = k + I * W * c - pow(W, 2) * mm;
            r.Km.push_back(k);
            r.Cm.push_back(c);
            r.Mm.push_back(mm);
        }
        ex g0 = e.diff(g.s[0]), g1 = e.diff(g.s[1]), g2 = e.diff(g.s[2]);
        r.G0.push_back(g0);
        r.G1.push_back(g1);
        r.G2.push_back(g2);
        row[static_cast<size_t>(nf)] = normal((g0 * (-1 / pow(W, 2)) + g1 * (-I / W) + g2) * acc);
        for (int k = 0; k < ne; ++k) {
            ex c = e.diff(m.elements[static_cast<size_t>(k)].s);
            row[static_cast<size_t>(nf + 1 + k)] = c;
            r.Em.push_back(c);
        }
    }
    for (int k = 0; k < ne; ++k) {
        const ElementDecl &el = m.elements[static_cast<size_t>(k)];
        r.ky.push_back(fx(el.stiffness * el.yield));
        for (int j = 0; j < nf; ++j)
            r.Dm.push_back(normal(fx(el.deformation.diff(m.dofs[static_cast<size_t>(j)].s[0]) / el.yield)));
    }
    for (int j = 0; j < nf; ++j)
        r.dofscale.push_back(m.dofs[static_cast<size_t>(j)].eliminate ? ex(0) : fx(m.dofs[static_cast<size_t>(j)].scale));
    check_massless(r);

    // Opaque entries for every block that the elimination touches: the
    // eliminated rows (all columns) and the eliminated columns of the
    // structure rows.  Each is a pair of real symbols (re, im) whose values
    // are short polynomials in Omega and p.
    std::vector<std::vector<ex>> Ao = A;
    int ne_sym = 0;
    auto opaque = [&](ex &v) {
        ex vr = re_part(v), vi = im_part(v);
        ex o = 0;
        std::string k = std::to_string(ne_sym++);
        if (!vr.is_zero()) {
            symbol s("er" + k), ds("der" + k);
            r.entries.emplace_back(s, vr);
            r.dentries.emplace_back(ds, vr.diff(ex_to<symbol>(W)));
            o += s;
        }
        if (!vi.is_zero()) {
            symbol s("ei" + k), ds("dei" + k);
            r.entries.emplace_back(s, vi);
            r.dentries.emplace_back(ds, vi.diff(ex_to<symbol>(W)));
            o += I * s;
        }
        v = o;
    };
    for (int i : eidx)
        for (int j = 0; j < nb; ++j)
            if (!A[static_cast<size_t>(i)][static_cast<size_t>(j)].is_zero())
                opaque(Ao[static_cast<size_t>(i)][static_cast<size_t>(j)]);
    for (int i : r.sidx)
        for (int j : eidx)
            if (!A[static_cast<size_t>(i)][static_cast<size_t>(j)].is_zero())
                opaque(Ao[static_cast<size_t>(i)][static_cast<size_t>(j)]);
    exmap dentry_of;
    for (size_t k = 0; k < r.entries.size(); ++k) dentry_of[r.entries[k].first] = r.dentries[k].first;
    auto dtotal = [&](const ex &e) {   // d/dOmega through the entries
        ex d = e.diff(ex_to<symbol>(W));
        for (auto &kv : dentry_of) d += e.diff(ex_to<symbol>(kv.first)) * kv.second;
        return d;
    };

    // The eliminated block splits into decoupled groups (for the paper:
    // {u_b, phi} and {theta_0}); each is solved by Cramer's rule on its own,
    // Y = A_gg^{-1} B_g, so no determinant multiplies an unrelated group.
    std::vector<int> group(static_cast<size_t>(nel));
    for (int a = 0; a < nel; ++a) group[static_cast<size_t>(a)] = a;
    std::function<int(int)> root = [&](int a) {
        return group[static_cast<size_t>(a)] == a ? a : root(group[static_cast<size_t>(a)]);
    };
    for (int a = 0; a < nel; ++a)
        for (int b = 0; b < nel; ++b)
            if (!A[static_cast<size_t>(eidx[static_cast<size_t>(a)])][static_cast<size_t>(eidx[static_cast<size_t>(b)])].is_zero())
                group[static_cast<size_t>(root(a))] = root(b);
    // Columns of B that the reduced rows need: structure DOFs, ground, elements.
    const int ncol = ns + 1 + ne;
    std::vector<int> bcol;
    for (int j : r.sidx) bcol.push_back(j);
    bcol.push_back(nf);
    for (int k = 0; k < ne; ++k) bcol.push_back(nf + 1 + k);
    std::vector<ex> factor;   // coefficient = Red * factor
    for (int j : r.sidx) factor.push_back(r.dofscale[static_cast<size_t>(j)]);
    factor.push_back(1);
    for (int k = 0; k < ne; ++k) factor.push_back(r.ky[static_cast<size_t>(k)]);
    // Y[a][c]: eliminated DOF a per unit of reduced column c (complex, as
    // symbols yr/yi with values over the entries), and dY/dOmega.
    std::vector<std::vector<ex>> Y(static_cast<size_t>(nel), std::vector<ex>(static_cast<size_t>(ncol), 0));
    std::vector<std::vector<ex>> dY = Y;
    for (int g0 = 0; g0 < nel; ++g0) {
        if (root(g0) != g0) continue;
        std::vector<int> mem;
        for (int a = 0; a < nel; ++a)
            if (root(a) == g0) mem.push_back(a);
        const unsigned n = static_cast<unsigned>(mem.size());
        matrix Ag(n, n);
        for (unsigned a = 0; a < n; ++a)
            for (unsigned b = 0; b < n; ++b)
                Ag(a, b) = Ao[static_cast<size_t>(eidx[static_cast<size_t>(mem[a])])][static_cast<size_t>(eidx[static_cast<size_t>(mem[b])])];
        ex det = expand(Ag.determinant());
        if (det.is_zero())
            throw ModelError(m.path, m.dofs[static_cast<size_t>(eidx[static_cast<size_t>(mem[0])])].line,
                             "the equations of the eliminated DOFs are singular at every frequency; "
                             "expected them to determine the eliminated DOFs");
        matrix adj(n, n);
        for (unsigned a = 0; a < n; ++a)
            for (unsigned b = 0; b < n; ++b) {
                // adj(a, b) = (-1)^(a+b) minor(b, a)
                if (n == 1) { adj(a, b) = 1; continue; }
                matrix mi(n - 1, n - 1);
                unsigned ri = 0;
                for (unsigned i = 0; i < n; ++i) {
                    if (i == b) continue;
                    unsigned ci = 0;
                    for (unsigned j = 0; j < n; ++j)
                        if (j != a) mi(ri, ci++) = Ag(i, j);
                    ++ri;
                }
                adj(a, b) = ((a + b) % 2 ? -1 : 1) * mi.determinant();
            }
        const std::string gk = std::to_string(g0);
        symbol Drs("Dr" + gk), Dis("Di" + gk), dDrs("dDr" + gk), dDis("dDi" + gk);
        ex Dr = re_part(det), Di = im_part(det);
        r.yvals.emplace_back(Drs, Dr);
        r.yvals.emplace_back(Dis, Di);
        r.dyvals.emplace_back(dDrs, dtotal(Dr));
        r.dyvals.emplace_back(dDis, dtotal(Di));
        symbol dens("iD" + gk);
        r.yvals.emplace_back(dens, 1 / (pow(Drs, 2) + pow(Dis, 2)));
        for (int c = 0; c < ncol; ++c) {
            const int j = bcol[static_cast<size_t>(c)];
            for (unsigned a = 0; a < n; ++a) {
                ex N = 0;
                for (unsigned b = 0; b < n; ++b)
                    N += adj(a, b) * Ao[static_cast<size_t>(eidx[static_cast<size_t>(mem[b])])][static_cast<size_t>(j)];
                N = expand(N);
                if (N.is_zero()) continue;
                // Needed only where a structure row couples to this DOF.
                bool used = false;
                for (int i : r.sidx)
                    used |= !A[static_cast<size_t>(i)][static_cast<size_t>(eidx[static_cast<size_t>(mem[a])])].is_zero();
                if (!used) continue;
                const std::string yk = std::to_string(mem[a]) + "_" + std::to_string(c);
                symbol yr("yr" + yk), yi("yi" + yk), dyr("dyr" + yk), dyi("dyi" + yk);
                ex Nr = re_part(N), Ni = im_part(N);
                r.yvals.emplace_back(yr, (Nr * Drs + Ni * Dis) * dens);
                r.yvals.emplace_back(yi, (Ni * Drs - Nr * Dis) * dens);
                // dY = (dN - Y dD)/D, complex.
                ex Xr = dtotal(Nr) - (yr * dDrs - yi * dDis), Xi = dtotal(Ni) - (yr * dDis + yi * dDrs);
                r.dyvals.emplace_back(dyr, (Xr * Drs + Xi * Dis) * dens);
                r.dyvals.emplace_back(dyi, (Xi * Drs - Xr * Dis) * dens);
                Y[static_cast<size_t>(mem[a])][static_cast<size_t>(c)] = yr + I * yi;
                dY[static_cast<size_t>(mem[a])][static_cast<size_t>(c)] = dyr + I * dyi;
            }
        }
    }

    // Reduced rows: Red = B_s - A_se Y (the generalised eqs. (9)-(10)).
    const int ncoef = ns * ns + ns + ns * ne;
    r.cr.assign(static_cast<size_t>(ncoef), 0);
    r.ci.assign(static_cast<size_t>(ncoef), 0);
    r.dcr.assign(static_cast<size_t>(ncoef), 0);
    r.dci.assign(static_cast<size_t>(ncoef), 0);
    r.czero.assign(static_cast<size_t>(ncoef), true);
    for (int k = 0; k < ncoef; ++k) {
        r.cs.push_back(symbol("c" + std::to_string(2 * k)));
        r.cs.push_back(symbol("c" + std::to_string(2 * k + 1)));
        r.dcs.push_back(symbol("dc" + std::to_string(2 * k)));
        r.dcs.push_back(symbol("dc" + std::to_string(2 * k + 1)));
    }
    auto coef_index = [&](int i, int c) {   // reduced row i, reduced column c
        if (c < ns) return i * ns + c;
        if (c == ns) return ns * ns + i;
        return ns * ns + ns + i * ne + (c - ns - 1);
    };
    exmap yval;
    for (auto &kv : r.yvals) yval[kv.first] = kv.second;
    for (int ii = 0; ii < ns; ++ii) {
        const int i = r.sidx[static_cast<size_t>(ii)];
        for (int c = 0; c < ncol; ++c) {
            const int j = bcol[static_cast<size_t>(c)], k = coef_index(ii, c);
            ex red = A[static_cast<size_t>(i)][static_cast<size_t>(j)];
            ex dred = red.diff(ex_to<symbol>(W));
            for (int a = 0; a < nel; ++a) {
                const ex &ase = Ao[static_cast<size_t>(i)][static_cast<size_t>(eidx[static_cast<size_t>(a)])];
                red -= ase * Y[static_cast<size_t>(a)][static_cast<size_t>(c)];
                dred -= dtotal(ase) * Y[static_cast<size_t>(a)][static_cast<size_t>(c)]
                        + ase * dY[static_cast<size_t>(a)][static_cast<size_t>(c)];
            }
            ex f = factor[static_cast<size_t>(c)];
            ex vr = re_part(red * f), vi = im_part(red * f);
            if (vr.is_zero() && vi.is_zero()) continue;
            r.czero[static_cast<size_t>(k)] = false;
            r.cr[static_cast<size_t>(k)] = vr;
            r.ci[static_cast<size_t>(k)] = vi;
            r.dcr[static_cast<size_t>(k)] = re_part(dred * f);
            r.dci[static_cast<size_t>(k)] = im_part(dred * f);
        }
    }

    // Exact checks at rational points: the closed forms against a direct
    // elimination of the numeric system (GiNaC's exact inverse), and their
    // Omega-derivatives against plain differentiation of the closed forms.
    auto expand_temps = [&](const ex &e) {   // coefficient -> Omega, p
        ex x = e;
        for (auto it = r.dyvals.rbegin(); it != r.dyvals.rend(); ++it) x = x.subs(it->first == it->second);
        for (auto it = r.yvals.rbegin(); it != r.yvals.rend(); ++it) x = x.subs(it->first == it->second);
        for (auto &kv : r.dentries) x = x.subs(kv.first == kv.second);
        for (auto &kv : r.entries) x = x.subs(kv.first == kv.second);
        return x;
    };
    for (int trial = 0; trial < 2; ++trial) {
        exmap pt = check_point(r, trial);
        auto num = [&](const ex &e) { return e.subs(pt); };
        matrix Ann(static_cast<unsigned>(std::max(nel, 1)), static_cast<unsigned>(std::max(nel, 1)));
        for (int a = 0; a < nel; ++a)
            for (int b = 0; b < nel; ++b)
                Ann(static_cast<unsigned>(a), static_cast<unsigned>(b)) =
                    num(A[static_cast<size_t>(eidx[static_cast<size_t>(a)])][static_cast<size_t>(eidx[static_cast<size_t>(b)])]);
        matrix inv = nel > 0 ? Ann.inverse() : Ann;
        for (int ii = 0; ii < ns; ++ii)
            for (int c = 0; c < ncol; ++c) {
                const int i = r.sidx[static_cast<size_t>(ii)], j = bcol[static_cast<size_t>(c)];
                ex red = num(A[static_cast<size_t>(i)][static_cast<size_t>(j)]);
                for (int a = 0; a < nel; ++a)
                    for (int b = 0; b < nel; ++b)
                        red -= num(A[static_cast<size_t>(i)][static_cast<size_t>(eidx[static_cast<size_t>(a)])])
                               * inv(static_cast<unsigned>(a), static_cast<unsigned>(b))
                               * num(A[static_cast<size_t>(eidx[static_cast<size_t>(b)])][static_cast<size_t>(j)]);
                const int k = coef_index(ii, c);
                ex got = expand_temps(r.cr[static_cast<size_t>(k)] + I * r.ci[static_cast<size_t>(k)]).subs(pt);
                require_zero(got - red * num(factor[static_cast<size_t>(c)]), m.name,
                             "reduced coefficient " + std::to_string(k) + " against a direct elimination");
            }
    }
    {
        exmap pt = check_point(r, 1);
        ex Wv = pt[r.Omega];
        pt.erase(r.Omega);
        for (int k = 0; k < ncoef; ++k) {
            if (r.czero[static_cast<size_t>(k)]) continue;
            const ex parts[2][2] = {{r.cr[static_cast<size_t>(k)], r.dcr[static_cast<size_t>(k)]},
                                    {r.ci[static_cast<size_t>(k)], r.dci[static_cast<size_t>(k)]}};
            for (const auto &pr : parts) {
                ex closed = expand_temps(pr[0]).subs(pt);
                ex want = closed.diff(r.Omega).subs(r.Omega == Wv);
                ex got = expand_temps(pr[1]).subs(pt).subs(r.Omega == Wv);
                require_zero(got - want, m.name, "d/dOmega of coefficient " + std::to_string(k));
            }
        }
    }

    // Element kinematics: delta_e/yield_e = kappa_e . Gamma, Gamma_j = z_2j + i z_2j+1.
    for (int j = 0; j < 2 * ns; ++j) r.z.push_back(symbol("z" + std::to_string(j)));
    std::vector<ex> Gam;
    for (int j = 0; j < ns; ++j) Gam.push_back(r.z[static_cast<size_t>(2 * j)] + I * r.z[static_cast<size_t>(2 * j + 1)]);
    for (int e = 0; e < ne; ++e) {
        std::vector<ex> kap;
        ex dr = 0, di = 0;
        for (int j = 0; j < ns; ++j) {
            ex kj = normal(r.Dm[static_cast<size_t>(e * nf + r.sidx[static_cast<size_t>(j)])]
                           * r.dofscale[static_cast<size_t>(r.sidx[static_cast<size_t>(j)])]);
            kap.push_back(kj);
            dr += kj * r.z[static_cast<size_t>(2 * j)];
            di += kj * r.z[static_cast<size_t>(2 * j + 1)];
        }
        r.kappa.push_back(kap);
        r.dlt_r.push_back(dr);
        r.dlt_i.push_back(di);
        r.Q.push_back(symbol("Q" + std::to_string(e)));
        ex Qz = pow(dr, 2) + pow(di, 2);
        r.Qz.push_back(Qz);
        for (int j = 0; j < 2 * ns; ++j) r.dQ.push_back(Qz.diff(r.z[static_cast<size_t>(j)]));
    }
    for (const OutputDecl &o : m.outputs) {
        if (o.kind == "ductility") continue;
        ex f = o.expr;
        for (int j = 0; j < ns; ++j) {
            const DofDecl &d = m.dofs[static_cast<size_t>(r.sidx[static_cast<size_t>(j)])];
            f = f.subs(d.s[0] == d.scale * Gam[static_cast<size_t>(j)]);
        }
        f = expand(fx(f));
        r.form_r.push_back(re_part(f));
        r.form_i.push_back(im_part(f));
    }

    // The averaged residual E_i = sum_j H_ij Gamma_j + G_i + sum_e C_ie f_e
    // with the element force phasor f_e = N_e delta_e, N_e = c - i s the
    // law's describing function at Q_e (eq. (22) in general).
    auto coef = [&](int k) -> ex {
        if (r.czero[static_cast<size_t>(k)]) return 0;
        return r.cs[static_cast<size_t>(2 * k)] + I * r.cs[static_cast<size_t>(2 * k + 1)];
    };
    std::vector<symbol> fr, fi;
    std::vector<std::vector<ex>> Pr(static_cast<size_t>(ne)), Pi(static_cast<size_t>(ne));
    for (int e = 0; e < ne; ++e) {
        const std::string k = std::to_string(e);
        fr.push_back(symbol("fr" + k));
        fi.push_back(symbol("fi" + k));
        ex a = fx(m.elements[static_cast<size_t>(e)].law_args.at(0));
        ex c = df_c(r.Q[static_cast<size_t>(e)], a), s = df_s(r.Q[static_cast<size_t>(e)], a);
        const ex &dr = r.dlt_r[static_cast<size_t>(e)], &di = r.dlt_i[static_cast<size_t>(e)];
        ex vr = c * dr + s * di, vi = c * di - s * dr;
        r.fvals.emplace_back(fr.back(), vr);
        r.fvals.emplace_back(fi.back(), vi);
        for (int j = 0; j < 2 * ns; ++j) {
            const ex dq = r.dQ[static_cast<size_t>(e * 2 * ns + j)];
            symbol pr("pr" + k + "_" + std::to_string(j)), pi("pi" + k + "_" + std::to_string(j));
            r.pvals.emplace_back(pr, vr.diff(r.z[static_cast<size_t>(j)]) + vr.diff(r.Q[static_cast<size_t>(e)]) * dq);
            r.pvals.emplace_back(pi, vi.diff(r.z[static_cast<size_t>(j)]) + vi.diff(r.Q[static_cast<size_t>(e)]) * dq);
            Pr[static_cast<size_t>(e)].push_back(pr);
            Pi[static_cast<size_t>(e)].push_back(pi);
        }
    }
    for (int i = 0; i < ns; ++i) {
        ex E = coef(coef_index(i, ns));
        for (int j = 0; j < ns; ++j) E += coef(coef_index(i, j)) * Gam[static_cast<size_t>(j)];
        for (int e = 0; e < ne; ++e)
            E += coef(coef_index(i, ns + 1 + e)) * (fr[static_cast<size_t>(e)] + I * fi[static_cast<size_t>(e)]);
        E = expand(E);
        r.F.push_back(re_part(E));
        r.F.push_back(im_part(E));
    }
    for (size_t i = 0; i < r.F.size(); ++i) {
        if (r.F[i].has(I)) throw std::logic_error("residual not real for model " + m.name);
        for (int j = 0; j < 2 * ns; ++j) {
            ex d = r.F[i].diff(r.z[static_cast<size_t>(j)]);
            for (int e = 0; e < ne; ++e)
                d += r.F[i].diff(fr[static_cast<size_t>(e)]) * Pr[static_cast<size_t>(e)][static_cast<size_t>(j)]
                     + r.F[i].diff(fi[static_cast<size_t>(e)]) * Pi[static_cast<size_t>(e)][static_cast<size_t>(j)];
            r.J.push_back(d);
        }
        ex d = 0;
        for (size_t k = 0; k < r.cs.size(); ++k) d += r.F[i].diff(r.cs[k]) * r.dcs[k];
        r.dF.push_back(d);
    }
    // Exact check of the structured residual and Jacobian against the
    // expanded one at a rational point with rational law values.
    {
        exmap pt;
        int q = 2;
        for (const symbol &s : r.z) pt[s] = numeric(q++, 3);
        for (const symbol &s : r.cs) pt[s] = numeric(q++, 5);
        exmap law;
        for (int e = 0; e < ne; ++e) {
            ex a = fx(m.elements[static_cast<size_t>(e)].law_args.at(0));
            law[df_c(r.Q[static_cast<size_t>(e)], a)] = numeric(3 + e, 4);
            law[df_s(r.Q[static_cast<size_t>(e)], a)] = numeric(1 + e, 6);
            law[df_dc(r.Q[static_cast<size_t>(e)], a)] = numeric(-2 - e, 7);
            law[df_ds(r.Q[static_cast<size_t>(e)], a)] = numeric(5 + e, 9);
        }
        for (int i = 0; i < ns; ++i) {
            ex E = coef(coef_index(i, ns));
            for (int j = 0; j < ns; ++j) E += coef(coef_index(i, j)) * Gam[static_cast<size_t>(j)];
            for (int e = 0; e < ne; ++e) {
                ex a = fx(m.elements[static_cast<size_t>(e)].law_args.at(0));
                ex N = df_c(r.Q[static_cast<size_t>(e)], a) - I * df_s(r.Q[static_cast<size_t>(e)], a);
                E += coef(coef_index(i, ns + 1 + e)) * N * (r.dlt_r[static_cast<size_t>(e)] + I * r.dlt_i[static_cast<size_t>(e)]);
            }
            ex Fd[2] = {re_part(expand(E)), im_part(expand(E))};
            for (int h = 0; h < 2; ++h) {
                const size_t row = static_cast<size_t>(2 * i + h);
                ex Fs = r.F[row];
                for (auto &kv : r.fvals) Fs = Fs.subs(kv.first == kv.second);
                require_zero(Fs.subs(law).subs(pt) - Fd[h].subs(law).subs(pt), m.name, "structured residual");
                for (int j = 0; j < 2 * ns; ++j) {
                    ex Jd = Fd[h].diff(r.z[static_cast<size_t>(j)]);
                    for (int e = 0; e < ne; ++e)
                        Jd += Fd[h].diff(r.Q[static_cast<size_t>(e)]) * r.dQ[static_cast<size_t>(e * 2 * ns + j)];
                    ex Js = r.J[row * static_cast<size_t>(2 * ns) + static_cast<size_t>(j)];
                    for (auto &kv : r.pvals) Js = Js.subs(kv.first == kv.second);
                    for (auto &kv : r.fvals) Js = Js.subs(kv.first == kv.second);
                    Js = Js.subs(law);
                    ex Jdd = Jd.subs(law);
                    for (int e = 0; e < ne; ++e) {
                        Js = Js.subs(r.Q[static_cast<size_t>(e)] == r.Qz[static_cast<size_t>(e)]);
                        Jdd = Jdd.subs(r.Q[static_cast<size_t>(e)] == r.Qz[static_cast<size_t>(e)]);
                    }
                    require_zero(Js.subs(pt) - Jdd.subs(pt), m.name, "structured Jacobian");
                }
            }
        }
    }
    return r;
}

} // namespace ssi
