// `culture report` of a culture study: the budget curves of the random report, plus the audit a
// culture author wants. summary.md leads with a headline per strategy: the argument that was
// most often a reason the loser of a conceded dialogue could not afford, as a share of ALL the
// dialogues at that budget (a share of the conceded ones overstates arguments that matter only
// where almost nothing is conceded), the budget from which the loss stays under 1%, and what
// cutting that argument's cost does, measured by a replay (cost_cut.h), never guessed. Then
// the arguments ranked by that share, with how often each decided a dialogue (the unanswered
// last move), the figures and the outcome flips.

#include "cost_cut.h"
#include "culture/base/text.h"
#include "culture/results/export.h"
#include "culture/results/plot.h"
#include "culture/study/study.h"
#include "report_common.h"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <optional>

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
        // A name is repeated on every audit.csv row of its argument: clipped (base::clip_text).
        out.push_back({base::clip_text(line.substr(0, t1)), line.substr(t1 + 1, t2 - t1 - 1),
                       line.substr(t2 + 1)});
        if (end == std::string::npos) {
            break;
        }
        start = end + 1;
    }
    return out;
}

// "cost 7", or "cost 4 / 7 (hypothesis / fact)" when the forms differ.
std::string cost_text(const std::string& hypothesis, const std::string& fact) {
    return hypothesis == fact ? "cost " + fact
                              : fmt::format("cost {} / {} (hypothesis / fact)", hypothesis, fact);
}

// A share of dialogues as the report prints it (the test recomputes it the same way).
std::string percent(std::int64_t part, std::int64_t whole) {
    return fmt::format("{:.1f}%", whole > 0 ? 100.0 * double(part) / double(whole) : 0.0);
}

double share(std::int64_t part, std::int64_t whole) {
    return whole > 0 ? double(part) / double(whole) : 0.0;
}

// The audit summed over trials. Budget index i is s.budgets[i] (finite ascending, then -1).
struct Audit {
    std::vector<std::int64_t> budgets;
    std::vector<std::vector<std::int64_t>> dialogues, conceded;                // [strategy][budget]
    std::vector<std::vector<std::vector<std::int64_t>>> unaffordable, decided; // [..][arg]
};

Audit load_audit(const results::Store& store, const BudgetSamples& s, std::size_t arguments) {
    Audit a;
    a.budgets = s.budgets;
    const std::size_t nb = s.budgets.size(), ns = s.strategies.size();
    a.dialogues.assign(ns, std::vector<std::int64_t>(nb, 0));
    a.conceded = a.dialogues;
    a.unaffordable.assign(
        ns, std::vector<std::vector<std::int64_t>>(nb, std::vector<std::int64_t>(arguments, 0)));
    a.decided = a.unaffordable;
    store.for_each_row("budgets", [&](const results::RowView& r) {
        const auto st = static_cast<std::size_t>(r["strategy"]); // checked by the store
        const std::size_t b = s.budget_index(r["budget"]);
        a.dialogues[st][b] += r["dialogues"];
        a.conceded[st][b] += r["conceded"];
    });
    store.for_each_row("audit", [&](const results::RowView& r) {
        const auto arg = static_cast<std::size_t>(r["argument"]);
        const std::size_t b = s.budget_index(r["budget"]);
        if (arg >= arguments || b >= nb) {
            throw results::StoreError(fmt::format(
                "{}: table `audit`, unit {}: argument {} at budget {}, but the culture has {} "
                "arguments and the budgets table no such budget (a damaged store)",
                store.path().string(), r["trial"], r["argument"], r["budget"], arguments));
        }
        const auto st = static_cast<std::size_t>(r["strategy"]);
        a.unaffordable[st][b][arg] += r["unaffordable"];
        a.decided[st][b][arg] += r["decided"];
    });
    return a;
}

// The smallest studied budget from which every larger finite budget concedes under 1% of its
// dialogues; nullopt when the largest one still concedes 1% or more.
std::optional<std::int64_t> loss_under_1pct_from(const std::vector<std::int64_t>& budgets,
                                                 const std::vector<std::int64_t>& conceded,
                                                 const std::vector<std::int64_t>& dialogues) {
    std::optional<std::int64_t> from;
    for (std::size_t b = budgets.size(); b-- > 0;) {
        if (budgets[b] < 0) {
            continue;
        }
        if (share(conceded[b], dialogues[b]) >= 0.01) {
            break;
        }
        from = budgets[b];
    }
    return from;
}

// "g = 11", or what the loss does when no budget starts a run under 1% (loss_under_1pct_from).
std::string from_text(const std::optional<std::int64_t>& from,
                      const std::vector<std::int64_t>& budgets) {
    if (!from) {
        return "no budget studied";
    }
    return *from == budgets.front() ? "every budget studied" : fmt::format("g = {}", *from);
}

// What a measured number was before the cut: "(instead of 27.4%)", or "(unchanged)" when the
// text is the same ("58.3% (instead of 58.3%)" reads as if something had moved).
std::string versus(const std::string& after, const std::string& before) {
    return after == before ? std::string("(unchanged)") : fmt::format("(instead of {})", before);
}

// How often argument `arg` was an unaffordable reason, as a share of ALL dialogues: over the
// finite budgets together (the ranking: each budget counts its dialogues once) and at the
// budget where it is largest (the first such budget).
struct Reason {
    std::int64_t unaffordable = 0, dialogues = 0; // finite budgets together
    std::size_t peak = 0;                         // budget index
    std::int64_t peak_unaffordable = 0, peak_dialogues = 0;
    double value() const { return share(unaffordable, dialogues); }
};

Reason reason_of(const std::vector<std::int64_t>& budgets,
                 const std::vector<std::int64_t>& dialogues,
                 const std::vector<std::int64_t>& unaffordable) {
    Reason r;
    for (std::size_t b = 0; b < budgets.size(); ++b) {
        if (budgets[b] < 0) {
            continue;
        }
        r.unaffordable += unaffordable[b];
        r.dialogues += dialogues[b];
        if (share(unaffordable[b], dialogues[b]) > share(r.peak_unaffordable, r.peak_dialogues)) {
            r.peak = b;
            r.peak_unaffordable = unaffordable[b];
            r.peak_dialogues = dialogues[b];
        }
    }
    return r;
}

// An argument's unaffordable counts per budget of one strategy.
std::vector<std::int64_t> unaffordable_of(const Audit& a, std::size_t st, std::size_t arg) {
    std::vector<std::int64_t> out;
    for (const auto& by_argument : a.unaffordable[st]) {
        out.push_back(by_argument[arg]);
    }
    return out;
}

std::string sweep_text(const std::vector<std::int64_t>& budgets) {
    const std::int64_t hi = budgets.size() > 1 ? budgets[budgets.size() - 2] : budgets.front();
    return fmt::format("budgets {}..{}", budgets.front(), hi);
}

// The counterfactual clause of a headline: the argument's costs halved, replayed (cost_cut.h).
// `studied` are the study's budgets (finite ascending, then -1 for unlimited), `peak` the budget
// the headline names.
std::string cost_cut_clause(const results::Store& store, const StudyCulture& source,
                            const std::string& strategy, std::size_t arg,
                            const std::vector<std::int64_t>& studied, std::int64_t peak) {
    if (source.culture == nullptr) {
        return fmt::format(" What cutting its cost would do is not measured: {}.",
                           base::markdown_text(source.missing));
    }
    const model::Culture& c = *source.culture;
    if (c.accounting == model::Accounting::PerFeature) {
        return " What cutting its cost would do is not measured: under per-feature accounting "
               "an argument costs the features it discloses, not a cost of its own.";
    }
    const model::Argument& argument = c.arguments.at(arg);
    const std::int32_t h = argument.hypothesis_cost / 2, f = argument.fact_cost / 2;
    // The cut changes the cost of a form only where it halves a positive one (a motion has no
    // fact form). Below the cheapest such form's new cost that form is unaffordable with the cut
    // or without, and the others cost what they did, so the two replays agree by construction
    // there: at a g = 0 peak the cut would read "100.0% (unchanged)". Its effect is shown at the
    // peak when that form is affordable there, else at the first budget studied that affords it.
    std::optional<std::int64_t> cheapest;
    if (h < argument.hypothesis_cost) {
        cheapest = h;
    }
    if (!argument.motion && f < argument.fact_cost) {
        cheapest = std::min<std::int64_t>(cheapest.value_or(f), f);
    }
    if (!cheapest) {
        return " Its cost is 0: no cut to measure.";
    }
    std::optional<std::int64_t> at;
    if (peak >= *cheapest) {
        at = peak;
    } else if (auto g = std::find_if(studied.begin(), studied.end(),
                                     [&](std::int64_t b) { return b >= *cheapest; });
               g != studied.end()) { // -1 (unlimited) is never >= a cost
        at = *g;
    }
    const std::string cost = h == f ? std::to_string(f) : fmt::format("{} / {}", h, f);
    if (!at) {
        const std::int64_t largest = *std::max_element(studied.begin(), studied.end());
        return fmt::format(" Cutting its cost to {} would change nothing the study can show: "
                           "every budget studied is below {} (the largest is g = {}), so the "
                           "forms it makes cheaper are still unaffordable at all of them.",
                           cost, *cheapest, largest);
    }
    const CostCut cut =
        measure_cost_cut(store, c, strategy, static_cast<model::ArgumentId>(arg), h, f);
    // The replay's rows are the study's budgets LO..HI (recorded as "LO..HI"), then unlimited.
    const std::string range = store.require("budgets").value;
    const std::int64_t lo = std::stoll(range.substr(0, range.find("..")));
    std::vector<std::int64_t> budgets;
    for (std::size_t r = 0; r + 1 < cut.before.dialogues.size(); ++r) {
        budgets.push_back(lo + static_cast<std::int64_t>(r));
    }
    budgets.push_back(-1);
    const auto row = static_cast<std::size_t>(*at - lo);
    const Reason before = reason_of(budgets, cut.before.dialogues, cut.before.unaffordable);
    const Reason after = reason_of(budgets, cut.after.dialogues, cut.after.unaffordable);
    const bool whole = cut.agents == static_cast<std::int64_t>(store.require_number("agents")) &&
                       cut.trials == static_cast<std::int64_t>(store.require_number("trials"));
    const std::string sample =
        whole
            ? fmt::format("every dialogue of the study ({} per budget)", cut.before.dialogues[row])
            : fmt::format("the {} dialogues per budget among the study's first {} agents "
                          "of {}",
                          cut.before.dialogues[row], cut.agents,
                          cut.trials == 1 ? std::string("trial 0")
                                          : fmt::format("trials 0..{}", cut.trials - 1));
    const std::string moved =
        *at == peak ? ""
                    : fmt::format(" At its peak, g = {}, the cut changes nothing (the forms it "
                                  "makes cheaper are still unaffordable there); g = {} is the "
                                  "smallest budget studied that affords one of them.",
                                  peak, *at);
    const std::string sweep_after = percent(after.unaffordable, after.dialogues);
    const std::string at_after = percent(cut.after.unaffordable[row], cut.after.dialogues[row]);
    const std::string loss_after = percent(cut.after.conceded[row], cut.after.dialogues[row]);
    const std::string from_after =
        from_text(loss_under_1pct_from(budgets, cut.after.conceded, cut.after.dialogues), budgets);
    return fmt::format(
        " Cutting its cost to {} would make it that reason in {} of the dialogues over {} {} and "
        "in {} at g = {} {}; the loss would be {} at g = {} {} and under 1% from {} {}.{} "
        "Measured: {} replayed with that one cost changed and without, under the same seeds.",
        cost, sweep_after, sweep_text(budgets),
        versus(sweep_after, percent(before.unaffordable, before.dialogues)), at_after, *at,
        versus(at_after, percent(cut.before.unaffordable[row], cut.before.dialogues[row])),
        loss_after, *at,
        versus(loss_after, percent(cut.before.conceded[row], cut.before.dialogues[row])),
        from_after,
        versus(from_after,
               from_text(loss_under_1pct_from(budgets, cut.before.conceded, cut.before.dialogues),
                         budgets)),
        moved, sample);
}

// What an argument costs, as the headline and the ranking say it: its own costs, or under
// per-feature accounting (known when the culture is at hand) the features raising it discloses and
// what they cost.
std::string cost_of(const ArgumentInfo& info, const StudyCulture& source, std::size_t arg) {
    const model::Culture* c = source.culture;
    if (c == nullptr || c->accounting != model::Accounting::PerFeature) {
        return cost_text(info.hypothesis_cost, info.fact_cost);
    }
    const model::Argument& a = c->arguments.at(arg);
    std::string features;
    for (std::size_t i = 0; i < a.hypothesis_discloses.size(); ++i) {
        features += (i == 0 ? "" : (i + 1 == a.hypothesis_discloses.size() ? " and " : ", ")) +
                    c->features[a.hypothesis_discloses[i]].name;
    }
    return features.empty() ? std::string("discloses nothing: cost 0")
                            : fmt::format("discloses {}: cost {} under per-feature accounting",
                                          features, c->features_cost(a.hypothesis_discloses));
}

// The headline of one strategy (a markdown list item).
std::string headline(const results::Store& store, const Audit& a,
                     const std::vector<ArgumentInfo>& args, const StudyCulture& source,
                     const std::string& strategy, std::size_t st) {
    std::optional<std::size_t> top;
    Reason best;
    for (std::size_t arg = 0; arg < args.size(); ++arg) {
        const Reason r = reason_of(a.budgets, a.dialogues[st], unaffordable_of(a, st, arg));
        if (r.value() > best.value()) {
            top = arg;
            best = r;
        }
    }
    const std::string loss = fmt::format(
        "the loss (l_SL) is under 1% from {}",
        from_text(loss_under_1pct_from(a.budgets, a.conceded[st], a.dialogues[st]), a.budgets));
    std::string out = fmt::format("- **Under {} play**, ", strategy);
    if (!top) {
        return out + "no dialogue was lost for a reason its loser could not afford; " + loss +
               ".\n";
    }
    const std::int64_t g = a.budgets[best.peak];
    const bool has_unlimited = a.budgets.back() < 0;
    const std::size_t unlimited = a.budgets.size() - 1;
    out += fmt::format(
        "`{}` ({}) is the reason the loser could not afford in {} of the dialogues over {}, "
        "more than any other argument, and in {} at g = {}{}; {} ({} at g = {}).",
        args[*top].name, cost_of(args[*top], source, *top),
        percent(best.unaffordable, best.dialogues), sweep_text(a.budgets),
        percent(best.peak_unaffordable, best.peak_dialogues), g,
        has_unlimited
            ? fmt::format(" (it decides {} of the dialogues at unlimited budget)",
                          percent(a.decided[st][unlimited][*top], a.dialogues[st][unlimited]))
            : "",
        loss, percent(a.conceded[st][best.peak], a.dialogues[st][best.peak]), g);
    out += cost_cut_clause(store, source, strategy, *top, a.budgets, g);
    return out + "\n";
}

// Per strategy, the arguments ranked by their share of dialogues as an unaffordable reason.
std::string ranking(const Audit& a, const std::vector<ArgumentInfo>& args,
                    const std::vector<std::string>& strategies, const StudyCulture& source) {
    std::string motion; // marked when the culture is at hand
    if (source.culture != nullptr) {
        for (const model::Argument& argument : source.culture->arguments) {
            motion = argument.motion ? argument.name : motion;
        }
    }
    const std::size_t unlimited = a.budgets.size() - 1; // -1 sorts last
    const bool has_unlimited = a.budgets.back() < 0;
    std::string md = fmt::format(
        "## Arguments ranked by their share of dialogues\n\n"
        "Per strategy, each argument's share of ALL the dialogues (both role orders of every "
        "pair) in which it was a reason the loser could not afford, over {} together (the "
        "ranking) and at the budget where that share is largest; and the share it decided (it "
        "was the unanswered last move). Arguments never either are left out.\n\n",
        sweep_text(a.budgets));
    for (std::size_t st = 0; st < strategies.size(); ++st) {
        std::vector<std::pair<Reason, std::size_t>> order;
        for (std::size_t arg = 0; arg < args.size(); ++arg) {
            order.emplace_back(reason_of(a.budgets, a.dialogues[st], unaffordable_of(a, st, arg)),
                               arg);
        }
        std::stable_sort(order.begin(), order.end(), [](const auto& x, const auto& y) {
            return x.first.value() > y.first.value();
        });
        md += fmt::format("### {}\n\n| argument | cost | unaffordable reason, {} | at most | "
                          "decided, at most | decided, unlimited budget |\n"
                          "|---|---|---|---|---|---|\n",
                          strategies[st], sweep_text(a.budgets));
        for (const auto& [r, arg] : order) {
            std::vector<std::int64_t> decided;
            for (const auto& by_argument : a.decided[st]) {
                decided.push_back(by_argument[arg]);
            }
            const Reason dec = reason_of(a.budgets, a.dialogues[st], decided);
            const std::int64_t decided_unlimited = has_unlimited ? decided[unlimited] : 0;
            if (r.unaffordable == 0 && dec.unaffordable == 0 && decided_unlimited == 0) {
                continue;
            }
            const auto at_most = [&](const Reason& x) {
                return x.peak_unaffordable > 0
                           ? fmt::format("{} (g = {})",
                                         percent(x.peak_unaffordable, x.peak_dialogues),
                                         a.budgets[x.peak])
                           : percent(0, x.peak_dialogues);
            };
            const ArgumentInfo& info = args[arg];
            md += fmt::format("| `{}`{} | {} | {} | {} | {} | {} |\n", info.name,
                              info.name == motion ? " (motion)" : "", cost_of(info, source, arg),
                              percent(r.unaffordable, r.dialogues), at_most(r), at_most(dec),
                              has_unlimited ? percent(decided_unlimited, a.dialogues[st][unlimited])
                                            : "-");
        }
        md += "\n";
    }
    return md;
}

} // namespace

void report_culture(const results::Store& store, results::ReportOutput& out,
                    const StudyCulture& source) {
    store.expect_tables(study_tables(Kind::Culture));
    const BudgetSamples s = load_budget_samples(store);
    const std::vector<ArgumentInfo> args = arguments_of(store);
    check_report_size(store, "audit rows", s.strategies.size() * s.budgets.size() * args.size(),
                      kMaxAuditCells,
                      fmt::format("{} strategies x {} budgets x {} arguments", s.strategies.size(),
                                  s.budgets.size(), args.size()));
    const Audit a = load_audit(store, s, args.size());
    std::vector<std::vector<std::string>> rows;
    for (std::size_t st = 0; st < s.strategies.size(); ++st) {
        for (std::size_t b = 0; b < s.budgets.size(); ++b) {
            for (std::size_t arg = 0; arg < args.size(); ++arg) {
                const std::int64_t u = a.unaffordable[st][b][arg], d = a.decided[st][b][arg];
                const std::int64_t conceded = a.conceded[st][b], dialogues = a.dialogues[st][b];
                rows.push_back({s.strategies[st], std::to_string(s.budgets[b]), args[arg].name,
                                args[arg].hypothesis_cost, args[arg].fact_cost, std::to_string(u),
                                std::to_string(d), std::to_string(conceded),
                                std::to_string(dialogues),
                                fmt::format("{:.6g}", share(u, dialogues)),
                                fmt::format("{:.6g}", share(u, conceded)),
                                fmt::format("{:.6g}", share(d, dialogues))});
            }
        }
    }
    out.table("audit",
              {"strategy", "budget", "argument", "hypothesis_cost", "fact_cost", "unaffordable",
               "decided", "conceded", "dialogues", "unaffordable_of_dialogues",
               "unaffordable_of_conceded", "decided_of_dialogues"},
              std::move(rows));

    std::string md =
        fmt::format("# Fairness audit of {}\n\n",
                    base::markdown_text(store.fact("culture").value_or("(unrecorded culture)")));
    md += "## Headline\n\n";
    if (s.budgets.empty() || s.budgets.front() < 0) {
        md += "No finite budget was studied.\n\n";
    } else {
        for (std::size_t st = 0; st < s.strategies.size(); ++st) {
            md += headline(store, a, args, source, s.strategies[st], st);
        }
        md += "\nA reason the loser could not afford: the loser of a conceded dialogue still held "
              "this valid argument against the last move but it cost more than the budget left "
              "(the dialogue is subjectively unfair, l_SL). Shares are of all the dialogues at "
              "that budget.\n\n";
    }
    md += ranking(a, args, s.strategies, source);
    md += report_budgets(store, out, "culture",
                         {"local_global", "local_objective", "audit", "flips"});
    md += "\n## Outcome flips\n\nShare of dialogues whose winner changes from budget g - 1 to "
          "g. " +
          interval_caption(s.trial_count()) + "\n\n";
    md += budget_table(s, "flips", {1, 2, 3, 5, 10, 20, 40});
    md += "\n";
    md += run_section(store);
    out.summary(md);
}

} // namespace culture::study
