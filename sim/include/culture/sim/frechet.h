#pragma once
// The discrete Frechet distance between two polylines (Eiter and Mannila): the shortest leash
// that lets two walkers traverse them point by point, never backwards. Computed exactly: a greedy
// coupling's cost bounds the distance from above, and the recurrence runs on the cells within
// that bound only (a coupling within it passes through no other cell), row by row from where the
// row above has them. Boat trajectories of the same trial stay near each other, so few cells of
// a row are within the bound and the cost is about linear instead of quadratic.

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
    // The squared distance, given `bound`, the squared cost of some coupling.
    double below(std::span<const Eigen::Vector2d> a, std::span<const Eigen::Vector2d> b,
                 double bound);
    std::vector<double> prev_, cur_;
};

} // namespace culture::sim
