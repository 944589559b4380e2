#include "culture/sim/params.h"

#include "value_hash.h"

#include <fmt/format.h>

namespace culture::sim {

// Every field is listed: a new one changes the size, and these fail until it is hashed too.
static_assert(sizeof(BoatParams) == 16 * sizeof(double), "hash the new BoatParams field");
static_assert(sizeof(ControlParams) == 3 * sizeof(double), "hash the new ControlParams field");
static_assert(sizeof(FieldParams) == 8 * sizeof(double), "hash the new FieldParams field");
static_assert(sizeof(RunParams) == 8 * 8, "hash the new RunParams field");

std::uint64_t params_hash(const SimParams& p) {
    ValueHasher h(0x626f6174); // "boat"
    const BoatParams& b = p.boat;
    h << b.mass << b.inertia << b.cg_to_bow << b.cg_to_stern << b.cg_height << b.weight_transfer
      << b.gravity << b.engine_force << b.brake_force << b.stiffness_bow << b.stiffness_stern
      << b.water_drag << b.linear_drag << b.max_rudder << b.rudder_rate << b.min_slip_speed;
    const ControlParams& c = p.control;
    h << c.top_speed << c.throttle_gain << c.steer_gain;
    const FieldParams& f = p.field;
    h << f.r_max << f.r_crit << f.goal_slow_radius << f.repulsion_gain << f.repulsion_cap
      << f.starboard_turn << f.head_on_cone << f.risk_distance;
    const RunParams& r = p.run; // not max_steps: the step_limit parameter
    h << r.hz << r.arrive_radius << r.arrive_speed << r.collision_radius << r.path_every << r.trim
      << r.frechet_every;
    return h.h;
}

std::string model_identity(const SimParams& params) {
    return fmt::format("boat-{}/{:016x}", kModelVersion, params_hash(params));
}

} // namespace culture::sim
