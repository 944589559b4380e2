#pragma once
// The head-on parade (the paper's section 6.1): per_side boats start at the west end and as many
// at the east end, each on its own start line at least `spacing` from every other boat's along
// x, with start and goal lateral positions uniform in +-band around the midline; every boat's goal
// is at the opposite end and it starts pointing straight at it, at rest. Boats 0..per_side-1
// start from the west, the others from the east.

#include "culture/sim/params.h"

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace culture::sim {

struct BoatPlan {
    Eigen::Vector2d start;
    Eigen::Vector2d goal;
    bool from_west = true;
};

struct Scenario {
    std::vector<BoatPlan> boats;
};

// Deterministic in `seed`. Throws std::invalid_argument when the parade does not fit the water
// (too many boats for the length at this spacing, or a band wider than the water).
Scenario head_on_parade(const ScenarioParams& params, std::uint64_t seed);

} // namespace culture::sim
