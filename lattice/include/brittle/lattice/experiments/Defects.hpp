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
#include <optional>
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

/// Burgers-circuit analysis of the triangular crystal (docs/equations/md_experiments.md M12).
/// The current configuration is triangulated (Delaunay, Boost.Polygon's Voronoi diagram); a
/// Delaunay edge shorter than `bond_cutoff` is a nearest-neighbour bond and is mapped to the
/// nearest of the six ideal lattice vectors a_k (angle kπ/3 in the lattice frame) after removing
/// the local lattice rotation φ = arg(ψ6_i + ψ6_j)/6 (ψ6 = Σ exp(6iθ) over an atom's bonds).
/// A triangle is good when its three edges are bonds whose ideal vectors close; the defect
/// regions are the edge-connected sets of the other triangles.  The Burgers vector of a region
/// is b = −Σ a(e) over its boundary bonds taken counter-clockwise (FS/RH, line sense +z): the
/// closure failure of any circuit of bonds that encloses the region and only good triangles
/// besides.  Valid while the local rotation stays within ±30° of the reference lattice (bonds
/// at 0°, 60°, …), which `max_rotation` reports.
struct BurgersCriteria {
    /// Nearest-neighbour bond [r0]: the defect detector's coordination cutoff (M11).
    double bond_cutoff = 1.3;
};

/// A closed defect region and its Burgers vector.
struct DefectRegion {
    double x = 0, y = 0;          ///< core: mean of its triangles' centroids [r0]
    int n1 = 0, n2 = 0;           ///< b = n1 a1 + n2 a2, a1 = (1, 0), a2 = (1/2, √3/2) (lattice frame) [r0]
    double bx = 0, by = 0;        ///< b in the lattice frame [r0]
    double bx_lab = 0, by_lab = 0;///< b rotated by the local lattice rotation at the region [r0]
    double rotation = 0;          ///< local lattice rotation φ around the region [rad]
    int triangles = 0;            ///< triangles of the region [-]
    int circuit_bonds = 0;        ///< bonds of its tightest circuit (the region's boundary) [-]
    bool dislocation() const { return n1 != 0 || n2 != 0; }
};

struct BurgersAnalysis {
    std::vector<DefectRegion> regions;  ///< closed regions (b may be 0: vacancies, stretched bonds), by position
    int open_regions = 0;               ///< regions reaching the free surface (no closed circuit around them) [-]
    std::size_t triangles = 0;          ///< Delaunay triangles [-]
    double max_rotation = 0;            ///< largest |φ| over the bonds of good triangles [rad]
    /// The regions with b ≠ 0.
    std::vector<DefectRegion> dislocations() const;
};

/// The Burgers vector of one circuit.
struct BurgersCircuit {
    int n1 = 0, n2 = 0;           ///< b = n1 a1 + n2 a2 (lattice frame) [r0]
    double bx = 0, by = 0;        ///< [r0]
    int bonds = 0;                ///< bonds of the circuit [-]
    int regions_enclosed = 0;     ///< closed defect regions inside it [-]
};

/// Defect regions and their Burgers vectors (see BurgersCriteria).
BurgersAnalysis burgers_analysis(const std::vector<double>& x, const std::vector<double>& y, const BurgersCriteria& c = {});
/// Burgers vector of the circuit around the triangles whose centroid lies within `radius` of
/// (cx, cy), widened by every defect region it cuts (a circuit runs through good triangles only);
/// none when that set reaches the free surface or is empty.
std::optional<BurgersCircuit> burgers_circuit(const std::vector<double>& x, const std::vector<double>& y, double cx, double cy,
                                              double radius, const BurgersCriteria& c = {});

}  // namespace brittle::lattice
