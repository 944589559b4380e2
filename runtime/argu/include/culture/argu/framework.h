#pragma once
// An abstract argumentation framework (Dung): arguments 0..n-1 and an attack relation, stored
// as two compressed adjacency arrays (attackers of x, targets of x). Immutable once built, so
// one Framework is shared by every thread and every query; a query that works on a part of it
// ("the expanded culture minus the facts that fail for this pair") passes an active-node mask
// instead of building a new framework.

#include "culture/base/bitset.h"

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace culture::argu {

// The engine's masks and extensions are the project's one bitset.
using base::Bitset;

using NodeId = std::uint32_t;

// One attack of a plain framework. The solver knows nothing of cultures: the dialogue library
// maps a culture's expansion to a framework (dialogue::framework_of).
struct Attack {
    NodeId attacker = 0;
    NodeId target = 0;
    friend bool operator==(const Attack&, const Attack&) = default;
};

class Framework {
  public:
    Framework() = default;
    // Builds from n arguments and attacks over 0..n-1. Duplicate attacks are merged. Throws
    // std::invalid_argument when an attack names an argument >= n (the file readers report
    // such errors with a position before getting here).
    Framework(std::uint32_t size, std::span<const Attack> attacks);

    std::uint32_t size() const { return size_; }
    std::size_t attack_count() const { return targets_.size(); }

    std::span<const NodeId> attackers(NodeId x) const {
        return {attackers_.data() + in_begin_[x], attackers_.data() + in_begin_[x + 1]};
    }
    std::span<const NodeId> targets(NodeId x) const {
        return {targets_.data() + out_begin_[x], targets_.data() + out_begin_[x + 1]};
    }
    bool self_attacking(NodeId x) const { return self_attacking_.test(x); }
    // True iff (attacker, target) is an attack. O(log out-degree).
    bool attacks(NodeId attacker, NodeId target) const;

    // Every attack, sorted by (attacker, target).
    std::vector<Attack> attack_list() const;

    // The bytes held by the lists and the self-attack set (their capacities).
    std::size_t bytes() const {
        return (in_begin_.capacity() + out_begin_.capacity()) * sizeof(std::uint32_t) +
               (attackers_.capacity() + targets_.capacity()) * sizeof(NodeId) +
               self_attacking_.words().capacity() * sizeof(base::Word);
    }

  private:
    std::uint32_t size_ = 0;
    std::vector<std::uint32_t> in_begin_{0}, out_begin_{0}; // size + 1 offsets each
    std::vector<NodeId> attackers_, targets_;               // both sorted within a node
    Bitset self_attacking_;
};

} // namespace culture::argu
