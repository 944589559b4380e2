#include "culture/sim/controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace culture::sim {

Controls control(const BoatState& boat, const Eigen::Vector2d& field, const ControlParams& p) {
    Controls c;
    const double magnitude = field.norm();
    const double desired = std::min(magnitude, 1.0) * p.top_speed;
    const double error = desired - forward_speed(boat);
    c.throttle = std::clamp(p.throttle_gain * error, 0.0, 1.0);
    c.brake = std::clamp(-p.throttle_gain * error, 0.0, 1.0);
    if (magnitude > 1e-9) {
        const double heading_error = wrap_angle(std::atan2(field.y(), field.x()) - boat.heading);
        c.rudder = std::clamp(p.steer_gain * heading_error / (2.0 * std::numbers::pi), -1.0, 1.0);
    }
    return c;
}

} // namespace culture::sim
