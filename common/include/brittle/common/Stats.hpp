#pragma once
/// \file Stats.hpp
/// Sample statistics and least-squares fits shared by the modules: mean, sample standard
/// deviation, a straight line with standard errors, the slope over an abscissa window,
/// linear least squares on given basis values, polynomial fits and observed convergence
/// orders.  Each function fixes its order of arithmetic.  fit_line and slope_in_window
/// are inline: they compile with the caller's floating-point options (the lattice module
/// builds for the native CPU, where the compiler fuses multiply-adds), so a caller gets
/// the same bits as from its own loop.
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "brittle/common/Error.hpp"

namespace brittle::stats {

/// Arithmetic mean (sum in index order, then one division).  Throws Error for no values.
double mean(const std::vector<double>& v);
/// Sample standard deviation (n − 1 in the denominator, two passes about the mean);
/// 0 for fewer than two values.
double sample_sd(const std::vector<double>& v);

/// Least-squares straight line y = intercept + slope x with standard errors.
struct LineFit {
    double intercept = 0, slope = 0;
    double intercept_se = 0, slope_se = 0;  ///< standard errors (0 for n = 2)
    double r2 = 0;                          ///< coefficient of determination (1 when all y are equal)
    int n = 0;                              ///< number of points
};
/// Fit about the means (two passes: means, then centred sums), residual variance
/// rss/(n − 2).  Throws Error for fewer than two points, sizes that differ, or all x equal.
inline LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
    LineFit f;
    f.n = static_cast<int>(x.size());
    if (x.size() != y.size() || f.n < 2) throw Error("fit_line: need at least two (x, y) points of equal count");
    const auto n = static_cast<std::size_t>(f.n);
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= f.n;
    my /= f.n;
    double sxx = 0, sxy = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
        syy += (y[i] - my) * (y[i] - my);
    }
    if (!(sxx > 0.0)) throw Error("fit_line: all x are equal");
    f.slope = sxy / sxx;
    f.intercept = my - f.slope * mx;
    double rss = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = y[i] - f.intercept - f.slope * x[i];
        rss += r * r;
    }
    f.r2 = syy > 0 ? 1.0 - rss / syy : 1.0;
    if (f.n > 2) {
        const double s2 = rss / (f.n - 2);
        f.slope_se = std::sqrt(s2 / sxx);
        double sx2 = 0;
        for (double v : x) sx2 += v * v;
        f.intercept_se = std::sqrt(s2 * sx2 / (f.n * sxx));
    }
    return f;
}

/// Least-squares slope of the points with lo ≤ x ≤ hi, from the raw sums in one pass,
/// (n Σxy − Σx Σy) / (n Σx² − (Σx)²); NaN for fewer than two points or all x equal.
inline double slope_in_window(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi) {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
        if (x[k] < lo || x[k] > hi) continue;
        n += 1;
        sx += x[k];
        sy += y[k];
        sxx += x[k] * x[k];
        sxy += x[k] * y[k];
    }
    const double d = n * sxx - sx * sx;
    if (n < 2 || !(d > 0)) return std::numeric_limits<double>::quiet_NaN();
    return (n * sxy - sx * sy) / d;
}

/// Least squares y ≈ Σ c_k f_k(x) for given basis values (rows: points, columns: basis),
/// solved by Householder QR (Eigen).  Throws Error when rows and values differ or there
/// are fewer points than unknowns.
std::vector<double> least_squares(const std::vector<std::vector<double>>& basis_rows, const std::vector<double>& y);
/// Polynomial coefficients c0 + c1 x + … + c_d x^d by least_squares on the monomials.
std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y, int degree);
/// Slope of log(err) against log(h) over the pairs with both positive (polyfit of degree
/// 1): the observed convergence order.  Throws Error for fewer than two such pairs.
double observed_order(const std::vector<double>& h, const std::vector<double>& err);

}  // namespace brittle::stats
