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

// The line `culture play` opens with: "Belle (proponent, budget 10, defensive) vs Cadence
// (opponent, budget unlimited, defensive):\n".
std::string explain_players(const Transcript& transcript);

// One move's line (without '\n'); `spent_after` is the player's total after the move.
std::string explain_move(const model::Culture& culture, const Transcript& transcript,
                         const Move& move, std::int32_t spent_after);

// The closing lines: how the dialogue ended and what full information says.
std::string explain_end(const model::Culture& culture, const Transcript& transcript);

// "I am older than you." -> "I may be older than you": a sentence as a hypothesis, rewritten
// only where the result is certain to be grammatical, else "Perhaps <sentence>" (hypothesis.cpp).
std::string as_hypothesis(std::string_view sentence);
// The argument's own `hypothesis "..."` sentence when it has one, else as_hypothesis(sentence);
// without the final full stop.
std::string hypothesis_sentence(const model::Argument& argument);
// "WorseHealth" -> "worse health": an argument's (or a feature's) name as a short phrase.
std::string argument_phrase(std::string_view name);
// "city_bus" -> "City bus"; an agent's declared display name when it has one.
std::string display_name(std::string_view agent_name);
std::string display_name(const model::Agent& agent);
// The feature's `label`, else its name as a phrase ("wait_ds" -> "wait ds").
std::string feature_label(const model::Feature& feature);
// "31 passengers", "1 passenger", "serious", "yes": a value with the feature's unit.
std::string value_phrase(const model::Culture& culture, model::FeatureId feature,
                         model::Value value);
// What disclosing a value says: "my number of passengers is 31" for a labelled feature, the
// neutral "siren on: yes" / "wait ds: 8" otherwise.
std::string disclosure_phrase(const model::Culture& culture, model::FeatureId feature,
                              model::Value value);
// "1 move", "3 moves".
std::string count_phrase(std::size_t n, std::string_view singular, std::string_view plural);

} // namespace culture::explain
