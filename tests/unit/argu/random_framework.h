#pragma once
// Random small frameworks for property tests: sizes 0..max_n, attack densities from sparse to
// dense, self-attacks, and planted odd and even cycles.

#include "culture/argu/framework.h"
#include "culture/base/rng.h"

#include <vector>

namespace culture::argu::testing {

inline Framework random_framework(base::Rng& rng, std::uint32_t max_n) {
    const auto n = static_cast<std::uint32_t>(rng.below(max_n + 1));
    std::vector<Attack> attacks;
    if (n == 0) {
        return Framework(0, attacks);
    }
    const double density = rng.unit() * 0.45;
    for (NodeId a = 0; a < n; ++a) {
        for (NodeId b = 0; b < n; ++b) {
            const double p = a == b ? density * 0.3 : density;
            if (rng.unit() < p) {
                attacks.push_back({a, b});
            }
        }
    }
    // A planted cycle of length 1..n (odd and even alike).
    if (rng.below(2) == 0) {
        const auto len = static_cast<std::uint32_t>(1 + rng.below(n));
        const auto start = static_cast<std::uint32_t>(rng.below(n));
        for (std::uint32_t k = 0; k < len; ++k) {
            attacks.push_back({(start + k) % n, (start + (k + 1) % len) % n});
        }
    }
    return Framework(n, attacks);
}

} // namespace culture::argu::testing
