#pragma once
// Culture IR -> model::Culture: verifier bytecode (one chunk per verifier, max_stack computed,
// line table filled), disclosure sets, agents, population, and the alteroceptive expansion
// (model::expand, whose canonical order is the contract with the runtime).

#include "culture/diagnostics/source.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

#include <vector>

namespace culture::codegen {

// verifier_ranges, when given, receives the source range of each chunk's verifier (an empty
// range for the constant `true` of a missing hypothesis): the compiled culture keeps only
// where a verifier starts, and exports from source want its text.
model::Culture generate(const ir::Culture& culture, const diagnostics::SourceManager& sources,
                        std::vector<diagnostics::SourceRange>* verifier_ranges = nullptr);

} // namespace culture::codegen
