#pragma once
// The measured counterfactual of the culture report's headline: "cutting this argument's cost
// would ...". The study's dialogues are replayed on a sample (its first trials' first agents:
// agent k of trial t is the same agent whatever the number drawn, agents::agent_seed) twice,
// with the culture as it is and with that one argument's costs changed, under the same seeds:
// a paired comparison, measured, never extrapolated.

#include "culture/model/culture.h"
#include "culture/results/store.h"

#include <cstdint>
#include <string>
#include <vector>

namespace culture::study {

// Per budget row of the study (LO..HI, then unlimited), summed over the sample.
struct AuditCounts {
    std::vector<std::int64_t> dialogues, conceded, unaffordable; // unaffordable: the argument's
};

struct CostCut {
    std::int64_t trials = 0, agents = 0; // the sample: the first `agents` of the first `trials`
    AuditCounts before, after;
};

// At most this many ordered pairs per budget in the sample, and at most kCostCutDialogues
// dialogues over its budgets (the replay plays every budget of the study, twice, per
// strategy): about a second of CPU per strategy on boat.culture's 61 budgets, and no more for
// a study of thousands of budgets (fewer agents then).
inline constexpr std::int64_t kCostCutPairs = 40000;
inline constexpr std::int64_t kCostCutDialogues = kCostCutPairs * 62; // 61 budgets + unlimited

// Replays `strategy` of the culture study in `store` (its seed and budgets) on the sample, for
// `culture` (the study's, checked by the caller) and for a copy whose argument `argument` costs
// `hypothesis_cost` / `fact_cost`. The rows are those of the store's budget rows, in order.
CostCut measure_cost_cut(const results::Store& store, const model::Culture& culture,
                         const std::string& strategy, model::ArgumentId argument,
                         std::int32_t hypothesis_cost, std::int32_t fact_cost);

} // namespace culture::study
