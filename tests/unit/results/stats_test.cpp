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

TEST_CASE("a share's interval stays in [0, 1]") {
    const std::vector<double> rare{0, 0, 0, 0.01};
    const Summary t = summarize(rare, 0.99);
    REQUIRE(t.low < 0); // the plain t interval crosses 0
    const Summary s = summarize_share(rare, 0.99);
    CHECK(s.mean == t.mean);
    CHECK(s.low == 0.0);
    CHECK(s.high == t.high);
    const Summary common = summarize_share(std::vector<double>{1, 1, 1, 0.99}, 0.99);
    CHECK(common.high == 1.0);
    CHECK(common.low > 0.9);
}

TEST_CASE("paired tests on Darwin's Zea mays (Fisher 1935)") {
    // Differences crossed - self-fertilised (eighths of an inch), 15 pairs. Fisher: t = 2.148 on
    // 14 df, p = 0.0497; signed-rank W- = 24 (ranks 10 and 14), W+ = 96, exact two-sided
    // p = 0.041259765625 (as scipy.stats.wilcoxon gives).
    const std::vector<double> d{6, 8, 14, 16, 23, 24, 28, 29, 41, -48, 49, 56, 60, -67, 75};
    std::vector<double> a, b;
    for (double x : d) { // the same differences as two paired samples around 100
        a.push_back(100 + x);
        b.push_back(100);
    }
    const Paired p = paired_test(a, b);
    CHECK(p.n == 15);
    CHECK(p.mean_difference == doctest::Approx(314.0 / 15));
    CHECK(p.df == 14);
    CHECK(p.t == doctest::Approx(2.14798746).epsilon(1e-6));
    CHECK(p.p_t == doctest::Approx(0.0497).epsilon(0.01));
    CHECK(p.ranked == 15);
    CHECK(p.w_plus == 96);
    CHECK(p.exact);
    CHECK(p.p_wilcoxon == doctest::Approx(0.041259765625).epsilon(1e-9));
    // Swapping the samples mirrors the statistics, not the p-values.
    const Paired q = paired_test(b, a);
    CHECK(q.t == doctest::Approx(-p.t));
    CHECK(q.p_t == doctest::Approx(p.p_t));
    CHECK(q.w_plus == 24);
    CHECK(q.p_wilcoxon == doctest::Approx(p.p_wilcoxon));
}

TEST_CASE("paired tests: ties, zeros, the normal approximation, bad input") {
    // Zero differences are dropped; tied |d| share their mean rank: d = 0, 1, -1, 2, 2, 3 ranks
    // the five non-zero ones 1.5, 1.5, 3.5, 3.5, 5 -> W+ = 1.5 + 3.5 + 3.5 + 5 = 13.5.
    const std::vector<double> a{5, 6, 4, 7, 7, 8}, b{5, 5, 5, 5, 5, 5};
    const Paired p = paired_test(a, b);
    CHECK(p.ranked == 5);
    CHECK(p.w_plus == 13.5);
    CHECK_FALSE(p.exact);
    // Normal approximation: mean 7.5, variance 5*6*11/24 - (6 + 6)/48 = 13.5, continuity 0.5:
    CHECK(p.p_wilcoxon == doctest::Approx(0.134417).epsilon(1e-4)); // 2 (1 - Phi(5.5 / sqrt(13.5)))
    // Identical samples: nothing to test.
    const Paired same = paired_test(a, a);
    CHECK(same.p_t == 1.0);
    CHECK(same.p_wilcoxon == 1.0);
    // A constant shift: no variance of the differences, but they are not zero.
    CHECK(paired_test(std::vector<double>{2, 3}, std::vector<double>{1, 2}).p_t == 0.0);
    // 60 untied differences, W+ = 1200 of 1830: the normal approximation, z = 2.09, p = 0.036.
    std::vector<double> x, y;
    for (int i = 1; i <= 60; ++i) {
        x.push_back(i % 3 == 0 ? -i : i);
        y.push_back(0);
    }
    const Paired big = paired_test(x, y);
    CHECK_FALSE(big.exact);
    CHECK(big.w_plus == 1200);
    CHECK(big.p_wilcoxon == doctest::Approx(0.0362).epsilon(0.01));
    CHECK_THROWS_AS(paired_test(std::vector<double>{1}, std::vector<double>{1, 2}),
                    std::invalid_argument);
}
