#pragma once
// From the dialogue engine to the explanation: turns a culture_dialogue Dialogue (finished or
// not) into the explain::Transcript the renderers read. Shared by `culture play`, the REPL and
// the simulator's replay (which must not link the REPL: README "Architecture").

#include "culture/dialogue/dialogue.h"
#include "culture/explain/transcript.h"

namespace culture::explain {

// The moves so far, the end and, for a concession, the loser's legal moves it could not afford.
// `pro` and `opp` carry the agents' names, descriptions, budgets and strategy names.
explain::Transcript transcript_of(const dialogue::Dialogue& dialogue, explain::Player pro,
                                  explain::Player opp);

// The explain::Player for a dialogue player (budget kUnlimitedBudget becomes nullopt).
explain::Player explain_player(const model::Agent& agent, std::int32_t budget,
                               std::string strategy);

// The loser's legal moves at the end of a conceded dialogue (empty otherwise): the dialogue is
// replayed with the loser's budget unlimited, which changes no earlier move, so that its legal
// moves at the point it conceded can be asked for.
std::vector<model::NodeId> unaffordable_at_end(const dialogue::Dialogue& dialogue);

} // namespace culture::explain
