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
    // Where the greedy coupling (the bound) is not the best: it first moves a's walker to the
    // nearer (2, 0), then b's must pass (5, 2), sqrt(13) away; b's walker going first keeps the
    // leash at 3.
    const std::vector<Eigen::Vector2d> d{{4, 0}, {2, 0}};
    const std::vector<Eigen::Vector2d> e{{4, 0}, {5, 2}, {2, 3}};
    CHECK(s.distance(d, e) == 3.0);
}

TEST_CASE("the pruned computation equals the full recurrence") {
    base::Rng rng(11);
    FrechetSolver s;
    for (int trial = 0; trial < 300; ++trial) {
        const std::size_t n = 1 + rng.below(120), m = 1 + rng.below(120);
        // Paths in step, out of step, and unrelated.
        const double wobble = trial % 3 == 0 ? 1.0 : 40.0;
        auto a = walk(rng, n, 30.0, wobble);
        auto b = walk(rng, m, 30.0 * static_cast<double>(n) / static_cast<double>(m), wobble);
        if (trial % 5 == 0) {
            for (auto& p : b) {
                p.x() = 3000.0 - p.x(); // backwards: far from the diagonal
            }
        }
        CHECK(s.distance(a, b) == FrechetSolver::reference(a, b)); // exact: the same cell
    }
}
