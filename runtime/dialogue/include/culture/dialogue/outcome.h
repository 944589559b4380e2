#pragma once
// How a dispute ended and how fair it was (the paper's section 4 and runtime/SEMANTICS.md):
//   winner      the adversary of the player to move who had no affordable legal move;
//   end         Convinced: that player had no legal move at all (both agree on the outcome);
//               Conceded: it had legal moves but could afford none ("agree to disagree");
//   objective   omega: the winner under full information (facts that fail removed, then
//               sceptical preferred acceptance of motion.H.pro);
//   l_OL        1 iff the winner differs from omega;
//   l_SL(r)     1 iff the player in role r perceives the result as unfair: the loser of a
//               conceded dialogue still held valid, unanswered reasons; a convinced loser and a
//               winner do not. Hence "conceded = subjectively unfair".

#include "culture/dialogue/move.h"
#include "culture/model/culture.h"

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

namespace culture::dialogue {

enum class EndKind : std::uint8_t { Convinced, Conceded };

std::string_view end_kind_name(EndKind e); // "convinced" / "conceded"

struct Outcome {
    model::Role winner = model::Role::Pro;
    EndKind end = EndKind::Convinced;
    std::vector<MoveRecord> moves;        // moves[0] is the opening motion (when it was affordable)
    std::array<std::int32_t, 2> spent{};  // by role_index
    std::optional<model::Role> objective; // omega, when it was computed

    model::Role loser() const { return model::adversary(winner); }
    // l_OL; 0 when the objective outcome was not computed.
    int objective_loss() const { return objective && *objective != winner ? 1 : 0; }
    // l_SL for the player in role r.
    int subjective_loss(model::Role r) const {
        return end == EndKind::Conceded && r == loser() ? 1 : 0;
    }
    bool subjectively_unfair() const { return end == EndKind::Conceded; }
};

} // namespace culture::dialogue
