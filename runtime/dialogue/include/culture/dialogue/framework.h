#pragma once
// A culture's alteroceptive expansion as a plain argumentation framework. The mapping lives
// here, with the objective that uses it, so that the solver (culture_argu) takes plain
// frameworks and knows nothing of cultures, as ICCMA solvers do.

#include "culture/argu/framework.h"
#include "culture/model/culture.h"

namespace culture::dialogue {

// Arguments are the expansion's nodes (NodeId order), attacks its node_attacks.
argu::Framework framework_of(const model::Culture& culture);

} // namespace culture::dialogue
