#include "culture/sim/negotiate.h"

#include "culture/agents/population.h"
#include "culture/base/rng.h"
#include "culture/dialogue/dialogue.h"
#include "culture/repl/transcript.h"

#include <algorithm>
#include <string>

namespace culture::sim {

std::uint64_t trial_seed(std::uint64_t seed, std::uint64_t trial, std::uint64_t stream) {
    std::uint64_t x = seed;
    std::uint64_t h = base::splitmix64(x);
    x = h ^ (trial * 0x9e3779b97f4a7c15ULL);
    h = base::splitmix64(x);
    x = h ^ (stream * 0xc2b2ae3d27d4eb4fULL);
    return base::splitmix64(x);
}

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
    if (!culture.population.declared) {
        throw CultureError("culture '" + culture.name +
                           "' declares no population: the simulator draws its boats from one "
                           "(add a `population { ... }` block)");
    }
    return culture;
}

} // namespace

Negotiator::Negotiator(const model::Culture& culture, const std::string& strategy,
                       std::int32_t budget)
    : culture_(&usable(culture)), strategy_name_(strategy), budget_(budget), tables_(culture) {
    if (budget <= 0 || budget == dialogue::kUnlimitedBudget) {
        throw std::invalid_argument("the per-boat budget g must be a positive integer (the "
                                    "activation radius divides by 2g)");
    }
    strategy_ = dialogue::make_strategy(strategy, tables_);
    if (!strategy_) {
        std::string known;
        for (const std::string& name : dialogue::strategy_names()) {
            known += (known.empty() ? "" : ", ") + name;
        }
        throw std::invalid_argument("unknown strategy '" + strategy + "' (strategies: " + known +
                                    ")");
    }
    opening_ = *tables_.opening();
    // A population that cannot be drawn is refused now, not in the middle of a study.
    (void)draw_boats(0, 0, 1);
}

Negotiator::~Negotiator() = default;

Negotiator::Worker::Worker(const Negotiator& n)
    : evaluator_(n.culture()), dialogue_(n.tables_), oracle_(n.tables_), bits_(evaluator_.words()) {
}

Negotiator::Worker::~Worker() = default;

std::vector<model::Agent> Negotiator::draw_boats(std::uint64_t seed, std::uint64_t trial,
                                                 std::uint32_t count) const {
    std::vector<model::Agent> boats;
    boats.reserve(count);
    for (std::uint32_t i = 0; i < count; ++i) {
        // The project's seeding rule: boat i is agent i of the trial (agents::agent_seed).
        auto drawn = agents::draw_agent(*culture_, "boat" + std::to_string(i), seed, trial, i);
        if (auto* error = std::get_if<agents::SpecError>(&drawn)) {
            throw CultureError("culture '" + culture_->name +
                               "': its population cannot be drawn: " + error->message);
        }
        boats.push_back(std::get<model::Agent>(std::move(drawn)));
    }
    return boats;
}

std::uint64_t Negotiator::dialogue_seed(std::uint64_t seed, std::uint64_t trial, std::uint32_t a,
                                        std::uint32_t b, std::uint32_t boats) const {
    return trial_seed(seed, trial, 1'000'000 + pair_index(a, b, boats));
}

PairVerdict Negotiator::play(const model::Agent& pro, const model::Agent& opp, std::int32_t budget,
                             std::uint64_t dialogue_seed, Worker& w, std::int32_t* cost,
                             bool with_objective) const {
    w.evaluator_.evaluate(pro.values, opp.values, w.bits_);
    const dialogue::FastResult r = w.dialogue_.play(
        w.bits_, {budget, budget}, *strategy_, *strategy_, dialogue_seed, {pro.values, opp.values});
    PairVerdict v;
    v.winner = r.winner == model::Role::Pro ? 0 : 1;
    if (with_objective) {
        v.objective = w.oracle_.outcome(w.bits_, opening_) == model::Role::Pro ? 0 : 1;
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

Verdicts Negotiator::negotiate(const std::vector<model::Agent>& boats, std::uint64_t seed,
                               std::uint64_t trial, Worker& w) const {
    const auto n = static_cast<std::uint32_t>(boats.size());
    Verdicts verdicts(pair_count(n));
    for (std::uint32_t a = 0; a < n; ++a) {
        for (std::uint32_t b = a + 1; b < n; ++b) {
            verdicts[pair_index(a, b, n)] =
                play(boats[a], boats[b], budget_, dialogue_seed(seed, trial, a, b, n), w);
        }
    }
    return verdicts;
}

explain::Transcript Negotiator::transcript(const std::vector<model::Agent>& boats, std::uint32_t a,
                                           std::uint32_t b, std::uint64_t seed,
                                           std::uint64_t trial) const {
    dialogue::DialogueConfig config;
    config.seed = dialogue_seed(seed, trial, a, b, static_cast<std::uint32_t>(boats.size()));
    dialogue::Dialogue d(tables_, dialogue::make_player(boats[a], budget_, strategy_.get()),
                         dialogue::make_player(boats[b], budget_, strategy_.get()), config);
    d.run();
    return repl::transcript_of(d, repl::explain_player(boats[a], budget_, strategy_name_),
                               repl::explain_player(boats[b], budget_, strategy_name_));
}

} // namespace culture::sim
