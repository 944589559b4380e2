#include "culture/experiment/experiment.h"

#include "culture/base/suggest.h"

#include <stdexcept>

namespace culture::experiment {

Context::Context(const model::Culture& culture, std::optional<model::ArgumentId> motion,
                 const std::vector<std::string>& strategies)
    : culture_(&culture), tables_(std::make_unique<dialogue::DialogueTables>(culture)),
      motion_(motion), names_(strategies.empty() ? dialogue::strategy_names() : strategies) {
    const std::optional<model::NodeId> opening = tables_->opening(motion);
    if (!opening) {
        throw std::invalid_argument(motion ? "the culture has no such motion"
                                           : "the culture has no motion");
    }
    opening_ = *opening;
    for (const std::string& name : names_) {
        std::unique_ptr<Strategy> s = dialogue::make_strategy(name, *tables_);
        if (!s) {
            throw std::invalid_argument(dialogue::unknown_strategy_message(name));
        }
        strategies_.push_back(std::move(s));
    }
}

Context::~Context() = default;

const Strategy& Context::strategy(std::string_view name) const {
    for (std::size_t i = 0; i < names_.size(); ++i) {
        if (names_[i] == name) {
            return *strategies_[i];
        }
    }
    std::string known;
    for (const std::string& n : names_) {
        known += known.empty() ? "" : ", ";
        known += n;
    }
    throw std::invalid_argument("unknown strategy '" + std::string(name) +
                                "': it was not built (built: " + known + ")" +
                                base::did_you_mean(name, names_));
}

Worker::Worker(const Context& context)
    : context_(&context), evaluator_(context.culture()), fast_(context.tables(), context.motion()),
      oracle_(context.tables()), verdicts_(context.words()), closed_(context.words()) {}

std::span<const Word> Worker::verdicts(std::span<const model::Value> pro,
                                       std::span<const model::Value> opp) {
    evaluator_.evaluate(pro, opp, verdicts_);
    return verdicts_;
}

void Worker::verdicts(std::span<const model::Value> pro, std::span<const model::Value> opp,
                      std::span<Word> out) {
    evaluator_.evaluate(pro, opp, out);
}

Role Worker::omega(std::span<const Word> verdicts) {
    return oracle_.outcome(verdicts, context_->opening());
}

FastResult Worker::play(std::span<const Word> verdicts, std::array<std::int32_t, 2> budgets,
                        const Strategy& pro, const Strategy& opp, std::uint64_t seed,
                        Descriptions descriptions) {
    return fast_.play(verdicts, budgets, pro, opp, seed, descriptions);
}

FastResult Worker::play_unrestricted(std::span<const Word> verdicts, const Strategy& pro,
                                     const Strategy& opp, std::uint64_t seed,
                                     Descriptions descriptions) {
    return fast_.play(verdicts, {dialogue::kUnlimitedBudget, dialogue::kUnlimitedBudget}, pro, opp,
                      seed, descriptions);
}

std::uint32_t Worker::sweep(std::span<const Word> verdicts, const Strategy& pro,
                            const Strategy& opp, std::uint64_t seed, std::span<FastResult> results,
                            Descriptions descriptions) {
    return fast_.sweep(verdicts, pro, opp, seed, results, descriptions);
}

void Worker::audit_last(const FastResult& result, const Word* verdicts,
                        std::span<std::int64_t> counts) {
    const model::Culture& c = context_->culture();
    const std::span<const model::NodeId> moves = last_moves();
    if (moves.empty()) { // the opening itself was unaffordable
        counts[2 * c.nodes[context_->opening()].argument] += 1;
        return;
    }
    counts[2 * c.nodes[moves.back()].argument + 1] += 1;
    if (result.end != dialogue::EndKind::Conceded) {
        return;
    }
    const dialogue::DialogueTables& t = context_->tables();
    // Closed: uttered or attacked by an uttered move. The scratch set is all zero between
    // calls, so this costs the moves' attacks, not the nodes.
    Word* closed = closed_.data();
    for (model::NodeId u : moves) {
        base::set_bit(closed, u);
        for (model::NodeId hit : t.targets(u)) {
            base::set_bit(closed, hit);
        }
    }
    const Word* own = t.role_nodes(moves.size() % 2 == 1 ? Role::Opp : Role::Pro);
    for (model::NodeId n : t.attackers(moves.back())) {
        if (base::test_bit(own, n) && base::test_bit(verdicts, n) &&
            !base::test_bit(t.self_attacking(), n) && !base::test_bit(closed, n)) {
            counts[2 * c.nodes[n].argument] += 1;
        }
    }
    for (model::NodeId u : moves) {
        base::clear_bit(closed, u);
        for (model::NodeId hit : t.targets(u)) {
            base::clear_bit(closed, hit);
        }
    }
}

} // namespace culture::experiment
