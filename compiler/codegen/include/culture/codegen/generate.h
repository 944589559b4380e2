#pragma once
// Culture IR -> model::Culture: verifier bytecode (one chunk per verifier, max_stack computed,
// line table filled), disclosure sets, agents, population, and the alteroceptive expansion
// (model::expand, whose canonical order is the contract with the runtime).

#include "culture/diagnostics/source.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

namespace culture::codegen {

model::Culture generate(const ir::Culture& culture, const diagnostics::SourceManager& sources);

} // namespace culture::codegen
