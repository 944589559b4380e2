// culture._culture.sim_trial and run_sim_study: the boat simulator (`culture sim`) from Python.
// A trial is computed as `culture sim FILE --seed S --trial T` computes it, through the
// simulator's entry points (negotiate.h, scenario.h, trial.h), and keeps its three runs' records
// for the arrays Python reads (metrics, verdicts, paths) and the same SVG and HTML replay. The
// study is `culture sim --trials N --out DIR` on the one runner (sim/study.h), with the progress
// hook of progress.h. culture/_sim.py turns the columns into DataFrames.

#include "bindings.h"
#include "culture/base/error.h"
#include "culture/base/seeds.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/replay.h"
#include "culture/sim/scenario.h"
#include "culture/sim/scenario_file.h"
#include "culture/sim/study.h"
#include "culture/sim/svg.h"
#include "culture/sim/trajectories.h"
#include "culture/sim/trial.h"
#include "progress.h"

#include <filesystem>
#include <fmt/format.h>
#include <limits>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

namespace culture::python {

namespace {

// One simulated trial, with everything its views need.
struct SimTrial {
    CulturePtr culture;
    std::string strategy;
    std::int32_t budget = 0;
    std::uint64_t seed = 0, trial = 0;
    sim::SimParams params;
    std::unique_ptr<sim::Negotiator> negotiator; // for the replay's transcripts
    sim::ScenarioSpec spec;                      // the scenario file's
    sim::Scenario scenario;                      // this trial's draw of it
    std::vector<model::Agent> boats;
    sim::Verdicts verdicts;
    sim::TrialResult result;
    std::unique_ptr<sim::TrialWorkspace> workspace = std::make_unique<sim::TrialWorkspace>();

    std::uint32_t count() const { return static_cast<std::uint32_t>(boats.size()); }
    const sim::RunRecord& run(sim::RunKind kind) const {
        return workspace->runs[static_cast<std::size_t>(kind)];
    }
    sim::ReplayInput replay() const {
        return {culture->model(), scenario, boats, verdicts, result,    *workspace, params,
                strategy,         budget,   seed,  trial,    spec.name, spec.title, {}};
    }
};
using SimTrialPtr = std::shared_ptr<SimTrial>;

// budget=None: the culture's `budget`, as `culture sim` without --budget.
std::int32_t budget_of(const model::Culture& culture, const std::optional<std::int64_t>& budget) {
    if (!budget) {
        if (!culture.default_budget) {
            throw py::value_error("budget: give budget= (the culture declares no `budget`)");
        }
        return *culture.default_budget;
    }
    if (*budget < 1 || *budget > sim::kMaxBudget) {
        throw py::value_error(
            fmt::format("budget={}: give 1..{} (per boat)", *budget, sim::kMaxBudget));
    }
    return static_cast<std::int32_t>(*budget);
}

std::uint32_t step_limit_of(const std::optional<std::int64_t>& limit) {
    if (!limit) {
        return sim::RunParams{}.max_steps;
    }
    if (*limit < 1 || *limit > sim::kMaxStepLimit) {
        throw py::value_error(fmt::format("step_limit={}: give 1..{}", *limit, sim::kMaxStepLimit));
    }
    return static_cast<std::uint32_t>(*limit);
}

sim::RunKind run_kind(const std::string& name) {
    for (sim::RunKind kind : sim::kRunKinds) {
        if (name == sim::run_kind_name(kind)) {
            return kind;
        }
    }
    throw py::value_error(
        fmt::format("run '{}': the runs are nominal, subjective and objective", name));
}

SimTrialPtr simulate(const CulturePtr& culture, std::uint64_t seed, std::int64_t trial,
                     const std::string& strategy, const std::optional<std::int64_t>& budget,
                     const std::optional<std::int64_t>& step_limit,
                     const std::filesystem::path& scenario) {
    if (trial < 0 || trial >= static_cast<std::int64_t>(sim::kMaxTrials)) {
        throw py::value_error(fmt::format("trial={}: give 0..{}", trial, sim::kMaxTrials - 1));
    }
    auto t = std::make_shared<SimTrial>();
    t->culture = culture;
    t->strategy = strategy;
    t->budget = budget_of(culture->model(), budget);
    t->seed = seed;
    t->trial = static_cast<std::uint64_t>(trial);
    t->params.run.max_steps = step_limit_of(step_limit);
    t->spec = sim::load_scenario(scenario); // a ScenarioError names the line: ValueError
    {
        py::gil_scoped_release unlocked;
        // The sequence of `culture sim` (compiler/driver/cmd_sim.cpp) and of the boat study's
        // trial units (sim/src/study.cpp), seeds by the one rule (base/seeds.h).
        t->negotiator = std::make_unique<sim::Negotiator>(culture->model(), strategy, t->budget);
        const std::uint64_t trial_seed = base::trial_seed(seed, t->trial);
        t->scenario = sim::draw_scenario(t->spec, trial_seed);
        t->boats = t->negotiator->draw_boats(trial_seed,
                                             static_cast<std::uint32_t>(t->scenario.boats.size()));
        sim::Negotiator::Worker worker(t->negotiator->context());
        t->verdicts = t->negotiator->negotiate(t->boats, trial_seed, worker);
        t->result = sim::evaluate_trial(t->scenario, t->verdicts, t->params, *t->workspace);
    }
    return t;
}

template <typename T> py::array_t<T> array_of(const std::vector<T>& values) {
    return py::array_t<T>(static_cast<py::ssize_t>(values.size()), values.data());
}

// The three runs: one entry per run, as `culture sim` prints them.
py::dict runs(const SimTrial& t) {
    std::vector<std::string> names;
    std::vector<std::uint32_t> steps, arrived, collisions, obstacle_hits, off_water;
    std::vector<double> seconds, separation;
    std::vector<std::uint8_t> limit;
    for (sim::RunKind kind : sim::kRunKinds) {
        const sim::RunSummary& r = t.result.runs[static_cast<std::size_t>(kind)];
        names.emplace_back(sim::run_kind_name(kind));
        steps.push_back(r.steps);
        seconds.push_back(r.steps / t.params.run.hz);
        limit.push_back(r.hit_step_limit ? 1 : 0);
        arrived.push_back(r.arrived);
        collisions.push_back(r.collisions);
        separation.push_back(r.min_separation);
        obstacle_hits.push_back(r.obstacle_hits);
        off_water.push_back(sim::boats_off_water(t.workspace->runs[static_cast<std::size_t>(kind)],
                                                 t.scenario.water));
    }
    py::dict out;
    out["run"] = names;
    out["steps"] = array_of(steps);
    out["seconds"] = array_of(seconds);
    out["step_limit_reached"] = array_of(limit).attr("astype")("bool");
    out["arrived"] = array_of(arrived);
    out["collisions"] = array_of(collisions);
    out["min_separation"] = array_of(separation);
    out["obstacle_hits"] = array_of(obstacle_hits);
    out["off_water"] = array_of(off_water); // boats whose path left the water
    return out;
}

// The Nominal run's pairs by encounter type (the `encounters` line of `culture sim`).
py::dict encounters(const SimTrial& t) {
    std::vector<std::string> names;
    std::vector<std::uint32_t> pairs, collisions, agrees;
    std::vector<double> separation;
    for (sim::Encounter type : sim::kEncounters) {
        const sim::EncounterSummary& e = t.result.encounters[static_cast<std::size_t>(type)];
        names.emplace_back(sim::encounter_name(type));
        pairs.push_back(e.pairs);
        collisions.push_back(e.collisions);
        separation.push_back(e.min_separation);
        agrees.push_back(e.culture_agrees);
    }
    py::dict out;
    out["encounter"] = names;
    out["pairs"] = array_of(pairs);
    out["collisions"] = array_of(collisions);
    out["min_separation"] = array_of(separation);
    out["culture_agrees"] = array_of(agrees); // crossing, overtaking: with COLREGs' stand-on
    return out;
}

// What the scenario file says and this trial drew of it.
py::dict scenario_info(const SimTrial& t) {
    const sim::Water& water = t.scenario.water;
    py::list obstacles;
    for (const sim::Polygon& p : water.obstacles) {
        py::array_t<double> points({p.points.size(), std::size_t{2}});
        auto rows = points.mutable_unchecked<2>();
        for (std::size_t k = 0; k < p.points.size(); ++k) {
            rows(static_cast<py::ssize_t>(k), 0) = p.points[k].x();
            rows(static_cast<py::ssize_t>(k), 1) = p.points[k].y();
        }
        obstacles.append(py::make_tuple(p.name, points));
    }
    py::dict out;
    out["name"] = t.spec.name;
    out["title"] = t.spec.title;
    out["description"] = t.spec.description;
    out["rules"] = std::string(sim::road_rules_name(t.scenario.rules));
    out["fleets"] = t.scenario.fleet_names;
    out["water"] = py::make_tuple(water.min.x(), water.min.y(), water.max.x(), water.max.y());
    out["obstacles"] = obstacles;
    return out;
}

// Per boat: the trial's metrics (trial.h), its fleet, start, goal, speed and departure.
py::dict boat_metrics(const SimTrial& t) {
    const std::pair<const char*, double sim::BoatMetrics::*> fields[] = {
        {"lat_accel_area", &sim::BoatMetrics::lat_accel_area},
        {"yaw_rate_area", &sim::BoatMetrics::yaw_rate_area},
        {"lat_jerk_area", &sim::BoatMetrics::lat_jerk_area},
        {"objective_unfairness", &sim::BoatMetrics::objective_unfairness},
        {"subjective_unfairness", &sim::BoatMetrics::subjective_unfairness},
        {"subjectivity_gap", &sim::BoatMetrics::subjectivity_gap},
        {"min_separation", &sim::BoatMetrics::min_separation},
    };
    py::dict out;
    std::vector<std::uint32_t> ids(t.count()), fleet(t.count());
    std::vector<double> start_x, start_y, goal_x, goal_y, speed, depart;
    for (std::uint32_t i = 0; i < t.count(); ++i) {
        const sim::BoatPlan& plan = t.scenario.boats[i];
        ids[i] = i;
        fleet[i] = plan.fleet; // into scenario_info's fleets
        start_x.push_back(plan.start.x());
        start_y.push_back(plan.start.y());
        goal_x.push_back(plan.goal.x());
        goal_y.push_back(plan.goal.y());
        speed.push_back(plan.speed);
        depart.push_back(plan.depart);
    }
    out["boat"] = array_of(ids);
    out["fleet"] = array_of(fleet);
    out["start_x"] = array_of(start_x);
    out["start_y"] = array_of(start_y);
    out["goal_x"] = array_of(goal_x);
    out["goal_y"] = array_of(goal_y);
    out["speed"] = array_of(speed);
    out["depart"] = array_of(depart);
    std::vector<std::uint8_t> sailed;
    for (const sim::BoatMetrics& m : t.result.boats) {
        sailed.push_back(m.sailed ? 1 : 0);
    }
    out["sailed"] = array_of(sailed).attr("astype")("bool");
    for (const auto& [name, field] : fields) {
        std::vector<double> column; // NaN for a boat that never departed: no metrics (trial.h)
        for (const sim::BoatMetrics& m : t.result.boats) {
            column.push_back(m.sailed ? m.*field : std::numeric_limits<double>::quiet_NaN());
        }
        out[name] = array_of(column);
    }
    return out;
}

// Per pair of boats that met (came within r_max) in the Nominal run: the dialogue's verdict.
py::dict pairs(const SimTrial& t) {
    const sim::RunRecord& nominal = t.run(sim::RunKind::Nominal);
    std::vector<std::uint32_t> a, b, winner, objective;
    std::vector<std::uint8_t> conceded;
    std::vector<double> spent, met, closest;
    for (std::uint32_t i = 0; i < t.count(); ++i) {
        for (std::uint32_t j = i + 1; j < t.count(); ++j) {
            const std::size_t p = sim::pair_index(i, j, t.count());
            if (nominal.pairs[p].met == sim::kNever) {
                continue;
            }
            const sim::PairVerdict& v = t.verdicts[p];
            a.push_back(i);
            b.push_back(j);
            winner.push_back(v.winner == 0 ? i : j);
            objective.push_back(v.objective == 0 ? i : j);
            conceded.push_back(v.conceded ? 1 : 0);
            spent.push_back(v.spent_share);
            met.push_back(nominal.pairs[p].met / t.params.run.hz);
            closest.push_back(nominal.pairs[p].min_distance);
        }
    }
    py::dict out;
    out["a"] = array_of(a);
    out["b"] = array_of(b);
    out["winner"] = array_of(winner);
    out["omega_winner"] = array_of(objective);
    out["conceded"] = array_of(conceded).attr("astype")("bool");
    out["spent_share"] = array_of(spent);
    out["met_seconds"] = array_of(met);
    out["min_distance"] = array_of(closest);
    return out;
}

const sim::BoatTrack& track_of(const SimTrial& t, const sim::RunRecord& run, std::int64_t boat) {
    if (boat < 0 || boat >= t.count()) {
        throw py::index_error(
            fmt::format("boat {}: the trial has boats 0..{}", boat, t.count() - 1));
    }
    return run.boats[static_cast<std::size_t>(boat)];
}

// One boat's path in one run: an (n, 5) array of t (s), x (m), y (m), heading (rad), speed (m/s).
py::array_t<double> path(const SimTrial& t, const std::string& run_name, std::int64_t boat) {
    const sim::RunRecord& run = t.run(run_kind(run_name));
    const sim::BoatTrack& track = track_of(t, run, boat);
    py::array_t<double> out({track.path.size(), std::size_t{5}});
    auto rows = out.mutable_unchecked<2>();
    for (std::size_t k = 0; k < track.path.size(); ++k) {
        const sim::PathSample& s = track.path[k];
        const auto r = static_cast<py::ssize_t>(k);
        rows(r, 0) = sim::path_sample_seconds(run, track, k, t.params.run);
        rows(r, 1) = s.x;
        rows(r, 2) = s.y;
        rows(r, 3) = s.heading;
        rows(r, 4) = s.speed;
    }
    return out;
}

// Every boat's path in every run, long format: run, boat, fleet, t, x, y, heading, speed (the
// rows of `culture sim --trajectories`, at full precision).
py::dict trajectories(const SimTrial& t) {
    std::vector<std::string> run_names;
    std::vector<std::uint8_t> run_ids;
    std::vector<std::uint32_t> boat, fleet;
    std::vector<double> time, x, y, heading, speed;
    for (sim::RunKind kind : sim::kRunKinds) {
        const sim::RunRecord& run = t.run(kind);
        run_names.emplace_back(sim::run_kind_name(kind));
        for (std::uint32_t i = 0; i < t.count(); ++i) {
            const sim::BoatTrack& track = run.boats[i];
            if (track.depart_step == sim::kNever) {
                continue; // never in the water (as `culture sim --trajectories`)
            }
            for (std::size_t k = 0; k < track.path.size(); ++k) {
                run_ids.push_back(static_cast<std::uint8_t>(kind));
                boat.push_back(i);
                fleet.push_back(t.scenario.boats[i].fleet);
                time.push_back(sim::path_sample_seconds(run, track, k, t.params.run));
                x.push_back(track.path[k].x);
                y.push_back(track.path[k].y);
                heading.push_back(track.path[k].heading);
                speed.push_back(track.path[k].speed);
            }
        }
    }
    py::dict out;
    out["runs"] = run_names; // the names of run ids 0, 1, 2
    out["run"] = array_of(run_ids);
    out["boat"] = array_of(boat);
    out["fleet"] = array_of(fleet);
    out["t"] = array_of(time);
    out["x"] = array_of(x);
    out["y"] = array_of(y);
    out["heading"] = array_of(heading);
    out["speed"] = array_of(speed);
    return out;
}

// The per-step series of one boat in one run, while it was under way.
py::dict series(const SimTrial& t, const std::string& run_name, std::int64_t boat) {
    const sim::RunRecord& run = t.run(run_kind(run_name));
    const sim::BoatTrack& track = track_of(t, run, boat);
    const std::size_t steps = sim::under_way(run, static_cast<std::uint32_t>(boat));
    std::vector<double> time(steps);
    for (std::size_t k = 0; k < steps; ++k) { // entry k is the step k after its departure
        time[k] = static_cast<double>(track.depart_step + k) / t.params.run.hz;
    }
    py::dict out;
    out["t"] = array_of(time);
    out["lat_accel"] = py::array_t<float>(static_cast<py::ssize_t>(steps), track.lat_accel.data());
    out["yaw_rate"] = py::array_t<float>(static_cast<py::ssize_t>(steps), track.yaw_rate.data());
    return out;
}

// The HTML replay of `culture sim --html`: every dialogue of the Nominal run explained.
std::string replay_html(const SimTrial& t) {
    sim::ReplayInput input = t.replay();
    const std::uint64_t trial_seed = base::trial_seed(t.seed, t.trial);
    const sim::RunRecord& nominal = t.run(sim::RunKind::Nominal);
    for (std::uint32_t a = 0; a < t.count(); ++a) {
        for (std::uint32_t b = a + 1; b < t.count(); ++b) {
            if (nominal.pairs[sim::pair_index(a, b, t.count())].met != sim::kNever) {
                input.transcripts.emplace_back(std::pair{a, b},
                                               t.negotiator->transcript(t.boats, a, b, trial_seed));
            }
        }
    }
    return sim::replay_html(input);
}

// The options of `culture sim --trials N` from keyword arguments (without the dashes, `-` as
// `_`), into the study's options and the run's control.
void study_options(const py::dict& given, const model::Culture& culture, sim::StudyOptions& o,
                   study::RunControl& control) {
    std::optional<std::int64_t> budget, step_limit;
    std::filesystem::path scenario; // culture/_sim.py resolves the name
    for (auto [key, value] : given) {
        const std::string name = py::str(key);
        if (value.is_none()) {
            continue;
        }
        if (name == "out") {
            control.out = py::str(value).cast<std::string>();
        } else if (name == "seed") {
            o.seed = value.cast<std::uint64_t>();
        } else if (name == "trials") {
            o.trials = value.cast<std::uint32_t>();
        } else if (name == "budget") {
            budget = value.cast<std::int64_t>();
        } else if (name == "step_limit") {
            step_limit = value.cast<std::int64_t>();
        } else if (name == "strategies") {
            o.strategies = value.cast<std::vector<std::string>>();
        } else if (name == "privacy_agents") {
            o.privacy_agents = value.cast<std::uint32_t>();
        } else if (name == "privacy_dialogues") {
            o.privacy_dialogues = value.cast<std::uint32_t>();
        } else if (name == "threads") {
            control.threads = value.cast<unsigned>();
        } else if (name == "shard") {
            std::tie(control.shard_index, control.shard_count) =
                study::parse_shard(py::str(value).cast<std::string>());
        } else if (name == "resume") {
            control.resume = value.cast<bool>();
        } else if (name == "scenario") {
            scenario = py::str(value).cast<std::string>();
        } else {
            throw py::type_error(fmt::format(
                "sim() got an unexpected study option '{}' (options: out, seed, trials, budget, "
                "step_limit, strategies, privacy_agents, privacy_dialogues, threads, shard, "
                "resume, scenario)",
                name));
        }
    }
    if (control.out.empty()) {
        throw py::value_error("trials= needs out= (the results folder)");
    }
    o.budget = budget_of(culture, budget);
    o.step_limit = step_limit_of(step_limit);
    o.culture_label = std::filesystem::path(culture.source_path).filename().string();
    if (scenario.empty()) {
        throw py::value_error("the study needs a scenario file");
    }
    o.scenario = sim::load_scenario(scenario);
    o.scenario_label = scenario.filename().string(); // as `culture sim --scenario` records it
    control.quiet = true; // no terminal bar: culture.sim() reports progress itself
    control.label = "sim";
    control.unit_noun = "units";
}

std::int64_t run_sim_study(const CulturePtr& culture, const py::dict& given,
                           const py::object& progress) {
    sim::StudyOptions o;
    study::RunControl control;
    study_options(given, culture->model(), o, control);
    sim::validate(o);
    PythonProgress reporter(progress);
    control.progress = reporter.hook();
    study::RunSummary summary;
    std::exception_ptr failure;
    {
        py::gil_scoped_release unlocked;
        try {
            summary = sim::run_study(culture->model(), o, control);
        } catch (...) {
            failure = std::current_exception(); // raised with the GIL held
        }
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    reporter.rethrow_if_raised(); // KeyboardInterrupt: the store is whole and resumable
    return summary.in_store;
}

} // namespace

void bind_sim(py::module_& m) {
    py::class_<SimTrial, SimTrialPtr>(m, "SimTrial",
                                      "One simulated trial (culture.sim): its three runs.")
        .def_readonly("strategy", &SimTrial::strategy)
        .def_readonly("budget", &SimTrial::budget)
        .def_readonly("seed", &SimTrial::seed)
        .def_readonly("trial", &SimTrial::trial)
        .def_property_readonly("boat_count", &SimTrial::count)
        .def_property_readonly("hz", [](const SimTrial& t) { return t.params.run.hz; })
        .def_property_readonly("step_limit",
                               [](const SimTrial& t) { return t.params.run.max_steps; })
        .def_property_readonly("dialogues", [](const SimTrial& t) { return t.result.dialogues; })
        .def_property_readonly("conceded", [](const SimTrial& t) { return t.result.conceded; })
        .def_property_readonly("unfair_winner",
                               [](const SimTrial& t) { return t.result.unfair_winner; })
        .def_property_readonly("model",
                               [](const SimTrial& t) { return sim::model_identity(t.params); })
        .def_property_readonly("boats",
                               [](const SimTrial& t) { return agent_list(t.culture, t.boats); })
        .def("runs", &runs)
        .def("encounters", &encounters)
        .def("scenario", &scenario_info)
        .def("boat_metrics", &boat_metrics)
        .def("pairs", &pairs)
        .def("path", &path, py::arg("run"), py::arg("boat"))
        .def("series", &series, py::arg("run"), py::arg("boat"))
        .def("trajectories", &trajectories)
        .def("svg", [](const SimTrial& t) { return sim::trajectories_svg(t.replay()); })
        .def("html", &replay_html);
    m.def("sim_trial", &simulate, py::arg("culture"), py::arg("seed"), py::arg("trial"),
          py::arg("strategy"), py::arg("budget"), py::arg("step_limit"), py::arg("scenario"),
          "Simulates trial `trial` of `seed` as `culture sim` does.");
    m.def(
        "resolve_scenario",
        [](const std::optional<std::string>& scenario, const std::string& folder) {
            return sim::resolve_scenario(scenario.value_or(sim::kDefaultScenario), folder).string();
        },
        py::arg("scenario"), py::arg("folder"),
        "The file `culture sim --scenario SCENARIO` reads, the shipped scenarios in `folder` "
        "(sim::resolve_scenario); None is the paper's parade.");
    m.def("run_sim_study", &run_sim_study, py::arg("culture"), py::arg("options"),
          py::arg("progress") = py::none(),
          "Runs `culture sim --trials N --out DIR` with these options; returns the units in the "
          "store.");
}

} // namespace culture::python
