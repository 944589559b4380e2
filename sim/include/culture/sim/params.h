#pragma once
// Every number of the boat simulator, in one place, with its unit. The defaults are the model of
// sim/README.md ("Model and constants"): the vehicle constants follow the planar car model of
// Marco Monster's "Car physics for games" as adapted for boats by the paper's authors; the
// radii and field follow the paper's section 6. The water and the vessels are not here: they are
// a scenario (scenario.h), a file of its own with an identity of its own (scenario_hash).

#include <cstdint>
#include <numbers>
#include <string>

namespace culture::sim {

// The planar rigid-body vessel (a two-axle "bicycle" model: the hull's lateral resistance is
// lumped at a bow and a stern point, the rudder steers the bow point).
struct BoatParams {
    double mass = 300.0;          // kg
    double inertia = 300.0;       // kg m^2 (the authors take inertia = mass)
    double cg_to_bow = 1.25;      // m, centre of gravity to the bow lateral-force point
    double cg_to_stern = 1.25;    // m, centre of gravity to the stern lateral-force point
    double cg_height = 0.55;      // m, for the fore-aft weight transfer
    double weight_transfer = 0.2; // share of the longitudinal load shift applied
    double gravity = 9.81;        // m/s^2
    double engine_force = 1200.0; // N at full throttle
    double brake_force = 3000.0;  // N at full brake (reverse thrust)
    double stiffness_bow = 5.0;   // lateral force per radian of slip, per unit axle weight
    double stiffness_stern = 5.2; // the stern slightly stiffer: a stable, understeering hull
    double water_drag = 1.0;      // N/(m/s)^2, quadratic water resistance
    double linear_drag = 4.0;     // N/(m/s), linear hull resistance
    double max_rudder = 0.25;     // rad, largest rudder (steer) angle
    double rudder_rate = 2.0;     // full-scale rudder travel per second (input smoothing)
    // Below this forward speed the slip angles are computed as if the boat moved at it: the
    // explicit integrator of the lateral and yaw modes (rates ~ stiffness / speed) would
    // otherwise be unstable at 20 Hz when a boat starts from rest.
    double min_slip_speed = 5.0; // m/s
};

// The controller that tracks the field's desired velocity.
struct ControlParams {
    double top_speed = 30.0;    // m/s, desired speed for a unit field (the Hawk 38's ~60 knots)
    double throttle_gain = 1.0; // throttle (and brake) per m/s of speed error, clamped to [0, 1]
    double steer_gain = 5.0;    // rudder input per (heading error / 2 pi), clamped to [-1, 1]
};

// The artificial potential field: attraction to the goal plus repulsion from the boats a boat
// must avoid.
struct FieldParams {
    double r_max = 1000.0;           // m, full radius of a boat's field; dialogues start here
    double r_crit = 100.0;           // m, inside it the dialogue's winner diverts too
    double goal_slow_radius = 200.0; // m, attraction min(d / this, 1): slows down at the goal
    double repulsion_gain = 2.0;     // repulsion gain (r_max - d)^2 / (r_max - r_crit)^2 * this
    double repulsion_cap = 1.5;      // largest repulsion; the value inside r_crit
    double risk_distance = 200.0;    // m, a closest approach (present courses) within this is a
                                     // risk of collision (COLREGs rule 7): the encounter starts
    double starboard_turn = std::numbers::pi / 3.0; // rad, the push is turned to starboard...
    double head_on_cone = std::numbers::pi / 4.0;   // ...when the other boat is ahead within this
                                                    // and on a reciprocal course within this
};

// One run of the world.
struct RunParams {
    double hz = 20.0;                // fixed step rate
    std::uint32_t max_steps = 24000; // step limit (20 simulated minutes)
    double arrive_radius = 100.0;    // m, a boat is done within this of its goal...
    double arrive_speed = 10.0;      // m/s, ...and slower than this
    double collision_radius = 10.0;  // m, centres closer than this are a collision
    std::uint32_t path_every = 10;   // steps between recorded path samples (2 Hz)
    double trim = 0.1;               // share of each boat's steps dropped at each end (metrics)
    std::uint32_t frechet_every = 2; // path samples per Frechet sample (2 Hz / 2 = 1 Hz)
    double dt() const { return 1.0 / hz; }
};

struct SimParams {
    BoatParams boat;
    ControlParams control;
    FieldParams field;
    RunParams run;
};

// The model's identity, pinned like Box2D pins its world: the version of the rules (bump it when
// the code of the physics, the controller, the field or the metrics changes what a trial gives)
// and a hash of every value above but run.max_steps (the study's step_limit parameter). A study
// records it; --resume and merge refuse a store of another model, naming both.
inline constexpr int kModelVersion = 4;
std::uint64_t params_hash(const SimParams& params);
std::string model_identity(const SimParams& params); // "boat-4/<16 hex digits>"

} // namespace culture::sim
