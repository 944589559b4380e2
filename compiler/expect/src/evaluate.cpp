#include "culture/dialogue/dialogue.h"
#include "culture/dialogue/objective.h"
#include "culture/expect/expect.h"
#include "culture/explain/explain.h"
#include "culture/explain/of_dialogue.h"
#include "why.h"

#include <fmt/format.h>

namespace culture::expect {

namespace {

// An expectation's agent as the runtime's; one described inline is called after its role.
model::Agent agent_of(const ir::ExpectAgent& a, std::string_view role) {
    model::Agent out;
    out.name = a.name.empty() ? std::string(role) : a.name;
    out.display_name = a.display_name;
    out.budget = a.budget;
    out.values.assign(a.values.begin(), a.values.end());
    return out;
}

std::string winner_phrase(const std::array<std::string, 2>& names, bool pro,
                          std::optional<std::string_view> deciding,
                          std::optional<bool> loser_conceded) {
    std::string out = fmt::format("{} ({}) wins", names[pro ? 0 : 1], pro ? "pro" : "opp");
    if (deciding) {
        out += fmt::format(" by {}", *deciding);
    }
    if (loser_conceded) {
        out +=
            fmt::format(", {} {}", names[pro ? 1 : 0], *loser_conceded ? "conceded" : "convinced");
    }
    return out;
}

} // namespace

Result evaluate(const model::Culture& culture, const ir::Expectation& e) {
    Result r;
    r.expectation = &e;
    const model::Agent pro = agent_of(e.pro, "proponent");
    const model::Agent opp = agent_of(e.opp, "opponent");
    const std::array<std::string, 2> names{explain::display_name(pro), explain::display_name(opp)};
    dialogue::DialogueTables tables(culture);
    const std::optional<model::NodeId> opening = tables.opening(e.motion);
    auto argument_name =
        [&](std::optional<model::ArgumentId> a) -> std::optional<std::string_view> {
        if (!a) {
            return std::nullopt;
        }
        return culture.arguments[*a].name;
    };
    r.expected = winner_phrase(names, e.pro_wins, argument_name(e.deciding), e.conceded);
    if (!opening) {
        r.happened = "the culture has no motion to dispute";
        return r;
    }
    model::Role winner = model::Role::Pro;
    std::optional<bool> conceded;
    if (!e.dialogue) {
        dialogue::ObjectiveOracle oracle(tables);
        const dialogue::Decision d = oracle.decide(pro.values, opp.values, *opening);
        winner = d.winner;
        if (d.witness) {
            r.deciding = culture.nodes[*d.witness].argument;
        }
        r.why = "  why, under full information:\n" +
                why_omega(culture, tables, oracle, d, *opening, names);
    } else {
        std::array<std::unique_ptr<dialogue::Strategy>, 2> strategies;
        std::array<std::int32_t, 2> budgets{};
        const std::array<const model::Agent*, 2> agents{&pro, &opp};
        for (std::size_t i = 0; i < 2; ++i) {
            strategies[i] = dialogue::make_strategy(e.strategies[i], tables);
            if (strategies[i] == nullptr) { // checked by sema; a .cbin cannot carry expectations
                r.happened = fmt::format("unknown strategy `{}`", e.strategies[i]);
                return r;
            }
            budgets[i] = e.budgets[i].value_or(
                culture.budget_of(*agents[i]).value_or(dialogue::kUnlimitedBudget));
        }
        dialogue::DialogueConfig config;
        config.motion = e.motion;
        dialogue::Dialogue d(tables, dialogue::make_player(pro, budgets[0], strategies[0].get()),
                             dialogue::make_player(opp, budgets[1], strategies[1].get()), config);
        d.run();
        winner = d.winner().value_or(model::Role::Pro);
        conceded = d.end_kind() == dialogue::EndKind::Conceded;
        for (const dialogue::MoveRecord& m : d.moves()) {
            if (m.mover == winner) {
                r.deciding = culture.nodes[m.node].argument;
            }
        }
        const explain::Transcript transcript =
            explain::transcript_of(d, explain::explain_player(pro, budgets[0], e.strategies[0]),
                                   explain::explain_player(opp, budgets[1], e.strategies[1]));
        r.why = "  the dialogue:\n";
        const std::string text = explain::explain(culture, transcript);
        std::size_t begin = 0;
        while (begin < text.size()) {
            const std::size_t end = text.find('\n', begin);
            r.why += "    " + text.substr(begin, end - begin) + "\n";
            begin = end == std::string::npos ? text.size() : end + 1;
        }
    }
    r.happened = winner_phrase(names, winner == model::Role::Pro, argument_name(r.deciding),
                               e.conceded ? conceded : std::nullopt);
    r.passed = (winner == model::Role::Pro) == e.pro_wins &&
               (!e.deciding || r.deciding == e.deciding) && (!e.conceded || conceded == e.conceded);
    return r;
}

Report run(const compiler::CompileOutput& out) {
    Report report;
    if (!out.culture) {
        return report;
    }
    for (const ir::Expectation& e : out.expectations) {
        Result r = evaluate(*out.culture, e);
        report.failed += r.passed ? 0 : 1;
        report.results.push_back(std::move(r));
    }
    return report;
}

diagnostics::Diagnostic diagnostic(const compiler::CompileOutput& out, const Result& result) {
    diagnostics::Diagnostic d;
    d.severity = diagnostics::Severity::Error;
    d.code = diagnostics::Code::E074;
    d.range = result.expectation->range;
    d.message =
        fmt::format("expectation fails: expected {}; {} instead", result.expected, result.happened);
    if (result.deciding && *result.deciding < out.argument_ranges.size()) {
        d.notes.push_back(
            {fmt::format("`{}` decided it", out.culture->arguments[*result.deciding].name),
             out.argument_ranges[*result.deciding], true});
    }
    return d;
}

} // namespace culture::expect
