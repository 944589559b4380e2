#include "culture/dialogue/objective.h"

#include "culture/argu/acceptance.h"
#include "culture/argu/framework.h"
#include "culture/argu/workspace.h"
#include "culture/vm/verdicts.h"

namespace culture::dialogue {

struct ObjectiveOracle::State {
    const DialogueTables* tables;
    argu::Framework framework;
    argu::Workspace workspace;
    argu::Bitset active;
    vm::VerdictEvaluator evaluator;
    std::vector<Word> verdicts;
    std::vector<NodeId> facts;

    explicit State(const DialogueTables& t)
        : tables(&t), framework(argu::Framework::from_culture(t.culture())),
          active(t.nodes(), true), evaluator(t.culture()), verdicts(t.words()) {
        const auto& nodes = t.culture().nodes;
        for (NodeId n = 0; n < nodes.size(); ++n) {
            if (nodes[n].form == model::Form::Fact) {
                facts.push_back(n);
            }
        }
    }
};

ObjectiveOracle::ObjectiveOracle(const DialogueTables& tables)
    : state_(std::make_unique<State>(tables)) {}
ObjectiveOracle::~ObjectiveOracle() = default;
ObjectiveOracle::ObjectiveOracle(ObjectiveOracle&&) noexcept = default;
ObjectiveOracle& ObjectiveOracle::operator=(ObjectiveOracle&&) noexcept = default;

Role ObjectiveOracle::outcome(std::span<const Word> verdicts, NodeId opening) {
    State& s = *state_;
    s.active.set_all();
    for (NodeId f : s.facts) {
        if (!vm::test_bit(verdicts.data(), f)) {
            s.active.reset(f);
        }
    }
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
