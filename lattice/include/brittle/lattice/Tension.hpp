#pragma once
/// \file Tension.hpp
/// The uniaxial tension virtual test of §3.3 (Figs. 3.18–3.27, Table 3.1) on the
/// lattice engine: the homogeneous set-up (initial velocity field, eqs. 3.3–3.4),
/// the natural set-up (driven rows only, Fig. 3.20a), and a quasi-static (equilibrium,
/// load-stepped) variant for rates at which inertia no longer matters (Fig. 3.25).
///
/// Units: reduced lattice units inside (l_c = 1, m = 1, k̄); stresses reported over
/// the pristine E0 (and K0); the strain rate enters in 1/s and is mapped to reduced
/// units by a named material preset (end of §3.3).  Equations:
/// docs/equations/lattice_tension.md; scene keys: docs/scenes/lattice_tension.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/RunProgress.hpp"
#include "brittle/lattice/run/RunControl.hpp"
#include "brittle/lattice/run/Series.hpp"
#include "brittle/lattice/run/StopReason.hpp"
#include "brittle/lattice/QuasiStatic.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

/// Reduced-time ↔ SI mapping of a material (end of §3.3): one reduced time unit is
/// `time_unit_s` seconds, so ε̇* = ε̇ · time_unit_s.
struct StrainRatePreset {
    std::string name;
    double l_c_m;          ///< grain size = mean link length [m]
    double C_L_m_s;        ///< longitudinal wave speed [m/s]
    double time_unit_s;    ///< one reduced time unit [s]
};
/// "alumina_book": l_c = 10 μm, C_L ≈ 10 km/s, Δt/Δt* ≈ 1e-8 s as the book rounds it
/// (so 1e4 /s ↔ 1e-4); "alumina_exact": the same material with l_c C_L*/C_L = 7.5e-9 s.
/// Throws Error for an unknown name.
StrainRatePreset strain_rate_preset(const std::string& name);
std::vector<std::string> strain_rate_preset_names();

/// `count`: the number of enumerators (the scene choice tables name each one).
enum class TensionSetup { homogeneous, natural, count };
enum class TensionMethod { dynamic, quasi_static, count };

/// Driven particles on straight lines x0 + v t (3.4: the grips of the tension set-ups,
/// the driven rows of Appendix D), with the work they do on the lattice (−Σ f·v, trapezoid
/// in time) and a checkpoint section for that work-rate accumulator.
class GripDriver final : public Driver {
public:
    GripDriver(std::vector<std::int32_t> grips, std::vector<double> x0, std::vector<double> y0, std::vector<double> vx,
               std::vector<double> vy);
    void apply(Engine& e, double t) override;
    void after_forces(Engine& e, double t) override;
    /// The work-rate accumulator for a checkpoint (the rest follows from the lattice).
    std::string save() const;
    /// Restores save(); throws CheckpointError ("what [grips]: …") when it does not fit these grips.
    void load(std::string_view bytes, const std::string& what);

private:
    std::vector<std::int32_t> grips_;
    std::vector<double> x0_, y0_, vx_, vy_;
    double last_ = 0.0;
    bool have_ = false;
};

struct TensionConfig {
    LatticeParams lattice;               ///< book: 85 × 243, k̄ 50, α 0.01, β 0.6, B 5, ε_cr 0.1 %
    double strain_rate_per_s = 1e7;      ///< ε̇ [1/s]
    StrainRatePreset material = strain_rate_preset("alumina_book");
    TensionSetup setup = TensionSetup::homogeneous;
    TensionMethod method = TensionMethod::dynamic;
    double nu_eps = 1.0 / 3.0;           ///< lateral ratio ν^(ε) of the initial field (3.3a)
    int grip_rows = 1;                   ///< rows driven at each end (3.4)
    double dt = 0.0;                     ///< time step; 0: automatic (dt_auto())
    double dt_cap = 0.01;                ///< largest automatic time step [reduced time] (objectivity study)
    int steps_per_eps_cr = 1000;         ///< automatic dt resolves ε_cr/ε̇* with at least this many steps
    Guards guards;
    double max_strain = 0.01;            ///< stop at this global strain ε_y [-]
    double stop_fraction = 0.3;          ///< stop when σ_y falls below this fraction of the peak [-]
    int samples_per_eps_cr = 200;        ///< curve rows per ε_cr of global strain
    std::vector<double> gauge_positions = {0.8, 0.4, 0.0};  ///< A1–A3: y offset / (L/2) on the axis
    double gauge_length = 10.0;          ///< gauge length [l_c]
    double gauge_width = 6.0;            ///< gauge window width [l_c]
    // quasi-static
    double qs_strain_increment = 5e-6;   ///< Δε_y per load step [-]
    FireOptions fire;
    std::uint64_t seed = 1;
    /// Initial random (thermal) kinetic energy per free particle, ⟨m v²/2⟩ = kT in 2D, on top
    /// of the initial field [reduced energy]; 0: none (T13, dynamic method only)
    double thermal_kinetic = 0.0;
    int threads = 1;                     ///< OpenMP threads inside one realization

    ReducedConstants constants() const { return ReducedConstants::make(lattice.k_mean); }
    double rate_reduced() const { return strain_rate_per_s * material.time_unit_s; }  ///< ε̇* [1/reduced time]
    double dt_used() const;              ///< dt, or the automatic choice
    void validate(const Scene* scene = nullptr) const;
};

/// Reads experiment/[lattice]/[integrator]/[tension]/[gauges]/[quasi_static]/[output]
/// keys; the caller calls scene.finish().
TensionConfig read_tension_config(Scene& scene);
/// A few-seconds variant (`--quick`): 21 × 61 particles.
TensionConfig quick_tension(TensionConfig c);

/// One row of curve.csv.
struct TensionSample {
    double time = 0;
    double eps_y = 0;                 ///< global strain ΔL/L [-]
    double eps_x = 0;                 ///< global lateral strain (mid-height width change) [-]
    double sigma_y_over_E0 = 0, sigma_x_over_E0 = 0, sigma_xy_over_E0 = 0;  ///< virial (T1), tension positive
    double sigma_y_grip_over_E0 = 0;  ///< reaction on the driven rows / current width
    double damage = 0;                ///< n/N [-]
    std::vector<double> eps_gauge;    ///< local strains at A1–A3 [-]
    double kinetic = 0, potential = 0, rupture = 0, work_in = 0;  ///< [reduced energy]
};
/// The columns of curve.csv (the gauges A1…An as one group).
inline constexpr run::Column<TensionSample> kTensionCurveColumns[] = {
    {"time", run::units::reduced_time, &TensionSample::time},
    {"eps_y", run::units::one, &TensionSample::eps_y, "global strain ΔL/L"},
    {"eps_x", run::units::one, &TensionSample::eps_x, "global lateral strain (mid-height width change)"},
    {"sigma_y", run::units::E0, &TensionSample::sigma_y_over_E0, "virial stress (T1), tension positive"},
    {"sigma_x", run::units::E0, &TensionSample::sigma_x_over_E0, "virial stress (T1), tension positive"},
    {"sigma_xy", run::units::E0, &TensionSample::sigma_xy_over_E0, "virial stress (T1)"},
    {"sigma_y_grip", run::units::E0, &TensionSample::sigma_y_grip_over_E0, "reaction on the driven rows / current width"},
    {"damage", run::units::n_over_N, &TensionSample::damage, "broken over material links"},
    {"eps_A", run::units::one, &TensionSample::eps_gauge, "local strain at each gauge (tension.gauge_positions)"},
    {"kinetic", run::units::reduced_energy, &TensionSample::kinetic},
    {"potential", run::units::reduced_energy, &TensionSample::potential},
    {"rupture", run::units::reduced_energy, &TensionSample::rupture, "energy the broken links took"},
    {"work_in", run::units::reduced_energy, &TensionSample::work_in, "work done by the grips"}};
/// The curve rows in the checkpoint's `curve` section: the numbers, then the gauges.
inline constexpr std::string_view kTensionCurveStored[] = {
    "time", "eps_y", "eps_x", "sigma_y_over_E0", "sigma_x_over_E0", "sigma_xy_over_E0", "sigma_y_grip_over_E0",
    "damage_n_over_N", "kinetic", "potential", "rupture", "work_in", "eps_A"};
inline constexpr run::Table<TensionSample> kTensionCurveTable{kTensionCurveColumns, kTensionCurveStored};

struct TensionResult {
    std::uint64_t realization = 0;
    std::vector<TensionSample> curve;
    double sigma_m_over_E0 = 0;       ///< peak of σ_y/E0
    double eps_at_peak = 0;
    double damage_at_peak = 0;
    std::size_t particles = 0, links = 0;
    std::int64_t steps = 0;           ///< time steps (dynamic) or FIRE iterations (quasi-static)
    double dt = 0;
    double wall_time_s = 0;
    std::string method;
    run::StopReason stop_reason = run::StopReason::max_strain;
};

/// A row of strength.csv: one realization's peak and how its run went.
struct TensionStrengthRow {
    std::uint64_t realization = 0;
    double sigma_m_over_E0 = 0, sigma_m_over_K0 = 0;
    double eps_at_peak = 0, damage_at_peak = 0;
    std::int64_t steps = 0;
    double dt = 0, wall_time_s = 0;
    std::string method, stop_reason;
};
/// The columns of strength.csv.
inline constexpr run::Column<TensionStrengthRow> kTensionStrengthColumns[] = {
    {"realization", run::units::one, &TensionStrengthRow::realization, "realization index (its disorder seeded by (seed, index))"},
    {"sigma_m", run::units::E0, &TensionStrengthRow::sigma_m_over_E0, "strength: the peak of σ_y"},
    {"sigma_m", run::units::K0, &TensionStrengthRow::sigma_m_over_K0, "the same over the bulk modulus"},
    {"eps_at_peak", run::units::one, &TensionStrengthRow::eps_at_peak, "global strain ΔL/L at the peak"},
    {"damage_at_peak", run::units::one, &TensionStrengthRow::damage_at_peak, "broken over material links at the peak"},
    {"steps", run::units::one, &TensionStrengthRow::steps, "time steps (dynamic) or FIRE iterations (quasi-static)"},
    {"dt", run::units::reduced_time, &TensionStrengthRow::dt, "time step (0: quasi-static)"},
    {"wall_time", run::units::seconds, &TensionStrengthRow::wall_time_s, "wall time of the run's last session"},
    {"method", run::units::one, &TensionStrengthRow::method, "dynamic or quasi_static"},
    {"stop_reason", run::units::one, &TensionStrengthRow::stop_reason, "why the run ended (run::StopReason's name)"}};
/// The strength.csv row of run `r`, σ_m over K0 by the moduli `k0`.
TensionStrengthRow strength_row(const TensionResult& r, const ReducedConstants& k0);


/// The configuration hash (schema hash version 2) of every scene key of a tension test
/// that changes its results (SceneKeys.cpp).
std::uint64_t tension_config_hash(const TensionConfig& c);

/// One realization.  Throws ValidityError("lattice.tension", …) when the driven rows
/// separate from the lattice (natural set-up at high rate) — no strength is reported —
/// and NumericalError from the engine's guards.
TensionResult run_tension(const TensionConfig& c, std::uint64_t realization, const RunControl& control = {});

/// Realizations first … first+n−1 in parallel (`threads` OpenMP threads, one
/// realization each); bit-identical for any thread count.
std::vector<TensionResult> run_tension_ensemble(const TensionConfig& c, int n, int threads, std::uint64_t first = 0,
                                                const RunControl& control = {});

/// Mean, std (n−1), min, max of the peak strengths.
struct StrengthStats {
    int n = 0;
    double mean = 0, std = 0, min = 0, max = 0;
};
StrengthStats strength_stats(const std::vector<TensionResult>& runs);

/// Writes strength.csv (kTensionStrengthColumns): one row per run, σ_m over K0 by the moduli `k0`.
void write_tension_strength(const std::filesystem::path& file, const std::vector<TensionResult>& runs, const ReducedConstants& k0);
/// Writes curve.csv (kTensionCurveTable).
void write_tension_curve(const std::filesystem::path& file, const std::vector<TensionSample>& curve);
/// Broken links of the final state as segments (`x y dx dy`), then the particles
/// (`x y driven`): damage.dat for the damage pattern (Fig. 3.24).
void write_damage_segments(const std::filesystem::path& file, const Engine& e);

/// Reads the tension scene, runs it, writes DIR/strength.csv (kTensionStrengthColumns:
/// `realization`, `sigma_m_over_E0`, …), DIR/curve.csv (realization 0; each realization in
/// DIR/realization_NNN/ when there are several), DIR/damage.dat, scene.resolved.toml
/// and run.json.  Returns the exit code.
int run_tension_scene(Scene& scene, const RunControl& control);
/// The biaxial scene: DIR/locus.csv (kBiaxialLocusColumns: one row per ratio and realization), DIR/fit.json
/// (τ0, m0 with standard errors), scene.resolved.toml and run.json.
int run_biaxial_scene(Scene& scene, const RunControl& control);

}  // namespace brittle::lattice
