// Audit of the paper's printed algebra against the derivation: the
// transcriptions of printed.cpp are parsed, read, checked exactly and, where
// wrong, corrected automatically; the impact of each erratum is measured.
#ifndef SSI_AUDIT_H
#define SSI_AUDIT_H

#include "ssi_derive.h"

#include <map>
#include <memory>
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

// ---- the audit (audit_*.cpp) -----------------------------------------------------
struct ImpactCase {
    std::string structure;        // "tall (h1/R = 4)" ...
    bool ok = false;              // both sweeps produced peaks
    int failed_ref = 0, failed_printed = 0;   // Omega points without convergence
    double ref[5] = {0, 0, 0, 0, 0};     // peak A1, peak A2, max A3, max A4, Omega at peak A1
    double printed[5] = {0, 0, 0, 0, 0};
};

struct Verdict {
    std::string label, quantity;
    // equivalent | equivalent_after_reading (of an undefined symbol, read
    // alike wherever it is printed) | equivalent_after_inconsistent_reading
    // (only readings that give one printed symbol several meanings fit) |
    // differs | unparsed (the correction field holds the parse error)
    std::string status;
    std::string reading;      // the reading used ("" when none was needed)
    int readings_tried = 1;   // candidate readings of the undefined symbols
    int readings_fitting = 0, readings_fitting_consistent = 0;   // of them, equivalent
    std::string detector;     // which detector found the correction
    std::string correction;   // what is wrong and how to fix it, in words
    // The corrected formula in the transcription language, re-audited
    // equivalent; "" when no correction survived the re-audit (or unparsed).
    std::string corrected;
    bool dimension_ok = true;
    std::string dimension_note;
    std::string printed_text; // the transcription
    std::string derived_text; // the reference, as GiNaC prints it
    std::vector<std::string> notes;   // further findings (limits, variants, ...)
    bool used_by_solver = false;
    std::string impact_reason;
    std::vector<ImpactCase> impact;
};

// The auditor: transcriptions parsed and references built once, then any
// number of formulas audited against them.  No input throws: a text that
// does not parse gets status "unparsed", any other failure "differs" with
// "no single correction found", and each formula is bounded in time.
class Auditor {
public:
    explicit Auditor(const std::vector<Derived> &ds);   // needs the paper and rotary variants
    ~Auditor();
    Auditor(const Auditor &) = delete;
    Auditor &operator=(const Auditor &) = delete;
    bool has_label(const std::string &label) const;
    // One transcription text in place of the printed one for label.
    Verdict audit(const std::string &label, const std::string &text) const;
    // Every label; overrides (label -> text) replace the built-in
    // transcription.  With impact = false the spectra are not solved.
    std::vector<Verdict> audit_all(const std::map<std::string, std::string> &overrides, bool impact) const;
    const std::vector<std::string> &normalisation_notes() const;
private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Audits every printed formula against the derivation ds (variants()).
std::vector<Verdict> audit_all(const std::vector<Derived> &ds, bool impact);
// One transcription text in place of the printed one for label.
Verdict audit_text(const std::vector<Derived> &ds, const std::string &label, const std::string &text);

// A user's transcription (--printed FILE): "label: expression" a line.
struct PrintedFile {
    std::map<std::string, std::string> text;   // label -> expression, as written
    std::vector<std::string> errors;           // "line N: ..." (unknown label, no colon)
};
PrintedFile read_printed(const std::string &content, const Auditor &au);

// Writes the JSON (top-level array, one object per label) and the markdown
// report; an empty path skips that output.  printed_path: a --printed file
// ("" for the built-in transcription).  Returns 0 on success, 1 when an
// output cannot be written or the --printed file has lines in error.
int run_audit(const std::vector<Derived> &ds, const std::string &json_path, const std::string &md_path,
              const std::string &printed_path = "");

} // namespace ssi

#endif
