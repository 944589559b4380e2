#include "residual.h"

namespace culture::argu {

namespace {

// The framework over ws.residual (local ids set in ws.local_id), attacks between its nodes;
// resets ws.local_id.
Residual compact(const Framework& af, Workspace& ws) {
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

} // namespace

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
    return compact(af, ws);
}

Residual undecided_part(const Framework& af, Workspace& ws) {
    ws.residual.clear();
    for (NodeId x = 0; x < af.size(); ++x) {
        if (!ws.in.test(x) && !ws.out.test(x)) {
            ws.local_id[x] = static_cast<std::uint32_t>(ws.residual.size());
            ws.residual.push_back(x);
        }
    }
    return compact(af, ws);
}

} // namespace culture::argu
