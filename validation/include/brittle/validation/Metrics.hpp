#pragma once
/// \file Metrics.hpp
/// Norms used by the cases: series interpolation and error norms over a window; the
/// statistics and fits they use are brittle::stats, named here.
#include <cstddef>
#include <vector>

#include "brittle/common/Stats.hpp"

namespace brittle::validation {

/// Linear interpolation of (x, y) at `at` (x increasing); throws Error outside [x0, xn].
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at);

/// The difference of two series over a window [lo, hi] of the first one's abscissa:
/// the second is interpolated at the first's points.
struct WindowError {
    double l2_relative = 0.0;   ///< ‖a − b‖₂ / ‖b‖₂ over the window (discrete, equal weights)
    double max_abs = 0.0;       ///< max |a − b|
    double at_max = 0.0;        ///< abscissa of the max
    double peak_a = 0.0;        ///< max |a| over the window
    double peak_b = 0.0;        ///< max |b| over the window
    std::size_t points = 0;
};
WindowError window_error(const std::vector<double>& xa, const std::vector<double>& ya,
                         const std::vector<double>& xb, const std::vector<double>& yb, double lo, double hi);

// Sample statistics and fits: brittle::stats (common/include/brittle/common/Stats.hpp).
using stats::least_squares;
using stats::mean;
using stats::observed_order;
using stats::polyfit;
using stats::sample_sd;

}  // namespace brittle::validation
