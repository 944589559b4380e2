#pragma once
// The grounded extension: the least fixed point of the characteristic function, computed by
// propagation in O(n + |attacks|). Every other query starts here: an argument in the grounded
// extension is in every complete extension, and one attacked by it is in none.

#include "culture/argu/framework.h"
#include "culture/argu/workspace.h"

namespace culture::argu {

// Labels the active part of `af` (nodes outside `active` do not exist): fills ws.in with the
// grounded extension and ws.out with the arguments it attacks. Allocation-free once ws is sized.
void grounded_labelling(const Framework& af, const Bitset& active, Workspace& ws);
void grounded_labelling(const Framework& af, Workspace& ws);

} // namespace culture::argu
