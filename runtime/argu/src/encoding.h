#pragma once
// Propositional encodings of labellings (Caminada): for each argument x two variables,
// in(x) = x + 1 and out(x) = n + x + 1; undecided is neither. A model of the complete encoding
// is exactly a complete labelling:
//   in(x)  <-> every attacker is out        out(x) <-> some attacker is in
// The stable encoding adds in(x) or out(x) for every x.

#include "culture/argu/framework.h"
#include "sat_solver.h"

#include <vector>

namespace culture::argu {

struct LabellingVars {
    std::uint32_t n = 0;
    int in(NodeId x) const { return static_cast<int>(x) + 1; }
    int out(NodeId x) const { return static_cast<int>(n + x) + 1; }
};

LabellingVars encode_complete(const Framework& af, SatSolver& sat);
void add_stable_clauses(const Framework& af, const LabellingVars& v, SatSolver& sat);

// The in-set of the last model, ascending.
std::vector<NodeId> model_in_set(const Framework& af, const LabellingVars& v, const SatSolver& sat);

} // namespace culture::argu
