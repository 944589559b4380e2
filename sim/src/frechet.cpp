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

double FrechetSolver::banded(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b,
                             std::size_t width, bool& exact) {
    const std::size_t n = a.size(), m = b.size();
    lo_.resize(n);
    hi_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        // The band follows the diagonal from (0, 0) to (n-1, m-1).
        const std::size_t centre = n == 1 ? m - 1 : (i * (m - 1) + (n - 1) / 2) / (n - 1);
        lo_[i] = centre > width ? centre - width : 0;
        hi_[i] = std::min(centre + width, m - 1);
    }
    prev_.assign(m, kInf);
    cur_.assign(m, kInf);
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = lo_[i]; j <= hi_[i]; ++j) {
            double before = i == 0 && j == 0 ? 0.0 : prev_[j];
            if (j > 0) {
                before = std::min({before, cur_[j - 1], prev_[j - 1]});
            }
            cur_[j] = std::max(before, dist2(a[i], b[j]));
        }
        if (i + 1 < n) {
            if (i > 0) {
                std::fill(prev_.begin() + static_cast<std::ptrdiff_t>(lo_[i - 1]),
                          prev_.begin() + static_cast<std::ptrdiff_t>(hi_[i - 1]) + 1, kInf);
            }
            std::swap(prev_, cur_);
        }
    }
    const double answer = cur_[m - 1];
    // The rim: cells outside the band one step from a band cell.
    double rim = kInf;
    for (std::size_t i = 0; i < n; ++i) {
        if (hi_[i] + 1 < m) {
            rim = std::min(rim, dist2(a[i], b[hi_[i] + 1]));
        }
        if (i + 1 < n) {
            for (std::size_t j = lo_[i]; j <= std::min(hi_[i] + 1, m - 1); ++j) {
                if (j < lo_[i + 1] || j > hi_[i + 1]) {
                    rim = std::min(rim, dist2(a[i + 1], b[j]));
                }
            }
        }
    }
    exact = rim >= answer;
    return answer;
}

double FrechetSolver::distance(std::span<const Eigen::Vector2d> a,
                               std::span<const Eigen::Vector2d> b) {
    if (a.empty() || b.empty()) {
        return 0.0;
    }
    const std::size_t longer = std::max(a.size(), b.size());
    const std::size_t shorter = std::min(a.size(), b.size());
    std::size_t width = 8 + (longer + shorter - 1) / shorter;
    for (;;) {
        bool exact = false;
        const double answer = banded(a, b, width, exact);
        if (exact || width >= longer) {
            return std::sqrt(answer);
        }
        width *= 4;
    }
}

} // namespace culture::sim
