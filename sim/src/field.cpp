#include "culture/sim/field.h"

#include <algorithm>
#include <cmath>

namespace culture::sim {

Eigen::Vector2d goal_attraction(const Eigen::Vector2d& position, const Eigen::Vector2d& goal,
                                const FieldParams& p) {
    const Eigen::Vector2d to_goal = goal - position;
    const double d = to_goal.norm();
    if (d <= 0.0) {
        return Eigen::Vector2d::Zero();
    }
    return to_goal / d * std::min(d / p.goal_slow_radius, 1.0);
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

Eigen::Vector2d repulsion(const BoatState& self, const BoatState& other, double d,
                          const FieldParams& p) {
    const double strength = repulsion_strength(d, p);
    if (strength <= 0.0) {
        return Eigen::Vector2d::Zero();
    }
    Eigen::Vector2d away = (self.position - other.position) / d;
    // Head-on: the other boat is ahead within the cone and steers a nearly reciprocal course.
    const Eigen::Vector2d bow(std::cos(self.heading), std::sin(self.heading));
    const Eigen::Vector2d other_bow(std::cos(other.heading), std::sin(other.heading));
    const double cone = std::cos(p.head_on_cone);
    if (-away.dot(bow) > cone && -bow.dot(other_bow) > cone) {
        // Turning the backward push counter-clockwise sends it to this boat's right (starboard).
        const double c = std::cos(p.starboard_turn), s = std::sin(p.starboard_turn);
        away = Eigen::Vector2d(c * away.x() - s * away.y(), s * away.x() + c * away.y());
    }
    return strength * away;
}

} // namespace culture::sim
