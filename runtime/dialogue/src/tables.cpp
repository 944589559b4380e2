#include "culture/dialogue/tables.h"

namespace culture::dialogue {

DialogueTables::DialogueTables(const model::Culture& culture)
    : culture_(&culture), nodes_(static_cast<std::uint32_t>(culture.nodes.size())),
      words_(vm::words_for(culture.nodes.size())),
      feature_words_(vm::words_for(culture.features.size())), accounting_(culture.accounting) {
    attackers_.assign(std::size_t{nodes_} * words_, 0);
    targets_.assign(std::size_t{nodes_} * words_, 0);
    role_nodes_.assign(std::size_t{2} * words_, 0);
    self_attacking_.assign(words_, 0);
    discloses_.assign(std::size_t{nodes_} * feature_words_, 0);
    attacks_made_.assign(nodes_, 0);
    attacks_received_.assign(nodes_, 0);
    roles_.reserve(nodes_);
    node_cost_.reserve(nodes_);
    for (NodeId n = 0; n < nodes_; ++n) {
        Role r = culture.nodes[n].role;
        roles_.push_back(r);
        vm::set_bit(&role_nodes_[std::size_t(role_index(r)) * words_], n);
        node_cost_.push_back(culture.node_cost(n));
        for (model::FeatureId f : culture.node_discloses(n)) {
            vm::set_bit(&discloses_[std::size_t{n} * feature_words_], f);
        }
    }
    for (const model::Attack& a : culture.node_attacks) {
        vm::set_bit(&attackers_[std::size_t{a.target} * words_], a.attacker);
        vm::set_bit(&targets_[std::size_t{a.attacker} * words_], a.target);
        ++attacks_made_[a.attacker];
        ++attacks_received_[a.target];
        if (a.attacker == a.target) {
            vm::set_bit(self_attacking_.data(), a.attacker);
        }
    }
    feature_cost_.reserve(culture.features.size());
    for (const model::Feature& f : culture.features) {
        feature_cost_.push_back(f.cost);
    }
}

std::int32_t DialogueTables::cost(NodeId n, const Word* disclosed) const {
    if (accounting_ == model::Accounting::PerArgument) {
        return node_cost_[n];
    }
    std::int32_t total = 0;
    const Word* d = discloses(n);
    for (std::uint32_t w = 0; w < feature_words_; ++w) {
        vm::Word fresh = d[w] & ~disclosed[w];
        vm::for_each_bit(&fresh, 1,
                         [&](std::uint32_t bit) { total += feature_cost_[w * 64 + bit]; });
    }
    return total;
}

std::optional<NodeId> DialogueTables::opening(std::optional<model::ArgumentId> motion) const {
    const auto& args = culture_->arguments;
    if (motion) {
        if (*motion >= args.size() || !args[*motion].motion) {
            return std::nullopt;
        }
        return culture_->first_node(*motion);
    }
    for (model::ArgumentId a = 0; a < args.size(); ++a) {
        if (args[a].motion) {
            return culture_->first_node(a);
        }
    }
    return std::nullopt;
}

} // namespace culture::dialogue
