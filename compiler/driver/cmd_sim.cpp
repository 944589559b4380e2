// `culture sim FILE ...`: the speedboat simulator (sim/README.md). One trial with a summary, an
// SVG of its trajectories and an HTML replay; or, with --trials, the boat study: a study kind on
// the one study runner (--out, --resume, --shard, --mpi, --threads as in `culture study`), whose
// store `culture merge` combines and `culture report` turns into figures.
//
// Options are read strictly (strict_options.h) and every option that does nothing in the chosen
// mode is refused. Errors follow the one contract (culture/base/error.h): a culture without a
// motion or whose population cannot be drawn exits 1, bad options and files that cannot be written
// exit 2.

#include "commands.h"
#include "compile_support.h"
#include "culture/base/error.h"
#include "culture/base/seeds.h"
#include "culture/base/text.h"
#include "culture/io/file.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/replay.h"
#include "culture/sim/scenario.h"
#include "culture/sim/scenario_file.h"
#include "culture/sim/study.h"
#include "culture/sim/svg.h"
#include "culture/sim/trajectories.h"
#include "culture/sim/trial.h"
#include "culture/study/study.h"
#include "strict_options.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <unistd.h>

namespace culture::driver {

namespace {

namespace fs = std::filesystem;
using base::UsageError;

struct SimOptions {
    std::string file;
    std::uint64_t seed = 1;
    std::uint64_t trial = 0;
    std::string strategy = "defensive";
    std::int32_t budget = 0; // 0: not given, the culture's `budget`
    std::string html, svg;
    std::string scenario = sim::kDefaultScenario; // a file, or a shipped scenario's name
    std::string trajectories;                     // CSV of every path, when given
    std::uint32_t step_limit = sim::RunParams{}.max_steps;
    // The study (--trials).
    std::uint32_t trials = 0;
    std::vector<std::string> strategies{"random", "min_cost", "offensive", "defensive"};
    std::string out;
    unsigned threads = 0; // 0: all cores
    std::string shard = "1/1";
    bool resume = false, quiet = false, mpi = false;
    std::uint32_t privacy_agents = 1600, privacy_dialogues = 48000;
    // The options of one mode, to refuse them in the other.
    std::vector<CLI::Option*> study_only, trial_only;
};

// Writes every (path, text) or none: each goes to a temporary beside its target, and the
// temporaries are renamed only once all are written (a device such as /dev/full is written in
// place, last). On failure the temporaries are removed and the targets are as they were.
void write_all(const std::vector<std::pair<std::string, std::string>>& files) {
    std::vector<std::pair<fs::path, fs::path>> staged; // temporary, target
    auto discard = [&] {
        std::error_code ignored;
        for (const auto& [temporary, target] : staged) {
            fs::remove(temporary, ignored);
        }
    };
    std::vector<const std::pair<std::string, std::string>*> in_place;
    for (const auto& file : files) {
        std::error_code ec;
        if (fs::exists(file.first, ec) && !fs::is_regular_file(file.first, ec)) {
            in_place.push_back(&file);
            continue;
        }
        const fs::path temporary = file.first + fmt::format(".partial-{}", ::getpid());
        if (auto error = io::write_file(temporary, file.second)) {
            discard();
            throw base::IoError(fmt::format("{}: cannot write: {}", file.first, error->reason));
        }
        staged.emplace_back(temporary, file.first);
    }
    for (const auto* file : in_place) {
        if (auto error = io::write_file(file->first, file->second)) {
            discard();
            throw base::IoError(error->message);
        }
    }
    for (const auto& [temporary, target] : staged) {
        std::error_code ec;
        fs::rename(temporary, target, ec);
        if (ec) {
            discard();
            throw base::IoError(fmt::format("{}: cannot write: {}", target.string(), ec.message()));
        }
    }
}

bool same_path(const std::string& a, const fs::path& b) {
    std::error_code ec;
    return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) || io::same_file(a, b);
}

// No output may replace an input (the culture, the scenario, the study's store), nor another
// output.
void check_outputs(const SimOptions& opt, const fs::path& scenario) {
    const std::vector<std::pair<const char*, const std::string*>> outputs{
        {"--html", &opt.html}, {"--svg", &opt.svg}, {"--trajectories", &opt.trajectories}};
    for (std::size_t i = 0; i < outputs.size(); ++i) {
        const std::string& out = *outputs[i].second;
        if (out.empty()) {
            continue;
        }
        // Elsewhere (`export -o -`, `export-results --csv -`) "-" is standard output; here that
        // carries the summary, and a file named "-" is not what was meant.
        if (out == "-") {
            throw UsageError(fmt::format("{} -: standard output carries the summary; give a file",
                                         outputs[i].first));
        }
        if (same_path(out, opt.file)) {
            throw UsageError(fmt::format("{} is the input culture; give another file", out));
        }
        if (same_path(out, scenario)) {
            throw UsageError(fmt::format("{} is the input scenario; give another file", out));
        }
        if (!opt.out.empty() && same_path(out, fs::path(opt.out) / "results.sqlite")) {
            throw UsageError(fmt::format("{} is the study's store; give another file", out));
        }
        for (std::size_t j = 0; j < i; ++j) {
            const std::string& other = *outputs[j].second;
            if (!other.empty() && same_path(out, other)) {
                throw UsageError(fmt::format("{} and {} are the same file ({}); give two",
                                             outputs[j].first, outputs[i].first, out));
            }
        }
    }
}

// The encounters of the Nominal run by type: one line of the summary.
std::string encounter_line(const sim::TrialResult& result) {
    std::string line = "encounters (nominal):";
    for (sim::Encounter type : sim::kEncounters) {
        const sim::EncounterSummary& e = result.encounters[static_cast<std::size_t>(type)];
        line += fmt::format(" {} {}", sim::encounter_name(type), e.pairs);
        if (e.pairs > 0) {
            line += fmt::format(" (collisions {}, min separation {:.1f} m", e.collisions,
                                e.min_separation);
            if (sim::has_stand_on(type)) {
                line += fmt::format(", right of way to the COLREGs stand-on vessel {}",
                                    e.culture_agrees);
            }
            line += ")";
        }
        line += type == sim::kEncounters.back() ? "" : ";";
    }
    return line;
}

// Over the boats that sailed (a boat that never departed has no metrics, trial.h).
double mean(const std::vector<sim::BoatMetrics>& boats, double sim::BoatMetrics::*field) {
    double sum = 0.0;
    std::size_t n = 0;
    for (const sim::BoatMetrics& b : boats) {
        if (b.sailed) {
            sum += b.*field;
            ++n;
        }
    }
    return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

int run_single(const SimOptions& opt, const model::Culture& culture, std::int32_t budget,
               const sim::ScenarioSpec& spec) {
    sim::SimParams params;
    params.run.max_steps = opt.step_limit;
    sim::Negotiator negotiator(culture, opt.strategy, budget);
    const std::uint64_t seed = base::trial_seed(opt.seed, opt.trial);
    const sim::Scenario scenario = sim::draw_scenario(spec, seed);
    const auto count = static_cast<std::uint32_t>(scenario.boats.size());
    const std::vector<model::Agent> boats = negotiator.draw_boats(seed, count);
    sim::Negotiator::Worker worker(negotiator.context());
    const sim::Verdicts verdicts = negotiator.negotiate(boats, seed, worker);
    auto workspace = std::make_unique<sim::TrialWorkspace>();
    const sim::TrialResult result = sim::evaluate_trial(scenario, verdicts, params, *workspace);

    fmt::print("trial {} (seed {}): {} boat{}, strategy {}, budget {} per boat (2g = {})\n",
               opt.trial, opt.seed, count, count == 1 ? "" : "s", opt.strategy, budget,
               2 * std::int64_t{budget});
    fmt::print("dialogues {}, ended by concession {}, winner differs from omega {}\n",
               result.dialogues, result.conceded, result.unfair_winner);
    for (sim::RunKind kind : sim::kRunKinds) {
        const sim::RunSummary& r = result.runs[static_cast<std::size_t>(kind)];
        // Infinite when no two boats were ever in the water together (one vessel, or departures
        // far apart).
        const std::string separation = std::isfinite(r.min_separation)
                                           ? fmt::format("{:.1f} m", r.min_separation)
                                           : "- (never two boats in the water)";
        const std::uint32_t off =
            sim::boats_off_water(workspace->runs[static_cast<std::size_t>(kind)], scenario.water);
        fmt::print("{:<10} {:>6} steps ({:.0f} s), {}/{} arrived{}, collisions {}, min "
                   "separation {}, off the water {}{}\n",
                   sim::run_kind_name(kind), r.steps, r.steps / params.run.hz, r.arrived, count,
                   r.hit_step_limit ? " (STEP LIMIT REACHED)" : "", r.collisions, separation, off,
                   off > 0 ? " (BOATS LEFT THE WATER)" : "");
    }
    fmt::print("means per boat{}: |lat acc| {:.2f} m/s, |yaw rate| {:.3f} rad, |lat jerk| {:.2f} "
               "m/s^2; Frechet N-O {:.1f} m, N-S {:.1f} m, S-O {:.1f} m\n",
               result.not_departed == 0
                   ? std::string()
                   : fmt::format(" (over the {} that sailed; {} never departed before the "
                                 "step limit)",
                                 count - result.not_departed, result.not_departed),
               mean(result.boats, &sim::BoatMetrics::lat_accel_area),
               mean(result.boats, &sim::BoatMetrics::yaw_rate_area),
               mean(result.boats, &sim::BoatMetrics::lat_jerk_area),
               mean(result.boats, &sim::BoatMetrics::objective_unfairness),
               mean(result.boats, &sim::BoatMetrics::subjective_unfairness),
               mean(result.boats, &sim::BoatMetrics::subjectivity_gap));
    const std::size_t fleets = scenario.fleet_names.size();
    fmt::print("scenario {} ({}, rules {}): {} fleet{}, obstacle hits {} / {} / {}\n",
               base::printable(spec.name), base::printable(spec.title),
               sim::road_rules_name(spec.rules), fleets, fleets == 1 ? "" : "s",
               result.runs[0].obstacle_hits, result.runs[1].obstacle_hits,
               result.runs[2].obstacle_hits);
    fmt::print("{}\n", encounter_line(result));

    sim::ReplayInput replay{culture,    scenario,  boats,        verdicts, result,
                            *workspace, params,    opt.strategy, budget,   opt.seed,
                            opt.trial,  spec.name, spec.title,   {}};
    if (!opt.html.empty()) {
        const auto& nominal = workspace->runs[static_cast<std::size_t>(sim::RunKind::Nominal)];
        for (std::uint32_t a = 0; a < count; ++a) {
            for (std::uint32_t b = a + 1; b < count; ++b) {
                if (nominal.pairs[sim::pair_index(a, b, count)].met != sim::kNever) {
                    replay.transcripts.emplace_back(std::pair{a, b},
                                                    negotiator.transcript(boats, a, b, seed));
                }
            }
        }
    }
    std::vector<std::pair<std::string, std::string>> files;
    if (!opt.svg.empty()) {
        files.emplace_back(opt.svg, sim::trajectories_svg(replay));
    }
    if (!opt.html.empty()) {
        files.emplace_back(opt.html, sim::replay_html(replay));
    }
    std::optional<sim::TrajectoryFile> trajectories;
    if (!opt.trajectories.empty()) {
        trajectories.emplace(opt.trajectories);
        std::string rows;
        sim::append_trajectories(rows, workspace->runs, scenario, params.run, opt.strategy,
                                 opt.trial);
        trajectories->add(0, rows);
    }
    write_all(files);
    if (trajectories) {
        trajectories->commit();
    }
    return 0;
}

int run_trials(const SimOptions& opt, const model::Culture& culture, std::int32_t budget,
               const sim::ScenarioSpec& spec, const fs::path& scenario_file, const Context& ctx) {
    if (opt.out.empty()) {
        throw UsageError("--trials needs --out DIR (the results store)");
    }
    if (opt.mpi && opt.shard != "1/1") {
        throw UsageError("--shard and --mpi: under MPI each rank takes its own shard; give one "
                         "or the other");
    }
    if (!opt.trajectories.empty() && (opt.resume || opt.mpi)) {
        throw UsageError(fmt::format("--trajectories with {}: the file would miss the trials "
                                     "computed {}; leave it out",
                                     opt.resume ? "--resume" : "--mpi",
                                     opt.resume ? "before the interruption" : "by other ranks"));
    }
    // Every trial of every strategy adds about 3.4 MB of paths (the parade, 16 boats): the file
    // is bounded up front rather than filling a disk a million trials later.
    constexpr std::uint64_t kMaxTrajectoryUnits = 1000;
    const std::uint64_t units = std::uint64_t{opt.trials} * opt.strategies.size();
    if (!opt.trajectories.empty() && units > kMaxTrajectoryUnits) {
        throw UsageError(fmt::format("--trajectories with --trials {} and {} strategies: the file "
                                     "would hold {} trials' paths (about 3.4 MB each for the "
                                     "parade), at most {}; use fewer trials or strategies",
                                     opt.trials, opt.strategies.size(), units,
                                     kMaxTrajectoryUnits));
    }
    sim::StudyOptions study;
    study.culture_label = fs::path(opt.file).filename().string();
    study.scenario = spec;
    study.scenario_label = scenario_file.filename().string();
    study.seed = opt.seed;
    study.trials = opt.trials;
    study.budget = budget;
    study.strategies = opt.strategies;
    study.privacy_agents = opt.privacy_agents;
    study.step_limit = opt.step_limit;
    study.privacy_dialogues = opt.privacy_dialogues;
    sim::validate(study);
    study::RunControl control;
    control.out = opt.out;
    control.resume = opt.resume;
    control.quiet = opt.quiet;
    control.mpi = opt.mpi;
    control.threads = opt.threads;
    std::tie(control.shard_index, control.shard_count) = study::parse_shard(opt.shard);
    control.label = "sim";
    control.unit_noun = "units";
    if (opt.mpi && !study::mpi_linked()) {
        return exec_culture_mpi(ctx);
    }
    std::optional<sim::TrajectoryFile> trajectories;
    if (!opt.trajectories.empty()) {
        trajectories.emplace(opt.trajectories);
        study.trajectories = &*trajectories;
    }
    sim::run_study(culture, study, control);
    if (trajectories) {
        trajectories->commit();
    }
    fmt::print("figures: culture report {}\n", base::printable(opt.out));
    return 0;
}

// Options of the other mode are refused, not ignored.
void refuse_other_mode(const SimOptions& opt) {
    const bool study = opt.trials > 0;
    for (const CLI::Option* o : study ? opt.trial_only : opt.study_only) {
        if (o->count() > 0) {
            throw UsageError(
                study
                    ? fmt::format("{} shows one trial; leave out --trials", o->get_name())
                    : fmt::format("{} is an option of the study: give --trials N", o->get_name()));
        }
    }
}

int run_sim(const SimOptions& opt, const Context& ctx) {
    refuse_other_mode(opt);
    std::optional<model::Culture> loaded = load_culture(opt.file, ctx);
    if (!loaded) {
        return 1;
    }
    std::int32_t budget = opt.budget;
    if (budget == 0) {
        if (!loaded->default_budget) {
            throw UsageError("give --budget (the culture declares no `budget`)");
        }
        budget = *loaded->default_budget;
    }
    const fs::path scenario_file = sim::resolve_scenario(opt.scenario);
    check_outputs(opt, scenario_file);
    sim::ScenarioSpec spec;
    try {
        spec = sim::load_scenario(scenario_file);
    } catch (const sim::ScenarioError& e) {
        // At its place, as the compiler reports a culture's errors.
        fmt::print(stderr, "{}\n", e.what());
        return 1;
    }
    return opt.trials > 0 ? run_trials(opt, *loaded, budget, spec, scenario_file, ctx)
                          : run_single(opt, *loaded, budget, spec);
}

} // namespace

void register_sim(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<SimOptions>();
    SimOptions& o = *opt;
    CLI::App* cmd = app.add_subcommand(
        "sim", "Simulate speedboats negotiating right of way with the culture's dialogues, in a "
               "scenario's water (--scenario)");
    cmd->add_option("file", o.file,
                    "The culture (.culture or .cbin): the boats are drawn from its population "
                    "(a feature without a distribution: its default, else uniform) and argue its "
                    "first motion")
        ->required();
    add_import_option(cmd, ctx);
    add_integer(cmd, "--seed", o.seed, "Seed of the trials (default 1)");
    add_integer(cmd, "--budget", o.budget,
                fmt::format("Privacy budget g per boat, 1..{} (default: the culture's `budget`)",
                            sim::kMaxBudget),
                1, sim::kMaxBudget);
    cmd->add_option("--scenario", o.scenario,
                    "The water and the vessels: a scenario file (TOML, sim/README.md) or a "
                    "shipped scenario: parade (default), crossing, overtaking, intersection, "
                    "open_water");
    cmd->add_option("--trajectories", o.trajectories,
                    "Write every boat's path in every run (and every trial of a study) as CSV");
    add_integer(cmd, "--step-limit", o.step_limit,
                fmt::format("Steps (20 Hz) after which a run ends even with boats under way; such "
                            "runs are reported (default 24000, 20 simulated minutes; at most {})",
                            sim::kMaxStepLimit),
                1U, sim::kMaxStepLimit);
    // One trial.
    o.trial_only = {
        add_integer(cmd, "--trial", o.trial, "Which trial of the seed to simulate (default 0)",
                    std::uint64_t{0}, std::uint64_t{sim::kMaxTrials - 1}),
        cmd->add_option("--strategy", o.strategy,
                        "Both boats' dialogue strategy (default defensive)"),
        cmd->add_option("--html", o.html, "Write a self-contained HTML replay of the trial"),
        cmd->add_option("--svg", o.svg, "Write the trial's trajectories as SVG"),
    };
    // The study.
    add_integer(cmd, "--trials", o.trials,
                fmt::format("Run a study of this many trials per strategy (1..{}) into --out "
                            "(then `culture report DIR`); default: no study, one trial shown",
                            sim::kMaxTrials),
                1U, sim::kMaxTrials);
    o.study_only = {
        add_list(cmd, "--strategies", o.strategies,
                 "Study: comma-separated strategies (default random,min_cost,offensive,"
                 "defensive)"),
        cmd->add_option("--out", o.out, "Study: the results folder"),
        add_integer(cmd, "--threads", o.threads,
                    fmt::format("Study: worker threads (default: all cores; never more than "
                                "the units; at most {})",
                                study::kMaxThreads),
                    0U, study::kMaxThreads),
        cmd->add_option("--shard", o.shard,
                        "Study: compute shard k of N of the units (k/N; merge the stores with "
                        "`culture merge`)"),
        cmd->add_flag("--resume", o.resume,
                      "Study: continue an interrupted run in --out (same parameters)"),
        cmd->add_flag("--quiet", o.quiet, "Study: no progress bar"),
        cmd->add_flag("--mpi", o.mpi,
                      "Study: run under mpirun: rank r takes shard r+1 of N, rank 0 writes"),
        add_integer(cmd, "--privacy-agents", o.privacy_agents,
                    fmt::format("Study: agents drawn for the privacy-efficiency experiment "
                                "(default 1600; at most {})",
                                sim::kMaxPrivacyAgents),
                    0U, sim::kMaxPrivacyAgents),
        add_integer(cmd, "--privacy-dialogues", o.privacy_dialogues,
                    fmt::format("Study: unrestricted dialogues per strategy in it (default "
                                "48000; 0: none; at most {})",
                                sim::kMaxPrivacyDialogues),
                    0U, sim::kMaxPrivacyDialogues),
    };
    cmd->callback([opt, &ctx] { ctx.exit_code = run_sim(*opt, ctx); });
}

} // namespace culture::driver
