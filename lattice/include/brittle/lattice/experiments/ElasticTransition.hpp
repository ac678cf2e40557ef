#pragma once
/// \file ElasticTransition.hpp
/// Appendix D: the short-time → long-time elastic transition of the natural tension
/// set-up.  Only the end rows are driven (3.4, Fig. 3.20a); the specimen-average
/// virial stress σ_y (2.10) divided by the strain rate grows with slope E_st^(ε) at
/// first and E_lt^(ε) after t ≈ 2π l_c/C_L (D2); the apparent Poisson ratio
/// ν^(ε) = −ε_x/ε_y follows the same transition (Fig. D1).  Elastic (no breaking) by
/// default: the curve of Fig. D1 is the one shared by all rates that stay elastic.
#include <cstdint>
#include <string>
#include <vector>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/Tension.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

/// The lattice of this study: 41 × 121 particles (the book does not print its size; (D2)
/// says the transition time does not depend on it), ideal (α_l = β_l = 1), no breaking.
LatticeParams elastic_transition_lattice_defaults();

struct ElasticTransitionConfig {
    LatticeParams lattice = elastic_transition_lattice_defaults();  ///< 41 × 121, α_l = 1 (ideal), β_l = 1, no breaking
    double rate = 1e-4;           ///< ε̇* [1/reduced time] (driven rows at ±ε̇* L/2)
    double nu_grip = 1.0 / 3.0;   ///< lateral velocity of the driven rows −ν ε̇ x (3.3a) [-]
    int grip_rows = 1;            ///< rows driven at each end
    double dt = 0.005;            ///< time step [reduced time]
    double t_end_over_t0 = 12.0;  ///< run length in units of t0 = 2π l_c/C_L (D2)
    int sample_every = 4;         ///< steps between samples
    double short_fit_over_t0 = 0.5;  ///< E_st: slope of σ_y/ε̇ over t ∈ (0, this · t0]
    double long_fit_from_over_t0 = 4.0; ///< E_lt and ν_lt: fit over t ≥ this · t0
    std::uint64_t seed = 1;
    std::uint64_t realization = 0;
    int threads = 1;
};

struct ElasticTransitionSample {
    double time = 0, t_over_t0 = 0, eps_y = 0, eps_x = 0;
    double sigma_y = 0, sigma_x = 0;   ///< virial, tension positive [force/length]
    double sigma_y_over_rate = 0;      ///< σ_y / ε̇, whose slope against t is the modulus [force/length · time]
    double nu = 0;                     ///< −ε_x/ε_y [-]
};
/// The unit of σ_y / ε̇.
inline constexpr run::Unit kStressTime{"reduced stress · reduced time", ""};
/// The columns of history.csv and of the checkpoint's `history` section, which leaves out
/// the two the run computes from the others (t / t0, σ_y / ε̇).
inline constexpr run::Column<ElasticTransitionSample> kElasticTransitionHistoryColumns[] = {
    {"time", run::units::reduced_time, &ElasticTransitionSample::time},
    {"t_over_t0", run::units::one, &ElasticTransitionSample::t_over_t0, "time over t0 = 2π l_c / C_L (D2)"},
    {"eps_y", run::units::one, &ElasticTransitionSample::eps_y, "strain along the load: change of the grips' distance / L0"},
    {"eps_x", run::units::one, &ElasticTransitionSample::eps_x, "lateral strain: change of the edge columns' distance / W0"},
    {"sigma_y", run::units::reduced_stress, &ElasticTransitionSample::sigma_y, "virial stress along the load, tension +"},
    {"sigma_x", run::units::reduced_stress, &ElasticTransitionSample::sigma_x, "lateral virial stress, tension +"},
    {"sigma_y_over_rate", kStressTime, &ElasticTransitionSample::sigma_y_over_rate, "sigma_y over the strain rate transition.rate"},
    {"nu", run::units::one, &ElasticTransitionSample::nu, "-eps_x / eps_y (0 while eps_y <= 0)"}};
inline constexpr std::string_view kElasticTransitionDerived[] = {"t_over_t0", "sigma_y_over_rate"};
inline constexpr run::Table<ElasticTransitionSample> kElasticTransitionHistoryTable{kElasticTransitionHistoryColumns, {},
                                                                                  kElasticTransitionDerived};

struct ElasticTransitionResult {
    std::vector<ElasticTransitionSample> history;
    double t0 = 0;            ///< 2π l_c/C_L (D2) [reduced time]
    double E_st = 0, E_lt = 0;///< slopes of σ_y/ε̇ against t: short- and long-time [force/length]
    double nu_lt = 0;         ///< mean ν over the long-time window [-]
    double t_transition = 0;  ///< first time the running tangent falls below (E_st + E_lt)/2
    double C11 = 0, E_born = 0, nu_born = 0;   ///< ideal-lattice values (A3a, A9)
    double wall_time_s = 0;
    std::int64_t steps = 0;
    std::size_t particles = 0;
    double work_in = 0;       ///< work done by the driven rows at the end (Engine energies) [reduced]
    /// finished, or a resumable() one (a checkpoint was written and nothing fitted: the run
    /// continues with --resume)
    run::StopReason stop_reason = run::StopReason::finished;
    std::int64_t resumed_from_step = -1; ///< step of the checkpoint it continued (-1: a fresh run)
};

ElasticTransitionConfig read_elastic_transition_config(Scene& scene);
/// The configuration hash (schema hash version 2) of every scene key that changes the
/// results (SceneKeys.cpp): a checkpoint is only resumed by the configuration that wrote it.
std::uint64_t elastic_transition_config_hash(const ElasticTransitionConfig& c);
/// Runs the test.  Checkpoints (docs/scenes/lattice_checkpoint.md) through
/// control's checkpoint policy at the sample points: the engine state, the driven rows' work-rate
/// accumulator and the history so far; control.stop_requested is polled there.
ElasticTransitionResult run_elastic_transition(const ElasticTransitionConfig& c, const RunControl& control = {});
/// Least-squares slope of y against x over the samples with x in [a, b].
double fit_slope(const std::vector<double>& x, const std::vector<double>& y, double a, double b);

}  // namespace brittle::lattice
