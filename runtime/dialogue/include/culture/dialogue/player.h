#pragma once
// An agent taking part in a dialogue: its full description, its privacy budget and its strategy.

#include "culture/dialogue/tables.h"
#include "culture/model/culture.h"

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace culture::dialogue {

class Strategy;

struct Player {
    std::string name;
    std::vector<model::Value> description; // one value per feature
    std::int32_t budget = kUnlimitedBudget;
    // Not owned. nullptr: the moves are chosen by the caller (Dialogue::play), e.g. a human.
    const Strategy* strategy = nullptr;
};

// A player from a sample agent of the culture.
Player make_player(const model::Agent& agent, std::int32_t budget, const Strategy* strategy);

// A budget as a user writes it (the command line, the REPL): `unlimited` (or `inf`), or an
// integer 0..model::kMaxBudget. Anything else is an error message: an empty text, a sign, a
// value so large it would collide with kUnlimitedBudget.
std::variant<std::int32_t, std::string> parse_budget(std::string_view text);

} // namespace culture::dialogue
