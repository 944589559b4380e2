#include "culture/sim/boat.h"
#include "culture/sim/controller.h"
#include "culture/sim/field.h"

#include <cmath>
#include <doctest/doctest.h>

using namespace culture::sim;

TEST_CASE("full throttle from rest reaches about 30 m/s in a straight line") {
    BoatParams p;
    BoatState s;
    const Controls full{1.0, 0.0, 0.0};
    for (int i = 0; i < 20 * 120; ++i) {
        step_boat(s, full, p, 0.05);
    }
    // Thrust balances drag where 1200 = 4 v + v^2: v = 32.7 m/s.
    CHECK(forward_speed(s) == doctest::Approx(32.7).epsilon(0.01));
    CHECK(std::abs(s.position.y()) < 1e-9);
    CHECK(std::abs(s.lat_accel) < 1e-9);
}

TEST_CASE("positive rudder turns to port, with a bounded, stable yaw rate") {
    BoatParams p;
    BoatState s;
    s.velocity = {30.0, 0.0};
    for (int i = 0; i < 20 * 20; ++i) {
        step_boat(s, Controls{1.0, 0.0, 1.0}, p, 0.05);
        REQUIRE(std::isfinite(s.yaw_rate));
    }
    CHECK(s.yaw_rate > 0.1);
    CHECK(s.yaw_rate < 3.0);
    CHECK(s.lat_accel > 0.0); // the passenger is pushed towards the turn's centre
    // The rudder moves at its rate limit: half-way after a quarter second.
    BoatState t;
    step_boat(t, Controls{0.0, 0.0, 1.0}, p, 0.25);
    CHECK(t.rudder == doctest::Approx(0.5));
}

TEST_CASE("a boat starting from rest with full rudder stays stable") {
    BoatParams p;
    BoatState s;
    for (int i = 0; i < 20 * 60; ++i) {
        step_boat(s, Controls{1.0, 0.0, i % 200 < 100 ? 1.0 : -1.0}, p, 0.05);
        REQUIRE(std::isfinite(s.position.x()));
        REQUIRE(std::abs(s.yaw_rate) < 5.0);
    }
}

TEST_CASE("the controller brakes when too fast and steers towards the field") {
    ControlParams cp;
    BoatState s;
    s.velocity = {30.0, 0.0};
    const Controls slow = control(s, Eigen::Vector2d(0.5, 0.0), cp);
    CHECK(slow.brake == 1.0);
    CHECK(slow.throttle == 0.0);
    CHECK(slow.rudder == 0.0);
    const Controls left = control(s, Eigen::Vector2d(0.0, 1.0), cp);
    CHECK(left.rudder == 1.0); // 5 x (pi/2) / (2 pi), clamped
}

TEST_CASE("the repulsion: zero beyond r_max, capped inside r_crit, starboard when head-on") {
    FieldParams f;
    CHECK(repulsion_strength(1000.0, f) == 0.0);
    CHECK(repulsion_strength(50.0, f) == f.repulsion_cap);
    CHECK(repulsion_strength(550.0, f) == doctest::Approx(2.0 * 0.25));
    BoatState self, other;
    self.position = {0.0, 0.0};
    self.bow = heading_vector(0.0); // east
    other.position = {500.0, 0.0};
    other.bow = heading_vector(std::numbers::pi); // west, straight at us
    const Eigen::Vector2d push = repulsion(self, other, 500.0, f);
    CHECK(push.x() < 0.0);
    CHECK(push.y() < 0.0); // to the east-bound boat's right: south
    // Not head-on (same course, ahead): straight away.
    other.bow = heading_vector(0.0);
    const Eigen::Vector2d behind = repulsion(self, other, 500.0, f);
    CHECK(behind.y() == doctest::Approx(0.0));
    // Goal attraction slows down near the goal.
    CHECK(goal_attraction({0.0, 0.0}, {100.0, 0.0}, f).norm() == doctest::Approx(0.5));
}
