#pragma once
/// \file md/VariableCell.hpp
/// Variable-cell MD (§2.1.4, Appendix C): the periodic cell h = {a, b} (Box) is a dynamic
/// variable driven by the imbalance of the internal pressure tensor π and the applied
/// hydrostatic pressure p_e.  Particles move in scaled coordinates s = h⁻¹ r (C1):
///     s̈_i = h⁻¹ F_i / m_i − G⁻¹ Ġ ṡ_i,   G = hᵀh,
/// with the engine holding r = h s and the peculiar velocity v = h ṡ.
///  - ParrinelloRahman (C2, Σ = 0):  W ḧ = (π − p_e 1) σ,  σ = Ω h^{−T}   (C5 when p_e = 0);
///  - LiJohnson (C6–C7, reconstructed: the cell's kinetic energy made rotation invariant, so the
///    cell velocity gradient L = ḣ h⁻¹ is symmetric):  W L̇ = Ω (π − p_e 1),  ḣ = L h.
/// π = (Σ m v vᵀ + Σ_pairs (f/r) d dᵀ)/Ω (2D, force per length; compression positive).
/// Under hydrostatic load the plain PR cell of a non-symmetric h picks up rotation and a
/// spurious shear; the Li–Johnson cell deforms isotropically (tests/lattice/md/test_cell.cpp).
/// Integration: a velocity-Verlet-type splitting (half kicks of cell and particles, drift of
/// s and h, forces, half kicks), with the velocity-dependent G⁻¹Ġṡ term taken explicitly:
/// second order in δt for the cell, first order in that coupling term.  The engine's energy
/// guard does not apply (E is not conserved when the cell moves): switch off Guards::check_energy.
/// Hydrostatic load only (Σ = 0 in C2; the general applied stress of C4 is not implemented).
#include <array>
#include <memory>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/md/PairTerm.hpp"

namespace brittle::lattice::md {

enum class CellDynamics { parrinello_rahman, li_johnson };

/// Rotation, area change and shear of a cell against a reference cell: the deformation
/// gradient F = h h0⁻¹ = R U (polar decomposition).
struct CellStrain {
    double rotation = 0;    ///< angle of R [rad]
    double areal = 0;       ///< det F − 1
    double shear = 0;       ///< |dev U| = sqrt(((U11 − U22)/2)² + U12²)
};
CellStrain cell_strain(const Box& h0, const Box& h);

class VariableCell final : public Integrator {
public:
    /// `pair`: the engine's pair term (its Box is the cell; periodic on both axes).
    /// W: cell mass [m] (Andersen: of order the time for a sound wave to cross the cell).
    VariableCell(std::shared_ptr<PairTerm> pair, CellDynamics kind, double W, double p_external);
    const char* name() const override { return kind_ == CellDynamics::li_johnson ? "li_johnson" : "parrinello_rahman"; }
    int order() const override { return 1; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;

    /// Internal pressure tensor π {xx, yy, xy} [force/length] at the engine's state.
    std::array<double, 3> pressure(const Engine& e) const;
    const Box& cell() const { return pair_->box(); }
    /// ḣ columns {ȧx, ȧy, ḃx, ḃy}.
    const std::array<double, 4>& cell_velocity() const { return hd_; }

private:
    void kick_cell(const Engine& e, double h);
    void kick_particles(Engine& e, double h);
    std::shared_ptr<PairTerm> pair_;
    CellDynamics kind_;
    double W_, p_;
    std::array<double, 4> hd_{0, 0, 0, 0};  ///< ḣ (PR) — for LJ the ḣ = L h of the current L
    std::array<double, 3> L_{0, 0, 0};      ///< Li–Johnson: symmetric L {xx, yy, xy}
    std::vector<double> sx_, sy_, ux_, uy_, dx_, dy_;  ///< s, ṡ, scratch
    bool started_ = false;
};

}  // namespace brittle::lattice::md
