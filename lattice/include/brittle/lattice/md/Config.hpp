#pragma once
/// \file md/Config.hpp
/// The [md] table of a scene (keys in docs/scenes/md.md): potential, cutoff, skin, integrator,
/// time step, the run-anyway switch of the stability guard, an optional Nosé–Hoover thermostat
/// and the unit preset.  Bad values → ConfigError through brittle::Scene.
#include <memory>
#include <string>

#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/md/Potentials.hpp"
#include "brittle/lattice/md/Units.hpp"

namespace brittle::lattice::md {

struct MdConfig {
    std::string potential = "lennard_jones";  ///< lennard_jones | morse | born_mayer
    double epsilon = 1.0;                     ///< ε (LJ, Morse) [ε]
    double r0 = 1.0;                          ///< r0 (LJ, Morse) [r0]
    double morse_alpha = 6.0;                 ///< α_M (2.6) [-]
    double born_mayer_A = 1.0;                ///< A_b (2.7) [ε]
    double born_mayer_B = 1.0;                ///< B_b (2.7) [1/r0]
    double cutoff = kLammpsLjCutoff;          ///< r_c [r0]
    double skin = 0.3;                        ///< Verlet skin [r0]
    std::string integrator = "velocity_verlet";
    double dt = 0.002;                        ///< δt [t0]
    bool run_anyway = false;                  ///< run beyond the linear stability limit
    bool thermostat = false;                  ///< Nosé–Hoover on
    double T0 = 0.0;                          ///< thermostat set point [ε/k_B]
    double coupling_rate = 1.0;               ///< ϑ_H [1/t0]
    std::string units = "reduced";            ///< reduced | tungsten (SI conversion of outputs)

    PairPotential pair_potential() const;
    /// The integrator, wrapped in NoseHoover when the thermostat is on.
    std::unique_ptr<Integrator> make_integrator() const;
    /// `base` with allow_unstable = run_anyway.
    Guards guards(Guards base = {}) const;
    /// The SI preset of `units` (nullptr for reduced).
    const MdPreset* preset() const;
};

/// Reads the keys md.* of `scene` (all optional; defaults above).
MdConfig read_md_config(Scene& scene);

}  // namespace brittle::lattice::md
