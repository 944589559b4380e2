#pragma once
// Random alteroceptive cultures as the paper's authors generated them (runtime/SEMANTICS.md,
// section 5): argument 0 is the motion; each attack sample picks a target already
// connected and an attacker of higher index, then a transitive step; never-connected arguments
// are dropped; each other argument gets one int feature f<i> in 0..1000, a fact verifier
// `self.f_i > other.f_i` and a hypothesis that always holds; then model::expand.
// Deterministic for a seed on every platform (culture/base/rng.h). Agents of these cultures
// come from agents::draw_population, whose declared uniform population draws each feature
// uniformly over its domain.

#include "culture/model/culture.h"

#include <cstdint>
#include <vector>

namespace culture::random {

struct RandomCultureOptions {
    std::uint32_t arguments = 50; // including the motion, before dropping unconnected ones
    std::uint32_t attack_samples = 400;
    std::int32_t min_cost = 1, max_cost = 20; // one cost per non-motion argument, all 4 nodes
    model::Value feature_max = 1000;          // features are int 0..feature_max
};

model::Culture random_culture(std::uint64_t seed, const RandomCultureOptions& options = {});

} // namespace culture::random
