#pragma once
// The dialogue as text a person can read, built from the arguments' sentences and the values the
// moves disclosed:
//
//   Cadence: I think I should have this seat.
//   Belle: I may be older than you; my age is 60. (age disclosed, cost 2, Belle has spent 2/10)
//   Cadence concedes: they could still argue "worse health" but it would exceed their privacy
//   budget (agree to disagree).
//
// Hypotheses read "I may ...", verified facts are the sentence plus "verified". Players are named
// (capitalised) or "they"; no gendered pronouns. A closing line gives the end and the objective
// outcome.

#include "culture/explain/transcript.h"

#include <string>

namespace culture::explain {

// The whole explanation, one line per move plus the closing lines, each ending in '\n'.
std::string explain(const model::Culture& culture, const Transcript& transcript);

// One move's line (without '\n'); `spent_after` is the player's total after the move.
std::string explain_move(const model::Culture& culture, const Transcript& transcript,
                         const Move& move, std::int32_t spent_after);

// The closing lines: how the dialogue ended and what full information says.
std::string explain_end(const model::Culture& culture, const Transcript& transcript);

// "I am older than you." -> "I may be older than you": a sentence as a hypothesis.
std::string as_hypothesis(std::string_view sentence);
// "WorseHealth" -> "worse health": an argument's name as a short phrase.
std::string argument_phrase(std::string_view name);
// "belle" -> "Belle".
std::string display_name(std::string_view agent_name);

} // namespace culture::explain
