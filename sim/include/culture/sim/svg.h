#pragma once
// The trajectories of one trial as an SVG picture: every boat's Nominal path solid, Subjective
// dashed, Objective dotted, with the lateral axis exaggerated (the water is 10 times longer than
// wide and the manoeuvres are tens of metres).

#include "culture/sim/replay.h"

#include <string>

namespace culture::sim {

std::string trajectories_svg(const ReplayInput& input);

} // namespace culture::sim
