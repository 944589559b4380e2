#pragma once
// The trajectories of one trial as an SVG picture, titled by the culture and the scenario: the
// water, its obstacles, every boat's Nominal path solid, Subjective dashed, Objective dotted; a
// long narrow view (the parade: 20 km of paths a few hundred metres wide) has its short axis
// exaggerated.

#include "culture/sim/replay.h"

#include <string>

namespace culture::sim {

std::string trajectories_svg(const ReplayInput& input);

} // namespace culture::sim
