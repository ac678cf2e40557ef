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
/// Multistep methods (position Verlet's x_{n−1}, leap-frog's half-step velocities, Beeman's
/// a_{n−1}, Gear's higher derivatives) keep history; when the engine's positions or velocities
/// were written between steps by anyone else (a thermostat, a driver, the user) they restart it
/// from the current x, v, a — so they compose with decorators, at the cost of their history.
/// They notice such a write by the particle state's version (ParticleState::version), which
/// they keep after each step (HistoryMark).  save()/load() carry the history through a
/// checkpoint, so a resumed run takes the steps the uninterrupted one took
/// (tests/lattice/md/test_integrator_history.cpp).
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "brittle/common/Schema.hpp"
#include "brittle/lattice/Engine.hpp"

namespace brittle::lattice::md {

/// Whether an integrator's history still belongs to the engine's state: the state's version
/// (ParticleState::version, or positions_version for a history of the positions only) after
/// the integrator's last step.  In a checkpoint the mark is the x, y, vx, vy of that step (the
/// history section's layout): save() writes the state's arrays while the history is current,
/// empty ones otherwise (a stale history: the resumed run restarts it, as the uninterrupted
/// one does), and a loaded mark is compared with the engine's x, v once, at the next step.
class HistoryMark {
public:
    enum class Depends { positions_and_velocities, positions };
    explicit HistoryMark(Depends d = Depends::positions_and_velocities) : depends_(d) {}
    /// Whether the history is current for `e` (false before the first step).
    bool current(const Engine& e);
    /// After the step: the history belongs to the state `e` holds now.
    void take(const Engine& e);
    void save(const ParticleState& s, ByteWriter& w) const;
    void load(ByteReader& r);

private:
    Depends depends_;
    bool positions_ = false, all_ = false;  ///< the mark holds for the positions, for x and v (a step was taken, or a loaded mark matched)
    std::uint64_t version_ = 0, positions_version_ = 0;  ///< the state's versions then
    bool loaded_ = false;                    ///< a mark read by load(), compared at the next step
    std::vector<double> x_, y_, vx_, vy_;    ///< that mark's x, v
};

/// Position (Störmer) Verlet (2.3): x_{n+1} = 2 x_n − x_{n−1} + δt² a_n; the velocity the
/// engine holds after a step is v_{n+1} = (x_{n+1} − x_n)/δt + δt a_{n+1}/2.
class PositionVerlet final : public Integrator {
public:
    const char* name() const override { return "position_verlet"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;
    void save(const ParticleState& s, ByteWriter& w) const override;
    void load(ByteReader& r) override;

private:
    std::vector<double> xp_, yp_;  ///< x_{n−1}
    HistoryMark left_;
    std::vector<double> dx_, dy_;  ///< scratch
};

/// Leap-frog: v_{n+1/2} = v_{n−1/2} + δt a_n, x_{n+1} = x_n + δt v_{n+1/2}; kept velocities at
/// half steps internally, the engine holds v_{n+1} = v_{n+1/2} + δt a_{n+1}/2.
class LeapFrog final : public Integrator {
public:
    const char* name() const override { return "leapfrog"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;
    void save(const ParticleState& s, ByteWriter& w) const override;
    void load(ByteReader& r) override;

private:
    std::vector<double> uh_, wh_;  ///< v_{n+1/2}
    HistoryMark left_;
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
    void save(const ParticleState& s, ByteWriter& w) const override;
    void load(ByteReader& r) override;

private:
    std::vector<double> axp_, ayp_;  ///< a_{n−1}
    HistoryMark left_;
    std::vector<double> dx_, dy_;    ///< scratch
};

/// Gear predictor–corrector, 5 values (x, δt v, δt² a/2, δt³ x'''/6, δt⁴ x''''/24) for a
/// second-order equation; corrector coefficients 19/120, 3/4, 1, 1/2, 1/12 (Gear 1971; Allen
/// and Tildesley 1987, App. E).  One force evaluation per step (kRestartEvaluations more at a
/// (re)start: the acceleration at the current positions, then four probes and the return for
/// the third and fourth derivatives); not symplectic.
class Gear5 final : public Integrator {
public:
    const char* name() const override { return "gear5"; }
    int order() const override { return 5; }  ///< local error O(δt⁶); measured 4.8 at δt = 0.05–0.025 ω⁻¹
    double stability_bound() const override { return 1.114; }
    void step(Engine& e, Driver* driver) override;
    void save(const ParticleState& s, ByteWriter& w) const override;
    void load(ByteReader& r) override;
    static constexpr int kRestartEvaluations = 6;  ///< force evaluations of restart()

private:
    void restart(Engine& e);  ///< starting derivatives from kRestartEvaluations extra force evaluations
    std::vector<double> r_[5][2];  ///< scaled derivatives, x and y
    HistoryMark left_;
    std::vector<double> dx_, dy_;  ///< scratch
};

/// Boost.Odeint's velocity_verlet stepper on (x, v) with the engine's forces.  Its history is
/// the acceleration it keeps from the end of the last step, a function of the positions only:
/// it is kept when someone else changed only the velocities (a thermostat).
class OdeintVelocityVerlet final : public Integrator {
public:
    OdeintVelocityVerlet();
    ~OdeintVelocityVerlet() override;
    const char* name() const override { return "odeint_velocity_verlet"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& e, Driver* driver) override;
    void save(const ParticleState& s, ByteWriter& w) const override;
    void load(ByteReader& r) override;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Boost.Odeint's symplectic_rkn_sb3a_mclachlan (McLachlan 1995, order 4, 6 stages).  Each
/// stage evaluates the forces once, the last one too (its momentum weight is 0, but Odeint's
/// stage loop calls the force function at every stage): 6 force evaluations per step, as the
/// counting test in tests/lattice/md/test_integrators.cpp measures.  A one-step method: no history.
class OdeintMcLachlan final : public Integrator {
public:
    OdeintMcLachlan();
    ~OdeintMcLachlan() override;
    const char* name() const override { return "odeint_mclachlan_sb3a"; }
    int order() const override { return 4; }
    double stability_bound() const override { return 2.922; }
    int force_evaluations_per_step() const override { return kStages; }
    void step(Engine& e, Driver* driver) override;
    static constexpr int kStages = 6;  ///< stages of SB3A (the length of Odeint's coefficient arrays)

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// The integrators a scene can select (`md.integrator`), in the order of integrator_names().
enum class IntegratorKind {
    velocity_verlet,
    position_verlet,
    leapfrog,
    beeman,
    gear5,
    odeint_velocity_verlet,
    odeint_mclachlan_sb3a,
    count,  ///< the number of kinds (the scene choice table)
};
/// The names of the kinds as a scene choice table (brittle/common/Schema.hpp), from the registry.
const schema::ChoiceTable<IntegratorKind, static_cast<std::size_t>(IntegratorKind::count)>& integrator_choices();

/// The scene name of each kind (the name() of the integrator it makes).
std::string_view integrator_name(IntegratorKind kind);
/// Every selectable name, in IntegratorKind order: velocity_verlet, position_verlet, leapfrog,
/// beeman, gear5, odeint_velocity_verlet, odeint_mclachlan_sb3a.
std::vector<std::string> integrator_names();
/// The kind of that name; Error naming the accepted ones otherwise.
IntegratorKind integrator_kind(std::string_view name);
std::unique_ptr<Integrator> make_integrator(IntegratorKind kind);
/// The integrator of that name; Error naming the accepted ones otherwise.
std::unique_ptr<Integrator> make_integrator(const std::string& name);

}  // namespace brittle::lattice::md
