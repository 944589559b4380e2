#pragma once
// The per-boat arithmetic of a step, written once for one boat (T = double: step_boat, control,
// goal_attraction) and for lanes of boats (T = an Eigen array, one boat per lane: the run's
// loop, run.cpp). Structure of arrays: each field holds one value per lane. The rules are those
// of boat.h, controller.h and field.h; this is their only definition.

#include "culture/sim/boat.h"
#include "culture/sim/lanes.h"
#include "culture/sim/params.h"
#include "culture/sim/trig.h"

#include <numbers>

namespace culture::sim::kernel {

// BoatState, one boat per lane; the bow is (bx, by).
template <class T> struct Boats {
    T px, py, vx, vy, bx, by, yaw_rate, rudder, long_accel, lat_accel;
};

// Lane i to and from a BoatState.
template <class T> void put(Boats<T>& b, int i, const BoatState& s) {
    using lanes::lane;
    lane(b.px, i) = s.position.x();
    lane(b.py, i) = s.position.y();
    lane(b.vx, i) = s.velocity.x();
    lane(b.vy, i) = s.velocity.y();
    lane(b.bx, i) = s.bow.x();
    lane(b.by, i) = s.bow.y();
    lane(b.yaw_rate, i) = s.yaw_rate;
    lane(b.rudder, i) = s.rudder;
    lane(b.long_accel, i) = s.long_accel;
    lane(b.lat_accel, i) = s.lat_accel;
}
template <class T> BoatState get(const Boats<T>& b, int i) {
    using lanes::lane;
    BoatState s;
    s.position = {lane(b.px, i), lane(b.py, i)};
    s.velocity = {lane(b.vx, i), lane(b.vy, i)};
    s.bow = {lane(b.bx, i), lane(b.by, i)};
    s.yaw_rate = lane(b.yaw_rate, i);
    s.rudder = lane(b.rudder, i);
    s.long_accel = lane(b.long_accel, i);
    s.lat_accel = lane(b.lat_accel, i);
    return s;
}

template <class T> struct Commands { T throttle, brake, rudder; };

// The constants of a step in the kernel's type: for lanes each is broadcast once per run, not
// at every use.
template <class T> struct Constants {
    Constants() : Constants(BoatModel{}, ControlParams{}, FieldParams{}) {}
    Constants(const BoatModel& m, const ControlParams& c, const FieldParams& f)
        : goal_slow_radius(lanes::splat<T>(f.goal_slow_radius)),
          throttle_gain(lanes::splat<T>(c.throttle_gain)),
          steer_gain(lanes::splat<T>(c.steer_gain)),
          max_rudder_change(lanes::splat<T>(m.max_rudder_change)),
          max_rudder(lanes::splat<T>(m.params.max_rudder)),
          min_slip_speed(lanes::splat<T>(m.params.min_slip_speed)),
          cg_to_bow(lanes::splat<T>(m.params.cg_to_bow)),
          cg_to_stern(lanes::splat<T>(m.params.cg_to_stern)),
          stiffness_bow(lanes::splat<T>(m.params.stiffness_bow)),
          stiffness_stern(lanes::splat<T>(m.params.stiffness_stern)),
          engine_force(lanes::splat<T>(m.params.engine_force)),
          brake_force(lanes::splat<T>(m.params.brake_force)),
          linear_drag(lanes::splat<T>(m.params.linear_drag)),
          water_drag(lanes::splat<T>(m.params.water_drag)),
          static_load_bow(lanes::splat<T>(m.static_load_bow)),
          static_load_stern(lanes::splat<T>(m.static_load_stern)),
          load_shift_per_accel(lanes::splat<T>(m.load_shift_per_accel)),
          inv_mass(lanes::splat<T>(m.inv_mass)), dt(lanes::splat<T>(m.dt)),
          dt_per_inertia(lanes::splat<T>(m.dt_per_inertia)) {}

    T goal_slow_radius;          // the field's
    T throttle_gain, steer_gain; // the controller's (the top speed is each boat's own)
    T max_rudder_change, max_rudder, min_slip_speed; // the vessel's (BoatModel)
    T cg_to_bow, cg_to_stern, stiffness_bow, stiffness_stern;
    T engine_force, brake_force, linear_drag, water_drag;
    T static_load_bow, static_load_stern, load_shift_per_accel, inv_mass, dt, dt_per_inertia;
};

// Adds the attraction towards (gx, gy) to (fx, fy): the unit vector times min(d / slow, 1).
template <class T>
void add_goal_attraction(const T& px, const T& py, const T& gx, const T& gy, const Constants<T>& k,
                         T& fx, T& fy) {
    const T dx = gx - px, dy = gy - py;
    const T d = lanes::sqrt(dx * dx + dy * dy);
    // Nothing at the goal itself (there the fraction is 0 / 0, not selected).
    const T scale = d > 0.0 ? lanes::min(T(d / k.goal_slow_radius), 1.0) / d : 0.0;
    fx = fx + dx * scale;
    fy = fy + dy * scale;
}

// The controller (controller.h) on the field (fx, fy), for boats of this top speed.
template <class T>
Commands<T> control(const Boats<T>& s, const T& fx, const T& fy, const T& top_speed,
                    const Constants<T>& k) {
    constexpr double per_turn = 0.5 / std::numbers::pi; // 1 / (2 pi)
    const T magnitude = lanes::sqrt(fx * fx + fy * fy);
    const T desired = lanes::min(magnitude, 1.0) * top_speed;
    const T error = desired - (s.bx * s.vx + s.by * s.vy);
    // The heading error is the field's angle in the boat's frame, in [-pi, pi] (NaN for no
    // field, not selected).
    const T heading_error = trig::atan2(T(s.bx * fy - s.by * fx), T(s.bx * fx + s.by * fy));
    return {lanes::clamp(T(k.throttle_gain * error), 0.0, 1.0),
            lanes::clamp(T(-k.throttle_gain * error), 0.0, 1.0),
            magnitude > 1e-9 ? lanes::clamp(T(k.steer_gain * heading_error * per_turn), -1.0, 1.0)
                             : 0.0};
}

// One step of the vessel (boat.h) at the model's fixed step.
template <class T> void step(Boats<T>& s, const Commands<T>& c, const Constants<T>& k) {
    using lanes::sign;
    // The helm moves towards the requested rudder at a bounded rate (smooth steering).
    s.rudder =
        lanes::clamp(T(s.rudder + lanes::clamp(T(c.rudder - s.rudder), T(-k.max_rudder_change),
                                               k.max_rudder_change)),
                     -1.0, 1.0);
    const T rudder_angle = s.rudder * k.max_rudder;

    const T cs = s.bx, sn = s.by;
    // Velocity in the body frame.
    const T vx = cs * s.vx + sn * s.vy;
    const T vy = cs * s.vy - sn * s.vx;

    // Loads on the bow and stern points, shifted aft when accelerating.
    const T shift = k.load_shift_per_accel * s.long_accel;
    const T load_bow = k.static_load_bow - shift;
    const T load_stern = k.static_load_stern + shift;

    // Slip angles of the two points (their velocity's angle to the hull), the rudder's angle
    // taken off the bow's. The forward speed is floored for stability (params.h).
    const T along = lanes::max(lanes::abs(vx), k.min_slip_speed);
    const T slip_bow =
        trig::atan_over(T(vy + k.cg_to_bow * s.yaw_rate), along) - sign(vx) * rudder_angle;
    const T slip_stern = trig::atan_over(T(vy - k.cg_to_stern * s.yaw_rate), along);
    const T lateral_bow = -k.stiffness_bow * slip_bow * load_bow;
    const T lateral_stern = -k.stiffness_stern * slip_stern * load_stern;

    const T thrust = c.throttle * k.engine_force - c.brake * k.brake_force * sign(vx);
    const T drag_x = -k.linear_drag * vx - k.water_drag * vx * lanes::abs(vx);
    const T drag_y = -k.linear_drag * vy - k.water_drag * vy * lanes::abs(vy);

    const T ax = (thrust + drag_x) * k.inv_mass;
    const T ay =
        (drag_y + trig::cos_small(rudder_angle) * lateral_bow + lateral_stern) * k.inv_mass;
    const T torque = lateral_bow * k.cg_to_bow - lateral_stern * k.cg_to_stern;

    s.long_accel = ax;
    s.lat_accel = ay;
    const T vx_world = s.vx + k.dt * (cs * ax - sn * ay);
    const T vy_world = s.vy + k.dt * (sn * ax + cs * ay);
    const T yaw_rate = s.yaw_rate + torque * k.dt_per_inertia;
    // At a near standstill without thrust the model is stiff: the boat simply stops.
    const auto stop = (vx_world * vx_world + vy_world * vy_world < 0.25) & (c.throttle <= 0.0);
    s.vx = stop ? 0.0 : vx_world;
    s.vy = stop ? 0.0 : vy_world;
    s.yaw_rate = stop ? 0.0 : yaw_rate;
    // The heading turns by yaw rate x dt: the bow vector rotated by that small angle, then
    // brought back to unit length (one Newton step of 1/sqrt, so rounding does not accumulate).
    const T turn = k.dt * s.yaw_rate;
    const T turn_cos = trig::cos_small(turn), turn_sin = trig::sin_small(turn);
    const T bx = turn_cos * cs - turn_sin * sn;
    const T by = turn_sin * cs + turn_cos * sn;
    const T unit = 1.5 - 0.5 * (bx * bx + by * by);
    s.bx = bx * unit;
    s.by = by * unit;
    s.px = s.px + k.dt * s.vx;
    s.py = s.py + k.dt * s.vy;
}

} // namespace culture::sim::kernel
