#pragma once
// A fixed-size set of small integers stored as 64-bit words. The engine's masks and extensions
// are Bitsets: membership tests are one load, and copying a 200-argument set is four words.
// Resizing only allocates when the capacity grows, so a Bitset kept in a workspace is reused
// without allocating.

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace culture::argu {

class Bitset {
  public:
    Bitset() = default;
    explicit Bitset(std::size_t size, bool value = false) { resize(size, value); }

    // Sets the size and fills every bit with `value`.
    void resize(std::size_t size, bool value = false) {
        size_ = size;
        words_.assign((size + 63) / 64, value ? ~std::uint64_t{0} : 0);
        trim();
    }

    std::size_t size() const { return size_; }
    bool test(std::size_t i) const { return (words_[i >> 6] >> (i & 63)) & 1U; }
    void set(std::size_t i) { words_[i >> 6] |= std::uint64_t{1} << (i & 63); }
    void reset(std::size_t i) { words_[i >> 6] &= ~(std::uint64_t{1} << (i & 63)); }
    void assign(std::size_t i, bool value) { value ? set(i) : reset(i); }
    void set_all() {
        for (auto& w : words_) {
            w = ~std::uint64_t{0};
        }
        trim();
    }
    void clear() {
        for (auto& w : words_) {
            w = 0;
        }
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
            for (std::uint64_t w = words_[k]; w != 0; w &= w - 1) {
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

    const std::vector<std::uint64_t>& words() const { return words_; }
    std::vector<std::uint64_t>& words() { return words_; }

    friend bool operator==(const Bitset&, const Bitset&) = default;

  private:
    // Keeps the bits past size() zero so that count() and == need no masking.
    void trim() {
        if (size_ % 64 != 0 && !words_.empty()) {
            words_.back() &= (std::uint64_t{1} << (size_ % 64)) - 1;
        }
    }

    std::size_t size_ = 0;
    std::vector<std::uint64_t> words_;
};

} // namespace culture::argu
