// The encounter classification (encounter.h, COLREGs rules 13-15) and the give-way behaviour that
// follows it: geometries checked by hand, and runs of two boats.

#include "culture/sim/encounter.h"
#include "culture/sim/run.h"
#include "culture/sim/trial.h"

#include <array>
#include <cmath>
#include <doctest/doctest.h>
#include <limits>
#include <memory>
#include <numbers>

namespace sim = culture::sim;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kEast = 0.0, kNorth = kPi / 2, kWest = kPi, kSouth = -kPi / 2;

// A vessel at (x, y) on heading h (rad) at speed v (m/s) along it.
sim::BoatState vessel(double x, double y, double h, double v) {
    sim::BoatState s;
    s.position = {x, y};
    s.bow = sim::heading_vector(h);
    s.velocity = v * s.bow;
    return s;
}

constexpr double kNoLimit = std::numeric_limits<double>::infinity();

// The COLREGs sectors of two vessels at risk of collision (no limit on the closest approach),
// a at speed va and b at vb.
sim::EncounterClass classify(double ax, double ay, double ha, double bx, double by, double hb,
                             double va = 15, double vb = 15) {
    return sim::classify_encounter(vessel(ax, ay, ha, va), vessel(bx, by, hb, vb), kNoLimit);
}

} // namespace

TEST_CASE("head-on: reciprocal courses within 6 degrees, each ahead of the other's beam") {
    auto c = classify(0, 0, kEast, 800, 0, kWest);
    CHECK(c.type == sim::Encounter::HeadOn);
    CHECK(c.give_way == sim::kBothGiveWay);
    // Offset laterally, still reciprocal and closing: head-on (both to starboard).
    CHECK(classify(0, 0, kEast, 800, 300, kWest).type == sim::Encounter::HeadOn);
    // 5 degrees off reciprocal is head-on, 7 degrees is crossing.
    CHECK(classify(0, 0, kEast, 800, 0, kWest + 5 * kDeg).type == sim::Encounter::HeadOn);
    CHECK(classify(0, 0, kEast, 800, 0, kWest + 7 * kDeg).type == sim::Encounter::Crossing);
    // Reciprocal but already past each other (opening): clear, no encounter.
    CHECK(classify(0, 0, kEast, -800, 100, kWest).type == sim::Encounter::Clear);
    CHECK(classify(0, 0, kEast, -800, 100, kWest).give_way == sim::kNobodyGivesWay);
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

TEST_CASE("overtaking: more than 22.5 degrees abaft the beam on a similar course, faster") {
    // b dead astern of a, same course, faster: b overtakes and keeps clear.
    auto c = classify(0, 0, kEast, -600, 0, kEast, 10, 20);
    CHECK(c.type == sim::Encounter::Overtaking);
    CHECK(c.give_way == 1);
    c = classify(-600, 0, kEast, 0, 0, kEast, 20, 10);
    CHECK(c.type == sim::Encounter::Overtaking);
    CHECK(c.give_way == 0);
    // The sector's edge: 22.5 degrees abaft the beam is a bearing of 112.5 degrees.
    const double r = 600;
    auto at = [&](double bearing) {
        return classify(0, 0, kEast, r * std::cos(bearing * kDeg), r * std::sin(bearing * kDeg),
                        kEast + 20 * kDeg, 10, 20);
    };
    CHECK(at(-115).type == sim::Encounter::Overtaking);
    CHECK(at(-110).type == sim::Encounter::Crossing);
    CHECK(at(150).type == sim::Encounter::Overtaking);
    // From astern but on a crossing course (70 degrees off): crossing, not overtaking.
    CHECK(classify(0, 0, kEast, -600, -50, kEast + 70 * kDeg, 10, 30).type ==
          sim::Encounter::Crossing);
}

TEST_CASE("clear: no risk of collision, no encounter (COLREGs rule 7)") {
    // A follower at the leader's speed on its line never closes: not overtaking.
    CHECK(classify(0, 0, kEast, -600, 0, kEast, 30, 30).type == sim::Encounter::Clear);
    // Nor a slower one, nor one faster by less than kMinClosingSpeed.
    CHECK(classify(0, 0, kEast, -600, 0, kEast, 30, 20).type == sim::Encounter::Clear);
    CHECK(classify(0, 0, kEast, -600, 0, kEast, 30, 30.4).type == sim::Encounter::Clear);
    CHECK(classify(0, 0, kEast, -600, 0, kEast, 30, 31).type == sim::Encounter::Overtaking);
    // Parallel neighbours abeam, same course and speed: not crossing.
    CHECK(classify(0, 0, kEast, 0, 200, kEast, 30, 30).type == sim::Encounter::Clear);
    CHECK(classify(0, 0, kEast, 0, -50, kEast, 30, 30).type == sim::Encounter::Clear);
    // The closest approach decides under a limit: reciprocal courses 300 m apart pass clear of
    // a 100 m limit, 50 m apart they are head-on; crossing courses likewise.
    auto limited = [](sim::BoatState a, sim::BoatState b) {
        return sim::classify_encounter(a, b, 100.0).type;
    };
    CHECK(limited(vessel(0, 0, kEast, 15), vessel(800, 300, kWest, 15)) == sim::Encounter::Clear);
    CHECK(limited(vessel(0, 0, kEast, 15), vessel(800, 50, kWest, 15)) == sim::Encounter::HeadOn);
    const sim::EncounterClass crossing =
        sim::classify_encounter(vessel(0, 0, kEast, 15), vessel(520, -500, kNorth, 15), 100.0);
    CHECK(crossing.type == sim::Encounter::Crossing);
    CHECK(crossing.give_way == 0); // a has b on its starboard side
    CHECK(limited(vessel(0, 0, kEast, 15), vessel(900, -500, kNorth, 15)) ==
          sim::Encounter::Clear); // b crosses 400 m ahead of a: CPA about 280 m
    CHECK(sim::at_risk(vessel(0, 0, kEast, 15), vessel(800, 50, kWest, 15), 100.0));
    CHECK(!sim::at_risk(vessel(0, 0, kEast, 0), vessel(800, 50, kWest, 0), kNoLimit));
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

TEST_CASE("runs: a follower at the leader's speed and neighbours abeam meet clear") {
    auto ws = std::make_unique<sim::TrialWorkspace>();
    // Two vessels on one line at 30 m/s, the second 20 s behind (600 m): they meet (within
    // r_max) but never close while cruising (the run ends before the leader brakes at its
    // goal), so they are no encounter under either rules.
    sim::BoatPlan lead{{-4000, 0}, {4000, 0}};
    lead.speed = 30;
    sim::BoatPlan follow = lead;
    follow.depart = 20;
    sim::SimParams cruise;
    cruise.run.max_steps = 3000; // 150 s: the leader is 3500 m short of its goal
    for (sim::RoadRules rules : {sim::RoadRules::Paper, sim::RoadRules::Colregs}) {
        const sim::TrialResult t =
            sim::evaluate_trial(pair(rules, lead, follow), sim::Verdicts(1), cruise, *ws);
        const sim::PairEvents& ev = ws->runs[0].pairs[0];
        REQUIRE(ev.met != sim::kNever);
        CHECK(ev.encounter == static_cast<std::uint8_t>(sim::Encounter::Clear));
        CHECK(t.encounters[static_cast<std::size_t>(sim::Encounter::Clear)].pairs == 1);
        CHECK(t.encounters[static_cast<std::size_t>(sim::Encounter::Overtaking)].pairs == 0);
        CHECK(t.encounters[static_cast<std::size_t>(sim::Encounter::Clear)].culture_agrees == 0);
    }
    // Faster by 5 m/s, the follower comes up on the leader: overtaking, the follower gives way.
    follow.speed = 35;
    sim::evaluate_trial(pair(sim::RoadRules::Colregs, lead, follow), sim::Verdicts(1), cruise, *ws);
    CHECK(ws->runs[0].pairs[0].encounter == static_cast<std::uint8_t>(sim::Encounter::Overtaking));
    CHECK(ws->runs[0].pairs[0].give_way == 1);
    // Parallel neighbours abeam, 300 m apart, same course and speed: clear under colregs, and
    // neither leaves its line (no give-way push outside r_crit).
    const sim::RunRecord& abeam = two_boats(
        pair(sim::RoadRules::Colregs, {{-3000, 0}, {3000, 0}}, {{-3000, 300}, {3000, 300}}), 0,
        *ws);
    CHECK(abeam.pairs[0].encounter == static_cast<std::uint8_t>(sim::Encounter::Clear));
    float drift = 0;
    for (const sim::PathSample& p : abeam.boats[0].path) {
        drift = std::max(drift, std::abs(p.y));
    }
    CHECK(drift < 1);
}

TEST_CASE("a boat that never departs before the step limit has no metrics") {
    auto ws = std::make_unique<sim::TrialWorkspace>();
    sim::BoatPlan late{{3000, 50}, {-3000, 50}};
    sim::SimParams params;
    params.run.max_steps = 4000; // 200 s
    late.depart = 250;           // s: after the limit
    const sim::Scenario s = pair(sim::RoadRules::Paper, {{-3000, 0}, {3000, 0}}, late);
    const sim::TrialResult t = sim::evaluate_trial(s, sim::Verdicts(1), params, *ws);
    CHECK(t.not_departed == 1);
    REQUIRE(t.boats.size() == 2);
    CHECK(t.boats[0].sailed);
    CHECK(!t.boats[1].sailed);
    CHECK(t.dialogues == 0);
    // Departing before the limit, it sails and has metrics.
    sim::Scenario early = s;
    early.boats[1].depart = 100;
    const sim::TrialResult e = sim::evaluate_trial(early, sim::Verdicts(1), params, *ws);
    CHECK(e.not_departed == 0);
    CHECK(e.boats[1].sailed);
    CHECK(e.boats[1].objective_unfairness >= 0);
}
