#pragma once
// The experiment context: everything an experiment (the benchmarks, the culture study, the boat
// simulator) needs to play dialogues on one culture and judge them, wired once.
//
// Threading contract:
//  - Context is the shared part of one culture: the dialogue tables, the opening move and the
//    strategies, built once by the constructor. After construction it is never modified, so
//    any number of threads may use one Context (and the strategies it hands out) at once.
//    The culture must outlive the Context, and the Context every Worker made from it.
//  - Worker holds the scratch state of one thread: the verifier VM's stack, the fast dialogue's
//    sets and the argumentation solver's workspace. A Worker is used by one thread at a time;
//    make one per thread. Workers never allocate per dialogue.
//  - Results depend only on the inputs (the pair, budgets, strategies, seed), never on which
//    Worker or thread computed them: splitting pairs over threads gives the single-threaded
//    results. Seeds for agents come from agents::agent_seed, seeds for dialogues from the caller.

#include "culture/dialogue/fast.h"
#include "culture/dialogue/objective.h"
#include "culture/dialogue/strategy.h"
#include "culture/dialogue/tables.h"
#include "culture/model/culture.h"
#include "culture/vm/verdicts.h"

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace culture::experiment {

using base::Word;
using dialogue::FastResult;
using dialogue::Role;
using dialogue::Strategy;

// A pair's descriptions, by role_index (proponent first).
using Descriptions = dialogue::Descriptions;

class Context {
  public:
    // Builds the tables and the named strategies (every registered strategy when `strategies`
    // is empty). Throws std::invalid_argument if the culture has no such motion (or no motion at
    // all), a cost is negative, or a strategy name is unknown.
    explicit Context(const model::Culture& culture, std::optional<model::ArgumentId> motion = {},
                     const std::vector<std::string>& strategies = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    const model::Culture& culture() const { return *culture_; }
    const dialogue::DialogueTables& tables() const { return *tables_; }
    std::optional<model::ArgumentId> motion() const { return motion_; }
    // The opening node: motion.H.pro.
    model::NodeId opening() const { return opening_; }
    // Words of a verifier bitset (one bit per expanded node).
    std::uint32_t words() const { return tables_->words(); }

    // The strategy built for this culture under `name`; throws std::invalid_argument (listing
    // the names there are) if it was not built.
    const Strategy& strategy(std::string_view name) const;
    std::span<const std::string> strategy_names() const { return names_; }

  private:
    const model::Culture* culture_;
    std::unique_ptr<dialogue::DialogueTables> tables_;
    std::optional<model::ArgumentId> motion_;
    model::NodeId opening_ = 0;
    std::vector<std::string> names_;
    std::vector<std::unique_ptr<Strategy>> strategies_;
};

class Worker {
  public:
    explicit Worker(const Context& context);

    const Context& context() const { return *context_; }

    // The ordered pair's verifier bits under full information (bit n: node n's verifier holds
    // with self = the agent playing its role). The span is this Worker's buffer, valid until the
    // next call to verdicts().
    std::span<const Word> verdicts(std::span<const model::Value> pro,
                                   std::span<const model::Value> opp);
    // The same into a caller's buffer of context().words() words (to keep many pairs' bits).
    void verdicts(std::span<const model::Value> pro, std::span<const model::Value> opp,
                  std::span<Word> out);

    // omega, the objectively fair outcome of a pair, from its verifier bits.
    Role omega(std::span<const Word> verdicts);

    // One dialogue with budgets {pro, opp}; `seed` seeds the random strategy.
    FastResult play(std::span<const Word> verdicts, std::array<std::int32_t, 2> budgets,
                    const Strategy& pro, const Strategy& opp, std::uint64_t seed,
                    Descriptions descriptions = {});
    // The dialogue without budgets (the unrestricted game).
    FastResult play_unrestricted(std::span<const Word> verdicts, const Strategy& pro,
                                 const Strategy& opp, std::uint64_t seed,
                                 Descriptions descriptions = {});
    // results[g] = play(verdicts, {g, g}, ...) for every g in [0, results.size()): the budget
    // sweep 0..G, sharing dialogue prefixes where that is exact. Returns the number of
    // dialogues actually played.
    std::uint32_t sweep(std::span<const Word> verdicts, const Strategy& pro, const Strategy& opp,
                        std::uint64_t seed, std::span<FastResult> results,
                        Descriptions descriptions = {});

    // The nodes of the last dialogue played, opening first.
    std::span<const model::NodeId> last_moves() const { return fast_.last_moves(); }

    // The author's audit of the last dialogue played (`culture study culture`, the playground's
    // audit), `result` its result and `verdicts` its pair's bits, added to `counts`
    // ([argument][2], culture().arguments.size() * 2): +1 at [a][1] for the argument of the
    // unanswered last move, which decided it; if the dialogue was conceded, +1 at [a][0] for
    // every legal move the loser could not afford (a reason it could not give). A dialogue
    // whose opening itself was unaffordable counts the motion at [motion][0].
    void audit_last(const FastResult& result, const Word* verdicts, std::span<std::int64_t> counts);

  private:
    const Context* context_;
    vm::VerdictEvaluator evaluator_;
    dialogue::FastDialogue fast_;
    dialogue::ObjectiveOracle oracle_;
    std::vector<Word> verdicts_;
    std::vector<Word> closed_; // audit_last's scratch, all zero between calls
};

} // namespace culture::experiment
