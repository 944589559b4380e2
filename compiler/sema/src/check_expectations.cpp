// Expectations: `expect PRO vs OPP [motion M] [under S [S] [budget B [B]]]: WINNER wins [by A]
// [, convinced | conceded]` (grammar/README.md, "Expectations"). Checked here like any other
// declaration (names, values, strategies); `culture test` and the language server evaluate them
// (compiler/expect).
#include "checker.h"

#include <fmt/format.h>

namespace culture::sema {

namespace {

// The declaration's own text, for reports ("expect cadence vs belle: cadence wins").
std::string text_of(const diagnostics::SourceManager& sources, SourceRange r) {
    const std::string& text = sources.file(r.file).text();
    if (r.end <= r.begin || r.end > text.size()) {
        return {};
    }
    std::string out;
    bool space = false;
    for (std::size_t i = r.begin; i < r.end; ++i) {
        const char c = text[i];
        if (c == '\n' || c == '\r' || c == '\t' || c == ' ') {
            space = !out.empty();
            continue;
        }
        if (space) {
            out += ' ';
            space = false;
        }
        out += c;
    }
    return out;
}

} // namespace

void Checker::check_expectations(const syntax::Module& main,
                                 const std::vector<std::string>& strategies) {
    std::unordered_map<std::string, std::size_t> agents;
    for (std::size_t i = 0; i < out.agents.size(); ++i) {
        agents.try_emplace(out.agents[i].name, i);
    }
    auto resolve_agent = [&](const syntax::ExpectAgent& a, std::string_view role) {
        ir::ExpectAgent agent;
        if (a.inline_description) {
            agent.values =
                agent_values(a.values, fmt::format("the {} described here", role), a.range);
            return agent;
        }
        auto found = agents.find(a.name.text);
        if (found == agents.end()) {
            report(Code::E070, a.name.range,
                   fmt::format("unknown agent `{}`: name a sample agent or describe one inline, "
                               "{{ feature = value, ... }}{}",
                               a.name.text, suggest(a.name.text, agents)));
            return agent;
        }
        const ir::Agent& sample = out.agents[found->second];
        agent.name = sample.name;
        agent.display_name = sample.display_name;
        agent.budget = sample.budget;
        agent.values = sample.values;
        return agent;
    };
    auto strategy_known = [&](const std::string& name) {
        return std::find(strategies.begin(), strategies.end(), name) != strategies.end();
    };
    std::string strategy_list;
    for (const std::string& s : strategies) {
        strategy_list += (strategy_list.empty() ? "" : ", ") + s;
    }

    for (const syntax::ExpectDecl& e : main.expectations) {
        ir::Expectation& x = out.expectations.emplace_back();
        x.description = e.description;
        x.text = text_of(sources_, e.range);
        x.range = e.range;
        x.pro = resolve_agent(e.pro, "proponent");
        x.opp = resolve_agent(e.opp, "opponent");
        if (e.motion) {
            auto found = arguments.find(e.motion->text);
            if (found == arguments.end() || !out.arguments[found->second].motion) {
                report(Code::E072, e.motion->range,
                       fmt::format("`{}` is not a motion of the culture", e.motion->text));
            } else {
                x.motion = found->second;
            }
        }
        x.dialogue = e.dialogue;
        for (std::size_t i = 0; i < e.strategies.size() && i < 2; ++i) {
            const syntax::Ident& s = e.strategies[i];
            if (!s.text.empty() && !strategy_known(s.text)) {
                report(Code::E071, s.range,
                       fmt::format("unknown strategy `{}`{} (strategies: {})", s.text,
                                   base::did_you_mean(s.text, strategies), strategy_list));
            }
        }
        if (!e.strategies.empty()) {
            x.strategies = {e.strategies.front().text, e.strategies.back().text};
        }
        for (std::size_t i = 0; i < e.budgets.size() && i < 2; ++i) {
            const syntax::Literal& b = e.budgets[i];
            if (b.kind == syntax::Literal::Kind::Name && b.name.text == "unlimited") {
                x.budgets[i] = 0x7fffffff;
            } else if (b.kind == syntax::Literal::Kind::Int && b.int_value >= 0) {
                x.budgets[i] =
                    static_cast<std::int32_t>(std::min<std::int64_t>(b.int_value, 0x7ffffffe));
            } else {
                report(Code::E071, b.range, "a budget is an integer >= 0 or `unlimited`");
            }
        }
        if (e.budgets.size() == 1) {
            x.budgets[1] = x.budgets[0];
        }
        // The winner: a role, or one of the two agents by name.
        const std::string& w = e.winner.text;
        const bool pro_named = !e.pro.inline_description && e.pro.name.text == w;
        const bool opp_named = !e.opp.inline_description && e.opp.name.text == w;
        if (pro_named && opp_named) {
            report(Code::E070, e.winner.range,
                   fmt::format("`{}` argues on both sides here: say `pro` or `opp`", w));
        } else if (pro_named || opp_named) {
            x.pro_wins = pro_named;
        } else if (w == "pro" || w == "opp") {
            x.pro_wins = w == "pro";
        } else if (!w.empty() && (e.pro.inline_description || agents.count(e.pro.name.text)) &&
                   (e.opp.inline_description || agents.count(e.opp.name.text))) {
            // (not when an agent's name is unknown: that is reported, and is likely the typo)
            report(Code::E070, e.winner.range,
                   fmt::format("the winner `{}` is neither `pro`, `opp` nor one of the two agents "
                               "of this expectation",
                               w));
        }
        if (e.deciding) {
            auto found = arguments.find(e.deciding->text);
            if (found == arguments.end()) {
                report(Code::E072, e.deciding->range,
                       fmt::format("unknown argument `{}`{}", e.deciding->text,
                                   suggest(e.deciding->text, arguments)));
            } else {
                x.deciding = found->second;
            }
        }
        if (e.end) {
            if (!e.dialogue) {
                report(Code::E073, e.end->range,
                       fmt::format("`{}` says how a dialogue ends, and this expectation is of the "
                                   "full-information outcome: add `under STRATEGY` before the "
                                   "`:`",
                                   e.end->text));
            } else {
                x.conceded = e.end->text == "conceded";
            }
        }
    }
}

} // namespace culture::sema
