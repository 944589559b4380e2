#pragma once
// The project's one pseudo-random generator: xoshiro256** seeded through splitmix64 (Blackman &
// Vigna). Written out here, instead of using <random>'s distributions, so that a seed gives the
// same numbers with every compiler and standard library.

#include <cstdint>

namespace culture::base {

// The splitmix64 step: advances `x` and returns the next output. Also the project's way to
// derive independent seeds (see derive_seed).
constexpr std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

// A seed for sub-stream `index` of `seed`: a pure function of both, so that work split over
// threads or shards draws the same numbers whatever the order. The project's streams and their
// indices are named in seeds.h (stream_seed): use those, not raw indices.
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
    std::uint64_t x = seed;
    const std::uint64_t mixed = splitmix64(x); // decorrelates neighbouring seeds
    x = mixed ^ (index * 0xd1b54a32d192ed03ULL);
    return splitmix64(x);
}

class Rng {
  public:
    explicit Rng(std::uint64_t seed) {
        for (auto& word : state_) {
            word = splitmix64(seed);
        }
    }

    // The next 64 uniformly distributed bits.
    std::uint64_t next() {
        const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
        const std::uint64_t t = state_[1] << 17;
        state_[2] ^= state_[0];
        state_[3] ^= state_[1];
        state_[1] ^= state_[2];
        state_[0] ^= state_[3];
        state_[2] ^= t;
        state_[3] = rotl(state_[3], 45);
        return result;
    }

    // Uniform in [0, bound), unbiased: draws below 2^64 mod bound are rejected so that every
    // residue has the same number of preimages. bound must be > 0.
    std::uint64_t below(std::uint64_t bound) {
        const std::uint64_t threshold = (0 - bound) % bound;
        for (;;) {
            const std::uint64_t r = next();
            if (r >= threshold) {
                return r % bound;
            }
        }
    }

    // Uniform in [low, high] (inclusive), unbiased. Requires low <= high.
    std::int64_t between(std::int64_t low, std::int64_t high) {
        const auto span = static_cast<std::uint64_t>(high - low) + 1;
        return low + static_cast<std::int64_t>(span == 0 ? next() : below(span));
    }

    // Uniform in [0, 1) with 53 random bits.
    double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  private:
    static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
    std::uint64_t state_[4]{};
};

} // namespace culture::base
