#pragma once
/// \file PlateImpact.hpp
/// The planar impact of §3.2 (Figs. 3.10–3.15) on the lattice Engine with an md::PairTerm
/// (MdExperiment.hpp): an LJ tungsten flyer nx_f × ny_f at v onto a target nx_t × ny_t held at
/// its far corners; σ_y at P1–P5, shock velocity, p_m, spall plane.  Equations and
/// measurement rules: docs/equations/md_experiments.md (M1–M9).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "brittle/lattice/Tension.hpp"
#include "brittle/lattice/experiments/MdExperiment.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace brittle {
class Scene;
}
namespace brittle::schema {
class Visitor;
}

namespace brittle::lattice {

struct PlateImpactConfig {
    md::MdConfig md = lj_test_md(md::UnitSystem::tungsten);  ///< the [md] table; posed in SI (tungsten, §3.2)
    double bond_cutoff = kLjBondCutoff;  ///< lost bonds: atoms farther apart than this [r0]
    int threads = 1;
    int flyer_nx = 351, flyer_ny = 21;    ///< book (a): 351 × 21 (printed "21351×"; docs/scenes/md_experiments.md)
    int target_nx = 351, target_ny = 41;  ///< book (a): 351 × 41 (printed "41351×")
    double v_m_s = 700.0;                 ///< impact velocity [m/s] (tungsten preset)
    int support_atoms = 2;                ///< atoms held in y at each far corner of the target
    std::vector<double> gauge_depths = {1.0 / 6, 2.0 / 6, 3.0 / 6, 4.0 / 6, 5.0 / 6};  ///< P1–P5: depth / target thickness from the impact face
    double gauge_radius = 2.5;            ///< [r0] (below half the gauge spacing)
    double t_end_over_transit = 3.0;      ///< run length in target thickness / C_L [-]
    int samples = 600;
};

// ---- the planar impact's tables (run/Series.hpp) ------------------------------------------

/// A sample of the gauges P1–P5 in reduced units: the checkpoint's `plate` section (column form).
struct PlateSample {
    double time = 0;
    std::vector<double> sigma_y;  ///< per gauge
};
inline constexpr run::Column<PlateSample> kPlateSampleColumns[] = {
    {"time", md_units::t0, &PlateSample::time},
    {"sigma_y", md_units::stress, &PlateSample::sigma_y, "σ_yy over the circle of gauge Pk (tension +)", run::CsvForm::value, {}, "P"}};

/// A row of stress.csv: a sample in SI units.
struct PlateStressRow {
    double time = 0, time_ps = 0;
    std::vector<double> sigma_y_GPa;  ///< per gauge
};
inline constexpr run::Column<PlateStressRow> kPlateStressColumns[] = {
    {"time", md_units::t0, &PlateStressRow::time},
    {"time", run::units::ps, &PlateStressRow::time_ps, "time in picoseconds"},
    {"sigma_y", run::units::GPa, &PlateStressRow::sigma_y_GPa, "σ_yy over the circle of gauge Pk (tension +)", run::CsvForm::value, {},
     "P"}};

/// A row of damage_profile.csv: one row of target atoms, from the free surface down.
struct PlateDamageRow {
    double depth = 0, bond_loss = 0;
};
inline constexpr run::Column<PlateDamageRow> kPlateDamageColumns[] = {
    {"depth_from_free_surface", md_units::r0, &PlateDamageRow::depth, "depth of a target row's bonds below the free surface"},
    {"bond_loss", run::units::one, &PlateDamageRow::bond_loss, "fraction of their initial nearest-neighbour bonds stretched past md.bond_cutoff"}};

struct PlateImpactResult {
    double v = 0;                         ///< [r0/t0]
    double flyer_thickness = 0, target_thickness = 0;  ///< [r0]
    std::vector<double> peak_sigma_y;     ///< compressive peak of −σ_y at P1–P5 in the first pulse (before any release can arrive) [ε/r0²]
    std::vector<double> arrival;          ///< time −σ_y first reaches half of the gauge's own peak [t0]
    std::vector<double> gauge_depth;      ///< [r0]
    double shock_velocity = 0;            ///< (depth P5 − depth P1) / (t5 − t1) [r0/t0]
    double spall_depth = -1;              ///< distance of the most damaged row from the target's free surface [r0]
    double spall_damage = 0;              ///< bond-loss fraction of that row [-]
    double nu = 1.0 / 3.0;                ///< ν of p_m = (1+ν)² σ_y / 3 (the lattice's ν^(ε)) [-]
    double wall_time_s = 0;
    std::int64_t steps = 0;
    std::size_t atoms = 0;
    run::StopReason stop_reason = run::StopReason::finished;  ///< a resumable() one: stopped, a checkpoint to resume from
    std::int64_t resumed_from_step = -1;   ///< step of the checkpoint it continued (-1: a fresh run)
};

/// The planar impact's scene keys besides the [md] table (flyer.*, target.*, gauges.*,
/// impact.*, output.*), each declared once (brittle/common/Schema.hpp): the reader, the
/// resolved scene of a --quick variant and the configuration hash.
void describe(schema::Visitor& v, PlateImpactConfig& c);

/// The [md] table (md_lj_test keys, md.bond_cutoff) and describe's keys, with the cross-key
/// checks: md.units = "tungsten", at most target.nx / 2 support atoms per corner, five gauge depths.
PlateImpactConfig read_plate_impact_config(Scene& scene);
PlateImpactConfig quick_plate_impact(PlateImpactConfig c);

/// The configuration hash (schema::kHashVersion) that its checkpoints store: the experiment's
/// name, the [md] keys (describe_lj_test_md) and describe's keys (not threads, which is no key).
std::uint64_t plate_config_hash(const PlateImpactConfig& c);

/// Runs the test; publishes its tables (stress, damage_profile) and snapshots (first,
/// middle, final state) through control.on_table / on_snapshot as run_taylor does, and
/// checkpoints as run_taylor's (TaylorImpact.hpp).
PlateImpactResult run_plate_impact(const PlateImpactConfig& c, const RunControl& control = {});
nlohmann::json plate_summary_json(const PlateImpactConfig& c, const PlateImpactResult& r);

}  // namespace brittle::lattice
