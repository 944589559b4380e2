#pragma once
// The parameters of a fairness study (`culture study random|culture|tournament`), their
// validation (every bad value is refused before any work, naming the option) and their record
// in the results store.

#include "culture/random/random_culture.h"
#include "culture/results/store.h"
#include "culture/study/runner.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace culture::study {

enum class Kind : std::uint8_t { Random, Culture, Tournament };

struct StudyOptions {
    Kind kind = Kind::Random;
    std::string culture_file; // culture and tournament studies
    std::uint64_t seed = 1;
    std::int64_t trials = 1;
    std::int64_t agents = 50;
    std::string budgets = "0..59"; // inclusive range LO..HI
    bool unrestricted = false;     // random: only the unlimited-budget dialogues (privacy ECDF)
    std::vector<std::string> strategies = {"random", "min_cost", "offensive", "defensive"};
    random::Convention convention = random::Convention::Authors;
    std::int64_t arguments = 50; // random cultures
    std::int64_t attacks = 400;  // random cultures: samples (authors) / distinct attacks (paper)
    double y1 = 2.0 / 3, y2 = 1.0 / 3; // DAG dissimilarity weights (recorded; K is derived)
    std::string budget;                // tournament: both players' budget
    std::string budget_pro, budget_opp;
    // Execution: do not change the results.
    unsigned threads = 0;      // 0 = all cores
    std::string shard = "1/1"; // k/N
    bool resume = false;
    bool quiet = false;
    bool mpi = false;
    std::string out;
    ProgressHook progress; // optional (runner.h): the Python module's progress and Ctrl-C
    // Derived by validate().
    std::int32_t budget_lo = 0, budget_hi = 59;
    std::int32_t pro_budget = 0, opp_budget = 0; // tournament
    std::int64_t shard_index = 0, shard_count = 1;
};

// What is wrong with a list of strategies (none, a name not in the registry, a name given
// twice), in words; nullopt if nothing. The one rule of --strategies and of a store's
// `strategies` parameter.
std::optional<std::string> strategies_problem(const std::vector<std::string>& strategies);
// Refuses (StoreError) a store whose `strategies` parameter breaks that rule: what a report
// checks first, since its work grows with the strategies (pairs of them: paired tests, matches).
void check_store_strategies(const results::Store& store);

// "random", "culture", "tournament": the kind recorded in the store.
const char* kind_name(Kind kind);

// Checks every option and fills the derived fields. Returns the first problem as a message that
// names the option (e.g. "--budgets 5..2: the range is empty (LO must be <= HI)").
std::optional<std::string> validate(StudyOptions& options);

// The parameters recorded in the store (those that decide the results; the shard may differ
// between stores that merge), and the row tables of the study's kind.
results::RunInfo run_info(const StudyOptions& options, std::uint64_t culture_hash);
// The row tables of a study kind, declared once: what the engine writes and its report reads.
std::vector<results::TableSchema> study_tables(Kind kind);

// What a study's results hold, bounded before any work starts (validate(), run_study()) and again
// when a store is reported (a store made by `merge`, by older code or by hand may hold more):
//   report cells  strategies x budget rows (LO..HI and the unlimited row), strategies^2 for a
//                 tournament: the report summarises every cell (curves.csv: a row per cell and
//                 metric) and the engine keeps a tally of each per thread;
//   audit cells   report cells x the culture's arguments: a culture study's audit.csv rows;
//   store rows    trials x report cells: the rows of the `budgets` (or `matches`) table.
inline constexpr std::int64_t kMaxReportCells = 10'000;
inline constexpr std::int64_t kMaxAuditCells = 250'000;
inline constexpr std::int64_t kMaxStoreRows = 100'000'000;

struct StudySize {
    std::int64_t budget_rows = 0; // LO..HI and unlimited (1 if --unrestricted; 0 for tournaments)
    std::int64_t cells = 0, audit_cells = 0, store_rows = 0;
};
// The figures of a validated study; `arguments` is the culture's (0: a random study, no audit).
StudySize study_size(const StudyOptions& options, std::int64_t arguments);
// The first figure over its limit, as a message naming it, how it is made and what to change.
std::optional<std::string> size_problem(const StudyOptions& options, std::int64_t arguments);

// The trials [begin, end) of shard k of N: contiguous, deterministic, covering all trials.
std::pair<std::int64_t, std::int64_t> shard_range(std::int64_t trials, std::int64_t index,
                                                  std::int64_t count);

} // namespace culture::study
