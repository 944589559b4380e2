// The interpreter loops. Straight-line code, one switch per instruction, stack in caller memory.
// Arithmetic wraps on int64 overflow so that a verifier never traps; DIV and MOD by zero are
// unknown, as opcodes.def says.

#include "culture/vm/machine.h"

#include "culture/model/opcodes.h"

#include <algorithm>
#include <limits>

namespace culture::vm {

namespace {

using model::Opcode;

inline std::int64_t wrap_add(std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b));
}
inline std::int64_t wrap_sub(std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
}
inline std::int64_t wrap_mul(std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b));
}
inline std::int64_t wrap_neg(std::int64_t a) {
    return static_cast<std::int64_t>(std::uint64_t{0} - static_cast<std::uint64_t>(a));
}
inline std::int64_t wrap_abs(std::int64_t a) {
    return a < 0 ? wrap_neg(a) : a;
}
// INT64_MIN / -1 overflows; wrapping gives INT64_MIN (and remainder 0).
inline std::int64_t safe_div(std::int64_t a, std::int64_t b) {
    return (b == -1) ? wrap_neg(a) : a / b;
}
inline std::int64_t safe_mod(std::int64_t a, std::int64_t b) {
    return (b == -1) ? 0 : a % b;
}

inline std::uint16_t operand16(const std::uint8_t* pc) {
    return static_cast<std::uint16_t>(pc[0] | (pc[1] << 8));
}
inline std::int32_t operand32(const std::uint8_t* pc) {
    std::uint32_t v = static_cast<std::uint32_t>(pc[0]) | (static_cast<std::uint32_t>(pc[1]) << 8) |
                      (static_cast<std::uint32_t>(pc[2]) << 16) |
                      (static_cast<std::uint32_t>(pc[3]) << 24);
    return static_cast<std::int32_t>(v);
}

inline Slot known(std::int64_t v) {
    return Slot{v, true};
}
inline Slot unknown() {
    return Slot{0, false};
}
inline bool known_true(Slot s) {
    return s.known && s.value != 0;
}
inline bool known_false(Slot s) {
    return s.known && s.value == 0;
}

} // namespace

Truth evaluate(const model::Culture& culture, model::ChunkId chunk,
               std::span<const model::Value> self, OtherView other, std::span<Slot> stack) {
    const model::Chunk& k = culture.chunks[chunk];
    const std::uint8_t* pc = culture.code.data() + k.offset;
    Slot* sp = stack.data(); // points one past the top
    const bool everything_known = other.known.empty();
    for (;;) {
        auto op = static_cast<Opcode>(*pc++);
        switch (op) {
        case Opcode::PUSH_CONST:
            *sp++ = known(operand32(pc));
            pc += 4;
            break;
        case Opcode::LOAD_SELF:
            *sp++ = known(self[operand16(pc)]);
            pc += 2;
            break;
        case Opcode::LOAD_OTHER: {
            std::uint16_t f = operand16(pc);
            pc += 2;
            *sp++ = (everything_known || other.known[f] != 0) ? known(other.values[f]) : unknown();
            break;
        }
        case Opcode::NEG:
        case Opcode::ABS:
        case Opcode::NOT: {
            Slot& a = sp[-1];
            if (a.known) {
                a.value = op == Opcode::NEG   ? wrap_neg(a.value)
                          : op == Opcode::ABS ? wrap_abs(a.value)
                                              : (a.value == 0 ? 1 : 0);
            }
            break;
        }
        case Opcode::AND:
        case Opcode::OR: {
            Slot b = *--sp;
            Slot& a = sp[-1];
            if (op == Opcode::AND) {
                a = (known_false(a) || known_false(b)) ? known(0)
                    : (a.known && b.known)             ? known(1)
                                                       : unknown();
            } else {
                a = (known_true(a) || known_true(b)) ? known(1)
                    : (a.known && b.known)           ? known(0)
                                                     : unknown();
            }
            break;
        }
        case Opcode::SELECT: {
            Slot otherwise = *--sp;
            Slot then = *--sp;
            Slot& cond = sp[-1];
            if (known_true(cond)) {
                cond = then;
            } else if (known_false(cond)) {
                cond = otherwise;
            } else {
                cond = (then.known && otherwise.known && then.value == otherwise.value) ? then
                                                                                        : unknown();
            }
            break;
        }
        case Opcode::RETURN: {
            Slot result = sp[-1];
            if (!result.known) {
                return Truth::Unknown;
            }
            return result.value != 0 ? Truth::True : Truth::False;
        }
        default: {
            // Binary arithmetic and comparisons: unknown in, unknown out.
            Slot b = *--sp;
            Slot& a = sp[-1];
            if (!a.known || !b.known) {
                a = unknown();
                break;
            }
            std::int64_t x = a.value;
            std::int64_t y = b.value;
            switch (op) {
            case Opcode::ADD:
                a.value = wrap_add(x, y);
                break;
            case Opcode::SUB:
                a.value = wrap_sub(x, y);
                break;
            case Opcode::MUL:
                a.value = wrap_mul(x, y);
                break;
            case Opcode::DIV:
                a = y == 0 ? unknown() : known(safe_div(x, y));
                break;
            case Opcode::MOD:
                a = y == 0 ? unknown() : known(safe_mod(x, y));
                break;
            case Opcode::MIN:
                a.value = std::min(x, y);
                break;
            case Opcode::MAX:
                a.value = std::max(x, y);
                break;
            case Opcode::EQ:
                a.value = x == y;
                break;
            case Opcode::NE:
                a.value = x != y;
                break;
            case Opcode::LT:
                a.value = x < y;
                break;
            case Opcode::LE:
                a.value = x <= y;
                break;
            case Opcode::GT:
                a.value = x > y;
                break;
            case Opcode::GE:
                a.value = x >= y;
                break;
            default:
                a = unknown();
                break; // unreachable for validated chunks
            }
            break;
        }
        }
    }
}

// The two-valued machine. With everything known, the only source of unknown is DIV/MOD by zero;
// when that happens the chunk is rerun on the three-valued machine, so both always agree.
bool holds(const model::Culture& culture, model::ChunkId chunk, std::span<const model::Value> self,
           std::span<const model::Value> other, std::span<std::int64_t> stack) {
    const model::Chunk& k = culture.chunks[chunk];
    const std::uint8_t* pc = culture.code.data() + k.offset;
    std::int64_t* sp = stack.data();
    for (;;) {
        auto op = static_cast<Opcode>(*pc++);
        switch (op) {
        case Opcode::PUSH_CONST:
            *sp++ = operand32(pc);
            pc += 4;
            break;
        case Opcode::LOAD_SELF:
            *sp++ = self[operand16(pc)];
            pc += 2;
            break;
        case Opcode::LOAD_OTHER:
            *sp++ = other[operand16(pc)];
            pc += 2;
            break;
        case Opcode::NEG:
            sp[-1] = wrap_neg(sp[-1]);
            break;
        case Opcode::ABS:
            sp[-1] = wrap_abs(sp[-1]);
            break;
        case Opcode::NOT:
            sp[-1] = sp[-1] == 0;
            break;
        case Opcode::SELECT: {
            std::int64_t otherwise = *--sp;
            std::int64_t then = *--sp;
            sp[-1] = sp[-1] != 0 ? then : otherwise;
            break;
        }
        case Opcode::RETURN:
            return sp[-1] != 0;
        case Opcode::DIV:
        case Opcode::MOD: {
            // Division by zero is unknown (three-valued); rerun this chunk on the general machine.
            if (sp[-1] == 0) {
                Slot slots[64];
                std::vector<Slot> heap;
                std::span<Slot> view(slots);
                if (k.max_stack > 64) {
                    heap.resize(k.max_stack);
                    view = heap;
                }
                return evaluate(culture, chunk, self, OtherView{other, {}}, view) == Truth::True;
            }
            std::int64_t y = *--sp;
            std::int64_t x = sp[-1];
            sp[-1] = op == Opcode::DIV ? safe_div(x, y) : safe_mod(x, y);
            break;
        }
        default: {
            std::int64_t y = *--sp;
            std::int64_t x = sp[-1];
            switch (op) {
            case Opcode::ADD:
                sp[-1] = wrap_add(x, y);
                break;
            case Opcode::SUB:
                sp[-1] = wrap_sub(x, y);
                break;
            case Opcode::MUL:
                sp[-1] = wrap_mul(x, y);
                break;
            case Opcode::MIN:
                sp[-1] = std::min(x, y);
                break;
            case Opcode::MAX:
                sp[-1] = std::max(x, y);
                break;
            case Opcode::EQ:
                sp[-1] = x == y;
                break;
            case Opcode::NE:
                sp[-1] = x != y;
                break;
            case Opcode::LT:
                sp[-1] = x < y;
                break;
            case Opcode::LE:
                sp[-1] = x <= y;
                break;
            case Opcode::GT:
                sp[-1] = x > y;
                break;
            case Opcode::GE:
                sp[-1] = x >= y;
                break;
            case Opcode::AND:
                sp[-1] = (x != 0) && (y != 0);
                break;
            case Opcode::OR:
                sp[-1] = (x != 0) || (y != 0);
                break;
            default:
                sp[-1] = 0;
                break; // unreachable for validated chunks
            }
            break;
        }
        }
    }
}

std::uint32_t max_stack(const model::Culture& culture) {
    std::uint32_t deepest = 1;
    for (const model::Chunk& k : culture.chunks) {
        deepest = std::max(deepest, k.max_stack);
    }
    return deepest;
}

} // namespace culture::vm
