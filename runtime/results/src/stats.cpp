#include "culture/results/stats.h"

#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace culture::results {

namespace {

struct Moments {
    double n = 0, mean = 0, var = 0;
};

Moments moments(std::span<const double> v) {
    Moments m;
    m.n = static_cast<double>(v.size());
    if (v.empty()) {
        return m;
    }
    // Welford: stable for long runs of nearly equal rates.
    double mean = 0, m2 = 0, k = 0;
    for (double x : v) {
        k += 1;
        const double d = x - mean;
        mean += d / k;
        m2 += d * (x - mean);
    }
    m.mean = mean;
    m.var = v.size() > 1 ? m2 / (m.n - 1) : 0;
    return m;
}

} // namespace

Summary summarize(std::span<const double> values, double confidence) {
    Summary s;
    const Moments m = moments(values);
    s.n = values.size();
    s.mean = m.mean;
    s.sd = std::sqrt(m.var);
    s.low = s.high = s.mean;
    if (s.n > 1 && s.sd > 0) {
        boost::math::students_t dist(m.n - 1);
        const double t = boost::math::quantile(dist, 0.5 + confidence / 2);
        const double half = t * s.sd / std::sqrt(m.n);
        s.low = s.mean - half;
        s.high = s.mean + half;
    }
    return s;
}

Welch welch_test(std::span<const double> a, std::span<const double> b) {
    const Moments x = moments(a), y = moments(b);
    Welch w;
    const double se2 = (x.n > 0 ? x.var / x.n : 0) + (y.n > 0 ? y.var / y.n : 0);
    if (a.size() < 2 || b.size() < 2 || se2 <= 0) {
        w.p = x.mean == y.mean ? 1.0 : 0.0;
        return w;
    }
    w.t = (x.mean - y.mean) / std::sqrt(se2);
    const double vx = x.var / x.n, vy = y.var / y.n;
    w.df = se2 * se2 / (vx * vx / (x.n - 1) + vy * vy / (y.n - 1));
    boost::math::students_t dist(w.df);
    w.p = 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(w.t)));
    return w;
}

} // namespace culture::results
