#include "brittle/common/Stats.hpp"

#include <cmath>
#include <cstddef>
#include <numeric>

#include <Eigen/Dense>

#include "brittle/common/Error.hpp"

namespace brittle::stats {

double mean(const std::vector<double>& v) {
    if (v.empty()) throw Error("mean of no values");
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

double sample_sd(const std::vector<double>& v) {
    if (v.size() < 2) return 0.0;
    const double m = mean(v);
    double s = 0.0;
    for (double x : v) s += (x - m) * (x - m);
    return std::sqrt(s / static_cast<double>(v.size() - 1));
}

std::vector<double> least_squares(const std::vector<std::vector<double>>& basis_rows, const std::vector<double>& y) {
    if (basis_rows.empty() || basis_rows.size() != y.size()) throw Error("least_squares: rows and values differ");
    const auto n = static_cast<Eigen::Index>(basis_rows.size());
    const auto m = static_cast<Eigen::Index>(basis_rows.front().size());
    if (n < m) throw Error("least_squares: fewer points than unknowns");
    Eigen::MatrixXd a(n, m);
    Eigen::VectorXd b(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        for (Eigen::Index j = 0; j < m; ++j) a(i, j) = basis_rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
        b(i) = y[static_cast<std::size_t>(i)];
    }
    const Eigen::VectorXd c = a.householderQr().solve(b);
    return {c.data(), c.data() + c.size()};
}

std::vector<double> polyfit(const std::vector<double>& x, const std::vector<double>& y, int degree) {
    std::vector<std::vector<double>> rows;
    for (double xi : x) {
        std::vector<double> r;
        double p = 1.0;
        for (int k = 0; k <= degree; ++k, p *= xi) r.push_back(p);
        rows.push_back(std::move(r));
    }
    return least_squares(rows, y);
}

double observed_order(const std::vector<double>& h, const std::vector<double>& err) {
    std::vector<double> lx, ly;
    for (std::size_t i = 0; i < h.size() && i < err.size(); ++i)
        if (h[i] > 0.0 && err[i] > 0.0) {
            lx.push_back(std::log(h[i]));
            ly.push_back(std::log(err[i]));
        }
    if (lx.size() < 2) throw Error("observed_order: fewer than two positive (h, error) pairs");
    return polyfit(lx, ly, 1)[1];
}

}  // namespace brittle::stats
