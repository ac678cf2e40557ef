#pragma once
/// \file md/Config.hpp
/// The [md] table of a scene (keys in docs/scenes/md.md), one MdConfig for every MD run: the
/// pair potential, cutoff and skin, the integrator and time step, the run-anyway switch of the
/// stability guard, an optional Nosé–Hoover thermostat and the unit preset.  An MD experiment
/// reads it with its own starting instance (its defaults) and key set (MdKeys), then builds
/// its engine from it: `engine.set_integrator(cfg.make_integrator())`,
/// `engine.set_guards(cfg.guards(engine.guards()))`.  Bad values → ConfigError through
/// brittle::Scene.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/md/Integrators.hpp"
#include "brittle/lattice/md/Potentials.hpp"
#include "brittle/lattice/md/Units.hpp"

namespace brittle::lattice {
class ByteWriter;
}

namespace brittle::lattice::md {

enum class PotentialKind { lennard_jones, morse, born_mayer, count };  ///< count: the number of kinds (scene choice table)
/// The outputs' units: reduced only, or with SI columns from the tungsten preset (§3.1.4).
enum class UnitSystem { reduced, tungsten, count };

std::string_view potential_name(PotentialKind kind);  ///< lennard_jones | morse | born_mayer
std::string_view units_name(UnitSystem units);         ///< reduced | tungsten

struct MdConfig {
    PotentialKind potential = PotentialKind::lennard_jones;
    double epsilon = 1.0;                     ///< ε (LJ, Morse) [ε]
    double r0 = 1.0;                          ///< r0 (LJ, Morse) [r0]
    double morse_alpha = 6.0;                 ///< α_M (2.6) [-]
    double born_mayer_A = 1.0;                ///< A_b (2.7) [ε]
    double born_mayer_B = 1.0;                ///< B_b (2.7) [1/r0]
    double cutoff = kLammpsLjCutoff;          ///< r_c [r0]
    double skin = 0.3;                        ///< Verlet skin [r0]
    IntegratorKind integrator = IntegratorKind::velocity_verlet;
    double dt = 0.002;                        ///< δt [t0]
    bool run_anyway = false;                  ///< run beyond the linear stability limit
    bool thermostat = false;                  ///< Nosé–Hoover on
    double T0 = 0.01;                         ///< thermostat set point [ε/k_B] (used with the thermostat)
    double coupling_rate = 1.0;               ///< ϑ_H [1/t0]
    UnitSystem units = UnitSystem::reduced;

    PairPotential pair_potential() const;
    /// The integrator, wrapped in NoseHoover when the thermostat is on.
    std::unique_ptr<Integrator> make_integrator() const;
    /// `base` with allow_unstable = run_anyway and, under the thermostat (E is not conserved),
    /// the energy test off.
    Guards guards(Guards base = {}) const;
    /// The SI preset of `units` (nullptr for reduced).
    const MdPreset* preset() const;
    bool tungsten() const { return units == UnitSystem::tungsten; }
};

/// Which [md] keys a run reads and the ranges it accepts.  The toolbox reads them all; an
/// experiment whose potential is part of its definition (the LJ Taylor and planar-impact
/// tests, whose wave speed C_L = 9 r0/t0 is the LJ crystal's) reads no potential keys.
struct MdKeys {
    bool potential = true;                    ///< md.potential, md.epsilon, md.r0, md.morse_alpha, md.born_mayer_A/B
    Range cutoff = Range::positive();         ///< of md.cutoff [r0]
    Range dt = Range::positive();             ///< of integrator.dt [t0]
};

/// The md keys, each declared once (brittle/common/Schema.hpp): md.* and the time step
/// integrator.dt (the key every lattice and MD run of the suite uses for δt); `keys` picks
/// the set and the ranges.  The two-argument form (found by schema::read, schema::hash,
/// schema::markdown) declares the toolbox's: all keys, its ranges.
void describe(schema::Visitor& v, MdConfig& c, const MdKeys& keys);
void describe(schema::Visitor& v, MdConfig& c);

/// Reads the md keys of `scene` (all optional; defaults from `start`).
MdConfig read_md_config(Scene& scene, MdConfig start = {}, const MdKeys& keys = {});

/// The run's MD settings for run.json: potential, cutoff, skin, integrator, dt, run_anyway,
/// thermostat, T0, coupling_rate, units.
nlohmann::json md_config_json(const MdConfig& c);

}  // namespace brittle::lattice::md
