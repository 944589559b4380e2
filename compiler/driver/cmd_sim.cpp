// `culture sim FILE ...`: the speedboat simulator (sim/README.md). One trial with a summary, an
// SVG of its trajectories and an HTML replay; or, with --trials, a study of many trials per
// strategy into a results folder that `culture report` turns into figures.
//
// A culture without a motion or a population is refused (exit 1, saying what is missing); bad
// options exit 2.

#include "commands.h"
#include "compile_support.h"
#include "culture/io/file.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/replay.h"
#include "culture/sim/scenario.h"
#include "culture/sim/study.h"
#include "culture/sim/svg.h"
#include "culture/sim/trial.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <memory>
#include <sstream>
#include <thread>
#include <unistd.h>

namespace culture::driver {

namespace {

struct SimOptions {
    std::string file;
    std::uint64_t seed = 1;
    std::uint64_t trial = 0;
    std::string strategy = "defensive";
    std::int32_t budget = 0; // 0: the culture's `budget`
    std::string html, svg;
    std::uint32_t step_limit = sim::RunParams{}.max_steps;
    // The study (--trials).
    std::uint32_t trials = 0;
    std::string strategies = "random,min_cost,offensive,defensive";
    std::string out;
    unsigned threads = 0; // 0: all cores
    bool resume = false, quiet = false;
    std::uint32_t privacy_agents = 1600, privacy_dialogues = 48000;
};

struct UsageError {
    std::string message;
};

// Writes `text` to `path` atomically (runtime/io), or says why it could not.
bool write_file(const std::string& path, const std::string& text) {
    if (auto error = io::write_file(path, text)) {
        fmt::print(stderr, "culture sim: error: {}\n", error->message);
        return false;
    }
    return true;
}

double mean(const std::vector<sim::BoatMetrics>& boats, double sim::BoatMetrics::*field) {
    double sum = 0.0;
    for (const sim::BoatMetrics& b : boats) {
        sum += b.*field;
    }
    return boats.empty() ? 0.0 : sum / static_cast<double>(boats.size());
}

int run_single(const SimOptions& opt, const model::Culture& culture, std::int32_t budget) {
    sim::SimParams params;
    params.run.max_steps = opt.step_limit;
    sim::Negotiator negotiator(culture, opt.strategy, budget);
    const sim::Scenario scenario =
        sim::head_on_parade(params.scenario, sim::trial_seed(opt.seed, opt.trial, 0));
    const auto count = static_cast<std::uint32_t>(scenario.boats.size());
    const std::vector<model::Agent> boats = negotiator.draw_boats(opt.seed, opt.trial, count);
    sim::Negotiator::Worker worker(negotiator.context());
    const sim::Verdicts verdicts = negotiator.negotiate(boats, opt.seed, opt.trial, worker);
    auto workspace = std::make_unique<sim::TrialWorkspace>();
    const sim::TrialResult result = sim::evaluate_trial(scenario, verdicts, params, *workspace);

    fmt::print("trial {} (seed {}): {} boats, strategy {}, budget {} per boat (2g = {})\n",
               opt.trial, opt.seed, count, opt.strategy, budget, 2 * budget);
    fmt::print("dialogues {}, ended by concession {}, winner differs from omega {}\n",
               result.dialogues, result.conceded, result.unfair_winner);
    for (sim::RunKind kind : sim::kRunKinds) {
        const sim::RunSummary& r = result.runs[static_cast<std::size_t>(kind)];
        fmt::print("{:<10} {:>6} steps ({:.0f} s), {}/{} arrived{}, collisions {}, min "
                   "separation {:.1f} m\n",
                   sim::run_kind_name(kind), r.steps, r.steps / params.run.hz, r.arrived, count,
                   r.hit_step_limit ? " (STEP LIMIT REACHED)" : "", r.collisions, r.min_separation);
    }
    fmt::print("means per boat: |lat acc| {:.2f} m/s, |yaw rate| {:.3f} rad, |lat jerk| {:.2f} "
               "m/s^2; Frechet N-O {:.1f} m, N-S {:.1f} m, S-O {:.1f} m\n",
               mean(result.boats, &sim::BoatMetrics::lat_accel_area),
               mean(result.boats, &sim::BoatMetrics::yaw_rate_area),
               mean(result.boats, &sim::BoatMetrics::lat_jerk_area),
               mean(result.boats, &sim::BoatMetrics::objective_unfairness),
               mean(result.boats, &sim::BoatMetrics::subjective_unfairness),
               mean(result.boats, &sim::BoatMetrics::subjectivity_gap));

    sim::ReplayInput replay{culture, scenario,     boats,  verdicts, result,    *workspace,
                            params,  opt.strategy, budget, opt.seed, opt.trial, {}};
    if (!opt.html.empty()) {
        const auto& nominal = workspace->runs[static_cast<std::size_t>(sim::RunKind::Nominal)];
        for (std::uint32_t a = 0; a < count; ++a) {
            for (std::uint32_t b = a + 1; b < count; ++b) {
                if (nominal.pairs[sim::pair_index(a, b, count)].met != sim::kNever) {
                    replay.transcripts.emplace_back(
                        std::pair{a, b}, negotiator.transcript(boats, a, b, opt.seed, opt.trial));
                }
            }
        }
    }
    if (!opt.svg.empty() && !write_file(opt.svg, sim::trajectories_svg(replay))) {
        return 2; // an I/O error, as in `build` and `export`
    }
    if (!opt.html.empty() && !write_file(opt.html, sim::replay_html(replay))) {
        return 2;
    }
    return 0;
}

// A progress bar on stderr, redrawn in place.
void draw_progress(std::uint64_t done, std::uint64_t total, double seconds) {
    const double share = total == 0 ? 1.0 : static_cast<double>(done) / static_cast<double>(total);
    const std::size_t width = 30;
    const auto filled = static_cast<std::size_t>(share * static_cast<double>(width));
    const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total - done) / rate : 0.0;
    fmt::print(stderr, "\r[{}{}] {}/{} units, {:.1f}/s, ETA {:.0f} s ", std::string(filled, '#'),
               std::string(width - filled, '.'), done, total, rate, eta);
}

int run_trials(const SimOptions& opt, const model::Culture& culture, std::int32_t budget) {
    if (opt.out.empty()) {
        throw UsageError{"--trials needs --out DIR (the results store)"};
    }
    if (!opt.html.empty() || !opt.svg.empty()) {
        throw UsageError{"--html and --svg show one trial; leave out --trials"};
    }
    sim::StudyOptions study;
    study.culture_label = std::filesystem::path(opt.file).filename().string();
    study.seed = opt.seed;
    study.trials = opt.trials;
    study.budget = budget;
    study.strategies.clear();
    std::stringstream list(opt.strategies);
    for (std::string name; std::getline(list, name, ',');) {
        if (name.empty()) {
            throw UsageError{fmt::format("--strategies '{}' has an empty name", opt.strategies)};
        }
        study.strategies.push_back(name);
    }
    study.privacy_agents = opt.privacy_agents;
    study.step_limit = opt.step_limit;
    study.privacy_dialogues = opt.privacy_dialogues;
    study.threads =
        opt.threads != 0 ? opt.threads : std::max(1U, std::thread::hardware_concurrency());
    study.resume = opt.resume;
    const bool bar = !opt.quiet && isatty(fileno(stderr)) != 0;
    const auto start = std::chrono::steady_clock::now();
    const sim::StudyTimings t =
        sim::run_study(culture, study, opt.out, [&](std::uint64_t done, std::uint64_t total) {
            if (bar) {
                draw_progress(
                    done, total,
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
                        .count());
            }
        });
    if (bar) {
        fmt::print(stderr, "\n");
    }
    fmt::print("{} units run ({} already done) in {:.1f} s with {} threads into {}/{}\n",
               t.units_run, t.units_skipped, t.wall, study.threads, opt.out, results::kStoreFile);
    fmt::print("CPU seconds: dialogues {:.2f}, physics {:.2f}, Frechet {:.2f}, privacy "
               "experiment {:.2f}, storage {:.2f}\n",
               t.dialogues, t.physics, t.frechet, t.privacy, t.storage);
    fmt::print("figures: culture report {}\n", opt.out);
    return 0;
}

int run_sim(const SimOptions& opt, const Context& ctx) {
    std::optional<model::Culture> loaded = load_culture(opt.file, ctx);
    if (!loaded) {
        return 1;
    }
    try {
        std::int32_t budget = opt.budget;
        if (budget == 0) {
            if (!loaded->default_budget) {
                throw UsageError{"give --budget (the culture declares no `budget`)"};
            }
            budget = *loaded->default_budget;
        }
        if (budget < 0) {
            throw UsageError{fmt::format("--budget {} is negative", budget)};
        }
        if (opt.step_limit == 0 || opt.step_limit > sim::kMaxStepLimit) {
            throw UsageError{fmt::format("--step-limit {} is not between 1 and {}", opt.step_limit,
                                         sim::kMaxStepLimit)};
        }
        return opt.trials > 0 ? run_trials(opt, *loaded, budget) : run_single(opt, *loaded, budget);
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "culture sim: error: {}\n", e.what());
        return 1;
    } catch (const sim::CultureError& e) {
        fmt::print(stderr, "culture sim: error: {}\n", e.what());
        return 1;
    } catch (const std::invalid_argument& e) {
        fmt::print(stderr, "culture sim: error: {}\n", e.what());
        return 2;
    } catch (const UsageError& e) {
        fmt::print(stderr, "culture sim: error: {}\n", e.message);
        return 2;
    }
}

} // namespace

void register_sim(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<SimOptions>();
    CLI::App* cmd = app.add_subcommand(
        "sim", "Simulate speedboats negotiating right of way with the culture's dialogues");
    cmd->add_option("file", opt->file,
                    "The culture (.culture or .cbin): needs a motion and a "
                    "population")
        ->required();
    add_import_option(cmd, ctx);
    cmd->add_option("--seed", opt->seed, "Seed of the trials (default 1)");
    cmd->add_option("--trial", opt->trial, "Which trial of the seed to simulate (default 0)");
    cmd->add_option("--strategy", opt->strategy,
                    "Both boats' dialogue strategy (default defensive)");
    cmd->add_option("--budget", opt->budget,
                    "Privacy budget g per boat (default: the culture's `budget`)");
    cmd->add_option("--step-limit", opt->step_limit,
                    "Steps (20 Hz) after which a run ends even with boats under way; such runs "
                    "are reported (default 24000, 20 simulated minutes)");
    cmd->add_option("--html", opt->html, "Write a self-contained HTML replay of the trial");
    cmd->add_option("--svg", opt->svg, "Write the trial's trajectories as SVG");
    cmd->add_option("--trials", opt->trials,
                    "Run a study of this many trials per strategy into --out (then `culture "
                    "report DIR`)");
    cmd->add_option("--strategies", opt->strategies,
                    "Study: comma-separated strategies (default random,min_cost,offensive,"
                    "defensive)");
    cmd->add_option("--out", opt->out, "Study: the results folder");
    cmd->add_option("--threads", opt->threads, "Study: worker threads (default: all cores)");
    cmd->add_flag("--resume", opt->resume,
                  "Study: continue an interrupted run in --out (same parameters)");
    cmd->add_flag("--quiet", opt->quiet, "Study: no progress bar");
    cmd->add_option("--privacy-agents", opt->privacy_agents,
                    "Study: agents drawn for the privacy-efficiency experiment (default 1600)");
    cmd->add_option("--privacy-dialogues", opt->privacy_dialogues,
                    "Study: unrestricted dialogues per strategy in it (default 48000; 0: none)");
    cmd->callback([opt, &ctx] { ctx.exit_code = run_sim(*opt, ctx); });
}

} // namespace culture::driver
