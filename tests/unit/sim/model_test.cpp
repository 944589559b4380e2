// The boat model pinned like Box2D pins its world: its identity (a hash of every SimParams value
// and the model version) and trial 0's result (steps, paths, metrics) are constants here, so a
// change to the physics, the controller, the field, the parade's file or the metrics fails this
// test until it is meant (then: bump sim::kModelVersion if the code changed, and update the pins).
// boat-3 (the heading kept as a unit vector, Cephes' polynomial trigonometry, boats stepped two
// at a time in SSE2 lanes) changed results in their last bits only: trial 0's digest, which
// rounds to the store's resolution (0.1 m paths, 1e-6 areas), stayed the one of boat-2.

#include "culture/base/seeds.h"
#include "culture/compiler/compile.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/params.h"
#include "culture/sim/scenario.h"
#include "culture/sim/scenario_file.h"
#include "culture/sim/trial.h"

#include <cmath>
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <memory>
#include <string>

namespace sim = culture::sim;
namespace base = culture::base;

namespace {

// The identity moved from boat-2/197bc07d78a272d8 when the parade's six constants left params.h
// for sim/scenarios/parade.toml (a study keys the scenario by its own content hash); the trial pin
// below did not move: the parade file reproduces the trial bit for bit. boat-3: the physics
// above. boat-4: an encounter starts at a risk of collision (field.risk_distance, encounter.h);
// under the parade's paper rules that changes only the report, so the trial pin stayed.
const std::string kPinnedModel = "boat-4/9317b9974aeab166";
constexpr std::uint64_t kPinnedTrial0 = 0x6a5f0cf5ebd21dd;

struct Digest {
    std::uint64_t h = 0;
    void add(std::int64_t v) { h = base::derive_seed(h, static_cast<std::uint64_t>(v)); }
    // At the store's resolution (study.cpp): what a study records of the trial.
    void add(double v, double unit) { add(std::isfinite(v) ? std::llround(v / unit) : -1); }
};

} // namespace

TEST_CASE("the model's identity names every constant of params.h") {
    const sim::SimParams defaults;
    CHECK(sim::model_identity(defaults) == kPinnedModel);
    // One constant changed anywhere changes the identity; the step limit (a study parameter of
    // its own) does not.
    sim::SimParams p = defaults;
    p.boat.mass += 1;
    CHECK(sim::model_identity(p) != kPinnedModel);
    p = defaults;
    p.field.r_crit = 99;
    CHECK(sim::model_identity(p) != kPinnedModel);
    p = defaults;
    p.field.risk_distance = 150;
    CHECK(sim::model_identity(p) != kPinnedModel);
    p = defaults;
    p.run.frechet_every = 3;
    CHECK(sim::model_identity(p) != kPinnedModel);
    p = defaults;
    p.control.steer_gain = 5.5;
    CHECK(sim::model_identity(p) != kPinnedModel);
    p = defaults;
    p.run.max_steps = 1000;
    CHECK(sim::model_identity(p) == kPinnedModel);
}

TEST_CASE("trial 0 of seed 1 (boat.culture, defensive, g = 30) is pinned: steps, paths, metrics") {
    auto out = culture::compiler::compile_file(std::string(CULTURE_EXAMPLES_DIR) + "/boat.culture");
    REQUIRE(out.culture.has_value());
    const sim::SimParams params;
    const sim::Negotiator negotiator(*out.culture, "defensive", 30);
    const std::uint64_t seed = base::trial_seed(1, 0);
    // The paper's parade is a scenario file; it gives the trial the pin had before scenarios were
    // files.
    const sim::Scenario scenario = sim::draw_scenario(
        sim::load_scenario(std::string(CULTURE_SCENARIOS_DIR) + "/parade.toml"), seed);
    const auto boats = negotiator.draw_boats(seed, 16);
    sim::Negotiator::Worker worker(negotiator.context());
    const sim::Verdicts verdicts = negotiator.negotiate(boats, seed, worker);
    auto ws = std::make_unique<sim::TrialWorkspace>();
    const sim::TrialResult r = sim::evaluate_trial(scenario, verdicts, params, *ws);

    Digest d;
    for (const sim::RunSummary& run : r.runs) {
        d.add(run.steps);
        d.add(run.arrived);
        d.add(run.collisions);
        d.add(run.min_separation, 1e-3);
    }
    d.add(r.dialogues);
    d.add(r.conceded);
    d.add(r.unfair_winner);
    for (const sim::BoatMetrics& m : r.boats) {
        d.add(m.lat_accel_area, 1e-6);
        d.add(m.yaw_rate_area, 1e-6);
        d.add(m.lat_jerk_area, 1e-6);
        d.add(m.objective_unfairness, 1e-3);
        d.add(m.subjective_unfairness, 1e-3);
        d.add(m.subjectivity_gap, 1e-3);
        d.add(m.min_separation, 1e-3);
    }
    for (const sim::RunRecord& run : ws->runs) {
        for (const sim::BoatTrack& track : run.boats) {
            d.add(static_cast<std::int64_t>(track.path.size()));
            for (const sim::PathSample& s : track.path) {
                d.add(s.x, 0.1);
                d.add(s.y, 0.1);
            }
        }
    }
    INFO(fmt::format("trial 0 digest {:#x}", d.h));
    CHECK(d.h == kPinnedTrial0);
}
