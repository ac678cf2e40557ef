#pragma once
/// \file md/Stress.hpp
/// Stress (2.10) and stiffness (2.11) tensors of a circular averaging region, from the
/// engine's pairs (Engine::visit_pairs: links, contacts and MD pair terms alike; the branch
/// vector PairView::dx/dy is the minimum image) plus the kinetic part for the stress:
///   σ_αβ = −(1/Ω) [Σ_pairs f r n_α n_β + Σ_i m u_α u_β],   tension positive,
///   C_αβγδ = (1/Ω) Σ_pairs (k_t + f/r) r² n_α n_β n_γ n_δ,  k_t = d²V/dr² = V'', f = −V' (Born term),
/// n = d/r; a pair belongs to the region when its midpoint does (Ω = πR²), u the velocity
/// relative to the region's mean (kinetic part only when `kinetic`).  2D: force per length
/// [ε/r0²]; Pa per thickness r0 through MdPreset::stress_Pa.
#include <array>

#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice::md {

struct RegionTensors {
    double sxx = 0, syy = 0, sxy = 0;    ///< σ (2.10) [force/length], tension positive
    double c1111 = 0, c2222 = 0, c1122 = 0, c1212 = 0;  ///< C (2.11) [force/length]
    int pairs = 0, atoms = 0;
    double mean_normal() const { return 0.5 * (sxx + syy); }
};

/// Tensors of the disc of radius R around (cx, cy) (coordinates as the engine holds them).
RegionTensors region_tensors(const Engine& e, double cx, double cy, double R, bool kinetic = true);

}  // namespace brittle::lattice::md
