#include "culture/dialogue/objective.h"

#include "culture/argu/acceptance.h"
#include "culture/argu/workspace.h"
#include "culture/dialogue/framework.h"
#include "culture/vm/verdicts.h"

#include <algorithm>
#include <climits>
#include <cstdint>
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

std::vector<std::uint32_t> grounded_rounds(const argu::Framework& af, const base::Bitset& active) {
    const std::uint32_t n = af.size();
    std::vector<std::uint32_t> round(n, 0);
    std::vector<bool> out(n, false);
    for (std::uint32_t k = 1;; ++k) {
        std::vector<NodeId> accepted;
        for (NodeId x = 0; x < n; ++x) {
            if (!active.test(x) || round[x] != 0 || out[x]) {
                continue;
            }
            bool defended = true;
            for (const NodeId a : af.attackers(x)) {
                if (active.test(a) && !out[a]) {
                    defended = false;
                    break;
                }
            }
            if (defended) {
                accepted.push_back(x);
            }
        }
        if (accepted.empty()) {
            return round;
        }
        for (const NodeId x : accepted) {
            round[x] = k;
        }
        for (const NodeId x : accepted) {
            for (const NodeId t : af.targets(x)) {
                out[t] = true;
            }
        }
    }
}

Decision ObjectiveOracle::decide(std::span<const Word> verdicts, NodeId opening) {
    State& s = *state_;
    Decision d{outcome(verdicts, opening), std::nullopt};
    const argu::Framework& af = s.framework;
    const std::vector<std::uint32_t> round = grounded_rounds(af, s.active);
    // Earlier grounded rounds first, nodes outside the grounded extension last.
    auto earlier = [&](NodeId a, NodeId b) {
        const std::uint32_t ra = round[a] == 0 ? UINT32_MAX : round[a];
        const std::uint32_t rb = round[b] == 0 ? UINT32_MAX : round[b];
        return ra != rb ? ra < rb : a < b;
    };
    std::vector<NodeId> attackers; // of the motion, for this pair
    for (const NodeId a : af.attackers(opening)) {
        if (s.active.test(a)) {
            attackers.push_back(a);
        }
    }
    if (d.winner == Role::Opp) {
        std::sort(attackers.begin(), attackers.end(), earlier);
        for (const NodeId a : attackers) {
            if (round[a] != 0 || argu::credulously_preferred(af, s.active, a, s.workspace)) {
                d.witness = a;
                return d;
            }
        }
        return d;
    }
    std::vector<NodeId> defenders;
    for (const NodeId a : attackers) {
        for (const NodeId x : af.attackers(a)) {
            if (s.active.test(x)) {
                defenders.push_back(x);
            }
        }
    }
    std::sort(defenders.begin(), defenders.end(), earlier);
    defenders.erase(std::unique(defenders.begin(), defenders.end()), defenders.end());
    std::size_t best = 0;
    for (const NodeId x : defenders) {
        std::size_t defeats = 0;
        for (const NodeId a : attackers) {
            defeats += af.attacks(x, a) ? 1U : 0U;
        }
        if (defeats > best &&
            (round[x] != 0 || argu::sceptically_preferred(af, s.active, x, s.workspace))) {
            best = defeats;
            d.witness = x;
        }
    }
    return d;
}

Decision ObjectiveOracle::decide(std::span<const model::Value> pro,
                                 std::span<const model::Value> opp, NodeId opening) {
    State& s = *state_;
    s.evaluator.evaluate(pro, opp, s.verdicts);
    return decide(s.verdicts, opening);
}

const base::Bitset& ObjectiveOracle::active() const {
    return state_->active;
}

} // namespace culture::dialogue
