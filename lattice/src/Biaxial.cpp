// The biaxial virtual test of §3.3.2 (docs/equations/lattice_tension.md T8–T10).
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/Biaxial.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

#include <omp.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/run/StepLoop.hpp"

namespace brittle::lattice {
namespace {

/// Key tag of the pre-damage streams: their seed is seed XOR this tag, so they never
/// share a Philox key with the node and link streams of Geometry.cpp (entities must
/// fit in 32 bits, which those already fill up to 2^32).
constexpr std::uint64_t kPredamageSeedTag = 0x9E3779B97F4A7C15ull;
/// π for the link angle.
constexpr double kPi = 3.14159265358979323846;
/// A ratio is "all compression" when the largest link strain stays below this
/// fraction of ε_cr at ε_y = ε_cr / kNoTensionProbe [-].
constexpr double kNoTensionProbe = 1e-3;

}  // namespace

std::size_t predamage_links(Geometry& g, double f, std::uint64_t seed, std::uint64_t realization) {
    std::size_t n = 0;
    if (!(f > 0.0)) return 0;
    for (std::size_t l = 0; l < g.links(); ++l) {
        if (g.link_state[l] != LinkState::intact) continue;
        RandomStream rs(seed ^ kPredamageSeedTag, realization, l);
        if (rs.uniform() < f) {
            g.link_state[l] = LinkState::broken;
            ++n;
        }
    }
    return n;
}

BiaxialPoint run_biaxial_point(const BiaxialConfig& c, double ratio, std::uint64_t realization) {
    const auto t0 = std::chrono::steady_clock::now();
    BiaxialPoint pt;
    pt.ratio = ratio;
    pt.realization = realization;
    Geometry g = make_disordered_lattice(c.lattice, c.seed, realization);
    predamage_links(g, c.predamage, c.seed, realization);
    LatticeParams lp = c.lattice;
    lp.breaking = false;  // the search stops at the first rupture: the state stays elastic (T8)
    Engine e(g, lp, c.fire.dt_start, 1);
    FireOptions fire = c.fire;
    fire.dt_max = std::min(fire.dt_max, 0.5 * e.stable_dt());
    const double xc = 0.5 * (g.xmin + g.xmax), yc = 0.5 * (g.ymin + g.ymax);
    // the frame: outer rows and columns follow the applied strain exactly (Fig. 3.28)
    std::vector<std::int32_t> frame;
    std::int64_t mat = 0, broken = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        const int row = static_cast<int>(i) / g.nx, col = static_cast<int>(i) % g.nx;
        if (row == 0 || row == g.ny - 1 || col == 0 || col == g.nx - 1) {
            e.inv_mass()[i] = 0.0;
            frame.push_back(static_cast<std::int32_t>(i));
        }
    }
    for (std::size_t l = 0; l < g.links(); ++l) {
        mat += g.link_state[l] == LinkState::intact || g.link_state[l] == LinkState::broken;
        broken += g.link_state[l] == LinkState::broken;
    }
    pt.damage = mat > 0 ? static_cast<double>(broken) / static_cast<double>(mat) : 0.0;
    const double area0 = static_cast<double>(mat) * area_per_link();
    // equilibrium at ε_y, warm-started from the saved state at ε_from
    std::vector<double> sx = g.x, sy = g.y;
    double s_from = 0.0;
    auto solve = [&](double eps) {
        e.mutable_x() = sx;
        e.mutable_y() = sy;
        affine_scale(e, xc, yc, (1.0 - ratio * eps) / (1.0 - ratio * s_from), (1.0 + eps) / (1.0 + s_from));
        for (auto i : frame) {
            e.mutable_x()[i] = xc + (g.x[i] - xc) * (1.0 - ratio * eps);
            e.mutable_y()[i] = yc + (g.y[i] - yc) * (1.0 + eps);
        }
        const RelaxResult rr = relax_fire(e, fire);
        pt.iterations += rr.iterations;
        ++pt.evaluations;
        return max_link_strain(e);
    };
    const double ecr = c.lattice.eps_cr;
    // probe: is any link stretched at all under this ratio?
    double lo = 0.0, s_lo = 0.0;  // s = max link strain / ε_cr
    double eps = c.first_strain_over_eps_cr * ecr;
    MaxLinkStrain m = solve(eps);
    if (m.link < 0) throw ValidityError("lattice.biaxial", "the specimen has no intact link (pre-damage too high)");
    double s = m.strain / ecr;
    if (!(s > kNoTensionProbe * c.first_strain_over_eps_cr)) {
        std::ostringstream w;
        w << "no link is stretched at r_c = " << ratio << " (max link strain " << m.strain << " at eps_y = " << eps
          << "): the first rupture is not a tensile link failure here; use a smaller contraction ratio";
        throw ValidityError("lattice.biaxial", w.str());
    }
    double hi = std::numeric_limits<double>::infinity(), s_hi = 0.0;
    // secant / regula-falsi on s(ε) = 1 with a bracket (T8)
    for (;;) {
        if (std::abs(s - 1.0) <= c.tolerance) break;
        if (s < 1.0) {
            lo = eps;
            s_lo = s;
            sx = e.x();
            sy = e.y();
            s_from = eps;
        } else {
            hi = eps;
            s_hi = s;
        }
        if (pt.evaluations >= c.max_evaluations) {
            std::ostringstream w, d;
            w << "r_c = " << ratio << ", realization " << realization;
            d << "first-rupture search did not converge in " << c.max_evaluations << " equilibria (bracket [" << lo
              << ", " << hi << "], max strain/eps_cr " << s << ")";
            throw NumericalError("lattice.biaxial", 5, w.str(), d.str());
        }
        double next;
        if (std::isinf(hi)) {
            next = lo * (1.0 / s_lo);  // linear extrapolation from the origin
            next = std::min(next, 4.0 * lo);
        } else {
            next = lo + (1.0 - s_lo) * (hi - lo) / (s_hi - s_lo);
            const double span = hi - lo;
            next = std::clamp(next, lo + 0.01 * span, hi - 0.01 * span);  // keep the bracket shrinking
        }
        eps = next;
        m = solve(eps);
        s = m.strain / ecr;
    }
    pt.eps_y = eps;
    pt.eps_x = -ratio * eps;
    const ReducedConstants k0 = c.constants();
    const Stress2D st = virial_stress(e, area0 * (1.0 + pt.eps_x) * (1.0 + pt.eps_y));
    pt.sigma_x_over_K0 = st.xx / k0.K0;
    pt.sigma_y_over_K0 = st.yy / k0.K0;
    pt.sigma_xy_over_K0 = st.xy / k0.K0;
    pt.p2d_over_K0 = -0.5 * (st.xx + st.yy) / k0.K0;
    // (T9) plane strain: σz = ν0 (σx + σy), p = −(σx + σy + σz)/3
    const double p3 = -(1.0 + k0.nu0) * (st.xx + st.yy) / 3.0 / k0.K0;
    pt.p_over_K0 = c.pressure == PressureMeasure::plane_strain ? p3 : pt.p2d_over_K0;
    pt.tau_over_K0 = 0.5 * (st.yy - st.xx) / k0.K0;
    pt.link = m.link;
    const auto l = static_cast<std::size_t>(m.link);
    pt.link_angle_deg = std::atan2(g.y[g.link_j[l]] - g.y[g.link_i[l]], g.x[g.link_j[l]] - g.x[g.link_i[l]]) * 180.0 / kPi;
    pt.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return pt;
}

// ---- checkpoints (docs/scenes/lattice_checkpoint.md) ----------------------------
std::uint64_t biaxial_config_hash(const BiaxialConfig& c) { return experiment_config_hash("biaxial", c); }

namespace {
/// The finished points, as rows of kBiaxialPointTable (each with its index k, ratio-major).
std::string save_points(const std::vector<BiaxialPoint>& pts, const std::vector<std::uint8_t>& done) {
    std::vector<BiaxialPoint> finished;
    for (std::size_t k = 0; k < pts.size(); ++k)
        if (done[k]) finished.push_back(pts[k]);
    return run::save_rows(kBiaxialPointTable, finished);
}
void load_points(std::string_view bytes, const std::string& what, std::vector<BiaxialPoint>& pts, std::vector<std::uint8_t>& done) {
    for (const BiaxialPoint& p : run::load_rows(kBiaxialPointTable, bytes, what + " [points]")) {
        if (p.index >= pts.size()) throw CheckpointError(what + " [points]: point " + std::to_string(p.index) + " is not in this test");
        pts[p.index] = p;
        done[p.index] = 1;
    }
}
}  // namespace

std::vector<BiaxialPoint> run_biaxial(const BiaxialConfig& c, const RunControl& control) {
    c.validate();
    const int nr = static_cast<int>(c.ratios.size()), nz = c.realizations, n = nr * nz;
    std::vector<BiaxialPoint> out(static_cast<std::size_t>(n));
    std::vector<std::uint8_t> done(out.size(), 0);
    const auto points_done = [&] { return static_cast<std::int64_t>(std::count(done.begin(), done.end(), std::uint8_t{1})); };
    // progress of realization z: its points done (one per ratio) over the ratios
    const auto progress = [&](int z) {
        int finished = 0;
        for (int q = 0; q < nr; ++q) finished += done[static_cast<std::size_t>(q * nz + z)] != 0;
        report_progress(control.progress, static_cast<std::uint64_t>(z), finished, nr);
    };
    // one step of the loop: the next `threads` points not yet done, in parallel (each point is
    // one first-rupture search of a few equilibria, the unit of work)
    bool started = false;
    const auto batch = [&] {
        if (!started && control.progress)
            for (int z = 0; z < nz; ++z) progress(z);  // where each starts (a resumed run: its finished points)
        started = true;
        std::vector<int> todo;
        for (int k = 0; k < n && static_cast<int>(todo.size()) < std::max(1, c.threads); ++k)
            if (!done[k]) todo.push_back(k);
        std::vector<std::exception_ptr> err(todo.size());
#pragma omp parallel for num_threads(c.threads) if (c.threads > 1) schedule(dynamic, 1)
        for (int q = 0; q < static_cast<int>(todo.size()); ++q) {
            const int k = todo[q];
            try {
                out[k] = run_biaxial_point(c, c.ratios[k / nz], static_cast<std::uint64_t>(k % nz));
                out[k].index = static_cast<std::uint64_t>(k);
            } catch (...) {
                err[q] = std::current_exception();
            }
        }
        for (auto& e : err)
            if (e) std::rethrow_exception(e);
        for (int k : todo) {
            done[k] = 1;
            if (control.progress) progress(k % nz);
        }
    };
    // the loop (run/StepLoop.hpp) over the points: a checkpoint holds the finished ones, a
    // resume runs only the others; --checkpoint-every-steps counts points
    RunControl quiet = control;  // progress per realization comes from the batches, not from the loop
    quiet.progress = {};
    run::StepLoop loop("biaxial", 0, quiet, [&] { return biaxial_config_hash(c); });
    loop.keep(
        "points", [&] { return save_points(out, done); },
        [&](std::string_view bytes, const std::string& what) { load_points(bytes, what, out, done); });
    loop.meta([&] {
        return nlohmann::json{{"points_done", points_done()}, {"points_total", n},        {"seed", c.seed},
                              {"lattice_nx", c.lattice.nx},    {"lattice_ny", c.lattice.ny}};
    });
    loop.advance(batch, points_done, n);
    const run::Outcome outcome = loop.run();
    if (control.progress && !started)
        for (int z = 0; z < nz; ++z) progress(z);  // finished in an earlier session
    if (!outcome.stopped()) return out;
    std::vector<BiaxialPoint> finished;
    for (std::size_t k = 0; k < out.size(); ++k)
        if (done[k]) finished.push_back(out[k]);
    return finished;
}

LineFit fit_failure_line(const std::vector<BiaxialPoint>& points) {
    std::vector<double> p, t;
    for (const auto& q : points) {
        p.push_back(q.p_over_K0);
        t.push_back(q.tau_over_K0);
    }
    return fit_line(p, t);
}

}  // namespace brittle::lattice
