// C99 emission of declared models (emit_model.cpp): the per-model sources,
// generated/ssi_models.h and the registry, as (file name, text) pairs.
#ifndef SSI_EMIT_MODEL_H
#define SSI_EMIT_MODEL_H

#include "reduce.h"
#include "ssi_derive.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace ssi {

// One model's emission: its source text and what the shared files need.
struct ModelText {
    std::string name, description, text;
    std::vector<std::string> sources;
    long before = 0, after = 0;   // operations before and after CSE
    std::array<int, 8> maxima{};  // nz, ne, nf, n_in, np, nsigma, nout, nforms
};

ModelText emit_model_text(const ReducedModel &r);

// A ModelText through a pipe (ssi-derive derives each model in a process
// of its own, so its output does not depend on the other models).
std::string serialize(const ModelText &t);
ModelText deserialize(const std::string &s);

// Every ModelText -> the per-model sources (each self-contained, so a
// firmware links one), generated/ssi_models.h and the registry, as
// (file name, text) pairs.
std::vector<std::pair<std::string, std::string>>
assemble_models(const std::vector<ModelText> &ms, EmitStats &st);

} // namespace ssi

#endif
