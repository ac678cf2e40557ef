// Appendix D: short-time → long-time elastic transition in the natural tension set-up
// (docs/equations/md_experiments.md, D1–D3).
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/experiments/ElasticTransition.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Stats.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/run/StepLoop.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/QuasiStatic.hpp"
#include "brittle/lattice/Tension.hpp"

namespace brittle::lattice {
namespace {

/// Default specimen of the Appendix D study here: 41 × 121 particles (the book does not
/// print its size; (D2) says the transition time does not depend on it).
constexpr int kDefaultNx = 41, kDefaultNy = 121;
/// Columns at each lateral edge whose mean x measures the width [-].
constexpr int kEdgeColumns = 2;
/// 2π, the period factor of (D2).
constexpr double kTwoPi = 6.283185307179586;


double mean_of(const std::vector<double>& v, const std::vector<std::int32_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += v[i];
    return idx.empty() ? 0.0 : s / static_cast<double>(idx.size());
}

}  // namespace

std::uint64_t elastic_transition_config_hash(const ElasticTransitionConfig& c) {
    return experiment_config_hash("elastic_transition", c);
}

double fit_slope(const std::vector<double>& x, const std::vector<double>& y, double a, double b) {
    return stats::slope_in_window(x, y, a, b);
}

LatticeParams elastic_transition_lattice_defaults() {
    LatticeParams p;
    p.nx = kDefaultNx;
    p.ny = kDefaultNy;
    p.alpha_l = 1.0;  // ideal
    p.beta_l = 1.0;   // equal stiffnesses
    p.breaking = false;
    return p;
}

ElasticTransitionConfig read_elastic_transition_config(Scene& s) {
    ElasticTransitionConfig c;  // an ideal, elastic lattice (override alpha_l, beta_l)
    schema::read(s, c);         // the keys: SceneKeys.cpp
    if (2 * c.grip_rows + 4 >= c.lattice.ny) throw s.error("transition.grip_rows", "fewer grip rows than (ny - 4)/2");
    if (c.long_fit_from_over_t0 >= c.t_end_over_t0)
        throw s.error("transition.long_fit_from_over_t0", "a start below transition.t_end_over_t0");
    return c;
}

ElasticTransitionResult run_elastic_transition(const ElasticTransitionConfig& c, const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    ElasticTransitionResult r;
    const Geometry g = make_disordered_lattice(c.lattice, c.seed, c.realization);
    Engine e(g, c.lattice, c.dt, c.threads);
    e.set_kernel(control.kernel);
    const ReducedConstants k0 = ReducedConstants::make(c.lattice.k_mean);
    r.t0 = kTwoPi * kMeanLinkLength / k0.C_L;  // (D2)
    r.C11 = k0.C11;
    r.E_born = k0.E_eps;
    r.nu_born = k0.nu_eps;
    const int nx = g.nx, ny = g.ny;
    const double xc = 0.5 * (g.xmin + g.xmax), yc = 0.5 * (g.ymin + g.ymax);
    std::vector<std::int32_t> grips, bottom, top, left, right;
    std::vector<double> gx0, gy0, gvx, gvy;
    for (std::size_t i = 0; i < e.size(); ++i) {
        const int row = static_cast<int>(i) / nx, col = static_cast<int>(i) % nx;
        const bool grip = row < c.grip_rows || row >= ny - c.grip_rows;
        if (grip) {
            (row < c.grip_rows ? bottom : top).push_back(static_cast<std::int32_t>(i));
            grips.push_back(static_cast<std::int32_t>(i));
            gx0.push_back(g.x[i]);
            gy0.push_back(g.y[i]);
            gvx.push_back(-c.nu_grip * c.rate * (g.x[i] - xc));  // (3.3a)
            gvy.push_back(c.rate * (g.y[i] - yc));               // (3.3b)
            e.mutable_vx()[i] = gvx.back();
            e.mutable_vy()[i] = gvy.back();
            e.inv_mass()[i] = 0.0;
        } else {
            if (col < kEdgeColumns) left.push_back(static_cast<std::int32_t>(i));
            if (col >= nx - kEdgeColumns) right.push_back(static_cast<std::int32_t>(i));
        }
    }
    GripDriver drive(grips, gx0, gy0, gvx, gvy);
    const double L0 = mean_of(e.y(), top) - mean_of(e.y(), bottom);
    const double W0 = mean_of(e.x(), right) - mean_of(e.x(), left);
    const double area0 = static_cast<double>(material_links(e)) * area_per_link();
    auto derive = [&](ElasticTransitionSample& s) {  // the columns the checkpoint leaves out
        s.t_over_t0 = s.time / r.t0;
        s.sigma_y_over_rate = s.sigma_y / c.rate;
    };
    auto record = [&]() {
        ElasticTransitionSample s;
        s.time = e.time();
        s.eps_y = (mean_of(e.y(), top) - mean_of(e.y(), bottom)) / L0 - 1.0;
        s.eps_x = (mean_of(e.x(), right) - mean_of(e.x(), left)) / W0 - 1.0;
        const Stress2D st = virial_stress(e, area0 * (1.0 + s.eps_x) * (1.0 + s.eps_y));
        s.sigma_y = st.yy;
        s.sigma_x = st.xx;
        s.nu = s.eps_y > 0.0 ? -s.eps_x / s.eps_y : 0.0;
        derive(s);
        r.history.push_back(s);
    };
    // the loop (run/StepLoop.hpp); a checkpoint holds the engine, the grips and the history
    // (L0, W0 and area0 above are of the initial lattice)
    const std::int64_t nsteps = static_cast<std::int64_t>(std::ceil(c.t_end_over_t0 * r.t0 / c.dt));
    run::StepLoop loop("elastic_transition", c.realization, control, [&] { return elastic_transition_config_hash(c); });
    run::keep_engine(loop, e);
    loop.keep(
        "grips", [&] { return drive.save(); }, [&](std::string_view bytes, const std::string& what) { drive.load(bytes, what); });
    loop.keep(
        "history", [&] { return run::save_rows(kElasticTransitionHistoryTable, r.history); },
        [&](std::string_view bytes, const std::string& what) {
            r.history = run::load_rows(kElasticTransitionHistoryTable, bytes, what + " [history]");
            for (auto& s : r.history) derive(s);
        });
    loop.meta([&] { return run::lattice_meta(e, c.seed, c.lattice); });
    loop.advance([&] { e.step(&drive); }, [&] { return e.step_count(); }, nsteps)
        .on_start([&] {
            e.compute_forces();
            record();
        })
        .observe(run::every_or_last(c.sample_every, nsteps), record)
        .poll_when(run::every(c.sample_every));  // at the sample points
    const run::Outcome outcome = loop.run();
    r.stop_reason = outcome.reason;
    if (outcome.resumed) r.resumed_from_step = outcome.resumed_from;
    if (outcome.stopped()) {  // nothing fitted: the run continues from the checkpoint
        r.steps = e.step_count();
        r.particles = e.size();
        r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        return r;
    }
    // slopes of σ_y/ε̇ against t (Fig. D1a) and the long-time Poisson ratio (Fig. D1b)
    std::vector<double> t, s_over_rate;
    for (const auto& h : r.history) {
        t.push_back(h.time);
        s_over_rate.push_back(h.sigma_y / c.rate);
    }
    r.E_st = fit_slope(t, s_over_rate, 0.0, c.short_fit_over_t0 * r.t0);
    const double t_end = r.history.back().time;
    r.E_lt = fit_slope(t, s_over_rate, c.long_fit_from_over_t0 * r.t0, t_end);
    double nsum = 0.0;
    int nn = 0;
    for (const auto& h : r.history)
        if (h.time >= c.long_fit_from_over_t0 * r.t0) nsum += h.nu, ++nn;
    r.nu_lt = nn > 0 ? nsum / nn : std::numeric_limits<double>::quiet_NaN();
    // transition: the running tangent over windows of t0/2 crosses the mid value
    const double mid = 0.5 * (r.E_st + r.E_lt), w = 0.5 * r.t0;
    r.t_transition = std::numeric_limits<double>::quiet_NaN();
    for (double a = 0.0; a + w <= t_end; a += 0.05 * r.t0) {
        const double sl = fit_slope(t, s_over_rate, a, a + w);
        if ((r.E_st > r.E_lt && sl < mid) || (r.E_st <= r.E_lt && sl > mid)) {
            r.t_transition = a + 0.5 * w;
            break;
        }
    }
    r.steps = e.step_count();
    r.particles = e.size();
    r.work_in = e.energies().work_in;
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

}  // namespace brittle::lattice
