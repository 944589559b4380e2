#include "culture/argu/grounded.h"

namespace culture::argu {

namespace {

// Propagation with a live-attacker count per node: a node goes in when its count reaches zero,
// and each node it attacks goes out, decrementing the counts of that node's targets. Each
// attack is looked at a bounded number of times, so the labelling is linear.
template <class IsActive>
void label(const Framework& af, IsActive is_active, Workspace& ws) {
    const std::uint32_t n = af.size();
    ws.prepare(n);
    ws.in.clear();
    ws.out.clear();
    std::uint32_t head = 0, tail = 0;
    for (NodeId x = 0; x < n; ++x) {
        if (!is_active(x)) {
            continue;
        }
        std::uint32_t live = 0;
        for (NodeId a : af.attackers(x)) {
            live += is_active(a) ? 1U : 0U;
        }
        ws.live_attackers[x] = live;
        if (live == 0) {
            ws.in.set(x);
            ws.queue[tail++] = x;
        }
    }
    while (head < tail) {
        const NodeId x = ws.queue[head++];
        for (NodeId t : af.targets(x)) {
            if (!is_active(t) || ws.out.test(t)) {
                continue;
            }
            ws.out.set(t);
            for (NodeId u : af.targets(t)) {
                if (is_active(u) && --ws.live_attackers[u] == 0 && !ws.out.test(u)) {
                    ws.in.set(u);
                    ws.queue[tail++] = u;
                }
            }
        }
    }
}

} // namespace

void grounded_labelling(const Framework& af, const Bitset& active, Workspace& ws) {
    label(af, [&](NodeId x) { return active.test(x); }, ws);
}

void grounded_labelling(const Framework& af, Workspace& ws) {
    label(af, [](NodeId) { return true; }, ws);
}

} // namespace culture::argu
