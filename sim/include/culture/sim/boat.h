#pragma once
// The vessel: a planar rigid body after Marco Monster's "Car physics for games" (and Mike
// Linkovich's carphysics2d). World frame: x east, y north, heading counter-clockwise from east.
// Body frame: x forward, y to port. Forces per step: thrust or reverse thrust along the hull,
// linear plus quadratic water resistance, and lateral (cornering) forces at a bow and a stern
// point proportional to their slip angles and axle loads (with fore-aft weight transfer); the
// rudder turns the bow point's slip. Integrated with explicit Euler at the fixed step. The
// arithmetic is kernel.h's (one boat here, lanes of boats in a run).

#include "culture/sim/params.h"

#include <Eigen/Core>

namespace culture::sim {

struct BoatState {
    Eigen::Vector2d position{0.0, 0.0}; // m, world
    Eigen::Vector2d velocity{0.0, 0.0}; // m/s, world
    // The heading as the unit vector (cos, sin) of its angle: a step rotates it by the yaw rate
    // times dt, so neither the step nor the field needs the angle's sin and cos.
    Eigen::Vector2d bow{1.0, 0.0};
    double yaw_rate = 0.0;   // rad/s, counter-clockwise positive
    double rudder = 0.0;     // rudder input after smoothing, in [-1, 1]
    double long_accel = 0.0; // m/s^2, body x (last step; for the weight transfer)
    double lat_accel = 0.0;  // m/s^2, body y: what a passenger feels sideways

    double heading() const; // rad, in [-pi, pi]: the angle of bow
};

// The unit vector of a heading (rad).
Eigen::Vector2d heading_vector(double heading);

// What the controller asks for this step.
struct Controls {
    double throttle = 0.0; // [0, 1]
    double brake = 0.0;    // [0, 1]
    double rudder = 0.0;   // [-1, 1], positive turns to port (counter-clockwise)
};

// The vessel's constants at a fixed step, with the divisions among them done once (a run builds
// one and steps every boat with it).
struct BoatModel {
    BoatModel() : BoatModel(BoatParams{}, RunParams{}.dt()) {}
    BoatModel(const BoatParams& params, double dt);

    BoatParams params;
    double dt;                   // s
    double max_rudder_change;    // rudder input per step
    double static_load_bow;      // N, at rest
    double static_load_stern;    // N
    double load_shift_per_accel; // N per m/s^2 of forward acceleration, bow to stern
    double inv_mass;             // 1/kg
    double dt_per_inertia;       // s/(kg m^2)
};

// Advances one boat by the model's step. No allocation.
void step_boat(BoatState& boat, const Controls& controls, const BoatModel& model);
// The same with BoatModel(params, dt).
void step_boat(BoatState& boat, const Controls& controls, const BoatParams& params, double dt);

// The angle in [-pi, pi).
double wrap_angle(double angle);

// Forward speed (m/s) along the heading.
inline double forward_speed(const BoatState& boat) {
    return boat.bow.x() * boat.velocity.x() + boat.bow.y() * boat.velocity.y();
}

} // namespace culture::sim
