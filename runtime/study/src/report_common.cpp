#include "report_common.h"

#include "culture/base/text.h"
#include "culture/results/export.h"
#include "culture/results/stats.h"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <set>

namespace culture::study {

std::string budget_label(std::int64_t budget) {
    return budget < 0 ? std::string("unlimited") : std::to_string(budget);
}

std::size_t BudgetSamples::metric(const std::string& name) const {
    return static_cast<std::size_t>(std::find(metrics.begin(), metrics.end(), name) -
                                    metrics.begin());
}

namespace {

// Budgets ascending, the unlimited budget (-1) last.
bool budget_before(std::int64_t a, std::int64_t b) {
    return (a < 0 ? INT64_MAX : a) < (b < 0 ? INT64_MAX : b);
}

} // namespace

std::size_t BudgetSamples::budget_index(std::int64_t budget) const {
    // Binary search: a row is looked up once per row of the store.
    const auto it = std::lower_bound(budgets.begin(), budgets.end(), budget, budget_before);
    return it != budgets.end() && *it == budget ? static_cast<std::size_t>(it - budgets.begin())
                                                : budgets.size();
}

const results::Sample& BudgetSamples::at(const std::string& name, std::size_t strategy,
                                         std::size_t budget) const {
    return samples.at(metric(name)).at(strategy).at(budget);
}

std::size_t BudgetSamples::trial_count() const {
    for (const auto& by_strategy : samples) {
        for (const auto& by_budget : by_strategy) {
            for (const auto& values : by_budget) {
                return values.n();
            }
        }
    }
    return 0;
}

void check_report_size(const results::Store& store, const char* what, std::size_t count,
                       std::int64_t limit, const std::string& grid) {
    if (count > static_cast<std::size_t>(limit)) {
        throw results::StoreError(fmt::format(
            "{}: the report would have more than {} {} ({}); a study is refused that up front, so "
            "this store was made otherwise (by `merge`, older code or by hand): report a study "
            "with a narrower --budgets range or fewer strategies",
            base::printable(store.path().string()), limit, what, grid));
    }
}

BudgetSamples load_budget_samples(const results::Store& store) {
    BudgetSamples s;
    s.strategies = store.require_list("strategies");
    s.y1 = store.require_number("y1");
    s.y2 = store.require_number("y2");
    s.metrics = {"l_SL", "l_OL", "global", "pro_wins", "flips", "differs_unlimited"};
    const results::TableSchema& table = *store.info().table("budgets");
    const auto strategy = table.column("strategy"), budget = table.column("budget"),
               dialogues = table.column("dialogues"), conceded = table.column("conceded"),
               wrong = table.column("wrong"), c1 = table.column("c1"), c2 = table.column("c2"),
               c3 = table.column("c3"), pro_wins = table.column("pro_wins"),
               flips = table.column("flips"), differs = table.column("differs_unlimited");
    // First pass: the budgets present, refused as soon as the grid is larger than a study may
    // make (the set stays within the limit).
    std::set<std::int64_t, decltype(&budget_before)> present(&budget_before);
    store.for_each_row("budgets", [&](const results::RowView& r) {
        if (present.insert(r[budget]).second) {
            const results::Param* recorded = store.info().param("budgets");
            check_report_size(store, "cells", s.strategies.size() * present.size(), kMaxReportCells,
                              fmt::format("{} strategies x at least {} budgets; recorded: budgets "
                                          "= {}",
                                          s.strategies.size(), present.size(),
                                          recorded != nullptr ? base::printable(recorded->value)
                                                              : std::string("(none)")));
        }
    });
    s.budgets.assign(present.begin(), present.end());
    s.samples.assign(s.metrics.size(),
                     std::vector<std::vector<results::Sample>>(
                         s.strategies.size(), std::vector<results::Sample>(s.budgets.size())));
    store.for_each_row("budgets", [&](const results::RowView& r) {
        const auto st = static_cast<std::size_t>(r[strategy]); // checked by the store
        const std::size_t b = s.budget_index(r[budget]);
        const auto n = static_cast<double>(r[dialogues]);
        if (n <= 0) {
            return;
        }
        const double pairs = n / 2; // unordered pairs: both role orders are played
        const double k = static_cast<double>(r[c1]) + s.y1 * static_cast<double>(r[c2]) +
                         s.y2 * static_cast<double>(r[c3]);
        const double values[] = {static_cast<double>(r[conceded]) / n,
                                 static_cast<double>(r[wrong]) / n,
                                 k / pairs,
                                 static_cast<double>(r[pro_wins]) / n,
                                 static_cast<double>(r[flips]) / n,
                                 static_cast<double>(r[differs]) / n};
        for (std::size_t m = 0; m < s.metrics.size(); ++m) {
            s.samples[m][st][b].add(values[m]);
        }
    });
    return s;
}

void write_curves(const BudgetSamples& s, results::ReportOutput& out) {
    std::vector<std::vector<std::string>> rows;
    for (std::size_t m = 0; m < s.metrics.size(); ++m) {
        for (std::size_t st = 0; st < s.strategies.size(); ++st) {
            for (std::size_t b = 0; b < s.budgets.size(); ++b) {
                // Every metric here is a share in [0, 1] (K / pairs too: each pair adds at
                // most 1), so its interval is clipped to [0, 1].
                const results::Summary sum = results::summarize_share(s.samples[m][st][b], 0.99);
                rows.push_back({s.strategies[st], std::to_string(s.budgets[b]), s.metrics[m],
                                std::to_string(sum.n), fmt::format("{:.6g}", sum.mean),
                                fmt::format("{:.6g}", sum.low), fmt::format("{:.6g}", sum.high)});
            }
        }
    }
    out.table("curves", {"strategy", "budget", "metric", "n", "mean", "low", "high"},
              std::move(rows));
}

bool write_privacy(const results::Store& store, results::ReportOutput& out) {
    const std::vector<std::string> strategies = store.require_list("strategies");
    std::vector<std::map<std::int64_t, std::int64_t>> hist(strategies.size());
    bool any = false;
    const results::TableSchema& table = *store.info().table("privacy");
    const auto strategy = table.column("strategy"), cost_column = table.column("cost"),
               dialogues = table.column("dialogues");
    store.for_each_row("privacy", [&](const results::RowView& r) {
        hist.at(static_cast<std::size_t>(r[strategy]))[r[cost_column]] += r[dialogues];
        any = true;
    });
    std::vector<std::vector<std::string>> rows;
    for (std::size_t s = 0; s < strategies.size(); ++s) {
        std::int64_t total = 0;
        for (const auto& [cost, n] : hist[s]) {
            total += n;
        }
        std::int64_t running = 0;
        for (const auto& [cost, n] : hist[s]) {
            running += n;
            rows.push_back(
                {strategies[s], std::to_string(cost), std::to_string(n),
                 fmt::format("{:.6g}", static_cast<double>(running) / static_cast<double>(total))});
        }
    }
    out.table("privacy", {"strategy", "cost", "dialogues", "cdf"}, std::move(rows));
    return any;
}

std::string mean_cell(const results::Summary& sum) {
    if (sum.n < 2) {
        return fmt::format("{:.4f}", sum.mean);
    }
    // An interval clipped at 0 or 1 (results::summarize_share) is no longer symmetric: give it.
    if (std::abs((sum.mean - sum.low) - (sum.high - sum.mean)) > 1e-12) {
        return fmt::format("{:.4f} [{:.4f}, {:.4f}]", sum.mean, sum.low, sum.high);
    }
    return fmt::format("{:.4f} ± {:.4f}", sum.mean, sum.half_width());
}

std::string interval_caption(std::size_t trials) {
    return trials < 2 ? "One trial: its rates, without confidence intervals (repeat the study "
                        "with `--trials N` for them)."
                      : fmt::format("Mean over {} trials ± 99% confidence half-width.", trials);
}

std::string budget_table(const BudgetSamples& s, const std::string& metric,
                         const std::vector<std::int64_t>& budgets) {
    std::vector<std::size_t> cols;
    std::string head = "| strategy |", rule = "|---|";
    for (std::int64_t b : budgets) {
        const std::size_t i = s.budget_index(b);
        if (i < s.budgets.size()) {
            cols.push_back(i);
            head += fmt::format(" g = {} |", budget_label(b));
            rule += "---|";
        }
    }
    std::string out = head + "\n" + rule + "\n";
    for (std::size_t st = 0; st < s.strategies.size(); ++st) {
        out += "| " + s.strategies[st] + " |";
        for (std::size_t i : cols) {
            const results::Summary sum = results::summarize_share(s.at(metric, st, i), 0.99);
            out += fmt::format(" {} |", mean_cell(sum));
        }
        out += "\n";
    }
    return out;
}

std::string welch_table(const BudgetSamples& s, const std::string& metric,
                        const std::string& reference, const std::vector<std::int64_t>& budgets) {
    const auto ref = static_cast<std::size_t>(
        std::find(s.strategies.begin(), s.strategies.end(), reference) - s.strategies.begin());
    if (ref >= s.strategies.size() || s.strategies.size() < 2) {
        return "";
    }
    if (s.trial_count() < 2) {
        return fmt::format("Welch's t-test of {} against the others ({}) needs at least two trials "
                           "(this study has {}; run it with `--trials N`).\n",
                           reference, metric, s.trial_count());
    }
    std::string out =
        fmt::format("Welch's t-test, {} vs each strategy ({}): t, p\n\n| vs |", reference, metric);
    std::string rule = "|---|";
    std::vector<std::size_t> cols;
    for (std::int64_t b : budgets) {
        const std::size_t i = s.budget_index(b);
        if (i < s.budgets.size()) {
            cols.push_back(i);
            out += fmt::format(" g = {} |", budget_label(b));
            rule += "---|";
        }
    }
    out += "\n" + rule + "\n";
    for (std::size_t st = 0; st < s.strategies.size(); ++st) {
        if (st == ref) {
            continue;
        }
        out += "| " + s.strategies[st] + " |";
        for (std::size_t i : cols) {
            const results::Welch w = results::welch_test(s.at(metric, ref, i), s.at(metric, st, i));
            out += fmt::format(" t = {:.2f}, p = {:.2g} |", w.t, w.p);
        }
        out += "\n";
    }
    return out;
}

std::string run_section(const results::Store& store) {
    std::string out = "## Run\n\n";
    for (const results::Param& p : store.info().params) {
        out += fmt::format("- `{}` = {}\n", p.name, base::markdown_text(p.value));
    }
    out += fmt::format("- units in the store: {}\n", store.done_units().size());
    for (const char* fact : {"culture", "last_run", "last_run_phases"}) {
        if (auto v = store.fact(fact)) {
            out += fmt::format("- {}: {}\n", fact, base::markdown_text(*v)); // a path: user text
        }
    }
    out += fmt::format("- content digest: `{:016x}`\n", store.content_digest());
    return out;
}

} // namespace culture::study
