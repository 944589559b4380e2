#include "culture/sim/boat.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace culture::sim {

namespace {

double sign(double x) {
    return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

} // namespace

double wrap_angle(double a) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    return a - two_pi * std::floor((a + std::numbers::pi) / two_pi);
}

double forward_speed(const BoatState& boat) {
    return std::cos(boat.heading) * boat.velocity.x() + std::sin(boat.heading) * boat.velocity.y();
}

void step_boat(BoatState& boat, const Controls& controls, const BoatParams& p, double dt) {
    // The helm moves towards the requested rudder at a bounded rate (smooth steering).
    const double max_change = p.rudder_rate * dt;
    boat.rudder += std::clamp(controls.rudder - boat.rudder, -max_change, max_change);
    boat.rudder = std::clamp(boat.rudder, -1.0, 1.0);
    const double rudder_angle = boat.rudder * p.max_rudder;

    const double sn = std::sin(boat.heading);
    const double cs = std::cos(boat.heading);
    // Velocity in the body frame.
    const double vx = cs * boat.velocity.x() + sn * boat.velocity.y();
    const double vy = cs * boat.velocity.y() - sn * boat.velocity.x();

    // Loads on the bow and stern points, shifted aft when accelerating.
    const double base = p.cg_to_bow + p.cg_to_stern;
    const double shift = p.weight_transfer * boat.long_accel * p.cg_height / base;
    const double load_bow = p.mass * (p.cg_to_stern / base * p.gravity - shift);
    const double load_stern = p.mass * (p.cg_to_bow / base * p.gravity + shift);

    // Slip angles of the two points (their velocity's angle to the hull), the rudder's angle
    // taken off the bow's. The forward speed is floored for stability (params.h).
    const double along = std::max(std::abs(vx), p.min_slip_speed);
    const double slip_bow =
        std::atan2(vy + p.cg_to_bow * boat.yaw_rate, along) - sign(vx) * rudder_angle;
    const double slip_stern = std::atan2(vy - p.cg_to_stern * boat.yaw_rate, along);
    const double lateral_bow = -p.stiffness_bow * slip_bow * load_bow;
    const double lateral_stern = -p.stiffness_stern * slip_stern * load_stern;

    const double thrust =
        controls.throttle * p.engine_force - controls.brake * p.brake_force * sign(vx);
    const double drag_x = -p.linear_drag * vx - p.water_drag * vx * std::abs(vx);
    const double drag_y = -p.linear_drag * vy - p.water_drag * vy * std::abs(vy);

    const double ax = (thrust + drag_x) / p.mass;
    const double ay = (drag_y + std::cos(rudder_angle) * lateral_bow + lateral_stern) / p.mass;
    const double torque = lateral_bow * p.cg_to_bow - lateral_stern * p.cg_to_stern;

    boat.long_accel = ax;
    boat.lat_accel = ay;
    boat.velocity += dt * Eigen::Vector2d(cs * ax - sn * ay, sn * ax + cs * ay);
    boat.yaw_rate += dt * torque / p.inertia;
    // At a near standstill without thrust the model is stiff: the boat simply stops.
    if (boat.velocity.squaredNorm() < 0.25 && controls.throttle <= 0.0) {
        boat.velocity.setZero();
        boat.yaw_rate = 0.0;
    }
    boat.heading = wrap_angle(boat.heading + dt * boat.yaw_rate);
    boat.position += dt * boat.velocity;
}

} // namespace culture::sim
