// `culture report` of a random study: the paper's figure "local_global" (subjective local loss
// l_SL and objective global loss K / pairs against the budget, 99% bands), the local objective
// loss l_OL, the privacy-cost ECDF of unrestricted dialogues, and summary.md.

#include "culture/results/export.h"
#include "culture/results/plot.h"
#include "culture/study/study.h"
#include "report_common.h"

#include <fmt/format.h>

namespace culture::study {

namespace {

const std::vector<std::int64_t> kShown = {5, 10, 20, 40, -1};

// Share of ordered pairs omega gives the proponent, and GT arcs per unordered pair.
std::pair<double, double> ground_truth(const results::Store& store) {
    double pairs = 0, pro = 0, arcs = 0;
    store.for_each_row("trials", [&](const results::RowView& r) {
        pairs += static_cast<double>(r["pairs"]);
        pro += static_cast<double>(r["gt_pro"]);
        arcs += static_cast<double>(r["gt_arcs"]);
    });
    return {pairs > 0 ? pro / pairs : 0, pairs > 0 ? arcs / (pairs / 2) : 0};
}

} // namespace

// Writes curves and privacy tables, draws the figures of `kind`, returns the markdown of the
// budget sections (shared with the culture report).
std::string report_budgets(const results::Store& store, results::ReportOutput& out,
                           const std::string& kind, std::vector<std::string> figures) {
    const BudgetSamples s = load_budget_samples(store);
    write_curves(s, out);
    const bool privacy = write_privacy(store, out);
    const bool budgets = s.budgets.size() > 1;
    if (!budgets) { // an --unrestricted study: only the unlimited-budget row
        figures.clear();
    }
    if (privacy) {
        figures.push_back("privacy_efficiency");
    }
    out.figures(kind, figures);

    const auto [gt_pro, gt_arcs] = ground_truth(store);
    std::string md;
    md += "## Figures\n\n";
    for (const std::string& f : figures) {
        md += fmt::format("![{}]({}.png)\n\n", f, f);
    }
    md += fmt::format("Ground truth: omega gives the proponent {:.4f} of the ordered pairs; the "
                      "ground-truth precedence graph has {:.4f} arcs per pair of agents.\n\n",
                      gt_pro, gt_arcs);
    const std::vector<std::pair<std::string, std::string>> sections = {
        {"l_SL", "Subjective local loss l_SL (share of dialogues conceded for lack of budget)"},
        {"l_OL", "Objective local loss l_OL (share of dialogues whose winner differs from omega)"},
        {"global", fmt::format("Objective global loss: DAG dissimilarity K = c1 + {:.4g} c2 + "
                               "{:.4g} c3 between the precedence graphs of the strategy and of "
                               "GT, per pair of agents (the paper's right-hand curves)",
                               s.y1, s.y2)}};
    for (const auto& [metric, title] : sections) {
        md += fmt::format("## {}\n\n{}\n\n{}\n", title, interval_caption(s.trial_count()),
                          budget_table(s, metric, kShown));
        if (budgets) {
            md += welch_table(s, metric, "defensive", {5, 10, 20, 40}) + "\n";
        }
    }
    return md;
}

void report_random(const results::Store& store, results::ReportOutput& out) {
    store.expect_tables(study_tables(Kind::Random));
    std::string md = "# Random-culture fairness study\n\n";
    md += report_budgets(store, out, "random", {"local_global", "local_objective"});
    md += run_section(store);
    out.summary(md);
}

} // namespace culture::study
