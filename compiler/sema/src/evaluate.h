#pragma once
// Deciding, soundly, that a verifier can never hold: first by interval reasoning over the
// feature domains, then, when the domains read are small, by evaluating every combination.
// "Never" is only claimed when it is certain; anything unclear (division by zero, large
// domains) counts as "may hold". The combinations are evaluated by sema::evaluate (the VM's
// semantics, culture/sema/evaluate.h); the intervals are a sound over-approximation of it.

#include "culture/ir/culture_ir.h"

namespace culture::sema {

// True only if no values of the features it reads (self and other, each anywhere in its
// domain) make the expression known-true.
bool never_holds(const ir::Culture& culture, ir::ExprId expr);

} // namespace culture::sema
