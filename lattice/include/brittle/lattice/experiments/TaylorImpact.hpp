#pragma once
/// \file TaylorImpact.hpp
/// The Taylor (rigid-anvil) test of §3.1 on the lattice Engine with an md::PairTerm
/// (MdExperiment.hpp): a flat-nosed nx × ny LJ projectile (nx atoms across, ny rows along its
/// axis y) against a rigid wall (WallTerm): fragment sizes (Fig. 3.1), L1/L0 (Fig. 3.2),
/// disturbance velocity from the axis gauges M1–M6 (Figs. 3.3–3.4, Table 3.1), temperature at
/// 0.2 L0 for several R_av and the temperature field (Figs. 3.6–3.9, tungsten preset).
/// Equations and measurement rules: docs/equations/md_experiments.md (M1–M9).
#include <cstdint>
#include <filesystem>
#include <optional>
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

struct TaylorConfig {
    md::MdConfig md = lj_test_md();  ///< the [md] table (cutoff, δt, integrator, thermostat, units)
    double bond_cutoff = kLjBondCutoff;  ///< fragments: atoms closer than this are bonded [r0]
    int threads = 1;
    int nx = 19, ny = 301;        ///< atoms across × rows along the axis (book Fig. 3.1: 19 × 301)
    double v_over_CL = 0.22;      ///< striking velocity v / C_L (C_L = 9) [-]
    std::optional<double> v_m_s{};  ///< striking velocity in m/s (md.units = "tungsten"); when set it replaces v_over_CL
    double t_end_over_transit = 4.0;  ///< run length in L0 / C_L [-]
    bool stop_at_rest = false;    ///< stop when the mean v_y of all atoms reaches 0 (L1 of Fig. 3.2)
    double stop_at_eroded = 0.0;  ///< stop when this fraction of the atoms left the largest fragment (Fig. 3.1c: 0.2; 0: off)
    bool gauges = true;           ///< M1–M6 (Fig. 3.3)
    double gauge_radius = 2.0;    ///< gauge circle [r0]
    double arrival_fraction = 0.01;///< a gauge "sees" the signal when its mean v_y changed by this × v [-] (the front of the dispersive wave)
    std::vector<double> temperature_radii;     ///< R_av at 0.2 L0 from the nose (Fig. 3.9) [r0]
    std::vector<double> field_times_over_transit; ///< temperature-field snapshots (Figs. 3.6–3.7)
    double field_radius = 3.0;    ///< R_av of the field maps [r0]
    double field_spacing = 2.0;   ///< grid spacing of the field maps [r0]
    int samples = 400;            ///< history rows
    int snapshots = 0;            ///< extra snapshots (LAMMPS dump/VTU) besides the final one
    int mb_samples = 0;           ///< Maxwell–Boltzmann tests of the proximal area during the run (Fig. 3.5: 20; 0: off)
    double mb_center_over_L0 = 0.1; ///< proximal area: a disc on the axis this · L0 above the anvil [-]
    double mb_region_radius = 9.0;  ///< its radius [r0]
    double mb_radius = 3.0;       ///< local mean velocity removed over this radius before the test [r0]
    int defect_frames = 0;        ///< Fig. 3.8: defect atoms (Defects.hpp) written at this many instants, evenly over the run (0: off)
    double defect_cutoff = 1.3;   ///< coordination cutoff of the defect detector [r0] (Defects.hpp)

    /// The striking velocity that runs, v / C_L: from v_m_s when set, else v_over_CL [-].
    double striking_v_over_CL() const;
};

// ---- the Taylor test's tables (run/Series.hpp): CSV files and checkpoint sections ----------
// The columns in ps and K (time_ps, T_R…_K, T_K) are shown only with md.units = "tungsten".

/// A row of history.csv: the whole projectile at a sample point.
struct TaylorSample {
    double time = 0, v_mean = 0, kinetic = 0, potential = 0, wall_force = 0;
};
inline constexpr run::Column<TaylorSample> kTaylorHistoryColumns[] = {
    {"time", md_units::t0, &TaylorSample::time},
    {"v_mean", md_units::velocity, &TaylorSample::v_mean, "mean v_y of all atoms"},
    {"kinetic", md_units::energy, &TaylorSample::kinetic, "kinetic energy of all atoms"},
    {"potential", md_units::energy, &TaylorSample::potential, "pair energy of all atoms"},
    {"wall_force", md_units::force, &TaylorSample::wall_force, "force of the rigid wall on the projectile"}};

/// A row of gauges.csv: the axis gauges M1–M6.
struct TaylorGaugeRow {
    double time = 0;
    std::vector<double> vy;  ///< per gauge
};
inline constexpr run::Column<TaylorGaugeRow> kTaylorGaugeColumns[] = {
    {"time", md_units::t0, &TaylorGaugeRow::time},
    {"vy", md_units::velocity, &TaylorGaugeRow::vy, "mean v_y of the atoms of gauge Mk", run::CsvForm::value, {}, "M"}};

/// A row of temperature.csv: the probe at 0.2 L0 from the nose, one circle per R_av.
struct TaylorTemperatureRow {
    double time = 0, time_ps = 0;
    std::vector<double> T, T_K;  ///< per radius (temperature.radii), [ε/k_B] and [K]
};
/// Its groups' entries are labelled by the radii (T_R3, T_R3_K: the run sets the labels).
inline constexpr run::Column<TaylorTemperatureRow> kTaylorTemperatureColumns[] = {
    {"time", md_units::t0, &TaylorTemperatureRow::time},
    {"time", run::units::ps, &TaylorTemperatureRow::time_ps, "time in picoseconds"},
    {"T_R", md_units::temperature, &TaylorTemperatureRow::T, "kinetic temperature in the circle of radius R_av"},
    {"T_R", run::units::kelvin, &TaylorTemperatureRow::T_K, "the same in kelvin"}};

/// A point of field_N.csv: the temperature map at one instant.
struct TaylorFieldPoint {
    double x = 0, y = 0, T = 0, T_K = 0;
};
inline constexpr run::Column<TaylorFieldPoint> kTaylorFieldColumns[] = {
    {"x", md_units::r0, &TaylorFieldPoint::x, "grid point"},
    {"y", md_units::r0, &TaylorFieldPoint::y, "grid point"},
    {"T", md_units::temperature, &TaylorFieldPoint::T, "kinetic temperature in the circle of temperature.field_radius"},
    {"T", run::units::kelvin, &TaylorFieldPoint::T_K, "the same in kelvin"}};

/// A row of defects.csv: one defect atom (coordination ≠ 6) of a frame.
struct TaylorDefectAtom {
    std::int64_t frame = 0;
    double time = 0, time_ps = 0;
    std::int64_t atom = 0;
    double x = 0, y = 0;
    std::int64_t coordination = 0;
};
inline constexpr run::Column<TaylorDefectAtom> kTaylorDefectColumns[] = {
    {"frame", run::units::one, &TaylorDefectAtom::frame, "defect frame, from 0"},
    {"time", md_units::t0, &TaylorDefectAtom::time},
    {"time", run::units::ps, &TaylorDefectAtom::time_ps, "time in picoseconds"},
    {"atom", run::units::one, &TaylorDefectAtom::atom, "atom index"},
    {"x", md_units::r0, &TaylorDefectAtom::x, "position"},
    {"y", md_units::r0, &TaylorDefectAtom::y, "position"},
    {"coordination", run::units::one, &TaylorDefectAtom::coordination, "neighbours within defects.cutoff"}};

/// A row of defect_counts.csv: one frame.
struct TaylorDefectCount {
    std::int64_t frame = 0;
    double time = 0, time_ps = 0;
    std::int64_t defects = 0, dislocations = 0, closed_regions = 0, open_regions = 0;
    double max_rotation_deg = 0;
};
inline constexpr run::Column<TaylorDefectCount> kTaylorDefectCountColumns[] = {
    {"frame", run::units::one, &TaylorDefectCount::frame, "defect frame, from 0"},
    {"time", md_units::t0, &TaylorDefectCount::time},
    {"time", run::units::ps, &TaylorDefectCount::time_ps, "time in picoseconds"},
    {"defects", run::units::one, &TaylorDefectCount::defects, "defect atoms"},
    {"dislocations", run::units::one, &TaylorDefectCount::dislocations, "closed defect regions with b ≠ 0"},
    {"closed_regions", run::units::one, &TaylorDefectCount::closed_regions, "defect regions inside a closed circuit"},
    {"open_regions", run::units::one, &TaylorDefectCount::open_regions, "regions reaching the free surface"},
    {"max_rotation", run::units::deg, &TaylorDefectCount::max_rotation_deg, "largest |rotation| over the bonds of good triangles"}};

/// A row of dislocations.csv: one dislocation (M12) of a frame, b = n1 a1 + n2 a2.
struct TaylorDislocation {
    std::int64_t frame = 0;
    double time = 0, time_ps = 0, x = 0, y = 0;
    std::int64_t n1 = 0, n2 = 0;
    double bx = 0, by = 0, bx_lab = 0, by_lab = 0, glide_deg = 0, rotation_deg = 0;
    std::int64_t triangles = 0, circuit_bonds = 0;
    double corner_distance = 0, height = 0;
};
inline constexpr run::Column<TaylorDislocation> kTaylorDislocationColumns[] = {
    {"frame", run::units::one, &TaylorDislocation::frame, "defect frame, from 0"},
    {"time", md_units::t0, &TaylorDislocation::time},
    {"time", run::units::ps, &TaylorDislocation::time_ps, "time in picoseconds"},
    {"x", md_units::r0, &TaylorDislocation::x, "core: mean of its triangles' centroids"},
    {"y", md_units::r0, &TaylorDislocation::y, "core: mean of its triangles' centroids"},
    {"n1", run::units::one, &TaylorDislocation::n1, "Burgers vector along a1, in lattice vectors"},
    {"n2", run::units::one, &TaylorDislocation::n2, "Burgers vector along a2, in lattice vectors"},
    {"bx", md_units::r0, &TaylorDislocation::bx, "Burgers vector b in the lattice frame"},
    {"by", md_units::r0, &TaylorDislocation::by, "Burgers vector b in the lattice frame"},
    {"bx_lab", md_units::r0, &TaylorDislocation::bx_lab, "b rotated by the local lattice rotation at the region"},
    {"by_lab", md_units::r0, &TaylorDislocation::by_lab, "b rotated by the local lattice rotation at the region"},
    {"glide", run::units::deg, &TaylorDislocation::glide_deg, "glide direction (along b) in [0, 180)"},
    {"rotation", run::units::deg, &TaylorDislocation::rotation_deg, "local lattice rotation around the region"},
    {"triangles", run::units::one, &TaylorDislocation::triangles, "triangles of the defect region"},
    {"circuit_bonds", run::units::one, &TaylorDislocation::circuit_bonds, "bonds of its tightest circuit"},
    {"corner_distance", md_units::r0, &TaylorDislocation::corner_distance, "distance to the nearer nose corner"},
    {"height", md_units::r0, &TaylorDislocation::height, "height above the anvil (y)"}};

/// A row of fragments.csv: the cumulative fragment-size distribution at the end (Fig. 3.1).
struct TaylorFragmentRow {
    double size = 0, cumulative_count = 0;
};
inline constexpr run::Column<TaylorFragmentRow> kTaylorFragmentColumns[] = {
    {"size", run::units::one, &TaylorFragmentRow::size, "fragment size m [atoms]"},
    {"cumulative_count", run::units::one, &TaylorFragmentRow::cumulative_count, "fragments of size >= m"}};

/// A Maxwell–Boltzmann test of the proximal area (Fig. 3.5): a row of maxwell_boltzmann.csv.
struct TaylorMbSample {
    double time = 0, v_mean = 0, temperature = 0, chi2 = 0, p_value = 0;
    std::int64_t atoms = 0;
    int dof = 0;
    bool tested = false, consistent = false;
};
inline constexpr run::Column<TaylorMbSample> kTaylorMbColumns[] = {
    {"time", md_units::t0, &TaylorMbSample::time},
    {"v_mean", md_units::velocity, &TaylorMbSample::v_mean, "mean v_y of all atoms"},
    {"atoms", run::units::one, &TaylorMbSample::atoms, "atoms of the proximal area"},
    {.name = "tested", .unit = run::units::one, .member = &TaylorMbSample::tested,
     .description = "1: enough atoms and vibration for the chi-square bins", .stored_as_byte = true},
    {"temperature", md_units::temperature, &TaylorMbSample::temperature, "temperature of the fitted distribution"},
    {"chi2", run::units::one, &TaylorMbSample::chi2, "chi-square against the 2D Maxwell-Boltzmann law"},
    {"dof", run::units::one, &TaylorMbSample::dof, "degrees of freedom of the test"},
    {"p_value", run::units::one, &TaylorMbSample::p_value, "probability of a larger chi-square"},
    {.name = "consistent", .unit = run::units::one, .member = &TaylorMbSample::consistent,
     .description = "1: consistent at the 95 % level", .stored_as_byte = true}};
/// The order the Taylor checkpoint section keeps the tests in (the numbers, then the counts,
/// then the flags, each one byte).
inline constexpr std::string_view kTaylorMbStored[] = {"time", "v_mean", "temperature", "chi2", "p_value",
                                                       "atoms", "dof",    "tested",      "consistent"};
/// maxwell_boltzmann.csv and the tests in the checkpoint, from one declaration.
inline constexpr run::Table<TaylorMbSample> kTaylorMbTable{kTaylorMbColumns, kTaylorMbStored};

struct TaylorResult {
    double L0 = 0, W0 = 0, v = 0;         ///< [r0], [r0/t0]
    double L1 = 0;                        ///< length of the largest fragment at rest (or at the end) [r0]
    double t_rest = -1;                   ///< time the mean v_y reached 0 (−1: not reached)
    std::vector<double> gauge_y0;         ///< M1–M6 initial distance from the nose [r0]
    std::vector<double> arrival;          ///< arrival times at M1–M6 (−1: none) [t0]
    double c_disturbance = 0;             ///< 0.8 L0-ish (M6 − M1 distance) / (t6 − t1) [r0/t0]
    double c_near = 0, c_mid = 0, c_far = 0;  ///< local velocities M1–M2, M3–M4, M5–M6 [r0/t0]
    std::vector<std::int64_t> fragment_sizes; ///< at the end, largest first [atoms]
    double eroded_fraction = 0;           ///< atoms not in the largest fragment [-]
    double wall_time_s = 0;
    std::int64_t steps = 0;
    std::size_t atoms = 0;
    double max_temperature = 0;           ///< highest field value seen [ε/k_B]
    double energy_drift = 0;              ///< |E_end − E_0| / E_0 (conservative system) [-]
    using MbSample = TaylorMbSample;
    std::vector<MbSample> mb;             ///< Fig. 3.5: χ² tests of md::maxwell_boltzmann_test (95 %)
    std::vector<double> defect_times;     ///< Fig. 3.8: instants of the defect frames [t0]
    std::vector<std::int64_t> defect_counts;  ///< defect atoms at each frame [-]
    std::vector<std::int64_t> dislocation_counts;  ///< closed defect regions with b ≠ 0 at each frame (Burgers circuits, M12) [-]
    run::StopReason stop_reason = run::StopReason::finished;  ///< at_rest, eroded; a resumable() one: stopped, a checkpoint to resume from
    std::int64_t resumed_from_step = -1;   ///< step of the checkpoint it continued (-1: a fresh run)
};

/// The Taylor test's scene keys besides the [md] table (taylor.*, gauges.*, temperature.*,
/// output.*, maxwell_boltzmann.*, defects.*), each declared once (brittle/common/Schema.hpp):
/// the reader, the resolved scene of a --quick variant and the configuration hash.
void describe(schema::Visitor& v, TaylorConfig& c);

/// The [md] table (md_lj_test keys, md.bond_cutoff) and describe's keys, with the cross-key
/// checks: taylor.v_m_s needs md.units = "tungsten".
TaylorConfig read_taylor_config(Scene& scene);
TaylorConfig quick_taylor(TaylorConfig c);

/// The configuration hash (schema::kHashVersion) that its checkpoints store: the experiment's
/// name, the [md] keys (describe_lj_test_md) and describe's keys (not threads, which is no key).
std::uint64_t taylor_config_hash(const TaylorConfig& c);

/// Runs the test.  With control.on_table it publishes its tables — history, gauges, fragments,
/// temperature, field_K (at their instants), defects, defect_counts, dislocations,
/// maxwell_boltzmann — and with control.on_snapshot its snapshots (first, every
/// output.snapshots-th, final state); the runner writes them (OutputFolder).
/// With control's checkpoints (docs/scenes/lattice_checkpoint.md) it writes checkpoints at its
/// sample points and resumes from one bit-identically; a stop request or the deadline ends it
/// after a checkpoint with a resumable() stop reason and no outputs (field_K.csv and snapshot
/// frames written so far stay).
TaylorResult run_taylor(const TaylorConfig& c, const RunControl& control = {});
nlohmann::json taylor_summary_json(const TaylorConfig& c, const TaylorResult& r);

}  // namespace brittle::lattice
