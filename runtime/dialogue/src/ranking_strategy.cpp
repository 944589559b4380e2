#include "culture/dialogue/strategy.h"

#include <algorithm>
#include <numeric>

namespace culture::dialogue {

RankingStrategy::RankingStrategy(std::string name, const DialogueTables& tables,
                                 const std::function<std::int64_t(NodeId)>& score)
    : name_(std::move(name)), rank_(tables.nodes()) {
    std::vector<NodeId> order(tables.nodes());
    std::iota(order.begin(), order.end(), NodeId{0});
    std::vector<std::int64_t> scores(tables.nodes());
    for (NodeId n = 0; n < tables.nodes(); ++n) {
        scores[n] = score(n);
    }
    // Stable on ascending ids: equal scores keep the lower id first.
    std::stable_sort(order.begin(), order.end(),
                     [&](NodeId a, NodeId b) { return scores[a] < scores[b]; });
    for (std::uint32_t position = 0; position < order.size(); ++position) {
        rank_[order[position]] = position;
    }
    // Rows of attackers: walking the nodes in rank order appends each to its targets' rows.
    const std::uint32_t n = tables.nodes();
    ranked_.begin.assign(std::size_t{n} + 1, 0);
    for (NodeId target = 0; target < n; ++target) {
        ranked_.begin[target + 1] =
            ranked_.begin[target] + static_cast<std::uint32_t>(tables.attackers(target).size());
    }
    ranked_.nodes.resize(ranked_.begin[n]);
    std::vector<std::uint32_t> fill(ranked_.begin.begin(), ranked_.begin.end() - 1);
    for (NodeId attacker : order) {
        for (NodeId target : tables.targets(attacker)) {
            ranked_.nodes[fill[target]++] = attacker;
        }
    }
}

NodeId RankingStrategy::choose(const MoveContext&, std::span<const NodeId> affordable,
                               base::Rng&) const {
    NodeId best = affordable.front();
    for (NodeId n : affordable) {
        if (rank_[n] < rank_[best]) {
            best = n;
        }
    }
    return best;
}

} // namespace culture::dialogue
