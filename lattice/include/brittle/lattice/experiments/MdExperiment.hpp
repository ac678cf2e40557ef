#pragma once
/// \file MdExperiment.hpp
/// What the two MD experiments of the monograph share (the Taylor test, TaylorImpact.hpp, §3.1;
/// the planar impact, PlateImpact.hpp, §3.2): an Engine with an md::PairTerm of the
/// Lennard-Jones potential (nearest-neighbour cutoff, the book's "first-nearest neighbors
/// approximation") and the integrator, thermostat and guards of one md::MdConfig read from the
/// scene's [md] table; the checkpoint sections of such a run.  Reduced MD units (ε = 1,
/// r0 = 1, m = 1); SI through md::kTungsten.  Keys: docs/scenes/md.md, md_experiments.md.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/run/StepLoop.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/md/Config.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

class SnapshotWriter;

/// Exact longitudinal wave speed of the nearest-neighbour LJ triangular crystal,
/// C_L = sqrt(9 V''(r0)/8 m) r0 = sqrt(9·72/8) = 9 r0/t0 (§3.1.3; docs M2).
inline constexpr double kLjCL = 9.0;
/// Row spacing of the triangular crystal √3/2 r0.
inline constexpr double kLjRow = 0.5 * kSqrt3;
/// Fragments and lost bonds: atoms closer than this are bonded [r0] (between the first and
/// second neighbours, 1 and √3).
inline constexpr double kLjBondCutoff = 1.5;

/// The [md] defaults of both tests (a starting instance for md::read_md_config): LJ with
/// ε = r0 = 1, cutoff 1.5 r0 (between the first and second neighbours 1 and √3), δt = 0.005 t0
/// (book: (1/30 … 1/60) 2π/ω_E ≈ 0.01), velocity Verlet, no thermostat; `units` as given.
md::MdConfig lj_test_md(md::UnitSystem units = md::UnitSystem::reduced);
/// The md keys both tests read: no potential keys (the LJ potential is part of the tests'
/// definition: C_L = 9 is its crystal's), the cutoff in (1, 5) r0, δt in (0, 0.05) t0.
md::MdKeys lj_test_md_keys();
/// The [md] keys both tests declare (brittle/common/Schema.hpp): those of lj_test_md_keys(),
/// then md.bond_cutoff into `bond_cutoff`.
void describe_lj_test_md(schema::Visitor& v, md::MdConfig& c, double& bond_cutoff);
/// Reads describe_lj_test_md's keys from `start`; md.bond_cutoff must be ≤ md.cutoff.
md::MdConfig read_lj_test_md(Scene& scene, const md::MdConfig& start, double& bond_cutoff);

/// The MD part of a test's engine: the LJ pair term of `c` over a large free box around
/// `g`'s atoms, `c`'s integrator (with the thermostat) and guards.
std::shared_ptr<md::PairTerm> set_up_md(Engine& e, const Geometry& g, const md::MdConfig& c);

/// The reduced MD units of the tests' tables (ε = 1, r0 = 1, m = 1; md/Units.hpp): the
/// headers carry no unit (the SI columns do: run::units::ps, kelvin, GPa).
namespace md_units {
inline constexpr run::Unit t0{"t0", ""};                ///< time, r0 sqrt(m / ε)
inline constexpr run::Unit r0{"r0", ""};                ///< length, the potential's r0
inline constexpr run::Unit energy{"ε", ""};             ///< energy, the well depth
inline constexpr run::Unit velocity{"r0/t0", ""};
inline constexpr run::Unit force{"ε/r0", ""};
inline constexpr run::Unit stress{"ε/r0²", ""};         ///< a 2D stress
inline constexpr run::Unit temperature{"ε/k_B", ""};
}  // namespace md_units

/// Shows the state of the one specimen to the runner (its snapshot writer), if it looks.
void publish_snapshot(const RunControl& control, const Engine& e);

/// What a checkpoint of an MD run holds besides the test's series: the engine, the pair list,
/// the integrator's history (each a section of `loop`).  The snapshot frames are the
/// runner's (OutputFolder lists an earlier session's from its lattice.pvd).
void keep_md_run(run::StepLoop& loop, Engine& e, md::PairTerm& pair);

}  // namespace brittle::lattice
