#include "culture/dialogue/tables.h"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace culture::dialogue {

DialogueTables::DialogueTables(const model::Culture& culture)
    : culture_(&culture), nodes_(static_cast<std::uint32_t>(culture.nodes.size())),
      words_(base::words_for(culture.nodes.size())),
      feature_words_(base::words_for(culture.features.size())), accounting_(culture.accounting) {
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
        base::set_bit(&role_nodes_[std::size_t(role_index(r)) * words_], n);
        node_cost_.push_back(culture.node_cost(n));
        if (node_cost_.back() < 0) {
            throw std::invalid_argument(
                fmt::format("{} has a negative privacy cost", culture.node_name(n)));
        }
        for (model::FeatureId f : culture.node_discloses(n)) {
            base::set_bit(&discloses_[std::size_t{n} * feature_words_], f);
        }
    }
    for (const model::Attack& a : culture.node_attacks) {
        base::set_bit(&attackers_[std::size_t{a.target} * words_], a.attacker);
        base::set_bit(&targets_[std::size_t{a.attacker} * words_], a.target);
        ++attacks_made_[a.attacker];
        ++attacks_received_[a.target];
        if (a.attacker == a.target) {
            base::set_bit(self_attacking_.data(), a.attacker);
        }
    }
    cost_levels_ = node_cost_;
    std::sort(cost_levels_.begin(), cost_levels_.end());
    cost_levels_.erase(std::unique(cost_levels_.begin(), cost_levels_.end()), cost_levels_.end());
    level_masks_.assign(cost_levels_.size() * words_, 0);
    for (std::size_t level = 0; level < cost_levels_.size(); ++level) {
        for (NodeId n = 0; n < nodes_; ++n) {
            if (node_cost_[n] <= cost_levels_[level]) {
                base::set_bit(&level_masks_[level * words_], n);
            }
        }
    }
    // A direct table for the rooms that matter in practice (budgets up to the largest cost).
    max_cost_ = cost_levels_.empty() ? 0 : cost_levels_.back();
    if (max_cost_ >= 0 && max_cost_ < 4096) {
        levels_by_room_.resize(static_cast<std::size_t>(max_cost_) + 1);
        for (std::size_t r = 0; r < levels_by_room_.size(); ++r) {
            levels_by_room_[r] =
                static_cast<std::uint32_t>(levels_within_slow(static_cast<std::int64_t>(r)));
        }
    }
    feature_cost_.reserve(culture.features.size());
    for (const model::Feature& f : culture.features) {
        if (f.cost < 0) {
            throw std::invalid_argument(
                fmt::format("feature {} has a negative privacy cost", f.name));
        }
        feature_cost_.push_back(f.cost);
    }
}

std::int32_t DialogueTables::fresh_feature_cost(NodeId n, const Word* disclosed) const {
    std::int32_t total = 0;
    const Word* d = discloses(n);
    for (std::uint32_t w = 0; w < feature_words_; ++w) {
        base::Word fresh = d[w] & ~disclosed[w];
        base::for_each_bit(&fresh, 1,
                           [&](std::uint32_t bit) { total += feature_cost_[w * 64 + bit]; });
    }
    return total;
}

std::size_t DialogueTables::levels_within_slow(std::int64_t room) const {
    return static_cast<std::size_t>(
        std::upper_bound(cost_levels_.begin(), cost_levels_.end(), room,
                         [](std::int64_t r, std::int32_t c) { return r < c; }) -
        cost_levels_.begin());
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
