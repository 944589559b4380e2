#pragma once
// The integer meaning of the verifier operations, in one place: the VM (runtime/vm) runs it and
// the compiler's evaluator (compiler/sema) reasons with it, so the two cannot drift apart.
// Values are int64 and arithmetic wraps (two's complement) so that a verifier never traps;
// division truncates toward zero and the remainder takes the sign of the dividend. Division by
// zero has no value (opcodes.def: unknown): callers test b != 0 before div() and mod().

#include <cstdint>

namespace culture::model::arith {

inline std::int64_t add(std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) + static_cast<std::uint64_t>(b));
}
inline std::int64_t sub(std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
}
inline std::int64_t mul(std::int64_t a, std::int64_t b) {
    return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) * static_cast<std::uint64_t>(b));
}
inline std::int64_t neg(std::int64_t a) {
    return static_cast<std::int64_t>(std::uint64_t{0} - static_cast<std::uint64_t>(a));
}
inline std::int64_t abs(std::int64_t a) {
    return a < 0 ? neg(a) : a;
}
// b != 0. INT64_MIN / -1 overflows; wrapping gives INT64_MIN, and the remainder 0.
inline std::int64_t div(std::int64_t a, std::int64_t b) {
    return b == -1 ? neg(a) : a / b;
}
inline std::int64_t mod(std::int64_t a, std::int64_t b) {
    return b == -1 ? 0 : a % b;
}

} // namespace culture::model::arith
