#include "brittle/validation/Metrics.hpp"

#include <algorithm>
#include <cmath>

#include "brittle/common/Error.hpp"

namespace brittle::validation {

double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
    if (x.size() != y.size() || x.empty()) throw Error("interpolate: x and y differ in size or are empty");
    if (at < x.front() || at > x.back())
        throw Error("interpolate: " + std::to_string(at) + " outside [" + std::to_string(x.front()) + ", " +
                    std::to_string(x.back()) + "]");
    const auto it = std::lower_bound(x.begin(), x.end(), at);
    const std::size_t i = static_cast<std::size_t>(it - x.begin());
    if (i == 0) return y.front();
    const double x0 = x[i - 1], x1 = x[i];
    if (x1 == x0) return y[i];
    const double w = (at - x0) / (x1 - x0);
    return (1.0 - w) * y[i - 1] + w * y[i];
}

WindowError window_error(const std::vector<double>& xa, const std::vector<double>& ya,
                         const std::vector<double>& xb, const std::vector<double>& yb, double lo, double hi) {
    WindowError e;
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < xa.size(); ++i) {
        if (xa[i] < lo || xa[i] > hi || xa[i] < xb.front() || xa[i] > xb.back()) continue;
        const double b = interpolate(xb, yb, xa[i]);
        const double d = ya[i] - b;
        num += d * d;
        den += b * b;
        if (std::abs(d) > e.max_abs) {
            e.max_abs = std::abs(d);
            e.at_max = xa[i];
        }
        e.peak_a = std::max(e.peak_a, std::abs(ya[i]));
        e.peak_b = std::max(e.peak_b, std::abs(b));
        ++e.points;
    }
    if (e.points == 0) throw Error("window_error: no points of the first series in the window");
    e.l2_relative = den > 0.0 ? std::sqrt(num / den) : std::sqrt(num);
    return e;
}

}  // namespace brittle::validation
