#pragma once
// Verification of witnesses (`culture solve --check`, property tests): definition-level checks
// written against Dung's definitions, not against the search. All polynomial except
// is_preferred, is_semi_stable, is_stage and is_ideal, whose maximality halves are SAT calls ("is
// there a complete extension strictly containing the set?"); the property tests pin it against
// brute-force enumeration.

#include "culture/argu/framework.h"
#include "culture/argu/task.h"

#include <span>
#include <string>

namespace culture::argu {

bool is_conflict_free(const Framework& af, const Bitset& set);
bool is_admissible(const Framework& af, const Bitset& set);
bool is_complete(const Framework& af, const Bitset& set);
bool is_stable(const Framework& af, const Bitset& set);
bool is_grounded(const Framework& af, const Bitset& set);
bool is_preferred(const Framework& af, const Bitset& set);
// Range = the set plus what it attacks. Maximality is one SAT call each.
bool is_semi_stable(const Framework& af, const Bitset& set);
bool is_stage(const Framework& af, const Bitset& set);
// Admissible and equal to the largest admissible set of the arguments that no admissible set
// attacks (one SAT call per argument, then the naive fixpoint).
bool is_ideal(const Framework& af, const Bitset& set);
bool is_extension(const Framework& af, Semantics semantics, const Bitset& set);

Bitset to_bitset(const Framework& af, std::span<const NodeId> members);

} // namespace culture::argu
