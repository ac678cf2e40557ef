#pragma once
/// \file md/PairTerm.hpp
/// A pair potential (md/Potentials.hpp) as an Engine ForceTerm, over a Verlet list with a
/// skin built from a cell list (§2.1: "all surrounding atoms within an extended cut-off").
///
/// Verlet list: pairs within r_c + skin (layout below).  Rebuilt by the displacement criterion:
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

/// Image code: (n_a + 1)·3 + (n_b + 1), n ∈ {−1, 0, 1}; 4 = no image.
inline constexpr std::uint8_t kNoImage = 4;
/// Verlet list with skin.  Layout for the force loop: a HALF list (each unordered pair once,
/// from its lower atom), CSR per atom.  Coordinates are the engine's own (unwrapped) arrays;
/// a partner whose separation needs an image shift h·m (m an integer pair: the edge crossed
/// plus the wrap counts of the two atoms at the build) is a ghost — a copy x_j + h·m kept in
/// a small side array refreshed every call — so the loop never applies an image and nothing
/// copies the atoms.  Per atom the partners that are atoms come first ([start(i), mid(i))),
/// ghosts after ([mid(i), start(i+1)), index atoms() + ghost, reaction to its source atom).  The loop is branch-free; for LJ it takes
/// the atom partners four at a time in vector lanes (loads, f/r), then adds the sums and reactions
/// lane by lane in list order, so that the result is bit-identical to the scalar loop.
class VerletList {
public:
    VerletList(double cutoff, double skin);
    /// Builds the list at positions (x, y) in `box` (wrap counts per atom kept).
    void build(const std::vector<double>& x, const std::vector<double>& y, const Box& box);
    /// The displacement criterion (see the file comment); true when never built.
    bool needs_rebuild(const std::vector<double>& x, const std::vector<double>& y, const Box& box) const;
    /// The force call's pass: the displacement check (rebuilding when it says so), then the
    /// ghost coordinates into (gx, gy).  Returns whether it rebuilt.
    bool update(const std::vector<double>& x, const std::vector<double>& y, const Box& box,
                std::vector<double>& gx, std::vector<double>& gy);
    /// Ghost coordinates x_src + h·m for the current box, without the rebuild check.
    void ghost_positions(const std::vector<double>& x, const std::vector<double>& y, const Box& box,
                         std::vector<double>& gx, std::vector<double>& gy) const;
    /// Image shift (sx, sy) = n_a a + n_b b of an image code.
    static void shift(const Box& box, std::uint8_t code, double& sx, double& sy);

    double cutoff() const { return rc_; }
    double skin() const { return skin_; }
    int rebuilds() const { return rebuilds_; }
    std::size_t atoms() const { return n_; }
    std::size_t ghosts() const { return ghost_src_.size(); }
    /// Unordered pairs within r_c + skin.
    std::size_t pairs() const { return hj_.size(); }
    /// Partners of atom i: [start[i], mid[i]) atoms j > i, [mid[i], start[i+1]) ghosts (index ≥ atoms()).
    const std::vector<std::int64_t>& start() const { return hs_; }
    const std::vector<std::int64_t>& mid() const { return hm_; }
    const std::vector<std::int32_t>& partners() const { return hj_; }
    /// The atom a ghost copies and its image shift m (ghost = x_src + m_a a + m_b b).
    const std::vector<std::int32_t>& ghost_source() const { return ghost_src_; }
    const std::vector<std::int32_t>& ghost_shift_a() const { return ghost_ma_; }
    const std::vector<std::int32_t>& ghost_shift_b() const { return ghost_mb_; }
    /// Calls f(i, j, dx, dy, r) once per unordered pair within `rc` (atoms i, j; d = r_j − r_i
    /// by the stored image), from the atoms' (x, y) and the ghosts' (gx, gy) coordinates.
    template <class F>
    void for_each_pair(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& gx,
                       const std::vector<double>& gy, double rc, F&& f) const;

    // ---- checkpoints (docs/scenes/lattice_checkpoint.md) ----
    /// What the list was last built from (positions and cell) and the rebuild count.  The
    /// list is a function of these alone, so restore() rebuilds the very list the run had
    /// (the same pairs in the same order): a resumed run sums the forces as the uninterrupted one.
    struct Reference {
        bool built = false;
        int rebuilds = 0;
        std::vector<double> x, y;
        Box box;
    };
    Reference reference() const { return {built_, rebuilds_, x0_, y0_, box0_}; }
    void restore(const Reference& r) {
        if (r.built) build(r.x, r.y, r.box);
        else built_ = false;
        rebuilds_ = r.rebuilds;
    }

private:
    double rc_, skin_;
    int rebuilds_ = 0;
    bool built_ = false;
    std::size_t n_ = 0;
    std::vector<std::int64_t> hs_, hm_;
    std::vector<std::int32_t> hj_;
    std::vector<std::int32_t> ghost_src_, ghost_ma_, ghost_mb_;
    std::vector<double> x0_, y0_;        ///< positions at the build
    Box box0_;
};

template <class F>
void VerletList::for_each_pair(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& gx,
                               const std::vector<double>& gy, double rc, F&& f) const {
    const double rc2 = rc * rc;
    for (std::size_t i = 0; i < n_; ++i)
        for (std::int64_t k = hs_[i]; k < hs_[i + 1]; ++k) {
            const std::size_t e = static_cast<std::size_t>(hj_[static_cast<std::size_t>(k)]);
            const std::size_t j = e < n_ ? e : static_cast<std::size_t>(ghost_src_[e - n_]);
            const double xe = e < n_ ? x[e] : gx[e - n_], ye = e < n_ ? y[e] : gy[e - n_];
            const double dx = xe - x[i], dy = ye - y[i];
            const double r2 = dx * dx + dy * dy;
            if (r2 < rc2) f(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), dx, dy, std::sqrt(r2));
        }
}

/// The pair term: forces, energy, pairs and frequency rows of one PairPotential cut at r_c
/// (energy-shifted, Shifted<P>), for all atoms of the engine.
class PairTerm final : public ForceTerm {
public:
    PairTerm(PairPotential pot, double cutoff, const Box& box, double skin = 0.3);
    const char* name() const override { return "md.pair"; }
    void add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) override;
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
    /// The list's reference for a checkpoint, and its restore (VerletList::Reference; the cell: box / set_box).
    VerletList::Reference list_reference() const { return list_.reference(); }
    void restore_list(const VerletList::Reference& r) { list_.restore(r); }

private:
    void refresh(const Engine& e) const;  ///< rebuilds the list if the criterion says so
    PairPotential pot_;
    double rc_;
    Box box_;
    mutable VerletList list_;
    std::vector<double> gx_, gy_;  ///< ghost coordinates
};

/// Adds a PairTerm to `e` and returns it (shared with the caller for set_box / list()).
std::shared_ptr<PairTerm> attach_pair_term(Engine& e, PairPotential pot, double cutoff, const Box& box, double skin = 0.3);

}  // namespace brittle::lattice::md
