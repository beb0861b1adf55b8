// The text layer of a model file (modelfile_text.h): comments, continuation
// lines, includes, and decimal literals made exact for GiNaC.
#include "modelfile_text.h"
#include "modelfile.h"

#include <cctype>
#include <fstream>

namespace ssi {

std::string model_trim(const std::string &s) {
    size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
    return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

// Strips a comment (outside double quotes) and joins continuation lines
// ending in '\'.  `include FILE` is expanded in place, relative to the file.
void model_read_lines(const std::string &path, std::vector<ModelLine> &out,
                      std::vector<std::string> &sources, int depth, const std::string &from,
                      int from_line) {
    if (depth > 4) throw ModelError(from, from_line, "include nested deeper than 4 levels");
    std::ifstream in(path);
    if (!in) {
        if (from.empty()) throw ModelError(path, 0, "cannot read the model file");
        throw ModelError(from, from_line, "cannot read included file '" + path + "'");
    }
    sources.push_back(path);
    std::string raw, acc;
    int no = 0, start = 0;
    while (std::getline(in, raw)) {
        ++no;
        bool q = false;
        size_t cut = raw.size();
        for (size_t i = 0; i < raw.size(); ++i) {
            if (raw[i] == '"') q = !q;
            if (raw[i] == '#' && !q) { cut = i; break; }
        }
        std::string t = model_trim(raw.substr(0, cut));
        if (acc.empty()) start = no;
        if (!t.empty() && t.back() == '\\') {
            acc += t.substr(0, t.size() - 1) + " ";
            continue;
        }
        acc += t;
        std::string full = model_trim(acc);
        acc.clear();
        if (full.empty()) continue;
        if (full.rfind("include ", 0) == 0) {
            std::string f = model_trim(full.substr(8));
            if (f.size() >= 2 && f.front() == '"' && f.back() == '"') f = f.substr(1, f.size() - 2);
            std::string dir = path.find('/') == std::string::npos
                                  ? std::string(".") : path.substr(0, path.rfind('/'));
            model_read_lines(dir + "/" + f, out, sources, depth + 1, path, start);
            continue;
        }
        out.push_back({path, full, start});
    }
    if (!acc.empty()) throw ModelError(path, start, "continuation '\\' at the end of the file");
}

// Decimal literals become exact rationals, so the derivation's exact
// checks see exact numbers: "0.288" -> "(288/1000)".
std::string model_exact_literals(const std::string &s) {
    std::string r;
    for (size_t i = 0; i < s.size();) {
        bool start = std::isdigit(static_cast<unsigned char>(s[i]))
                     && (i == 0 || !(std::isalnum(static_cast<unsigned char>(s[i - 1])) || s[i - 1] == '_'));
        if (!start) { r += s[i++]; continue; }
        size_t j = i;
        while (j < s.size() && std::isdigit(static_cast<unsigned char>(s[j]))) ++j;
        std::string whole = s.substr(i, j - i), frac;
        if (j < s.size() && s[j] == '.') {
            size_t k = j + 1;
            while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
            frac = s.substr(j + 1, k - j - 1);
            j = k;
        }
        long ex10 = 0;
        if (j < s.size() && (s[j] == 'e' || s[j] == 'E')) {
            size_t k = j + 1;
            if (k < s.size() && (s[k] == '+' || s[k] == '-')) ++k;
            if (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) {
                while (k < s.size() && std::isdigit(static_cast<unsigned char>(s[k]))) ++k;
                ex10 = std::stol(s.substr(j + 1, k - j - 1));
                j = k;
            }
        }
        std::string num = whole + frac;
        long scale = ex10 - static_cast<long>(frac.size());
        if (scale >= 0) r += "(" + num + std::string(static_cast<size_t>(scale), '0') + ")";
        else r += "(" + num + "/1" + std::string(static_cast<size_t>(-scale), '0') + ")";
        i = j;
    }
    return r;
}

} // namespace ssi
