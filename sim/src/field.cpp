#include "culture/sim/field.h"

#include "culture/sim/kernel.h"

#include <algorithm>
#include <cmath>

namespace culture::sim {

Eigen::Vector2d goal_attraction(const Eigen::Vector2d& position, const Eigen::Vector2d& goal,
                                const FieldParams& p) {
    double fx = 0.0, fy = 0.0;
    kernel::add_goal_attraction(position.x(), position.y(), goal.x(), goal.y(),
                                kernel::Constants<double>(BoatModel{}, ControlParams{}, p), fx, fy);
    return {fx, fy};
}

double repulsion_strength(double d, const FieldParams& p) {
    if (d >= p.r_max) {
        return 0.0;
    }
    if (d <= p.r_crit) {
        return p.repulsion_cap;
    }
    const double depth = (p.r_max - d) / (p.r_max - p.r_crit);
    return std::min(p.repulsion_gain * depth * depth, p.repulsion_cap);
}

Repulsion::Repulsion(const FieldParams& p)
    : p_(p), cone_cos_(std::cos(p.head_on_cone)), turn_cos_(std::cos(p.starboard_turn)),
      turn_sin_(std::sin(p.starboard_turn)) {}

Eigen::Vector2d Repulsion::operator()(const BoatState& self, const BoatState& other,
                                      double d) const {
    const double strength = repulsion_strength(d, p_);
    if (strength <= 0.0) {
        return Eigen::Vector2d::Zero();
    }
    Eigen::Vector2d away = (self.position - other.position) / d;
    // Head-on: the other boat is ahead within the cone and steers a nearly reciprocal course.
    if (-away.dot(self.bow) > cone_cos_ && -self.bow.dot(other.bow) > cone_cos_) {
        away = to_starboard(away);
    }
    return strength * away;
}

Eigen::Vector2d Repulsion::to_starboard(const Eigen::Vector2d& away) const {
    const double c = turn_cos_, s = turn_sin_;
    return {c * away.x() - s * away.y(), s * away.x() + c * away.y()};
}

Eigen::Vector2d repulsion(const BoatState& self, const BoatState& other, double d,
                          const FieldParams& p) {
    return Repulsion(p)(self, other, d);
}

} // namespace culture::sim
