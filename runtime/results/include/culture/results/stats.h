#pragma once
// Statistics for study reports, with Boost.Math's Student t distribution: the mean of
// per-trial values with its confidence interval, and Welch's unequal-variance t-test.

#include <cstddef>
#include <span>

namespace culture::results {

struct Summary {
    std::size_t n = 0;
    double mean = 0, sd = 0;  // sample standard deviation (n - 1)
    double low = 0, high = 0; // mean -/+ t_{(1+confidence)/2, n-1} * sd / sqrt(n)
    double half_width() const { return (high - low) / 2; }
};

// n = 0 gives all zeros; n = 1 an interval of width 0 (no spread can be estimated).
Summary summarize(std::span<const double> values, double confidence = 0.99);

struct Welch {
    double t = 0, df = 0, p = 1; // two-sided p-value
};

// Welch's t-test of equal means. Samples with fewer than 2 values or no variance at all give
// t = 0, p = 1 when the means are equal and p = 0 when they differ.
Welch welch_test(std::span<const double> a, std::span<const double> b);

} // namespace culture::results
