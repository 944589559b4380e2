#include "culture/sim/controller.h"

#include "culture/sim/kernel.h"

namespace culture::sim {

Controls control(const BoatState& boat, const Eigen::Vector2d& field, const ControlParams& p) {
    kernel::Boats<double> b{};
    kernel::put(b, 0, boat);
    const kernel::Commands<double> c =
        kernel::control(b, field.x(), field.y(), p.top_speed,
                        kernel::Constants<double>(BoatModel{}, p, FieldParams{}));
    return {c.throttle, c.brake, c.rudder};
}

} // namespace culture::sim
