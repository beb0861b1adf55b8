// C99 emission of declared models (emit_model.cpp): the per-model sources,
// generated/ssi_models.h and the registry, as (file name, text) pairs.
#ifndef SSI_EMIT_MODEL_H
#define SSI_EMIT_MODEL_H

#include "reduce.h"
#include "ssi_derive.h"

#include <string>
#include <utility>
#include <vector>

namespace ssi {

std::vector<std::pair<std::string, std::string>>
emit_models(const std::vector<ReducedModel> &rs, EmitStats &st);

} // namespace ssi

#endif
