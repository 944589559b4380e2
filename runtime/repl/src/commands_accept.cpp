// Acceptance queries on the expanded framework (culture_argu) and the objective outcome.

#include "commands.h"
#include "culture/argu/acceptance.h"
#include "culture/dialogue/objective.h"
#include "culture/vm/verdicts.h"

#include <fmt/format.h>

namespace culture::repl {

namespace {

// The expanded framework restricted to a pair (the one omega is decided on).
base::Bitset active_for_pair(const SessionState& s, const model::Agent& pro,
                             const model::Agent& opp) {
    vm::VerdictEvaluator verdicts(s.culture);
    const std::vector<base::Word> bits = verdicts.evaluate(pro.values, opp.values);
    base::Bitset active(s.framework.size(), true);
    dialogue::remove_failing(bits, active);
    return active;
}

std::string_view yes_no(bool b) {
    return b ? "yes" : "no";
}

} // namespace

void run_accept(SessionState& s, const Words& words, std::ostream& out) {
    constexpr std::string_view usage = "accept NODE [grounded|credulous|sceptical] [PRO OPP]";
    if (words.size() < 2 || words.size() > 5) {
        throw CommandError(fmt::format("usage: {}", usage));
    }
    const model::NodeId node = s.node(words[1]);
    std::size_t next = 2;
    std::string semantics = "all";
    if (next < words.size() && (words[next] == "grounded" || words[next] == "credulous" ||
                                words[next] == "sceptical" || words[next] == "skeptical")) {
        semantics = words[next] == "skeptical" ? "sceptical" : words[next];
        ++next;
    }
    const std::size_t rest = words.size() - next;
    if (rest != 0 && rest != 2) {
        throw CommandError(
            fmt::format("expected a semantics or PRO OPP after the node (usage: {})", usage));
    }
    base::Bitset active(s.framework.size(), true);
    std::string where = "the whole expanded framework";
    if (rest == 2) {
        const model::Agent& pro = s.agent(words[next]);
        const model::Agent& opp = s.agent(words[next + 1]);
        active = active_for_pair(s, pro, opp);
        where = fmt::format("the framework of {} (pro) vs {} (opp), failing verifiers removed",
                            pro.name, opp.name);
        if (!active.test(node)) {
            out << fmt::format("{}: removed (its verifier fails for this pair), so accepted under "
                               "no semantics\n",
                               s.culture.node_name(node));
            return;
        }
    }
    out << fmt::format("{} in {}:\n", s.culture.node_name(node), where);
    if (semantics == "all" || semantics == "grounded") {
        out << fmt::format("  grounded              {}\n",
                           yes_no(argu::grounded_accepted(s.framework, active, node, s.workspace)));
    }
    if (semantics == "all" || semantics == "credulous") {
        out << fmt::format(
            "  credulous preferred   {}\n",
            yes_no(argu::credulously_preferred(s.framework, active, node, s.workspace)));
    }
    if (semantics == "all" || semantics == "sceptical") {
        out << fmt::format(
            "  sceptical preferred   {}\n",
            yes_no(argu::sceptically_preferred(s.framework, active, node, s.workspace)));
    }
}

void run_objective(SessionState& s, const Words& words, std::ostream& out) {
    expect_words(words, 2, 2, "objective PRO OPP");
    const model::Agent& pro = s.agent(words[1]);
    const model::Agent& opp = s.agent(words[2]);
    const std::optional<model::NodeId> opening = s.tables.opening();
    if (!opening) {
        throw CommandError("the culture has no motion");
    }
    dialogue::ObjectiveOracle oracle(s.tables);
    const dialogue::Decision d = oracle.decide(pro.values, opp.values, *opening);
    const model::Role winner = d.winner;
    const model::Agent& w = winner == model::Role::Pro ? pro : opp;
    out << fmt::format("objective outcome of {} (pro) vs {} (opp): {} ({}) should win\n", pro.name,
                       opp.name, w.name, model::role_name(winner));
    out << fmt::format("  ({} is {}sceptically accepted once the facts and hypotheses failing for "
                       "the pair are removed)\n",
                       s.culture.node_name(*opening), winner == model::Role::Pro ? "" : "not ");
    if (!d.witness) {
        out << "  witness: none (nothing attacks the motion for this pair, or no single argument "
               "decides)\n";
        return;
    }
    // The witness: what defeats the motion, or what defends it (dialogue::Decision).
    std::string defeated;
    if (winner == model::Role::Pro) {
        for (const model::NodeId a : s.framework.attackers(*opening)) {
            if (oracle.active().test(a) && s.framework.attacks(*d.witness, a)) {
                defeated += (defeated.empty() ? "" : ", ") + s.culture.node_name(a);
            }
        }
    }
    out << (winner == model::Role::Opp
                ? fmt::format("  witness: {} defeats the motion\n", s.culture.node_name(*d.witness))
                : fmt::format("  witness: {} defends the motion (it defeats {})\n",
                              s.culture.node_name(*d.witness), defeated));
}

} // namespace culture::repl
