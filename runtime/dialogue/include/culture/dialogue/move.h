#pragma once
// The record of one move: who uttered what, what it cost, what it disclosed.

#include "culture/model/culture.h"

#include <cstdint>
#include <vector>

namespace culture::dialogue {

// One feature value revealed by an utterance. `fresh` is false when the speaker had already
// disclosed this feature earlier in the dialogue (it costs nothing under per-feature accounting).
struct Disclosure {
    model::FeatureId feature = 0;
    model::Value value = 0;
    bool fresh = true;
};

struct MoveRecord {
    model::NodeId node = 0;
    model::Role mover = model::Role::Pro;
    std::int32_t cost = 0;             // what this move cost the mover
    std::int32_t spent_after = 0;      // the mover's cumulative spending after it
    std::vector<Disclosure> disclosed; // every feature of node_discloses(node), ascending
};

} // namespace culture::dialogue
