#pragma once
// The verifier VM: runs a chunk of verifier bytecode (opcodes.def) for a speaker `self` against
// an adversary `other`. Two entry points: a three-valued one that reads the adversary through
// what the speaker knows (undisclosed features are unknown), used by the interactive dialogue;
// and a two-valued one under full information, used to precompute verifier bitsets per pair.
// Both run the one interpreter loop of machine.cpp (dispatch generated from opcodes.def, each
// opcode's meaning written once over the value domain), so they cannot disagree.
// Neither allocates: the caller passes a stack of at least Chunk::max_stack slots (max_stack()
// gives the largest of a culture). Chunks must have passed model::validate_chunk (the .cbin
// loader guarantees it); the VM does not re-check bounds.

#include "culture/model/culture.h"

#include <cstdint>
#include <span>

namespace culture::vm {

enum class Truth : std::uint8_t { False, True, Unknown };

// One stack slot: a known 64-bit integer or unknown.
struct Slot {
    std::int64_t value = 0;
    bool known = true;
};

// What the speaker sees of its adversary: the adversary's values, and per feature whether it
// was disclosed (known[f] != 0). An empty `known` means everything is known.
struct OtherView {
    std::span<const model::Value> values;
    std::span<const std::uint8_t> known;
};

// Three-valued: True/False when the result is known, Unknown when it depends on something
// undisclosed. A verifier "holds" only when this returns True.
Truth evaluate(const model::Culture& culture, model::ChunkId chunk,
               std::span<const model::Value> self, OtherView other, std::span<Slot> stack);

// Two-valued, full information: the fast path. Same semantics as evaluate() with everything known.
bool holds(const model::Culture& culture, model::ChunkId chunk, std::span<const model::Value> self,
           std::span<const model::Value> other, std::span<std::int64_t> stack);

// The largest Chunk::max_stack of the culture (at least 1): the stack size to allocate once.
std::uint32_t max_stack(const model::Culture& culture);

} // namespace culture::vm
