#pragma once
/// \file md/PairTerm.hpp
/// A pair potential (md/Potentials.hpp) as an Engine ForceTerm, over a Verlet list with a
/// skin built from a cell list (§2.1: "all surrounding atoms within an extended cut-off").
///
/// Verlet list: half list (each pair once, i < j), pairs within r_c + skin; per atom the
/// pairs that need no periodic image come first (the vectorised loop), the few across a
/// periodic edge after them with an image code.  Rebuilt by the displacement criterion:
/// 2 max_i |r_i − r_i(build)| + |Δa| + |Δb| > skin (|Δa|, |Δb|: change of the cell edges,
/// nonzero only for a variable cell), i.e. max displacement > skin/2 in a fixed cell.
/// The cell list bins the atoms in fractional coordinates, so an oblique cell works too.
/// A periodic axis must be wider than 2 (r_c + skin) (one image per pair); Error otherwise.
///
/// The force loop runs on one thread (its result does not depend on the thread count);
/// no std::function in it: the potential variant is dispatched once per call.
#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/md/Box.hpp"
#include "brittle/lattice/md/Potentials.hpp"

namespace brittle::lattice::md {

/// Image code of a pair: (n_a + 1)·3 + (n_b + 1), n ∈ {−1, 0, 1}; 4 = no image.
inline constexpr std::uint8_t kNoImage = 4;

class VerletList {
public:
    VerletList(double cutoff, double skin);
    /// Builds the list at positions (x, y) in `box` (wrap counts per atom kept).
    void build(const std::vector<double>& x, const std::vector<double>& y, const Box& box);
    /// The displacement criterion (see the file comment); true when never built.
    bool needs_rebuild(const std::vector<double>& x, const std::vector<double>& y, const Box& box) const;
    /// Wrapped positions x − h·k for the current box (k: the wrap counts of the last build).
    void wrapped(const std::vector<double>& x, const std::vector<double>& y, const Box& box,
                 std::vector<double>& xw, std::vector<double>& yw) const;
    /// Image shift (sx, sy) = n_a a + n_b b of an image code.
    static void shift(const Box& box, std::uint8_t code, double& sx, double& sy);

    double cutoff() const { return rc_; }
    double skin() const { return skin_; }
    int rebuilds() const { return rebuilds_; }
    std::size_t pairs() const { return j_.size(); }
    /// Pairs of atom i: [start(i), mid(i)) without image, [mid(i), start(i+1)) with one.
    const std::vector<std::int64_t>& start() const { return start_; }
    const std::vector<std::int64_t>& mid() const { return mid_; }
    const std::vector<std::int32_t>& neighbours() const { return j_; }
    const std::vector<std::uint8_t>& images() const { return img_; }

private:
    double rc_, skin_;
    int rebuilds_ = 0;
    bool built_ = false;
    std::vector<std::int64_t> start_, mid_;
    std::vector<std::int32_t> j_;
    std::vector<std::uint8_t> img_;
    std::vector<std::int32_t> ka_, kb_;  ///< wrap counts per atom
    std::vector<double> x0_, y0_;        ///< positions at the build
    Box box0_;
};

/// The pair term: forces, energy, pairs and frequency rows of one PairPotential cut at r_c
/// (energy-shifted, Shifted<P>), for all atoms of the engine.
class PairTerm final : public ForceTerm {
public:
    PairTerm(PairPotential pot, double cutoff, const Box& box, double skin = 0.3);
    const char* name() const override { return "md.pair"; }
    void add_forces(const Engine& e, std::vector<double>& fx, std::vector<double>& fy) override;
    double energy(const Engine& e) const override;
    void visit_pairs(const Engine& e, const std::function<void(const PairView&)>& visit) const override;
    void add_frequency_rows(const Engine& e, std::vector<double>& row) const override;

    const Box& box() const { return box_; }
    /// Changes the cell (variable-cell integrators); the list is rebuilt when needed.
    void set_box(const Box& b) { box_ = b; }
    const PairPotential& potential() const { return pot_; }
    double cutoff() const { return rc_; }
    const VerletList& list() const { return list_; }
    /// Pair virial W_αβ = Σ_pairs (f/r) d_α d_β over pairs within r_c (d = r_j − r_i),
    /// {xx, yy, xy} [energy]; the stress (2.10) of the whole cell is −W/Ω (tension +).
    std::array<double, 3> virial(const Engine& e) const;

private:
    void refresh(const Engine& e) const;  ///< rebuilds the list if the criterion says so
    PairPotential pot_;
    double rc_;
    Box box_;
    mutable VerletList list_;
    std::vector<double> xw_, yw_;
};

/// Adds a PairTerm to `e` and returns it (shared with the caller for set_box / list()).
std::shared_ptr<PairTerm> attach_pair_term(Engine& e, PairPotential pot, double cutoff, const Box& box, double skin = 0.3);

}  // namespace brittle::lattice::md
