// The uniaxial tension virtual test of §3.3 (eqs. 3.3–3.5; docs/equations/lattice_tension.md T1–T9).
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/Tension.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <sstream>

#include <omp.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/run/StepLoop.hpp"
#include "LatticeGeometry.hpp"

namespace brittle::lattice {
namespace {

/// Half thickness of the particle bands that define a gauge's end lines [l_c]:
/// about two rows, so each band holds several particles despite the disorder.
constexpr double kGaugeBandHalf = 1.0;
/// Columns at each lateral edge whose mean x measures the width (eps_x) [-].
constexpr int kEdgeColumns = 2;
/// Half height of the mid-height band used for the width [l_c].
constexpr double kWidthBandHalf = 5.0;
/// Natural set-up: a driven end is "separated" when fewer than this fraction of the
/// links joining it to the lattice are intact (§3.3: the driven rows separate).
constexpr double kSeparatedFraction = 0.5;
/// Natural set-up: the averaged stress and strain are meaningful only after this many
/// wave transits through the specimen (Ravichandran & Subhash 1994, cited in §3.3).
constexpr double kMinWaveTransits = 4.0;

struct Gauge {
    std::vector<std::int32_t> lower, upper;
    double length0 = 0;
};

double mean_y(const Engine& e, const std::vector<std::int32_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += e.y()[i];
    return idx.empty() ? 0.0 : s / static_cast<double>(idx.size());
}
double mean_x(const Engine& e, const std::vector<std::int32_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += e.x()[i];
    return idx.empty() ? 0.0 : s / static_cast<double>(idx.size());
}

/// Everything the observers need about the specimen.
struct Specimen {
    double xc = 0, yc = 0, L0 = 0, W0 = 0;
    std::vector<std::int32_t> bottom, top, left_mid, right_mid;
    std::vector<std::uint8_t> is_grip;
    std::vector<std::int64_t> interface_bottom, interface_top;  ///< links grip–lattice
    std::vector<Gauge> gauges;
    std::int64_t material_links = 0;
};

Specimen describe(const Engine& e, const Geometry& g, const TensionConfig& c) {
    Specimen s;
    const int nx = g.nx, ny = g.ny;
    s.xc = 0.5 * (g.xmin + g.xmax);
    s.yc = 0.5 * (g.ymin + g.ymax);
    s.is_grip.assign(e.size(), 0);
    for (std::size_t i = 0; i < e.size(); ++i) {
        const int row = static_cast<int>(i) / nx, col = static_cast<int>(i) % nx;
        if (row < c.grip_rows) s.bottom.push_back(static_cast<std::int32_t>(i)), s.is_grip[i] = 1;
        if (row >= ny - c.grip_rows) s.top.push_back(static_cast<std::int32_t>(i)), s.is_grip[i] = 2;
        if (std::abs(g.y[i] - s.yc) < kWidthBandHalf) {
            if (col < kEdgeColumns) s.left_mid.push_back(static_cast<std::int32_t>(i));
            if (col >= nx - kEdgeColumns) s.right_mid.push_back(static_cast<std::int32_t>(i));
        }
    }
    s.L0 = mean_y(e, s.top) - mean_y(e, s.bottom);
    s.W0 = mean_x(e, s.right_mid) - mean_x(e, s.left_mid);
    for (std::size_t l = 0; l < e.links(); ++l) {
        const LinkState st = e.link_state(l);
        if (st != LinkState::intact && st != LinkState::broken) continue;
        ++s.material_links;
        const auto a = s.is_grip[e.link_i(l)], b = s.is_grip[e.link_j(l)];
        if ((a == 1) != (b == 1)) s.interface_bottom.push_back(static_cast<std::int64_t>(l));
        if ((a == 2) != (b == 2)) s.interface_top.push_back(static_cast<std::int64_t>(l));
    }
    for (double pos : c.gauge_positions) {
        Gauge gg;
        const double yp = s.yc + pos * 0.5 * s.L0;
        for (std::size_t i = 0; i < e.size(); ++i) {
            if (s.is_grip[i] || std::abs(g.x[i] - s.xc) > 0.5 * c.gauge_width) continue;
            if (std::abs(g.y[i] - (yp - 0.5 * c.gauge_length)) < kGaugeBandHalf) gg.lower.push_back(static_cast<std::int32_t>(i));
            if (std::abs(g.y[i] - (yp + 0.5 * c.gauge_length)) < kGaugeBandHalf) gg.upper.push_back(static_cast<std::int32_t>(i));
        }
        if (gg.lower.empty() || gg.upper.empty())
            throw Error("lattice.tension: gauge at " + std::to_string(pos) + " (L/2) has no particles");
        gg.length0 = mean_y(e, gg.upper) - mean_y(e, gg.lower);
        s.gauges.push_back(std::move(gg));
    }
    return s;
}

double intact_fraction(const Engine& e, const std::vector<std::int64_t>& links) {
    if (links.empty()) return 1.0;
    std::size_t n = 0;
    for (auto l : links) n += e.link_state(static_cast<std::size_t>(l)) == LinkState::intact;
    return static_cast<double>(n) / static_cast<double>(links.size());
}

TensionSample sample(const Engine& e, const Specimen& s, const ReducedConstants& k0, double t, double eps_y, bool energies) {
    TensionSample o;
    o.time = t;
    o.eps_y = eps_y;
    o.eps_x = (mean_x(e, s.right_mid) - mean_x(e, s.left_mid)) / s.W0 - 1.0;
    const double area = static_cast<double>(s.material_links) * area_per_link() * (1.0 + o.eps_x) * (1.0 + eps_y);
    const Stress2D st = virial_stress(e, area);
    o.sigma_x_over_E0 = st.xx / k0.E0;
    o.sigma_y_over_E0 = st.yy / k0.E0;
    o.sigma_xy_over_E0 = st.xy / k0.E0;
    double ft = 0.0, fb = 0.0;
    for (auto i : s.top) ft -= e.fy()[i];
    for (auto i : s.bottom) fb += e.fy()[i];
    o.sigma_y_grip_over_E0 = 0.5 * (ft + fb) / (s.W0 * (1.0 + o.eps_x)) / k0.E0;
    o.damage = s.material_links > 0 ? static_cast<double>(e.broken_links().size()) / static_cast<double>(s.material_links) : 0.0;
    for (const auto& g : s.gauges) o.eps_gauge.push_back((mean_y(e, g.upper) - mean_y(e, g.lower)) / g.length0 - 1.0);
    if (energies) {
        const Energies en = e.energies();
        o.kinetic = en.kinetic;
        o.potential = en.potential;
        o.rupture = en.broken;
        o.work_in = en.work_in;
    }
    return o;
}

/// Peak bookkeeping and the stop rule shared by both methods.
struct Monitor {
    double peak = -std::numeric_limits<double>::infinity();
    double eps_peak = 0, damage_peak = 0;
    void add(const TensionSample& s) {
        if (s.sigma_y_over_E0 > peak) {
            peak = s.sigma_y_over_E0;
            eps_peak = s.eps_y;
            damage_peak = s.damage;
        }
    }
    bool dropped(const TensionSample& s, double fraction) const {
        return peak > 0.0 && s.damage > 0.0 && s.sigma_y_over_E0 < fraction * peak;
    }
};

void finish_result(TensionResult& r, const Monitor& m) {
    r.sigma_m_over_E0 = m.peak;
    r.eps_at_peak = m.eps_peak;
    r.damage_at_peak = m.damage_peak;
}

// ---- checkpoints (docs/scenes/lattice_checkpoint.md) --------------------------------------
/// The peak bookkeeping, then the curve so far (kTensionCurveTable).
std::string save_curve(const std::vector<TensionSample>& curve, const Monitor& m) {
    ByteWriter w;
    w.f64(m.peak);
    w.f64(m.eps_peak);
    w.f64(m.damage_peak);
    run::save_rows(w, kTensionCurveTable, curve);
    return std::move(w.bytes());
}
void load_curve(std::string_view bytes, const std::string& what, std::vector<TensionSample>& curve, Monitor& m) {
    const std::string section = what + " [curve]";
    ByteReader r(bytes, section);
    m.peak = r.f64();
    m.eps_peak = r.f64();
    m.damage_peak = r.f64();
    curve = run::load_rows(r, kTensionCurveTable, section);
    r.expect_done();
}

/// Seed tag of the thermal-velocity streams (T13): keeps them apart from the disorder streams
/// of the same (seed, realization) (an arbitrary odd 64-bit constant, the golden-ratio word + 2).
constexpr std::uint64_t kThermalSeedTag = 0x9E3779B97F4A7C17ull;

/// (T13) adds Maxwell–Boltzmann velocities, sd √(kT/m) per component, to the free particles,
/// less their mean (no net momentum); returns the kinetic energy added.
double add_thermal_velocities(Engine& e, const Specimen& s, const TensionConfig& c, std::uint64_t realization) {
    const double sd = std::sqrt(c.thermal_kinetic / kParticleMass);
    std::vector<double> ux(e.size(), 0.0), uy(e.size(), 0.0);
    double mx = 0.0, my = 0.0;
    std::size_t free = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (s.is_grip[i]) continue;
        RandomStream rs(c.seed ^ kThermalSeedTag, realization, i);
        ux[i] = sd * rs.normal();
        uy[i] = sd * rs.normal();
        mx += ux[i];
        my += uy[i];
        ++free;
    }
    if (free == 0) return 0.0;
    mx /= static_cast<double>(free);
    my /= static_cast<double>(free);
    double added = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (s.is_grip[i]) continue;
        const double vx0 = e.vx()[i], vy0 = e.vy()[i];
        e.mutable_vx()[i] = vx0 + ux[i] - mx;
        e.mutable_vy()[i] = vy0 + uy[i] - my;
        added += 0.5 * kParticleMass * (e.vx()[i] * e.vx()[i] + e.vy()[i] * e.vy()[i] - vx0 * vx0 - vy0 * vy0);
    }
    return added;
}

TensionResult run_dynamic(const TensionConfig& c, std::uint64_t realization, const RunControl& control) {
    TensionResult r;
    r.realization = realization;
    r.method = "dynamic";
    const Geometry g = make_disordered_lattice(c.lattice, c.seed, realization);
    const double dt = c.dt_used();
    Engine e(g, c.lattice, dt, c.threads);
    e.set_kernel(control.kernel);
    e.set_guards(c.guards);
    const ReducedConstants k0 = c.constants();
    const Specimen s = describe(e, g, c);
    const double rate = c.rate_reduced();
    // initial velocity field (3.3): every particle (homogeneous) or the driven rows only (natural)
    std::vector<std::int32_t> grips;
    std::vector<double> gx0, gy0, gvx, gvy;
    double k_initial = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double vx = -c.nu_eps * rate * (g.x[i] - s.xc), vy = rate * (g.y[i] - s.yc);
        if (s.is_grip[i] || c.setup == TensionSetup::homogeneous) {
            e.mutable_vx()[i] = vx;
            e.mutable_vy()[i] = vy;
            k_initial += 0.5 * kParticleMass * (vx * vx + vy * vy);
        }
        if (s.is_grip[i]) {
            e.inv_mass()[i] = 0.0;
            grips.push_back(static_cast<std::int32_t>(i));
            gx0.push_back(g.x[i]);
            gy0.push_back(g.y[i]);
            gvx.push_back(vx);
            gvy.push_back(vy);
        }
    }
    if (c.thermal_kinetic > 0.0) k_initial += add_thermal_velocities(e, s, c, realization);
    e.add_work(k_initial);  // the initial field is energy given to the specimen (T4)
    GripDriver drive(grips, gx0, gy0, gvx, gvy);
    drive.after_forces(e, 0.0);
    // the global strain: grips move with v ∝ y0, so ΔL/L = ε̇* t exactly (T3)
    const double strain_per_step = rate * dt;
    const std::int64_t every = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(c.lattice.eps_cr / (c.samples_per_eps_cr * strain_per_step))));
    const auto t0 = std::chrono::steady_clock::now();
    Monitor mon;
    const double transit = s.L0 / k0.C_L;
    // the loop (run/StepLoop.hpp): one block of `every` steps, then a sample of the curve; a
    // checkpoint holds the engine, the grips and the curve; --checkpoint-every-steps counts steps
    run::StepLoop loop("tension", realization, control, [&] { return tension_config_hash(c); });
    run::keep_engine(loop, e);
    loop.keep(
        "grips", [&] { return drive.save(); }, [&](std::string_view bytes, const std::string& what) { drive.load(bytes, what); });
    loop.keep(
        "curve", [&] { return save_curve(r.curve, mon); },
        [&](std::string_view bytes, const std::string& what) { load_curve(bytes, what, r.curve, mon); });
    loop.meta([&] { return run::lattice_meta(e, c.seed, c.lattice); });
    loop.advance([&] { for (std::int64_t k = 0; k < every; ++k) e.step(&drive); }, [&] { return e.step_count() / every; },
                 std::nullopt)
        .on_start([&] {
            r.curve.push_back(sample(e, s, k0, 0.0, 0.0, true));
            mon.add(r.curve.back());
        })
        .observe(run::always(), [&] {
            const double eps = rate * e.time();
            r.curve.push_back(sample(e, s, k0, e.time(), eps, true));
            mon.add(r.curve.back());
            if (c.setup == TensionSetup::natural) {
                const double fb = intact_fraction(e, s.interface_bottom), ft = intact_fraction(e, s.interface_top);
                if (std::min(fb, ft) < kSeparatedFraction) {
                    std::ostringstream m;
                    m << "the driven rows separated from the lattice at eps_y = " << eps << " (t = " << e.time()
                      << ", " << e.time() / transit << " wave transits; intact grip links: bottom " << fb << ", top " << ft
                      << "): the natural set-up cannot load this specimen at " << c.strain_rate_per_s
                      << " /s; use tension.setup = \"homogeneous\"";
                    throw ValidityError("lattice.tension", m.str());
                }
            }
        })
        .stop_when(run::always(), [&]() -> std::optional<run::StopReason> {
            if (mon.dropped(r.curve.back(), c.stop_fraction)) return run::StopReason::failed;
            if (rate * e.time() >= c.max_strain) return run::StopReason::max_strain;
            return std::nullopt;
        })
        .count_checkpoints_by([&] { return e.step_count(); })
        // progress: the strain reached over the largest (the run may end sooner when the specimen fails)
        .progress_by([&] { return rate * e.time(); }, c.max_strain);
    const run::Outcome outcome = loop.run();
    r.stop_reason = outcome.reason;
    if (c.setup == TensionSetup::natural && r.stop_reason == run::StopReason::failed) {
        // time of the peak in wave transits
        const double t_peak = mon.eps_peak / rate;
        if (t_peak / transit < kMinWaveTransits) {
            std::ostringstream m;
            m << "failure after " << t_peak / transit << " wave transits (< " << kMinWaveTransits
              << "): the stress is not uniform and the averaged strength is not defined in the natural set-up at "
              << c.strain_rate_per_s << " /s; use tension.setup = \"homogeneous\"";
            throw ValidityError("lattice.tension", m.str());
        }
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.steps = e.step_count();
    r.dt = dt;
    r.particles = e.size();
    r.links = static_cast<std::size_t>(s.material_links);
    finish_result(r, mon);
    if (control.on_finish) control.on_finish(realization, Frame{e.step_count(), e.time(), e, 0.0});
    return r;
}

TensionResult run_quasi_static(const TensionConfig& c, std::uint64_t realization, const RunControl& control) {
    TensionResult r;
    r.realization = realization;
    r.method = "quasi_static";
    const Geometry g = make_disordered_lattice(c.lattice, c.seed, realization);
    Engine e(g, c.lattice, c.fire.dt_start, c.threads);
    const ReducedConstants k0 = c.constants();
    const Specimen s = describe(e, g, c);
    FireOptions fire = c.fire;
    fire.dt_max = std::min(fire.dt_max, 0.5 * e.stable_dt());
    std::vector<std::int32_t> grips;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (s.is_grip[i]) {
            e.inv_mass()[i] = 0.0;
            grips.push_back(static_cast<std::int32_t>(i));
        }
    const auto t0 = std::chrono::steady_clock::now();
    Monitor mon;
    double eps = 0.0;
    std::int64_t iterations = 0, stepn = 0;
    int breaks = 0;  // links broken in the last increment's relaxation
    const std::int64_t every = std::max<std::int64_t>(
        1, static_cast<std::int64_t>(std::llround(c.lattice.eps_cr / (c.samples_per_eps_cr * c.qs_strain_increment))));
    // the loop (run/StepLoop.hpp): one load increment relaxed by FIRE; sampled every `every`
    // increments and whenever links broke (the peak is there), the stop tested and polled
    // there; a checkpoint holds the engine, the curve and the load step's position (ε,
    // increment, FIRE iterations so far); each relaxation starts from rest (relax_fire)
    const run::When sampled = [&](std::int64_t k) { return k % every == 0 || breaks != 0; };
    run::StepLoop loop("tension", realization, control, [&] { return tension_config_hash(c); });
    run::keep_engine(loop, e);
    loop.keep(
        "curve", [&] { return save_curve(r.curve, mon); },
        [&](std::string_view bytes, const std::string& what) { load_curve(bytes, what, r.curve, mon); });
    loop.keep(
        "load_steps",
        [&] {
            ByteWriter q;
            q.f64(eps);
            q.i64(stepn);
            q.i64(iterations);
            return std::move(q.bytes());
        },
        [&](std::string_view bytes, const std::string& what) {
            ByteReader q(bytes, what + " [load_steps]");
            eps = q.f64();
            stepn = q.i64();
            iterations = q.i64();
            q.expect_done();
        });
    loop.meta([&] {
        return nlohmann::json{{"method", "quasi_static"}, {"eps_y", eps},               {"particles", e.size()},
                              {"links", e.links()},       {"seed", c.seed},             {"lattice_nx", c.lattice.nx},
                              {"lattice_ny", c.lattice.ny}};
    });
    loop.advance(
            [&] {
                ++stepn;
                const double eps_new = eps + c.qs_strain_increment;
                // affine part of the increment (T6), grips exactly on the prescribed lines (3.4)
                affine_scale(e, s.xc, s.yc, (1.0 - c.nu_eps * eps_new) / (1.0 - c.nu_eps * eps), (1.0 + eps_new) / (1.0 + eps));
                for (auto i : grips) {
                    e.mutable_x()[i] = s.xc + (g.x[i] - s.xc) * (1.0 - c.nu_eps * eps_new);
                    e.mutable_y()[i] = s.yc + (g.y[i] - s.yc) * (1.0 + eps_new);
                }
                eps = eps_new;
                const RelaxResult rr = relax_fire(e, fire);
                iterations += rr.iterations;
                breaks = rr.breaks;
            },
            [&] { return stepn; }, std::nullopt)
        .on_start([&] {
            r.curve.push_back(sample(e, s, k0, 0.0, 0.0, true));
            mon.add(r.curve.back());
        })
        .observe(sampled, [&] {
            r.curve.push_back(sample(e, s, k0, 0.0, eps, true));
            mon.add(r.curve.back());
        })
        .stop_when(sampled, [&]() -> std::optional<run::StopReason> {
            if (mon.dropped(r.curve.back(), c.stop_fraction)) return run::StopReason::failed;
            if (eps >= c.max_strain) return run::StopReason::max_strain;
            return std::nullopt;
        })
        .poll_when(sampled)  // every_steps counts load increments here
        // progress: the strain reached (load increments done) over the largest, as in run_dynamic
        .progress_by([&] { return eps; }, c.max_strain);
    const run::Outcome outcome = loop.run();
    r.stop_reason = outcome.reason;
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    r.steps = iterations;
    r.dt = 0.0;
    r.particles = e.size();
    r.links = static_cast<std::size_t>(s.material_links);
    finish_result(r, mon);
    if (control.on_finish) control.on_finish(realization, Frame{e.step_count(), e.time(), e, 0.0});
    return r;
}

}  // namespace

GripDriver::GripDriver(std::vector<std::int32_t> grips, std::vector<double> x0, std::vector<double> y0,
                       std::vector<double> vx, std::vector<double> vy)
    : grips_(std::move(grips)), x0_(std::move(x0)), y0_(std::move(y0)), vx_(std::move(vx)), vy_(std::move(vy)) {}

void GripDriver::apply(Engine& e, double t) {
    for (std::size_t m = 0; m < grips_.size(); ++m) {
        const auto i = static_cast<std::size_t>(grips_[m]);
        e.mutable_x()[i] = x0_[m] + vx_[m] * t;
        e.mutable_y()[i] = y0_[m] + vy_[m] * t;
    }
}

void GripDriver::after_forces(Engine& e, double /*t*/) {
    // power delivered to the lattice: −Σ f_i·v_i over the driven particles (trapezoid in time)
    double power = 0.0;
    for (std::size_t m = 0; m < grips_.size(); ++m) {
        const auto i = static_cast<std::size_t>(grips_[m]);
        power -= e.fx()[i] * vx_[m] + e.fy()[i] * vy_[m];
    }
    if (have_) e.add_work(0.5 * (power + last_) * e.dt());
    last_ = power;
    have_ = true;
}

std::string GripDriver::save() const {
    ByteWriter w;
    w.u64(grips_.size());
    w.f64(last_);
    w.u8(have_);
    return std::move(w.bytes());
}

void GripDriver::load(std::string_view bytes, const std::string& what) {
    ByteReader r(bytes, what + " [grips]");
    if (r.u64() != grips_.size()) throw CheckpointError(what + " [grips]: another number of driven particles");
    last_ = r.f64();
    have_ = r.u8() != 0;
    r.expect_done();
}

StrainRatePreset strain_rate_preset(const std::string& name) {
    // End of §3.3: alumina, D = l_c = 10 μm, C_L ≈ 10 km/s (Grady 1995a); reduced
    // l_c* = 1, C_L* = 7.5 (k̄ = 50).  Δt/Δt* = (l_c/C_L)(C_L*/l_c*) = 7.5e-9 s, which the
    // book rounds to ≈ 1e-8 s and then uses (ε̇/ε̇* ≈ 1e8 /s).
    constexpr double kAluminaGrain_m = 10e-6;       // l_c [m], §3.3
    constexpr double kAluminaWaveSpeed_m_s = 1e4;   // C_L [m/s], §3.3
    constexpr double kBookTimeUnit_s = 1e-8;        // Δt/Δt* as the book rounds it [s], §3.3
    if (name == "alumina_book") return {name, kAluminaGrain_m, kAluminaWaveSpeed_m_s, kBookTimeUnit_s};
    if (name == "alumina_exact") {
        const double cl_reduced = ReducedConstants::make(kBookMeanStiffness).C_L;
        return {name, kAluminaGrain_m, kAluminaWaveSpeed_m_s, kAluminaGrain_m * cl_reduced / kAluminaWaveSpeed_m_s};
    }
    throw Error("lattice.tension: unknown material preset '" + name + "' (alumina_book, alumina_exact)");
}

std::vector<std::string> strain_rate_preset_names() { return {"alumina_book", "alumina_exact"}; }

double TensionConfig::dt_used() const {
    if (dt > 0.0) return dt;
    // (T7) resolve the time to reach ε_cr with at least steps_per_eps_cr steps, capped
    const double t_cr = lattice.eps_cr / rate_reduced();
    return std::min(dt_cap, t_cr / steps_per_eps_cr);
}

std::uint64_t tension_config_hash(const TensionConfig& c) { return experiment_config_hash("tension", c); }

TensionResult run_tension(const TensionConfig& c, std::uint64_t realization, const RunControl& control) {
    c.validate();
    return c.method == TensionMethod::dynamic ? run_dynamic(c, realization, control) : run_quasi_static(c, realization, control);
}

std::vector<TensionResult> run_tension_ensemble(const TensionConfig& c, int n, int threads, std::uint64_t first,
                                                const RunControl& control) {
    std::vector<TensionResult> out(static_cast<std::size_t>(std::max(0, n)));
    std::vector<std::exception_ptr> err(out.size());
    TensionConfig one = c;
    one.threads = 1;
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(dynamic, 1)
    for (int k = 0; k < n; ++k) {
        try {
            const std::uint64_t rz = first + static_cast<std::uint64_t>(k);
            out[k] = run_tension(one, rz, control);
        } catch (...) {
            err[k] = std::current_exception();
        }
    }
    for (auto& e : err)
        if (e) std::rethrow_exception(e);
    return out;
}

StrengthStats strength_stats(const std::vector<TensionResult>& runs) {
    StrengthStats s;
    s.n = static_cast<int>(runs.size());
    if (runs.empty()) return s;
    s.min = s.max = runs[0].sigma_m_over_E0;
    for (const auto& r : runs) {
        s.mean += r.sigma_m_over_E0;
        s.min = std::min(s.min, r.sigma_m_over_E0);
        s.max = std::max(s.max, r.sigma_m_over_E0);
    }
    s.mean /= s.n;
    if (s.n > 1) {
        double v = 0.0;
        for (const auto& r : runs) v += (r.sigma_m_over_E0 - s.mean) * (r.sigma_m_over_E0 - s.mean);
        s.std = std::sqrt(v / (s.n - 1));
    }
    return s;
}

}  // namespace brittle::lattice
