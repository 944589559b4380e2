// Commands that show the culture itself: info, features, arguments, expansion, attackers,
// bytecode, strategies.

#include "commands.h"
#include "culture/explain/values.h"
#include "culture/model/disassemble.h"

#include <fmt/format.h>

namespace culture::repl {

namespace {

std::string node_list(const model::Culture& culture, std::span<const argu::NodeId> ids) {
    std::string out;
    for (argu::NodeId id : ids) {
        out += out.empty() ? "" : ", ";
        out += culture.node_name(id);
    }
    return out.empty() ? "-" : out;
}

std::string feature_list(const model::Culture& culture, const std::vector<model::FeatureId>& ids) {
    std::string out;
    for (model::FeatureId id : ids) {
        out += out.empty() ? "" : ",";
        out += culture.features.at(id).name;
    }
    return out.empty() ? "-" : out;
}

} // namespace

void run_info(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "info");
    const model::Culture& c = s.culture;
    out << fmt::format("culture {}", c.name);
    if (!c.description.empty()) {
        out << fmt::format(" \"{}\"", c.description);
    }
    out << "\n";
    out << fmt::format("  accounting {}, default budget {}\n",
                       c.accounting == model::Accounting::PerArgument ? "per_argument"
                                                                      : "per_feature",
                       c.default_budget ? std::to_string(*c.default_budget) : "unlimited");
    out << fmt::format("  {} features, {} arguments, {} attacks; expansion {} nodes, {} attacks\n",
                       c.features.size(), c.arguments.size(), c.attacks.size(), c.nodes.size(),
                       c.node_attacks.size());
    out << fmt::format("  {} agents in the session, population {}\n", s.agents.size(),
                       c.population.declared ? "declared" : "not declared (uniform draws)");
}

void run_features(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "features");
    for (model::FeatureId id = 0; id < s.culture.features.size(); ++id) {
        const model::Feature& f = s.culture.features[id];
        out << fmt::format("  {:<12} {:<40} cost {}\n", f.name,
                           explain::describe_domain(s.culture, id), f.cost);
    }
}

void run_arguments(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "arguments");
    const model::Culture& c = s.culture;
    for (model::ArgumentId id = 0; id < c.arguments.size(); ++id) {
        const model::Argument& a = c.arguments[id];
        std::string targets;
        for (const model::Attack& attack : c.attacks) {
            if (attack.attacker == id) {
                targets += targets.empty() ? "" : ", ";
                targets += c.arguments.at(attack.target).name;
            }
        }
        // Per feature, what the hypothesis and the fact cost a speaker that has disclosed none
        // of their features yet (the argument's own `cost` is not charged).
        const bool per_feature = c.accounting == model::Accounting::PerFeature;
        const std::string cost =
            a.motion ? "motion"
                     : fmt::format("cost {}/{}",
                                   per_feature ? c.features_cost(a.hypothesis_discloses)
                                               : a.hypothesis_cost,
                                   per_feature ? c.features_cost(a.fact_discloses) : a.fact_cost);
        out << fmt::format("  {:<14} {:<10} \"{}\"", a.name, cost, a.sentence);
        if (!targets.empty()) {
            out << "  attacks " << targets;
        }
        out << "\n";
    }
}

void run_expansion(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "expansion");
    const model::Culture& c = s.culture;
    out << fmt::format("{} nodes, {} attacks (cost: {}; discloses: speaker features)\n",
                       c.nodes.size(), c.node_attacks.size(),
                       c.accounting == model::Accounting::PerArgument
                           ? "per-argument tau"
                           : "its features' costs, free once disclosed");
    for (model::NodeId id = 0; id < c.nodes.size(); ++id) {
        out << fmt::format("  #{:<3} {:<22} cost {:<3} discloses {:<16} attacks {}\n", id + 1,
                           c.node_name(id), c.charged_cost(id),
                           feature_list(c, c.node_discloses(id)),
                           node_list(c, s.framework.targets(id)));
    }
}

void run_attackers(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 1, 1, "attackers NODE");
    const model::NodeId target = s.node(words[1]);
    const auto attackers = s.framework.attackers(target);
    if (attackers.empty()) {
        out << fmt::format("{} has no attackers\n", s.culture.node_name(target));
        return;
    }
    out << fmt::format("{} is attacked by {} node{}:\n", s.culture.node_name(target),
                       attackers.size(), attackers.size() == 1 ? "" : "s");
    for (argu::NodeId a : attackers) {
        out << fmt::format("  {:<22} cost {}", s.culture.node_name(a), s.culture.charged_cost(a));
        if (s.game && !s.game->dialogue->ended()) {
            const dialogue::Dialogue& d = *s.game->dialogue;
            if (auto why = d.why_not(a)) {
                out << "  not legal now: " << *why;
            } else {
                out << fmt::format("  legal now for {} (cost {})",
                                   s.game->player(d.to_move()).agent.name, d.cost_of(a));
            }
        }
        out << "\n";
    }
}

void run_bytecode(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 1, 2, "bytecode ARGUMENT [hypothesis|fact]");
    const model::ArgumentId id = s.argument(words[1]);
    const model::Argument& a = s.culture.arguments[id];
    bool hypothesis = true;
    bool fact = !a.motion;
    if (words.size() == 3) {
        if (words[2] == "hypothesis" || words[2] == "hyp" || words[2] == "H") {
            fact = false;
        } else if (words[2] == "fact" || words[2] == "F") {
            if (a.motion) {
                throw CommandError(fmt::format("{} is a motion: it has no verified fact", a.name));
            }
            hypothesis = false;
        } else {
            throw CommandError(fmt::format("unknown form '{}' (hypothesis or fact)", words[2]));
        }
    }
    if (hypothesis) {
        out << model::disassemble(s.culture, a.hypothesis);
    }
    if (fact) {
        out << model::disassemble(s.culture, a.fact);
    }
}

void run_strategies(SessionState&, const Words& words, std::ostream& out) {
    expect_words(words, 0, 0, "strategies");
    for (const std::string& name : dialogue::strategy_names()) {
        out << fmt::format("  {:<12} {}\n", name, dialogue::strategy_description(name));
    }
}

} // namespace culture::repl
