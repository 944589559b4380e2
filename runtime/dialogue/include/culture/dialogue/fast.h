#pragma once
// The fast path for experiments: the same dialogue game as Dialogue, with legality read from
// precomputed full-information verifier bits (vm::VerdictEvaluator) instead of running the VM
// against knowledge. The comment on Argument::hypothesis_discloses explains why both give the
// same dialogues; a unit test checks it on thousands of random ones. No allocation per dialogue.

#include "culture/dialogue/outcome.h"
#include "culture/dialogue/strategy.h"
#include "culture/dialogue/tables.h"

#include <array>
#include <optional>
#include <span>
#include <vector>

namespace culture::dialogue {

struct FastResult {
    Role winner = Role::Pro;
    EndKind end = EndKind::Convinced;
    std::uint32_t moves = 0;             // including the opening
    std::array<std::int32_t, 2> spent{}; // by role_index
    friend bool operator==(const FastResult&, const FastResult&) = default;
};

// The two players' descriptions, by role_index. Only strategies that read MoveContext::self
// need them; the legality of moves comes from the verifier bits alone.
using Descriptions = std::array<std::span<const model::Value>, 2>;

// Holds the scratch sets of one dialogue: use one FastDialogue per thread. Tables and
// strategies are read-only and may be shared by all threads.
class FastDialogue {
  public:
    // Throws std::invalid_argument if the culture has no such motion.
    explicit FastDialogue(const DialogueTables& tables,
                          std::optional<model::ArgumentId> motion = {});

    // One dialogue. `verdicts` are the pair's verifier bits; `seed` seeds the random strategy.
    FastResult play(std::span<const Word> verdicts, std::array<std::int32_t, 2> budgets,
                    const Strategy& pro, const Strategy& opp, std::uint64_t seed = 0,
                    Descriptions descriptions = {});

    // results[g] = play(verdicts, {g, g}, pro, opp, seed) for every g in [0, results.size()).
    // When both strategies are budget-blind, a dialogue played at budget g is exactly the one of
    // every budget up to the first budget at which some step's affordable choice would change
    // (computed while playing), so it is played once for that whole range.
    // Returns the number of dialogues actually played.
    std::uint32_t sweep(std::span<const Word> verdicts, const Strategy& pro, const Strategy& opp,
                        std::uint64_t seed, std::span<FastResult> results,
                        Descriptions descriptions = {});

    // The nodes of the last dialogue played, opening first.
    std::span<const NodeId> last_moves() const { return {path_.data(), path_length_}; }
    NodeId opening() const { return opening_; }

  private:
    // Plays one dialogue; if `next_budget` is set, also computes the smallest budget above the
    // common budget at which the path would change.
    FastResult run(std::span<const Word> verdicts, std::array<std::int32_t, 2> budgets,
                   const Strategy& pro, const Strategy& opp, std::uint64_t seed,
                   const Descriptions& descriptions, std::int64_t* next_budget);

    // The legal moves of one step: whether there are any, and how many are affordable.
    struct StepMoves {
        bool any_legal = false;
        std::uint32_t affordable = 0;
    };
    // One step's moves from the dense rows or from the adjacency lists; each lowers *change
    // (if given) to the smallest budget at which the affordable set would differ.
    StepMoves dense_moves(NodeId last, int mover, std::int64_t room, std::int32_t spent,
                          std::int64_t* change);
    StepMoves sparse_moves(NodeId last, int mover, std::int64_t room, std::int32_t spent,
                           std::int64_t* change);
    NodeId kth_affordable_bit(std::uint32_t k) const;
    // What uttering n costs the player `who` (0 = pro) now.
    std::int32_t cost_for(int who, NodeId n) const;

    const DialogueTables* tables_;
    NodeId opening_;
    std::uint32_t words_;
    // available = verifies & does not attack itself & not uttered & not attacked by an uttered node
    std::vector<Word> available_, uttered_, attacked_;
    std::vector<Word> legal_words_, affordable_words_; // scratch of one step (dense)
    std::array<std::vector<Word>, 2> disclosed_;
    std::vector<NodeId> affordable_, path_; // one step's affordable moves, listed; the moves
    std::uint32_t path_length_ = 0;
};

} // namespace culture::dialogue
