#pragma once
// The dialogue structure of one culture, computed once: per expanded node its attackers and
// targets, which role speaks it, whether it attacks itself, its cost, the features it
// discloses, and the attack counts the offensive and defensive strategies rank by. Both the
// interactive dialogue and the fast experiment path read legality from these tables; only the
// verifier part differs (knowledge-based VM run vs. precomputed per-pair bits).
//
// Memory grows with the attacks, not with the square of the nodes. The attack relation is
// always held as sorted adjacency lists (an argu::Framework, shared with the objective and the
// REPL). Dense rows (one node bitset of attackers and of targets per node, and the cost-level
// masks) are added only where they pay: small cultures, where a row is a few words and legality
// is a few ANDs (the paper's cultures and the random cultures of the study), and frameworks so
// dense that the rows are no bigger than the lists. A 50,000-argument chain (200,000 nodes)
// would need 10 GB of rows; its lists take 2 MB. Consumers that need speed on small cultures
// test dense() and use the rows; everything else walks the lists, and both give the same
// results (tests/unit/runtime/tables_test.cpp plays both layouts against each other).

#include "culture/argu/framework.h"
#include "culture/base/bitset.h"
#include "culture/model/culture.h"

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace culture::dialogue {

using base::Word;
using model::NodeId;
using model::Role;

inline constexpr std::int32_t kUnlimitedBudget = std::numeric_limits<std::int32_t>::max();

inline constexpr int role_index(Role r) {
    return r == Role::Pro ? 0 : 1;
}

// How the attack relation is held. Auto picks per culture (see choose_dense); the others force
// a layout, for tests that compare the two.
enum class Layout { Auto, Dense, Sparse };

// Auto's rule: dense rows for at most kAlwaysDenseNodes nodes (rows of at most 8 words), or when
// the rows take at most kDenseToListRatio times the bytes of the adjacency lists, that is when
// the average degree is at least about half a row's words (where a row of ANDs is no slower than
// walking a list). Either way the tables stay within a constant factor of the lists.
inline constexpr std::uint32_t kAlwaysDenseNodes = 512;
inline constexpr std::size_t kDenseToListRatio = 4;
bool choose_dense(std::size_t nodes, std::size_t attacks);

class DialogueTables {
  public:
    // Throws std::invalid_argument on a negative cost (the .cbin loader rejects those).
    explicit DialogueTables(const model::Culture& culture, Layout layout = Layout::Auto);

    const model::Culture& culture() const { return *culture_; }
    std::uint32_t nodes() const { return nodes_; }
    std::uint32_t words() const { return words_; }                 // words of a node bitset
    std::uint32_t feature_words() const { return feature_words_; } // words of a feature bitset

    // The attack relation as adjacency lists, ascending and without duplicates (every layout).
    const argu::Framework& framework() const { return framework_; }
    std::span<const NodeId> attackers(NodeId n) const { return framework_.attackers(n); }
    std::span<const NodeId> targets(NodeId n) const { return framework_.targets(n); }
    bool attacks(NodeId attacker, NodeId target) const {
        return dense_ ? base::test_bit(targets_of(attacker), target)
                      : framework_.attacks(attacker, target);
    }

    // Whether the dense rows below exist. They hold the same relation as the lists.
    bool dense() const { return dense_; }
    const Word* attackers_of(NodeId n) const {
        assert(dense_);
        return &attackers_[std::size_t{n} * words_];
    }
    const Word* targets_of(NodeId n) const {
        assert(dense_);
        return &targets_[std::size_t{n} * words_];
    }

    const Word* role_nodes(Role r) const {
        return &role_nodes_[std::size_t(role_index(r)) * words_];
    }
    const Word* self_attacking() const { return self_attacking_.data(); }

    Role role(NodeId n) const { return roles_[n]; }
    // tau(n) under per-argument accounting.
    std::int32_t node_cost(NodeId n) const { return node_cost_[n]; }
    // The speaker features uttering n discloses, ascending and without duplicates.
    std::span<const model::FeatureId> discloses(NodeId n) const {
        return {disclosed_features_.data() + discloses_begin_[n],
                disclosed_features_.data() + discloses_begin_[n + 1]};
    }
    std::int32_t feature_cost(model::FeatureId f) const { return feature_cost_[f]; }
    model::Accounting accounting() const { return accounting_; }

    // What uttering n costs a speaker that has already disclosed `disclosed` (a feature bitset):
    // tau(n) per argument, or the cost of the newly disclosed features per feature.
    std::int32_t cost(NodeId n, const Word* disclosed) const {
        return accounting_ == model::Accounting::PerArgument ? node_cost_[n]
                                                             : fresh_feature_cost(n, disclosed);
    }
    // The per-feature part of cost(): the cost of the features of n not yet in `disclosed`.
    std::int32_t fresh_feature_cost(NodeId n, const Word* disclosed) const;

    // The distinct node costs ascending, and (dense layout only) for each the bitset of nodes
    // costing at most that much, so that "affordable with `room` left" is one AND.
    std::span<const std::int32_t> cost_levels() const { return cost_levels_; }
    const Word* cheaper_or_equal(std::size_t level) const {
        assert(dense_);
        return &level_masks_[level * words_];
    }
    // The number of cost levels <= room (0 = nothing is affordable).
    std::size_t levels_within(std::int64_t room) const {
        if (room < 0) {
            return 0;
        }
        if (static_cast<std::uint64_t>(room) < levels_by_room_.size()) {
            return levels_by_room_[static_cast<std::size_t>(room)];
        }
        return room >= max_cost_ ? cost_levels_.size() : levels_within_slow(room);
    }

    // Attacks n makes / receives in the whole expanded framework (offensive / defensive).
    std::uint32_t attacks_made(NodeId n) const { return attacks_made_[n]; }
    std::uint32_t attacks_received(NodeId n) const { return attacks_received_[n]; }

    // The opening node: motion.H.pro of `motion`, or of the first motion if none is given.
    // nullopt if the culture has no motion or `motion` is not one.
    std::optional<NodeId> opening(std::optional<model::ArgumentId> motion = {}) const;

    // The bytes these tables hold (their vectors' capacities), for the memory tests and the
    // resource benchmark.
    std::size_t bytes() const;

  private:
    const model::Culture* culture_;
    std::uint32_t nodes_, words_, feature_words_;
    argu::Framework framework_;
    bool dense_ = false;
    std::vector<Word> attackers_, targets_; // dense rows, nodes x words (empty if sparse)
    std::vector<Word> role_nodes_, self_attacking_;
    std::vector<std::uint32_t> discloses_begin_; // nodes + 1 offsets into disclosed_features_
    std::vector<model::FeatureId> disclosed_features_;
    std::vector<Role> roles_;
    std::vector<std::int32_t> node_cost_, feature_cost_, cost_levels_;
    std::vector<Word> level_masks_;
    std::vector<std::uint32_t> levels_by_room_; // levels_within(r) for small r
    std::int64_t max_cost_ = 0;
    std::size_t levels_within_slow(std::int64_t room) const;
    std::vector<std::uint32_t> attacks_made_, attacks_received_;
    model::Accounting accounting_;
};

} // namespace culture::dialogue
