// The LJ planar impact (§3.2) on the Engine + md::PairTerm (docs/equations/md_experiments.md M1–M9).
#include "brittle/lattice/experiments/PlateImpact.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>

#include "brittle/common/Error.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Output.hpp"
#include "brittle/lattice/experiments/MdTools.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Units.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {
namespace {

/// Initial clearance between flyer and target beyond the pair cutoff [r0] (no force at t = 0).
constexpr double kPlateClearance = 0.05;
/// Initial nearest-neighbour bonds for the damage profile: pairs closer than this [r0].
constexpr double kNeighbourShell = 1.2;
/// Shock arrival at a gauge: −σ_y first reaches this fraction of that gauge's compressive peak.
constexpr double kArrivalFraction = 0.5;
/// A row counts as a spall plane when at least this fraction of its initial bonds is lost [-].
constexpr double kSpallLoss = 0.25;
/// The planar-impact p_m = (1+ν)² σ_y / 3 with the triangular lattice's ν^(ε) = 1/3 (§3.2).
constexpr double kPlaneStrainNu = 1.0 / 3.0;
/// Quick variant: a flyer 21 × 13 onto a target 21 × 33.
constexpr int kQuickFlyerNx = 21, kQuickFlyerNy = 13, kQuickTargetNx = 21, kQuickTargetNy = 33;


}  // namespace

void describe(schema::Visitor& v, PlateImpactConfig& c) {
    v.integer("flyer.nx", c.flyer_nx, {2, 100000}, "-", "flyer atoms across");
    v.integer("flyer.ny", c.flyer_ny, {2, 100000}, "-", "flyer rows");
    v.integer("target.nx", c.target_nx, {2, 100000}, "-", "target atoms across");
    v.integer("target.ny", c.target_ny, {3, 100000}, "-", "target rows");
    v.number("flyer.v_m_s", c.v_m_s, Range::positive(), "m/s", "impact velocity");
    v.integer("target.support_atoms", c.support_atoms, {0, 1000}, "-", "atoms held in y at each far corner of the target");
    v.numbers("gauges.depths", c.gauge_depths, Range::open(0.0, 1.0), "target thickness",
              "P1-P5: depth / target thickness from the impact face");
    v.number("gauges.radius", c.gauge_radius, Range::positive(), "r0", "gauge circle");
    v.number("impact.t_end_over_transit", c.t_end_over_transit, Range::positive(), "h_target/C_L", "run length");
    v.integer("output.samples", c.samples, {2, 10000000}, "-", "stress rows");
}

std::uint64_t plate_config_hash(const PlateImpactConfig& c) {
    PlateImpactConfig copy = c;
    schema::Hasher h;
    h.add("experiment", "plate_impact");
    describe_lj_test_md(h, copy.md, copy.bond_cutoff);
    describe(h, copy);
    return h.value();
}

PlateImpactConfig read_plate_impact_config(Scene& s) {
    PlateImpactConfig c;
    c.md = read_lj_test_md(s, c.md, c.bond_cutoff);
    if (!c.md.tungsten()) throw s.error("md.units", "\"tungsten\" (the planar impact is posed in SI, §3.2)");
    schema::read(s, c);
    if (2 * c.support_atoms > c.target_nx) throw s.error("target.support_atoms", "at most target.nx / 2 atoms per corner");
    if (c.gauge_depths.size() != 5) throw s.error("gauges.depths", "five depths (P1–P5)");
    return c;
}

PlateImpactConfig quick_plate_impact(PlateImpactConfig c) {
    c.flyer_nx = kQuickFlyerNx;
    c.flyer_ny = kQuickFlyerNy;
    c.target_nx = kQuickTargetNx;
    c.target_ny = kQuickTargetNy;
    c.gauge_radius = std::min(c.gauge_radius, 2.0);
    return c;
}

PlateImpactResult run_plate_impact(const PlateImpactConfig& c, const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    PlateImpactResult r;
    Geometry g;
    // target rows 0 … ny_t − 1 from y = 0 up; flyer below it, centred, moving +y
    const std::size_t t0i = append_block(g, c.target_nx, c.target_ny, 0.0, 0.0);
    const double flyer_top = -(c.md.cutoff + kPlateClearance);
    double fx0 = 0.5 * ((c.target_nx - 1) - (c.flyer_nx - 1));
    // continue the stacking: the flyer's top row is offset by r0/2 from the target's row 0
    if ((c.flyer_ny - 1) % 2 == 0) fx0 += 0.5;
    const std::size_t f0 = append_block(g, c.flyer_nx, c.flyer_ny, fx0, flyer_top - (c.flyer_ny - 1) * kLjRow);
    const std::size_t nt = f0 - t0i, n = g.size();
    Engine e(g, md::md_params(), c.md.dt, c.threads);
    auto pair = set_up_md(e, g, c.md);
    r.v = md::kTungsten.velocity_reduced(c.v_m_s);
    for (std::size_t i = f0; i < n; ++i) e.mutable_vy()[i] = r.v;
    // supports: the outermost atoms of the target's far (top) row held in y (Fig. 3.10)
    std::vector<std::int32_t> sup;
    std::vector<double> sy0;
    const std::size_t top = static_cast<std::size_t>(c.target_ny - 1) * c.target_nx;
    for (int k = 0; k < c.support_atoms; ++k) {
        sup.push_back(static_cast<std::int32_t>(top + k));
        sup.push_back(static_cast<std::int32_t>(top + c.target_nx - 1 - k));
    }
    for (auto i : sup) sy0.push_back(g.y[i]);
    SupportDriver drive(sup, sy0);
    r.flyer_thickness = (c.flyer_ny - 1) * kLjRow;
    r.target_thickness = (c.target_ny - 1) * kLjRow;
    const double xc = 0.5 * (c.target_nx - 1) + 0.25;
    std::vector<double> gx, gy;
    for (double d : c.gauge_depths) {
        gx.push_back(xc);
        gy.push_back(d * r.target_thickness);
        r.gauge_depth.push_back(d * r.target_thickness);
    }
    const StressGauges gauges(e, gx, gy, c.gauge_radius);
    // initial nearest-neighbour bonds of the target (damage profile, spall plane)
    std::vector<std::pair<std::int32_t, std::int32_t>> bonds;
    pair->visit_pairs(e, [&](const PairView& p) {
        if (p.r < kNeighbourShell && static_cast<std::size_t>(p.i) < nt && static_cast<std::size_t>(p.j) < nt) bonds.emplace_back(p.i, p.j);
    });
    const double t_end = c.t_end_over_transit * (r.target_thickness + r.flyer_thickness) / kLjCL;
    const std::int64_t nsteps = static_cast<std::int64_t>(std::ceil(t_end / c.md.dt));
    const std::int64_t every = std::max<std::int64_t>(1, nsteps / c.samples);
    std::vector<PlateSample> samples;
    auto sample = [&]() {
        const auto s = gauges.measure(e, *pair);
        PlateSample p{e.time(), {}};
        for (int k = 0; k < 5; ++k) p.sigma_y.push_back(s[k].yy);
        samples.push_back(std::move(p));
    };
    // the loop (run/StepLoop.hpp); a checkpoint holds the σ_y samples (column by column, as
    // the section "plate"), the pair list and the integrator; the supports, gauges and bonds
    // above are of the initial state
    constexpr std::uint64_t kRealization = 0;  // one specimen per run
    run::StepLoop loop("plate_impact", kRealization, control, [&] { return plate_config_hash(c); });
    keep_md_run(loop, e, *pair);
    loop.keep(
        "plate", [&] { return run::save_columns<PlateSample>(kPlateSampleColumns, samples, gauges.size()); },
        [&](std::string_view bytes, const std::string& what) {
            samples = run::load_columns<PlateSample>(kPlateSampleColumns, bytes, what + " [plate]", gauges.size());
        });
    loop.meta([&] { return nlohmann::json{{"time", e.time()}, {"particles", e.size()}}; });
    loop.advance([&] { e.step(&drive); }, [&] { return e.step_count(); }, nsteps)
        .on_start([&] {
            publish_snapshot(control, e);
            sample();
        })
        .observe(run::every_or_last(every, nsteps), sample)
        .observe([&](std::int64_t k) { return k == nsteps / 2; }, [&] { publish_snapshot(control, e); })
        .poll_when(run::every(every));  // at the sample points: the last work of the step, resume at k + 1
    const run::Outcome outcome = loop.run();
    r.stop_reason = outcome.reason;
    r.resumed_from_step = outcome.resumed_from;
    r.steps = e.step_count();
    r.atoms = n;
    if (outcome.stopped()) {  // no outputs: the run continues from the checkpoint
        r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        return r;
    }
    // the first compressive pulse at each gauge: from the first interaction (the faces enter the
    // cutoff, t_c; the attraction then pulls them together) until the first reflection can
    // arrive — from the target's free surface or the flyer's rear, at C_L (M8)
    const double t_contact = kPlateClearance / r.v;
    std::vector<double> window(5);
    for (int k = 0; k < 5; ++k)
        window[k] = t_contact + std::min(2.0 * r.target_thickness - r.gauge_depth[k], 2.0 * r.flyer_thickness + r.gauge_depth[k]) / kLjCL;
    r.peak_sigma_y.assign(5, 0.0);
    for (int k = 0; k < 5; ++k)
        for (std::size_t q = 0; q < samples.size() && samples[q].time <= window[k]; ++q)
            r.peak_sigma_y[k] = std::max(r.peak_sigma_y[k], -samples[q].sigma_y[k]);
    r.arrival.assign(5, -1.0);
    for (int k = 0; k < 5; ++k)
        for (std::size_t q = 0; q < samples.size() && samples[q].time <= window[k]; ++q)
            if (-samples[q].sigma_y[k] >= kArrivalFraction * r.peak_sigma_y[k]) {
                r.arrival[k] = samples[q].time;
                break;
            }
    if (r.arrival[0] >= 0 && r.arrival[4] > r.arrival[0])
        r.shock_velocity = (r.gauge_depth[4] - r.gauge_depth[0]) / (r.arrival[4] - r.arrival[0]);
    // bond loss per target row; the spall plane is the row with the largest loss
    std::vector<double> row_b(c.target_ny, 0.0), row_l(c.target_ny, 0.0);
    std::vector<std::uint8_t> held(n, 0);
    for (auto i : sup) held[i] = 1;
    for (const auto& [i, j] : bonds) {
        if (held[i] || held[j]) continue;  // the supports tear their neighbours locally
        const int row = static_cast<int>(std::min(i, j)) / c.target_nx;
        row_b[row] += 1.0;
        if (std::hypot(e.x()[j] - e.x()[i], e.y()[j] - e.y()[i]) > c.bond_cutoff) row_l[row] += 1.0;
    }
    int best = -1;
    for (int q = 0; q < c.target_ny; ++q)
        if (row_b[q] > 0 && (best < 0 || row_l[q] / row_b[q] > row_l[best] / row_b[best])) best = q;
    if (best >= 0 && row_l[best] >= kSpallLoss * row_b[best]) {
        r.spall_depth = (c.target_ny - 1 - best) * kLjRow + 0.5 * kLjRow;  // bond between rows best and best+1
        r.spall_damage = row_l[best] / row_b[best];
    }
    publish_snapshot(control, e);  // the final state
    if (control.on_table) {
        const md::MdPreset& W = md::kTungsten;
        std::vector<PlateStressRow> stress;
        for (const PlateSample& p : samples) {
            PlateStressRow row{p.time, W.time_s(p.time) * 1e12, {}};
            for (double s : p.sigma_y) row.sigma_y_GPa.push_back(W.stress_Pa(s) * 1e-9);
            stress.push_back(std::move(row));
        }
        control.on_table(0, "stress", run::csv_rows<PlateStressRow>(kPlateStressColumns, stress));
        std::vector<PlateDamageRow> damage;
        for (int q = c.target_ny - 1; q >= 0; --q)
            if (row_b[q] > 0) damage.push_back({(c.target_ny - 1 - q) * kLjRow + 0.5 * kLjRow, row_l[q] / row_b[q]});
        control.on_table(0, "damage_profile", run::csv_rows<PlateDamageRow>(kPlateDamageColumns, damage));
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

nlohmann::json plate_summary_json(const PlateImpactConfig& c, const PlateImpactResult& r) {
    const md::MdPreset& W = md::kTungsten;
    std::vector<double> peak_GPa;
    for (double s : r.peak_sigma_y) peak_GPa.push_back(W.stress_Pa(s) * 1e-9);
    const double pm = (1.0 + kPlaneStrainNu) * (1.0 + kPlaneStrainNu) * peak_GPa.front() / 3.0;
    return {{"experiment", "plate_impact"},
            {"flyer", {c.flyer_nx, c.flyer_ny}},
            {"target", {c.target_nx, c.target_ny}},
            {"atoms", r.atoms},
            {"v_m_s", c.v_m_s},
            {"v_reduced", r.v},
            {"v_over_CL", r.v / kLjCL},
            {"cutoff", c.md.cutoff},
            {"dt", c.md.dt},
            {"md", md::md_config_json(c.md)},
            {"steps", r.steps},
            {"flyer_thickness", r.flyer_thickness},
            {"target_thickness", r.target_thickness},
            {"gauge_depth", r.gauge_depth},
            {"peak_sigma_y_GPa", peak_GPa},
            {"p_m_GPa", pm},
            {"arrival", r.arrival},
            {"shock_velocity", r.shock_velocity},
            {"shock_velocity_m_s", W.velocity_m_s(r.shock_velocity)},
            {"spall_depth_from_free_surface", r.spall_depth},
            {"spall_bond_loss", r.spall_damage},
            {"C_L_m_s", W.velocity_m_s(kLjCL)}};
}

}  // namespace brittle::lattice
