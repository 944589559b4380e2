#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include "culture/results/stats.h"

#include <cmath>
#include <doctest/doctest.h>
#include <vector>

using namespace culture::results;

TEST_CASE("mean and 99% interval from the t distribution") {
    // mean 3, sd sqrt(2.5); t_{0.995, 4} = 4.604094871
    const std::vector<double> v{1, 2, 3, 4, 5};
    const Summary s = summarize(v, 0.99);
    CHECK(s.n == 5);
    CHECK(s.mean == doctest::Approx(3.0));
    CHECK(s.sd == doctest::Approx(std::sqrt(2.5)));
    CHECK(s.half_width() == doctest::Approx(4.604094871 * std::sqrt(2.5) / std::sqrt(5.0)));
    const Summary narrow = summarize(v, 0.95); // t_{0.975, 4} = 2.776445105
    CHECK(narrow.half_width() == doctest::Approx(2.776445105 * std::sqrt(0.5)));
}

TEST_CASE("degenerate samples") {
    CHECK(summarize(std::vector<double>{}).n == 0);
    const Summary one = summarize(std::vector<double>{0.25});
    CHECK(one.mean == 0.25);
    CHECK(one.low == 0.25);
    CHECK(one.high == 0.25);
}

TEST_CASE("Welch's t-test") {
    // Two samples with unequal variances; by hand: t = -2.4554, Welch-Satterthwaite df = 24.99,
    // two-sided p = 0.0214.
    const std::vector<double> a{27.5, 21.0, 19.0, 23.6, 17.0, 17.9, 16.9, 20.1,
                                21.9, 22.6, 23.1, 19.6, 19.0, 21.7, 21.4};
    const std::vector<double> b{27.1, 22.0, 20.8, 23.4, 23.4, 23.5, 25.8, 22.0,
                                24.8, 20.2, 21.9, 22.1, 22.9, 20.5, 24.4};
    const Welch w = welch_test(a, b);
    CHECK(w.t == doctest::Approx(-2.4554).epsilon(0.001));
    CHECK(w.df == doctest::Approx(24.99).epsilon(0.01));
    CHECK(w.p == doctest::Approx(0.0214).epsilon(0.03));
    const Welch same = welch_test(a, a);
    CHECK(same.t == doctest::Approx(0.0));
    CHECK(same.p == doctest::Approx(1.0));
    CHECK(welch_test(std::vector<double>{1, 1}, std::vector<double>{2, 2}).p == 0.0);
}
