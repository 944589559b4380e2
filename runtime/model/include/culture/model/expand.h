#pragma once
// The alteroceptive expansion (the paper's Definition "Alteroceptive Culture"), shared by the
// compiler and by generators of random cultures so that the rules live in one place.

#include "culture/model/culture.h"

namespace culture::model {

// Fills culture.nodes and culture.node_attacks from culture.arguments and culture.attacks:
//   1. non-motion hypotheses of opposite roles attack each other;
//   2. verified facts of opposite roles attack each other;
//   3. each verified fact attacks the adversary's hypothesis of the same argument;
//   4. for (a, b) in R, a.H.w attacks b.H.w' and b.F.w' (w' the adversary of w);
//   5. nothing else.
// Nodes follow the canonical order; node_attacks come out sorted and unique.
void expand(Culture& culture);

} // namespace culture::model
