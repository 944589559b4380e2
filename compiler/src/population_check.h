#pragma once
// After codegen: can agents be drawn from the population at all? The runtime's drawer
// (runtime/agents) rejects draws that break a `require` constraint and gives up after 10000
// rejections in a row, so a population whose constraints no drawn agent meets (E058) or almost
// none meets (W007) would fail only later, in `play`, the REPL or a study. Here it is named at
// the constraint's line.
//
// The features the constraints read are few in practice: when the values the population can
// draw for them make at most kExactCombinations combinations, every combination is evaluated
// with its probability (exact); otherwise kSampledDraws agents are drawn with a fixed seed (an
// estimate, so a rate of zero is only a warning).

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

#include <cstdint>

namespace culture::compiler {

inline constexpr std::uint64_t kExactCombinations = std::uint64_t{1} << 16;
inline constexpr int kSampledDraws = 5000;
// Below this acceptance rate, drawing one agent fails with probability (1 - p)^10000 > 2e-9.
inline constexpr double kNearlyImpossible = 0.002;

// Reports E058 (always) and W007 (when `warnings`); `checked` gives the constraints' places.
void check_population(const ir::Culture& checked, const model::Culture& culture,
                      diagnostics::Diagnostics& diags, bool warnings);

} // namespace culture::compiler
