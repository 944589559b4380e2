#include "why.h"

#include "culture/argu/acceptance.h"
#include "culture/argu/workspace.h"
#include "culture/base/bitset.h"
#include "culture/dialogue/tables.h"
#include "culture/explain/explain.h"

#include <fmt/format.h>

namespace culture::expect {

namespace {

std::size_t index_of(model::Role r) {
    return r == model::Role::Pro ? 0 : 1;
}

} // namespace

std::string node_phrase(const model::Culture& culture, model::NodeId node,
                        const std::array<std::string, 2>& names) {
    const model::Node& n = culture.nodes[node];
    const model::Argument& a = culture.arguments[n.argument];
    if (n.form == model::Form::Fact) {
        return fmt::format("{}'s {} \"{}\" (verified)", names[index_of(n.role)],
                           culture.node_name(node), a.sentence);
    }
    return fmt::format("{}'s {} \"{}.\"", names[index_of(n.role)], culture.node_name(node),
                       explain::hypothesis_sentence(a));
}

std::string why_omega(const model::Culture& culture, const dialogue::DialogueTables& tables,
                      dialogue::ObjectiveOracle& oracle, const dialogue::Decision& decision,
                      model::NodeId opening, const std::array<std::string, 2>& names) {
    const argu::Framework& af = tables.framework();
    const base::Bitset active = oracle.active();
    argu::Workspace ws;
    const std::vector<std::uint32_t> round = dialogue::grounded_rounds(af, active);
    std::string out;
    if (!decision.witness) {
        bool attacked = false;
        for (const model::NodeId a : af.attackers(opening)) {
            attacked = attacked || active.test(a);
        }
        out += attacked
                   ? "    no single argument decides: the motion is undecided or defended "
                     "only by several arguments together\n"
                   : fmt::format("    nothing {} may say attacks the motion {} for this pair\n",
                                 names[1], culture.node_name(opening));
        return out;
    }
    const model::NodeId w = *decision.witness;
    if (decision.winner == model::Role::Opp) {
        out += fmt::format("    {} attacks the motion {} and stands:\n",
                           node_phrase(culture, w, names), culture.node_name(opening));
    } else {
        std::string defeated;
        for (const model::NodeId a : af.attackers(opening)) {
            if (active.test(a) && af.attacks(w, a)) {
                defeated += (defeated.empty() ? "" : ", ") + culture.node_name(a);
            }
        }
        out += fmt::format("    {} defeats {}, which attack the motion {}, and stands:\n",
                           node_phrase(culture, w, names), defeated, culture.node_name(opening));
    }
    for (const model::NodeId x : af.attackers(w)) {
        if (!active.test(x)) {
            out += fmt::format("      {}'s {} is removed: its verifier fails for this pair\n",
                               names[index_of(culture.nodes[x].role)], culture.node_name(x));
            continue;
        }
        // What defeats x: the attacker accepted earliest in the grounded labelling, else one
        // sceptically accepted.
        std::optional<model::NodeId> by;
        for (const model::NodeId y : af.attackers(x)) {
            if (active.test(y) && round[y] != 0 && (!by || round[y] < round[*by])) {
                by = y;
            }
        }
        for (const model::NodeId y : af.attackers(x)) {
            if (!by && active.test(y) && argu::sceptically_preferred(af, active, y, ws)) {
                by = y;
            }
        }
        if (by) {
            out += fmt::format("      {}'s {} is defeated by {}\n",
                               names[index_of(culture.nodes[x].role)], culture.node_name(x),
                               node_phrase(culture, *by, names));
        } else {
            out += fmt::format("      {}'s {} is undecided (a cycle of attacks)\n",
                               names[index_of(culture.nodes[x].role)], culture.node_name(x));
        }
    }
    return out;
}

} // namespace culture::expect
