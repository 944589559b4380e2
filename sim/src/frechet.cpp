#include "culture/sim/frechet.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace culture::sim {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double dist2(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - q).squaredNorm();
}

// The squared cost of a greedy coupling: from (0, 0), each step to the nearest of the three
// next cells (diagonal on ties). Any coupling's cost bounds the distance from above; boat paths
// of one trial stay near each other, so this one is close to the optimum.
double greedy_coupling(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b) {
    const std::size_t n = a.size(), m = b.size();
    std::size_t i = 0, j = 0;
    double cost = dist2(a[0], b[0]);
    while (i + 1 < n || j + 1 < m) {
        if (i + 1 == n) {
            ++j;
        } else if (j + 1 == m) {
            ++i;
        } else {
            const double diagonal = dist2(a[i + 1], b[j + 1]);
            const double along_b = dist2(a[i], b[j + 1]), along_a = dist2(a[i + 1], b[j]);
            if (diagonal <= along_b && diagonal <= along_a) {
                ++i;
                ++j;
            } else if (along_b < along_a) {
                ++j;
            } else {
                ++i;
            }
        }
        cost = std::max(cost, dist2(a[i], b[j]));
    }
    return cost;
}

} // namespace

double FrechetSolver::reference(std::span<const Eigen::Vector2d> a,
                                std::span<const Eigen::Vector2d> b) {
    if (a.empty() || b.empty()) {
        return 0.0;
    }
    std::vector<double> c(a.size() * b.size());
    auto at = [&](std::size_t i, std::size_t j) -> double& { return c[i * b.size() + j]; };
    for (std::size_t i = 0; i < a.size(); ++i) {
        for (std::size_t j = 0; j < b.size(); ++j) {
            double before = kInf;
            if (i == 0 && j == 0) {
                before = 0.0;
            }
            if (i > 0) {
                before = std::min(before, at(i - 1, j));
            }
            if (j > 0) {
                before = std::min(before, at(i, j - 1));
            }
            if (i > 0 && j > 0) {
                before = std::min(before, at(i - 1, j - 1));
            }
            at(i, j) = std::max(before, dist2(a[i], b[j]));
        }
    }
    return std::sqrt(at(a.size() - 1, b.size() - 1));
}

double FrechetSolver::below(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b,
                            double bound) {
    const std::size_t n = a.size(), m = b.size();
    prev_.resize(m);
    cur_.resize(m);
    // Row i's cells at most the bound lie in [lo, hi] (their values there, +inf for the cells
    // between that are above it). Row 0 walks along b.
    std::size_t lo = 0, hi = 0;
    double left = dist2(a[0], b[0]);
    cur_[0] = left;
    for (std::size_t j = 1; j < m; ++j) {
        left = std::max(left, dist2(a[0], b[j]));
        if (left > bound) {
            break;
        }
        cur_[j] = left;
        hi = j;
    }
    for (std::size_t i = 1; i < n; ++i) {
        std::swap(prev_, cur_);
        const std::size_t above_lo = lo, above_hi = hi;
        lo = m;
        left = kInf;
        // From the row above's first cell on, while some predecessor is at most the bound:
        // above (j <= above_hi), diagonal (j - 1 in [above_lo, above_hi]) or left.
        for (std::size_t j = above_lo; j < m && (j <= above_hi + 1 || left <= bound); ++j) {
            double before = left;
            if (j <= above_hi) {
                before = std::min(before, prev_[j]);
            }
            if (j > above_lo && j - 1 <= above_hi) {
                before = std::min(before, prev_[j - 1]);
            }
            const double v = before <= bound ? std::max(before, dist2(a[i], b[j])) : kInf;
            left = v <= bound ? v : kInf;
            cur_[j] = left;
            if (left <= bound) {
                lo = std::min(lo, j);
                hi = j;
            }
        }
        if (lo == m) {
            return bound; // no coupling within the bound: it was not a coupling's cost
        }
    }
    // The last cell is in the last row's range: the bound is some coupling's cost.
    return hi == m - 1 ? cur_[m - 1] : bound;
}

double FrechetSolver::distance(std::span<const Eigen::Vector2d> a,
                               std::span<const Eigen::Vector2d> b) {
    if (a.empty() || b.empty()) {
        return 0.0;
    }
    return std::sqrt(below(a, b, greedy_coupling(a, b)));
}

} // namespace culture::sim
