// The step's kernels (sim/include/culture/sim/kernel.h, trig.h): the trigonometry against libm,
// and a boat stepped alone (a double: step_boat, control) against the same boat in a lane of
// boats (the run's form, run.cpp): the same bits, which is what makes a run's results the same
// in every build and for every grouping of boats into lanes.

#include "culture/base/rng.h"
#include "culture/sim/boat.h"
#include "culture/sim/controller.h"
#include "culture/sim/field.h"
#include "culture/sim/kernel.h"
#include "culture/sim/trig.h"

#include <bit>
#include <cmath>
#include <doctest/doctest.h>
#include <numbers>

namespace sim = culture::sim;
namespace lanes = culture::sim::lanes;
namespace trig = culture::sim::trig;

namespace {

// Units in the last place between two doubles of the same sign.
double ulps(double a, double b) {
    if (a == b) {
        return 0.0;
    }
    return std::abs(a - b) / std::abs(std::nextafter(b, 2.0 * b) - b);
}

bool same_bits(double a, double b) {
    return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

void check_same(const sim::BoatState& a, const sim::BoatState& b) {
    CHECK(same_bits(a.position.x(), b.position.x()));
    CHECK(same_bits(a.position.y(), b.position.y()));
    CHECK(same_bits(a.velocity.x(), b.velocity.x()));
    CHECK(same_bits(a.velocity.y(), b.velocity.y()));
    CHECK(same_bits(a.bow.x(), b.bow.x()));
    CHECK(same_bits(a.bow.y(), b.bow.y()));
    CHECK(same_bits(a.yaw_rate, b.yaw_rate));
    CHECK(same_bits(a.rudder, b.rudder));
    CHECK(same_bits(a.long_accel, b.long_accel));
    CHECK(same_bits(a.lat_accel, b.lat_accel));
}

// A boat somewhere in its envelope: under way or nearly at rest, turning, sliding.
sim::BoatState random_boat(culture::base::Rng& rng) {
    sim::BoatState s;
    s.position = {20000.0 * rng.unit(), 2000.0 * rng.unit() - 1000.0};
    const double speed = rng.unit() < 0.1 ? 0.4 * rng.unit() : 35.0 * rng.unit();
    const double course = 2.0 * std::numbers::pi * rng.unit();
    s.velocity = {speed * std::cos(course), speed * std::sin(course)};
    s.bow = sim::heading_vector(course + 0.6 * (rng.unit() - 0.5));
    s.yaw_rate = 2.0 * (rng.unit() - 0.5);
    s.rudder = 2.0 * rng.unit() - 1.0;
    s.long_accel = 6.0 * (rng.unit() - 0.5);
    s.lat_accel = 6.0 * (rng.unit() - 0.5);
    return s;
}

} // namespace

TEST_CASE("the trigonometry kernels agree with libm within 2 ulp") {
    double worst_sin = 0, worst_cos = 0, worst_atan = 0;
    for (int k = -4000; k <= 4000; ++k) {
        const double x = std::numbers::pi / 4 * k / 4000.0;
        if (x != 0.0) {
            worst_sin = std::max(worst_sin, ulps(trig::sin_small(x), std::sin(x)));
        }
        worst_cos = std::max(worst_cos, ulps(trig::cos_small(x), std::cos(x)));
    }
    // Every quadrant, every reduction of the atan (ratios from 1e-3 to 1e3, both axes).
    for (int k = 0; k < 4000; ++k) {
        const double angle = -std::numbers::pi + 2.0 * std::numbers::pi * (k + 0.5) / 4000.0;
        for (const double r : {1e-3, 0.5, 1.0, 7.0, 1e3}) {
            const double y = r * std::sin(angle), x = r * std::cos(angle);
            worst_atan = std::max(worst_atan, ulps(trig::atan2(y, x), std::atan2(y, x)));
            if (x > 0.0) {
                worst_atan = std::max(worst_atan, ulps(trig::atan_over(y, x), std::atan2(y, x)));
            }
        }
    }
    CHECK(worst_sin <= 2.0);
    CHECK(worst_cos <= 2.0);
    CHECK(worst_atan <= 2.0);
    CHECK(trig::atan2(0.0, 1.0) == 0.0);
    CHECK(trig::atan2(1.0, 0.0) == std::numbers::pi / 2);
    CHECK(trig::atan2(0.0, -1.0) == std::numbers::pi);
    // Beyond pi/4 (a turn of 15.7 rad/s at 20 Hz) libm's own.
    CHECK(trig::sin_small(1.0) == std::sin(1.0));
    CHECK(trig::cos_small(-2.0) == std::cos(-2.0));
}

TEST_CASE("a boat alone and in a lane of boats gets the same bits") {
    culture::base::Rng rng(23);
    const sim::BoatModel model(sim::BoatParams{}, 0.05);
    const sim::ControlParams control_params;
    const sim::FieldParams field_params;
    const sim::kernel::Constants<lanes::Lane> k(model, control_params, field_params);
    for (int round = 0; round < 200; ++round) {
        sim::kernel::Boats<lanes::Lane> lane_boats{};
        sim::BoatState alone[lanes::kWidth];
        Eigen::Vector2d goal[lanes::kWidth], push[lanes::kWidth];
        lanes::Lane gx{}, gy{}, fx{}, fy{}, top_speed{};
        for (int l = 0; l < lanes::kWidth; ++l) {
            alone[l] = random_boat(rng);
            sim::kernel::put(lane_boats, l, alone[l]);
            // Some boats at their goal (no attraction), some with no field at all.
            goal[l] =
                rng.unit() < 0.1 ? alone[l].position : Eigen::Vector2d(20000.0 * rng.unit(), 0.0);
            push[l] = rng.unit() < 0.5 ? Eigen::Vector2d(3.0 * rng.unit() - 1.5, rng.unit())
                                       : Eigen::Vector2d::Zero();
            gx[l] = goal[l].x();
            gy[l] = goal[l].y();
            fx[l] = push[l].x();
            fy[l] = push[l].y();
            top_speed[l] = control_params.top_speed;
        }
        sim::kernel::add_goal_attraction(lane_boats.px, lane_boats.py, gx, gy, k, fx, fy);
        const sim::kernel::Commands<lanes::Lane> commands =
            sim::kernel::control(lane_boats, fx, fy, top_speed, k);
        sim::kernel::step(lane_boats, commands, k);
        for (int l = 0; l < lanes::kWidth; ++l) {
            const Eigen::Vector2d field =
                push[l] + sim::goal_attraction(alone[l].position, goal[l], field_params);
            CHECK(same_bits(field.x(), fx[l]));
            CHECK(same_bits(field.y(), fy[l]));
            const sim::Controls c = sim::control(alone[l], field, control_params);
            CHECK(same_bits(c.throttle, commands.throttle[l]));
            CHECK(same_bits(c.brake, commands.brake[l]));
            CHECK(same_bits(c.rudder, commands.rudder[l]));
            sim::step_boat(alone[l], c, model);
            check_same(alone[l], sim::kernel::get(lane_boats, l));
        }
    }
}

TEST_CASE("the bow stays a unit vector through 20 minutes of hard turns") {
    sim::BoatState s;
    s.velocity = {20.0, 0.0};
    const sim::BoatModel model(sim::BoatParams{}, 0.05);
    double worst = 0;
    for (int i = 0; i < 24000; ++i) {
        sim::step_boat(s, {1.0, 0.0, (i / 400) % 2 == 0 ? 1.0 : -0.7}, model);
        worst = std::max(worst, std::abs(s.bow.norm() - 1.0));
    }
    CHECK(std::abs(s.yaw_rate) > 0.01); // it did turn
    CHECK(worst < 1e-15);
}
