#pragma once
// The random strategy's generator: the project's deterministic xoshiro256** (culture/random),
// seeded per dialogue so a dialogue is reproducible from its seed alone.

#include "culture/random/rng.h"

namespace culture::dialogue {

using DialogueRng = culture::random::Rng;

} // namespace culture::dialogue
