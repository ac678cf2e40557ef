#pragma once
/// \file Cavity.hpp
/// The cylindrical cavity-expansion virtual experiment (§3.4, Figs. 3.30–3.39), as a
/// library API: build a CavityConfig (from a Scene or by hand), run one realization
/// or an ensemble, read the traction series and the region observables.
///
/// Units: reduced lattice units (l_c = 1, m = 1, k̄); tractions and stresses are
/// reported over the pristine bulk modulus K0 (Constants.hpp), compressive positive.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/RunProgress.hpp"
#include "brittle/lattice/run/RunControl.hpp"
#include "brittle/lattice/run/Series.hpp"
#include "brittle/lattice/run/StopReason.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

/// How the medium is kept "infinite" (§3.4): the run stops when the longitudinal
/// wave reaches the lattice edge; a requested Δa that needs longer is served by
/// a lattice enlarged from C_L and Δa, or by an absorbing (viscous) boundary layer.
enum class BoundaryMode { stop_at_wave, enlarge, absorbing, count };  ///< count: the number of modes (scene choice table)

/// How the rim r = a(t) loads the particles it reaches (scene key cavity.rim,
/// docs/scenes/lattice.md; docs/equations/lattice.md L17–L18).
///  - kinematic: a particle the rim reaches is captured and rides on its ray at ȧ
///    (infinite mass, infinite tangential friction); σ_r^c from the forces on the captured particles.
///  - wall: a rigid, frictionless cylinder that only pushes: a one-sided radial penalty
///    k_w (a − r) with a normal dashpot on particles inside it, nothing on those ahead of it,
///    no tangential force;
///    σ_r^c = the radial force of the wall / 2πa.
enum class RimLaw { kinematic, wall, count };  ///< count: the number of laws (scene choice table)

struct CavityConfig {
    LatticeParams lattice;              ///< geometry, disorder, link law
    double dt = 0.001;                  ///< time step [reduced time]
    Guards guards;                      ///< integrator guards
    double rate_over_CL = 0.135;        ///< ȧ / C_L [-]
    double a0_over_lc = 0.0;            ///< initial cavity radius; 0: remove the central particle [l_c]
    std::optional<double> delta_a_over_lc;  ///< requested expansion Δa [l_c]; empty: until the wave arrives
    BoundaryMode boundary = BoundaryMode::stop_at_wave;
    RimLaw rim = RimLaw::kinematic;     ///< how the rim loads the particles (RimLaw)
    double wall_stiffness_over_k = 100.0;  ///< wall rim: penalty stiffness k_w / k̄ [-] (L18)
    double wall_damping_ratio = 1.0;    ///< wall rim: ζ_w of the normal dashpot, c_w = 2 ζ_w sqrt(k_w m) [-] (L18)
    double comminuted_fraction = 0.5;   ///< n/N at or above which a front ring counts as comminuted [-]
    double absorbing_width = 10.0;      ///< width of the absorbing layer [l_c]
    double absorbing_gamma = 2.0;       ///< peak damping rate of the layer [1/reduced time]
    int output_every = 100;             ///< steps between output rows
    int region_count = 5;               ///< annular regions A, B, … (§3.4, Fig. 3.30)
    std::optional<double> region_outer_radius;  ///< outer radius of the regions [l_c]; default: inscribed radius (minus layer)
    double min_region_width = 2.0;      ///< a region narrower than this at t = 0 is an error [l_c]
    int snapshot_every = 0;             ///< steps between snapshots (0: none)
    std::uint64_t seed = 1;             ///< disorder seed; realization r uses (seed, r)
    int threads = 1;                    ///< OpenMP threads inside one realization

    ReducedConstants constants() const { return ReducedConstants::make(lattice.k_mean); }
    /// Time until the longitudinal wave from the rim reaches the nearest lattice edge.
    double wave_arrival_time() const;
    /// The end time of the run: from Δa (if requested) or the wave arrival.
    double end_time() const;
    /// Checks cross-key consistency; throws ConfigError through `scene` if given, else Error.
    void validate(const Scene* scene = nullptr) const;
    /// The lattice actually built: for boundary.mode = enlarge, nx and ny follow from C_L and Δa.
    CavityConfig resolved() const;

private:
    void validate_sized(const Scene* scene) const;
};

/// Reads every [lattice], [integrator], [cavity], [regions], [output], [boundary]
/// key (documented in docs/scenes/lattice.md); the caller calls scene.finish().
CavityConfig read_cavity_config(Scene& scene);
/// Shrinks a configuration to a few seconds' run (`--quick`).
CavityConfig quick_variant(CavityConfig c);

/// One row of traction.csv.
struct TractionPoint {
    double time;               ///< [reduced time]
    double delta_a_over_lc;    ///< Δa = ȧ t [l_c]
    double sigma_r_over_K0;    ///< σ_r^c / K0, compressive positive (mean over the output interval)
};
/// The columns of traction.csv and of the traction part of the checkpoint's `series`.
inline constexpr run::Column<TractionPoint> kTractionColumns[] = {
    {"time", run::units::reduced_time, &TractionPoint::time},
    {"delta_a", run::units::l_c, &TractionPoint::delta_a_over_lc, "cavity growth Δa = ȧ t"},
    {"sigma_r", run::units::K0, &TractionPoint::sigma_r_over_K0,
     "rim traction σ_r^c, compressive positive (mean over the output interval)"}};

/// One row of regions.csv (one region at one output time).
struct RegionSample {
    double time;
    double delta_a_over_lc;
    int region;                 ///< 0 = A (next to the cavity), 1 = B, …
    double r_inner, r_outer;    ///< current radii of the annulus [l_c]
    std::int64_t links;         ///< N: links (intact + broken) with midpoint in the region
    double broken_fraction;     ///< n/N
    double kinetic;             ///< K = Σ m v²/2 [reduced energy]
    double potential;           ///< P = Σ F Δλ / 2 over intact links (§3.4)
    double rupture;             ///< D = Σ k λ0² ε_cr² / 2 over broken links (§3.4)
    double sigma_r_over_K0, sigma_theta_over_K0;  ///< virial stress (2.10), compressive positive
    double p_over_K0, tau_over_K0;  ///< p′ = (σr+σθ)/2, τ′ = (σr−σθ)/2
    double vol_strain;          ///< ε_V = 1 − ρ0/ρ (compressive positive)
    double C_rrrr_over_K0, C_tttt_over_K0, C_rrtt_over_K0;  ///< effective stiffness (2.11)
    double E_over_E0, nu;       ///< E and ν from the stiffness (A5–A8)
};
/// The columns of regions.csv (long format: one row per region and output time).
inline constexpr run::Column<RegionSample> kRegionColumns[] = {
    {"time", run::units::reduced_time, &RegionSample::time},
    {"delta_a", run::units::l_c, &RegionSample::delta_a_over_lc, "cavity growth Δa = ȧ t"},
    {"region", run::units::one, &RegionSample::region, "the annulus: A next to the cavity, then B, …", run::CsvForm::letter},
    {"r_inner", run::units::l_c, &RegionSample::r_inner, "current inner radius of the annulus"},
    {"r_outer", run::units::l_c, &RegionSample::r_outer, "current outer radius of the annulus"},
    {"links", run::units::one, &RegionSample::links, "N: links (intact + broken) with their midpoint in the region"},
    {"broken_fraction", run::units::one, &RegionSample::broken_fraction, "n/N"},
    {"kinetic_energy", run::units::reduced_energy, &RegionSample::kinetic, "K = Σ m v²/2"},
    {"potential_energy", run::units::reduced_energy, &RegionSample::potential, "P = Σ F Δλ / 2 over intact links"},
    {"rupture_energy", run::units::reduced_energy, &RegionSample::rupture, "D = Σ k λ0² ε_cr² / 2 over broken links"},
    {"sigma_r", run::units::K0, &RegionSample::sigma_r_over_K0, "radial virial stress (2.10), compressive positive"},
    {"sigma_theta", run::units::K0, &RegionSample::sigma_theta_over_K0, "hoop virial stress (2.10), compressive positive"},
    {"p", run::units::K0, &RegionSample::p_over_K0, "p′ = (σr + σθ)/2"},
    {"tau", run::units::K0, &RegionSample::tau_over_K0, "τ′ = (σr − σθ)/2"},
    {"volumetric_strain", run::units::one, &RegionSample::vol_strain, "ε_V = 1 − ρ0/ρ, compressive positive"},
    {"C_rrrr", run::units::K0, &RegionSample::C_rrrr_over_K0, "effective stiffness (2.11)"},
    {"C_tttt", run::units::K0, &RegionSample::C_tttt_over_K0, "effective stiffness (2.11)"},
    {"C_rrtt", run::units::K0, &RegionSample::C_rrtt_over_K0, "effective stiffness (2.11)"},
    {"E", run::units::E0, &RegionSample::E_over_E0, "Young's modulus from the stiffness (A5–A8)"},
    {"nu", run::units::one, &RegionSample::nu, "Poisson's ratio from the stiffness (A5–A8)"}};
/// The region part of the checkpoint's `series`: the integers first, then the numbers.
inline constexpr std::string_view kRegionStored[] = {
    "region", "links", "time", "delta_a_over_lc", "r_inner_over_lc", "r_outer_over_lc", "broken_fraction",
    "kinetic_energy", "potential_energy", "rupture_energy", "sigma_r_over_K0", "sigma_theta_over_K0", "p_over_K0",
    "tau_over_K0", "volumetric_strain", "C_rrrr_over_K0", "C_tttt_over_K0", "C_rrtt_over_K0", "E_over_E0", "nu"};
inline constexpr run::Table<RegionSample> kRegionTable{kRegionColumns, kRegionStored};

/// Positions of the damage fronts at one output time (fronts.csv), from the fraction
/// of broken links in rings of width kFrontRingWidth around the cavity.
struct FrontSample {
    double time;
    double rim_radius;          ///< a(t) [l_c]
    double comminuted_front;    ///< outer radius of the rings next to the rim with n/N ≥ comminuted_fraction (default 1/2) [l_c]
    double damage_front;        ///< outermost ring with n/N ≥ 2 % (the process zone / crack tips) [l_c]
};
/// The columns of fronts.csv and of the fronts part of the checkpoint's `series`.
inline constexpr run::Column<FrontSample> kFrontColumns[] = {
    {"time", run::units::reduced_time, &FrontSample::time},
    {"rim_radius", run::units::l_c, &FrontSample::rim_radius, "a(t)"},
    {"comminuted_front", run::units::l_c, &FrontSample::comminuted_front,
     "outer radius of the rings next to the rim with n/N ≥ comminuted_fraction"},
    {"damage_front", run::units::l_c, &FrontSample::damage_front, "outermost ring with n/N ≥ 2 %"}};

/// Run summary and results of one realization.
struct CavityResult {
    std::uint64_t realization = 0;
    std::vector<TractionPoint> traction;
    std::vector<RegionSample> regions;
    std::vector<FrontSample> fronts;
    std::size_t particles = 0;
    std::size_t links = 0;
    std::int64_t steps = 0;
    double end_time = 0;
    double wall_time_s = 0;
    double loop_wall_time_s = 0;          ///< time in the stepping loop only (no set-up)
    double particle_steps_per_s = 0;      ///< steps × particles / loop_wall_time_s
    int contact_rebuilds = 0;
    Energies final_energies;
    run::StopReason stop_reason = run::StopReason::finished;  ///< a resumable() one when stopped early
    std::int64_t resumed_from_step = -1;  ///< the checkpoint's step, −1 when not resumed
    int checkpoints_written = 0;          ///< in this session
    int checkpoint_failures = 0;          ///< writes that failed (the previous checkpoint kept)
};

/// The configuration hash (schema hash version 2) of every scene key that changes the
/// results (SceneKeys.cpp): a checkpoint is only resumed by the configuration that wrote it.
std::uint64_t cavity_config_hash(const CavityConfig& c);

/// Runs one realization.
/// `brittle-lattice run` of a cavity scene (loaded, not read): outputs, ensemble, snapshots; the exit code.
int run_cavity_scene(Scene& scene, const RunControl& control);

CavityResult run_cavity(const CavityConfig& config, std::uint64_t realization, const RunControl& control = {});

/// Mean and standard deviation of the traction over realizations (same time grid).
struct TractionStats {
    std::vector<double> time, delta_a_over_lc, mean, std;
};
/// One row of traction_mean.csv: the rim traction over the realizations at one output time.
struct TractionMeanPoint {
    double time;
    double delta_a_over_lc;
    double mean, std;
    std::int64_t realizations;
};
/// The columns of traction_mean.csv.
inline constexpr run::Column<TractionMeanPoint> kTractionMeanColumns[] = {
    {"time", run::units::reduced_time, &TractionMeanPoint::time},
    {"delta_a", run::units::l_c, &TractionMeanPoint::delta_a_over_lc, "cavity growth Δa = ȧ t"},
    {"sigma_r", run::units::K0, &TractionMeanPoint::mean, "rim traction σ_r^c: mean over the realizations",
     run::CsvForm::value, "_mean"},
    {"sigma_r", run::units::K0, &TractionMeanPoint::std,
     "rim traction σ_r^c: standard deviation (n − 1) over the realizations, 0 for one", run::CsvForm::value, "_std"},
    {"realizations", run::units::one, &TractionMeanPoint::realizations}};
/// The rows of traction_mean.csv from the statistics of `realizations` runs.
std::vector<TractionMeanPoint> traction_mean_rows(const TractionStats& s, int realizations);
struct EnsembleResult {
    std::vector<CavityResult> runs;   ///< by realization index
    TractionStats traction;
    std::vector<RegionSample> regions_mean;  ///< region observables averaged over realizations
    double wall_time_s = 0;
};

/// Runs realizations 0 … n−1 in parallel (`threads` OpenMP threads, one realization
/// per thread).  Bit-identical for any thread count.  `control` serves every realization (its
/// callbacks get the realization).
EnsembleResult run_cavity_ensemble(const CavityConfig& config, int realizations, int threads,
                                   const RunControl& control = {});

TractionStats traction_stats(const std::vector<CavityResult>& runs);

}  // namespace brittle::lattice
