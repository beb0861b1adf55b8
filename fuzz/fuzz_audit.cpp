// fuzz: libFuzzer harness for the audit of a user's transcription
// (derive/audit_*.cpp): the input is a --printed file ("label: expression"
// lines), seeded by fuzz/corpus/audit with every built-in transcription.
// Checks the promises of issue 12: no exception escapes, every line gets a
// verdict or a one-line parse error, and a reported correction re-audits
// equivalent.  Hangs are libFuzzer's -timeout.
#include "audit.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

namespace {

std::unique_ptr<ssi::Auditor> auditor;
std::vector<ssi::Derived> derived;

void require(bool ok, const std::string &what) {
    if (ok) return;
    std::fprintf(stderr, "fuzz CHECK failed: %s\n", what.c_str());
    std::abort();
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int *, char ***) {
    for (const ssi::Variant &v : ssi::variants())
        if (v.name == "paper" || v.name == "rotary") derived.push_back(ssi::derive_variant(v));
    auditor = std::make_unique<ssi::Auditor>(derived);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
    if (size > 4096) return 0;
    std::string in(reinterpret_cast<const char *>(data), size);
    ssi::PrintedFile pf;
    try {
        pf = ssi::read_printed(in, *auditor);
    } catch (const std::exception &e) {
        require(false, std::string("read_printed threw: ") + e.what());
    }
    int n = 0;
    for (auto &[label, text] : pf.text) {
        if (++n > 4) break;   // a few formulas per input keep each run short
        ssi::Verdict v;
        try {
            v = auditor->audit(label, text);
        } catch (const std::exception &e) {
            require(false, label + ": audit threw: " + e.what());
        }
        bool known = v.status == "unparsed" || v.status == "differs" || v.status == "equivalent" ||
                     v.status == "equivalent_after_reading" || v.status == "equivalent_after_inconsistent_reading";
        require(known, label + ": no verdict, status '" + v.status + "'");
        if (v.status == "unparsed")
            require(!v.correction.empty() && v.correction.find('\n') == std::string::npos,
                    label + ": parse error is not one line");
        if (v.status == "differs" && !v.corrected.empty()) {
            ssi::Verdict w = auditor->audit(label, v.corrected);
            require(w.status == "equivalent", label + ": correction '" + v.corrected + "' re-audits " + w.status);
        }
    }
    return 0;
}
