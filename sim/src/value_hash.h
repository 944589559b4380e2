#pragma once
// The identity hash of a set of values (the model's constants, params.cpp; a scenario's content,
// scenario.cpp): each value's bits chained through base::derive_seed from a salt, so that any
// value changed changes the hash.

#include "culture/base/rng.h"

#include <Eigen/Core>
#include <bit>
#include <cstdint>

namespace culture::sim {

struct ValueHasher {
    std::uint64_t h;
    explicit ValueHasher(std::uint64_t salt) : h(salt) {}
    ValueHasher& operator<<(double v) {
        h = base::derive_seed(h, std::bit_cast<std::uint64_t>(v));
        return *this;
    }
    ValueHasher& operator<<(std::uint64_t v) {
        h = base::derive_seed(h, v);
        return *this;
    }
    ValueHasher& operator<<(std::uint32_t v) { return *this << std::uint64_t{v}; }
    ValueHasher& operator<<(const Eigen::Vector2d& v) { return *this << v.x() << v.y(); }
};

} // namespace culture::sim
