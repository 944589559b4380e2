#pragma once
// The compiler's evaluator of verifier expressions: the value of a checked IR expression for a
// speaker `self` against an adversary `other`, in exactly the semantics the VM runs on the
// bytecode generated from it (opcodes.def: Kleene AND / OR / NOT / SELECT, strict arithmetic
// and comparisons, wrapping int64 arithmetic from culture/model/arith.h, unknown division by
// zero). The compiler uses it to prove verifiers that never hold (W004, W005); a differential
// test runs it against the VM on random expressions, agents and knowledge.

#include "culture/ir/culture_ir.h"

#include <cstdint>
#include <optional>
#include <span>

namespace culture::sema {

// nullopt: unknown. other_known[f] != 0 when the speaker knows other's feature f; an empty span
// means everything is known. Values are indexed by FeatureId.
std::optional<std::int64_t> evaluate(const ir::Culture& culture, ir::ExprId expr,
                                     std::span<const std::int32_t> self,
                                     std::span<const std::int32_t> other,
                                     std::span<const std::uint8_t> other_known = {});

} // namespace culture::sema
