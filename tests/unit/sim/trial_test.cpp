#include "culture/base/error.h"
#include "culture/base/seeds.h"
#include "culture/compiler/compile.h"
#include "culture/results/store.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/scenario.h"
#include "culture/sim/scenario_file.h"
#include "culture/sim/study.h"
#include "culture/sim/trial.h"

#include <cstring>
#include <doctest/doctest.h>
#include <filesystem>
#include <limits>
#include <memory>
#include <string>
#include <unistd.h>

using namespace culture;

namespace {

model::Culture load(const std::string& name) {
    compiler::CompileOutput out =
        compiler::compile_file(std::string(CULTURE_EXAMPLES_DIR) + "/" + name);
    REQUIRE(out.culture.has_value());
    return std::move(*out.culture);
}

const sim::ScenarioSpec& parade() {
    static const sim::ScenarioSpec spec =
        sim::load_scenario(std::string(CULTURE_SCENARIOS_DIR) + "/parade.toml");
    return spec;
}

struct Trial {
    sim::Scenario scenario;
    std::vector<model::Agent> boats;
    sim::Verdicts verdicts;
    sim::TrialResult result;
};

Trial run_trial(const sim::Negotiator& negotiator, std::uint64_t seed, std::uint64_t trial,
                sim::TrialWorkspace& ws, const sim::SimParams& params = {}) {
    Trial t;
    const std::uint64_t trial_seed = base::trial_seed(seed, trial);
    t.scenario = sim::draw_scenario(parade(), trial_seed);
    t.boats = negotiator.draw_boats(trial_seed, 16);
    sim::Negotiator::Worker worker(negotiator.context());
    t.verdicts = negotiator.negotiate(t.boats, trial_seed, worker);
    t.result = sim::evaluate_trial(t.scenario, t.verdicts, params, ws);
    return t;
}

} // namespace

TEST_CASE("the head-on parade: 8 boats a side, 1 km apart, starts and goals in the band") {
    const sim::Scenario s = sim::draw_scenario(parade(), 3);
    REQUIRE(s.boats.size() == 16);
    CHECK(s.rules == sim::RoadRules::Paper);
    for (std::size_t i = 0; i < s.boats.size(); ++i) {
        const bool from_west = i < 8;
        CHECK(s.boats[i].fleet == (from_west ? 0U : 1U));
        CHECK(std::abs(s.boats[i].start.y()) <= 200.0);
        CHECK(std::abs(s.boats[i].goal.y()) <= 200.0);
        CHECK((s.boats[i].goal.x() > s.boats[i].start.x()) == from_west);
        CHECK(s.boats[i].depart == 0.0);
        for (std::size_t j = 0; j < i; ++j) {
            CHECK(std::abs(s.boats[i].start.x() - s.boats[j].start.x()) >= 1000.0);
        }
    }
}

TEST_CASE("a boat trial: everyone arrives, nobody collides, and it is reproducible") {
    const model::Culture boat = load("boat.culture");
    const sim::Negotiator negotiator(boat, "defensive", 30);
    auto ws = std::make_unique<sim::TrialWorkspace>();
    const Trial a = run_trial(negotiator, 7, 0, *ws);
    for (const sim::RunSummary& r : a.result.runs) {
        CHECK(r.arrived == 16);
        CHECK_FALSE(r.hit_step_limit);
        CHECK(r.collisions == 0);
        CHECK(r.min_separation > 20.0);
    }
    // Every west boat meets every east boat head-on: at least 64 dialogues.
    CHECK(a.result.dialogues >= 64);
    CHECK(a.result.boats.size() == 16);
    for (const sim::BoatMetrics& m : a.result.boats) {
        CHECK(m.lat_accel_area > 0.0);
        CHECK(m.subjectivity_gap >= 0.0);
    }
    // With no concession, the Subjective run is the Nominal one.
    if (a.result.conceded == 0) {
        for (const sim::BoatMetrics& m : a.result.boats) {
            CHECK(m.subjective_unfairness == 0.0);
        }
    }
    const Trial b = run_trial(negotiator, 7, 0, *ws);
    CHECK(b.result.runs[0].steps == a.result.runs[0].steps);
    for (std::size_t i = 0; i < 16; ++i) {
        CHECK(b.result.boats[i].lat_jerk_area == a.result.boats[i].lat_jerk_area);
        CHECK(b.result.boats[i].objective_unfairness == a.result.boats[i].objective_unfairness);
    }
    const Trial c = run_trial(negotiator, 7, 1, *ws);
    CHECK(c.scenario.boats[0].start.y() != a.scenario.boats[0].start.y());
}

TEST_CASE("the loser gives way from the activation radius of the paper's definition") {
    // One pair, head-on on the same line: boat 0 wins, all of both budgets spent (z = 2g), so
    // r_act = r_crit; then nothing spent, so r_act = r_max.
    sim::SimParams params;
    sim::Scenario s;
    s.boats.push_back({{0.0, 0.0}, {6000.0, 0.0}});
    s.boats.push_back({{3000.0, 0.0}, {-3000.0, 0.0}});
    auto ws = std::make_unique<sim::TrialWorkspace>();
    for (const double share : {1.0, 0.5, 0.0}) {
        sim::Verdicts v(1);
        v[0].winner = 0;
        v[0].objective = 1;
        v[0].spent_share = share;
        sim::run_world(s, v, sim::RunKind::Nominal, params, ws->world, ws->runs[0]);
        const sim::RunRecord& r = ws->runs[0];
        REQUIRE(r.pairs[0].activated != sim::kNever);
        // Closing at about 60 m/s: the path sample at or before the activation step (at most
        // half a second, 30 m, earlier) gives the distance.
        const double r_act =
            params.field.r_max - share * (params.field.r_max - params.field.r_crit);
        const sim::PathSample& loser =
            r.boats[1].path[r.pairs[0].activated / params.run.path_every];
        const sim::PathSample& winner =
            r.boats[0].path[r.pairs[0].activated / params.run.path_every];
        const double gap = std::abs(loser.x - winner.x);
        CHECK(gap >= r_act - 4.0); // one step closes about 3 m
        CHECK(gap <= r_act + 35.0);
        CHECK(r.collisions == 0);
    }
    // The Objective run follows omega (boat 1 wins): boat 0 gives way from r_max.
    sim::Verdicts v(1);
    v[0].objective = 1;
    sim::run_world(s, v, sim::RunKind::Objective, params, ws->world, ws->runs[2]);
    CHECK(ws->runs[2].pairs[0].activated == ws->runs[2].pairs[0].met);
    // In the Subjective run a conceded loser does not give way at all.
    v[0].conceded = true;
    sim::run_world(s, v, sim::RunKind::Subjective, params, ws->world, ws->runs[1]);
    CHECK(ws->runs[1].pairs[0].activated == sim::kNever);
}

namespace {

// One run stepped by hand, the wide path (four boats per AVX2 register) on or off, with this
// skin of the near pairs' list.
void run_by_hand(const sim::Scenario& s, const sim::Verdicts& v, sim::RunKind kind, bool wide,
                 double skin, sim::World& w, sim::RunRecord& r) {
    const sim::SimParams params;
    sim::make_world(s, v, kind, params, w, r);
    w.wide = wide && w.wide; // without the wide path (CPU, build: lanes.h) both are narrow
    w.skin = skin;
    while (sim::step_world(w, r)) {
    }
    sim::finish_world(w, r);
}

void check_same_run(const sim::RunRecord& a, const sim::RunRecord& b) {
    REQUIRE(a.steps == b.steps);
    CHECK(a.collisions == b.collisions);
    CHECK(std::memcmp(&a.min_separation, &b.min_separation, sizeof(double)) == 0);
    REQUIRE(a.pairs.size() == b.pairs.size());
    for (std::size_t p = 0; p < a.pairs.size(); ++p) {
        CHECK(a.pairs[p].met == b.pairs[p].met);
        CHECK(a.pairs[p].activated == b.pairs[p].activated);
        CHECK(a.pairs[p].critical == b.pairs[p].critical);
        CHECK(std::memcmp(&a.pairs[p].min_distance, &b.pairs[p].min_distance, sizeof(float)) == 0);
    }
    REQUIRE(a.boats.size() == b.boats.size());
    for (std::size_t i = 0; i < a.boats.size(); ++i) {
        const sim::BoatTrack &x = a.boats[i], &y = b.boats[i];
        CHECK(x.done_step == y.done_step);
        REQUIRE(x.path.size() == y.path.size());
        CHECK(std::memcmp(x.path.data(), y.path.data(), x.path.size() * sizeof(x.path[0])) == 0);
        const std::size_t steps = std::min<std::size_t>(x.lat_accel.size(), a.steps);
        CHECK(std::memcmp(x.lat_accel.data(), y.lat_accel.data(), steps * sizeof(float)) == 0);
        CHECK(std::memcmp(x.yaw_rate.data(), y.yaw_rate.data(), steps * sizeof(float)) == 0);
    }
}

} // namespace

TEST_CASE("a run gets the same bits with its boats moved four or two at a time, and whatever "
          "the skin of its near pairs") {
    const model::Culture boat = load("boat.culture");
    const sim::Negotiator negotiator(boat, "defensive", 30);
    sim::Negotiator::Worker worker(negotiator.context());
    auto wide = std::make_unique<sim::TrialWorkspace>();
    auto narrow = std::make_unique<sim::TrialWorkspace>();
    // 16 boats (four wide registers), and 13 (a chunk left over, a lane past the last boat).
    for (const std::uint32_t n : {16U, 13U}) {
        const std::uint64_t seed = base::trial_seed(5, n);
        sim::Scenario s = sim::draw_scenario(parade(), seed);
        s.boats.resize(n);
        const sim::Verdicts v = negotiator.negotiate(negotiator.draw_boats(seed, n), seed, worker);
        for (const sim::RunKind kind : sim::kRunKinds) {
            // Narrow, every pair's distance at every step: the plain computation.
            run_by_hand(s, v, kind, false, std::numeric_limits<double>::infinity(), narrow->world,
                        narrow->runs[0]);
            run_by_hand(s, v, kind, true, sim::kNearSkin, wide->world, wide->runs[0]);
            check_same_run(wide->runs[0], narrow->runs[0]);
            // A skin of 6 m: listed again every other step or so.
            run_by_hand(s, v, kind, true, 6.0, wide->world, wide->runs[0]);
            check_same_run(wide->runs[0], narrow->runs[0]);
        }
    }
}

TEST_CASE("another culture with a motion and a population drives the boats just as well") {
    const model::Culture corridor = load("corridor.culture");
    const sim::Negotiator negotiator(corridor, "min_cost", 6);
    auto ws = std::make_unique<sim::TrialWorkspace>();
    const Trial t = run_trial(negotiator, 3, 0, *ws);
    CHECK(t.result.runs[0].arrived == 16);
    CHECK(t.result.dialogues >= 64);
    CHECK(t.boats[0].values.size() == corridor.features.size());
}

TEST_CASE("cultures the simulator cannot use are refused, saying what is missing") {
    model::Culture boat = load("boat.culture");
    // No `population` block is not missing anything: boats are drawn as `play` draws agents
    // (runtime/SEMANTICS.md, section 6), here uniformly over every feature's domain.
    model::Culture no_population = boat;
    no_population.population = {};
    const sim::Negotiator uniform(no_population, "defensive", 30);
    const std::vector<model::Agent> boats = uniform.draw_boats(7, 40);
    REQUIRE(boats.size() == 40);
    for (const model::Agent& b : boats) {
        for (model::FeatureId f = 0; f < b.values.size(); ++f) {
            CHECK(b.values[f] >= boat.features[f].min);
            CHECK(b.values[f] <= boat.features[f].max);
        }
    }
    model::Culture no_motion = boat;
    for (model::Argument& a : no_motion.arguments) {
        a.motion = false;
    }
    CHECK_THROWS_WITH_AS(sim::Negotiator(no_motion, "defensive", 30),
                         doctest::Contains("has no motion"), sim::CultureError);
    CHECK_THROWS_WITH_AS(sim::Negotiator(boat, "sneaky", 30), doctest::Contains("strategies:"),
                         base::UsageError);
    CHECK_THROWS_AS(sim::Negotiator(boat, "defensive", 0), base::UsageError);
    // 2g stays an int32: the largest budget is refused one above it, not overflowed.
    CHECK_NOTHROW(sim::Negotiator(boat, "defensive", sim::kMaxBudget));
    CHECK_THROWS_AS(sim::Negotiator(boat, "defensive", sim::kMaxBudget + 1), base::UsageError);
}

TEST_CASE("negotiators sharing one experiment context play as those with their own") {
    const model::Culture boat = load("boat.culture");
    const auto context = sim::make_context(boat, {"min_cost", "defensive"});
    const sim::Negotiator shared_min(context, "min_cost", 30), shared_def(context, "defensive", 30);
    const sim::Negotiator own_def(boat, "defensive", 30);
    // One worker on the shared context serves both strategies; pairs played in any order.
    sim::Negotiator::Worker worker(*context), own_worker(own_def.context());
    const std::uint64_t seed = base::trial_seed(4, 2);
    const auto boats = own_def.draw_boats(seed, 16);
    (void)shared_min.negotiate(boats, seed, worker);
    const sim::Verdicts a = shared_def.negotiate(boats, seed, worker);
    const sim::Verdicts b = own_def.negotiate(boats, seed, own_worker);
    REQUIRE(a.size() == b.size());
    for (std::size_t p = 0; p < a.size(); ++p) {
        CHECK(a[p].winner == b[p].winner);
        CHECK(a[p].objective == b[p].objective);
        CHECK(a[p].conceded == b[p].conceded);
        CHECK(a[p].spent_share == b[p].spent_share);
    }
    CHECK_THROWS_WITH_AS(sim::Negotiator(context, "offensive", 30),
                         doctest::Contains("was not built"), std::invalid_argument);
    CHECK_THROWS_WITH_AS(sim::make_context(boat, {"defensive", "sneaky"}),
                         doctest::Contains("unknown strategy 'sneaky' (strategies:"),
                         base::UsageError);
}

TEST_CASE("a study's store is the same for 1 and 2 threads, and --resume finishes the work") {
    const model::Culture boat = load("boat.culture");
    sim::StudyOptions o;
    o.culture_label = "boat.culture";
    o.scenario = parade();
    o.scenario_label = "parade.toml";
    o.trials = 1;
    o.strategies = {"min_cost", "defensive"};
    o.privacy_agents = 40;
    o.privacy_dialogues = 300;
    const std::filesystem::path root = std::filesystem::temp_directory_path() /
                                       ("culture-sim-study-" + std::to_string(::getpid()));
    std::filesystem::remove_all(root);
    study::RunControl control;
    control.quiet = true;
    control.threads = 1;
    control.out = root / "one";
    const study::RunSummary one = sim::run_study(boat, o, control);
    CHECK(one.computed == 2 * 1 + 2);
    CHECK(one.threads == 1);
    control.threads = 2;
    control.out = root / "two";
    CHECK(sim::run_study(boat, o, control).threads == 2);
    const auto digest = [](const std::filesystem::path& dir) {
        return results::Store::open(dir).content_digest();
    };
    CHECK(digest(root / "one") == digest(root / "two"));
    // Threads are capped to the work: 4 units never get 64 threads.
    control.threads = 64;
    control.out = root / "capped";
    CHECK(sim::run_study(boat, o, control).threads == 4);
    // A store of the first trials only, resumed with more trials, is refused (other parameters);
    // resumed with the same ones it has nothing left to do and keeps its content.
    control.resume = true;
    control.out = root / "two";
    const study::RunSummary again = sim::run_study(boat, o, control);
    CHECK(again.computed == 0);
    CHECK(again.in_store == 4);
    CHECK(digest(root / "two") == digest(root / "one"));
    o.trials = 2;
    CHECK_THROWS_WITH_AS(sim::run_study(boat, o, control), doctest::Contains("trials"),
                         results::StoreError);
    // A new run refuses to overwrite a store.
    control.resume = false;
    o.trials = 1;
    control.out = root / "one";
    CHECK_THROWS_AS(sim::run_study(boat, o, control), results::StoreError);
    // Shards 1/2 and 2/2 hold the units of the whole run between them.
    control.shard_count = 2;
    for (std::int64_t k = 0; k < 2; ++k) {
        control.shard_index = k;
        control.out = root / ("shard" + std::to_string(k));
        CHECK(sim::run_study(boat, o, control).computed == 2);
    }
    // The privacy experiment's histogram holds every dialogue.
    const results::Store store = results::Store::open(root / "one");
    std::int64_t dialogues = 0;
    store.for_each_row("privacy",
                       [&](const results::RowView& row) { dialogues += row["dialogues"]; });
    CHECK(dialogues == 2 * 300);
    std::filesystem::remove_all(root);
}
