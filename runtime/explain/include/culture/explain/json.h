#pragma once
// The dialogue as JSON for `culture play --json`, with canonical node names:
//   {"winner":"pro","end":"convinced","moves":[{"player":"pro","arg":"Seat.H.pro","cost":0,
//    "disclosed":[]}, ...],"spent":{"pro":0,"opp":2},"objective":"opp", ...}
// Extra fields: "culture", "pro"/"opp" (name and values), "budget", "strategy", "unaffordable".

#include "culture/explain/transcript.h"

#include <nlohmann/json.hpp>

namespace culture::explain {

nlohmann::ordered_json to_json(const model::Culture& culture, const Transcript& transcript);

} // namespace culture::explain
