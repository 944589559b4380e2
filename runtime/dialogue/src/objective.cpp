#include "culture/dialogue/objective.h"

#include "culture/argu/acceptance.h"
#include "culture/argu/workspace.h"
#include "culture/dialogue/framework.h"
#include "culture/vm/verdicts.h"

#include <vector>

namespace culture::dialogue {

argu::Framework framework_of(const model::Culture& culture) {
    std::vector<argu::Attack> attacks;
    attacks.reserve(culture.node_attacks.size());
    for (const model::Attack& a : culture.node_attacks) {
        attacks.push_back({a.attacker, a.target});
    }
    return argu::Framework(static_cast<argu::NodeId>(culture.nodes.size()), attacks);
}

// Every argument whose verifier fails under full information goes, hypotheses included: a
// hypothesis its speaker may not raise (a self-check such as "my vessel is not brand new") is no
// reason at all once everything is known. In the paper's random cultures hypotheses always
// verify, so this is exactly its "remove the failing verified facts".
void remove_failing(std::span<const Word> verdicts, base::Bitset& active) {
    active.and_with(verdicts);
}

struct ObjectiveOracle::State {
    const DialogueTables* tables;
    const argu::Framework& framework; // the tables' own lists
    argu::Workspace workspace;
    base::Bitset active;
    vm::VerdictEvaluator evaluator;
    std::vector<Word> verdicts;

    explicit State(const DialogueTables& t)
        : tables(&t), framework(t.framework()), active(t.nodes(), true), evaluator(t.culture()),
          verdicts(t.words()) {}
};

ObjectiveOracle::ObjectiveOracle(const DialogueTables& tables)
    : state_(std::make_unique<State>(tables)) {}
ObjectiveOracle::~ObjectiveOracle() = default;
ObjectiveOracle::ObjectiveOracle(ObjectiveOracle&&) noexcept = default;
ObjectiveOracle& ObjectiveOracle::operator=(ObjectiveOracle&&) noexcept = default;

Role ObjectiveOracle::outcome(std::span<const Word> verdicts, NodeId opening) {
    State& s = *state_;
    s.active.set_all();
    remove_failing(verdicts, s.active);
    return argu::sceptically_preferred(s.framework, s.active, opening, s.workspace) ? Role::Pro
                                                                                    : Role::Opp;
}

Role ObjectiveOracle::outcome(std::span<const model::Value> pro, std::span<const model::Value> opp,
                              NodeId opening) {
    State& s = *state_;
    s.evaluator.evaluate(pro, opp, s.verdicts);
    return outcome(s.verdicts, opening);
}

} // namespace culture::dialogue
