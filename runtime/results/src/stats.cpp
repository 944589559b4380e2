#include "culture/results/stats.h"

#include <algorithm>
#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace culture::results {

Sample sample_of(std::span<const double> values) {
    Sample s;
    for (double x : values) {
        s.add(x);
    }
    return s;
}

Summary summarize(const Sample& m, double confidence) {
    Summary s;
    s.n = m.n();
    s.mean = m.mean();
    s.sd = std::sqrt(m.variance());
    s.low = s.high = s.mean;
    if (s.n > 1 && s.sd > 0) {
        const auto n = static_cast<double>(s.n);
        boost::math::students_t dist(n - 1);
        const double t = boost::math::quantile(dist, 0.5 + confidence / 2);
        const double half = t * s.sd / std::sqrt(n);
        s.low = s.mean - half;
        s.high = s.mean + half;
    }
    return s;
}

Summary summarize(std::span<const double> values, double confidence) {
    return summarize(sample_of(values), confidence);
}

Welch welch_test(const Sample& a, const Sample& b) {
    const auto xn = static_cast<double>(a.n()), yn = static_cast<double>(b.n());
    const double xv = a.variance(), yv = b.variance();
    Welch w;
    const double se2 = (xn > 0 ? xv / xn : 0) + (yn > 0 ? yv / yn : 0);
    if (a.n() < 2 || b.n() < 2 || se2 <= 0) {
        w.p = a.mean() == b.mean() ? 1.0 : 0.0;
        return w;
    }
    w.t = (a.mean() - b.mean()) / std::sqrt(se2);
    const double vx = xv / xn, vy = yv / yn;
    w.df = se2 * se2 / (vx * vx / (xn - 1) + vy * vy / (yn - 1));
    boost::math::students_t dist(w.df);
    w.p = 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(w.t)));
    return w;
}

Welch welch_test(std::span<const double> a, std::span<const double> b) {
    return welch_test(sample_of(a), sample_of(b));
}

Summary summarize_share(const Sample& sample, double confidence) {
    Summary s = summarize(sample, confidence);
    s.low = std::clamp(s.low, 0.0, 1.0);
    s.high = std::clamp(s.high, 0.0, 1.0);
    return s;
}

Summary summarize_share(std::span<const double> values, double confidence) {
    return summarize_share(sample_of(values), confidence);
}

namespace {

// Two-sided p of the signed-rank statistic W+ over n untied ranks 1..n: the number of subsets
// of {1..n} of each rank sum, counted (as doubles: 2^50 subsets stay exact enough).
double exact_signed_rank_p(std::size_t n, double w_plus) {
    const std::size_t total = n * (n + 1) / 2;
    std::vector<double> ways(total + 1, 0.0);
    ways[0] = 1;
    for (std::size_t rank = 1; rank <= n; ++rank) {
        for (std::size_t sum = total; sum >= rank; --sum) {
            ways[sum] += ways[sum - rank];
        }
    }
    const double subsets = std::ldexp(1.0, static_cast<int>(n));
    // P(W+ <= w) for the smaller tail, doubled: the distribution is symmetric about total / 2.
    const double w = std::min(w_plus, static_cast<double>(total) - w_plus);
    double tail = 0;
    for (std::size_t sum = 0; static_cast<double>(sum) <= w + 1e-9; ++sum) {
        tail += ways[sum];
    }
    return std::min(1.0, 2 * tail / subsets);
}

} // namespace

Paired paired_test(std::span<const double> a, std::span<const double> b) {
    if (a.size() != b.size()) {
        throw std::invalid_argument("paired_test: the two samples differ in size");
    }
    Paired out;
    out.n = a.size();
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        d[i] = a[i] - b[i];
    }
    const Sample m = sample_of(d);
    out.mean_difference = m.mean();
    const bool all_zero = std::all_of(d.begin(), d.end(), [](double x) { return x == 0; });
    if (d.size() < 2 || m.variance() <= 0) {
        out.p_t = m.mean() == 0 ? 1.0 : 0.0;
    } else {
        const auto n = static_cast<double>(m.n());
        out.df = n - 1;
        out.t = m.mean() / std::sqrt(m.variance() / n);
        boost::math::students_t dist(out.df);
        out.p_t = 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(out.t)));
    }

    // Signed ranks of the non-zero differences, ties at their mean rank.
    std::vector<double> nonzero;
    for (double x : d) {
        if (x != 0) {
            nonzero.push_back(x);
        }
    }
    std::sort(nonzero.begin(), nonzero.end(),
              [](double x, double y) { return std::fabs(x) < std::fabs(y); });
    const std::size_t n = nonzero.size();
    out.ranked = n;
    if (all_zero || n == 0) {
        return out;
    }
    double tie_term = 0; // sum of t^3 - t over groups of tied |d|
    bool ties = false;
    for (std::size_t i = 0; i < n;) {
        std::size_t j = i;
        while (j + 1 < n && std::fabs(nonzero[j + 1]) == std::fabs(nonzero[i])) {
            ++j;
        }
        const double rank = (static_cast<double>(i) + static_cast<double>(j)) / 2 + 1;
        for (std::size_t k = i; k <= j; ++k) {
            if (nonzero[k] > 0) {
                out.w_plus += rank;
            }
        }
        const auto t = static_cast<double>(j - i + 1);
        tie_term += t * t * t - t;
        ties = ties || j > i;
        i = j + 1;
    }
    if (!ties && n <= 50) {
        out.exact = true;
        out.p_wilcoxon = exact_signed_rank_p(n, out.w_plus);
        return out;
    }
    const auto nn = static_cast<double>(n);
    const double mean = nn * (nn + 1) / 4;
    const double var = nn * (nn + 1) * (2 * nn + 1) / 24 - tie_term / 48;
    if (var <= 0) {
        return out;
    }
    const double deviation = std::max(0.0, std::fabs(out.w_plus - mean) - 0.5);
    const boost::math::normal normal;
    out.p_wilcoxon = std::min(
        1.0, 2 * boost::math::cdf(boost::math::complement(normal, deviation / std::sqrt(var))));
    return out;
}

} // namespace culture::results
