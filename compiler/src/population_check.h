#pragma once
// After codegen: what the population can draw, checked against what the culture says.
//
//   E058 / W007  can agents be drawn at all? The runtime's drawer (runtime/agents) rejects draws
//                that break a `require` constraint and gives up after 10000 rejections in a row,
//                so a population whose constraints no drawn agent meets (E058) or almost none
//                meets (W007) would fail only later, in `play`, the REPL or a study.
//   W008         an argument no drawn agent can raise: its hypothesis holds for no drawn agent,
//                or its fact for no drawn pair (population_arguments.cpp).
//   W009         an argument every drawn agent can raise and verify against every other: it
//                never depends on who argues (population_arguments.cpp).
//   E063         a sample agent that breaks a `require`: the population says no such agent
//                exists, so what play, table and test say about it describes nobody.
//
// Figures are exact (every combination, draw_cases.h) where the values read allow, estimated
// from draws with a fixed seed otherwise; the messages say which.

#include "culture/diagnostics/diagnostic.h"
#include "culture/ir/culture_ir.h"
#include "culture/model/culture.h"

namespace culture::compiler {

// Below this acceptance rate, drawing one agent fails with probability (1 - p)^10000 > 2e-9.
inline constexpr double kNearlyImpossible = 0.002;

// What the population checks may read: the sound parts of a culture that has errors
// (sema::Soundness), and whether warnings are wanted. E063 reads the sample agents, which the
// checked culture holds only when sound (sema::CheckResult).
struct PopulationScope {
    bool warnings = true;
    bool arguments = true; // W008, W009
};

// `checked` gives the places; `culture` is its codegen. The population must be sound.
void check_population(const ir::Culture& checked, const model::Culture& culture,
                      const diagnostics::SourceManager& sources, diagnostics::Diagnostics& diags,
                      const PopulationScope& scope);

// W008 and W009 (population_arguments.cpp).
void check_population_arguments(const ir::Culture& checked, const model::Culture& culture,
                                diagnostics::Diagnostics& diags);

} // namespace culture::compiler
