#pragma once
/// \file Defects.hpp
/// Lattice-defect detector for the 2D triangular crystal of the LJ tests (§3.1, Fig. 3.8:
/// the dislocation pairs emitted from the nose corners of the Taylor projectile).
/// Rule (docs/equations/md_experiments.md M11): an atom is a defect atom when it is an
/// interior atom — the largest angular gap between the directions to the atoms within
/// `surface_radius` is below `surface_gap` (a free surface leaves ≥ 120°, the perfect crystal
/// and a vacancy's neighbours ≤ 30°, the vacancy being backed by the atom 2 r0 beyond it) —
/// and its coordination number (neighbours within `cutoff`) differs from 6 (the 5–7 pair of
/// an edge-dislocation core, the 5-fold ring around a vacancy, interstitials).
#include <cstdint>
#include <vector>

namespace brittle::lattice {

struct DefectCriteria {
    /// Neighbour cutoff [r0]: between the first shell (r0) and the second (√3 r0); 1.3 is about
    /// their geometric mean 3^(1/4) = 1.316, and stays below the second shell under the ≈ 15 %
    /// uniaxial compression of a 700 m/s tungsten impact (√3 · 0.85 = 1.47).
    double cutoff = 1.3;
    /// Perfect-crystal coordination of the triangular lattice [-].
    int coordination = 6;
    /// Radius of the interior test [r0]: covers the shells 1, √3 and 2 r0 (18 atoms, ≤ 30° apart).
    double surface_radius = 2.5;
    /// Largest angular gap between the directions to the atoms within `surface_radius` below
    /// which an atom is interior [rad]: 90°, between the crystal's 30° and the 120° of an atom
    /// on a zigzag free edge (180° on a flat one).
    double surface_gap = 90.0 * 3.14159265358979323846 / 180.0;
};

struct DefectAtom {
    std::int32_t index = 0;   ///< atom index
    int coordination = 0;     ///< neighbours within the cutoff [-]
};

/// Coordination number of every atom (neighbours within `cutoff`, a cell hash, O(N)).
std::vector<int> coordination_numbers(const std::vector<double>& x, const std::vector<double>& y, double cutoff);
/// Whether each atom is interior (largest angular gap between the directions to the atoms
/// within `c.surface_radius` below `c.surface_gap`; fewer than 3 such atoms: not interior).
std::vector<std::uint8_t> interior_atoms(const std::vector<double>& x, const std::vector<double>& y, const DefectCriteria& c);
/// The defect atoms: interior atoms whose coordination differs from `c.coordination`,
/// in ascending index order.
std::vector<DefectAtom> find_defects(const std::vector<double>& x, const std::vector<double>& y, const DefectCriteria& c = {});

}  // namespace brittle::lattice
