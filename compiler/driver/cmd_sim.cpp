// `culture sim FILE ...`: the speedboat simulator (sim/README.md). One trial with a summary, an
// SVG of its trajectories and an HTML replay; or, with --trials, the boat study: a study kind on
// the one study runner (--out, --resume, --shard, --mpi, --threads as in `culture study`), whose
// store `culture merge` combines and `culture report` turns into figures.
//
// Options are read strictly (strict_options.h) and every option that does nothing in the chosen
// mode is refused. Errors follow the one contract (culture/base/error.h): a culture without a
// motion or a population exits 1, bad options and files that cannot be written exit 2.

#include "commands.h"
#include "compile_support.h"
#include "culture/base/error.h"
#include "culture/base/seeds.h"
#include "culture/base/text.h"
#include "culture/io/file.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/replay.h"
#include "culture/sim/scenario.h"
#include "culture/sim/study.h"
#include "culture/sim/svg.h"
#include "culture/sim/trial.h"
#include "culture/study/study.h"
#include "strict_options.h"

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

// No output may replace the culture read, nor another output.
void check_outputs(const SimOptions& opt) {
    for (const std::string* out : {&opt.html, &opt.svg}) {
        if (!out->empty() && io::same_file(*out, opt.file)) {
            throw UsageError(fmt::format("{} is the input culture; give another file", *out));
        }
    }
    if (!opt.html.empty() && !opt.svg.empty()) {
        std::error_code ec;
        const fs::path a = fs::weakly_canonical(opt.html, ec),
                       b = fs::weakly_canonical(opt.svg, ec);
        if (a == b || io::same_file(opt.html, opt.svg)) {
            throw UsageError(
                fmt::format("--html and --svg are the same file ({}); give two", opt.html));
        }
    }
}

double mean(const std::vector<sim::BoatMetrics>& boats, double sim::BoatMetrics::*field) {
    double sum = 0.0;
    for (const sim::BoatMetrics& b : boats) {
        sum += b.*field;
    }
    return boats.empty() ? 0.0 : sum / static_cast<double>(boats.size());
}

int run_single(const SimOptions& opt, const model::Culture& culture, std::int32_t budget) {
    check_outputs(opt);
    sim::SimParams params;
    params.run.max_steps = opt.step_limit;
    sim::Negotiator negotiator(culture, opt.strategy, budget);
    const std::uint64_t seed = base::trial_seed(opt.seed, opt.trial);
    const sim::Scenario scenario =
        sim::head_on_parade(params.scenario, base::stream_seed(seed, base::TrialStream::Scenario));
    const auto count = static_cast<std::uint32_t>(scenario.boats.size());
    const std::vector<model::Agent> boats = negotiator.draw_boats(seed, count);
    sim::Negotiator::Worker worker(negotiator.context());
    const sim::Verdicts verdicts = negotiator.negotiate(boats, seed, worker);
    auto workspace = std::make_unique<sim::TrialWorkspace>();
    const sim::TrialResult result = sim::evaluate_trial(scenario, verdicts, params, *workspace);

    fmt::print("trial {} (seed {}): {} boats, strategy {}, budget {} per boat (2g = {})\n",
               opt.trial, opt.seed, count, opt.strategy, budget, 2 * std::int64_t{budget});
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
    write_all(files);
    return 0;
}

int run_trials(const SimOptions& opt, const model::Culture& culture, std::int32_t budget,
               const Context& ctx) {
    if (opt.out.empty()) {
        throw UsageError("--trials needs --out DIR (the results store)");
    }
    if (opt.mpi && opt.shard != "1/1") {
        throw UsageError("--shard and --mpi: under MPI each rank takes its own shard; give one "
                         "or the other");
    }
    sim::StudyOptions study;
    study.culture_label = fs::path(opt.file).filename().string();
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
    sim::run_study(culture, study, control);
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
    return opt.trials > 0 ? run_trials(opt, *loaded, budget, ctx)
                          : run_single(opt, *loaded, budget);
}

} // namespace

void register_sim(CLI::App& app, Context& ctx) {
    auto opt = std::make_shared<SimOptions>();
    SimOptions& o = *opt;
    CLI::App* cmd = app.add_subcommand(
        "sim", "Simulate speedboats negotiating right of way with the culture's dialogues");
    cmd->add_option("file", o.file,
                    "The culture (.culture or .cbin): needs a motion and a "
                    "population")
        ->required();
    add_import_option(cmd, ctx);
    add_integer(cmd, "--seed", o.seed, "Seed of the trials (default 1)");
    add_integer(cmd, "--budget", o.budget,
                fmt::format("Privacy budget g per boat, 1..{} (default: the culture's `budget`)",
                            sim::kMaxBudget),
                1, sim::kMaxBudget);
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
                            "(then `culture report DIR`)",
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
