#pragma once
// The project's one seeding rule. Everything random in a run (a study, a tournament, the boat
// simulator, an agent drawn by `culture play`) is drawn from a generator seeded by a pure function
// of the run seed and a path of named streams, never of a thread, a shard or the order of work:
//
//   run seed ── Trial t ─────┬─ Agent k              agent k of trial t (agents::agent_seed)
//            │               ├─ Culture              the random culture of trial t (`study random`)
//            │               ├─ Dialogue pro ─ opp ─ strategy hash [─ opponent's strategy hash]
//            │               │                       a study's or tournament's dialogue
//            │               ├─ Scenario             the boat scenario's fleets of trial t
//            │               ├─ Spawn                its Poisson arrivals (sim/scenario.h)
//            │               └─ BoatDialogue p       the dialogue of boat pair p (sim::pair_index)
//            └─ Privacy ─────┬─ Agent k              agent k of the privacy experiment's population
//                            ├─ PrivacyPairs         which pairs of it meet
//                            └─ Dialogue k           its dialogue k
//
// A step down the path is derive_seed(parent, tag << 56 | index): the stream's tag in the top
// byte, the index below it (< 2^56). For a fixed parent, derive_seed is a bijection of the index
// (an odd multiplier, an xor, the splitmix64 finaliser), so two different (stream, index) steps
// from one parent never give one seed: streams are disjoint by construction
// (tests/unit/runtime/seeds_test.cpp). A stream of one seed (Culture, Scenario, Spawn,
// PrivacyPairs) takes the last index, kWhole. The tags of Trial and Agent are 0, so that trial t of
// a run is derive_seed(run, t) and agent k of it derive_seed(trial, k): the rule the studies always
// had.

#include "culture/base/rng.h"

#include <cstdint>

namespace culture::base {

// Streams under a run seed.
enum class RunStream : std::uint8_t {
    Trial = 0x00,   // index: the trial
    Privacy = 0x50, // the boat study's privacy experiment (index 0): a trial of its own kind
};

// Streams under a trial seed (or the privacy experiment's).
enum class TrialStream : std::uint8_t {
    Agent = 0x00,        // index: the agent
    Scenario = 0x10,     // one seed: the boat scenario's fleets (their spreads)
    Spawn = 0x18,        // one seed: the boat scenario's Poisson arrivals
    BoatDialogue = 0x20, // index: the boat pair
    PrivacyPairs = 0x30, // one seed: the pairs the privacy experiment draws
    Dialogue = 0x40,     // index: the proponent (then derive_seed by opponent and strategies)
    Culture = 0xFF,      // one seed: the random culture
};

inline constexpr std::uint64_t kStreamIndexBits = 56;
inline constexpr std::uint64_t kWhole = (std::uint64_t{1} << kStreamIndexBits) - 1;

// One step down the path: `index` of stream `tag` under `parent` (index < 2^56: higher bits
// would reach the tag, so they are a programming error and masked off).
constexpr std::uint64_t stream_seed(std::uint64_t parent, std::uint8_t tag, std::uint64_t index) {
    return derive_seed(parent, std::uint64_t{tag} << kStreamIndexBits | (index & kWhole));
}
constexpr std::uint64_t stream_seed(std::uint64_t parent, RunStream s,
                                    std::uint64_t index = kWhole) {
    return stream_seed(parent, static_cast<std::uint8_t>(s), index);
}
constexpr std::uint64_t stream_seed(std::uint64_t parent, TrialStream s,
                                    std::uint64_t index = kWhole) {
    return stream_seed(parent, static_cast<std::uint8_t>(s), index);
}

// The seed of trial `trial` of a run seeded `run`.
constexpr std::uint64_t trial_seed(std::uint64_t run, std::uint64_t trial) {
    return stream_seed(run, RunStream::Trial, trial);
}

} // namespace culture::base
