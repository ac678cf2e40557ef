// §3.2 particle-dynamics "concrete" plate impact (Figs. 3.16–3.17);
// docs/equations/md_experiments.md P1–P4.
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/experiments/ConcreteImpact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

#include <boost/pending/disjoint_sets.hpp>
#include <fmt/format.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/run/StepLoop.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/QuasiStatic.hpp"
#include "brittle/lattice/Tension.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {
namespace {

/// Row spacing of the triangular lattice √3/2 λ̄ [l_c] (§2.2).
constexpr double kRowSpacing = 0.5 * kSqrt3;
/// Book plates of §3.2: 81 particles across, flyer 79 rows, target 157 rows.
constexpr int kBookNx = 81, kBookFlyerRows = 79, kBookTargetRows = 157;
/// Book lattice of the concrete plates (§3.2): α_l = 0.2, β_l = 0.6, ε_cr = 0.1 %.
constexpr double kBookAlpha = 0.2, kBookBeta = 0.6, kBookEpsCr = 0.001;
/// Quick variant: 21 across, 19 + 39 rows (the book's flyer/target mass ratio 1:2 kept).
constexpr int kQuickNx = 21, kQuickFlyerRows = 19, kQuickTargetRows = 39;
/// RandomStream entity of the aggregate discs: the node streams use 0 … N−1 and the
/// link streams 2^31 + l (Geometry.cpp, N < 2^29); this one is the last 32-bit id.
constexpr std::uint64_t kAggregateStream = 0xFFFFFFFFu;
/// Most aggregate discs drawn before giving up on the area fraction.
constexpr int kMaxDiscs = 1000000;
/// Rows on each side of the interface searched for the closest flyer–target pair [-]
/// (node displacements are below λ̄/2, so pairs further apart are farther than λ̄).
constexpr int kInterfaceRows = 3;
/// Cells of the engine's periodic cell list across the period (PB4) [-].
constexpr double kPeriodicCellsAcross = 3.0;
/// Share of the target's broken links that the "damaged band" must hold [-].
constexpr double kBandShare = 0.8;

/// Lateral mirror planes: the outermost particle of each row keeps its initial x.
class RollerDriver final : public Driver {
public:
    RollerDriver(std::vector<std::int32_t> idx, std::vector<double> x0) : idx_(std::move(idx)), x0_(std::move(x0)) {}
    void apply(Engine& e, double /*t*/) override {
        for (std::size_t m = 0; m < idx_.size(); ++m) {
            e.mutable_x()[idx_[m]] = x0_[m];
            e.mutable_vx()[idx_[m]] = 0.0;
        }
    }

private:
    std::vector<std::int32_t> idx_;
    std::vector<double> x0_;
};

// ---- checkpoints (docs/scenes/lattice_checkpoint.md) --------------------------------------
/// The history so far, field by field (the loop position is the engine's step count).
/// Whether the target still holds together from its free surface (row 0) to its impact
/// face (row ny_t − 1) through intact links, and the share of its particles joined to the
/// free surface (docs/equations/md_experiments.md P5: a spall crack transects the target
/// and leaves a scab of about h_f; a crushed target falls apart everywhere).
struct TargetSeparation {
    bool transected = false;   ///< no intact-link path from the free surface to the impact face
    double scab_fraction = 0;  ///< target particles joined to the free-surface row / all target particles
};

TargetSeparation target_separation(const Engine& e, int nx, int ny_target) {
    const std::size_t nt = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny_target);
    boost::disjoint_sets_with_storage<> parts(nt);
    for (std::size_t l = 0; l < e.links(); ++l) {
        const auto i = static_cast<std::size_t>(e.link_i(l)), j = static_cast<std::size_t>(e.link_j(l));
        if (i < nt && j < nt && e.link_state(l) == LinkState::intact) parts.union_set(i, j);
    }
    std::vector<char> joined_to_surface(nt, 0);  // by component representative
    for (std::size_t i = 0; i < static_cast<std::size_t>(nx); ++i) joined_to_surface[parts.find_set(i)] = 1;
    TargetSeparation t;
    t.transected = true;
    for (std::size_t i = nt - static_cast<std::size_t>(nx); i < nt; ++i)
        if (joined_to_surface[parts.find_set(i)]) t.transected = false;
    std::size_t scab = 0;
    for (std::size_t i = 0; i < nt; ++i) scab += joined_to_surface[parts.find_set(i)] != 0;
    t.scab_fraction = static_cast<double>(scab) / static_cast<double>(nt);
    return t;
}

}  // namespace

std::uint64_t concrete_config_hash(const ConcreteImpactConfig& c) { return experiment_config_hash("concrete_impact", c); }

LatticeParams concrete_lattice_defaults() {
    LatticeParams p;
    p.nx = kBookNx;
    p.ny = kBookFlyerRows + kBookTargetRows;
    p.alpha_l = kBookAlpha;
    p.beta_l = kBookBeta;
    p.eps_cr = kBookEpsCr;
    p.compression = CompressionKind::hooke;  // §3.2: "completely linear"
    return p;
}

ConcreteImpactConfig read_concrete_impact_config(Scene& s) {
    ConcreteImpactConfig c;  // the book's plates (§3.2)
    schema::read(s, c);      // the keys: SceneKeys.cpp
    // Two defaults follow other keys; each is read again with its default, so that the
    // resolved scene records the value used.  The rows are flyer + target: a resolved
    // scene (read again by --resume) records that sum as lattice.ny, any other value is an error.
    const int rows = c.ny_flyer + c.ny_target;
    if (s.has("lattice.ny") && c.lattice.ny != rows)
        throw s.error("lattice.ny", fmt::format("no value, or impact.flyer_rows + impact.target_rows = {}", rows));
    c.lattice.ny = static_cast<int>(s.integer("lattice.ny", rows, 3, std::numeric_limits<std::int64_t>::max()));
    if (c.aggregate_r_max < c.aggregate_r_min) throw s.error("aggregates.r_max", "a radius >= aggregates.r_min");
    // lateral boundary (docs/scenes/lattice_periodic.md): periodic as the book, or mirror planes (P3)
    c.rollers = s.boolean("impact.rollers", !c.lattice.periodic_x);
    if (c.lattice.periodic_x && c.rollers) throw s.error("impact.rollers", "false (or no value) when lattice.periodic_x = true");
    if (c.lattice.periodic_x) {
        // PB4: ≥ kMinPeriodicColumns columns and a period of ≥ 3 contact cut-offs (λ̄ + skin)
        const int need = std::max(kMinPeriodicColumns,
                                  static_cast<int>(std::ceil(kPeriodicCellsAcross * (kMeanLinkLength + c.lattice.contact_skin))));
        if (c.lattice.nx < need)
            throw s.error(s.has("lattice.nx") ? "lattice.nx" : "lattice.periodic_x",
                          fmt::format("at least {} columns for a periodic lattice (lattice.periodic_x = true)", need));
    }
    return c;
}

ConcreteImpactConfig quick_concrete(ConcreteImpactConfig c) {
    c.lattice.nx = kQuickNx;
    c.ny_flyer = kQuickFlyerRows;
    c.ny_target = kQuickTargetRows;
    c.lattice.ny = c.ny_flyer + c.ny_target;
    c.aggregate_r_min = std::min(c.aggregate_r_min, 2.0);
    c.aggregate_r_max = std::min(c.aggregate_r_max, 4.0);
    return c;
}

ConcreteGeometry make_concrete_geometry(const ConcreteImpactConfig& c, std::uint64_t realization) {
    ConcreteGeometry cg;
    Geometry g = make_disordered_lattice(c.lattice, c.seed, realization);
    const int nx = g.nx;
    const std::size_t n = g.size();
    cg.in_flyer.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) cg.in_flyer[i] = static_cast<int>(i) / nx >= c.ny_target;
    // cut every link and initial contact across the interface (P1), then open the gap
    Geometry h = g;
    h.link_i.clear(), h.link_j.clear(), h.link_r0.clear(), h.link_k.clear(), h.link_state.clear();
    for (std::size_t l = 0; l < g.links(); ++l) {
        if (cg.in_flyer[g.link_i[l]] != cg.in_flyer[g.link_j[l]]) continue;
        h.link_i.push_back(g.link_i[l]);
        h.link_j.push_back(g.link_j[l]);
        h.link_r0.push_back(g.link_r0[l]);
        h.link_k.push_back(g.link_k[l]);
        h.link_state.push_back(g.link_state[l]);
    }
    // the flyer moves up until its closest pair with the target sits `gap` beyond the
    // contact distance λ̄ (a disordered face would otherwise start in overlap and fire a
    // spurious pulse): search the rows next to the interface
    double dmin = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < n; ++i) {
        const int ri = static_cast<int>(i) / nx;
        if (ri < c.ny_target - kInterfaceRows || ri >= c.ny_target) continue;
        for (std::size_t j = static_cast<std::size_t>(c.ny_target) * nx; j < n; ++j) {
            if (static_cast<int>(j) / nx >= c.ny_target + kInterfaceRows) break;
            const double dx = g.period_x > 0.0 ? g.x[j] - g.x[i] - g.period_x * std::nearbyint((g.x[j] - g.x[i]) / g.period_x)
                                               : g.x[j] - g.x[i];  // minimum image (PB2)
            dmin = std::min(dmin, std::hypot(dx, g.y[j] - g.y[i]));
        }
    }
    const double shift = std::max(0.0, kMeanLinkLength - dmin) + c.gap;
    for (std::size_t i = 0; i < n; ++i)
        if (cg.in_flyer[i]) h.y[i] += shift;
    h.ymax += shift;
    // aggregates: overlapping discs (a Boolean model) with uniform centres and radii,
    // drawn until the particle fraction inside reaches the area fraction (P2)
    cg.aggregate.assign(n, 0);
    RandomStream rs(c.seed, realization, kAggregateStream);
    std::size_t inside = 0;
    const std::size_t want = static_cast<std::size_t>(std::ceil(c.aggregate_fraction * static_cast<double>(n)));
    // periodic: centres uniform over one period [0, L) and the discs wrap (minimum image)
    const double L = h.period_x;
    const double cx_lo = L > 0.0 ? 0.0 : h.xmin, cx_hi = L > 0.0 ? L : h.xmax;
    for (int d = 0; d < kMaxDiscs && inside < want; ++d) {
        const double cx = rs.uniform(cx_lo, cx_hi), cy = rs.uniform(h.ymin, h.ymax);
        const double r = rs.uniform(c.aggregate_r_min, c.aggregate_r_max);
        for (std::size_t i = 0; i < n; ++i) {
            if (cg.aggregate[i]) continue;
            const double dx = L > 0.0 ? h.x[i] - cx - L * std::nearbyint((h.x[i] - cx) / L) : h.x[i] - cx, dy = h.y[i] - cy;
            if (dx * dx + dy * dy <= r * r) cg.aggregate[i] = 1, ++inside;
        }
    }
    cg.link_aggregate.assign(h.links(), 0);
    for (std::size_t l = 0; l < h.links(); ++l) {
        if (h.link_state[l] != LinkState::intact) continue;
        if (cg.aggregate[h.link_i[l]] && cg.aggregate[h.link_j[l]]) {
            cg.link_aggregate[l] = 1;
            h.link_k[l] *= c.aggregate_ratio;
        }
    }
    cg.geometry = std::move(h);
    return cg;
}

ConcreteImpactResult run_concrete_impact(const ConcreteImpactConfig& c, const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    ConcreteImpactResult r;
    const ConcreteGeometry cg = make_concrete_geometry(c);
    const Geometry& g = cg.geometry;
    const std::size_t n = g.size();
    const int nx = g.nx;
    // δt from the Gershgorin bound of the highest frequency, ω² ≤ 2 max_i Σ_j k_ij / m (P4)
    std::vector<double> ksum(n, 0.0);
    for (std::size_t l = 0; l < g.links(); ++l) ksum[g.link_i[l]] += g.link_k[l], ksum[g.link_j[l]] += g.link_k[l];
    const double omega = std::sqrt(2.0 * *std::max_element(ksum.begin(), ksum.end()) / kParticleMass);
    r.dt = c.courant / omega;
    Engine e(g, c.lattice, r.dt, c.threads);
    e.set_kernel(control.kernel);
    const ReducedConstants k0 = ReducedConstants::make(c.lattice.k_mean);
    // centre of mass at rest: v_flyer − v_target = −v_P, M_f v_f + M_t v_t = 0
    double mf = 0.0, mt = 0.0;
    for (std::size_t i = 0; i < n; ++i) (cg.in_flyer[i] ? mf : mt) += kParticleMass;
    const double vP = c.v_over_CL * k0.C_L;
    const double vf = -vP * mt / (mf + mt), vt = vP * mf / (mf + mt);
    for (std::size_t i = 0; i < n; ++i) e.mutable_vy()[i] = cg.in_flyer[i] ? vf : vt;
    std::vector<std::int32_t> rollers;
    std::vector<double> rx0;
    if (c.rollers)
        for (std::size_t i = 0; i < n; ++i) {
            const int col = static_cast<int>(i) % nx;
            if (col == 0 || col == nx - 1) rollers.push_back(static_cast<std::int32_t>(i)), rx0.push_back(g.x[i]);
        }
    RollerDriver drive(rollers, rx0);
    r.flyer_thickness = c.ny_flyer * kRowSpacing;
    r.target_thickness = c.ny_target * kRowSpacing;
    const double t_end = c.t_end_over_transit * r.target_thickness / k0.C_L;
    const std::int64_t nsteps = static_cast<std::int64_t>(std::ceil(t_end / r.dt));
    const std::int64_t every = std::max<std::int64_t>(1, nsteps / c.samples);
    std::int64_t material = 0;
    for (std::size_t l = 0; l < e.links(); ++l) material += e.link_state(l) == LinkState::intact;
    auto record = [&]() {
        ConcreteImpactSample s;
        s.time = e.time();
        const Energies en = e.energies();
        s.kinetic = en.kinetic;
        s.potential = en.potential;
        s.broken_energy = en.broken;
        s.broken_links = static_cast<std::int64_t>(e.broken_links().size());
        for (auto l : e.broken_links()) (cg.in_flyer[e.link_i(l)] ? s.broken_flyer : s.broken_target) += 1;
        double pf = 0.0, pt = 0.0;
        for (std::size_t i = 0; i < n; ++i) (cg.in_flyer[i] ? pf : pt) += kParticleMass * e.vy()[i];
        s.momentum_y = pf + pt;
        s.v_flyer = pf / mf;
        s.v_target = pt / mt;
        r.history.push_back(s);
    };
    // the loop (run/StepLoop.hpp); a checkpoint holds the engine and the history (the rollers
    // hold no state; the loop position is e.step_count())
    constexpr std::uint64_t kRealization = 0;  // one specimen per run
    run::StepLoop loop("concrete_impact", kRealization, control, [&] { return concrete_config_hash(c); });
    run::keep_engine(loop, e);
    loop.keep(
        "history", [&] { return run::save_rows<ConcreteImpactSample>(kConcreteHistoryColumns, r.history); },
        [&](std::string_view bytes, const std::string& what) {
            r.history = run::load_rows<ConcreteImpactSample>(kConcreteHistoryColumns, bytes, what + " [history]");
            if (r.history.empty()) throw CheckpointError(what + " [history]: empty");
        });
    loop.meta([&] { return run::lattice_meta(e, c.seed, c.lattice); });
    loop.advance([&] { e.step(&drive); }, [&] { return e.step_count(); }, nsteps)
        .on_start([&] {
            e.compute_forces();
            record();
        })
        .observe(run::every_or_last(every, nsteps), record)
        .poll_when(run::every(every));  // at the sample points
    const run::Outcome outcome = loop.run();
    r.stop_reason = outcome.reason;
    if (outcome.resumed) r.resumed_from_step = outcome.resumed_from;
    r.kinetic0 = r.history.front().kinetic;
    r.steps = e.step_count();
    r.particles = n;
    if (outcome.stopped()) {  // no outputs: the run continues from the checkpoint
        r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        return r;
    }
    r.broken_links = static_cast<std::int64_t>(e.broken_links().size());
    r.damage = material > 0 ? static_cast<double>(r.broken_links) / static_cast<double>(material) : 0.0;
    r.momentum_y = r.history.back().momentum_y;
    r.aggregate_area_fraction =
        static_cast<double>(std::accumulate(cg.aggregate.begin(), cg.aggregate.end(), std::size_t{0})) / static_cast<double>(n);
    std::int64_t matrix_broken = 0;
    for (auto l : e.broken_links()) matrix_broken += cg.link_aggregate[l] == 0;
    r.broken_in_matrix_fraction = r.broken_links > 0 ? static_cast<double>(matrix_broken) / static_cast<double>(r.broken_links) : 0.0;
    // damage profile of the target across its thickness, depth measured from its free surface (y = 0)
    const int nb = c.profile_bins;
    std::vector<double> links_in(nb, 0.0), broken_in(nb, 0.0);
    const double h = r.target_thickness;
    auto bin_of = [&](std::size_t l) {
        const double ym = 0.5 * (g.y[e.link_i(l)] + g.y[e.link_j(l)]) - g.ymin;
        return std::clamp(static_cast<int>(ym / h * nb), 0, nb - 1);
    };
    for (std::size_t l = 0; l < e.links(); ++l) {
        if (cg.in_flyer[e.link_i(l)] || (e.link_state(l) != LinkState::intact && e.link_state(l) != LinkState::broken)) continue;
        links_in[bin_of(l)] += 1.0;
        if (e.link_state(l) == LinkState::broken) broken_in[bin_of(l)] += 1.0;
    }
    double total = 0.0;
    int peak = 0;
    for (int b = 0; b < nb; ++b) {
        r.profile.push_back({(b + 0.5) * h / nb, links_in[b] > 0 ? broken_in[b] / links_in[b] : 0.0});
        total += broken_in[b];
        if (broken_in[b] > broken_in[peak]) peak = b;
    }
    r.peak_bin_depth = r.profile[peak].depth;
    std::vector<double> sorted = broken_in;
    std::sort(sorted.rbegin(), sorted.rend());
    double acc = 0.0;
    int used = 0;
    while (used < nb && total > 0.0 && acc < kBandShare * total) acc += sorted[used++];
    r.damaged_band_fraction = total > 0.0 ? static_cast<double>(used) / nb : 0.0;
    const TargetSeparation sep = target_separation(e, c.lattice.nx, c.ny_target);
    r.transected = sep.transected;
    r.scab_thickness = sep.scab_fraction * r.target_thickness;
    // the final state the outputs show (write_concrete_impact)
    const std::vector<double> dmg = e.particle_damage();
    r.final_particles.reserve(n);
    for (std::size_t i = 0; i < n; ++i) r.final_particles.push_back({e.x()[i], e.y()[i], cg.aggregate[i] != 0, cg.in_flyer[i] != 0, dmg[i]});
    for (auto l : e.broken_links()) {
        const auto a = e.link_i(l), b = e.link_j(l);
        r.broken_segments.push_back({e.x()[a], e.y()[a], e.image_dx(e.x()[b] - e.x()[a]), e.y()[b] - e.y()[a], cg.link_aggregate[l] != 0});
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

void write_concrete_impact(const fs::path& out, const ConcreteImpactResult& r) {
    run::write_rows_csv<ConcreteImpactSample>(out / "history.csv", kConcreteHistoryColumns, r.history);
    run::write_rows_csv<ConcreteProfileBin>(out / "profile.csv", kConcreteProfileColumns, r.profile);
    run::write_rows_csv<ConcreteFinalParticle>(out / "particles.csv", kConcreteParticleColumns, r.final_particles);
    run::write_rows_csv<ConcreteBrokenSegment>(out / "broken_links.csv", kConcreteBrokenLinkColumns, r.broken_segments);
}

nlohmann::json concrete_summary_json(const ConcreteImpactConfig& c, const ConcreteImpactResult& r) {
    return {{"experiment", "concrete_impact"},
            {"nx", c.lattice.nx},
            {"flyer_rows", c.ny_flyer},
            {"target_rows", c.ny_target},
            {"v_over_CL", c.v_over_CL},
            {"aggregate_stiffness_ratio", c.aggregate_ratio},
            {"aggregate_area_fraction", r.aggregate_area_fraction},
            {"rollers", c.rollers},
            {"periodic_x", c.lattice.periodic_x},
            {"dt", r.dt},
            {"steps", r.steps},
            {"particles", r.particles},
            {"broken_links", r.broken_links},
            {"damage", r.damage},
            {"broken_in_matrix_fraction", r.broken_in_matrix_fraction},
            {"momentum_y", r.momentum_y},
            {"kinetic0", r.kinetic0},
            {"flyer_thickness", r.flyer_thickness},
            {"target_thickness", r.target_thickness},
            {"peak_damage_depth", r.peak_bin_depth},
            {"damaged_band_fraction", r.damaged_band_fraction},
            {"transected", r.transected},
            {"scab_thickness", r.scab_thickness}};
}

}  // namespace brittle::lattice
