#include "culture/base/rng.h"
#include "culture/sim/frechet.h"

#include <doctest/doctest.h>
#include <vector>

using namespace culture;
using sim::FrechetSolver;

namespace {

// A path along x with a lateral detour, sampled every `step` metres.
std::vector<Eigen::Vector2d> walk(base::Rng& rng, std::size_t n, double step, double wobble) {
    std::vector<Eigen::Vector2d> p;
    double y = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        y += (rng.unit() - 0.5) * wobble;
        p.emplace_back(step * static_cast<double>(i), y);
    }
    return p;
}

} // namespace

TEST_CASE("known discrete Frechet distances") {
    FrechetSolver s;
    const std::vector<Eigen::Vector2d> a{{0, 0}, {1, 0}, {2, 0}};
    const std::vector<Eigen::Vector2d> b{{0, 1}, {1, 1}, {2, 1}};
    CHECK(s.distance(a, b) == doctest::Approx(1.0));
    CHECK(s.distance(a, a) == 0.0);
    const std::vector<Eigen::Vector2d> c{{0, 0}, {2, 0}};
    CHECK(s.distance(a, c) == doctest::Approx(1.0)); // the middle point waits
}

TEST_CASE("the banded computation equals the full recurrence") {
    base::Rng rng(11);
    FrechetSolver s;
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = 2 + rng.below(120), m = 2 + rng.below(120);
        // Paths in step, out of step, and unrelated.
        const double wobble = trial % 3 == 0 ? 1.0 : 40.0;
        auto a = walk(rng, n, 30.0, wobble);
        auto b = walk(rng, m, 30.0 * static_cast<double>(n) / static_cast<double>(m), wobble);
        if (trial % 5 == 0) {
            for (auto& p : b) {
                p.x() = 3000.0 - p.x(); // backwards: the band cannot hold the coupling
            }
        }
        CHECK(s.distance(a, b) == doctest::Approx(FrechetSolver::reference(a, b)));
    }
}
