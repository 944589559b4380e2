#pragma once
// The shortest explanation of a full-information outcome: the deciding node, and for each node
// that attacks it why it does not stand (removed for the pair, or defeated by what).

#include "culture/dialogue/objective.h"
#include "culture/model/culture.h"

#include <array>
#include <string>

namespace culture::expect {

// "Belle's Older.F.opp (\"I am older than you.\", verified)"; names[role_index] are the players'.
std::string node_phrase(const model::Culture& culture, model::NodeId node,
                        const std::array<std::string, 2>& names);

// Lines, indented by four spaces (six for the attackers of the deciding node) and ending in '\n'.
// `oracle` has just decided the pair.
std::string why_omega(const model::Culture& culture, const dialogue::DialogueTables& tables,
                      dialogue::ObjectiveOracle& oracle, const dialogue::Decision& decision,
                      model::NodeId opening, const std::array<std::string, 2>& names);

} // namespace culture::expect
