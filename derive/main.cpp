// ssi-derive: derives sigma, the averaged equations and their Jacobians
// from the model declaration (model.cpp) and writes generated/.
// Usage: ssi-derive --out DIR --variants
//        ssi-derive --out DIR --model derive/models/X.model [--model ...]
//        ssi-derive --audit FILE.json [--audit-md FILE.md] [--printed FILE]
#include "run_models.h"
#include "ssi_derive.h"

#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <sys/personality.h>
#include <unistd.h>

#ifdef SSI_HAVE_AUDIT
#include "audit.h"
#endif

static int usage(const char *why) {
    std::cerr << "ssi-derive: " << why << "\n"
              << "usage: ssi-derive --out DIR --variants [--audit FILE.json] [--audit-md FILE.md]\n"
              << "       ssi-derive --out DIR --model FILE.model [--model ...]\n"
              << "       ssi-derive --audit FILE.json [--audit-md FILE.md] [--printed FILE]\n";
    return 2;
}

// GiNaC orders terms by hash values that mix in addresses of its type
// descriptors, so address-space randomisation changes the order of terms
// from run to run.  Re-executing once without randomisation makes the
// output byte-stable for a given build (checked by generated_up_to_date).
static void stabilise_address_space(char **argv) {
    int cur = personality(0xffffffff);
    if (cur == -1 || (cur & ADDR_NO_RANDOMIZE)) return;
    if (std::getenv("SSI_DERIVE_REEXEC")) {
        std::cerr << "ssi-derive: warning: cannot disable address randomisation; "
                     "term order may vary between runs\n";
        return;
    }
    // Under valgrind /proc/self/exe is the valgrind tool, not ssi-derive:
    // re-executing it would run the tool on our arguments.  valgrind
    // preloads vgpreload_*.so and its tools are named TOOL-ARCH-linux.
    {
        const char *pre = std::getenv("LD_PRELOAD");
        char exe[4096];
        ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
        std::string base = n > 0 ? std::string(exe, static_cast<size_t>(n)) : "";
        base = base.substr(base.find_last_of('/') + 1);
        if ((pre && std::strstr(pre, "vgpreload")) ||
            (base.size() > 6 && base.compare(base.size() - 6, 6, "-linux") == 0)) {
            std::cerr << "ssi-derive: warning: running under valgrind, address "
                         "randomisation left on; term order may vary between runs\n";
            return;
        }
    }
    if (personality(static_cast<unsigned long>(cur) | ADDR_NO_RANDOMIZE) == -1) return;
    setenv("SSI_DERIVE_REEXEC", "1", 1);
    execv("/proc/self/exe", argv);
}

int main(int argc, char **argv) {
    stabilise_address_space(argv);
    std::string out, audit_json, audit_md, printed;
    bool variants = false;
    std::vector<std::string> model_files;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out = argv[++i];
        else if (!std::strcmp(argv[i], "--variants")) variants = true;
        else if (!std::strcmp(argv[i], "--model") && i + 1 < argc) model_files.push_back(argv[++i]);
        else if (!std::strcmp(argv[i], "--audit") && i + 1 < argc) audit_json = argv[++i];
        else if (!std::strcmp(argv[i], "--audit-md") && i + 1 < argc) audit_md = argv[++i];
        else if (!std::strcmp(argv[i], "--printed") && i + 1 < argc) printed = argv[++i];
        else if (!std::strcmp(argv[i], "--help")) { usage("help"); return 0; }
        else return usage((std::string("unknown argument '") + argv[i] + "'").c_str());
    }
    // The audit alone needs neither --out nor --variants.
    bool audit_only = out.empty() && !variants && model_files.empty()
                      && (!audit_json.empty() || !audit_md.empty());
    if (!audit_only && (out.empty() || (!variants && model_files.empty())))
        return usage("--out and --variants or --model are required");
    if (!printed.empty() && audit_json.empty() && audit_md.empty()) return usage("--printed needs --audit");
    // GiNaC orders terms by symbol serial numbers, which count every symbol
    // the process made: a model derivation before the variants' would move
    // their term order, so the two are separate runs (as the build does).
    if (!model_files.empty() && variants)
        return usage("--model and --variants are separate runs (GiNaC's term order depends on what ran before)");
    if (!model_files.empty()) {
        if (!audit_json.empty() || !audit_md.empty()) return usage("--audit is a separate run from --model");
        return ssi::run_models(model_files, out);
    }
    try {
        auto t0 = std::chrono::steady_clock::now();
        std::vector<ssi::Derived> ds;
        for (const ssi::Variant &v : ssi::variants())
            if (!audit_only || v.name == "paper" || v.name == "rotary") ds.push_back(ssi::derive_variant(v));
        auto t1 = std::chrono::steady_clock::now();
        if (!audit_only) {
            std::filesystem::create_directories(out);
            ssi::DerivedDuffing duff = ssi::derive_duffing();
            ssi::EmitStats st = ssi::emit_all(out, ds, duff);
            auto t2 = std::chrono::steady_clock::now();
            std::chrono::duration<double> dd = t1 - t0, de = t2 - t1;
            std::cout << "ssi-derive: derivation " << dd.count() << " s, CSE + emission "
                      << de.count() << " s; operations " << st.before.total() << " -> "
                      << st.after.total() << " after CSE\n";
        }
        if (!audit_json.empty() || !audit_md.empty()) {
#ifdef SSI_HAVE_AUDIT
            auto t3 = std::chrono::steady_clock::now();
            int rc = ssi::run_audit(ds, audit_json, audit_md, printed);
            std::chrono::duration<double> da = std::chrono::steady_clock::now() - t3;
            std::cout << "ssi-derive: audit " << da.count() << " s\n";
            if (rc != 0) return rc;
#else
            std::cerr << "ssi-derive: built without the audit (derive/audit.cpp)\n";
            return 2;
#endif
        }
    } catch (const std::exception &e) {
        std::cerr << "ssi-derive: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
