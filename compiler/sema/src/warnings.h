#pragma once
// The W0xx analyses over a checked culture: attack cycles, arguments that can never be uttered,
// features no verifier reads, verifiers that can never hold. Linear in the attacks (CSR
// adjacency, iterative graph walks: a 10,000-argument chain must not recurse 10,000 deep).

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/syntax/ast.h"

#include <functional>

namespace culture::sema {

// Where the author wrote that `attacker` attacks `target` (the target in its clause).
using AttackSite =
    std::function<diagnostics::SourceRange(ir::ArgumentId attacker, ir::ArgumentId target)>;

// W006: under `accounting per_feature` the arguments' `cost` clauses are ignored (an utterance
// costs the features it newly discloses), and a culture whose features all cost 0 makes every
// utterance free. Reads the AST for the clauses' places.
void warn_accounting(const syntax::Module& main, const ir::Culture& culture,
                     diagnostics::Diagnostics& diags);

void run_warnings(const ir::Culture& culture, const AttackSite& attack_site,
                  diagnostics::Diagnostics& diags);

} // namespace culture::sema
