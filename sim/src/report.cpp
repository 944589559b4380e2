// `culture report` for the boat study: tables under data/, figures by
// runtime/results/plots/kinds/sim.py, summary.md with means, 99% confidence intervals and paired
// tests (every strategy runs on the same trials: the same boats, starts and goals, so a boat of
// a trial under one strategy is paired with itself under another: paired t and Wilcoxon).
#include "culture/sim/report.h"

#include "culture/base/text.h"
#include "culture/results/export.h"
#include "culture/results/plot.h"
#include "culture/results/stats.h"
#include "culture/sim/encounter.h"
#include "culture/sim/scenario.h"
#include "culture/sim/study.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <map>
#include <stdexcept>

namespace culture::sim {

namespace {

struct Metric {
    const char* name;   // as in the CSV and the figure
    const char* label;  // for people
    const char* column; // of the `boat` table
};

constexpr std::array<Metric, 6> kMetrics{{
    {"lat_accel", "area under abs. lateral acceleration (m/s)", "lat_accel_area"},
    {"yaw_rate", "area under abs. yaw rate (rad)", "yaw_rate_area"},
    {"lat_jerk", "area under abs. lateral jerk (m/s^2)", "lat_jerk_area"},
    {"objective_unfairness", "objective unfairness, Frechet(N, O) (m)", "objective_unfairness"},
    {"subjective_unfairness", "subjective unfairness, Frechet(N, S) (m)", "subjective_unfairness"},
    {"subjectivity_gap", "subjectivity gap, Frechet(S, O) (m)", "subjectivity_gap"},
}};

// A fixed-point value of `column` in its SI unit.
double si(const results::RowView& row, const results::TableSchema& table, results::ColumnId c) {
    return static_cast<double>(row[c]) / std::pow(10.0, table.at(c.position).decimals);
}

std::string stars(double p) {
    return p < 0.001 ? "***" : p < 0.01 ? "**" : p < 0.05 ? "*" : "n.s.";
}

std::string number(double v) {
    return fmt::format("{:.6g}", v);
}

// A minimum separation in metres, "-" when there was none (no two boats in the water together).
std::string separation_cell(double metres) {
    return std::isfinite(metres) ? fmt::format("{:.1f}", metres) : "-";
}

// `v` to `digits` significant digits, never in exponent form: a half-width of 104.3 is "100", not
// "1e+02" ({:.2g}), and a mean of 12345.6 to four digits "12350".
std::string significant(double v, int digits) {
    if (v == 0.0 || !std::isfinite(v)) {
        return fmt::format("{}", v);
    }
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(v))));
    const int decimals = digits - 1 - exponent;
    if (decimals > 0) { // as {:g}: no trailing zeros ("0.55", not "0.5500")
        std::string out = fmt::format("{:.{}f}", v, decimals);
        out.erase(out.find_last_not_of('0') + 1);
        if (out.back() == '.') {
            out.pop_back();
        }
        return out;
    }
    if (decimals == 0) {
        return fmt::format("{:.0f}", v);
    }
    const double unit = std::pow(10.0, -decimals);
    return fmt::format("{:.0f}", std::round(v / unit) * unit);
}

// The culture's name, and "boat: head-on parade" (the culture's and the scenario's): the titles of
// every figure and of summary.md.
std::string culture_name(const results::Store& store) {
    return store.fact("culture_name").value_or(store.fact("culture").value_or("the culture"));
}
std::string study_title(const results::Store& store) {
    return culture_name(store) + ": " + store.fact("scenario_title").value_or("head-on parade");
}

// The Nominal run's pairs by encounter type (encounter.h), per strategy, and the obstacle hits
// per run: a section of summary.md and data/encounters.csv.
std::string encounter_section(const results::Store& store,
                              const std::vector<std::string>& strategies,
                              results::ReportOutput& out) {
    const results::TableSchema& trial = *store.info().table("trial");
    struct Tally {
        std::int64_t pairs = 0, collisions = 0, agrees = 0;
        double min_separation = INFINITY;
    };
    std::vector<std::array<Tally, kEncounters.size()>> tallies(strategies.size());
    std::vector<std::array<std::int64_t, 3>> hits(strategies.size());
    store.for_each_row("trial", [&](const results::RowView& row) {
        const auto s = static_cast<std::size_t>(row["strategy"]);
        for (std::size_t e = 0; e < kEncounters.size(); ++e) {
            std::string name(encounter_name(kEncounters[e]));
            std::replace(name.begin(), name.end(), '-', '_');
            Tally& t = tallies[s][e];
            t.pairs += row[name];
            t.collisions += row[name + "_collisions"];
            t.agrees += row[name + "_culture_agrees"];
            const auto separation = trial.column(name + "_min_separation");
            if (row[separation] >= 0) {
                t.min_separation = std::min(t.min_separation, si(row, trial, separation));
            }
        }
        for (std::size_t k = 0; k < kRunKinds.size(); ++k) {
            hits[s][k] += row[std::string(run_kind_name(kRunKinds[k])) + "_obstacle_hits"];
        }
    });
    std::string md = "\nEncounters of the Nominal runs by type (COLREGs sectors, classified once "
                     "the pair within r_max is at risk of collision; `clear`: pairs that met but "
                     "never were; `right of way as COLREGs`: the dialogue's winner is "
                     "the COLREGs stand-on vessel), and obstacle hits:\n\n| strategy | encounter "
                     "| pairs | collisions | min separation (m) | right of way as COLREGs |\n"
                     "|---|---|---|---|---|---|\n";
    std::vector<std::vector<std::string>> rows;
    for (std::size_t s = 0; s < strategies.size(); ++s) {
        for (std::size_t e = 0; e < kEncounters.size(); ++e) {
            const Tally& t = tallies[s][e];
            const bool both = !has_stand_on(kEncounters[e]); // both or neither give way
            const std::string separation = separation_cell(t.min_separation);
            const std::string agrees = both || t.pairs == 0
                                           ? "-"
                                           : fmt::format("{} ({:.0f}%)", t.agrees,
                                                         100.0 * static_cast<double>(t.agrees) /
                                                             static_cast<double>(t.pairs));
            md += fmt::format("| {} | {} | {} | {} | {} | {} |\n", strategies[s],
                              encounter_name(kEncounters[e]), t.pairs, t.collisions, separation,
                              agrees);
            rows.push_back({strategies[s], std::string(encounter_name(kEncounters[e])),
                            std::to_string(t.pairs), std::to_string(t.collisions), separation,
                            both ? "" : std::to_string(t.agrees)});
        }
    }
    out.table("encounters",
              {"strategy", "encounter", "pairs", "collisions", "min_separation", "culture_agrees"},
              std::move(rows));
    md += "\nObstacle hits N/S/O:";
    for (std::size_t s = 0; s < strategies.size(); ++s) {
        md += fmt::format("{} {} {}/{}/{}", s == 0 ? "" : ";", strategies[s], hits[s][0],
                          hits[s][1], hits[s][2]);
    }
    return md + ".\n";
}

} // namespace

void render_report(const results::Store& store, results::ReportOutput& out) {
    store.expect_tables(study_tables());
    const std::vector<std::string> strategies = store.require_list("strategies");
    const double budget = store.require_number("budget");
    if (budget != std::floor(budget) || budget < 0 || budget > 1e9) {
        throw results::StoreError(fmt::format("{}: parameter `budget` = {} is not a budget",
                                              store.path().string(), budget));
    }
    const auto two_g = 2 * static_cast<std::int64_t>(budget);

    // values[metric][strategy]: one value per boat and trial; paired[metric][strategy] the same
    // by (trial, boat), for the paired tests.
    std::vector<std::vector<std::vector<double>>> values(
        kMetrics.size(), std::vector<std::vector<double>>(strategies.size()));
    using TrialBoat = std::pair<std::int64_t, std::int64_t>;
    std::vector<std::vector<std::map<TrialBoat, double>>> paired(
        kMetrics.size(), std::vector<std::map<TrialBoat, double>>(strategies.size()));
    std::vector<std::vector<std::string>> long_rows;
    // Trial 0: per strategy and boat, N-O + N-S, to pick the boat of the trajectory figure.
    std::map<std::pair<std::int64_t, std::int64_t>, double> trial0;
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> trial0_unit;
    const results::TableSchema& boat = *store.info().table("boat");
    std::array<results::ColumnId, kMetrics.size()> metric_columns{};
    for (std::size_t m = 0; m < kMetrics.size(); ++m) {
        metric_columns[m] = boat.column(kMetrics[m].column);
    }
    const auto objective = boat.column("objective_unfairness"),
               subjective = boat.column("subjective_unfairness");
    store.for_each_row("boat", [&](const results::RowView& row) {
        const auto s = static_cast<std::size_t>(row["strategy"]); // checked by the store
        for (std::size_t m = 0; m < kMetrics.size(); ++m) {
            const double v = si(row, boat, metric_columns[m]);
            values[m][s].push_back(v);
            paired[m][s][{row["trial"], row["boat"]}] = v;
            long_rows.push_back({strategies[s], kMetrics[m].name, number(v)});
        }
        if (row["trial"] == 0) {
            trial0[{row["strategy"], row["boat"]}] =
                static_cast<double>(row[objective] + row[subjective]);
            trial0_unit[{row["strategy"], row["boat"]}] = row["unit"];
        }
    });
    out.table("boat_metrics", {"strategy", "metric", "value"}, std::move(long_rows));

    std::vector<std::vector<std::string>> summary_rows, test_rows;
    out.table("study", {"title", "culture"}, {{study_title(store), culture_name(store)}});
    // A shard's store, or an interrupted run's, holds fewer trials than the study has: say so
    // where the study's size is stated, so that a part is not read as the whole.
    const auto trials = static_cast<std::size_t>(store.require_number("trials"));
    std::size_t stored = 0;        // (strategy, trial) units: a trial row each, whatever its boats
    std::int64_t not_departed = 0; // boats x trials x strategies without a boat row (trial.h)
    store.for_each_row("trial", [&](const results::RowView& row) {
        ++stored;
        not_departed += row["not_departed"];
    });
    const std::string partial =
        stored < trials * strategies.size()
            ? fmt::format(" ({} of the {} trials x strategies in this store: a shard or an "
                          "unfinished run; `culture merge` the shards or `--resume`)",
                          stored, trials * strategies.size())
            : "";
    std::string md = fmt::format(
        "# {} ({}, {}): {} trials per strategy{}, budget g = {} per boat (2g = {}), seed {}\n\n"
        "Per boat (n = boats x trials per strategy{}): mean with its 99% confidence interval. "
        "Lower is better.\n\n| metric | {} |\n|---|{}\n",
        base::markdown_text(study_title(store)),
        base::markdown_text(store.fact("culture").value_or("the culture")),
        base::markdown_text(store.fact("scenario").value_or("parade.toml")),
        store.require("trials").value, partial, store.require("budget").value, two_g,
        store.require("seed").value,
        not_departed == 0
            ? std::string()
            : fmt::format(", less {} (boat, trial, strategy) of boats that never departed "
                          "before the step limit: no metrics, left out of the means and the tests",
                          not_departed),
        results::join(strategies, " | "), [&] {
            std::string line;
            for (std::size_t s = 0; s < strategies.size(); ++s) {
                line += "---|";
            }
            return line;
        }());
    for (std::size_t m = 0; m < kMetrics.size(); ++m) {
        md += fmt::format("| {} |", kMetrics[m].label);
        for (std::size_t s = 0; s < strategies.size(); ++s) {
            const results::Summary sum = results::summarize(values[m][s], 0.99);
            summary_rows.push_back({kMetrics[m].name, strategies[s], std::to_string(sum.n),
                                    number(sum.mean), number(sum.low), number(sum.high)});
            md += fmt::format(" {} ± {} |", significant(sum.mean, 4),
                              significant(sum.half_width(), 2));
        }
        md += "\n";
    }
    md += "\nPaired tests, two-sided, per boat and trial (the trials are paired: every strategy "
          "sails the same boats, starts and goals): the paired t-test and Wilcoxon's signed-rank "
          "test; the lower mean named (`equal` where the means are), stars by the t-test.\n\n| "
          "metric | pair | lower | pairs | "
          "p (paired t) | p (Wilcoxon) | |\n|---|---|---|---|---|---|---|\n";
    for (std::size_t m = 0; m < kMetrics.size(); ++m) {
        for (std::size_t a = 0; a < strategies.size(); ++a) {
            for (std::size_t b = a + 1; b < strategies.size(); ++b) {
                std::vector<double> xa, xb; // the (trial, boat) units both strategies have
                for (const auto& [unit, v] : paired[m][a]) {
                    if (auto other = paired[m][b].find(unit); other != paired[m][b].end()) {
                        xa.push_back(v);
                        xb.push_back(other->second);
                    }
                }
                const results::Paired t = results::paired_test(xa, xb);
                const double ma = results::summarize(values[m][a]).mean;
                const double mb = results::summarize(values[m][b]).mean;
                test_rows.push_back({kMetrics[m].name, strategies[a], strategies[b], number(ma),
                                     number(mb), std::to_string(t.n), number(t.t), number(t.p_t),
                                     number(t.w_plus), number(t.p_wilcoxon)});
                md += fmt::format("| {} | {} vs {} | {} | {} | {:.2g} | {:.2g} | {} |\n",
                                  kMetrics[m].name, strategies[a], strategies[b],
                                  ma < mb ? strategies[a] : (mb < ma ? strategies[b] : "equal"),
                                  t.n, t.p_t, t.p_wilcoxon, stars(t.p_t));
            }
        }
    }
    out.table("summary", {"metric", "strategy", "n", "mean", "low", "high"},
              std::move(summary_rows));
    out.table("paired_tests",
              {"metric", "a", "b", "mean_a", "mean_b", "pairs", "t", "p", "w_plus", "p_wilcoxon"},
              std::move(test_rows));

    // Trial outcomes: step limits, collisions, dialogues, per run (Nominal, Subjective,
    // Objective).
    static constexpr const char* kRunNames[] = {"Nominal", "Subjective", "Objective"};
    static constexpr const char* kRunPrefix[] = {"nominal", "subjective", "objective"};
    const results::TableSchema& trial_table = *store.info().table("trial");
    struct RunColumns {
        results::ColumnId steps, limit, arrived, collisions;
    };
    std::array<RunColumns, 3> run_columns{};
    for (std::size_t k = 0; k < 3; ++k) {
        const std::string p = kRunPrefix[k];
        run_columns[k] = {trial_table.column(p + "_steps"), trial_table.column(p + "_step_limit"),
                          trial_table.column(p + "_arrived"),
                          trial_table.column(p + "_collisions")};
    }
    const auto nominal_separation = trial_table.column("nominal_min_separation");
    struct Totals {
        std::int64_t trials = 0, dialogues = 0, conceded = 0, unfair = 0;
        std::array<std::int64_t, 3> limit{}, collisions{}, steps{};
        double min_separation = INFINITY; // none: no two boats were ever in the water together
    };
    std::vector<Totals> totals(strategies.size());
    // Every run that ended at the step limit, by name: such a trial is reported, not hidden.
    std::vector<std::string> limited;
    std::vector<std::vector<std::string>> limited_rows;
    store.for_each_row("trial", [&](const results::RowView& row) {
        const auto s = static_cast<std::size_t>(row["strategy"]); // checked by the store
        Totals& t = totals[s];
        ++t.trials;
        for (std::size_t k = 0; k < 3; ++k) {
            const RunColumns& c = run_columns[k];
            t.steps[k] += row[c.steps];
            t.limit[k] += row[c.limit];
            t.collisions[k] += row[c.collisions];
            if (row[c.limit] != 0) {
                limited_rows.push_back({strategies[s], std::to_string(row["trial"]), kRunNames[k],
                                        std::to_string(row[c.arrived])});
                limited.push_back(fmt::format("{} trial {} ({} run: {} boat{} arrived)",
                                              strategies[s], row["trial"], kRunNames[k],
                                              row[c.arrived], row[c.arrived] == 1 ? "" : "s"));
            }
        }
        if (row[nominal_separation] >= 0) {
            t.min_separation = std::min(t.min_separation, si(row, trial_table, nominal_separation));
        }
        t.dialogues += row["dialogues"];
        t.conceded += row["conceded"];
        t.unfair += row["unfair_winner"];
    });
    auto percent = [](std::int64_t part, std::int64_t whole) {
        return 100.0 * static_cast<double>(part) /
               static_cast<double>(std::max<std::int64_t>(whole, 1));
    };
    std::vector<std::vector<std::string>> trial_rows;
    md += "\nTrials (N / S / O = Nominal / Subjective / Objective runs):\n\n| strategy | trials | "
          "dialogues | ended by concession | winner not omega's | step limit reached N/S/O | "
          "collisions N/S/O | min separation N (m) | mean steps N |\n|---|---|---|---|---|---|---|"
          "---|---|\n";
    for (std::size_t s = 0; s < strategies.size(); ++s) {
        const Totals& t = totals[s];
        trial_rows.push_back({strategies[s], std::to_string(t.trials), std::to_string(t.dialogues),
                              std::to_string(t.conceded), std::to_string(t.unfair),
                              std::to_string(t.limit[0]), std::to_string(t.limit[1]),
                              std::to_string(t.limit[2]), std::to_string(t.collisions[0]),
                              std::to_string(t.collisions[1]), std::to_string(t.collisions[2])});
        const std::string separation = separation_cell(t.min_separation);
        md += fmt::format("| {} | {} | {} | {} ({:.1f}%) | {} ({:.1f}%) | {}/{}/{} | {}/{}/{} | "
                          "{} | {:.0f} |\n",
                          strategies[s], t.trials, t.dialogues, t.conceded,
                          percent(t.conceded, t.dialogues), t.unfair,
                          percent(t.unfair, t.dialogues), t.limit[0], t.limit[1], t.limit[2],
                          t.collisions[0], t.collisions[1], t.collisions[2], separation,
                          static_cast<double>(t.steps[0]) /
                              static_cast<double>(std::max<std::int64_t>(t.trials, 1)));
    }
    // Named one by one, up to a screenful (data/step_limit.csv has them all).
    constexpr std::size_t kNamed = 20;
    const std::size_t limited_count = limited.size();
    if (limited_count > kNamed) {
        limited.resize(kNamed);
        limited.push_back(fmt::format("and {} more (data/step_limit.csv)", limited_count - kNamed));
    }
    md += limited.empty() ? "\nNo run reached the step limit.\n"
                          : fmt::format("\nRuns that reached the step limit ({}): {}.\n",
                                        limited_count, results::join(limited, "; "));
    out.table("step_limit", {"strategy", "trial", "run", "arrived"}, std::move(limited_rows));
    md += encounter_section(store, strategies, out);
    out.table("trials",
              {"strategy", "trials", "dialogues", "conceded", "unfair_winner", "step_limit_nominal",
               "step_limit_subjective", "step_limit_objective", "collisions_nominal",
               "collisions_subjective", "collisions_objective"},
              trial_rows);

    // The trajectory figure: trial 0 of min_cost (else the first strategy), the boat whose
    // Nominal path differs most from the others.
    std::int64_t pick_s = 0;
    for (std::size_t s = 0; s < strategies.size(); ++s) {
        if (strategies[s] == "min_cost") {
            pick_s = static_cast<std::int64_t>(s);
        }
    }
    std::int64_t pick_boat = 0;
    double best = -1;
    for (const auto& [key, v] : trial0) {
        if (key.first == pick_s && v > best) {
            best = v;
            pick_boat = key.second;
        }
    }
    std::vector<std::vector<std::string>> path_rows;
    const auto unit_it = trial0_unit.find({pick_s, pick_boat});
    if (unit_it != trial0_unit.end()) {
        static constexpr const char* kRuns[] = {"nominal", "subjective", "objective"};
        const results::TableSchema& path = *store.info().table("path");
        const auto x = path.column("x"), y = path.column("y");
        store.for_each_row("path", [&](const results::RowView& row) {
            if (row["unit"] == unit_it->second && row["boat"] == pick_boat) {
                const std::int64_t run = row["run"];
                if (run < 0 || run > 2) {
                    throw results::StoreError(
                        fmt::format("{}: table `path`, unit {}: run {} (runs are 0, 1, 2)",
                                    store.path().string(), row["unit"], run));
                }
                path_rows.push_back({kRuns[run], std::to_string(row["sample"]),
                                     number(si(row, path, x)), number(si(row, path, y))});
            }
        });
    }
    out.table("compare_path", {"run", "sample", "x", "y"}, std::move(path_rows));
    // The water and its obstacles under the paths: one row per vertex, in drawing order (a store
    // written before the fact scenario_water has none; the figure then draws the paths alone).
    std::vector<std::vector<std::string>> water_rows;
    if (const auto text = store.fact("scenario_water")) {
        Water water;
        try {
            water = water_from_text(*text);
        } catch (const std::invalid_argument& e) {
            throw results::StoreError(
                fmt::format("{}: the fact scenario_water: {}", store.path().string(), e.what()));
        }
        for (const Eigen::Vector2d& corner :
             {water.min, Eigen::Vector2d(water.max.x(), water.min.y()), water.max,
              Eigen::Vector2d(water.min.x(), water.max.y())}) {
            water_rows.push_back({"water", "0", "", number(corner.x()), number(corner.y())});
        }
        for (std::size_t k = 0; k < water.obstacles.size(); ++k) {
            const Polygon& o = water.obstacles[k];
            for (const Eigen::Vector2d& v : o.points) {
                water_rows.push_back(
                    {"obstacle", std::to_string(k), o.name, number(v.x()), number(v.y())});
            }
        }
    }
    out.table("water", {"shape", "index", "name", "x", "y"}, std::move(water_rows));
    out.table("compare_meta", {"strategy", "boat", "trial"},
              {{strategies[static_cast<std::size_t>(pick_s)], std::to_string(pick_boat), "0"}});

    // The privacy-efficiency ECDF: a histogram of z per strategy (columns: unit, cost,
    // strategy, dialogues), summarised in the markdown and drawn as the ECDF.
    std::vector<std::vector<std::string>> privacy_rows;
    std::vector<std::map<std::int64_t, std::int64_t>> histograms(strategies.size());
    store.for_each_row("privacy", [&](const results::RowView& row) {
        const auto s = static_cast<std::size_t>(row["strategy"]); // checked by the store
        privacy_rows.push_back(
            {strategies[s], std::to_string(row["cost"]), std::to_string(row["dialogues"])});
        histograms[s][row["cost"]] += row["dialogues"];
    });
    const bool privacy = !privacy_rows.empty();
    out.table("privacy", {"strategy", "cost", "dialogues"}, std::move(privacy_rows));
    if (privacy) {
        md += fmt::format(
            "\nPrivacy efficiency: {} unrestricted dialogues per strategy between random pairs of "
            "{} agents drawn from the population; z is the privacy cost both agents spent.\n\n"
            "| strategy | dialogues | mean z | median z | 90th percentile | z = 0 | z > 2g = {} "
            "|\n|---|---|---|---|---|---|---|\n",
            store.require("privacy_dialogues").value, store.require("privacy_agents").value, two_g);
        for (std::size_t s = 0; s < strategies.size(); ++s) {
            const auto& h = histograms[s];
            std::int64_t n = 0, above = 0;
            double sum = 0; // z x count may pass 2^63 in a crafted store: in floating point
            for (const auto& [z, count] : h) {
                n += count;
                sum += static_cast<double>(z) * static_cast<double>(count);
                above += z > two_g ? count : 0;
            }
            // The smallest z with at least share q of the dialogues at or below it.
            auto quantile = [&](double q) {
                std::int64_t seen = 0;
                for (const auto& [z, count] : h) {
                    seen += count;
                    if (static_cast<double>(seen) >= q * static_cast<double>(n)) {
                        return z;
                    }
                }
                return std::int64_t{0};
            };
            const auto zero = h.count(0) != 0 ? h.at(0) : 0;
            md += fmt::format("| {} | {} | {:.1f} | {} | {} | {:.1f}% | {:.2f}% |\n", strategies[s],
                              n, sum / static_cast<double>(std::max<std::int64_t>(n, 1)),
                              quantile(0.5), quantile(0.9), percent(zero, n), percent(above, n));
        }
    }

    std::vector<std::string> figures{"global-results", "compare-trajec"};
    if (privacy) {
        figures.push_back("privacy-efficiency");
    }
    out.figures(kStudyKind, figures);
    md += "\nFigures: `global-results` (per-boat metrics, paired t-test stars), `compare-trajec` "
          "(one "
          "boat's Nominal, Subjective and Objective paths)";
    md += !privacy ? ".\n"
                   : ", `privacy-efficiency` (privacy cost of unrestricted "
                     "dialogues, ECDF per strategy).\n";
    for (const char* fact : {"seconds_wall", "seconds_physics", "seconds_dialogues",
                             "seconds_frechet", "seconds_privacy", "threads"}) {
        if (auto v = store.fact(fact)) {
            md += fmt::format("{}{} {}", fact == std::string("seconds_wall") ? "\nRun: " : ", ",
                              fact, *v);
        }
    }
    md += "\n";
    out.summary(md);
}

} // namespace culture::sim
