#pragma once
/// \file Biaxial.hpp
/// The biaxial virtual test of §3.3.2 (Figs. 3.28, 3.29): a specimen stretched
/// longitudinally (ε_y) with lateral contraction ε_x = −r_c ε_y, stopped at the first
/// link that reaches ε_cr.  The states (p_f, τ_f) of first rupture over a range of r_c
/// give the initial damage surface; its straight-line fit τ_f = τ0 + m0 p_f gives the
/// zero-pressure shear strength τ0 and the pressure–shear coefficient m0 that the
/// continuum model (§4.1) takes.  The first rupture is an equilibrium property, so each
/// state is found quasi-statically (FIRE relaxation, QuasiStatic.hpp; T8).
/// Equations: docs/equations/lattice_tension.md; keys: docs/scenes/lattice_tension.md.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "brittle/common/Stats.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/QuasiStatic.hpp"
#include "brittle/lattice/RunProgress.hpp"
#include "brittle/lattice/run/RunControl.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

/// Pressure measure of the locus: the plane-strain 3D mean stress of the continuum
/// model (4.4c), p = −(1+ν0)(σx+σy)/3, or the 2D mean p′ = −(σx+σy)/2 (T9).
enum class PressureMeasure { plane_strain, two_d, count };  ///< count: the number of measures (scene choice table)

struct BiaxialConfig {
    LatticeParams lattice;                ///< book: 101 × 117, k̄ 50, α 0.01, β 0.6, ε_cr 0.1 %
    std::vector<double> ratios = {0.6, 0.8, 1.0, 1.25, 1.5, 2.0, 2.5};  ///< r_c = −ε_x/ε_y [-]
    double predamage = 0.0;               ///< fraction of links broken beforehand [-] (book: 0 and 0.3)
    PressureMeasure pressure = PressureMeasure::plane_strain;
    double first_strain_over_eps_cr = 0.2;  ///< first trial ε_y / ε_cr [-]
    double tolerance = 1e-4;              ///< |max link strain/ε_cr − 1| at the located state [-]
    int max_evaluations = 40;             ///< equilibrium solves per point before giving up
    FireOptions fire;
    std::uint64_t seed = 1;
    int realizations = 1;                 ///< specimens per ratio
    int threads = 1;                      ///< OpenMP threads over (ratio, realization) pairs

    ReducedConstants constants() const { return ReducedConstants::make(lattice.k_mean); }
    void validate(const Scene* scene = nullptr) const;
};

/// Reads experiment/[lattice]/[biaxial]/[quasi_static] keys; the caller calls scene.finish().
BiaxialConfig read_biaxial_config(Scene& scene);
/// A few-seconds variant (`--quick`): 21 × 25 particles.
BiaxialConfig quick_biaxial(BiaxialConfig c);

/// One state of first rupture (one row of locus.csv).
struct BiaxialPoint {
    double ratio = 0;                     ///< r_c
    std::uint64_t realization = 0;
    double eps_y = 0, eps_x = 0;          ///< applied strains at first rupture [-]
    double sigma_x_over_K0 = 0, sigma_y_over_K0 = 0, sigma_xy_over_K0 = 0;  ///< virial (T1), tension positive
    double p_over_K0 = 0;                 ///< pressure of the chosen measure, compressive positive
    double p2d_over_K0 = 0;               ///< −(σx+σy)/2 / K0
    double tau_over_K0 = 0;               ///< (σy − σx)/2 / K0
    double damage = 0;                    ///< n/N of the specimen (pre-damage) [-]
    std::int64_t link = -1;               ///< the link that reaches ε_cr first
    double link_angle_deg = 0;            ///< its angle to the x axis, at rest [deg]
    int evaluations = 0;                  ///< equilibrium solves
    std::int64_t iterations = 0;          ///< FIRE iterations in all
    double wall_time_s = 0;
    std::uint64_t index = 0;              ///< its place k in the ratio-major order of the test
};
/// The columns of locus.csv.
inline constexpr run::Column<BiaxialPoint> kBiaxialLocusColumns[] = {
    {"ratio", run::units::one, &BiaxialPoint::ratio, "r_c = −ε_x/ε_y"},
    {"realization", run::units::one, &BiaxialPoint::realization, "specimen index (its disorder seeded by (seed, index))"},
    {"eps_y", run::units::one, &BiaxialPoint::eps_y, "applied longitudinal strain at first rupture"},
    {"eps_x", run::units::one, &BiaxialPoint::eps_x, "applied lateral strain at first rupture"},
    {"sigma_x", run::units::K0, &BiaxialPoint::sigma_x_over_K0, "virial stress (T1) at first rupture, tension positive"},
    {"sigma_y", run::units::K0, &BiaxialPoint::sigma_y_over_K0, "virial stress (T1) at first rupture, tension positive"},
    {"sigma_xy", run::units::K0, &BiaxialPoint::sigma_xy_over_K0, "virial stress (T1) at first rupture"},
    {"p", run::units::K0, &BiaxialPoint::p_over_K0, "pressure of the measure biaxial.pressure, compressive positive"},
    {"p2d", run::units::K0, &BiaxialPoint::p2d_over_K0, "2D pressure −(σx+σy)/2"},
    {"tau", run::units::K0, &BiaxialPoint::tau_over_K0, "shear stress (σy − σx)/2"},
    {"damage", run::units::n_over_N, &BiaxialPoint::damage, "broken over material links of the specimen (pre-damage)"},
    {"link", run::units::one, &BiaxialPoint::link, "index of the link that reaches ε_cr first"},
    {"link_angle", run::units::deg, &BiaxialPoint::link_angle_deg, "its angle to the x axis, at rest"},
    {"evaluations", run::units::one, &BiaxialPoint::evaluations, "equilibrium solves"},
    {"fire_iterations", run::units::one, &BiaxialPoint::iterations, "FIRE iterations in all"},
    {"wall_time", run::units::seconds, &BiaxialPoint::wall_time_s, "wall time of the point's search"}};
/// What a checkpoint holds of each finished point (its section `points`): its index k, then
/// the locus columns in the order below.
inline constexpr run::Column<BiaxialPoint> kBiaxialPointKept[] = {
    {"index", run::units::one, &BiaxialPoint::index, "the point's place k in the ratio-major order"}};
inline constexpr std::string_view kBiaxialPointStored[] = {
    "index",           "realization",     "link",           "evaluations",     "fire_iterations", "ratio",
    "eps_y",           "eps_x",           "sigma_x_over_K0", "sigma_y_over_K0", "sigma_xy_over_K0", "p_over_K0",
    "p2d_over_K0",     "tau_over_K0",     "damage_n_over_N", "link_angle_deg",  "wall_time_s"};
/// locus.csv and the checkpoint's points, from one declaration.
inline constexpr run::Table<BiaxialPoint> kBiaxialPointTable{kBiaxialLocusColumns, kBiaxialPointStored, {}, kBiaxialPointKept};

/// The first-rupture state of one specimen at one ratio.  Throws ValidityError
/// ("lattice.biaxial") when no link stretches under this ratio (it is all compression)
/// and NumericalError when the search does not converge.
BiaxialPoint run_biaxial_point(const BiaxialConfig& c, double ratio, std::uint64_t realization);
/// Every (ratio, realization), in parallel; order: ratio-major.  Bit-identical for any thread count.
/// Checkpoints (control.checkpoint_for(0), docs/scenes/lattice_checkpoint.md) hold the finished
/// points, and a resume runs only the others; after a stop request the points under way finish
/// and only the finished points are returned (still ratio-major).
std::vector<BiaxialPoint> run_biaxial(const BiaxialConfig& c, const RunControl& control = {});
/// The configuration hash (schema hash version 2) of every scene key that changes the
/// results (SceneKeys.cpp): a checkpoint is only resumed by the configuration that wrote it.
std::uint64_t biaxial_config_hash(const BiaxialConfig& c);

/// Least-squares straight line y = a + b x with standard errors (T10); throws Error for
/// fewer than two points or all x equal.
using LineFit = stats::LineFit;
using stats::fit_line;
/// τ_f = τ0 + m0 p_f over the points.
LineFit fit_failure_line(const std::vector<BiaxialPoint>& points);

/// Breaks a fraction `f` of the material links of `g` at random (Bernoulli per link,
/// stream (seed, realization, link)); returns the count broken.
std::size_t predamage_links(Geometry& g, double f, std::uint64_t seed, std::uint64_t realization);

}  // namespace brittle::lattice
