#pragma once
// Flat bitsets over node or feature ids: arrays of 64-bit words, no allocation of their own. The
// dialogue engine keeps all its sets in preallocated word arrays and combines them word by word.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>

namespace culture::vm {

using Word = std::uint64_t;

inline constexpr std::uint32_t words_for(std::size_t bits) {
    return static_cast<std::uint32_t>((bits + 63) / 64);
}

inline bool test_bit(const Word* words, std::uint32_t i) {
    return ((words[i >> 6] >> (i & 63)) & 1U) != 0;
}
inline void set_bit(Word* words, std::uint32_t i) {
    words[i >> 6] |= Word{1} << (i & 63);
}
inline void clear_bit(Word* words, std::uint32_t i) {
    words[i >> 6] &= ~(Word{1} << (i & 63));
}

// Calls f(id) for every set bit, in ascending order.
template <class F> inline void for_each_bit(const Word* words, std::uint32_t count, F&& f) {
    for (std::uint32_t w = 0; w < count; ++w) {
        Word bits = words[w];
        while (bits != 0) {
            auto bit = static_cast<std::uint32_t>(std::countr_zero(bits));
            f(w * 64 + bit);
            bits &= bits - 1;
        }
    }
}

inline std::uint32_t count_bits(const Word* words, std::uint32_t count) {
    std::uint32_t n = 0;
    for (std::uint32_t w = 0; w < count; ++w) {
        n += static_cast<std::uint32_t>(std::popcount(words[w]));
    }
    return n;
}

} // namespace culture::vm
