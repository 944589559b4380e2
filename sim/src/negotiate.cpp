#include "culture/sim/negotiate.h"

#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/base/seeds.h"
#include "culture/dialogue/dialogue.h"
#include "culture/explain/of_dialogue.h"

#include <algorithm>
#include <fmt/format.h>
#include <string>

namespace culture::sim {

namespace {

const model::Culture& usable(const model::Culture& culture) {
    bool has_motion = false;
    for (const model::Argument& a : culture.arguments) {
        has_motion = has_motion || a.motion;
    }
    if (!has_motion) {
        throw CultureError("culture '" + culture.name +
                           "' has no motion: the boats need one to dispute right of way");
    }
    // Without a `population` block boats are drawn as everywhere else: each feature at its
    // default or else uniformly over its domain (runtime/SEMANTICS.md, section 6).
    return culture;
}

} // namespace

std::shared_ptr<const experiment::Context>
make_context(const model::Culture& culture, const std::vector<std::string>& strategies) {
    const std::vector<std::string> known = dialogue::strategy_names();
    for (const std::string& name : strategies) {
        if (std::find(known.begin(), known.end(), name) == known.end()) {
            throw base::UsageError(dialogue::unknown_strategy_message(name));
        }
    }
    return std::make_shared<const experiment::Context>(usable(culture), std::nullopt, strategies);
}

Negotiator::Negotiator(std::shared_ptr<const experiment::Context> context,
                       const std::string& strategy, std::int32_t budget)
    : context_(std::move(context)), strategy_name_(strategy),
      strategy_(&context_->strategy(strategy)), budget_(budget) {
    if (budget <= 0 || budget > kMaxBudget) {
        throw base::UsageError(fmt::format("budget g = {}: the per-boat budget must be 1..{} (the "
                                           "activation radius divides by 2g)",
                                           budget, kMaxBudget));
    }
    // A population that cannot be drawn is refused now, not in the middle of a study.
    (void)draw_boats(0, 1);
}

Negotiator::Negotiator(const model::Culture& culture, const std::string& strategy,
                       std::int32_t budget)
    : Negotiator(make_context(culture, {strategy}), strategy, budget) {}

std::vector<model::Agent> Negotiator::draw_boats(std::uint64_t trial_seed,
                                                 std::uint32_t count) const {
    std::vector<model::Agent> boats;
    boats.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        // The project's seeding rule: boat i is agent i of the trial (agents::agent_seed).
        base::Rng rng(base::stream_seed(trial_seed, base::TrialStream::Agent, i));
        auto drawn = agents::draw_agent(culture(), "boat" + std::to_string(i), rng);
        if (auto* error = std::get_if<agents::SpecError>(&drawn)) {
            throw CultureError("culture '" + culture().name +
                               "': its population cannot be drawn: " + error->message);
        }
        boats.push_back(std::get<model::Agent>(std::move(drawn)));
    }
    return boats;
}

std::uint64_t Negotiator::dialogue_seed(std::uint64_t trial_seed, std::uint32_t a, std::uint32_t b,
                                        std::uint32_t boats) {
    return base::stream_seed(trial_seed, base::TrialStream::BoatDialogue, pair_index(a, b, boats));
}

PairVerdict Negotiator::play(const model::Agent& pro, const model::Agent& opp, std::int32_t budget,
                             std::uint64_t dialogue_seed, Worker& w, std::int32_t* cost,
                             bool with_objective) const {
    const std::span<const base::Word> bits = w.verdicts(pro.values, opp.values);
    const dialogue::FastResult r = w.play(bits, {budget, budget}, *strategy_, *strategy_,
                                          dialogue_seed, {pro.values, opp.values});
    PairVerdict v;
    v.winner = r.winner == model::Role::Pro ? 0 : 1;
    if (with_objective) {
        v.objective = w.omega(bits) == model::Role::Pro ? 0 : 1;
    }
    v.conceded = r.end == dialogue::EndKind::Conceded;
    const std::int32_t z = r.spent[0] + r.spent[1];
    v.spent_share = budget == dialogue::kUnlimitedBudget
                        ? 0.0
                        : std::min(1.0, static_cast<double>(z) / (2.0 * budget));
    if (cost != nullptr) {
        *cost = z;
    }
    return v;
}

Verdicts Negotiator::negotiate(const std::vector<model::Agent>& boats, std::uint64_t trial_seed,
                               Worker& w) const {
    const auto n = static_cast<std::uint32_t>(boats.size());
    Verdicts verdicts(pair_count(n));
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b = a + 1; b < n; ++b) {
            verdicts[pair_index(a, b, n)] =
                play(boats[a], boats[b], budget_, dialogue_seed(trial_seed, a, b, n), w);
        }
    }
    return verdicts;
}

explain::Transcript Negotiator::transcript(const std::vector<model::Agent>& boats, std::uint32_t a,
                                           std::uint32_t b, std::uint64_t trial_seed) const {
    dialogue::DialogueConfig config;
    config.seed = dialogue_seed(trial_seed, a, b, static_cast<std::uint32_t>(boats.size()));
    dialogue::Dialogue d(context_->tables(), dialogue::make_player(boats[a], budget_, strategy_),
                         dialogue::make_player(boats[b], budget_, strategy_), config);
    d.run();
    return explain::transcript_of(d, explain::explain_player(boats[a], budget_, strategy_name_),
                                  explain::explain_player(boats[b], budget_, strategy_name_));
}

} // namespace culture::sim
