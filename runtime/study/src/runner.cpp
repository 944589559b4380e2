// The one study runner (culture/study/runner.h): the store (created or resumed), the shard's units
// not yet done, the work on a thread pool, batched commits, progress, timings. Two shapes of work
// run on it: a fairness study's trial uses the whole pool (Engine: every pair of agents), and
// the boat study's units run one per thread (UnitWork).

#include "culture/study/runner.h"

#include "culture/agents/population.h"
#include "culture/base/error.h"
#include "culture/base/text.h"
#include "culture/model/serialize.h"
#include "culture/study/study.h"
#include "engine.h"
#include "gather.h"
#include "progress.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <ctime>
#include <fmt/format.h>
#include <functional>
#include <mutex>
#include <span>
#include <sys/resource.h>
#include <thread>

namespace culture::study {

namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::duration d) {
    return std::chrono::duration<double>(d).count();
}

double cpu_seconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double peak_rss_mb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

using Deliver = std::function<void(results::UnitRows)>;

// How the units of a kind are computed on the pool. `deliver` must be called on the calling
// thread (it writes the store and, under MPI, talks to the other ranks). Once `stop` is set
// (by deliver, on the calling thread) no unit may start.
class Work {
  public:
    virtual ~Work() = default;
    virtual void run(Pool& pool, std::span<const std::int64_t> todo, const Deliver& deliver,
                     const std::atomic<bool>& stop) = 0;
    virtual std::string phases(double storage) const = 0;
};

// A fairness study: one trial at a time, each on the whole pool.
class EngineWork final : public Work {
  public:
    EngineWork(const StudyOptions& o, const model::Culture* culture, Pool& pool)
        : engine_(o, culture, pool) {}
    void run(Pool&, std::span<const std::int64_t> todo, const Deliver& deliver,
             const std::atomic<bool>& stop) override {
        for (std::int64_t trial : todo) {
            if (stop.load(std::memory_order_relaxed)) {
                break;
            }
            deliver(engine_.run(trial));
        }
    }
    std::string phases(double storage) const override {
        const PhaseTimes& p = engine_.times();
        return fmt::format("setup {:.2f} s, verifier bits {:.2f} s, ground truth {:.2f} s, "
                           "dialogues {:.2f} s, storage {:.2f} s",
                           p.setup, p.verdicts, p.ground_truth, p.dialogues, storage);
    }

  private:
    Engine engine_;
};

// Units one per thread, handed out one at a time (they differ in cost: the boat study's privacy
// units are many trials long). Finished units queue under a lock; the calling thread (thread 0)
// delivers the queue whenever it finishes one of its own, and the rest at the end.
class ParallelWork final : public Work {
  public:
    explicit ParallelWork(UnitWork& work) : work_(work) {}
    void run(Pool& pool, std::span<const std::int64_t> todo, const Deliver& deliver,
             const std::atomic<bool>& stop) override {
        std::mutex mutex;
        std::vector<results::UnitRows> finished;
        auto flush = [&] {
            std::vector<results::UnitRows> batch;
            {
                const std::lock_guard lock(mutex);
                batch.swap(finished);
            }
            for (results::UnitRows& rows : batch) {
                deliver(std::move(rows));
            }
        };
        pool.run(
            static_cast<std::int64_t>(todo.size()),
            [&](unsigned thread, std::int64_t i) {
                if (stop.load(std::memory_order_relaxed)) {
                    return; // the units not started stay to do (--resume)
                }
                results::UnitRows rows = work_.compute(thread, todo[static_cast<std::size_t>(i)]);
                {
                    const std::lock_guard lock(mutex);
                    finished.push_back(std::move(rows));
                }
                if (thread == 0) {
                    flush();
                }
            },
            1);
        flush();
    }
    std::string phases(double storage) const override {
        return fmt::format("{}, storage {:.2f} s", work_.phases(), storage);
    }

  private:
    UnitWork& work_;
};

// The run itself, for both shapes of work. `make_work` is called once the pool exists.
RunSummary execute(const results::RunInfo& info,
                   const std::vector<std::pair<std::string, std::string>>& facts,
                   const RunControl& control, const std::vector<std::int64_t>& units,
                   std::int64_t parallelism, bool units_in_parallel,
                   const std::function<std::unique_ptr<Work>(Pool&, unsigned)>& make_work) {
    const auto wall_start = Clock::now();
    const double cpu_start = cpu_seconds();
    if (control.progress && control.mpi) {
        throw base::UsageError("a progress hook cannot stop the ranks of an MPI run");
    }
    std::optional<Gather> gather_slot;
    try {
        Gather& gather = gather_slot.emplace(control);
        const auto [first, last] = gather.range(static_cast<std::int64_t>(units.size()));
        // The threads first: a system that refuses them (ulimit -u, -v) leaves no store behind.
        // More threads than there is parallel work would only cost their stacks.
        const unsigned threads =
            thread_count(control.threads, units_in_parallel ? last - first : parallelism);
        Pool pool(threads);
        std::optional<results::Store> store;
        std::vector<std::int64_t> done;
        if (gather.writes()) {
            store.emplace(control.resume ? results::Store::resume(control.out, info)
                                         : results::Store::create(control.out, info));
            done = store->done_units();
            for (const auto& [key, value] : facts) {
                store->set_fact(key, value);
            }
        }
        done = gather.share_done(done);

        std::vector<std::int64_t> todo;
        for (std::int64_t i = first; i < last; ++i) {
            const std::int64_t unit = units[static_cast<std::size_t>(i)];
            if (!std::binary_search(done.begin(), done.end(), unit)) {
                todo.push_back(unit);
            }
        }
        std::unique_ptr<Work> work = make_work(pool, threads);
        // A collective call under MPI: every rank makes it, once.
        const std::int64_t total_todo = gather.total_todo(static_cast<std::int64_t>(todo.size()));
        Progress progress(total_todo, !control.quiet, control.unit_noun);
        std::atomic<bool> stop{control.progress && !control.progress(0, total_todo)};
        double storage = 0;
        auto last_commit = Clock::now();
        std::int64_t finished = 0;
        auto commit = [&] {
            const auto s = Clock::now();
            store->commit();
            storage += seconds(Clock::now() - s);
            last_commit = Clock::now();
        };
        auto accept = [&](results::UnitRows rows) {
            store->add(std::move(rows));
            progress.advance(++finished);
            if (store->pending() >= kCommitUnits || Clock::now() - last_commit >= kCommitInterval) {
                commit();
            }
            if (control.progress && !control.progress(finished, total_todo)) {
                stop.store(true, std::memory_order_relaxed);
            }
        };
        work->run(
            pool, todo,
            [&](results::UnitRows rows) {
                if (gather.writes()) {
                    accept(std::move(rows));
                    gather.poll(accept);
                } else {
                    gather.send(rows);
                }
            },
            stop);
        if (gather.writes()) {
            gather.drain(accept);
            commit();
        } else {
            gather.finish();
        }
        progress.finish();

        RunSummary summary;
        summary.stopped = finished < total_todo && gather.writes();
        summary.computed = gather.writes() ? finished : total_todo;
        summary.threads = threads;
        summary.wall = seconds(Clock::now() - wall_start);
        summary.cpu = cpu_seconds() - cpu_start;
        if (gather.writes()) {
            summary.in_store = static_cast<std::int64_t>(store->done_units().size());
            const std::string phases = work->phases(storage);
            store->set_fact(
                "last_run",
                fmt::format("wall {:.3f} s, cpu {:.3f} s, threads {}, ranks {}, "
                            "units computed here {}",
                            summary.wall, summary.cpu, threads, gather.ranks(),
                            summary.stopped ? static_cast<std::size_t>(finished) : todo.size()));
            store->set_fact("last_run_phases",
                            fmt::format("{}, peak RSS {:.1f} MB", phases, peak_rss_mb()));
            fmt::print(stderr,
                       "{}: {} {} computed{} ({} of {} in the store) in {:.2f} s wall, {:.2f} s "
                       "cpu, {} thread(s){}\n  {}, peak RSS {:.0f} MB\n  -> {}\n",
                       control.label, summary.computed,
                       summary.computed == 1 && control.unit_noun.ends_with('s')
                           ? control.unit_noun.substr(0, control.unit_noun.size() - 1)
                           : control.unit_noun,
                       summary.stopped ? ", then stopped (--resume completes it)" : "",
                       summary.in_store, units.size(), summary.wall, summary.cpu, threads,
                       gather.ranks() > 1 ? fmt::format(" x {} ranks", gather.ranks()) : "", phases,
                       peak_rss_mb(), base::printable(store->path().string()));
        }
        return summary;
    } catch (...) {
        // The driver prints the error (culture/base/error.h); under MPI no rank may wait for
        // this one.
        if (gather_slot) {
            gather_slot->abort();
        }
        throw;
    }
}

} // namespace

std::pair<std::int64_t, std::int64_t> parse_shard(const std::string& text) {
    const std::size_t slash = text.find('/');
    std::int64_t index = 0, count = 0;
    if (slash == std::string::npos ||
        !base::parse_whole_integer(std::string_view(text).substr(0, slash), index) ||
        !base::parse_whole_integer(std::string_view(text).substr(slash + 1), count) || count < 1 ||
        index < 1 || index > count) {
        throw base::UsageError(
            fmt::format("--shard '{}': give k/N with 1 <= k <= N (e.g. 2/8)", text));
    }
    return {index - 1, count};
}

unsigned thread_count(unsigned asked, std::int64_t work) {
    if (asked > kMaxThreads) {
        throw base::UsageError(fmt::format("--threads {}: at most {}", asked, kMaxThreads));
    }
    const unsigned wanted = asked != 0 ? asked : std::max(1U, std::thread::hardware_concurrency());
    return static_cast<unsigned>(std::clamp<std::int64_t>(work, 1, wanted));
}

RunSummary run_units(const results::RunInfo& info,
                     const std::vector<std::pair<std::string, std::string>>& facts,
                     const RunControl& control, UnitWork& work) {
    const std::vector<std::int64_t> units = work.units();
    return execute(info, facts, control, units, 0, true,
                   [&](Pool&, unsigned threads) -> std::unique_ptr<Work> {
                       work.start(threads);
                       return std::make_unique<ParallelWork>(work);
                   });
}

std::string argument_table(const model::Culture& culture) {
    std::string out;
    for (const model::Argument& a : culture.arguments) {
        out += fmt::format("{}{}\t{}\t{}", out.empty() ? "" : "\n", a.name, a.hypothesis_cost,
                           a.fact_cost);
    }
    return out;
}

std::optional<std::string> check_culture(const model::Culture& culture, const std::string& file) {
    bool motion = false;
    for (const model::Argument& a : culture.arguments) {
        motion = motion || a.motion;
    }
    if (!motion) {
        return fmt::format("{}: the culture declares no motion: a study needs one to open its "
                           "dialogues",
                           file);
    }
    // No `population` block is fine: agents are drawn as play and the REPL draw them, each
    // feature at its default or else uniformly over its domain (runtime/SEMANTICS.md, 6).
    return std::nullopt;
}

namespace {

// What one trial holds at once: every ordered pair's verdict bits and omega (engine.cpp), so
// memory grows with agents^2. The limit is refused up front, with the figure.
constexpr double kMaxTrialBytes = 4.0 * (1 << 30);

void check_memory(const StudyOptions& o, const model::Culture* culture) {
    // Random cultures have 4 nodes per argument but the motion (random_culture.h).
    const double nodes = culture != nullptr ? static_cast<double>(culture->nodes.size())
                                            : 4.0 * static_cast<double>(o.arguments);
    const double words = std::ceil(nodes / 64.0);
    const double n = static_cast<double>(o.agents);
    const double bytes = n * n * (8.0 * words + 1.0);
    if (bytes > kMaxTrialBytes) {
        throw base::UsageError(fmt::format(
            "--agents {}: a trial holds the verdicts of every ordered pair, about {:.1f} GiB here "
            "({} nodes); at most {:.0f} GiB: give fewer agents",
            o.agents, bytes / (1 << 30), static_cast<std::int64_t>(nodes),
            kMaxTrialBytes / (1 << 30)));
    }
}

} // namespace

int run_study(const StudyOptions& o, const model::Culture* culture) {
    check_memory(o, culture);
    if (auto problem = size_problem(
            o, culture != nullptr ? static_cast<std::int64_t>(culture->arguments.size()) : 0)) {
        throw base::UsageError(*problem); // the audit's figure: validate() had no culture
    }
    if (culture != nullptr) {
        // An undrawable population is refused before the store exists (trial 0's agents).
        auto drawn =
            agents::draw_population(*culture, static_cast<std::size_t>(o.agents), o.seed, 0);
        if (auto* e = std::get_if<agents::SpecError>(&drawn)) {
            throw base::InputError(
                fmt::format("{}: the population cannot be drawn: {}", o.culture_file, e->message));
        }
    }
    const std::uint64_t hash = culture != nullptr ? model::content_hash(*culture) : 0;
    std::vector<std::pair<std::string, std::string>> facts;
    if (culture != nullptr) {
        facts = {{"arguments", argument_table(*culture)}, {"culture", o.culture_file}};
    }
    RunControl control;
    control.out = o.out;
    control.resume = o.resume;
    control.quiet = o.quiet;
    control.mpi = o.mpi;
    control.threads = o.threads;
    control.shard_index = o.shard_index;
    control.shard_count = o.shard_count;
    control.label = fmt::format("study {}", kind_name(o.kind));
    control.progress = o.progress;
    std::vector<std::int64_t> trials(static_cast<std::size_t>(o.trials));
    for (std::size_t t = 0; t < trials.size(); ++t) {
        trials[t] = static_cast<std::int64_t>(t);
    }
    // A trial's parallel work is its agents' rows.
    execute(run_info(o, hash), facts, control, trials, o.agents, false,
            [&](Pool& pool, unsigned) -> std::unique_ptr<Work> {
                return std::make_unique<EngineWork>(o, culture, pool);
            });
    return 0;
}

} // namespace culture::study
