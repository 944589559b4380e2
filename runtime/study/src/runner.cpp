// run_study: the store (created or resumed), the shard's trials not yet done, the engine on a
// thread pool, batched commits, progress, timings. See study.h.

#include "culture/model/serialize.h"
#include "culture/study/study.h"
#include "engine.h"
#include "gather.h"
#include "progress.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <fmt/format.h>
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

// Commit at least this often, or every this many units: a kill loses at most this much work.
constexpr auto kCommitInterval = std::chrono::milliseconds(500);
constexpr std::size_t kCommitUnits = 32;

} // namespace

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
    if (!culture.population.declared) {
        return fmt::format("{}: the culture declares no population: `culture study` draws its "
                           "agents from the culture's `population` block",
                           file);
    }
    return std::nullopt;
}

int run_study(const StudyOptions& o, const model::Culture* culture) {
    const auto wall_start = Clock::now();
    const double cpu_start = cpu_seconds();
    std::optional<Gather> gather_slot;
    try {
        const std::uint64_t hash = culture != nullptr ? model::content_hash(*culture) : 0;
        const results::RunInfo info = run_info(o, hash);
        Gather& gather = gather_slot.emplace(o);
        std::optional<results::Store> store;
        std::vector<std::int64_t> done;
        if (gather.writes()) {
            store.emplace(o.resume ? results::Store::resume(o.out, info)
                                   : results::Store::create(o.out, info));
            done = store->done_units();
            if (culture != nullptr) {
                store->set_fact("arguments", argument_table(*culture));
                store->set_fact("culture", o.culture_file);
            }
        }
        done = gather.share_done(done);

        const auto [first, last] = gather.range(o.trials);
        std::vector<std::int64_t> todo;
        for (std::int64_t t = first; t < last; ++t) {
            if (!std::binary_search(done.begin(), done.end(), t)) {
                todo.push_back(t);
            }
        }
        const unsigned threads =
            o.threads > 0 ? o.threads : std::max(1u, std::thread::hardware_concurrency());
        Pool pool(threads);
        Engine engine(o, culture, pool);
        // A collective call under MPI: every rank makes it, once.
        const std::int64_t total_todo = gather.total_todo(static_cast<std::int64_t>(todo.size()));
        Progress progress(total_todo, !o.quiet);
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
        };
        for (std::int64_t trial : todo) {
            results::UnitRows rows = engine.run(trial);
            if (gather.writes()) {
                accept(std::move(rows));
                gather.poll(accept);
            } else {
                gather.send(rows);
            }
        }
        if (gather.writes()) {
            gather.drain(accept);
            commit();
        } else {
            gather.finish();
        }
        progress.finish();

        const double wall = seconds(Clock::now() - wall_start);
        const double cpu = cpu_seconds() - cpu_start;
        const PhaseTimes& p = engine.times();
        if (gather.writes()) {
            const std::size_t units = store->done_units().size();
            store->set_fact("last_run",
                            fmt::format("wall {:.3f} s, cpu {:.3f} s, threads {}, "
                                        "ranks {}, trials computed here {}",
                                        wall, cpu, threads, gather.ranks(), todo.size()));
            store->set_fact("last_run_phases",
                            fmt::format("setup {:.3f} s, verifier bits {:.3f} s, ground truth "
                                        "{:.3f} s, dialogues {:.3f} s, storage {:.3f} s, peak "
                                        "RSS {:.1f} MB",
                                        p.setup, p.verdicts, p.ground_truth, p.dialogues, storage,
                                        peak_rss_mb()));
            fmt::print(stderr,
                       "study {}: {} trials computed ({} of {} in the store) in {:.2f} s wall, "
                       "{:.2f} s cpu, {} thread(s){}\n  setup {:.2f} s, verifier bits {:.2f} s, "
                       "ground truth {:.2f} s, dialogues {:.2f} s, storage {:.2f} s, peak RSS "
                       "{:.0f} MB\n  -> {}\n",
                       kind_name(o.kind), total_todo, units, o.trials, wall, cpu, threads,
                       gather.ranks() > 1 ? fmt::format(" x {} ranks", gather.ranks()) : "",
                       p.setup, p.verdicts, p.ground_truth, p.dialogues, storage, peak_rss_mb(),
                       store->path().string());
        }
        return 0;
    } catch (const results::StoreError& e) {
        fmt::print(stderr, "\nculture study: error: {}\n", e.what());
        if (gather_slot) {
            gather_slot->abort();
        }
        return 1;
    } catch (const std::invalid_argument& e) {
        fmt::print(stderr, "\nculture study: error: {}\n", e.what());
        if (gather_slot) {
            gather_slot->abort();
        }
        return 1;
    } catch (const std::runtime_error& e) {
        fmt::print(stderr, "\nculture study: error: {}\n", e.what());
        if (gather_slot) {
            gather_slot->abort();
        }
        return 1;
    }
}

} // namespace culture::study
