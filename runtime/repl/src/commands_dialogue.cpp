// Stepping through a dialogue: start, moves, move, auto, undo, state, knows, explain.

#include "commands.h"
#include "culture/explain/explain.h"
#include "culture/explain/of_dialogue.h"
#include "culture/explain/values.h"

#include <charconv>
#include <fmt/format.h>

namespace culture::repl {

namespace {

std::string budget_text(std::int32_t budget) {
    return budget == dialogue::kUnlimitedBudget ? "unlimited" : std::to_string(budget);
}

std::string spent_text(const dialogue::Dialogue& d, model::Role r) {
    return d.budget(r) == dialogue::kUnlimitedBudget
               ? std::to_string(d.spent(r))
               : fmt::format("{}/{}", d.spent(r), d.budget(r));
}

explain::Transcript transcript(const Game& g) {
    return explain::transcript_of(*g.dialogue, g.pro, g.opp);
}

// Prints the explanation lines of the moves not shown yet, and the end once reached.
void report(Game& g, std::size_t& shown, const model::Culture& culture, std::ostream& out) {
    const explain::Transcript t = transcript(g);
    std::int32_t spent[2] = {0, 0};
    for (std::size_t i = 0; i < t.moves.size(); ++i) {
        const explain::Move& m = t.moves[i];
        spent[dialogue::role_index(m.player)] += m.cost;
        if (i >= shown) {
            out << fmt::format(
                "{:>2}. {}\n", i + 1,
                explain::explain_move(culture, t, m, spent[dialogue::role_index(m.player)]));
        }
    }
    shown = t.moves.size();
    if (t.end != explain::End::Ongoing) {
        out << explain::explain_end(culture, t);
    }
}

std::size_t parse_count(const std::string& text, std::string_view what) {
    std::size_t n = 0;
    auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (ec != std::errc{} || ptr != text.data() + text.size() || n == 0) {
        throw CommandError(fmt::format("{} '{}' is not a positive integer", what, text));
    }
    return n;
}

// Builds the game and plays the given moves after the opening.
std::unique_ptr<dialogue::Dialogue> replay(const SessionState& s, const Game& g,
                                           std::span<const model::NodeId> moves) {
    auto d = std::make_unique<dialogue::Dialogue>(s.tables, g.dialogue->player(model::Role::Pro),
                                                  g.dialogue->player(model::Role::Opp), g.config);
    for (model::NodeId n : moves) {
        if (auto error = d->play(n)) {
            throw CommandError("internal: replay refused a move: " + *error);
        }
    }
    return d;
}

} // namespace

void run_start(SessionState& s, const Words& words, std::ostream& out) {
    constexpr std::string_view usage =
        "start PRO OPP [budget B [B_OPP]] [strategy S [S_OPP]] [seed N]";
    if (words.size() < 3) {
        throw CommandError(fmt::format("usage: {}", usage));
    }
    const model::Agent& pro = s.agent(words[1]);
    const model::Agent& opp = s.agent(words[2]);
    if (pro.name == opp.name) {
        throw CommandError("PRO and OPP must be two different agents");
    }
    std::int32_t budgets[2] = {s.culture.budget_of(pro).value_or(dialogue::kUnlimitedBudget),
                               s.culture.budget_of(opp).value_or(dialogue::kUnlimitedBudget)};
    std::string strategies[2] = {"defensive", "defensive"};
    dialogue::DialogueConfig config;
    for (std::size_t i = 3; i < words.size();) {
        const std::string& key = words[i];
        std::vector<std::string> values;
        std::size_t j = i + 1;
        while (j < words.size() && words[j] != "budget" && words[j] != "strategy" &&
               words[j] != "seed") {
            values.push_back(words[j++]);
        }
        if (key != "budget" && key != "strategy" && key != "seed") {
            throw CommandError(fmt::format("unexpected '{}' (usage: {})", key, usage));
        }
        const std::size_t most = key == "seed" ? 1 : 2;
        if (values.empty() || values.size() > most) {
            throw CommandError(fmt::format("`{}` takes {} value{} (usage: {})", key,
                                           most == 1 ? "one" : "one or two", most == 1 ? "" : "s",
                                           usage));
        }
        if (key == "budget") {
            budgets[0] = s.budget(values[0]);
            budgets[1] = s.budget(values.back());
        } else if (key == "strategy") {
            strategies[0] = values[0];
            strategies[1] = values.back();
        } else {
            const std::string& text = values[0];
            auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), config.seed);
            if (ec != std::errc{} || ptr != text.data() + text.size()) {
                throw CommandError(fmt::format("seed '{}' is not a non-negative integer", text));
            }
        }
        i = j;
    }
    const dialogue::Strategy& pro_strategy = s.strategy(strategies[0]);
    const dialogue::Strategy& opp_strategy = s.strategy(strategies[1]);
    Game g;
    g.pro = explain::explain_player(pro, budgets[0], strategies[0]);
    g.opp = explain::explain_player(opp, budgets[1], strategies[1]);
    g.config = config;
    try {
        g.dialogue = std::make_unique<dialogue::Dialogue>(
            s.tables, dialogue::make_player(pro, budgets[0], &pro_strategy),
            dialogue::make_player(opp, budgets[1], &opp_strategy), config);
    } catch (const std::invalid_argument& e) {
        throw CommandError(e.what());
    }
    s.game = std::move(g);
    out << fmt::format("dialogue: {} (pro, budget {}, {}) vs {} (opp, budget {}, {})\n", pro.name,
                       budget_text(budgets[0]), strategies[0], opp.name, budget_text(budgets[1]),
                       strategies[1]);
    std::size_t shown = 0;
    report(*s.game, shown, s.culture, out);
    s.game->shown = shown;
}

void run_moves(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "moves");
    Game& g = s.running_game();
    const dialogue::Dialogue& d = *g.dialogue;
    if (d.ended()) {
        out << "the dialogue is over (`explain` tells it, `undo` takes moves back)\n";
        return;
    }
    const model::Role mover = d.to_move();
    const std::vector<model::NodeId> legal = d.legal_moves();
    const std::vector<model::NodeId> affordable = d.affordable_moves();
    out << fmt::format("{} ({}) to move, answering {}; spent {}\n", g.player(mover).agent.name,
                       model::role_name(mover), s.culture.node_name(d.last_move()),
                       spent_text(d, mover));
    std::optional<model::NodeId> pick;
    const dialogue::Strategy* strategy = d.player(mover).strategy;
    if (strategy != nullptr && !affordable.empty() && strategy->name() != "random") {
        base::Rng rng(0);
        pick = strategy->choose(d.context(), affordable, rng);
    }
    for (model::NodeId n : legal) {
        const bool can_pay = std::find(affordable.begin(), affordable.end(), n) != affordable.end();
        out << fmt::format("  {:<22} cost {:<3} {}{}\n", s.culture.node_name(n), d.cost_of(n),
                           can_pay ? "affordable" : "over budget",
                           pick == n ? fmt::format("  <- {}", strategy->name()) : "");
    }
    if (legal.empty()) {
        out << "  no legal move\n";
    }
}

void run_move(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 1, 1, "move NODE");
    Game& g = s.running_game();
    const model::NodeId n = s.node(words[1]);
    if (auto error = g.dialogue->play(n)) {
        throw CommandError(fmt::format("{} may not be played: {}", s.culture.node_name(n), *error));
    }
    report(g, g.shown, s.culture, out);
}

void run_auto(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 1, "auto [N]");
    Game& g = s.running_game();
    std::size_t steps = words.size() == 2 ? parse_count(words[1], "count") : SIZE_MAX;
    if (g.dialogue->ended()) {
        throw CommandError("the dialogue is over (`undo` takes moves back, `start` begins anew)");
    }
    while (steps-- > 0 && !g.dialogue->ended()) {
        if (!g.dialogue->step()) {
            break;
        }
    }
    report(g, g.shown, s.culture, out);
}

void run_undo(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 1, "undo [N]");
    Game& g = s.running_game();
    const std::size_t n = words.size() == 2 ? parse_count(words[1], "count") : 1;
    const auto& moves = g.dialogue->moves();
    // The opening is never taken back: it is the dialogue's first move by rule.
    const std::size_t played = moves.empty() ? 0 : moves.size() - 1;
    if (n > played) {
        throw CommandError(fmt::format("only {} move{} to take back (the opening stays)", played,
                                       played == 1 ? "" : "s"));
    }
    std::vector<model::NodeId> keep;
    for (std::size_t i = 1; i + n < moves.size(); ++i) {
        keep.push_back(moves[i].node);
    }
    g.dialogue = replay(s, g, keep);
    g.shown = g.dialogue->moves().size();
    out << fmt::format("took back {} move{}; {} to move\n", n, n == 1 ? "" : "s",
                       g.player(g.dialogue->to_move()).agent.name);
}

void run_state(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "state");
    Game& g = s.running_game();
    const dialogue::Dialogue& d = *g.dialogue;
    for (model::Role r : {model::Role::Pro, model::Role::Opp}) {
        const explain::Player& p = g.player(r);
        out << fmt::format("  {} {:<12} spent {:<8} remaining {:<10} strategy {}\n",
                           model::role_name(r), p.agent.name, spent_text(d, r),
                           d.budget(r) == dialogue::kUnlimitedBudget
                               ? "unlimited"
                               : std::to_string(d.remaining(r)),
                           p.strategy);
    }
    std::string history;
    for (const dialogue::MoveRecord& m : d.moves()) {
        history += history.empty() ? "" : " -> ";
        history += s.culture.node_name(m.node);
    }
    out << fmt::format("  moves: {}\n", history.empty() ? "none" : history);
    if (d.ended()) {
        out << fmt::format("  over: {} wins, {} {}\n", g.player(*d.winner()).agent.name,
                           g.player(model::adversary(*d.winner())).agent.name,
                           dialogue::end_kind_name(*d.end_kind()));
    } else {
        out << fmt::format("  {} to move, answering {}\n", g.player(d.to_move()).agent.name,
                           s.culture.node_name(d.last_move()));
    }
}

void run_knows(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 1, 1, "knows AGENT");
    Game& g = s.running_game();
    std::optional<model::Role> who;
    for (model::Role r : {model::Role::Pro, model::Role::Opp}) {
        if (words[1] == g.player(r).agent.name || words[1] == model::role_name(r)) {
            who = r;
        }
    }
    if (!who) {
        throw CommandError(fmt::format("'{}' is not in the dialogue (players: {}, {})", words[1],
                                       g.pro.agent.name, g.opp.agent.name));
    }
    const dialogue::Knowledge& k = g.dialogue->knowledge(*who);
    const std::string& adversary = g.player(model::adversary(*who)).agent.name;
    std::string known, unknown;
    for (model::FeatureId f = 0; f < s.culture.features.size(); ++f) {
        std::string& list = k.knows(f) ? known : unknown;
        list += list.empty() ? "" : ", ";
        list += k.knows(f) ? fmt::format("{}={}", s.culture.features[f].name,
                                         explain::format_value(s.culture, f, k.value(f)))
                           : s.culture.features[f].name;
    }
    out << fmt::format("{} knows of {}: {}\n", g.player(*who).agent.name, adversary,
                       known.empty() ? "nothing" : known);
    if (!unknown.empty()) {
        out << fmt::format("  unknown: {}\n", unknown);
    }
}

void run_explain(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "explain");
    Game& g = s.running_game();
    out << explain::explain(s.culture, transcript(g));
}

} // namespace culture::repl
