#pragma once
// omega, the objectively fair outcome: under full information, remove every expanded argument
// whose verifier fails for the pair (the paper says verified facts; this project also removes
// hypotheses whose self-check fails, which coincides with it when hypotheses always verify, as
// in the paper's random cultures), then the proponent wins iff motion.H.pro is sceptically
// accepted under preferred semantics (computed by culture_argu).

#include "culture/dialogue/tables.h"

#include <memory>
#include <span>

namespace culture::base {
class Bitset;
}

namespace culture::dialogue {

// The pair's framework under full information: every node set in `active` whose verifier bit in
// `verdicts` is clear is reset. Shared by omega and the REPL's pair queries.
void remove_failing(std::span<const Word> verdicts, base::Bitset& active);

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

  private:
    struct State;
    std::unique_ptr<State> state_;
};

} // namespace culture::dialogue
