#pragma once
/// \file ConcreteImpact.hpp
/// §3.2 (Figs. 3.16–3.17): the particle-dynamics "concrete" plate impact.  A flyer plate
/// (nx × ny_flyer particles) and a target plate (nx × ny_target) of one disordered
/// Hookean lattice (k̄ = 50, α_l = 0.2, β_l = 0.6, ε_cr = 0.1 %) with stiff aggregates
/// (area fraction ≈ 0.5, links inside an aggregate k_a = aggregate_ratio · k) move
/// towards each other with relative speed v_P so that the centre of mass is at rest.
///
/// Lateral boundary: periodic as in the book (lattice.periodic_x = true, the scenes'
/// default; period nx λ̄, docs/equations/lattice_periodic.md PB1–PB5), or rollers (mirror
/// planes: the outermost particle of every row keeps its initial x, a Driver; the
/// symmetry plane of the periodic, mirrored specimen, docs/equations/md_experiments.md P3).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/Tension.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

/// The book's concrete lattice (§3.2): 81 particles across, 79 + 157 rows, Hookean links,
/// α_l = 0.2, β_l = 0.6, ε_cr = 0.1 % (the other LatticeParams at their defaults).
LatticeParams concrete_lattice_defaults();

struct ConcreteImpactConfig {
    LatticeParams lattice = concrete_lattice_defaults();  ///< nx = 81 (lateral), Hookean, α 0.2, β 0.6, ε_cr 0.1 %
    int ny_flyer = 79;                  ///< flyer rows (book: 79, mass m_P)
    int ny_target = 157;                ///< target rows (book: 157, mass ≈ 2 m_P)
    double v_over_CL = 0.04;            ///< relative impact speed v_P / C_L [-] (book: 0.04, 0.24)
    double gap = 0.02;                  ///< clearance of the closest flyer–target pair beyond λ̄ [l_c]
    double aggregate_fraction = 0.5;    ///< target area fraction of aggregates [-]
    double aggregate_ratio = 4.0;       ///< k_a / k of links inside an aggregate [-] (text garbled; see docs)
    double aggregate_r_min = 3.0;       ///< aggregate disc radii, uniform in [r_min, r_max] [l_c]
    double aggregate_r_max = 8.0;
    bool rollers = true;                ///< lateral mirror planes (off when lattice.periodic_x: the book's PBC)
    double t_end_over_transit = 3.0;    ///< run length in target transits h_target / C_L [-]
    double courant = 0.2;               ///< δt = courant / ω_bound (Gershgorin bound of the highest frequency)
    int samples = 200;                  ///< history rows
    int profile_bins = 40;              ///< bins of the damage profile across the target thickness
    std::uint64_t seed = 1;
    int threads = 1;
};

struct ConcreteImpactSample {
    double time = 0;
    double kinetic = 0, potential = 0, broken_energy = 0;
    std::int64_t broken_links = 0, broken_target = 0, broken_flyer = 0;
    double momentum_y = 0;              ///< Σ m v_y [reduced]
    double v_flyer = 0, v_target = 0;   ///< mean v_y of each plate
};
/// The columns of history.csv and of the checkpoint's `history` section.
inline constexpr run::Column<ConcreteImpactSample> kConcreteHistoryColumns[] = {
    {"time", run::units::reduced_time, &ConcreteImpactSample::time},
    {"kinetic", run::units::reduced_energy, &ConcreteImpactSample::kinetic, "kinetic energy of all particles"},
    {"potential", run::units::reduced_energy, &ConcreteImpactSample::potential, "elastic energy of the intact links"},
    {"broken_energy", run::units::reduced_energy, &ConcreteImpactSample::broken_energy, "energy the broken links took"},
    {"broken_links", run::units::one, &ConcreteImpactSample::broken_links, "broken links"},
    {"broken_target", run::units::one, &ConcreteImpactSample::broken_target, "broken links whose first end is in the target"},
    {"broken_flyer", run::units::one, &ConcreteImpactSample::broken_flyer, "broken links whose first end is in the flyer"},
    {"momentum_y", run::units::reduced_momentum, &ConcreteImpactSample::momentum_y, "Σ m v_y"},
    {"v_flyer", run::units::reduced_velocity, &ConcreteImpactSample::v_flyer, "mean v_y of the flyer"},
    {"v_target", run::units::reduced_velocity, &ConcreteImpactSample::v_target, "mean v_y of the target"}};

/// A row of particles.csv: a particle of the final state.
struct ConcreteFinalParticle {
    double x = 0, y = 0;                ///< [l_c]
    bool aggregate = false, flyer = false;
    double damage = 0;                  ///< broken fraction of its links
};
/// The columns of particles.csv.
inline constexpr run::Column<ConcreteFinalParticle> kConcreteParticleColumns[] = {
    {"x", run::units::position, &ConcreteFinalParticle::x, "final position"},
    {"y", run::units::position, &ConcreteFinalParticle::y, "final position"},
    {"aggregate", run::units::one, &ConcreteFinalParticle::aggregate, "in an aggregate"},
    {"flyer", run::units::one, &ConcreteFinalParticle::flyer, "in the flyer"},
    {"damage", run::units::one, &ConcreteFinalParticle::damage, "broken fraction of its links"}};

/// A row of broken_links.csv: a broken link of the final state as a segment from its first end.
struct ConcreteBrokenSegment {
    double x = 0, y = 0, dx = 0, dy = 0;  ///< [l_c]
    bool aggregate = false;             ///< both ends in an aggregate
};
/// The columns of broken_links.csv.
inline constexpr run::Column<ConcreteBrokenSegment> kConcreteBrokenLinkColumns[] = {
    {"x", run::units::position, &ConcreteBrokenSegment::x, "final position of the first end"},
    {"y", run::units::position, &ConcreteBrokenSegment::y, "final position of the first end"},
    {"dx", run::units::position, &ConcreteBrokenSegment::dx, "to the second end (its nearest image across a periodic x)"},
    {"dy", run::units::position, &ConcreteBrokenSegment::dy, "to the second end"},
    {"aggregate_link", run::units::one, &ConcreteBrokenSegment::aggregate, "both ends in an aggregate"}};

/// A row of profile.csv: one bin of the target's damage profile across its thickness.
struct ConcreteProfileBin {
    double depth = 0;                   ///< of the bin's centre below the target's free surface (y = 0) [l_c]
    double broken_fraction = 0;         ///< broken over the target's links in the bin (by their midpoints)
};
/// The columns of profile.csv.
inline constexpr run::Column<ConcreteProfileBin> kConcreteProfileColumns[] = {
    {"depth", run::units::l_c, &ConcreteProfileBin::depth, "of the bin's centre below the target's free surface"},
    {"broken_fraction", run::units::one, &ConcreteProfileBin::broken_fraction, "broken over the target's links in the bin (by their midpoints)"}};

struct ConcreteImpactResult {
    std::vector<ConcreteImpactSample> history;
    /// The final state: every particle and every broken link.
    std::vector<ConcreteFinalParticle> final_particles;
    std::vector<ConcreteBrokenSegment> broken_segments;
    std::vector<ConcreteProfileBin> profile;  ///< the target's damage profile, from its free surface
    std::int64_t broken_links = 0;
    double damage = 0;                  ///< broken / material links
    double momentum_y = 0;              ///< final Σ m v_y
    double kinetic0 = 0;                ///< initial kinetic energy
    double aggregate_area_fraction = 0; ///< measured particle fraction inside aggregates
    double broken_in_matrix_fraction = 0; ///< broken links that are matrix or interface links
    double peak_bin_depth = 0;          ///< depth (from the target's free surface) of the most damaged bin [l_c]
    double flyer_thickness = 0, target_thickness = 0;  ///< [l_c]
    double damaged_band_fraction = 0;   ///< fraction of the target thickness holding 80 % of its broken links
    bool transected = false;            ///< no intact-link path through the target from its free surface to its impact face
    double scab_thickness = 0;          ///< (target particles joined to the free surface / all) · target thickness [l_c]
    double dt = 0;
    std::int64_t steps = 0;
    std::size_t particles = 0;
    double wall_time_s = 0;
    /// finished, or a resumable() one (a checkpoint was written, no outputs: the run
    /// continues with --resume)
    run::StopReason stop_reason = run::StopReason::finished;
    std::int64_t resumed_from_step = -1; ///< step of the checkpoint it continued (-1: a fresh run)
};

ConcreteImpactConfig read_concrete_impact_config(Scene& scene);
/// A few-seconds variant: 21 × (19 + 39) particles.
ConcreteImpactConfig quick_concrete(ConcreteImpactConfig c);

/// The two plates as one geometry: the target (rows 0 … ny_target−1, bottom), the flyer
/// above it, no links across the interface; aggregates marked in `aggregate` (1/0) and
/// their links stiffened.  Deterministic in (seed, realization).
struct ConcreteGeometry {
    Geometry geometry;
    std::vector<std::uint8_t> aggregate;   ///< per particle
    std::vector<std::uint8_t> in_flyer;    ///< per particle
    std::vector<std::uint8_t> link_aggregate; ///< per link: both ends in an aggregate
};
ConcreteGeometry make_concrete_geometry(const ConcreteImpactConfig& c, std::uint64_t realization = 0);

/// The configuration hash (schema hash version 2) of every scene key that changes the
/// results (SceneKeys.cpp): a checkpoint is only resumed by the configuration that wrote it.
std::uint64_t concrete_config_hash(const ConcreteImpactConfig& c);

/// Runs the impact.  Checkpoints (docs/scenes/lattice_checkpoint.md) through control's
/// checkpoint policy at the history's sample points: the engine state and the history so far;
/// control.stop_requested is polled there.
ConcreteImpactResult run_concrete_impact(const ConcreteImpactConfig& c, const RunControl& control = {});
/// Its outputs in `out`: history.csv, profile.csv, particles.csv and broken_links.csv (the
/// tables kConcreteHistoryColumns, kConcreteProfileColumns, kConcreteParticleColumns,
/// kConcreteBrokenLinkColumns).
void write_concrete_impact(const std::filesystem::path& out, const ConcreteImpactResult& r);
nlohmann::json concrete_summary_json(const ConcreteImpactConfig& c, const ConcreteImpactResult& r);

}  // namespace brittle::lattice
