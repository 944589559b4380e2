#include "culture/sim/study.h"

#include "culture/base/rng.h"
#include "culture/dialogue/tables.h"
#include "culture/model/serialize.h"
#include "culture/sim/negotiate.h"
#include "culture/sim/scenario.h"
#include "culture/sim/trial.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <ctime>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <thread>

namespace culture::sim {

namespace {

using Clock = std::chrono::steady_clock;

// Unit numbers: trial t of strategy s is s * trials + t; the privacy experiment of strategy s
// is kPrivacyUnit + s.
constexpr std::int64_t kPrivacyUnit = 1'000'000'000;
// The "trial" whose seeds draw the privacy experiment's population and pairs.
constexpr std::uint64_t kPrivacyTrial = 0xFFFF'FFFF;

std::int64_t fixed(double value, double unit) {
    return std::isfinite(value) ? std::llround(value / unit) : -1;
}

// The compiled culture's identity (model::content_hash: without the path it was loaded from).
std::string culture_digest(const model::Culture& culture) {
    return fmt::format("{:016x}", model::content_hash(culture));
}

struct Shared {
    const model::Culture& culture;
    const StudyOptions& options;
    const results::RunInfo& info; // the tables rows are built through
    SimParams params;
    std::shared_ptr<const experiment::Context> context;   // every strategy of the study
    std::vector<std::unique_ptr<Negotiator>> negotiators; // by strategy, on `context`
};

// Everything one thread needs.
struct Worker {
    std::unique_ptr<experiment::Worker> dialogue; // on Shared::context, for every strategy
    std::unique_ptr<TrialWorkspace> trial = std::make_unique<TrialWorkspace>();
    double dialogue_seconds = 0, privacy_seconds = 0;
};

double seconds_since(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

double thread_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

results::UnitRows run_trial_unit(const Shared& shared, Worker& worker, std::int64_t unit) {
    const StudyOptions& o = shared.options;
    const auto s = static_cast<std::size_t>(unit / o.trials);
    const auto trial = static_cast<std::uint64_t>(unit % o.trials);
    const Negotiator& negotiator = *shared.negotiators[s];
    const Scenario scenario = head_on_parade(shared.params.scenario, trial_seed(o.seed, trial, 0));
    const auto n = static_cast<std::uint32_t>(scenario.boats.size());
    const double start = thread_seconds();
    const std::vector<model::Agent> boats = negotiator.draw_boats(o.seed, trial, n);
    const Verdicts verdicts = negotiator.negotiate(boats, o.seed, trial, *worker.dialogue);
    worker.dialogue_seconds += thread_seconds() - start;
    const TrialResult r = evaluate_trial(scenario, verdicts, shared.params, *worker.trial);

    results::UnitRows rows(shared.info, unit);
    auto t = rows.row("trial");
    t.set("unit", unit).set("strategy", static_cast<std::int64_t>(s));
    t.set("trial", static_cast<std::int64_t>(trial));
    static constexpr const char* kRuns[] = {"nominal", "subjective", "objective"};
    for (std::size_t k = 0; k < r.runs.size(); ++k) {
        const RunSummary& run = r.runs[k];
        const std::string name = kRuns[k];
        t.set(name + "_steps", run.steps)
            .set(name + "_step_limit", run.hit_step_limit ? 1 : 0)
            .set(name + "_arrived", run.arrived)
            .set(name + "_collisions", run.collisions)
            .set(name + "_min_separation", fixed(run.min_separation, 1e-3));
    }
    t.set("dialogues", r.dialogues).set("conceded", r.conceded);
    t.set("unfair_winner", r.unfair_winner);
    for (std::uint32_t i = 0; i < n; ++i) {
        const BoatMetrics& m = r.boats[i];
        rows.row("boat")
            .set("unit", unit)
            .set("boat", i)
            .set("strategy", static_cast<std::int64_t>(s))
            .set("trial", static_cast<std::int64_t>(trial))
            .set("lat_accel_area", fixed(m.lat_accel_area, 1e-6))
            .set("yaw_rate_area", fixed(m.yaw_rate_area, 1e-6))
            .set("lat_jerk_area", fixed(m.lat_jerk_area, 1e-6))
            .set("objective_unfairness", fixed(m.objective_unfairness, 1e-3))
            .set("subjective_unfairness", fixed(m.subjective_unfairness, 1e-3))
            .set("subjectivity_gap", fixed(m.subjectivity_gap, 1e-3))
            .set("min_separation", fixed(m.min_separation, 1e-3));
    }
    if (trial < o.path_trials) {
        for (std::size_t k = 0; k < 3; ++k) {
            for (std::uint32_t i = 0; i < n; ++i) {
                const BoatTrack& track = worker.trial->runs[k].boats[i];
                const std::uint32_t every = shared.params.run.frechet_every;
                std::int64_t sample = 0;
                for (std::size_t j = 0; j < track.path.size(); j += every, ++sample) {
                    rows.row("path")
                        .set("unit", unit)
                        .set("run", static_cast<std::int64_t>(k))
                        .set("boat", i)
                        .set("sample", sample)
                        .set("x", fixed(track.path[j].x, 0.1))
                        .set("y", fixed(track.path[j].y, 0.1));
                }
            }
        }
    }
    rows.finish();
    return rows;
}

// Unrestricted dialogues between random pairs of the privacy population: how much privacy each
// needed, as a histogram of z.
results::UnitRows run_privacy_unit(const Shared& shared, Worker& worker, std::int64_t unit,
                                   const std::vector<model::Agent>& agents) {
    const StudyOptions& o = shared.options;
    const auto s = static_cast<std::size_t>(unit - kPrivacyUnit);
    const double start = thread_seconds();
    base::Rng rng(trial_seed(o.seed, kPrivacyTrial, 0));
    std::vector<std::int64_t> histogram;
    for (std::uint32_t k = 0; k < o.privacy_dialogues; ++k) {
        const auto a = static_cast<std::size_t>(rng.below(agents.size()));
        auto b = static_cast<std::size_t>(rng.below(agents.size() - 1));
        b += b >= a ? 1 : 0;
        std::int32_t z = 0;
        shared.negotiators[s]->play(agents[a], agents[b], dialogue::kUnlimitedBudget,
                                    trial_seed(o.seed, kPrivacyTrial, 1'000'000 + k),
                                    *worker.dialogue, &z, false);
        if (histogram.size() <= static_cast<std::size_t>(z)) {
            histogram.resize(static_cast<std::size_t>(z) + 1, 0);
        }
        ++histogram[static_cast<std::size_t>(z)];
    }
    results::UnitRows rows(shared.info, unit);
    for (std::size_t z = 0; z < histogram.size(); ++z) {
        if (histogram[z] > 0) {
            rows.row("privacy")
                .set("unit", unit)
                .set("cost", static_cast<std::int64_t>(z))
                .set("strategy", static_cast<std::int64_t>(s))
                .set("dialogues", histogram[z]);
        }
    }
    rows.finish();
    worker.privacy_seconds += thread_seconds() - start;
    return rows;
}

} // namespace

std::vector<results::TableSchema> study_tables() {
    using results::count;
    using results::fixed;
    // -1: not finite (no other boat, say). Fixed point: the value in SI units x 10^decimals.
    auto metre = [](std::string name, int decimals, std::int64_t min = 0) {
        return results::with_special(fixed(std::move(name), decimals, "m", min), -1, "none");
    };
    const results::Column strategy = results::index("strategy", "strategies");
    results::TableSchema trial{"trial", {count("unit")}, {strategy, count("trial")}};
    for (const char* run : {"nominal", "subjective", "objective"}) {
        const std::string r = run;
        trial.values.insert(trial.values.end(),
                            {count(r + "_steps"), results::integer(r + "_step_limit", 0, 1),
                             count(r + "_arrived"), count(r + "_collisions"),
                             metre(r + "_min_separation", 3)});
    }
    trial.values.insert(trial.values.end(),
                        {count("dialogues"), count("conceded"), count("unfair_winner")});
    const std::int64_t lowest = std::numeric_limits<std::int64_t>::min() + 1;
    return {
        trial,
        {"boat",
         {count("unit"), count("boat")},
         {strategy, count("trial"),
          results::with_special(fixed("lat_accel_area", 6, "m/s"), -1, "none"),
          results::with_special(fixed("yaw_rate_area", 6, "rad"), -1, "none"),
          results::with_special(fixed("lat_jerk_area", 6, "m/s^2"), -1, "none"),
          metre("objective_unfairness", 3), metre("subjective_unfairness", 3),
          metre("subjectivity_gap", 3), metre("min_separation", 3)}},
        {"path",
         {count("unit"), count("run"), count("boat"), count("sample")},
         {fixed("x", 1, "m", lowest), fixed("y", 1, "m", lowest)}},
        {"privacy", {count("unit"), count("cost")}, {strategy, count("dialogues")}},
    };
}

results::RunInfo study_info(const model::Culture& culture, const StudyOptions& o) {
    results::RunInfo info;
    info.kind = kStudyKind;
    std::string strategies;
    for (const std::string& s : o.strategies) {
        strategies += (strategies.empty() ? "" : ",") + s;
    }
    info.params = {
        {"culture", o.culture_label},
        {"culture_digest", culture_digest(culture)},
        {"seed", std::to_string(o.seed)},
        {"trials", std::to_string(o.trials)},
        {"strategies", strategies},
        {"budget", std::to_string(o.budget)},
        {"privacy_agents", std::to_string(o.privacy_agents)},
        {"privacy_dialogues", std::to_string(o.privacy_dialogues)},
        {"path_trials", std::to_string(o.path_trials)},
        {"step_limit", std::to_string(o.step_limit)},
        {"model", "boat-1"}, // bump when the model's constants or rules change
    };
    info.tables = study_tables();
    return info;
}

StudyTimings run_study(const model::Culture& culture, const StudyOptions& o,
                       const std::filesystem::path& out,
                       const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
    if (o.trials == 0 || o.trials > 1'000'000) {
        throw std::invalid_argument("--trials must be between 1 and 1000000");
    }
    if (o.strategies.empty()) {
        throw std::invalid_argument("--strategies names no strategy");
    }
    if (std::set<std::string>(o.strategies.begin(), o.strategies.end()).size() !=
        o.strategies.size()) {
        throw std::invalid_argument("--strategies names a strategy twice");
    }
    if (o.privacy_dialogues > 0 && o.privacy_agents < 2) {
        throw std::invalid_argument("the privacy experiment needs at least 2 agents");
    }
    if (o.step_limit == 0 || o.step_limit > kMaxStepLimit) {
        throw std::invalid_argument(
            fmt::format("--step-limit must be between 1 and {}", kMaxStepLimit));
    }
    const results::RunInfo info = study_info(culture, o);
    Shared shared{culture, o, info, SimParams{}, make_context(culture, o.strategies), {}};
    shared.params.run.max_steps = o.step_limit;
    for (const std::string& s : o.strategies) {
        shared.negotiators.push_back(std::make_unique<Negotiator>(shared.context, s, o.budget));
    }
    results::Store store =
        o.resume ? results::Store::resume(out, info) : results::Store::create(out, info);

    // The units still to do.
    const std::vector<std::int64_t> done_list = store.done_units();
    const std::set<std::int64_t> done(done_list.begin(), done_list.end());
    std::vector<std::int64_t> todo;
    const auto strategies = static_cast<std::int64_t>(o.strategies.size());
    if (o.privacy_dialogues > 0) {
        for (std::int64_t s = 0; s < strategies; ++s) {
            if (!done.count(kPrivacyUnit + s)) {
                todo.push_back(kPrivacyUnit + s);
            }
        }
    }
    for (std::int64_t u = 0; u < strategies * o.trials; ++u) {
        if (!done.count(u)) {
            todo.push_back(u);
        }
    }
    StudyTimings timings;
    timings.units_skipped = done.size();
    const std::uint64_t total = done.size() + todo.size();
    std::vector<model::Agent> privacy_agents;
    if (o.privacy_dialogues > 0) {
        privacy_agents = shared.negotiators[0]->draw_boats(o.seed, kPrivacyTrial, o.privacy_agents);
    }

    const Clock::time_point wall_start = Clock::now();
    std::mutex mutex;
    std::condition_variable ready;
    std::vector<results::UnitRows> finished;
    std::exception_ptr failure;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> stop{false};
    const unsigned threads =
        std::max(1U, std::min<unsigned>(o.threads, static_cast<unsigned>(todo.size())));
    std::vector<Worker> workers(threads);
    for (Worker& w : workers) {
        w.dialogue = std::make_unique<experiment::Worker>(*shared.context);
    }
    auto work = [&](Worker& w) {
        try {
            for (std::size_t k = next++; k < todo.size() && !stop; k = next++) {
                results::UnitRows rows = todo[k] >= kPrivacyUnit
                                             ? run_privacy_unit(shared, w, todo[k], privacy_agents)
                                             : run_trial_unit(shared, w, todo[k]);
                const std::lock_guard lock(mutex);
                finished.push_back(std::move(rows));
                ready.notify_one();
            }
        } catch (...) {
            const std::lock_guard lock(mutex);
            if (!failure) {
                failure = std::current_exception();
            }
            stop = true;
            ready.notify_one();
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) {
        pool.emplace_back(work, std::ref(workers[t]));
    }
    // `threads` threads work; the calling thread commits what they finished (every 8 units or
    // half a second).
    std::thread own(work, std::ref(workers[0]));
    std::uint64_t committed = done.size();
    if (progress) {
        progress(committed, total);
    }
    try {
        while (committed < total) {
            std::vector<results::UnitRows> batch;
            {
                std::unique_lock lock(mutex);
                ready.wait_for(lock, std::chrono::milliseconds(500),
                               [&] { return failure || finished.size() >= 8; });
                if (failure) {
                    break;
                }
                batch.swap(finished);
            }
            if (batch.empty()) {
                continue;
            }
            const Clock::time_point store_start = Clock::now();
            for (results::UnitRows& rows : batch) {
                store.add(std::move(rows));
            }
            store.commit();
            timings.storage += seconds_since(store_start);
            committed += batch.size();
            timings.units_run += batch.size();
            if (progress) {
                progress(committed, total);
            }
        }
    } catch (...) {
        stop = true;
        own.join();
        for (std::thread& t : pool) {
            t.join();
        }
        throw;
    }
    own.join();
    for (std::thread& t : pool) {
        t.join();
    }
    if (failure) {
        std::rethrow_exception(failure);
    }
    timings.wall = seconds_since(wall_start);
    for (const Worker& w : workers) {
        timings.dialogues += w.dialogue_seconds;
        timings.privacy += w.privacy_seconds;
        timings.physics += w.trial->physics_seconds;
        timings.frechet += w.trial->frechet_seconds;
    }
    store.set_fact("seconds_wall", fmt::format("{:.3f}", timings.wall));
    store.set_fact("seconds_physics", fmt::format("{:.3f}", timings.physics));
    store.set_fact("seconds_dialogues", fmt::format("{:.3f}", timings.dialogues));
    store.set_fact("seconds_frechet", fmt::format("{:.3f}", timings.frechet));
    store.set_fact("seconds_privacy", fmt::format("{:.3f}", timings.privacy));
    store.set_fact("threads", std::to_string(threads));
    return timings;
}

} // namespace culture::sim
