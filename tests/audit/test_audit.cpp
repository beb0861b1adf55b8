// Tests of the auditor itself (derive/audit_*.cpp): every reported correction,
// substituted back, is exactly equivalent; corruptions of formulas that are
// right are caught by the right detector, whose correction undoes them; the
// probes of issue 12 get the right verdict; and mutated transcriptions of
// every label (dropped or duplicated terms, swapped symbols, changed
// exponents, unbalanced brackets, unknown symbols) never crash or hang.
// Usage: test_audit corrections | mutations | roundtrip | probes | mutated
#include "audit.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

namespace {

int failures = 0;

void check(bool ok, const std::string &what) {
    std::printf("%s %s\n", ok ? "ok  " : "FAIL", what.c_str());
    if (!ok) ++failures;
}

std::vector<ssi::Derived> derive_all() {
    std::vector<ssi::Derived> ds;
    for (const ssi::Variant &v : ssi::variants()) ds.push_back(ssi::derive_variant(v));
    return ds;
}

// Each differing verdict's corrected formula, audited afresh as if it were
// the print, must be decided exactly equivalent with consistent dimensions.
void corrections(const std::vector<ssi::Derived> &ds) {
    int n = 0;
    for (const ssi::Verdict &v : ssi::audit_all(ds, false)) {
        if (v.status != "differs") continue;
        ++n;
        ssi::Verdict w = ssi::audit_text(ds, v.label, v.corrected);
        check(w.status != "differs" && w.dimension_ok,
              v.label + ": corrected form is " + w.status + (w.dimension_ok ? "" : " (dimensions: " + w.dimension_note + ")"));
    }
    // The audit reports 10 errata; fewer would mean a detector went silent.
    check(n == 10, "number of differing formulas is 10 (got " + std::to_string(n) + ")");
}

struct Mutation {
    const char *label, *kind, *text, *detector;
};

// Copies of formulas the audit finds right, each corrupted once.
const Mutation mutations_[] = {
    // flip a sign
    {"A1.a", "sign flip", "-(Omega^2*(J1*Kphi + Cphi*Ctheta) - Kphi*Ktheta/w_x^2)", "sign"},
    {"28.Kphi", "sign flip", "-8*G*R^3/(3*(1 - nu))", "sign"},
    // drop a term
    {"A1.a", "term dropped", "Omega^2*J1*Kphi - Kphi*Ktheta/w_x^2", "terms"},
    {"A2b", "term dropped",
     "(Omega^4*K1*h1^2/Kphi)*(J1*Cphi*w_x^3/(Ktheta*Kv*h1^2) + J1*Cv*w_x^3/(Ktheta*Kv))"
     " - (Omega^2*K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*Kv*h1^2) + Ctheta*w_x/Ktheta"
     " + Cphi*w_x/(Kv*h1^2) + J1*Cphi*w_x^3/(Ktheta*K1*h1^2) + Cv*w_x/Kv"
     " + J1*Kphi*Cv*w_x^3/(Ktheta*Kv*K1*h1^2))"
     " + (K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*K1*h1^2) + Cphi*w_x/(K1*h1^2)"
     " + Kphi*Cv*w_x/(Kv*K1*h1^2))", "terms"},
    // swap two symbols
    {"A1.c", "symbols swapped", "Omega^2*(J1*Kv + Cv*Ctheta) - Kv*Kphi/w_x^2", "swap"},
    {"24c", "symbols swapped",
     "(2*zeta_theta*Omega_theta + sigma3)*Omega*A2"
     " - beta2^2*(S3*cos(Phi3 - Phi2) - C3*sin(Phi3 - Phi2))/(2 + eta)"
     " + (1 + eta)*beta2^2*(S4*cos(Phi4 - Phi2) - C4*cos(Phi4 - Phi2))/(2 + eta)", "swap"},
    {"23a", "symbols swapped", "A1^2 + A2^2 + 2*A1*A2*sin(Phi1 - Phi2)", "swap"},
    // drop a factor
    {"28.Bv", "factor dropped", "(7 - 8*nu)/(32*(1 - nu)*rho*R^3)", "factor"},
    {"28.Kphi", "factor dropped", "8*G*R^3/3", "factor"},
    // w_x dropped from one term of a sum: invisible at w_x = 1, caught by the
    // dimension check, which names that term (the majority of the sum agrees).
    {"A2b", "factor w_x dropped (seen only by the dimensions)",
     "(Omega^4*K1*h1^2/Kphi)*(J1*Cphi*w_x^3/(Ktheta*Kv*h1^2) + J1*Cv*w_x^3/(Ktheta*Kv))"
     " - (Omega^2*K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*Kv*h1^2) + Ctheta/Ktheta"
     " + Cphi*w_x/(Kv*h1^2) + J1*Cphi*w_x^3/(Ktheta*K1*h1^2) + Cv*w_x/Kv"
     " + J1*Kphi*Cv*w_x^3/(Ktheta*Kv*K1*h1^2) + Cv*Cphi*Ctheta*w_x^3/(K1*Ktheta*Kv*h1^2))"
     " + (K1*h1^2/Kphi)*(Kphi*Ctheta*w_x/(Ktheta*K1*h1^2) + Cphi*w_x/(K1*h1^2)"
     " + Kphi*Cv*w_x/(Kv*K1*h1^2))", "dimension"},
};

void mutations(const std::vector<ssi::Derived> &ds) {
    for (const Mutation &m : mutations_) {
        ssi::Verdict v = ssi::audit_text(ds, m.label, m.text);
        std::string what = std::string(m.label) + " " + m.kind + ": ";
        check(v.status == "differs", what + "flagged (status " + v.status + ")");
        check(v.detector == m.detector, what + "detector " + v.detector + " (want " + m.detector + ")");
        ssi::Verdict w = ssi::audit_text(ds, m.label, v.corrected);
        check(w.status == "equivalent" && w.dimension_ok,
              what + "correction undoes it (" + w.status + "): " + v.correction);
        if (std::string(m.detector) == "dimension")
            check(v.correction.find("Ctheta/Ktheta by w_x") != std::string::npos,
                  what + "the dimension fix names the corrupted term");
    }
}

// Every label's corrected formula, fed back as the transcription, is
// decided equivalent (not merely "not differs") with consistent dimensions.
void roundtrip(const std::vector<ssi::Derived> &ds) {
    ssi::Auditor au(ds);
    for (const ssi::Verdict &v : au.audit_all({}, false)) {
        check(!v.corrected.empty(), v.label + ": has a corrected formula");
        ssi::Verdict w = au.audit(v.label, v.corrected);
        check(w.status == "equivalent" && w.dimension_ok,
              v.label + ": corrected form fed back is " + w.status + (w.dimension_ok ? "" : " (" + w.dimension_note + ")"));
        // and through the --printed reader, as a user would
        ssi::PrintedFile pf = ssi::read_printed(v.label + ": " + v.corrected + "\n", au);
        check(pf.errors.empty() && pf.text.at(v.label) == v.corrected, v.label + ": --printed line read back");
    }
}

// The probes of issue 12, each with the verdict it must get.
void probes(const std::vector<ssi::Derived> &ds) {
    ssi::Auditor au(ds);
    auto reaudit_ok = [&](const ssi::Verdict &v) {
        return !v.corrected.empty() && au.audit(v.label, v.corrected).status == "equivalent";
    };
    // (27) with eta + 1: the factor detector once applied the ratio of the squares.
    ssi::Verdict v = au.audit("27", "eta*Omega_theta/(eta + 1)");
    check(v.status == "differs" && reaudit_ok(v), "27 with (eta + 1): differs, corrected form re-audits equivalent (" +
          v.detector + ": " + v.correction + ")");
    // (25b) with the square dropped: once "no dimension for w", now the exponent detector.
    v = au.audit("25b", "-(A/pi)*(1 - alpha)*sin(thstar)");
    check(v.status == "differs" && v.detector == "exponent" && reaudit_ok(v), "25b without the square: " + v.detector +
          ", " + v.correction);
    // B_phi with R^4: the whole formula has dimension L, the quantity 1.
    v = au.audit("28.Bphi", "3*(1 - nu)*Iphi/(8*rho*R^4)");
    check(!v.dimension_ok && v.dimension_note.find("the quantity 1") != std::string::npos,
          "28.Bphi with R^4: dimension_ok false (" + v.dimension_note + ")");
    check(v.status == "differs" && v.detector == "exponent" && reaudit_ok(v), "28.Bphi with R^4: exponent detector, corrected form re-audits equivalent");
    v = au.audit("28.Bphi", "3*(1 - nu)*Iphi/(8*rho*R^5)");
    check(v.status == "equivalent" && v.dimension_ok, "28.Bphi as derived: equivalent, dimensions ok");
    // A3a: only inconsistent readings of K0 fit.
    v = au.audit("A3a", ssi::printed_formulas()[7].text);
    check(v.status == "equivalent_after_inconsistent_reading" && v.readings_tried == 243 && v.readings_fitting == 12 &&
          v.readings_fitting_consistent == 0,
          "A3a: equivalent_after_inconsistent_reading, 12 of 243 fit (" + v.status + ", " +
          std::to_string(v.readings_fitting) + " of " + std::to_string(v.readings_tried) + ")");
    // A consistent reading is reported as such.
    v = au.audit("A1.a", "Omega^2*(J1*K0 + Cphi*Ctheta) - K0*Ktheta/w_x^2");
    check(v.status == "equivalent_after_reading" && v.reading == "K0 read as Kphi",
          "A1.a with K0 for Kphi twice: " + v.status + " (" + v.reading + ")");
    // A line that does not parse: verdict unparsed, one line of message.
    v = au.audit("A1.a", "Omega^2*(J1*Kphi + Cphi*Ctheta - Kphi*Ktheta/w_x^2");
    check(v.status == "unparsed" && v.correction.find("parse error") != std::string::npos &&
          v.correction.find('\n') == std::string::npos, "unbalanced bracket: unparsed (" + v.correction + ")");
    v = au.audit("A1.b", "foo*Omega");
    check(v.status == "differs" && v.detector == "unknown symbol" && v.corrected.empty(), "unknown symbol: " + v.correction);
    // The reader: unknown labels and lines without a label are errors of the file.
    ssi::PrintedFile pf = ssi::read_printed("# comment\n\n27: eta\nnolabel\nZZ: 1\n28.Kv : 1 + \n", au);
    check(pf.errors.size() == 2 && pf.text.size() == 2 && pf.text.at("28.Kv") == "1 +",
          "read_printed: 2 errors, 2 labels (" + std::to_string(pf.errors.size()) + ", " + std::to_string(pf.text.size()) + ")");
    std::map<std::string, std::string> ov = {{"28.Kv", "1 +"}, {"27", "eta*Omega_theta/(eta + 2)"}};
    auto vs = au.audit_all(ov, false);
    check(vs.size() == ssi::printed_formulas().size(), "--printed: every label still audited");
    for (auto &w : vs) {
        if (w.label == "28.Kv") check(w.status == "unparsed", "--printed: the bad line is unparsed, the rest goes on");
        if (w.label == "28.Cv") check(w.status == "equivalent", "--printed: unnamed labels keep the built-in form");
    }
}

// Mutations of a transcription, as text (the mistakes a user makes).
std::vector<std::pair<std::string, std::string>> mutants(const std::string &t) {
    std::vector<std::pair<std::string, std::string>> out;
    // depth-0 term boundaries
    std::vector<size_t> ops;
    int depth = 0;
    for (size_t i = 0; i < t.size(); ++i) {
        if (t[i] == '(') ++depth; else if (t[i] == ')') --depth;
        else if (depth == 0 && i > 0 && (t[i] == '+' || t[i] == '-') && t[i - 1] == ' ') ops.push_back(i - 1);
    }
    if (!ops.empty()) {
        size_t a = ops[0], b = ops.size() > 1 ? ops[1] : t.size();
        out.push_back({"term dropped", t.substr(0, a) + t.substr(b)});
        out.push_back({"term duplicated", t.substr(0, b) + t.substr(a, b - a) + t.substr(b)});
        out.push_back({"first term dropped", t.substr(ops[0] + 3)});
    } else {
        out.push_back({"term duplicated", t + " + " + t});
    }
    // identifiers (not functions)
    std::vector<std::pair<size_t, size_t>> ids;
    for (size_t i = 0; i < t.size();) {
        if (std::isalpha((unsigned char)t[i]) && (i == 0 || !std::isalnum((unsigned char)t[i - 1]))) {
            size_t j = i;
            while (j < t.size() && (std::isalnum((unsigned char)t[j]) || t[j] == '_')) ++j;
            if (j >= t.size() || t[j] != '(') ids.push_back({i, j - i});
            i = j;
        } else ++i;
    }
    if (ids.size() >= 2) {
        auto [a, la] = ids.front();
        auto [b, lb] = ids.back();
        std::string s = t.substr(0, a) + t.substr(b, lb) + t.substr(a + la, b - a - la) + t.substr(a, la) + t.substr(b + lb);
        out.push_back({"symbols swapped", s});
    }
    if (!ids.empty()) {
        std::string s = t;
        s.replace(ids[0].first, ids[0].second, "zz9");
        out.push_back({"unknown symbol", s});
    }
    size_t caret = t.find('^');
    if (caret != std::string::npos) {
        std::string s = t;
        s.insert(caret + 1, "1");   // ^2 -> ^12
        out.push_back({"exponent changed", s});
        s = t;
        s.erase(caret, 2);          // ^2 dropped
        out.push_back({"exponent dropped", s});
    }
    size_t close = t.rfind(')');
    if (close != std::string::npos) out.push_back({"bracket unbalanced", t.substr(0, close) + t.substr(close + 1)});
    out.push_back({"bracket opened", "(" + t});
    out.push_back({"truncated", t.substr(0, t.size() / 2)});
    return out;
}

void mutated(const std::vector<ssi::Derived> &ds) {
    ssi::Auditor au(ds);
    int n = 0, crashes = 0, unparsed = 0, differs = 0, equivalent = 0, bad_corrections = 0;
    double worst = 0;
    std::string worst_what;
    for (const ssi::PrintedFormula &pf : ssi::printed_formulas()) {
        for (auto &[kind, text] : mutants(pf.text)) {
            ++n;
            auto t0 = std::chrono::steady_clock::now();
            ssi::Verdict v;
            try {
                v = au.audit(pf.label, text);
            } catch (const std::exception &e) {
                ++crashes;
                check(false, pf.label + " " + kind + ": threw " + e.what());
                continue;
            }
            double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            if (dt > worst) { worst = dt; worst_what = pf.label + " " + kind; }
            if (v.status == "unparsed") {
                ++unparsed;
                if (v.correction.empty() || v.correction.find('\n') != std::string::npos)
                    check(false, pf.label + " " + kind + ": parse error is not one line");
            } else if (v.status == "differs") {
                ++differs;
                if (!v.corrected.empty() && au.audit(pf.label, v.corrected).status != "equivalent") {
                    ++bad_corrections;
                    check(false, pf.label + " " + kind + ": reported correction does not re-audit equivalent: " + v.corrected);
                }
            } else if (v.status.rfind("equivalent", 0) == 0) {
                ++equivalent;
            } else {
                check(false, pf.label + " " + kind + ": no verdict (status '" + v.status + "')");
            }
        }
    }
    std::printf("%d mutated transcriptions: %d unparsed, %d differs, %d equivalent; slowest %.2f s (%s)\n", n, unparsed,
                differs, equivalent, worst, worst_what.c_str());
    check(crashes == 0, "no mutation throws");
    check(bad_corrections == 0, "every reported correction re-audits equivalent");
    check(worst < 10.0, "every formula decided within 10 s");
    check(n > 250 && unparsed > 0 && differs > 0, "the mutations reach both the parser and the detectors");
}

} // namespace

int main(int argc, char **argv) {
    const char *modes[] = {"corrections", "mutations", "roundtrip", "probes", "mutated"};
    void (*run[])(const std::vector<ssi::Derived> &) = {corrections, mutations, roundtrip, probes, mutated};
    int mode = -1;
    for (int i = 0; i < 5; ++i) if (argc == 2 && !std::strcmp(argv[1], modes[i])) mode = i;
    if (mode < 0) {
        std::fprintf(stderr, "usage: test_audit corrections|mutations|roundtrip|probes|mutated\n");
        return 2;
    }
    std::vector<ssi::Derived> ds = derive_all();
    run[mode](ds);
    std::printf("%d failure(s)\n", failures);
    return failures ? 1 : 0;
}
