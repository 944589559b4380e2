#pragma once
// Obstacles: polygons of the scenario's water (scenario.h). A boat is repelled by every obstacle
// within the water's obstacle_range of it, with the strength profile of the boats' field (field.h:
// (range - d)^2 growing to the cap at the edge), pointing away from the nearest point of the
// obstacle's outline; when the boat's goal lies beyond the obstacle it is also pushed as strongly
// along the outline, on the side of the goal (to its own starboard when the goal is dead behind;
// the side is kept until the boat is out of the obstacle's reach),
// so that it slides round an obstacle in its way instead of stopping where the push balances the
// goal's pull (the local minimum of plain potential fields); entering an obstacle is a
// collision (run.h counts them). The field is one
// hook of the step (run.cpp), called only when the water has obstacles, so a scenario without them
// runs exactly as before.

#include "culture/sim/boat.h"
#include "culture/sim/params.h"
#include "culture/sim/scenario.h"

#include <Eigen/Core>
#include <cstdint>

namespace culture::sim {

// Whether p is inside the polygon (even-odd rule; its outline counts as outside).
bool inside(const Polygon& polygon, const Eigen::Vector2d& p);
// The nearest point of the polygon's outline to p.
Eigen::Vector2d nearest_on_outline(const Polygon& polygon, const Eigen::Vector2d& p);
// Whether the segments ab and cd cross (properly: touching at an end does not count).
bool segments_cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d);
// Whether the segment pq enters the polygon or crosses its outline.
bool segment_meets(const Polygon& polygon, const Eigen::Vector2d& p, const Eigen::Vector2d& q);
// Twice the polygon's signed area (> 0 counter-clockwise).
double signed_area2(const Polygon& polygon);

// The obstacles' repulsion on `boat`, added to `field`. Inside an obstacle it is the cap,
// pointing out through the nearest edge.
// `circulation` is the boat's side round each obstacle (one per obstacle, 0 before the first
// call): +1 counter-clockwise, -1 clockwise, 0 out of reach.
void add_obstacle_field(Eigen::Vector2d& field, const BoatState& boat, const Eigen::Vector2d& goal,
                        const Water& water, const FieldParams& params, std::int8_t* circulation);
// The obstacle p is inside, or -1.
int obstacle_at(const Water& water, const Eigen::Vector2d& p);

} // namespace culture::sim
