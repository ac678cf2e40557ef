#pragma once
// The run-time guard of an Engine (private to brittle::lattice): the Guards configuration,
// the energy reference, and the check that stops a step beyond the stability limit, a
// non-finite state or an energy error past its threshold with a NumericalError.
#include <cstdint>

#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice {

class EnergyGuard {
public:
    void configure(const Guards& g) { guards_ = g; }
    const Guards& guards() const { return guards_; }

    /// Takes `total` (K + V + rupture + damped − work) as the reference of the energy test.
    void set_reference(double total) {
        energy0_ = total;
        energy0_set_ = true;
    }
    bool has_reference() const { return energy0_set_; }
    double reference() const { return energy0_; }
    /// Restores a reference saved with a checkpoint (set or not).
    void restore(double energy0, bool set) {
        energy0_ = energy0;
        energy0_set_ = set;
    }
    /// Its part of a checkpoint (Engine::State::Guard), and back.
    Engine::State::Guard save() const { return {energy0_, energy0_set_}; }
    void load(const Engine::State::Guard& s) { restore(s.energy0, s.set); }

    /// Whether the step that brought the clock to `steps` is checked: the first, every
    /// check_every-th, and any in which a particle moved more than max_step_displacement.
    bool due(std::int64_t steps, double vmax, double dt) const {
        const bool periodic = steps == 1 || (guards_.check_every > 0 && steps % guards_.check_every == 0);
        return !(vmax * dt <= guards_.max_step_displacement) || periodic;
    }

    /// The δt an error message proposes for the highest frequency omega_max and the
    /// integrator's stability bound (see Engine::suggested_dt).
    double suggested_dt(double omega_max, double stability_bound) const;

    /// Checks stability bound, NaN and energy of `e` after its last drift moved its fastest
    /// particle at `vmax`; throws NumericalError naming `where`, the step, the cause and a δt.
    void check(const Engine& e, double vmax, const char* where) const;

private:
    Guards guards_;
    double energy0_ = 0.0;     ///< the total energy the error is measured against
    bool energy0_set_ = false;
};

}  // namespace brittle::lattice
