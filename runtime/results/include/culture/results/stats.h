#pragma once
// Statistics for study reports, with Boost.Math: the mean of per-trial values with its
// confidence interval (Student's t), Welch's unequal-variance t-test for independent samples,
// and for paired samples (the simulator runs every strategy on the same trials: the same boats,
// starts and goals) the paired t-test and Wilcoxon's signed-rank test.

#include <cstddef>
#include <span>

namespace culture::results {

// The running count, mean and variance of a sample (Welford's update: stable for long runs of
// nearly equal rates), so that a report summarises a cell of any number of trials in constant
// memory. Adding the values one by one gives exactly what the span overloads below compute.
class Sample {
  public:
    void add(double x) {
        ++n_;
        const double d = x - mean_;
        mean_ += d / static_cast<double>(n_);
        m2_ += d * (x - mean_);
    }
    std::size_t n() const { return n_; }
    double mean() const { return mean_; }
    // The sample variance (n - 1); 0 for fewer than two values.
    double variance() const { return n_ > 1 ? m2_ / static_cast<double>(n_ - 1) : 0; }

  private:
    std::size_t n_ = 0;
    double mean_ = 0, m2_ = 0;
};
Sample sample_of(std::span<const double> values);

struct Summary {
    std::size_t n = 0;
    double mean = 0, sd = 0;  // sample standard deviation (n - 1)
    double low = 0, high = 0; // mean -/+ t_{(1+confidence)/2, n-1} * sd / sqrt(n)
    double half_width() const { return (high - low) / 2; }
};

// n = 0 gives all zeros; n = 1 an interval of width 0 (no spread can be estimated).
Summary summarize(const Sample& sample, double confidence = 0.99);
Summary summarize(std::span<const double> values, double confidence = 0.99);

// The same for a share (a rate in [0, 1], e.g. the share of dialogues conceded): the t interval
// clipped to [0, 1]. The share's true mean lies in [0, 1], so clipping loses no coverage; the
// symmetric t interval crosses a bound when the mean is near it and the trials are few (a mean
// of 0.002 +- 0.004), and an interval reaching below 0 claims nothing a reader can use.
Summary summarize_share(const Sample& sample, double confidence = 0.99);
Summary summarize_share(std::span<const double> values, double confidence = 0.99);

struct Welch {
    double t = 0, df = 0, p = 1; // two-sided p-value
};

// Welch's t-test of equal means. Samples with fewer than 2 values or no variance at all give
// t = 0, p = 1 when the means are equal and p = 0 when they differ.
Welch welch_test(const Sample& a, const Sample& b);
Welch welch_test(std::span<const double> a, std::span<const double> b);

// Tests of a paired sample: a[i] and b[i] are measured on the same unit (trial, boat).
struct Paired {
    std::size_t n = 0;          // pairs
    double mean_difference = 0; // mean of a[i] - b[i]
    // Paired t-test of a zero mean difference: t, df = n - 1, two-sided p. Fewer than 2 pairs
    // or differences without variance give t = 0 and p = 1 when every difference is 0, else 0.
    double t = 0, df = 0, p_t = 1;
    // Wilcoxon's signed-rank test of a median difference of 0 (zero differences dropped, ties
    // given their mean rank): w_plus is the sum of the ranks of the positive differences over
    // `ranked` non-zero differences; p exact (the distribution of W+ by counting) when there are
    // at most 50 and no ties, else the normal approximation with the tie and continuity
    // corrections. p = 1 when every difference is 0.
    std::size_t ranked = 0;
    double w_plus = 0, p_wilcoxon = 1;
    bool exact = false;
};
// Throws std::invalid_argument when the samples differ in size.
Paired paired_test(std::span<const double> a, std::span<const double> b);

} // namespace culture::results
