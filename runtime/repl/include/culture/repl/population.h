#pragma once
// Random agents drawn from a culture's `population` block: each feature from its distribution,
// then draws that break a `require` constraint are rejected and drawn again. Deterministic for
// a seed (culture::base::Rng).

#include "culture/model/culture.h"
#include "culture/base/rng.h"
#include "culture/repl/agent_spec.h"

#include <string>

namespace culture::repl {

// Draws one agent named `name`. Without a declared population every feature is uniform over its
// domain. Fails (naming the constraint) when 10000 draws in a row are all rejected.
Parsed<model::Agent> draw_agent(const model::Culture& culture, std::string name, base::Rng& rng);

} // namespace culture::repl
