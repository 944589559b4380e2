// `culture report` of a culture study: the budget curves of the random report, plus the audit a
// culture author wants: per argument and budget, how often it was a reason the losing agent of a
// conceded dialogue could not afford, and how often it decided a dialogue (the unanswered last
// move); per budget, the share of dialogues whose winner flips with one more unit of budget.
// summary.md says in words which costs make the culture unfair at which budgets.

#include "culture/base/text.h"
#include "culture/results/export.h"
#include "culture/results/plot.h"
#include "culture/study/study.h"
#include "report_common.h"

#include <algorithm>
#include <fmt/format.h>
#include <map>

namespace culture::study {

namespace {

struct ArgumentInfo {
    std::string name;
    std::string hypothesis_cost, fact_cost;
};

std::vector<ArgumentInfo> arguments_of(const results::Store& store) {
    std::vector<ArgumentInfo> out;
    const std::string table = store.fact("arguments").value_or("");
    std::size_t start = 0;
    while (start < table.size()) {
        std::size_t end = table.find('\n', start);
        const std::string line = table.substr(start, end - start);
        const std::size_t t1 = line.find('\t');
        const std::size_t t2 = t1 == std::string::npos ? t1 : line.find('\t', t1 + 1);
        if (t2 == std::string::npos) {
            throw results::StoreError(fmt::format("{}: the fact `arguments`, line {}, is not "
                                                  "\"name<TAB>cost<TAB>cost\" (a damaged store)",
                                                  store.path().string(), out.size() + 1));
        }
        out.push_back({line.substr(0, t1), line.substr(t1 + 1, t2 - t1 - 1), line.substr(t2 + 1)});
        if (end == std::string::npos) {
            break;
        }
        start = end + 1;
    }
    return out;
}

} // namespace

void report_culture(const results::Store& store, const std::filesystem::path& out) {
    store.expect_tables(study_tables(Kind::Culture));
    const BudgetSamples s = load_budget_samples(store);
    const std::vector<ArgumentInfo> args = arguments_of(store);
    check_report_size(store, "audit rows", s.strategies.size() * s.budgets.size() * args.size(),
                      kMaxAuditCells,
                      fmt::format("{} strategies x {} budgets x {} arguments", s.strategies.size(),
                                  s.budgets.size(), args.size()));
    // Totals over trials: dialogues and conceded per (strategy, budget); the audit per argument.
    std::map<std::pair<std::int64_t, std::int64_t>, std::pair<std::int64_t, std::int64_t>> totals;
    store.for_each_row("budgets", [&](const results::RowView& r) {
        auto& t = totals[{r["strategy"], r["budget"]}];
        t.first += r["dialogues"];
        t.second += r["conceded"];
    });
    std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t>,
             std::pair<std::int64_t, std::int64_t>>
        audit;
    store.for_each_row("audit", [&](const results::RowView& r) {
        if (static_cast<std::size_t>(r["argument"]) >= args.size()) {
            throw results::StoreError(fmt::format("{}: table `audit`, unit {}: argument {}, but "
                                                  "the culture has {} (a damaged store)",
                                                  store.path().string(), r["trial"], r["argument"],
                                                  args.size()));
        }
        auto& a = audit[{r["strategy"], r["budget"], r["argument"]}];
        a.first += r["unaffordable"];
        a.second += r["decided"];
    });
    std::vector<std::vector<std::string>> rows;
    for (std::size_t st = 0; st < s.strategies.size(); ++st) {
        for (std::int64_t b : s.budgets) {
            const auto [dialogues, conceded] = totals[{static_cast<std::int64_t>(st), b}];
            for (std::size_t a = 0; a < args.size(); ++a) {
                const auto [unaffordable, decided] =
                    audit[{static_cast<std::int64_t>(st), b, static_cast<std::int64_t>(a)}];
                rows.push_back(
                    {s.strategies[st], std::to_string(b), args[a].name, args[a].hypothesis_cost,
                     args[a].fact_cost, std::to_string(unaffordable), std::to_string(decided),
                     std::to_string(conceded), std::to_string(dialogues),
                     fmt::format("{:.6g}",
                                 conceded > 0 ? double(unaffordable) / double(conceded) : 0.0),
                     fmt::format("{:.6g}",
                                 dialogues > 0 ? double(decided) / double(dialogues) : 0.0)});
            }
        }
    }
    results::write_csv(out / "data" / "audit.csv",
                       {"strategy", "budget", "argument", "hypothesis_cost", "fact_cost",
                        "unaffordable", "decided", "conceded", "dialogues", "unaffordable_share",
                        "decided_share"},
                       rows);

    std::string md =
        fmt::format("# Fairness audit of {}\n\n",
                    base::markdown_text(store.fact("culture").value_or("(unrecorded culture)")));
    md += report_budgets(store, out, "culture",
                         {"local_global", "local_objective", "audit", "flips"});
    // In words: per strategy, the arguments that are the unaffordable reason of at least a
    // quarter of the conceded dialogues, and the budgets at which that happens.
    md += "## Which costs make the culture unfair\n\n";
    md += "A dialogue is subjectively unfair when its loser still held a valid reason it could "
          "not afford. For each strategy, the arguments that were such a reason in at least a "
          "quarter of the conceded dialogues, at budgets where at least 1% of the dialogues were "
          "conceded:\n\n";
    for (std::size_t st = 0; st < s.strategies.size(); ++st) {
        md += fmt::format("- **{}**:", s.strategies[st]);
        bool any = false;
        for (std::size_t a = 0; a < args.size(); ++a) {
            std::int64_t lo = -1, hi = -1;
            double peak = 0;
            std::int64_t peak_budget = 0;
            for (std::int64_t b : s.budgets) {
                if (b < 0) {
                    continue;
                }
                const auto [dialogues, conceded] = totals[{static_cast<std::int64_t>(st), b}];
                const auto [unaffordable, decided] =
                    audit[{static_cast<std::int64_t>(st), b, static_cast<std::int64_t>(a)}];
                if (dialogues == 0 || double(conceded) < 0.01 * double(dialogues)) {
                    continue;
                }
                const double share = double(unaffordable) / double(conceded);
                if (share >= 0.25) {
                    lo = lo < 0 ? b : lo;
                    hi = b;
                    if (share > peak) {
                        peak = share;
                        peak_budget = b;
                    }
                }
            }
            if (lo >= 0) {
                md += fmt::format("{} `{}` (costs {} as a hypothesis, {} as a fact) at budgets "
                                  "{}..{}, up to {:.0f}% of the conceded dialogues (g = {})",
                                  any ? ";" : "", args[a].name, args[a].hypothesis_cost,
                                  args[a].fact_cost, lo, hi, 100 * peak, peak_budget);
                any = true;
            }
        }
        md += any ? ".\n" : " no argument reaches that share.\n";
    }
    md += "\n## Outcome flips\n\nShare of dialogues whose winner changes from budget g - 1 to "
          "g. " +
          interval_caption(s.trial_count()) + "\n\n";
    md += budget_table(s, "flips", {1, 2, 3, 5, 10, 20, 40});
    md += "\n";
    md += run_section(store);
    results::write_text(out / "summary.md", md);
}

} // namespace culture::study
