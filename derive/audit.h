// Audit of the paper's printed algebra against the derivation: the
// transcriptions of printed.cpp are parsed, read, checked exactly and, where
// wrong, corrected automatically; the impact of each erratum is measured.
#ifndef SSI_AUDIT_H
#define SSI_AUDIT_H

#include "ssi_derive.h"

#include <string>
#include <vector>

namespace ssi {

// ---- the transcriptions (printed.cpp) ---------------------------------------
// One printed formula as transcribed, in a small expression language:
// + - * / ^, parentheses, sin cos sqrt acos, pi, decimal numbers (exact).
// The paper's solidus convention (everything after "/" up to the end of the
// term is the denominator) is made explicit with parentheses.
struct PrintedFormula {
    std::string label;     // "A3b", "28.Kv", ...
    std::string quantity;  // "sigma2", ...
    std::string text;      // as printed; for equations LHS - RHS
    bool equation;         // true: "= 0" form, any nonzero constant multiple is right
};
const std::vector<PrintedFormula> &printed_formulas();
// theta* = acos[(A - 2)/A] under (25b), as printed.
const std::string &printed_theta_star();

// A symbol the paper never defines, with the defined symbols it may stand for.
struct ReadingRule {
    std::string symbol;                  // as transcribed, e.g. "K0"
    std::vector<std::string> candidates; // tried in this order
    std::string why;
};
const std::vector<ReadingRule> &reading_rules();

// ---- the audit (audit.cpp) -----------------------------------------------------
struct ImpactCase {
    std::string structure;        // "tall (h1/R = 4)" ...
    bool ok = false;              // both sweeps produced peaks
    int failed_ref = 0, failed_printed = 0;   // Omega points without convergence
    double ref[5] = {0, 0, 0, 0, 0};     // peak A1, peak A2, max A3, max A4, Omega at peak A1
    double printed[5] = {0, 0, 0, 0, 0};
};

struct Verdict {
    std::string label, quantity;
    std::string status;       // equivalent | equivalent_after_reading | differs
    std::string reading;      // the reading used ("" when none was needed)
    std::string detector;     // which detector found the correction
    std::string correction;   // what is wrong and how to fix it, in words
    std::string corrected;    // the corrected formula, in the transcription language
    bool dimension_ok = true;
    std::string dimension_note;
    std::string printed_text; // the transcription
    std::string derived_text; // the reference, as GiNaC prints it
    std::vector<std::string> notes;   // further findings (limits, variants, ...)
    bool used_by_solver = false;
    std::string impact_reason;
    std::vector<ImpactCase> impact;
};

// Audits every printed formula against the derivation ds (variants()).
// With impact = false the spectra are not solved (used by the tests).
std::vector<Verdict> audit_all(const std::vector<Derived> &ds, bool impact);

// Audits one transcription text in place of the printed one for label (the
// same reference, readings and detectors).  Used to check corrections and
// by the mutation tests.
Verdict audit_text(const std::vector<Derived> &ds, const std::string &label,
                   const std::string &text);

// Writes the JSON (top-level array, one object per label) and the markdown
// report; an empty path skips that output.  Returns 0 on success.
int run_audit(const std::vector<Derived> &ds, const std::string &json_path,
              const std::string &md_path);

} // namespace ssi

#endif
