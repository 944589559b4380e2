#pragma once
// Random alteroceptive cultures and agents for the paper's experiment, in two readings:
//   authors  as the paper's authors generated them (runtime/SEMANTICS.md, section 5): argument 0
//            is the motion; each attack sample picks a target already connected and an attacker
//            of higher index, then a transitive step; never-connected arguments are dropped; one
//            cost per argument shared by its hypothesis and fact (about 790 distinct attacks);
//   paper    as the paper's text reads: every argument in one connected component (a random
//            spanning tree first), then distinct random attacks higher -> lower index up to
//            `attacks` in all, no transitive step, the hypothesis and the fact of an argument
//            each with its own cost (the language gives one cost per argument form: the
//            proponent's and opponent's copies of a form share it).
// In both, each non-motion argument gets one int feature f<i> in 0..1000, a fact verifier
// `self.f_i > other.f_i` and a hypothesis that always holds, and the motion costs 0; then
// model::expand. Deterministic for a seed on every platform (culture/base/rng.h). Agents of
// these cultures come from agents::draw_population, whose declared uniform population draws
// each feature uniformly over its domain.

#include "culture/model/culture.h"

#include <cstdint>
#include <vector>

namespace culture::random {

enum class Convention : std::uint8_t { Authors, Paper };

struct RandomCultureOptions {
    Convention convention = Convention::Authors;
    std::uint32_t arguments = 50;       // including the motion, before dropping unconnected ones
    std::uint32_t attack_samples = 400; // authors: samples; paper: distinct attacks in all
    std::int32_t min_cost = 1, max_cost = 20; // one cost per non-motion argument, all 4 nodes
    model::Value feature_max = 1000;          // features are int 0..feature_max
};

// The largest and smallest attack counts the paper convention accepts for `arguments`:
// arguments - 1 (a spanning tree) .. arguments (arguments - 1) / 2 (every higher -> lower pair).
std::uint64_t paper_min_attacks(std::uint32_t arguments);
std::uint64_t paper_max_attacks(std::uint32_t arguments);

// Throws std::invalid_argument when the paper convention's attack count is out of range.
model::Culture random_culture(std::uint64_t seed, const RandomCultureOptions& options = {});

} // namespace culture::random
