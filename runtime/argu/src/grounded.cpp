#include "culture/argu/grounded.h"

#include <bit>

namespace culture::argu {

namespace {

// Propagation with a live-attacker count per node: a node goes in when its count reaches zero,
// and each node it attacks goes out, decrementing the counts of that node's targets. Each
// attack is looked at a bounded number of times, so the labelling is linear. Counts of
// inactive nodes are kept too (they are never read) so the inner loop has no mask test.
void propagate(const Framework& af, const Bitset* active, Workspace& ws) {
    const std::uint32_t n = af.size();
    ws.prepare(n);
    ws.in.clear();
    ws.out.clear();
    auto is_active = [&](NodeId x) { return active == nullptr || active->test(x); };
    // Live attackers = in-degree minus the inactive attackers. Masks remove few nodes (the
    // failing facts), so walking the inactive nodes' targets beats testing every attack.
    for (NodeId x = 0; x < n; ++x) {
        ws.live_attackers[x] = static_cast<std::uint32_t>(af.attackers(x).size());
    }
    if (active != nullptr) {
        const auto& words = active->words();
        for (std::size_t k = 0; k < words.size(); ++k) {
            std::uint64_t inactive = ~words[k];
            if (k + 1 == words.size() && n % 64 != 0) {
                inactive &= (std::uint64_t{1} << (n % 64)) - 1;
            }
            for (; inactive != 0; inactive &= inactive - 1) {
                const auto i = static_cast<NodeId>(
                    k * 64 + static_cast<std::size_t>(std::countr_zero(inactive)));
                for (NodeId t : af.targets(i)) {
                    --ws.live_attackers[t];
                }
            }
        }
    }
    std::uint32_t head = 0, tail = 0;
    for (NodeId x = 0; x < n; ++x) {
        if (ws.live_attackers[x] == 0 && is_active(x)) {
            ws.in.set(x);
            ws.queue[tail++] = x;
        }
    }
    while (head < tail) {
        const NodeId x = ws.queue[head++];
        for (NodeId t : af.targets(x)) {
            if (ws.out.test(t) || !is_active(t)) {
                continue;
            }
            ws.out.set(t);
            for (NodeId u : af.targets(t)) {
                if (--ws.live_attackers[u] == 0 && is_active(u) && !ws.out.test(u)) {
                    ws.in.set(u);
                    ws.queue[tail++] = u;
                }
            }
        }
    }
}

} // namespace

void grounded_labelling(const Framework& af, const Bitset& active, Workspace& ws) {
    propagate(af, &active, ws);
}

void grounded_labelling(const Framework& af, Workspace& ws) {
    propagate(af, nullptr, ws);
}

} // namespace culture::argu
