#pragma once
// Geometry of the triangular lattice and of the nucleated cavity, shared by the lattice
// builder, the engine, the cavity experiment and the LAMMPS export so that each derives
// them the same way (private to brittle::lattice).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice {

/// Row spacing of the triangular lattice, √3/2 λ̄ [l_c] (§2.2).
inline constexpr double kRowSpacing = 0.5 * kSqrt3;
/// Contact distance of never-linked pairs: λ̄ (§2.2, Fig. 2.6b) [l_c].
inline constexpr double kContactDistance = kMeanLinkLength;

/// Half-extent of the smaller side of an nx × ny lattice [l_c].
inline double inscribed_radius(int nx, int ny) {
    const double w = (nx - 1) + 0.5, h = (ny - 1) * kRowSpacing;
    return 0.5 * std::min(w, h);
}

/// The nucleated cavity (§3.4): the central particle (or all within a0) removed, the
/// perimeter (live particles linked to a removed one), the initial radii.
struct CavityNucleus {
    std::vector<double> r_init;        ///< initial distance of every particle from the centre [l_c]
    std::vector<std::uint8_t> gone;    ///< removed by the nucleation
    std::vector<std::uint8_t> perim;   ///< the perimeter particles
    std::size_t perimeter = 0;         ///< number of perimeter particles
    double r_mean = 0.0;               ///< mean perimeter radius [l_c]
    double r_min = 0.0;                ///< smallest perimeter radius [l_c]
};

/// The cavity of radius a0 (≤ 0: the particle nearest the centre) about (cx, cy) in the
/// lattice `g` as built (before any dynamics); throws Error if it has no perimeter.
inline CavityNucleus nucleate_cavity(const Geometry& g, double cx, double cy, double a0) {
    const std::size_t n = g.size();
    CavityNucleus nu;
    std::vector<double>& r = nu.r_init;
    r.resize(n);
    for (std::size_t i = 0; i < n; ++i) r[i] = std::hypot(g.x[i] - cx, g.y[i] - cy);
    // nucleation: remove the central particle, or all within a0
    nu.gone.assign(n, 0);
    if (a0 <= 0.0) {
        const std::size_t c = static_cast<std::size_t>(std::min_element(r.begin(), r.end()) - r.begin());
        nu.gone[c] = 1;
    } else {
        for (std::size_t i = 0; i < n; ++i) nu.gone[i] = r[i] < a0;
    }
    // the perimeter: live particles linked to a removed one
    nu.perim.assign(n, 0);
    for (std::size_t l = 0; l < g.links(); ++l) {
        if (g.link_state[l] != LinkState::intact) continue;
        const auto a = static_cast<std::size_t>(g.link_i[l]), b = static_cast<std::size_t>(g.link_j[l]);
        if (nu.gone[a] && !nu.gone[b]) nu.perim[b] = 1;
        if (nu.gone[b] && !nu.gone[a]) nu.perim[a] = 1;
    }
    double sum = 0.0;
    nu.r_min = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i)
        if (nu.perim[i]) {
            sum += r[i];
            nu.r_min = std::min(nu.r_min, r[i]);
            ++nu.perimeter;
        }
    if (nu.perimeter == 0) throw Error("lattice: the cavity has no perimeter particles");
    nu.r_mean = sum / static_cast<double>(nu.perimeter);
    return nu;
}

}  // namespace brittle::lattice
