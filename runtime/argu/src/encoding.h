#pragma once
// Propositional encodings of labellings (Caminada): for each argument x two variables,
// in(x) = x + 1 and out(x) = n + x + 1; undecided is neither. A model of the complete encoding
// is exactly a complete labelling:
//   in(x)  <-> every attacker is out        out(x) <-> some attacker is in
// The stable encoding adds in(x) or out(x) for every x. The conflict-free encoding keeps only
//   in(x) -> no attacker is in              out(x) <-> some attacker is in
// so that its models are the conflict-free sets with out = what they attack. The range
// variables range(x) = 2n + x + 1 stand for in(x) or out(x) (semi-stable and stage semantics
// maximise the range).

#include "culture/argu/framework.h"
#include "sat_solver.h"

#include <vector>

namespace culture::argu {

struct LabellingVars {
    std::uint32_t n = 0;
    int in(NodeId x) const { return static_cast<int>(x) + 1; }
    int out(NodeId x) const { return static_cast<int>(n + x) + 1; }
    int range(NodeId x) const { return static_cast<int>(2 * n + x) + 1; }
};

// The set of labellings a search ranges over.
enum class Base : std::uint8_t { Complete, Stable, ConflictFree };

LabellingVars encode_complete(const Framework& af, SatSolver& sat);
LabellingVars encode_conflict_free(const Framework& af, SatSolver& sat);
void add_stable_clauses(const Framework& af, const LabellingVars& v, SatSolver& sat);
// Reserves the range variables and defines range(x) <-> in(x) or out(x).
void add_range_clauses(const Framework& af, const LabellingVars& v, SatSolver& sat);

// The in-set of the last model, ascending.
std::vector<NodeId> model_in_set(const Framework& af, const LabellingVars& v, const SatSolver& sat);

} // namespace culture::argu
