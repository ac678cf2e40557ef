// brittle::stats: exact recovery on exact data, the stated standard errors against
// their textbook values, and the documented edge cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "brittle/common/Error.hpp"
#include "brittle/common/Stats.hpp"

using namespace brittle;

TEST_CASE("common.stats: mean and sample sd of known values", "[common][stats]") {
    CHECK(stats::mean({1.0, 2.0, 3.0, 4.0}) == 2.5);
    // Σ(x − 2.5)² = 5 over n − 1 = 3
    CHECK(stats::sample_sd({1.0, 2.0, 3.0, 4.0}) == Approx(std::sqrt(5.0 / 3.0)).epsilon(1e-15));
    CHECK(stats::sample_sd({7.0}) == 0.0);
    CHECK_THROWS_AS(stats::mean({}), Error);
}

TEST_CASE("common.stats: fit_line recovers a line and states textbook standard errors", "[common][stats]") {
    // exact line y = 2 − 0.5 x: exact recovery, zero standard errors, R² = 1
    const std::vector<double> x{0.0, 1.0, 2.0, 3.0, 4.0};
    std::vector<double> y;
    for (double v : x) y.push_back(2.0 - 0.5 * v);
    auto f = stats::fit_line(x, y);
    CHECK(f.n == 5);
    CHECK(f.slope == Approx(-0.5).epsilon(1e-14));
    CHECK(f.intercept == Approx(2.0).epsilon(1e-14));
    CHECK(f.r2 == Approx(1.0).epsilon(1e-14));
    CHECK(f.slope_se == Approx(0.0).margin(1e-15));
    // residuals (+1, −1, 0, −1, +1) added (orthogonal to 1 and x): the same line, rss = 4,
    // s² = rss/(n − 2) = 4/3, Sxx = 10: se(b) = √(s²/Sxx), se(a) = √(s² Σx²/(n Sxx)) = √(s² 30/50)
    const std::vector<double> r{1.0, -1.0, 0.0, -1.0, 1.0};
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += r[i];
    f = stats::fit_line(x, y);
    CHECK(f.slope == Approx(-0.5).epsilon(1e-14));
    CHECK(f.intercept == Approx(2.0).epsilon(1e-14));
    CHECK(f.slope_se == Approx(std::sqrt(4.0 / 3.0 / 10.0)).epsilon(1e-14));
    CHECK(f.intercept_se == Approx(std::sqrt(4.0 / 3.0 * 30.0 / 50.0)).epsilon(1e-14));
    // Syy = Σ(y − ȳ)² = 0.25·10 + 4 = 6.5 (fitted and residual parts are orthogonal)
    CHECK(f.r2 == Approx(1.0 - 4.0 / 6.5).epsilon(1e-14));
    // two points: a line through them, no standard errors
    f = stats::fit_line({1.0, 3.0}, {1.0, 5.0});
    CHECK(f.slope == 2.0);
    CHECK(f.intercept == -1.0);
    CHECK(f.slope_se == 0.0);
    CHECK_THROWS_AS(stats::fit_line({1.0}, {2.0}), Error);
    CHECK_THROWS_AS(stats::fit_line({1.0, 1.0}, {2.0, 3.0}), Error);
    CHECK_THROWS_AS(stats::fit_line({1.0, 2.0}, {2.0}), Error);
}

TEST_CASE("common.stats: slope_in_window uses only the points inside the window", "[common][stats]") {
    // y = 3x on [0, 4], a different line outside: the window [0, 4] sees only the first
    std::vector<double> x, y;
    for (int k = 0; k <= 10; ++k) {
        x.push_back(k);
        y.push_back(k <= 4 ? 3.0 * k : 100.0 - k);
    }
    CHECK(stats::slope_in_window(x, y, 0.0, 4.0) == Approx(3.0).epsilon(1e-14));
    CHECK(stats::slope_in_window(x, y, 5.0, 10.0) == Approx(-1.0).epsilon(1e-14));
    CHECK(std::isnan(stats::slope_in_window(x, y, 4.5, 4.9)));  // no point
    CHECK(std::isnan(stats::slope_in_window(x, y, 4.0, 4.5)));  // one point
}

TEST_CASE("common.stats: polyfit, least_squares and observed_order on exact data", "[common][stats]") {
    // y = 1 − 2x + 0.5x² at 6 points: the quadratic is recovered to round-off
    std::vector<double> x, y;
    for (int k = 0; k < 6; ++k) {
        x.push_back(0.3 * k - 0.5);
        y.push_back(1.0 - 2.0 * x.back() + 0.5 * x.back() * x.back());
    }
    const auto c = stats::polyfit(x, y, 2);
    REQUIRE(c.size() == 3);
    CHECK(c[0] == Approx(1.0).epsilon(1e-12));
    CHECK(c[1] == Approx(-2.0).epsilon(1e-12));
    CHECK(c[2] == Approx(0.5).epsilon(1e-12));
    // least squares with a basis that cannot fit: the mean of (1, 2, 6) for a constant
    CHECK(stats::least_squares({{1.0}, {1.0}, {1.0}}, {1.0, 2.0, 6.0})[0] == Approx(3.0).epsilon(1e-14));
    CHECK_THROWS_AS(stats::least_squares({{1.0, 2.0}}, {1.0}), Error);
    CHECK_THROWS_AS(stats::least_squares({{1.0}}, {1.0, 2.0}), Error);
    // err = 3 h²: order 2; non-positive pairs are skipped
    CHECK(stats::observed_order({0.1, 0.05, 0.025, 0.0}, {3e-2, 7.5e-3, 1.875e-3, 1.0}) == Approx(2.0).epsilon(1e-12));
    CHECK_THROWS_AS(stats::observed_order({0.1}, {1.0}), Error);
}
