#pragma once
/// \file md/Thermostat.hpp
/// Nosé–Hoover thermostat (2.18) as a DECORATOR around any Integrator (never a flag inside one):
///   m r̈ = F − m ξ_H ṙ,   ξ̇_H = ϑ_H² (T/T0 − 1)                                    (2.18a, b)
/// with T the kinetic temperature (2.13) of the mobile atoms, T0 the set point and ϑ_H the
/// coupling rate.  Discretised by centred (Störmer) differences in the spirit of (2.19)
/// (Holian et al. 1990): ξ sits at half steps, ξ_{n+1/2} = ξ_{n−1/2} + δt ϑ² (T_n/T0 − 1) split
/// into two half-updates around the inner step, and the friction acts as the exact factor
/// exp(−ξ δt/2) on the velocities before and after it — a symmetric, time-reversible splitting,
/// second order with any inner integrator (docs/equations/md.md, 2.18–2.19).
/// With multistep inner integrators (Beeman, Gear) the history restarts every step.  Its
/// checkpointed history is ξ, ∫ξ dt, the set point and the inner integrator's history.
#include <memory>

#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice::md {

/// Kinetic temperature (2.13) in 2D: k_B T = Σ m v² / (2 N) over the atoms with inv_mass > 0
/// (k_B = 1 in reduced units: T in ε/k_B; tungsten: ×5794 K, md/Units.hpp).
double kinetic_temperature(const Engine& e);

class NoseHoover final : public Integrator {
public:
    /// T0 [ε/k_B] > 0, coupling rate ϑ_H [1/t0] > 0.
    NoseHoover(std::unique_ptr<Integrator> inner, double T0, double coupling_rate);
    const char* name() const override { return "nose_hoover"; }
    int order() const override { return inner_->order() < 2 ? inner_->order() : 2; }
    double stability_bound() const override { return inner_->stability_bound(); }
    int force_evaluations_per_step() const override { return inner_->force_evaluations_per_step(); }
    void step(Engine& e, Driver* driver) override;
    void save(const ParticleState& s, ByteWriter& w) const override;
    void load(ByteReader& r) override;

    double xi() const { return xi_; }            ///< ξ_H [1/t0]
    /// ∫ ξ dt (for the conserved extended energy E + N_f T0 (∫ξ dt + ξ²/(2ϑ²)), N_f = 2N).
    double xi_integral() const { return xi_int_; }
    double set_point() const { return T0_; }
    void set_set_point(double T0);
    Integrator& inner() { return *inner_; }
    /// The conserved extended energy E_total + 2N T0 (∫ξ dt + ξ²/(2ϑ²)).
    double extended_energy(const Engine& e) const;

private:
    void half(Engine& e, double h);
    std::unique_ptr<Integrator> inner_;
    double T0_, rate_;
    double xi_ = 0.0, xi_int_ = 0.0;
};

}  // namespace brittle::lattice::md
