#pragma once
// The vessel: a planar rigid body after Marco Monster's "Car physics for games" (and Mike
// Linkovich's carphysics2d). World frame: x east, y north, heading counter-clockwise from east.
// Body frame: x forward, y to port. Forces per step: thrust or reverse thrust along the hull,
// linear plus quadratic water resistance, and lateral (cornering) forces at a bow and a stern
// point proportional to their slip angles and axle loads (with fore-aft weight transfer); the
// rudder turns the bow point's slip. Integrated with explicit Euler at the fixed step.

#include "culture/sim/params.h"

#include <Eigen/Core>

namespace culture::sim {

struct BoatState {
    Eigen::Vector2d position{0.0, 0.0}; // m, world
    Eigen::Vector2d velocity{0.0, 0.0}; // m/s, world
    double heading = 0.0;               // rad
    double yaw_rate = 0.0;              // rad/s, counter-clockwise positive
    double rudder = 0.0;                // rudder input after smoothing, in [-1, 1]
    double long_accel = 0.0;            // m/s^2, body x (last step; for the weight transfer)
    double lat_accel = 0.0;             // m/s^2, body y: what a passenger feels sideways
};

// What the controller asks for this step.
struct Controls {
    double throttle = 0.0; // [0, 1]
    double brake = 0.0;    // [0, 1]
    double rudder = 0.0;   // [-1, 1], positive turns to port (counter-clockwise)
};

// Advances one boat by dt seconds. No allocation.
void step_boat(BoatState& boat, const Controls& controls, const BoatParams& params, double dt);

// The angle in [-pi, pi).
double wrap_angle(double angle);

// Forward speed (m/s) along the heading.
double forward_speed(const BoatState& boat);

} // namespace culture::sim
