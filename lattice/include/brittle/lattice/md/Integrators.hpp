#pragma once
/// \file md/Integrators.hpp
/// The integrators of §2.1 behind the lattice `Integrator` interface (Engine.hpp), made of
/// the engine's primitives (kick, drift, compute_forces, advance_clock) so that drivers,
/// guards, damping and outputs work unchanged.  Velocity Verlet (2.4) is the engine's own
/// `VelocityVerlet`.  Each declares order() (global error of the trajectory, measured in
/// tests/lattice/md/test_integrators.cpp) and stability_bound() (largest ω δt of the linear
/// test problem x'' = −ω² x with bounded solutions; the engine refuses ω_max δt beyond it
/// unless Guards::allow_unstable).  Bounds from the amplification matrices
/// (docs/equations/md.md §"Stability"): Verlet family 2, Beeman 2, McLachlan SB3A 2.922,
/// Gear 5-value 1.114 (below it Gear grows weakly, |λ| − 1 ≈ (ωδt)⁶/27 for small ωδt).
///
/// Multistep methods (position Verlet's x_{n−1}, Beeman's a_{n−1}, Gear's higher
/// derivatives) keep history; when the engine's positions or velocities were changed
/// between steps by anyone else (a thermostat, a driver, the user) they restart it from the
/// current x, v, a — so they compose with decorators, at the cost of their history.
#include <memory>
#include <string>
#include <vector>

#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice::md {

/// Position (Störmer) Verlet (2.3): x_{n+1} = 2 x_n − x_{n−1} + δt² a_n; the velocity the
/// engine holds after a step is v_{n+1} = (x_{n+1} − x_n)/δt + δt a_{n+1}/2.
class PositionVerlet final : public Integrator {
public:
    const char* name() const override { return "position_verlet"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;

private:
    std::vector<double> xp_, yp_;        ///< x_{n−1}
    std::vector<double> xs_, ys_, us_, ws_;  ///< the x, v this integrator left (restart check)
    std::vector<double> dx_, dy_;
};

/// Leap-frog: v_{n+1/2} = v_{n−1/2} + δt a_n, x_{n+1} = x_n + δt v_{n+1/2}; kept velocities at
/// half steps internally, the engine holds v_{n+1} = v_{n+1/2} + δt a_{n+1}/2.
class LeapFrog final : public Integrator {
public:
    const char* name() const override { return "leapfrog"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;

private:
    std::vector<double> uh_, wh_;            ///< v_{n+1/2}
    std::vector<double> xs_, ys_, us_, ws_;  ///< restart check
};

/// Beeman (1976): x_{n+1} = x_n + δt v_n + δt² (4 a_n − a_{n−1})/6,
/// v_{n+1} = v_n + δt (2 a_{n+1} + 5 a_n − a_{n−1})/6.  Positions as Verlet's (order 2);
/// velocities one order better locally.
class Beeman final : public Integrator {
public:
    const char* name() const override { return "beeman"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;

private:
    std::vector<double> axp_, ayp_;          ///< a_{n−1}
    std::vector<double> xs_, ys_, us_, ws_;
    std::vector<double> dx_, dy_;
};

/// Gear predictor–corrector, 5 values (x, δt v, δt² a/2, δt³ x'''/6, δt⁴ x''''/24) for a
/// second-order equation; corrector coefficients 19/120, 3/4, 1, 1/2, 1/12 (Gear 1971; Allen
/// and Tildesley 1987, App. E).  One force evaluation per step (five more at a (re)start,
/// for the third and fourth derivatives); not symplectic.
class Gear5 final : public Integrator {
public:
    const char* name() const override { return "gear5"; }
    int order() const override { return 5; }  ///< local error O(δt⁶); measured 4.8 at δt = 0.05–0.025 ω⁻¹
    double stability_bound() const override { return 1.114; }
    void step(Engine& e, Driver* driver) override;

private:
    void restart(Engine& e);  ///< starting derivatives from 5 extra force evaluations
    std::vector<double> r_[5][2];            ///< scaled derivatives, x and y
    std::vector<double> xs_, ys_, us_, ws_;
    std::vector<double> dx_, dy_;
};

/// Boost.Odeint's velocity_verlet stepper on (x, v) with the engine's forces.
class OdeintVelocityVerlet final : public Integrator {
public:
    OdeintVelocityVerlet();
    ~OdeintVelocityVerlet() override;
    const char* name() const override { return "odeint_velocity_verlet"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Boost.Odeint's symplectic_rkn_sb3a_mclachlan (McLachlan 1995, order 4, 6 stages: 5 force
/// evaluations per step).
class OdeintMcLachlan final : public Integrator {
public:
    OdeintMcLachlan();
    ~OdeintMcLachlan() override;
    const char* name() const override { return "odeint_mclachlan_sb3a"; }
    int order() const override { return 4; }
    double stability_bound() const override { return 2.922; }
    void step(Engine& e, Driver* driver) override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Force evaluations per step (for cost comparisons).
int force_evaluations(const Integrator& integ);

/// Names accepted by make_integrator: velocity_verlet, position_verlet, leapfrog, beeman,
/// gear5, odeint_velocity_verlet, odeint_mclachlan_sb3a.
std::vector<std::string> integrator_names();
/// The integrator of that name; Error naming the accepted ones otherwise.
std::unique_ptr<Integrator> make_integrator(const std::string& name);

}  // namespace brittle::lattice::md
