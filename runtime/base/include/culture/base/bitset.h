#pragma once
// The project's one bitset. Two forms over the same layout (bit i is bit i % 64 of word i / 64):
//  - word views: free functions over raw 64-bit word arrays (pointer + word count or a span),
//    for hot loops that keep all their sets in preallocated arrays (the dialogue engine);
//  - Bitset: an owning, sized set for the argumentation engine's masks and extensions. Resizing
//    allocates only when the capacity grows, so a Bitset kept in a workspace is reused for free.
// The word-wise operations (and_into, andnot_into, or_into) combine 64 members per instruction.

#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace culture::base {

using Word = std::uint64_t;

inline constexpr std::uint32_t words_for(std::size_t bits) {
    return static_cast<std::uint32_t>((bits + 63) / 64);
}

// --- word views -------------------------------------------------------------------------------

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

// dst &= src, dst &= ~src, dst |= src over the first dst.size() words (src at least as long).
inline void and_into(std::span<Word> dst, std::span<const Word> src) {
    assert(src.size() >= dst.size());
    for (std::size_t w = 0; w < dst.size(); ++w) {
        dst[w] &= src[w];
    }
}
inline void andnot_into(std::span<Word> dst, std::span<const Word> src) {
    assert(src.size() >= dst.size());
    for (std::size_t w = 0; w < dst.size(); ++w) {
        dst[w] &= ~src[w];
    }
}
inline void or_into(std::span<Word> dst, std::span<const Word> src) {
    assert(src.size() >= dst.size());
    for (std::size_t w = 0; w < dst.size(); ++w) {
        dst[w] |= src[w];
    }
}

// --- the owning set ---------------------------------------------------------------------------

class Bitset {
  public:
    Bitset() = default;
    explicit Bitset(std::size_t size, bool value = false) { resize(size, value); }

    // Sets the size and fills every bit with `value`.
    void resize(std::size_t size, bool value = false) {
        size_ = size;
        words_.assign(words_for(size), value ? ~Word{0} : 0);
        trim();
    }

    std::size_t size() const { return size_; }
    bool test(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1U; }
    void set(std::size_t i) { words_[i >> 6] |= Word{1} << (i & 63); }
    void reset(std::size_t i) { words_[i >> 6] &= ~(Word{1} << (i & 63)); }
    void assign(std::size_t i, bool value) { value ? set(i) : reset(i); }
    void set_all() {
        for (auto& w : words_) {
            w = ~Word{0};
        }
        trim();
    }
    void clear() {
        for (auto& w : words_) {
            w = 0;
        }
    }

    // Word-wise with a view of at least words().size() words (bits past size() must be zero in
    // `other` for or_with, which keeps the invariant below).
    void and_with(std::span<const Word> other) { and_into(words_, other); }
    void andnot_with(std::span<const Word> other) { andnot_into(words_, other); }
    void or_with(std::span<const Word> other) { or_into(words_, other); }
    Bitset& operator&=(const Bitset& other) {
        and_with(other.words_);
        return *this;
    }
    Bitset& operator|=(const Bitset& other) {
        or_with(other.words_);
        return *this;
    }

    std::size_t count() const {
        std::size_t n = 0;
        for (auto w : words_) {
            n += static_cast<std::size_t>(std::popcount(w));
        }
        return n;
    }
    bool none() const {
        for (auto w : words_) {
            if (w != 0) {
                return false;
            }
        }
        return true;
    }

    // Calls f(i) for every set bit, ascending.
    template <class F> void for_each(F&& f) const {
        for (std::size_t k = 0; k < words_.size(); ++k) {
            for (Word w = words_[k]; w != 0; w &= w - 1) {
                f(k * 64 + static_cast<std::size_t>(std::countr_zero(w)));
            }
        }
    }

    // The set bits, ascending.
    std::vector<std::uint32_t> to_vector() const {
        std::vector<std::uint32_t> out;
        for_each([&](std::size_t i) { out.push_back(static_cast<std::uint32_t>(i)); });
        return out;
    }

    const std::vector<Word>& words() const { return words_; }
    std::vector<Word>& words() { return words_; }

    friend bool operator==(const Bitset&, const Bitset&) = default;

  private:
    // Keeps the bits past size() zero so that count() and == need no masking.
    void trim() {
        if (size_ % 64 != 0 && !words_.empty()) {
            words_.back() &= (Word{1} << (size_ % 64)) - 1;
        }
    }

    std::size_t size_ = 0;
    std::vector<Word> words_;
};

} // namespace culture::base
