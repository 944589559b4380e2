#pragma once
// The artificial potential field a boat steers by: a unit attraction towards its goal (weaker
// within goal_slow_radius, so that it slows down on arrival) plus one repulsion per boat it must
// avoid. The repulsion grows as (r_max - d)^2 from r_max inwards and is capped (the cap is its
// value inside r_crit); for a nearly head-on encounter it is turned to starboard so that two
// boats meeting bow to bow both pass port to port instead of braking into each other.

#include "culture/sim/boat.h"
#include "culture/sim/params.h"

#include <Eigen/Core>

namespace culture::sim {

// Attraction of a boat at `position` towards `goal`.
Eigen::Vector2d goal_attraction(const Eigen::Vector2d& position, const Eigen::Vector2d& goal,
                                const FieldParams& params);

// Strength of the repulsion at distance d (before its direction is chosen).
double repulsion_strength(double distance, const FieldParams& params);

// Repulsion felt by `self` from `other` at distance `distance` (> 0), direction included.
Eigen::Vector2d repulsion(const BoatState& self, const BoatState& other, double distance,
                          const FieldParams& params);

} // namespace culture::sim
