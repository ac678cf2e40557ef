// Defect detector of the triangular LJ crystal (Fig. 3.8; docs/equations/md_experiments.md M11).
#include "brittle/lattice/experiments/Defects.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <unordered_map>

#include "brittle/common/Error.hpp"

namespace brittle::lattice {
namespace {

/// Visits every pair (i < j) closer than `cutoff` through a square cell hash of side `cutoff`.
void for_each_pair(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                   const std::function<void(std::size_t, std::size_t, double, double)>& visit) {
    if (x.size() != y.size()) throw Error("defects: x and y differ in length");
    if (!(cutoff > 0.0)) throw Error("defects: cutoff must be positive");
    auto key = [](std::int64_t a, std::int64_t b) { return (a << 32) ^ (b & 0xffffffffLL); };
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    auto cell = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cutoff)); };
    for (std::size_t i = 0; i < x.size(); ++i) cells[key(cell(x[i]), cell(y[i]))].push_back(i);
    const double c2 = cutoff * cutoff;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::int64_t cx = cell(x[i]), cy = cell(y[i]);
        for (std::int64_t a = cx - 1; a <= cx + 1; ++a)
            for (std::int64_t b = cy - 1; b <= cy + 1; ++b) {
                const auto it = cells.find(key(a, b));
                if (it == cells.end()) continue;
                for (std::size_t j : it->second) {
                    if (j <= i) continue;
                    const double dx = x[j] - x[i], dy = y[j] - y[i];
                    if (dx * dx + dy * dy < c2) visit(i, j, dx, dy);
                }
            }
    }
}

}  // namespace

std::vector<int> coordination_numbers(const std::vector<double>& x, const std::vector<double>& y, double cutoff) {
    std::vector<int> n(x.size(), 0);
    for_each_pair(x, y, cutoff, [&](std::size_t i, std::size_t j, double, double) { ++n[i], ++n[j]; });
    return n;
}

std::vector<std::uint8_t> interior_atoms(const std::vector<double>& x, const std::vector<double>& y, const DefectCriteria& c) {
    std::vector<std::vector<double>> angles(x.size());
    for_each_pair(x, y, c.surface_radius, [&](std::size_t i, std::size_t j, double dx, double dy) {
        angles[i].push_back(std::atan2(dy, dx));
        angles[j].push_back(std::atan2(-dy, -dx));
    });
    constexpr std::size_t kMinNeighbours = 3;  // fewer cannot enclose an atom
    std::vector<std::uint8_t> in(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        auto& a = angles[i];
        if (a.size() < kMinNeighbours) continue;
        std::sort(a.begin(), a.end());
        double gap = a.front() + 2.0 * std::numbers::pi - a.back();
        for (std::size_t k = 1; k < a.size(); ++k) gap = std::max(gap, a[k] - a[k - 1]);
        in[i] = gap < c.surface_gap;
    }
    return in;
}

std::vector<DefectAtom> find_defects(const std::vector<double>& x, const std::vector<double>& y, const DefectCriteria& c) {
    const auto n = coordination_numbers(x, y, c.cutoff);
    const auto in = interior_atoms(x, y, c);
    std::vector<DefectAtom> d;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (in[i] && n[i] != c.coordination) d.push_back({static_cast<std::int32_t>(i), n[i]});
    return d;
}

}  // namespace brittle::lattice
