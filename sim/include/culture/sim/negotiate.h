#pragma once
// From a culture to the simulator's verdicts: each boat of a trial is an agent drawn from the
// culture's population, and each pair of boats plays one privacy-aware dialogue on the culture's
// (first) motion, the lower-numbered boat proposing, both players with the same strategy and
// per-boat budget g. The verdict keeps the winner, omega's winner, whether the loser conceded,
// and z / 2g. The simulator sees nothing else of the culture.
//
// A culture the simulator cannot use is refused with a CultureError saying what is missing: no
// motion, or a population whose constraints reject every draw. A culture without a
// `population` block is drawn as `play` draws it (defaults, else uniform over each domain).
//
// The dialogues are played through the runtime's experiment API (culture/experiment): a
// Negotiator is a strategy and a budget on a shared, read-only experiment::Context, and each
// thread plays with its own experiment::Worker made from that context.

#include "culture/base/error.h"
#include "culture/experiment/experiment.h"
#include "culture/explain/transcript.h"
#include "culture/model/culture.h"
#include "culture/sim/verdict.h"

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace culture::sim {

// A culture the simulator cannot drive (no motion, an undrawable population): bad input, exit 1.
struct CultureError : base::InputError {
    using base::InputError::InputError;
};

// The simulator's experiment context: checks that the culture has what the simulator needs
// (CultureError otherwise) and that every strategy is known (base::UsageError listing the
// known ones), then builds the context with those strategies.
std::shared_ptr<const experiment::Context> make_context(const model::Culture& culture,
                                                        const std::vector<std::string>& strategies);

// The largest per-boat budget g: 2g (the rings of the activation radius, printed and stored)
// stays an int32.
inline constexpr std::int32_t kMaxBudget = 1'000'000'000;

class Negotiator {
  public:
    // `budget` is g, per boat (1..kMaxBudget); `strategy` must be one of the context's strategies.
    // Throws base::UsageError (strategy not in the context, budget <= 0).
    Negotiator(std::shared_ptr<const experiment::Context> context, const std::string& strategy,
               std::int32_t budget);
    // The same on a context of its own: make_context(culture, {strategy}).
    Negotiator(const model::Culture& culture, const std::string& strategy, std::int32_t budget);

    const experiment::Context& context() const { return *context_; }
    const model::Culture& culture() const { return context_->culture(); }
    std::int32_t budget() const { return budget_; }
    const std::string& strategy_name() const { return strategy_name_; }

    // Per-thread state of the dialogues: one experiment::Worker per thread on context().
    using Worker = experiment::Worker;

    // One dialogue: `pro` proposes, both with this negotiator's strategy and budget `budget`
    // (kUnlimitedBudget: an unrestricted dialogue). Returns the verdict (omega only if
    // `with_objective`: it is the expensive part); `cost` gets z.
    PairVerdict play(const model::Agent& pro, const model::Agent& opp, std::int32_t budget,
                     std::uint64_t dialogue_seed, Worker& worker, std::int32_t* cost = nullptr,
                     bool with_objective = true) const;

    // Seeds follow the one rule (culture/base/seeds.h); `trial_seed` is base::trial_seed(run
    // seed, trial), or the privacy experiment's seed.
    // The trial's boats: boat i is agent i of the trial (its Agent stream).
    std::vector<model::Agent> draw_boats(std::uint64_t trial_seed, std::uint32_t count) const;
    // One verdict per pair of `boats`: pair p's dialogue is seeded by the trial's BoatDialogue
    // stream, index p.
    Verdicts negotiate(const std::vector<model::Agent>& boats, std::uint64_t trial_seed,
                       Worker& worker) const;
    // The same dialogue as negotiate() for the pair (a, b), played move by move for its
    // explanation (slow path, for the replay).
    explain::Transcript transcript(const std::vector<model::Agent>& boats, std::uint32_t a,
                                   std::uint32_t b, std::uint64_t trial_seed) const;

  private:
    static std::uint64_t dialogue_seed(std::uint64_t trial_seed, std::uint32_t a, std::uint32_t b,
                                       std::uint32_t boats);
    std::shared_ptr<const experiment::Context> context_;
    std::string strategy_name_;
    const dialogue::Strategy* strategy_;
    std::int32_t budget_;
};

} // namespace culture::sim
