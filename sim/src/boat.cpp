#include "culture/sim/boat.h"

#include "culture/sim/kernel.h"

#include <cmath>
#include <numbers>

namespace culture::sim {

double wrap_angle(double a) {
    constexpr double two_pi = 2.0 * std::numbers::pi;
    return a - two_pi * std::floor((a + std::numbers::pi) / two_pi);
}

double BoatState::heading() const {
    return std::atan2(bow.y(), bow.x());
}

Eigen::Vector2d heading_vector(double heading) {
    return {std::cos(heading), std::sin(heading)};
}

BoatModel::BoatModel(const BoatParams& p, double step) : params(p), dt(step) {
    const double base = p.cg_to_bow + p.cg_to_stern;
    max_rudder_change = p.rudder_rate * dt;
    static_load_bow = p.mass * (p.cg_to_stern / base * p.gravity);
    static_load_stern = p.mass * (p.cg_to_bow / base * p.gravity);
    load_shift_per_accel = p.mass * p.weight_transfer * p.cg_height / base;
    inv_mass = 1.0 / p.mass;
    dt_per_inertia = dt / p.inertia;
}

void step_boat(BoatState& boat, const Controls& controls, const BoatModel& model) {
    kernel::Boats<double> b{};
    kernel::put(b, 0, boat);
    kernel::step(b, {controls.throttle, controls.brake, controls.rudder},
                 kernel::Constants<double>(model, ControlParams{}, FieldParams{}));
    boat = kernel::get(b, 0);
}

void step_boat(BoatState& boat, const Controls& controls, const BoatParams& params, double dt) {
    step_boat(boat, controls, BoatModel(params, dt));
}

} // namespace culture::sim
