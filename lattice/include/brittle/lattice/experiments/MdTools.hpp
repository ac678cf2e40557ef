#pragma once
/// \file MdTools.hpp
/// Small pieces the LJ tests of §3.1–3.2 share, on the lattice Engine with an md::PairTerm:
/// a rigid flat wall (the Taylor anvil) as a ForceTerm, blocks of triangular crystal, atom
/// supports (a Driver), fragments by connectivity, and local temperature and stress in a
/// circular averaging area after subtracting the local mean velocity (2.13–2.14, 2.10).
/// Equations: docs/equations/md_experiments.md (M1–M6).
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/QuasiStatic.hpp"
#include "brittle/lattice/md/PairTerm.hpp"

namespace brittle::lattice {

/// A rigid, frictionless, flat wall y = y_wall that repels atoms above it with the
/// repulsive branch of the LJ potential in the distance h = y − y_wall (M1):
/// V(h) = ε [(r0/h)¹² − 2 (r0/h)⁶ + 1] for h < r0, 0 beyond (WCA form; no adhesion).
class WallTerm final : public ForceTerm {
public:
    WallTerm(double y_wall, double epsilon = 1.0, double r0 = 1.0) : y_(y_wall), eps_(epsilon), r0_(r0) {}
    const char* name() const override { return "experiments.wall"; }
    void add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) override;
    double energy(const Engine& e) const override;
    void visit_pairs(const Engine&, const std::function<void(const PairView&)>&) const override {}
    void add_frequency_rows(const Engine& e, std::vector<double>& row) const override;
    double y_wall() const { return y_; }
    /// Force on the wall at the last add_forces call (Σ over atoms, −y) [reduced force].
    double last_force() const { return last_force_; }
    double wall_energy(double h) const;
    double wall_force(double h) const;   ///< −dV/dh (positive: pushes the atom up)
    double wall_tangent(double h) const; ///< d²V/dh²

private:
    double y_, eps_, r0_;
    double last_force_ = 0.0;
};

/// Appends a triangular block of nx atoms per row × ny rows, spacing 1 (r0), whose first
/// atom sits at (x0, y0); rows along x, odd rows shifted by 1/2 (md::triangular_crystal's
/// layout).  Returns the index of its first atom.
std::size_t append_block(Geometry& g, int nx, int ny, double x0, double y0);

/// Holds the y coordinate of a few atoms (supports): y = y0, v_y = 0 after each drift.
class SupportDriver final : public Driver {
public:
    SupportDriver(std::vector<std::int32_t> idx, std::vector<double> y0) : idx_(std::move(idx)), y0_(std::move(y0)) {}
    void apply(Engine& e, double t) override;

private:
    std::vector<std::int32_t> idx_;
    std::vector<double> y0_;
};

/// Fragment label of every atom: connected components of the graph of pairs closer than
/// `bond_cutoff` (M3).  Labels are 0 … n_fragments−1, ordered by their smallest atom.
std::vector<std::int32_t> fragment_labels(const Engine& e, const md::PairTerm& pair, double bond_cutoff);
/// Sizes (atoms) of the fragments, largest first.
std::vector<std::int64_t> fragment_sizes(const std::vector<std::int32_t>& labels);

/// Holian–Grady bilinear exponential (M4): the cumulative number of fragments of size ≥ m,
/// N(≥m) ≈ N1 exp(−m/m1) + N2 exp(−m/m2), fitted as two straight lines in log N(≥m)
/// joined at the break that minimizes the squared error (each line a least-squares fit).
struct BilinearFit {
    double break_size = 0;          ///< m at the break [atoms]
    double m1 = 0, m2 = 0;          ///< decay sizes of the small- and large-fragment branches [atoms]
    double rms_log = 0;             ///< rms residual of log N over all points [-]
    double rms_log_single = 0;      ///< rms residual of one straight line (one exponential) [-]
    int points = 0;
    bool ok = false;
};
/// Cumulative counts N(≥m) at each distinct size m (ascending).
void cumulative_distribution(const std::vector<std::int64_t>& sizes, std::vector<double>& m, std::vector<double>& n);
BilinearFit fit_bilinear_exponential(const std::vector<double>& m, const std::vector<double>& n);

/// Atoms inside a circle of radius R about (cx, cy).
std::vector<std::int32_t> atoms_in_circle(const Engine& e, double cx, double cy, double R);
/// Kinetic temperature of atoms `idx` after removing their mean velocity (the velocity of
/// correlative motion), 2D: k_B T = Σ m |v − v̄|² / (2 (N − 1)) [ε/k_B] (M5); 0 for N < 2.
double local_temperature(const Engine& e, const std::vector<std::int32_t>& idx);

/// Local virial stress (2.10) of several disjoint circular areas at once (M6): for area A
/// with atoms S, σ_ab = −(1/πR²) [Σ_{i∈S} m δv_a δv_b + Σ_pairs w (f/r) d_a d_b],
/// w = 1 for both ends in S, 1/2 for one; δv = v − v̄_S.  Tension positive.
class StressGauges {
public:
    StressGauges(const Engine& e, std::vector<double> cx, std::vector<double> cy, double R);
    /// σ of every gauge at the engine's current state (one pass over the pairs).
    std::vector<Stress2D> measure(const Engine& e, const md::PairTerm& pair) const;
    std::size_t size() const { return cx_.size(); }

private:
    std::vector<double> cx_, cy_;
    double R_;
    std::vector<std::int32_t> gauge_of_;  ///< per atom: gauge index or −1 (atoms fixed at construction)
};

}  // namespace brittle::lattice
