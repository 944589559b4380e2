#pragma once
// omega, the objectively fair outcome: under full information, remove every expanded argument
// whose verifier fails for the pair (the paper says verified facts; this project also removes
// hypotheses whose self-check fails, which coincides with it when hypotheses always verify, as
// in the paper's random cultures), then the proponent wins iff motion.H.pro is sceptically
// accepted under preferred semantics (computed by culture_argu).

#include "culture/dialogue/tables.h"

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace culture::base {
class Bitset;
}
namespace culture::argu {
class Framework;
}

namespace culture::dialogue {

// The pair's framework under full information: every node set in `active` whose verifier bit in
// `verdicts` is clear is reset. Shared by omega and the REPL's pair queries.
void remove_failing(std::span<const Word> verdicts, base::Bitset& active);

// omega with its witness, the argument that decides it (runtime/SEMANTICS.md, section 4):
//   the opponent wins: an active attacker of the motion's H.pro that is accepted: the grounded
//     one accepted in the earliest round (grounded_rounds), else one in some preferred
//     extension; what defeats the motion;
//   the proponent wins: of the proponent's active nodes that attack an active attacker of the
//     motion and are sceptically accepted, the one attacking the most attackers (then the
//     earliest grounded round): what defends it.
// Ties go to the lowest id. nullopt when nothing attacks the motion for the pair (or, rarely,
// when no single node fits: the motion undecided, or defended only by several together).
// Earliest rounds, because a node accepted late stands only thanks to earlier ones: in the
// seat culture Older.H.opp is accepted once WorseHealth's nodes have removed its attackers, so
// WorseHealth decides.
struct Decision {
    Role winner = Role::Pro;
    std::optional<NodeId> witness;
};

// The grounded labelling by rounds: for each node, 1 + the round in which it is accepted (round
// 0: no active attacker; round k: every active attacker is attacked by a node of an earlier
// round), 0 when it is not in the grounded extension or not active.
std::vector<std::uint32_t> grounded_rounds(const argu::Framework& af, const base::Bitset& active);

// Holds the argumentation solver's workspace: use one oracle per thread.
class ObjectiveOracle {
  public:
    explicit ObjectiveOracle(const DialogueTables& tables);
    ~ObjectiveOracle();
    ObjectiveOracle(ObjectiveOracle&&) noexcept;
    ObjectiveOracle& operator=(ObjectiveOracle&&) noexcept;

    // omega for a pair given its full-information verifier bits (vm::VerdictEvaluator).
    Role outcome(std::span<const Word> verdicts, NodeId opening);
    // omega from the two descriptions.
    Role outcome(std::span<const model::Value> pro, std::span<const model::Value> opp,
                 NodeId opening);

    // omega and its witness (slower than outcome: a few acceptance queries more).
    Decision decide(std::span<const Word> verdicts, NodeId opening);
    Decision decide(std::span<const model::Value> pro, std::span<const model::Value> opp,
                    NodeId opening);
    // The pair's framework of the last outcome or decide: which nodes were not removed.
    const base::Bitset& active() const;

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace culture::dialogue
