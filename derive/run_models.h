// ssi-derive --model FILE ... --out DIR (run_models.cpp).  Returns the exit
// status: 0, 2 for a bad model file (one file:line message, nothing
// written), 1 for any other failure.
#ifndef SSI_RUN_MODELS_H
#define SSI_RUN_MODELS_H

#include <string>
#include <vector>

namespace ssi {
int run_models(const std::vector<std::string> &files, const std::string &out);
}

#endif
