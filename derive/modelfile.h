// A model declared as data: the in-memory form of a derive/models/*.model
// file (modelfile.cpp parses and checks it, on the lines modelfile_text.cpp
// reads; docs/models.md is the format reference).  Everything ssi-derive
// needs to build a solver for the model is here; nothing about any
// particular model is hard-coded.
#ifndef SSI_MODELFILE_H
#define SSI_MODELFILE_H

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ssi {

using GiNaC::ex;
using GiNaC::symbol;

// A bad model file: file:line, what is wrong and what was expected.
class ModelError : public std::runtime_error {
public:
    ModelError(const std::string &file, int line, const std::string &msg)
        : std::runtime_error(file + ":" + std::to_string(line) + ": " + msg) {}
};

// Physical dimension as exponents of mass, length and time.
struct Dim {
    std::array<GiNaC::numeric, 3> e{0, 0, 0};
    bool operator==(const Dim &o) const {
        return e[0] == o.e[0] && e[1] == o.e[1] && e[2] == o.e[2];
    }
    bool operator!=(const Dim &o) const { return !(*this == o); }
    Dim operator+(const Dim &o) const {
        Dim r;
        for (int k = 0; k < 3; ++k) r.e[k] = e[k] + o.e[k];
        return r;
    }
    Dim scaled(const GiNaC::numeric &f) const {
        Dim r;
        for (int k = 0; k < 3; ++k) r.e[k] = e[k] * f;
        return r;
    }
    std::string str() const;   // "[M L^2 T^-2]", "[1]"
};

// One end of an input's range: a number, +-inf, or another input.
struct RangeEnd {
    double value = 0;   // when ref < 0 (+-HUGE_VAL for inf)
    int ref = -1;       // index of the input that bounds this one
    bool closed = false;
};

struct InputDecl {
    std::string name;       // CLI option, e.g. "h-ratio"
    std::string sym;        // expression name, e.g. "h_ratio"
    double def = 0;
    std::string def_text;   // as written, for the generated table
    RangeEnd lo, hi;
    std::string doc;
    int line = 0;
    symbol s;
};

struct ConstDecl {
    std::string name, doc;
    ex value;      // in inputs and other constants
    Dim dim;
    int line = 0;
    symbol s;
};

struct DofDecl {
    std::string name;
    bool eliminate = false;
    bool massless = false;
    Dim dim;
    ex scale = 1;   // DOF = scale * (its nondimensional amplitude)
    int line = 0;
    symbol s[3];    // q, dq/dt, d2q/dt2
    symbol amp;     // complex amplitude in the frequency domain
};

struct GroundDecl {
    std::string name;
    Dim dim;
    ex acc;         // d2(ground)/dt2 = acc cos(Omega t)
    int line = 0;
    symbol s[3];
};

// Law of a hysteretic element: one row of the law table (reduce.cpp).
struct ElementDecl {
    std::string name;   // its force, as it appears in the equations
    ex deformation, stiffness, yield;
    std::string law;
    std::vector<ex> law_args;
    int line = 0;
    symbol s;
};

struct EquationDecl {
    std::string dof;    // the DOF this equation belongs to
    std::string tag;    // e.g. "(1)", for comments
    ex lhs;             // lhs - rhs, time domain, with Dt()/Dtt()
    ex scale = 1;       // the equation is divided by this
    int line = 0;
};

struct OutputDecl {
    std::string name, kind;   // kind: amp, phase, ductility
    ex expr;                  // amp/phase: linear in the DOFs
    int element = -1;         // ductility
    std::string doc;
    int line = 0;
};

// A named real function of the frequency read off the reduced dynamic
// stiffness, e.g. the paper's sigma_1..4 of eqs. (9)-(10).  expr is in
// Omega (omega_s), inputs, constants and the symbols of hsyms, each the
// real or imaginary part of one entry H(a, b) of the structure DOFs.
struct SigmaDecl {
    std::string name, doc;
    ex expr;
    int line = 0;
};

// re/im part of H(i, j), i, j structure indices in declaration order.
struct HPart {
    int i = 0, j = 0;
    bool imag = false;
    symbol s;
};

struct InputSet {
    std::string name;
    std::vector<std::pair<int, double>> set;   // input index, value
    int line = 0;
};

struct ModelDecl {
    std::string path, name, description;
    std::vector<std::string> sources;   // the file and what it includes
    std::vector<InputDecl> inputs;
    std::vector<ConstDecl> constants;   // in dependency order
    std::vector<DofDecl> dofs;
    std::vector<GroundDecl> grounds;
    std::vector<ElementDecl> elements;
    std::vector<EquationDecl> equations;   // one per DOF, in DOF order
    std::vector<OutputDecl> outputs;
    std::vector<SigmaDecl> sigmas;
    std::vector<HPart> hparts;             // the H parts the sigmas read
    symbol omega_s{"Omega"};               // Omega in the sigmas
    std::vector<InputSet> checks;
    std::string reduces_to;                // "" or a model name
    InputSet reduce_set;
    std::map<std::string, Dim> dims;       // of every symbol
};

// Parses and checks a model file.  Throws ModelError on any problem.
ModelDecl parse_model_file(const std::string &path);

// Time-derivative operators of the model files, D(x) = dx/dt and
// DD(x) = d2x/dt2 (registered GiNaC functions, so GiNaC's parser reads them).
DECLARE_FUNCTION_1P(Dt)
DECLARE_FUNCTION_1P(Dtt)

} // namespace ssi

#endif
