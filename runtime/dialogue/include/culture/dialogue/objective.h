#pragma once
// omega, the objectively fair outcome (REFERENCE.md): under full information, remove every
// verified fact whose verifier fails for the pair, then the proponent wins iff motion.H.pro is
// sceptically accepted under preferred semantics (computed by culture_argu).

#include "culture/dialogue/tables.h"

#include <memory>
#include <span>

namespace culture::dialogue {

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
