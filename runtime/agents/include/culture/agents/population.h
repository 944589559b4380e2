#pragma once
// Random agents drawn from a culture's population: the one drawer of the project, used by
// `culture play`, the REPL, the benchmarks, the study and the simulator.
//
// The rules, each defined once here:
//  - A feature's distribution is the population's, when the culture declares one. A feature
//    without a distribution takes its `default` when it has one, and is otherwise uniform over
//    its domain (so the paper's random cultures, which declare nothing but the features, draw
//    every feature uniformly). The compiler writes the same rule into compiled populations.
//  - Draws that break a `require` constraint are rejected and drawn again; 10000 rejections in a
//    row are an error naming the constraint, never a hang.
//  - Seeding: agent k of trial t of a run seeded s is drawn from its own generator seeded
//    agent_seed(s, t, k), a pure function. A trial's population is therefore the same whatever
//    the number of threads, the order in which trials run or how a run is split into shards.

#include "culture/agents/agent_spec.h"
#include "culture/base/rng.h"
#include "culture/model/culture.h"

#include <cstdint>
#include <string>
#include <vector>

namespace culture::agents {

// The seed of agent `agent` of trial `trial` of a run seeded `run_seed` (splitmix64-derived).
std::uint64_t agent_seed(std::uint64_t run_seed, std::uint64_t trial, std::uint64_t agent);

// The distribution feature `f` is drawn from (see the rules above).
model::Distribution feature_distribution(const model::Culture& culture, model::FeatureId f);

// One value of a feature drawn from a distribution (before the constraints).
model::Value draw_value(const model::Feature& feature, const model::Distribution& dist,
                        base::Rng& rng);

// Draws one agent named `name` from `rng` (the low-level form: the caller owns the stream).
Parsed<model::Agent> draw_agent(const model::Culture& culture, std::string name, base::Rng& rng);

// Draws agent `agent` of trial `trial` of a run: draw_agent with agent_seed(run_seed, trial,
// agent).
Parsed<model::Agent> draw_agent(const model::Culture& culture, std::string name,
                                std::uint64_t run_seed, std::uint64_t trial, std::uint64_t agent);

// The `count` agents of trial `trial`, named "agent0", "agent1", ...: agent k is
// draw_agent(culture, "agent<k>", run_seed, trial, k).
Parsed<std::vector<model::Agent>> draw_population(const model::Culture& culture, std::size_t count,
                                                  std::uint64_t run_seed, std::uint64_t trial);

} // namespace culture::agents
