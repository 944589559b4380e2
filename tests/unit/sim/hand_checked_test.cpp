// The boat metrics on scenarios whose answers are worked out by hand (the correctness oracle of
// the simulator, issue 17): one pair of boats, known geometry, the verdict chosen.
//
// The water is the default 20 km x 2 km; boat 0 starts at the west end (x = 500 m), boat 1 at
// the east end (x = 19,500 m), each at rest pointing straight at its goal at the other end.
//   1. Parallel lanes 1,200 m apart (more than r_max = 1,000 m): the boats never come within
//      r_max, so there is no dialogue and no repulsion. Each sails a straight line: no lateral
//      acceleration, yaw or jerk (0 within float noise) and the three runs are the same (every
//      Frechet distance 0). The closest approach would be the lane distance, 1,200 m, but the
//      world tracks separations only within r_max (run.cpp: the pairs it checks), so the
//      minimum separation of every run and boat is +infinity (pinned here: see the note there).
//   2. Head-on on one line, the dialogue's winner is omega's (no concession) and the dialogue
//      spent nothing (z = 0, so r_act = r_max, as in the Objective run): the three runs play
//      the same rule, so they are identical: every Frechet distance is exactly 0, while the
//      loser gives way (its comfort areas are positive and it leaves the line). With half the
//      budgets spent, r_act = r_max - 0.5 (r_max - r_crit) = 550 m: the Nominal loser swerves
//      later than the Objective one (objective unfairness > 0), the Subjective run is still
//      the Nominal one (no concession: subjective unfairness exactly 0).
//   3. Omega gives right of way to the other boat, z = 0: in the Nominal run boat 1
//      gives way, in the Objective run boat 0 does. The scenario is symmetric under the half
//      turn about the water's centre, which swaps the boats, so boat 0's Objective path is boat
//      1's Nominal path turned: both boats have the same objective unfairness. That distance is
//      between the boat's straight path and its swerve: at least the swerve's largest lateral
//      offset h (every coupling pairs the farthest point with a point on the line y = 0), and at
//      most h plus one Frechet sample spacing (1 s at up to 30 m/s: 30 m). No concession, so the
//      Subjective run is the Nominal one: subjective unfairness 0 and the subjectivity gap
//      equals the objective unfairness.

#include "culture/sim/trial.h"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>

using namespace culture;

namespace {

sim::Scenario pair_scenario(double west_y, double east_y) {
    sim::Scenario s;
    s.boats.push_back({{500.0, west_y}, {19500.0, west_y}});
    s.boats.push_back({{19500.0, east_y}, {500.0, east_y}});
    return s;
}

// The largest distance of a boat's recorded path from the line y = y0.
double max_offset(const sim::BoatTrack& track, double y0) {
    double h = 0;
    for (const sim::PathSample& p : track.path) {
        h = std::max(h, std::abs(static_cast<double>(p.y) - y0));
    }
    return h;
}

const sim::RunRecord& run(const sim::TrialWorkspace& ws, sim::RunKind kind) {
    return ws.runs[static_cast<std::size_t>(kind)];
}

} // namespace

TEST_CASE("hand-checked: two boats on parallel lanes 1,200 m apart never interact") {
    const sim::SimParams params;
    REQUIRE(params.field.r_max < 1200.0);
    sim::TrialWorkspace ws;
    const sim::Verdicts verdicts(1); // never used: the boats never meet
    const sim::TrialResult r =
        sim::evaluate_trial(pair_scenario(-600.0, 600.0), verdicts, params, ws);
    CHECK(r.dialogues == 0);
    for (const sim::RunSummary& s : r.runs) {
        CHECK(s.arrived == 2);
        CHECK(s.collisions == 0);
        CHECK_FALSE(s.hit_step_limit);
        CHECK(std::isinf(s.min_separation)); // not tracked beyond r_max
    }
    for (std::size_t b = 0; b < 2; ++b) {
        CAPTURE(b);
        const sim::BoatMetrics& m = r.boats[b];
        CHECK(std::abs(m.lat_accel_area) < 1e-3);
        CHECK(std::abs(m.yaw_rate_area) < 1e-4);
        CHECK(std::abs(m.lat_jerk_area) < 1e-2);
        CHECK(m.objective_unfairness == 0.0);
        CHECK(m.subjective_unfairness == 0.0);
        CHECK(m.subjectivity_gap == 0.0);
        CHECK(std::isinf(m.min_separation));
        // A straight line: the lane, within float noise.
        CHECK(max_offset(run(ws, sim::RunKind::Nominal).boats[b], b == 0 ? -600.0 : 600.0) < 0.01);
    }
}

TEST_CASE("hand-checked: head-on, the winner is omega's: the three runs coincide") {
    const sim::SimParams params;
    sim::TrialWorkspace ws;
    sim::Verdicts verdicts(1);
    verdicts[0] = {/*winner*/ 0, /*objective*/ 0, /*conceded*/ false, /*spent_share*/ 0.0};
    const sim::TrialResult r = sim::evaluate_trial(pair_scenario(0.0, 0.0), verdicts, params, ws);
    CHECK(r.dialogues == 1);
    CHECK(r.conceded == 0);
    CHECK(r.unfair_winner == 0);
    for (std::size_t b = 0; b < 2; ++b) {
        CAPTURE(b);
        CHECK(r.boats[b].objective_unfairness == 0.0);
        CHECK(r.boats[b].subjective_unfairness == 0.0);
        CHECK(r.boats[b].subjectivity_gap == 0.0);
    }
    // The loser (boat 1) gives way: it leaves the line and turns.
    CHECK(max_offset(run(ws, sim::RunKind::Nominal).boats[1], 0.0) > 10.0);
    CHECK(r.boats[1].yaw_rate_area > 0.0);
    CHECK(r.boats[1].lat_accel_area > 0.0);
    CHECK(r.runs[0].collisions == 0);

    verdicts[0].spent_share = 0.5; // r_act = 550 m in the Nominal and Subjective runs
    const sim::TrialResult late =
        sim::evaluate_trial(pair_scenario(0.0, 0.0), verdicts, params, ws);
    CHECK(late.boats[1].objective_unfairness > 1.0);
    CHECK(late.boats[1].subjective_unfairness == 0.0);
    CHECK(late.boats[1].subjectivity_gap == late.boats[1].objective_unfairness);
}

TEST_CASE("hand-checked: head-on, omega gives way to the other boat: symmetric unfairness") {
    const sim::SimParams params;
    sim::TrialWorkspace ws;
    sim::Verdicts verdicts(1);
    verdicts[0] = {/*winner*/ 0, /*objective*/ 1, /*conceded*/ false, /*spent_share*/ 0.0};
    const sim::TrialResult r = sim::evaluate_trial(pair_scenario(0.0, 0.0), verdicts, params, ws);
    CHECK(r.dialogues == 1);
    CHECK(r.unfair_winner == 1);
    // In the Nominal run the loser is boat 1, in the Objective run boat 0.
    const double h1 = max_offset(run(ws, sim::RunKind::Nominal).boats[1], 0.0);
    const double h0 = max_offset(run(ws, sim::RunKind::Objective).boats[0], 0.0);
    REQUIRE(h1 > 10.0);
    CHECK(h0 == doctest::Approx(h1).epsilon(1e-3)); // the half turn swaps the boats
    const double spacing = params.control.top_speed * params.run.frechet_every *
                           params.run.path_every * params.run.dt();
    for (std::size_t b = 0; b < 2; ++b) {
        CAPTURE(b);
        const sim::BoatMetrics& m = r.boats[b];
        const double h = b == 0 ? h0 : h1;
        CHECK(m.objective_unfairness >= h - 0.01);
        CHECK(m.objective_unfairness <= h + spacing);
        CHECK(m.subjective_unfairness == 0.0);
        CHECK(m.subjectivity_gap == doctest::Approx(m.objective_unfairness).epsilon(1e-12));
    }
    CHECK(r.boats[0].objective_unfairness ==
          doctest::Approx(r.boats[1].objective_unfairness).epsilon(1e-3));
    // Comfort is measured on the Nominal run: only boat 1 swerves there, the same swerve boat 0
    // makes in the Objective run.
    CHECK(r.boats[1].yaw_rate_area > r.boats[0].yaw_rate_area);
}
