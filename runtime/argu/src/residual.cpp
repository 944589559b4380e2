#include "residual.h"

namespace culture::argu {

Residual undecided_ancestors(const Framework& af, const Bitset& active, NodeId query,
                             Workspace& ws) {
    // Breadth-first search backwards over undecided attackers. An undecided node's attackers
    // are out or undecided (an in attacker would make it out), and out attackers don't matter.
    ws.residual.clear();
    ws.local_id[query] = 0;
    ws.residual.push_back(query);
    for (std::size_t head = 0; head < ws.residual.size(); ++head) {
        for (NodeId a : af.attackers(ws.residual[head])) {
            if (active.test(a) && !ws.out.test(a) && ws.local_id[a] == kNoLocal) {
                ws.local_id[a] = static_cast<std::uint32_t>(ws.residual.size());
                ws.residual.push_back(a);
            }
        }
    }
    std::vector<Attack> attacks;
    for (std::uint32_t local = 0; local < ws.residual.size(); ++local) {
        for (NodeId a : af.attackers(ws.residual[local])) {
            if (ws.local_id[a] != kNoLocal) {
                attacks.push_back({ws.local_id[a], local});
            }
        }
    }
    Residual r{Framework(static_cast<std::uint32_t>(ws.residual.size()), attacks), ws.residual, 0};
    for (NodeId x : ws.residual) {
        ws.local_id[x] = kNoLocal;
    }
    return r;
}

} // namespace culture::argu
