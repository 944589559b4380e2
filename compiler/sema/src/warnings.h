#pragma once
// The W0xx analyses over a checked culture: attack cycles, arguments that can never be uttered,
// features no verifier reads, verifiers that can never hold. Linear in the attacks (CSR
// adjacency, iterative graph walks: a 10,000-argument chain must not recurse 10,000 deep).

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"

namespace culture::sema {

void run_warnings(const ir::Culture& culture, diagnostics::Diagnostics& diags);

} // namespace culture::sema
