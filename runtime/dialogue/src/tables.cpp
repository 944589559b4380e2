#include "culture/dialogue/tables.h"

#include "culture/dialogue/framework.h"

#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace culture::dialogue {

bool choose_dense(std::size_t nodes, std::size_t attacks) {
    if (nodes <= kAlwaysDenseNodes) {
        return true;
    }
    // Two rows of words_for(nodes) words per node, against two lists of attacks plus offsets.
    const std::size_t rows = 2 * nodes * std::size_t{base::words_for(nodes)} * sizeof(Word);
    const std::size_t lists = 2 * (attacks + nodes + 1) * sizeof(NodeId);
    return rows / kDenseToListRatio <= lists;
}

DialogueTables::DialogueTables(const model::Culture& culture, Layout layout)
    : culture_(&culture), nodes_(static_cast<std::uint32_t>(culture.nodes.size())),
      words_(base::words_for(culture.nodes.size())),
      feature_words_(base::words_for(culture.features.size())), framework_(framework_of(culture)),
      accounting_(culture.accounting) {
    dense_ = layout == Layout::Dense ||
             (layout == Layout::Auto && choose_dense(nodes_, framework_.attack_count()));
    role_nodes_.assign(std::size_t{2} * words_, 0);
    self_attacking_.assign(words_, 0);
    attacks_made_.assign(nodes_, 0);
    attacks_received_.assign(nodes_, 0);
    roles_.reserve(nodes_);
    node_cost_.reserve(nodes_);
    discloses_begin_.reserve(std::size_t{nodes_} + 1);
    discloses_begin_.push_back(0);
    for (NodeId n = 0; n < nodes_; ++n) {
        Role r = culture.nodes[n].role;
        roles_.push_back(r);
        base::set_bit(&role_nodes_[std::size_t(role_index(r)) * words_], n);
        node_cost_.push_back(culture.node_cost(n));
        if (node_cost_.back() < 0) {
            throw std::invalid_argument(
                fmt::format("{} has a negative privacy cost", culture.node_name(n)));
        }
        const auto first = static_cast<std::ptrdiff_t>(disclosed_features_.size());
        const std::vector<model::FeatureId>& features = culture.node_discloses(n);
        disclosed_features_.insert(disclosed_features_.end(), features.begin(), features.end());
        std::sort(disclosed_features_.begin() + first, disclosed_features_.end());
        disclosed_features_.erase(
            std::unique(disclosed_features_.begin() + first, disclosed_features_.end()),
            disclosed_features_.end());
        discloses_begin_.push_back(static_cast<std::uint32_t>(disclosed_features_.size()));
    }
    disclosed_features_.shrink_to_fit();
    for (const model::Attack& a : culture.node_attacks) {
        ++attacks_made_[a.attacker];
        ++attacks_received_[a.target];
        if (a.attacker == a.target) {
            base::set_bit(self_attacking_.data(), a.attacker);
        }
    }
    if (dense_) {
        attackers_.assign(std::size_t{nodes_} * words_, 0);
        targets_.assign(std::size_t{nodes_} * words_, 0);
        for (NodeId x = 0; x < nodes_; ++x) {
            for (NodeId y : framework_.targets(x)) {
                base::set_bit(&attackers_[std::size_t{y} * words_], x);
                base::set_bit(&targets_[std::size_t{x} * words_], y);
            }
        }
    }
    cost_levels_ = node_cost_;
    std::sort(cost_levels_.begin(), cost_levels_.end());
    cost_levels_.erase(std::unique(cost_levels_.begin(), cost_levels_.end()), cost_levels_.end());
    cost_levels_.shrink_to_fit();
    if (dense_) {
        // At most one mask per node, so never more than the rows themselves.
        level_masks_.assign(cost_levels_.size() * words_, 0);
        for (NodeId n = 0; n < nodes_; ++n) {
            // Node n is in the masks of every level at or above its own cost.
            const auto own = static_cast<std::size_t>(
                std::lower_bound(cost_levels_.begin(), cost_levels_.end(), node_cost_[n]) -
                cost_levels_.begin());
            for (std::size_t level = own; level < cost_levels_.size(); ++level) {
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
    for (model::FeatureId f : discloses(n)) {
        if (!base::test_bit(disclosed, f)) {
            total += feature_cost_[f];
        }
    }
    return total;
}

std::size_t DialogueTables::levels_within_slow(std::int64_t room) const {
    return static_cast<std::size_t>(
        std::upper_bound(cost_levels_.begin(), cost_levels_.end(), room,
                         [](std::int64_t r, std::int32_t c) { return r < c; }) -
        cost_levels_.begin());
}

std::size_t DialogueTables::bytes() const {
    auto held = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
    return sizeof(*this) + framework_.bytes() + held(attackers_) + held(targets_) +
           held(role_nodes_) + held(self_attacking_) + held(discloses_begin_) +
           held(disclosed_features_) + held(roles_) + held(node_cost_) + held(feature_cost_) +
           held(cost_levels_) + held(level_masks_) + held(levels_by_room_) + held(attacks_made_) +
           held(attacks_received_);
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
