#pragma once
// Views of one simulated trial: the SVG of its trajectories and the self-contained HTML replay
// (the scenario's water and obstacles, boats with wakes, r_max and r_act rings, who argued with
// whom, each dialogue's explanation on click, Nominal / Subjective / Objective toggles, play /
// pause / scrub / speed). The page needs no network: its script, style and data are inline.

#include "culture/explain/transcript.h"
#include "culture/model/culture.h"
#include "culture/sim/params.h"
#include "culture/sim/scenario.h"
#include "culture/sim/trial.h"
#include "culture/sim/verdict.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace culture::sim {

struct ReplayInput {
    const model::Culture& culture;
    const Scenario& scenario;
    const std::vector<model::Agent>& boats;
    const Verdicts& verdicts;
    const TrialResult& result;
    const TrialWorkspace& workspace; // the three runs' records
    const SimParams& params;
    std::string strategy;
    std::int32_t budget = 0;
    std::uint64_t seed = 0, trial = 0;
    std::string scenario_name, scenario_title; // the scenario file's `name` and `title`
    // The dialogues to explain, by pair (a < b).
    std::vector<std::pair<std::pair<std::uint32_t, std::uint32_t>, explain::Transcript>>
        transcripts;
};

// The whole page.
std::string replay_html(const ReplayInput& input);
// "boat: head-on parade": the culture's name and the scenario's title, for every view's title.
std::string view_title(const ReplayInput& input);

} // namespace culture::sim
