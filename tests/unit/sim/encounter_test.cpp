// The encounter classification (encounter.h, COLREGs rules 13-15) and the give-way behaviour that
// follows it: geometries checked by hand, and runs of two boats.

#include "culture/sim/encounter.h"
#include "culture/sim/run.h"
#include "culture/sim/trial.h"

#include <array>
#include <cmath>
#include <doctest/doctest.h>
#include <memory>
#include <numbers>

namespace sim = culture::sim;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEast = 0.0, kNorth = kPi / 2, kWest = kPi, kSouth = -kPi / 2;

sim::EncounterClass classify(double ax, double ay, double ha, double bx, double by, double hb) {
    return sim::classify_encounter({ax, ay}, ha, {bx, by}, hb);
}

} // namespace

TEST_CASE("head-on: reciprocal courses within 6 degrees, each ahead of the other's beam") {
    auto c = classify(0, 0, kEast, 800, 0, kWest);
    CHECK(c.type == sim::Encounter::HeadOn);
    CHECK(c.give_way == sim::kBothGiveWay);
    // Offset laterally, still reciprocal: head-on (both to starboard).
    CHECK(classify(0, 0, kEast, 800, 300, kWest).type == sim::Encounter::HeadOn);
    // 5 degrees off reciprocal is head-on, 7 degrees is crossing.
    CHECK(classify(0, 0, kEast, 800, 0, kWest + 5 * kDeg).type == sim::Encounter::HeadOn);
    CHECK(classify(0, 0, kEast, 800, 0, kWest + 7 * kDeg).type == sim::Encounter::Crossing);
    // Reciprocal but already past each other (each abaft the other's beam): not head-on.
    CHECK(classify(0, 0, kEast, -800, 100, kWest).type != sim::Encounter::HeadOn);
}

TEST_CASE("crossing: the vessel that has the other on its starboard side gives way") {
    // a heads east, b comes from the south heading north, ahead of a and to its right.
    auto c = classify(0, 0, kEast, 500, -500, kNorth);
    CHECK(c.type == sim::Encounter::Crossing);
    CHECK(c.give_way == 0);
    // The same encounter with the names swapped: the give-way vessel follows.
    c = classify(500, -500, kNorth, 0, 0, kEast);
    CHECK(c.type == sim::Encounter::Crossing);
    CHECK(c.give_way == 1);
    // b from the north heading south is on a's port side: b gives way.
    c = classify(0, 0, kEast, 500, 500, kSouth);
    CHECK(c.type == sim::Encounter::Crossing);
    CHECK(c.give_way == 1);
    CHECK(sim::relative_bearing({0, 0}, kEast, {500, -500}) == doctest::Approx(-kPi / 4));
    CHECK(sim::relative_bearing({0, 0}, kNorth, {-1, 0}) == doctest::Approx(kPi / 2));
}

TEST_CASE("overtaking: more than 22.5 degrees abaft the beam on a similar course") {
    // b dead astern of a, same course: b overtakes and keeps clear.
    auto c = classify(0, 0, kEast, -600, 0, kEast);
    CHECK(c.type == sim::Encounter::Overtaking);
    CHECK(c.give_way == 1);
    c = classify(-600, 0, kEast, 0, 0, kEast);
    CHECK(c.type == sim::Encounter::Overtaking);
    CHECK(c.give_way == 0);
    // The sector's edge: 22.5 degrees abaft the beam is a bearing of 112.5 degrees.
    const double r = 600;
    auto at = [&](double bearing) {
        return classify(0, 0, kEast, r * std::cos(bearing * kDeg), r * std::sin(bearing * kDeg),
                        kEast + 20 * kDeg);
    };
    CHECK(at(-115).type == sim::Encounter::Overtaking);
    CHECK(at(-110).type == sim::Encounter::Crossing);
    CHECK(at(150).type == sim::Encounter::Overtaking);
    // From astern but on a crossing course (70 degrees off): crossing, not overtaking.
    CHECK(classify(0, 0, kEast, -600, -50, kEast + 70 * kDeg).type == sim::Encounter::Crossing);
}

namespace {

// Two boats and one verdict under `rules`; returns the Nominal record.
const sim::RunRecord& two_boats(sim::Scenario s, std::uint8_t winner, sim::TrialWorkspace& ws,
                                double spent_share = 0.5) {
    sim::Verdicts v(1);
    v[0].winner = v[0].objective = winner;
    v[0].spent_share = spent_share;
    static const sim::SimParams params;
    sim::evaluate_trial(s, v, params, ws);
    return ws.runs[0];
}

sim::Scenario pair(sim::RoadRules rules, sim::BoatPlan a, sim::BoatPlan b) {
    sim::Scenario s;
    s.rules = rules;
    s.water.min = {-5000, -5000};
    s.water.max = {5000, 5000};
    s.fleet_names = {"a", "b"};
    b.fleet = 1;
    s.boats = {a, b};
    return s;
}

} // namespace

TEST_CASE("give-way behaviour follows the encounter under the colregs rules") {
    auto ws = std::make_unique<sim::TrialWorkspace>();
    // Crossing: a eastbound, b northbound, on a collision course; a loses the dialogue, so it
    // gives way and passes astern of b: b crosses a's track first, and a reaches b's track after.
    const sim::Scenario crossing =
        pair(sim::RoadRules::Colregs, {{-3000, 0}, {3000, 0}}, {{0, -3000}, {0, 3000}});
    const sim::RunRecord& r = two_boats(crossing, 1, *ws);
    REQUIRE(r.pairs[0].encounter == static_cast<std::uint8_t>(sim::Encounter::Crossing));
    CHECK(r.pairs[0].give_way == 0); // COLREGs agrees: b is on a's starboard side
    CHECK(r.collisions == 0);
    CHECK(r.arrived == 2);
    auto crosses = [](const sim::BoatTrack& t, bool along_x) { // index of the sample crossing 0
        for (std::size_t k = 1; k < t.path.size(); ++k) {
            const float before = along_x ? t.path[k - 1].x : t.path[k - 1].y;
            const float after = along_x ? t.path[k].x : t.path[k].y;
            if ((before < 0) != (after < 0)) {
                return k;
            }
        }
        return t.path.size();
    };
    CHECK(crosses(r.boats[1], false) < crosses(r.boats[0], true)); // b passes first: a astern
    // When a crosses x = 0, b is already north of a (a passed astern of b).
    const std::size_t k = crosses(r.boats[0], true);
    REQUIRE(k < r.boats[1].path.size());
    CHECK(r.boats[1].path[k].y > r.boats[0].path[k].y + 50);

    // Overtaking: b, faster, comes up behind a; b wins the dialogue, yet it keeps clear (it is
    // the one pushed aside), and a holds its line.
    sim::BoatPlan slow{{-3000, 0}, {4000, 0}};
    slow.speed = 12;
    const sim::BoatPlan fast{{-4000, 0}, {4000, 0}};
    const sim::RunRecord& o = two_boats(pair(sim::RoadRules::Colregs, slow, fast), 1, *ws);
    REQUIRE(o.pairs[0].encounter == static_cast<std::uint8_t>(sim::Encounter::Overtaking));
    CHECK(o.pairs[0].give_way == 1);
    CHECK(o.collisions == 0);
    float fast_off = 0, slow_off = 0;
    for (const sim::PathSample& p : o.boats[1].path) {
        fast_off = std::max(fast_off, std::abs(p.y));
    }
    for (const sim::PathSample& p : o.boats[0].path) {
        slow_off = std::max(slow_off, std::abs(p.y));
    }
    CHECK(fast_off > 50);
    CHECK(slow_off < fast_off / 2);
    // Under the paper's rules the dialogue decides: the slow loser is pushed instead.
    const sim::RunRecord& p = two_boats(pair(sim::RoadRules::Paper, slow, fast), 1, *ws);
    float paper_slow_off = 0;
    for (const sim::PathSample& s : p.boats[0].path) {
        paper_slow_off = std::max(paper_slow_off, std::abs(s.y));
    }
    CHECK(paper_slow_off > slow_off);
}

TEST_CASE("head-on under the colregs rules: both turn to starboard and pass port to port") {
    // Both budgets spent (r_act = r_crit): the loser turns late, so the winner, inside r_crit,
    // turns too; each to its own starboard (eastbound a to the south, westbound b to the north).
    auto ws = std::make_unique<sim::TrialWorkspace>();
    const sim::Scenario s =
        pair(sim::RoadRules::Colregs, {{-3000, 0}, {3000, 0}}, {{3000, 10}, {-3000, 10}});
    auto extremes = [](const sim::RunRecord& r) {
        float a_south = 0, a_north = 0, b_north = 0;
        for (const sim::PathSample& p : r.boats[0].path) {
            a_south = std::min(a_south, p.y);
            a_north = std::max(a_north, p.y);
        }
        for (const sim::PathSample& p : r.boats[1].path) {
            b_north = std::max(b_north, p.y);
        }
        return std::array<float, 3>{a_south, a_north, b_north};
    };
    const sim::RunRecord& late = two_boats(s, 0, *ws, 1.0);
    REQUIRE(late.pairs[0].encounter == static_cast<std::uint8_t>(sim::Encounter::HeadOn));
    CHECK(late.pairs[0].give_way == sim::kBothGiveWay);
    CHECK(late.collisions == 0);
    auto [a_south, a_north, b_north] = extremes(late);
    CHECK(a_south < -5);
    CHECK(a_north < 1);
    CHECK(b_north > 25);
    // Nothing spent (r_act = r_max): the loser turns early and the winner holds its course.
    const sim::RunRecord& early = two_boats(s, 0, *ws, 0.0);
    CHECK(early.collisions == 0);
    const std::array<float, 3> e = extremes(early);
    CHECK(e[0] > -1);
    CHECK(e[2] > 40);
}
