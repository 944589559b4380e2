// The interpreter: one loop, run over two value domains. opcodes.def drives the dispatch (one
// case per OPCODE, generated below), and each opcode's meaning is written once, in step<>(),
// over whatever domain the loop runs:
//   FullInformation  a slot is a known int64 (vm::holds, the fast path of the experiments);
//   PartialKnowledge a slot is a known int64 or unknown (vm::evaluate, the dialogue engine).
// Unknowns: arithmetic and comparisons are strict (unknown in, unknown out); AND, OR, NOT and
// SELECT follow Kleene's three-valued logic; DIV and MOD by zero are unknown. Under full
// information the only unknown is a division by zero: the domain then marks the run undefined
// and holds() reruns the chunk on PartialKnowledge, so both entry points always agree.
// The integer meaning of each operation (wrapping, division) is culture/model/arith.h, which
// the compiler's evaluator shares.

#include "culture/vm/machine.h"

#include "culture/model/arith.h"
#include "culture/model/opcodes.h"

#include <algorithm>
#include <cassert>
#include <vector>

namespace culture::vm {

namespace {

using model::Opcode;
namespace arith = model::arith;

inline std::uint16_t operand16(const std::uint8_t* pc) {
    return static_cast<std::uint16_t>(pc[0] | (pc[1] << 8));
}
inline std::int32_t operand32(const std::uint8_t* pc) {
    std::uint32_t v = static_cast<std::uint32_t>(pc[0]) | (static_cast<std::uint32_t>(pc[1]) << 8) |
                      (static_cast<std::uint32_t>(pc[2]) << 16) |
                      (static_cast<std::uint32_t>(pc[3]) << 24);
    return static_cast<std::int32_t>(v);
}

// Everything known: a slot is the value itself. unknown() can only come from a division by zero.
struct FullInformation {
    using Value = std::int64_t;
    std::span<const model::Value> other;
    bool undefined = false;

    static Value of(std::int64_t v) { return v; }
    static constexpr bool known(Value) { return true; }
    static std::int64_t value(Value v) { return v; }
    Value unknown() {
        undefined = true;
        return 0;
    }
    Value load_other(std::uint16_t f) const { return other[f]; }
};

// What the speaker knows of the adversary: undisclosed features are unknown.
struct PartialKnowledge {
    using Value = Slot;
    OtherView other;

    static Value of(std::int64_t v) { return Slot{v, true}; }
    static bool known(Value v) { return v.known; }
    static std::int64_t value(Value v) { return v.value; }
    static Value unknown() { return Slot{0, false}; }
    Value load_other(std::uint16_t f) const {
        return (other.known.empty() || other.known[f] != 0) ? of(other.values[f]) : unknown();
    }
};

template <class D> bool known_true(typename D::Value v) {
    return D::known(v) && D::value(v) != 0;
}
template <class D> bool known_false(typename D::Value v) {
    return D::known(v) && D::value(v) == 0;
}

// The meaning of one opcode. `sp` points one past the top of the stack; operands follow `pc`.
template <Opcode op, class D>
inline void step(D& d, typename D::Value*& sp, const std::uint8_t* pc,
                 std::span<const model::Value> self) {
    using V = typename D::Value;
    auto strict1 = [&](auto f) {
        V& a = sp[-1];
        a = D::known(a) ? D::of(f(D::value(a))) : d.unknown();
    };
    auto strict2 = [&](auto f) {
        const V b = *--sp;
        V& a = sp[-1];
        a = D::known(a) && D::known(b) ? D::of(f(D::value(a), D::value(b))) : d.unknown();
    };
    auto division = [&](auto f) {
        const V b = *--sp;
        V& a = sp[-1];
        a = D::known(a) && D::known(b) && D::value(b) != 0 ? D::of(f(D::value(a), D::value(b)))
                                                           : d.unknown();
    };
    if constexpr (op == Opcode::PUSH_CONST) {
        *sp++ = D::of(operand32(pc));
    } else if constexpr (op == Opcode::LOAD_SELF) {
        *sp++ = D::of(self[operand16(pc)]);
    } else if constexpr (op == Opcode::LOAD_OTHER) {
        *sp++ = d.load_other(operand16(pc));
    } else if constexpr (op == Opcode::ADD) {
        strict2(arith::add);
    } else if constexpr (op == Opcode::SUB) {
        strict2(arith::sub);
    } else if constexpr (op == Opcode::MUL) {
        strict2(arith::mul);
    } else if constexpr (op == Opcode::DIV) {
        division(arith::div);
    } else if constexpr (op == Opcode::MOD) {
        division(arith::mod);
    } else if constexpr (op == Opcode::NEG) {
        strict1(arith::neg);
    } else if constexpr (op == Opcode::ABS) {
        strict1(arith::abs);
    } else if constexpr (op == Opcode::MIN) {
        strict2([](std::int64_t x, std::int64_t y) { return std::min(x, y); });
    } else if constexpr (op == Opcode::MAX) {
        strict2([](std::int64_t x, std::int64_t y) { return std::max(x, y); });
    } else if constexpr (op == Opcode::EQ) {
        strict2([](std::int64_t x, std::int64_t y) -> std::int64_t { return x == y; });
    } else if constexpr (op == Opcode::NE) {
        strict2([](std::int64_t x, std::int64_t y) -> std::int64_t { return x != y; });
    } else if constexpr (op == Opcode::LT) {
        strict2([](std::int64_t x, std::int64_t y) -> std::int64_t { return x < y; });
    } else if constexpr (op == Opcode::LE) {
        strict2([](std::int64_t x, std::int64_t y) -> std::int64_t { return x <= y; });
    } else if constexpr (op == Opcode::GT) {
        strict2([](std::int64_t x, std::int64_t y) -> std::int64_t { return x > y; });
    } else if constexpr (op == Opcode::GE) {
        strict2([](std::int64_t x, std::int64_t y) -> std::int64_t { return x >= y; });
    } else if constexpr (op == Opcode::NOT) {
        strict1([](std::int64_t x) -> std::int64_t { return x == 0; });
    } else if constexpr (op == Opcode::AND) {
        const V b = *--sp;
        V& a = sp[-1];
        a = known_false<D>(a) || known_false<D>(b) ? D::of(0)
            : D::known(a) && D::known(b)           ? D::of(1)
                                                   : d.unknown();
    } else if constexpr (op == Opcode::OR) {
        const V b = *--sp;
        V& a = sp[-1];
        a = known_true<D>(a) || known_true<D>(b) ? D::of(1)
            : D::known(a) && D::known(b)         ? D::of(0)
                                                 : d.unknown();
    } else if constexpr (op == Opcode::SELECT) {
        // An unknown condition still gives the branches' value when both are the same.
        const V otherwise = *--sp;
        const V then = *--sp;
        V& cond = sp[-1];
        cond = known_true<D>(cond)    ? then
               : known_false<D>(cond) ? otherwise
               : D::known(then) && D::known(otherwise) && D::value(then) == D::value(otherwise)
                   ? then
                   : d.unknown();
    } else {
        static_assert(op != op, "an opcode of opcodes.def has no meaning in step<>()");
    }
}

// The loop. Chunks are straight-line and validated (model::validate_chunk), so it ends at
// RETURN; RETURN's own meaning is the caller's (the result of the top slot).
template <class D>
typename D::Value run(const model::Culture& culture, model::ChunkId chunk,
                      std::span<const model::Value> self, D& d, typename D::Value* stack) {
    const std::uint8_t* pc = culture.code.data() + culture.chunks[chunk].offset;
    typename D::Value* sp = stack;
    for (;;) {
        switch (static_cast<Opcode>(*pc++)) {
#define OPCODE(name, operand_bytes, stack_effect)                                                  \
    case Opcode::name:                                                                             \
        if constexpr (Opcode::name == Opcode::RETURN) {                                            \
            return sp[-1];                                                                         \
        } else {                                                                                   \
            [[maybe_unused]] const auto* before = sp;                                              \
            step<Opcode::name>(d, sp, pc, self);                                                   \
            assert(sp - before == (stack_effect));                                                 \
            pc += (operand_bytes);                                                                 \
        }                                                                                          \
        break;
#include "culture/model/opcodes.def"
#undef OPCODE
        default:
            return d.unknown(); // unreachable for validated chunks
        }
    }
}

} // namespace

Truth evaluate(const model::Culture& culture, model::ChunkId chunk,
               std::span<const model::Value> self, OtherView other, std::span<Slot> stack) {
    PartialKnowledge d{other};
    const Slot result = run(culture, chunk, self, d, stack.data());
    return !result.known ? Truth::Unknown : result.value != 0 ? Truth::True : Truth::False;
}

bool holds(const model::Culture& culture, model::ChunkId chunk, std::span<const model::Value> self,
           std::span<const model::Value> other, std::span<std::int64_t> stack) {
    FullInformation d{other};
    const std::int64_t result = run(culture, chunk, self, d, stack.data());
    if (!d.undefined) {
        return result != 0;
    }
    // A division by zero: unknown, which Kleene logic may still decide; ask the general domain.
    const std::uint32_t depth = culture.chunks[chunk].max_stack;
    Slot slots[64];
    std::vector<Slot> heap(depth > 64 ? depth : 0);
    const std::span<Slot> view = depth > 64 ? std::span<Slot>(heap) : std::span<Slot>(slots);
    return evaluate(culture, chunk, self, OtherView{other, {}}, view) == Truth::True;
}

std::uint32_t max_stack(const model::Culture& culture) {
    std::uint32_t deepest = 1;
    for (const model::Chunk& k : culture.chunks) {
        deepest = std::max(deepest, k.max_stack);
    }
    return deepest;
}

} // namespace culture::vm
