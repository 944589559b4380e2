// Validation and recording of study parameters (options.h).

#include "culture/study/options.h"

#include "culture/base/error.h"
#include "culture/base/text.h"
#include "culture/dialogue/strategy.h"
#include "culture/dialogue/tables.h"
#include "culture/study/runner.h"

#include <fmt/format.h>
#include <limits>
#include <tuple>

namespace culture::study {

const char* kind_name(Kind kind) {
    switch (kind) {
    case Kind::Random:
        return "random";
    case Kind::Culture:
        return "culture";
    case Kind::Tournament:
        return "tournament";
    }
    return "?";
}

namespace {

// A single budget: an integer >= 0 or "unlimited".
std::optional<std::string> parse_budget(const std::string& text, const char* option,
                                        std::int32_t& out) {
    if (text == "unlimited") {
        out = dialogue::kUnlimitedBudget;
        return std::nullopt;
    }
    std::int64_t v = 0;
    if (!base::parse_whole_integer(text, v) || v < 0 || v >= dialogue::kUnlimitedBudget) {
        return fmt::format("{} '{}': give an integer >= 0 or `unlimited`", option, text);
    }
    out = static_cast<std::int32_t>(v);
    return std::nullopt;
}

constexpr std::int64_t kMaxBudget = 100000; // a sweep is one result per budget: keep it bounded
constexpr std::int64_t kMaxAgents = 100000;
constexpr std::int64_t kMaxTrials = 1'000'000; // the unit list is held in memory

} // namespace

std::optional<std::string> strategies_problem(const std::vector<std::string>& strategies) {
    if (strategies.empty()) {
        return std::string("name at least one strategy");
    }
    const std::vector<std::string> known = dialogue::strategy_names();
    for (std::size_t i = 0; i < strategies.size(); ++i) {
        const std::string& s = strategies[i];
        if (std::find(known.begin(), known.end(), s) == known.end()) {
            return dialogue::unknown_strategy_message(s);
        }
        for (std::size_t j = 0; j < i; ++j) {
            if (strategies[j] == s) {
                return fmt::format("'{}' is named twice", s);
            }
        }
    }
    return std::nullopt;
}

void check_store_strategies(const results::Store& store) {
    const results::Param* p = store.info().param("strategies");
    if (p == nullptr) {
        return; // a store without strategies: its readers say so if they need them
    }
    if (auto problem = strategies_problem(results::split_list(p->value))) {
        throw results::StoreError(fmt::format("{}: parameter `strategies`: {} (a damaged store)",
                                              base::printable(store.path().string()),
                                              base::printable(*problem)));
    }
}

std::optional<std::string> validate(StudyOptions& o) {
    if (o.trials < 1) {
        return fmt::format("--trials {}: a study needs at least one trial", o.trials);
    }
    if (o.trials > kMaxTrials) {
        return fmt::format("--trials {}: at most {} (split a larger study into runs with other "
                           "seeds)",
                           o.trials, kMaxTrials);
    }
    if (o.agents < 2) {
        return fmt::format("--agents {}: a study needs at least two agents (one pair)", o.agents);
    }
    if (o.agents > kMaxAgents) {
        return fmt::format("--agents {}: at most {} agents", o.agents, kMaxAgents);
    }
    if (auto problem = strategies_problem(o.strategies)) {
        return "--strategies: " + *problem;
    }
    // --budgets LO..HI (or a single budget).
    const std::string& b = o.budgets;
    const std::size_t dots = b.find("..");
    std::int64_t lo = 0, hi = 0;
    const bool ok = dots == std::string::npos
                        ? base::parse_whole_integer(b, lo) && (hi = lo, true)
                        : base::parse_whole_integer(std::string_view(b).substr(0, dots), lo) &&
                              base::parse_whole_integer(std::string_view(b).substr(dots + 2), hi);
    if (!ok) {
        return fmt::format("--budgets '{}': give a range LO..HI of integers (e.g. 0..59) or one "
                           "budget N",
                           b);
    }
    if (lo < 0) {
        return fmt::format("--budgets {}: budgets are >= 0", b);
    }
    if (lo > hi) {
        return fmt::format("--budgets {}: the range is empty (LO must be <= HI)", b);
    }
    if (hi > kMaxBudget) {
        return fmt::format("--budgets {}: at most {} (give `--unrestricted` for unlimited "
                           "dialogues)",
                           b, kMaxBudget);
    }
    o.budget_lo = static_cast<std::int32_t>(lo);
    o.budget_hi = static_cast<std::int32_t>(hi);
    if (o.kind == Kind::Random) {
        if (o.arguments < 2 || o.arguments > 10000) {
            return fmt::format("--arguments {}: give 2..10000 (the motion included)", o.arguments);
        }
        const auto n = static_cast<std::uint32_t>(o.arguments);
        if (o.convention == random::Convention::Paper) {
            if (o.attacks < 0 ||
                static_cast<std::uint64_t>(o.attacks) > random::paper_max_attacks(n)) {
                return fmt::format("--attacks {}: more attacks than the index order allows ({} "
                                   "arguments have at most {} higher -> lower pairs)",
                                   o.attacks, n, random::paper_max_attacks(n));
            }
            if (static_cast<std::uint64_t>(o.attacks) < random::paper_min_attacks(n)) {
                return fmt::format("--attacks {}: one connected component of {} arguments needs "
                                   "at least {} attacks",
                                   o.attacks, n, random::paper_min_attacks(n));
            }
        } else if (o.attacks < 0 || o.attacks > 1000000) {
            return fmt::format("--attacks {}: give 0..1000000 attack samples", o.attacks);
        }
    } else if (o.culture_file.empty()) {
        return std::string("the culture file is missing");
    }
    if (!(o.y2 >= 0 && o.y2 < o.y1 && o.y1 <= 1)) {
        return fmt::format("--y1 {} --y2 {}: the DAG dissimilarity needs 0 <= y2 < y1 <= 1", o.y1,
                           o.y2);
    }
    if (o.kind == Kind::Tournament) {
        const std::string shared = o.budget.empty() ? "10" : o.budget;
        if (auto e =
                parse_budget(o.budget_pro.empty() ? shared : o.budget_pro,
                             o.budget_pro.empty() ? "--budget" : "--budget-pro", o.pro_budget)) {
            return e;
        }
        if (auto e =
                parse_budget(o.budget_opp.empty() ? shared : o.budget_opp,
                             o.budget_opp.empty() ? "--budget" : "--budget-opp", o.opp_budget)) {
            return e;
        }
    }
    try { // --shard k/N: the runner's one grammar
        std::tie(o.shard_index, o.shard_count) = parse_shard(o.shard);
    } catch (const base::UsageError& e) {
        return std::string(e.what());
    }
    if (o.out.empty()) {
        return std::string("--out: give the output folder");
    }
    return size_problem(o, 0); // the audit's figure needs the culture: run_study checks it
}

StudySize study_size(const StudyOptions& o, std::int64_t arguments) {
    StudySize size;
    const auto strategies = static_cast<std::int64_t>(o.strategies.size());
    if (o.kind == Kind::Tournament) {
        size.cells = strategies * strategies;
    } else {
        size.budget_rows =
            o.unrestricted ? 1 : std::int64_t{o.budget_hi} - std::int64_t{o.budget_lo} + 2;
        size.cells = strategies * size.budget_rows;
    }
    // Each factor is bounded by validate() (trials 10^6, budgets 10^5, a few strategies, and
    // arguments by the compiler), so no product overflows.
    size.audit_cells = o.kind == Kind::Culture ? size.cells * arguments : 0;
    size.store_rows = o.trials * size.cells;
    return size;
}

std::optional<std::string> size_problem(const StudyOptions& o, std::int64_t arguments) {
    const StudySize size = study_size(o, arguments);
    const std::size_t strategies = o.strategies.size();
    const bool tournament = o.kind == Kind::Tournament;
    const std::string grid =
        tournament ? fmt::format("{0} x {0} strategy pairs", strategies)
                   : fmt::format("{} strategies x {} budgets, the unlimited one included",
                                 strategies, size.budget_rows);
    const char* fewer = tournament ? "fewer strategies"
                                   : "a narrower --budgets range or fewer "
                                     "strategies";
    if (size.cells > kMaxReportCells) {
        return fmt::format("{}--strategies {}: the report would summarise {} cells ({}), at "
                           "most {}: give {}",
                           tournament ? "" : fmt::format("--budgets {} ", o.budgets),
                           results::join(o.strategies, ","), size.cells, grid, kMaxReportCells,
                           fewer);
    }
    if (size.audit_cells > kMaxAuditCells) {
        return fmt::format("--budgets {}: the audit would have {} rows ({} strategies x {} budgets "
                           "x {} arguments), at most {}: give a narrower --budgets range, fewer "
                           "strategies or a smaller culture",
                           o.budgets, size.audit_cells, strategies, size.budget_rows, arguments,
                           kMaxAuditCells);
    }
    if (size.store_rows > kMaxStoreRows) {
        return fmt::format(
            "--trials {}: the store would hold {} rows ({} trials x {}), at most {}: "
            "give fewer trials (split a larger study into runs with other seeds) "
            "or {}",
            o.trials, size.store_rows, o.trials, grid, kMaxStoreRows, fewer);
    }
    return std::nullopt;
}

std::pair<std::int64_t, std::int64_t> shard_range(std::int64_t trials, std::int64_t index,
                                                  std::int64_t count) {
    return {trials * index / count, trials * (index + 1) / count};
}

std::vector<results::TableSchema> study_tables(Kind kind) {
    using results::count;
    // `strategy`, `pro` and `opp` index the `strategies` parameter; budget -1 is the unlimited
    // budget.
    const results::Column budget = results::with_special(
        results::integer("budget", 0, std::numeric_limits<std::int32_t>::max()), -1, "unlimited");
    std::vector<results::TableSchema> tables;
    tables.push_back(
        {"trials",
         {count("trial")},
         {count("arguments"), count("nodes"), count("attacks"), results::hash("culture_hash"),
          count("pairs"), count("gt_pro"), count("gt_arcs")}});
    if (kind == Kind::Tournament) {
        tables.push_back(
            {"matches",
             {count("trial"), results::index("pro", "strategies"),
              results::index("opp", "strategies")},
             {count("dialogues"), count("pro_wins"), count("conceded"), count("wrong")}});
        return tables;
    }
    tables.push_back(
        {"budgets",
         {count("trial"), results::index("strategy", "strategies"), budget},
         {count("dialogues"), count("conceded"), count("wrong"), count("pro_wins"), count("c1"),
          count("c2"), count("c3"), count("re_arcs"), count("flips"), count("differs_unlimited")}});
    tables.push_back({"privacy",
                      {count("trial"), results::index("strategy", "strategies"),
                       results::integer("cost", 0, std::numeric_limits<std::int32_t>::max())},
                      {count("dialogues")}});
    if (kind == Kind::Culture) {
        tables.push_back(
            {"audit",
             {count("trial"), results::index("strategy", "strategies"), budget, count("argument")},
             {count("unaffordable"), count("decided")}});
    }
    return tables;
}

results::RunInfo run_info(const StudyOptions& o, std::uint64_t culture_hash) {
    results::RunInfo info;
    info.kind = kind_name(o.kind);
    auto add = [&](std::string name, std::string value, bool may_differ = false) {
        info.params.push_back({std::move(name), std::move(value), may_differ});
    };
    add("seed", std::to_string(o.seed));
    add("trials", std::to_string(o.trials));
    add("agents", std::to_string(o.agents));
    add("strategies", results::join(o.strategies, ","));
    if (o.kind == Kind::Tournament) {
        auto text = [](std::int32_t b) {
            return b == dialogue::kUnlimitedBudget ? std::string("unlimited") : std::to_string(b);
        };
        add("budget_pro", text(o.pro_budget));
        add("budget_opp", text(o.opp_budget));
    } else {
        add("budgets",
            o.unrestricted ? "unrestricted" : fmt::format("{}..{}", o.budget_lo, o.budget_hi));
        add("y1", fmt::format("{}", o.y1));
        add("y2", fmt::format("{}", o.y2));
    }
    if (o.kind == Kind::Random) {
        add("convention", o.convention == random::Convention::Paper ? "paper" : "authors");
        add("arguments", std::to_string(o.arguments));
        add("attacks", std::to_string(o.attacks));
    } else {
        // The culture's identity is its content; its path is a fact (runner.cpp), so the same
        // culture reached through another path resumes and merges.
        add("culture_hash", fmt::format("{:016x}", culture_hash));
    }
    add("shard", o.shard, true);

    info.tables = study_tables(o.kind);
    return info;
}

} // namespace culture::study
