// `culture report` of a tournament: for every proponent strategy x opponent strategy, the
// proponent's win rate, l_OL (winner differs from omega) and l_SL (conceded), means over trials
// with 99% intervals; heat maps and summary.md.

#include "culture/base/text.h"
#include "culture/results/export.h"
#include "culture/results/plot.h"
#include "culture/results/stats.h"
#include "culture/study/study.h"
#include "report_common.h"

#include <algorithm>
#include <cstring>
#include <fmt/format.h>

namespace culture::study {

namespace {

// Means of one metric: [pro][opp].
using Means = std::vector<std::vector<double>>;

std::string range_text(double lo, double hi) {
    return lo == hi ? fmt::format("{:.2f}", lo) : fmt::format("{:.2f}-{:.2f}", lo, hi);
}

// The one-line takeaway: the opponent's best reply to each proponent strategy (the column with
// the lowest proponent win rate in that row), and the opponent strategies that keep the
// subjective loss lowest and highest (mean down their column), with their ranges.
std::string takeaway(const std::vector<std::string>& strategies, const Means& wins,
                     const Means& l_sl) {
    const std::size_t n = strategies.size();
    std::vector<std::size_t> best(n, 0);
    for (std::size_t p = 0; p < n; ++p) {
        for (std::size_t o = 1; o < n; ++o) {
            best[p] = wins[p][o] < wins[p][best[p]] ? o : best[p];
        }
    }
    // The lowest and highest value of column o of `m`.
    const auto column_range = [&](const Means& m, std::size_t o) {
        double lo = 1, hi = 0;
        for (std::size_t p = 0; p < n; ++p) {
            lo = std::min(lo, m[p][o]);
            hi = std::max(hi, m[p][o]);
        }
        return range_text(lo, hi);
    };
    std::string out;
    if (std::all_of(best.begin(), best.end(), [&](std::size_t b) { return b == best[0]; })) {
        out = fmt::format("{} is the opponent's best reply to every proponent strategy (the "
                          "proponent wins {} against it)",
                          strategies[best[0]], column_range(wins, best[0]));
    } else {
        out = "The opponent's best reply is ";
        for (std::size_t p = 0; p < n; ++p) {
            out += fmt::format("{}{} to {} ({:.2f})", p == 0 ? "" : (p + 1 == n ? " and " : ", "),
                               strategies[best[p]], strategies[p], wins[p][best[p]]);
        }
    }
    std::vector<double> column(n, 0);
    for (std::size_t o = 0; o < n; ++o) {
        for (std::size_t p = 0; p < n; ++p) {
            column[o] += l_sl[p][o];
        }
    }
    const auto fairest =
        static_cast<std::size_t>(std::min_element(column.begin(), column.end()) - column.begin());
    const auto worst =
        static_cast<std::size_t>(std::max_element(column.begin(), column.end()) - column.begin());
    // "an offensive one", "an assured opponent": strategy names are lower-case English words.
    auto a = [](const std::string& word) {
        return std::string(!word.empty() && std::strchr("aeiou", word[0]) != nullptr ? "an "
                                                                                     : "a ") +
               word;
    };
    return out + fmt::format("; the subjective loss l_SL is lowest facing {} opponent ({}) and "
                             "highest facing {} one ({}).",
                             a(strategies[fairest]), column_range(l_sl, fairest),
                             a(strategies[worst]), column_range(l_sl, worst));
}

} // namespace

void report_tournament(const results::Store& store, results::ReportOutput& out) {
    store.expect_tables(study_tables(Kind::Tournament));
    const std::vector<std::string> strategies = store.require_list("strategies");
    const std::size_t n = strategies.size();
    const char* metrics[] = {"pro_wins", "l_OL", "l_SL"};
    // samples[metric][pro][opp] = the trials' rates, summarised as they are read.
    std::vector<std::vector<std::vector<results::Sample>>> samples(
        3, std::vector<std::vector<results::Sample>>(n, std::vector<results::Sample>(n)));
    const results::TableSchema& table = *store.info().table("matches");
    const auto pro = table.column("pro"), opp = table.column("opp"),
               dialogues = table.column("dialogues"), pro_wins = table.column("pro_wins"),
               wrong = table.column("wrong"), conceded = table.column("conceded");
    store.for_each_row("matches", [&](const results::RowView& r) {
        const auto d = static_cast<double>(r[dialogues]);
        // The store checked both indices against `strategies`.
        const auto p = static_cast<std::size_t>(r[pro]), o = static_cast<std::size_t>(r[opp]);
        if (d > 0) {
            samples[0][p][o].add(static_cast<double>(r[pro_wins]) / d);
            samples[1][p][o].add(static_cast<double>(r[wrong]) / d);
            samples[2][p][o].add(static_cast<double>(r[conceded]) / d);
        }
    });
    std::vector<std::vector<std::string>> rows;
    std::string md =
        fmt::format("# Strategy tournament on {}\n\nBudgets: proponent {}, opponent "
                    "{}. Rows: the proponent's strategy; columns: the opponent's. {}\n\n",
                    base::markdown_text(store.fact("culture").value_or("(unrecorded culture)")),
                    store.require("budget_pro").value, store.require("budget_opp").value,
                    interval_caption(n > 0 ? samples[0][0][0].n() : 0));
    // The means of every cell first: the takeaway leads, above the figure and in it.
    std::vector<Means> means(3, Means(n, std::vector<double>(n, 0)));
    for (std::size_t m = 0; m < 3; ++m) {
        for (std::size_t p = 0; p < n; ++p) {
            for (std::size_t o = 0; o < n; ++o) {
                means[m][p][o] = results::summarize_share(samples[m][p][o], 0.99).mean;
            }
        }
    }
    const std::string line = n > 0 ? takeaway(strategies, means[0], means[2]) : "";
    out.data_text("takeaway.txt", line + "\n");
    md += "**" + line + "**\n\n![tournament](tournament.png)\n\n";
    md += "Each panel's colours span its own values. Boxed: in each row, the opponent's best "
          "reply to that proponent strategy (the lowest proponent win rate; in the loss panels, "
          "the lowest loss).\n\n";
    const char* titles[] = {"Proponent win rate", "Objective local loss l_OL",
                            "Subjective local loss l_SL"};
    for (std::size_t m = 0; m < 3; ++m) {
        md += fmt::format("## {}\n\n| pro \\ opp |", titles[m]);
        for (const std::string& s : strategies) {
            md += " " + s + " |";
        }
        md += "\n|---|";
        for (std::size_t k = 0; k < n; ++k) {
            md += "---|";
        }
        md += "\n";
        for (std::size_t p = 0; p < n; ++p) {
            md += "| " + strategies[p] + " |";
            for (std::size_t o = 0; o < n; ++o) {
                // Win rates, l_OL and l_SL are shares: intervals clipped to [0, 1].
                const results::Summary sum = results::summarize_share(samples[m][p][o], 0.99);
                md += fmt::format(" {} |", mean_cell(sum));
                rows.push_back({metrics[m], strategies[p], strategies[o], std::to_string(sum.n),
                                fmt::format("{:.6g}", sum.mean), fmt::format("{:.6g}", sum.low),
                                fmt::format("{:.6g}", sum.high)});
            }
            md += "\n";
        }
        md += "\n";
    }
    out.table("matrix", {"metric", "pro", "opp", "n", "mean", "low", "high"}, std::move(rows));
    out.figures("tournament", {"tournament"});
    md += run_section(store);
    out.summary(md);
}

} // namespace culture::study
