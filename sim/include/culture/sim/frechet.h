#pragma once
// The discrete Frechet distance between two polylines (Eiter and Mannila): the shortest leash
// that lets two walkers traverse them point by point, never backwards. Computed exactly on a
// band around the diagonal that widens until the band provably holds an optimal coupling: every
// coupling leaving the band passes through a cell just outside it, so when all those cells are
// at least the band's answer away, the answer is exact. Boat trajectories of the same trial stay
// in step, so the band is narrow and the cost is about linear instead of quadratic.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace culture::sim {

// Holds the dynamic-programming rows: use one per thread.
class FrechetSolver {
  public:
    double distance(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b);
    // The full quadratic recurrence, for tests.
    static double reference(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b);

  private:
    // The squared answer within half-width `width`, and whether it is provably exact.
    double banded(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b,
                  std::size_t width, bool& exact);
    std::vector<double> prev_, cur_;
    std::vector<std::size_t> lo_, hi_;
};

} // namespace culture::sim
