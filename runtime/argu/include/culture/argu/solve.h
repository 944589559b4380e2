#pragma once
// The general solver behind `culture solve`: every ICCMA task with its witness. Slower paths
// (witness construction, enumeration) live here; the hot acceptance queries are in
// acceptance.h. Scales to ICCMA-size frameworks (10^5 arguments): the exact search runs a
// CEGAR loop over the CaDiCaL SAT solver on the part the shortcuts leave undecided.

#include "culture/argu/framework.h"
#include "culture/argu/task.h"

#include <functional>
#include <optional>
#include <vector>

namespace culture::argu {

using Extension = std::vector<NodeId>; // ascending

struct Decision {
    bool accepted = false;
    // DC YES: an extension containing the argument. DS NO: an extension without it.
    // (DS-ST YES when there is no stable extension has no witness.)
    std::optional<Extension> witness;
};

// DC-* and DS-* tasks.
Decision decide(const Framework& af, Task task, NodeId query);

// SE-*: one extension, or nullopt when there is none (only possible for stable).
std::optional<Extension> some_extension(const Framework& af, Semantics semantics);

// The ideal extension: the largest admissible set contained in every preferred extension.
Extension ideal_extension(const Framework& af);

// EE-* (CO, PR, ST, GR; see is_supported): calls `visit` on every extension (each once, in no
// promised order) until it returns false. Returns the number visited. Throws std::invalid_argument
// for other semantics.
std::size_t each_extension(const Framework& af, Semantics semantics,
                           const std::function<bool(const Extension&)>& visit);

} // namespace culture::argu
