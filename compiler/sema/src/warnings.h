#pragma once
// The W0xx analyses over a checked culture: attack cycles, arguments that can never be uttered,
// features no verifier reads, verifiers that can never hold. Linear in the attacks (CSR
// adjacency, iterative graph walks: a 10,000-argument chain must not recurse 10,000 deep).

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"

#include <functional>

namespace culture::sema {

// Where the author wrote that `attacker` attacks `target` (the target in its clause).
using AttackSite =
    std::function<diagnostics::SourceRange(ir::ArgumentId attacker, ir::ArgumentId target)>;

void run_warnings(const ir::Culture& culture, const AttackSite& attack_site,
                  diagnostics::Diagnostics& diags);

} // namespace culture::sema
