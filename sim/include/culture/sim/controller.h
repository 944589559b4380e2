#pragma once
// Tracks the field's desired velocity: the desired speed is the field's magnitude (at most 1)
// times the top speed, followed by proportional throttle or brake; the rudder is proportional to
// the heading error.

#include "culture/sim/boat.h"
#include "culture/sim/params.h"

#include <Eigen/Core>

namespace culture::sim {

Controls control(const BoatState& boat, const Eigen::Vector2d& field, const ControlParams& params);

} // namespace culture::sim
