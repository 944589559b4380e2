// The knowledge-based dialogue: legality is decided by running each candidate's verifier on the
// VM against the mover's knowledge of its adversary.

#include "culture/dialogue/dialogue.h"

#include "culture/dialogue/objective.h"

#include <fmt/format.h>
#include <stdexcept>

namespace culture::dialogue {

namespace {

std::string role_label(Role r) {
    return std::string(model::role_name(r));
}

} // namespace

Dialogue::Dialogue(const DialogueTables& tables, Player pro, Player opp, DialogueConfig config)
    : tables_(&tables), players_{std::move(pro), std::move(opp)}, config_(config),
      rng_(config.seed) {
    const model::Culture& c = tables.culture();
    auto opening = tables.opening(config.motion);
    if (!opening) {
        throw std::invalid_argument(config.motion
                                        ? fmt::format("argument {} is not a motion", *config.motion)
                                        : std::string("the culture declares no motion"));
    }
    opening_ = *opening;
    for (const Player& p : players_) {
        if (p.description.size() != c.features.size()) {
            throw std::invalid_argument(fmt::format("player '{}' has {} values for {} features",
                                                    p.name, p.description.size(),
                                                    c.features.size()));
        }
    }
    uttered_.assign(tables.words(), 0);
    attacked_.assign(tables.words(), 0);
    for (auto& d : disclosed_) {
        d.assign(tables.feature_words(), 0);
    }
    knowledge_ = {Knowledge(c.features.size()), Knowledge(c.features.size())};
    stack_.resize(vm::max_stack(c));
    // The proponent's opening is forced; it is only refused when the proponent cannot afford it.
    if (std::int64_t{spent_[0]} + cost_of(opening_) > players_[0].budget) {
        end_ = EndKind::Conceded;
        return;
    }
    utter(opening_);
    settle();
}

std::optional<Role> Dialogue::winner() const {
    if (!end_) {
        return std::nullopt;
    }
    return model::adversary(mover_);
}

std::int32_t Dialogue::cost_of(NodeId n) const {
    return tables_->cost(n, disclosed_[idx(mover_)].data());
}

bool Dialogue::verifies_for_mover(NodeId n) const {
    const model::Culture& c = tables_->culture();
    return vm::evaluate(c, c.node_chunk(n), players_[idx(mover_)].description,
                        knowledge_[idx(mover_)].view(), stack_) == vm::Truth::True;
}

std::vector<NodeId> Dialogue::legal_moves() const {
    std::vector<NodeId> out;
    if (end_ || moves_.empty()) {
        return out;
    }
    const DialogueTables& t = *tables_;
    const Word* own = t.role_nodes(mover_);
    // Attackers come ascending, so the moves are listed in node order.
    for (NodeId n : t.attackers(last_move())) {
        if (base::test_bit(own, n) && !base::test_bit(uttered_.data(), n) &&
            !base::test_bit(attacked_.data(), n) && !base::test_bit(t.self_attacking(), n) &&
            verifies_for_mover(n)) {
            out.push_back(n);
        }
    }
    return out;
}

std::vector<NodeId> Dialogue::affordable_moves() const {
    std::vector<NodeId> out;
    for (NodeId n : legal_moves()) {
        if (std::int64_t{spent_[idx(mover_)]} + cost_of(n) <= budget(mover_)) {
            out.push_back(n);
        }
    }
    return out;
}

std::optional<std::string> Dialogue::why_not(NodeId n) const {
    const DialogueTables& t = *tables_;
    const model::Culture& c = t.culture();
    if (end_) {
        return std::string("the dialogue has ended");
    }
    if (n >= t.nodes()) {
        return fmt::format("there is no node {} ({} nodes)", n, t.nodes());
    }
    const std::string name = c.node_name(n);
    if (t.role(n) != mover_) {
        return fmt::format("{} is the {}'s argument, and the {} is to move", name,
                           role_label(t.role(n)), role_label(mover_));
    }
    if (base::test_bit(uttered_.data(), n)) {
        return fmt::format("{} was already uttered", name);
    }
    if (!t.attacks(n, last_move())) {
        return fmt::format("{} does not attack the last move, {}", name, c.node_name(last_move()));
    }
    if (base::test_bit(t.self_attacking(), n)) {
        return fmt::format("{} attacks itself", name);
    }
    if (base::test_bit(attacked_.data(), n)) {
        for (const MoveRecord& m : moves_) {
            if (t.attacks(m.node, n)) {
                return fmt::format("{} is attacked by {}, already uttered", name,
                                   c.node_name(m.node));
            }
        }
    }
    if (!verifies_for_mover(n)) {
        return fmt::format("the verifier of {} does not hold for the {} ('{}')", name,
                           role_label(mover_), c.chunks[c.node_chunk(n)].label);
    }
    std::int32_t cost = cost_of(n);
    if (std::int64_t{spent_[idx(mover_)]} + cost > budget(mover_)) {
        return fmt::format("{} costs {}, but the {} has only {} of its budget left", name, cost,
                           role_label(mover_), remaining(mover_));
    }
    return std::nullopt;
}

std::optional<std::string> Dialogue::play(NodeId n) {
    if (auto reason = why_not(n)) {
        return reason;
    }
    utter(n);
    settle();
    return std::nullopt;
}

MoveContext Dialogue::context() const {
    MoveContext ctx;
    ctx.tables = tables_;
    ctx.mover = mover_;
    ctx.last = last_move();
    ctx.uttered = uttered_.data();
    ctx.attacked = attacked_.data();
    ctx.disclosed = {disclosed_[0].data(), disclosed_[1].data()};
    ctx.spent = spent_;
    ctx.budget = {players_[0].budget, players_[1].budget};
    ctx.self = players_[idx(mover_)].description;
    return ctx;
}

std::optional<NodeId> Dialogue::step() {
    const Strategy* strategy = players_[idx(mover_)].strategy;
    if (end_ || strategy == nullptr) {
        return std::nullopt;
    }
    std::vector<NodeId> options = affordable_moves();
    NodeId chosen = strategy->choose(context(), options, rng_);
    utter(chosen);
    settle();
    return chosen;
}

void Dialogue::run() {
    while (!end_) {
        if (!step()) {
            throw std::logic_error(
                fmt::format("the {} has no strategy to run the dialogue with", role_label(mover_)));
        }
    }
}

void Dialogue::utter(NodeId n) {
    const DialogueTables& t = *tables_;
    const model::Culture& c = t.culture();
    const std::size_t speaker = idx(mover_);
    const std::size_t listener = idx(model::adversary(mover_));
    MoveRecord record;
    record.node = n;
    record.mover = mover_;
    record.cost = cost_of(n);
    spent_[speaker] += record.cost;
    record.spent_after = spent_[speaker];
    for (model::FeatureId f : c.node_discloses(n)) {
        model::Value v = players_[speaker].description[f];
        bool fresh = !base::test_bit(disclosed_[speaker].data(), f);
        base::set_bit(disclosed_[speaker].data(), f);
        knowledge_[listener].learn(f, v);
        record.disclosed.push_back({f, v, fresh});
    }
    base::set_bit(uttered_.data(), n);
    for (NodeId hit : t.targets(n)) {
        base::set_bit(attacked_.data(), hit);
    }
    moves_.push_back(std::move(record));
    mover_ = model::adversary(mover_);
}

void Dialogue::settle() {
    std::vector<NodeId> legal = legal_moves();
    if (legal.empty()) {
        end_ = EndKind::Convinced;
        return;
    }
    for (NodeId n : legal) {
        if (std::int64_t{spent_[idx(mover_)]} + cost_of(n) <= budget(mover_)) {
            return;
        }
    }
    end_ = EndKind::Conceded;
}

Outcome Dialogue::outcome() const {
    Outcome o;
    o.winner = model::adversary(mover_);
    o.end = end_.value_or(EndKind::Convinced);
    o.moves = moves_;
    o.spent = spent_;
    if (config_.objective && end_) {
        ObjectiveOracle oracle(*tables_);
        o.objective = oracle.outcome(players_[0].description, players_[1].description, opening_);
    }
    return o;
}

Outcome play(const model::Culture& culture, const Player& pro, const Player& opp,
             const DialogueConfig& config) {
    DialogueTables tables(culture);
    Dialogue d(tables, pro, opp, config);
    d.run();
    return d.outcome();
}

} // namespace culture::dialogue
