#include "culture/sim/scenario.h"

#include "culture/base/rng.h"

#include <stdexcept>
#include <string>

namespace culture::sim {

Scenario head_on_parade(const ScenarioParams& p, std::uint64_t seed) {
    // The west boats take the western half of the start lines, the east boats the eastern half.
    const double spread = p.spacing * (p.per_side - 1);
    if (p.per_side == 0 || 2.0 * (p.margin + spread) + p.spacing > p.length) {
        throw std::invalid_argument("the parade of " + std::to_string(2 * p.per_side) +
                                    " boats does not fit " + std::to_string(p.length) +
                                    " m of water at this spacing");
    }
    if (2.0 * p.band >= p.width) {
        throw std::invalid_argument("the lateral band is wider than the water");
    }
    base::Rng rng(seed);
    auto lateral = [&] { return (2.0 * rng.unit() - 1.0) * p.band; };
    Scenario s;
    const double west_goal = p.margin, east_goal = p.length - p.margin;
    for (std::uint32_t k = 0; k < p.per_side; ++k) {
        BoatPlan b;
        b.from_west = true;
        b.start = {west_goal + p.spacing * k, lateral()};
        b.goal = {east_goal, lateral()};
        s.boats.push_back(b);
    }
    for (std::uint32_t k = 0; k < p.per_side; ++k) {
        BoatPlan b;
        b.from_west = false;
        b.start = {east_goal - p.spacing * k, lateral()};
        b.goal = {west_goal, lateral()};
        s.boats.push_back(b);
    }
    return s;
}

} // namespace culture::sim
