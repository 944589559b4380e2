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

// The repulsion with the trigonometry of its head-on rule done once (a run builds one).
class Repulsion {
  public:
    Repulsion() : Repulsion(FieldParams{}) {}
    explicit Repulsion(const FieldParams& params);
    // Felt by `self` from `other` at distance `distance` (> 0), direction included.
    Eigen::Vector2d operator()(const BoatState& self, const BoatState& other,
                               double distance) const;
    // `away` turned by starboard_turn (counter-clockwise: a backward push goes to starboard).
    Eigen::Vector2d to_starboard(const Eigen::Vector2d& away) const;
    const FieldParams& params() const { return p_; }

  private:
    FieldParams p_;
    double cone_cos_;            // cos(head_on_cone)
    double turn_cos_, turn_sin_; // the starboard turn's rotation
};

// Repulsion(params)(self, other, distance).
Eigen::Vector2d repulsion(const BoatState& self, const BoatState& other, double distance,
                          const FieldParams& params);

} // namespace culture::sim
