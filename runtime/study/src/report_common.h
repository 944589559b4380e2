#pragma once
// What the reports of the random and culture kinds share: the per-trial rates of the `budgets`
// table (one sample per trial for every strategy, budget and metric), their summaries with 99%
// intervals, Welch tests between strategies, the privacy-cost ECDF, markdown tables.

#include "culture/results/report.h"
#include "culture/results/stats.h"
#include "culture/results/store.h"
#include "culture/study/options.h"

#include <filesystem>
#include <string>
#include <vector>

namespace culture::study {

// Per-trial rates of the `budgets` table, summarised as they are read (results::Sample), so a
// report's memory grows with its cells (strategies x budgets, at most kMaxReportCells: a larger
// grid is refused), not with the trials.
struct BudgetSamples {
    std::vector<std::string> strategies;
    std::vector<std::int64_t> budgets; // ascending; -1 (unlimited) last
    std::vector<std::string> metrics;  // l_SL, l_OL, global, pro_wins, flips, differs_unlimited
    // samples[metric][strategy][budget index] = the rates of the trials
    std::vector<std::vector<std::vector<results::Sample>>> samples;
    double y1 = 2.0 / 3, y2 = 1.0 / 3;

    std::size_t metric(const std::string& name) const;
    std::size_t budget_index(std::int64_t budget) const; // budgets.size() if absent
    const results::Sample& at(const std::string& metric, std::size_t strategy,
                              std::size_t budget) const;
    // The number of trials behind each rate (the same for every cell of a study).
    std::size_t trial_count() const;
};

// Refuses (StoreError) a store whose grid exceeds the limits a study is given up front.
BudgetSamples load_budget_samples(const results::Store& store);
// Refuses (StoreError, naming the store and the figure) a report of more than `limit` `what`s
// (kMaxReportCells cells, kMaxAuditCells audit rows): `grid` says how they are made ("4
// strategies x at least 2501 budgets").
void check_report_size(const results::Store& store, const char* what, std::size_t count,
                       std::int64_t limit, const std::string& grid);

// curves.csv: strategy, budget, metric, n, mean, low, high (99% t intervals).
void write_curves(const BudgetSamples& s, results::ReportOutput& out);
// privacy.csv: strategy, cost, dialogues, cdf (share of dialogues needing at most `cost`).
// Returns false if the store has no privacy rows.
bool write_privacy(const results::Store& store, results::ReportOutput& out);

// A markdown cell: "mean ± 99% half-width", or the mean alone for one trial (no spread to
// estimate: an interval of width 0 would claim certainty).
std::string mean_cell(const results::Summary& sum);
// The sentence under a table of mean_cell()s.
std::string interval_caption(std::size_t trials);

// A markdown table: rows = strategies, columns = the given budgets (those present), cells
// "mean ± half-width" of `metric` (the mean alone when there is one trial).
std::string budget_table(const BudgetSamples& s, const std::string& metric,
                         const std::vector<std::int64_t>& budgets);
// Welch's t-test of `reference` against each other strategy at the given budgets.
std::string welch_table(const BudgetSamples& s, const std::string& metric,
                        const std::string& reference, const std::vector<std::int64_t>& budgets);
// The run's parameters and facts as a markdown list.
std::string run_section(const results::Store& store);

std::string budget_label(std::int64_t budget); // "unlimited" for -1

} // namespace culture::study

namespace culture::study {
// The budget sections of the random and culture reports: curves.csv, privacy.csv, the figures
// (`figures` plus the privacy ECDF when there is one) and their markdown.
std::string report_budgets(const results::Store& store, results::ReportOutput& out,
                           const std::string& kind, std::vector<std::string> figures);
} // namespace culture::study
