#pragma once
// The one study runner: every study kind (`culture study random|culture|tournament`, and the boat
// study of `culture sim --trials`) runs on it. It opens the results store (created, or resumed:
// the store refuses other parameters, naming them), takes the shard's units not yet done, computes
// them on one thread pool, commits whole units in batches (every kCommitUnits units or
// kCommitInterval, so a kill loses little), draws the progress bar, and records the timings. With
// --mpi (culture-mpi) rank r computes shard r+1 of the ranks and rank 0 writes (gather.h).
// The store's content depends only on the parameters: never on the thread count, the shard split,
// the ranks or interruptions.

#include "culture/results/store.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace culture::study {

// A kill loses at most this much committed-to-be work.
inline constexpr auto kCommitInterval = std::chrono::milliseconds(500);
inline constexpr std::size_t kCommitUnits = 32;
// --threads above this is refused: each thread reserves a stack, and no study here has more
// parallel work per unit than a few hundred agents' rows.
inline constexpr unsigned kMaxThreads = 1024;

// A run's progress for a caller that shows it (the Python module: a callback, tqdm). Called on
// the calling thread, once with (0, total) before any unit and then after each unit finished,
// with the units this run has finished and the units it computes (units already in the store
// count in neither). Returning false stops the run: no unit starts after it, those finished are
// committed, and the run returns normally (RunSummary::stopped); `--resume` completes the store.
// Units are the runner's: a fairness study's trial, a boat study's unit; a stop waits for the
// units under way. Not under MPI (the ranks would wait for each other).
using ProgressHook = std::function<bool(std::int64_t done, std::int64_t total)>;

// How a run executes; none of it changes the results.
struct RunControl {
    std::filesystem::path out;
    bool resume = false;
    bool quiet = false;   // no progress bar
    bool mpi = false;     // gather.h: needs culture-mpi (mpi_linked())
    unsigned threads = 0; // 0: all cores; always capped to the work (UnitWork::max_threads)
    std::int64_t shard_index = 0, shard_count = 1; // 0-based shard of the unit list
    std::string label = "study";                   // "study culture", "sim": the summary line
    std::string unit_noun = "trials";              // what a unit is, for the summary line
    ProgressHook progress;                         // optional; see ProgressHook
};

// A study kind whose units run in parallel, one per thread (the boat study): the runner calls
// compute(thread, unit) from `threads` threads at once, thread < threads.
class UnitWork {
  public:
    virtual ~UnitWork() = default;
    // Every unit of the study, ascending: shard k of N is the k-th contiguous range of it.
    virtual std::vector<std::int64_t> units() const = 0;
    // Called once, before any unit, with the number of threads that will compute.
    virtual void start(unsigned threads) = 0;
    virtual results::UnitRows compute(unsigned thread, std::int64_t unit) = 0;
    // CPU seconds per phase, summed over threads, as one line for the summary and the store.
    virtual std::string phases() const = 0;
};

struct RunSummary {
    std::int64_t computed = 0; // units computed by this run (all ranks)
    std::int64_t in_store = 0; // units done in the store afterwards
    bool stopped = false;      // the progress hook stopped the run before its last unit
    unsigned threads = 0;
    double wall = 0, cpu = 0;
};

// Runs `work` into control.out under `info` (kind, parameters, tables), recording `facts` (not
// parameters: e.g. the culture's file name). Throws base::Error (results::StoreError, usage,
// thread creation) with a message for the user.
RunSummary run_units(const results::RunInfo& info,
                     const std::vector<std::pair<std::string, std::string>>& facts,
                     const RunControl& control, UnitWork& work);

// Parses --shard k/N into a 0-based index and a count (Usage error naming the value).
std::pair<std::int64_t, std::int64_t> parse_shard(const std::string& text);

// The threads a run starts: `asked` (0: all cores), capped to `work` (at least 1). Refuses
// (Usage) more than kMaxThreads.
unsigned thread_count(unsigned asked, std::int64_t work);

} // namespace culture::study
