// The text layer of a model file (modelfile_text.cpp): its logical lines
// (comments stripped, continuations joined, includes expanded) and exact
// decimal literals, for the declaration reader in modelfile.cpp.
#ifndef SSI_MODELFILE_TEXT_H
#define SSI_MODELFILE_TEXT_H

#include <string>
#include <vector>

namespace ssi {

// One logical line: the file it comes from and the number of its first
// physical line.
struct ModelLine {
    std::string file, text;
    int no;
};

// s without leading and trailing blanks (space, tab, CR).
std::string model_trim(const std::string &s);

// The logical lines of path, appended to out (path and every included file
// to sources).  depth, from and from_line: the include chain, for errors
// (ModelError); the top call passes 0, "" and 0.
void model_read_lines(const std::string &path, std::vector<ModelLine> &out,
                      std::vector<std::string> &sources, int depth, const std::string &from,
                      int from_line);

// Decimal literals as exact rationals: "0.288" -> "(288/1000)".
std::string model_exact_literals(const std::string &s);

} // namespace ssi

#endif
