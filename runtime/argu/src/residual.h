#pragma once
// What the exact search still has to look at once the grounded labelling is known. Preferred and
// complete semantics are directional (Baroni & Giacomin): the status of an argument depends only
// on its ancestors, and every extension contains the grounded one and excludes what it attacks.
// So a query is decided on the framework of its undecided ancestors, usually a few nodes.

#include "culture/argu/framework.h"
#include "culture/argu/workspace.h"

#include <vector>

namespace culture::argu {

struct Residual {
    Framework af;             // the undecided ancestors, renumbered 0..k-1
    std::vector<NodeId> node; // local id -> node of the original framework
    NodeId query = 0;         // the query's local id
};

// Needs ws.in / ws.out from grounded_labelling on the same framework and mask, and an
// undecided, active query. Collects into ws.residual, then builds the compact framework.
Residual undecided_ancestors(const Framework& af, const Bitset& active, NodeId query,
                             Workspace& ws);

// Every undecided node of the grounded labelling in ws (whole framework), renumbered in id
// order; `query` is unused. An undecided node's attackers are out or undecided, so the complete
// extensions of the framework are exactly the grounded extension plus a complete extension of
// this part, and likewise for the preferred ones.
Residual undecided_part(const Framework& af, Workspace& ws);

} // namespace culture::argu
