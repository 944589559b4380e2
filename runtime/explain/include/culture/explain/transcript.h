#pragma once
// A finished (or paused) dialogue as the explanation renderers read it: who played, each move
// with its cost and what it disclosed, how it ended and what full information says. Plain data
// filled from the dialogue engine's outcome (culture_dialogue) or step by step by the REPL, so
// the renderers depend on nothing but the model.

#include "culture/model/culture.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace culture::explain {

struct Move {
    model::Role player = model::Role::Pro;
    model::NodeId node = 0;
    std::int32_t cost = 0;                   // what the move cost its player
    std::vector<model::FeatureId> disclosed; // features this move disclosed for the first time
};

enum class End : std::uint8_t {
    Ongoing,   // the dialogue is not over (a REPL session mid-way)
    Convinced, // the player to move had no legal move left
    Conceded,  // it had legal moves but could afford none: they agree to disagree
};

struct Player {
    model::Agent agent;                 // name and full description (values read for disclosures)
    std::optional<std::int32_t> budget; // nullopt: unlimited
    std::string strategy;               // empty when a person chose the moves
};

struct Transcript {
    Player pro, opp;
    std::vector<Move> moves;
    End end = End::Ongoing;
    model::Role winner = model::Role::Pro; // meaningful when end != Ongoing
    // When end == Conceded: the loser's legal moves it could not afford, ascending.
    std::vector<model::NodeId> unaffordable;
    // The winner under full information (runtime/SEMANTICS.md), when computed.
    std::optional<model::Role> objective;

    const Player& player(model::Role r) const { return r == model::Role::Pro ? pro : opp; }
    // Total cost paid so far by a player.
    std::int32_t spent(model::Role r) const;
};

std::string_view end_name(End end); // "ongoing", "convinced", "conceded"

} // namespace culture::explain
