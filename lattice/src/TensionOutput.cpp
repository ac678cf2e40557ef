// Files of the tension and biaxial tests and their `brittle-lattice run` drivers.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/Biaxial.hpp"
#include "brittle/lattice/Tension.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {

void write_tension_curve(const fs::path& file, const std::vector<TensionSample>& curve) {
    run::write_rows_csv(file, kTensionCurveTable, curve);
}

TensionStrengthRow strength_row(const TensionResult& r, const ReducedConstants& k0) {
    return {r.realization, r.sigma_m_over_E0, r.sigma_m_over_E0 * k0.E0 / k0.K0, r.eps_at_peak, r.damage_at_peak, r.steps, r.dt,
            r.wall_time_s, r.method, std::string(run::name(r.stop_reason))};
}

void write_tension_strength(const fs::path& file, const std::vector<TensionResult>& runs, const ReducedConstants& k0) {
    std::vector<TensionStrengthRow> rows;
    rows.reserve(runs.size());
    for (const auto& r : runs) rows.push_back(strength_row(r, k0));
    run::write_rows_csv<TensionStrengthRow>(file, kTensionStrengthColumns, rows);
}

void write_damage_segments(const fs::path& file, const Engine& e) {
    std::ostringstream d;
    d << "# broken links as segments: x y dx dy [l_c]\n";
    for (std::size_t l = 0; l < e.links(); ++l) {
        if (e.link_state(l) != LinkState::broken) continue;
        const auto a = e.link_i(l), b = e.link_j(l);
        d << format_number(e.x()[a]) << ' ' << format_number(e.y()[a]) << ' ' << format_number(e.x()[b] - e.x()[a]) << ' '
          << format_number(e.y()[b] - e.y()[a]) << '\n';
    }
    d << "\n\n# particles: x y driven(1)\n";
    for (std::size_t i = 0; i < e.size(); ++i)
        d << format_number(e.x()[i]) << ' ' << format_number(e.y()[i]) << ' ' << (e.inv_mass()[i] == 0.0 ? 1 : 0) << '\n';
    write_file_atomic(file, d.str());
}

int run_tension_scene(Scene& scene, const RunControl& o) {
    TensionConfig c = read_tension_config(scene);
    // realizations first … first+N−1 (seeded by (seed, index)): an ensemble can be extended
    // piece by piece with the same specimens as one run of all of them
    const auto first = static_cast<std::uint64_t>(
        scene.integer("tension.first_realization", 0, 0, std::numeric_limits<std::int64_t>::max()));
    scene.finish();
    if (o.quick) {
        c = quick_tension(c);
        schema::record(scene, c);  // the resolved scene holds the quick variant that runs
    }
    c.validate(&scene);
    fs::create_directories(o.out);
    scene.write_resolved(o.out / "scene.resolved.toml");
    RunControl control = o;  // the damage pattern of the first realization
    control.on_finish = [&](std::uint64_t r, const Frame& f) {
        if (r == first) write_damage_segments(o.out / "damage.dat", f.engine);
    };
    std::vector<TensionResult> runs;
    if (o.realizations == 1) {
        c.threads = o.threads;
        runs.push_back(run_tension(c, first, control));
    } else {
        runs = run_tension_ensemble(c, o.realizations, o.threads, first, control);
    }
    const ReducedConstants k0 = c.constants();
    double wall = 0.0;
    nlohmann::json rj = nlohmann::json::array();
    for (const auto& r : runs) {
        wall += r.wall_time_s;
        if (runs.size() > 1) {
            const fs::path d = o.out / fmt::format("realization_{:03d}", r.realization);
            fs::create_directories(d);
            write_tension_curve(d / "curve.csv", r.curve);
        }
        rj.push_back({{"realization", r.realization}, {"particles", r.particles}, {"links", r.links}, {"steps", r.steps},
                      {"dt", r.dt}, {"wall_time_s", r.wall_time_s}, {"method", r.method}, {"stop_reason", run::name(r.stop_reason)},
                      {"sigma_m_over_E0", r.sigma_m_over_E0}});
    }
    write_tension_strength(o.out / "strength.csv", runs, k0);
    if (!runs.empty()) write_tension_curve(o.out / "curve.csv", runs[0].curve);
    const StrengthStats st = strength_stats(runs);
    RunInfo info;
    info.program = "brittle-lattice";
    info.scene_name = scene.name();
    info.scene_toml = scene.resolved();
    info.seed = c.seed;
    info.realization = runs.size() == 1 ? static_cast<std::int64_t>(first) : -1;
    info.wall_time_s = wall;
    info.extra = {{"experiment", "tension"},
                  {"realizations", o.realizations},
                  {"threads", o.threads},
                  {"quick", o.quick},
                  {"lattice_nx", c.lattice.nx},
                  {"lattice_ny", c.lattice.ny},
                  {"strain_rate_per_s", c.strain_rate_per_s},
                  {"strain_rate_reduced", c.rate_reduced()},
                  {"material", {{"preset", c.material.name}, {"time_unit_s", c.material.time_unit_s}}},
                  {"dt", c.method == TensionMethod::dynamic ? c.dt_used() : 0.0},
                  {"constants", {{"E0", k0.E0}, {"K0", k0.K0}, {"C_L", k0.C_L}, {"E_eps", k0.E_eps}}},
                  {"strength", {{"mean", st.mean}, {"std", st.std}, {"min", st.min}, {"max", st.max}, {"n", st.n}}},
                  {"runs", rj}};
    write_sidecar(o.out / "run.json", info);
    fmt::print("brittle-lattice tension: {} realization(s) at {:g} /s ({}), sigma_m/E0 = {:.4g} +- {:.3g}, {:.2f} s -> {}\n",
               runs.size(), c.strain_rate_per_s, c.method == TensionMethod::dynamic ? "dynamic" : "quasi-static", st.mean,
               st.std, wall, o.out.string());
    const bool stopped = std::any_of(runs.begin(), runs.end(), [](const TensionResult& r) { return run::resumable(r.stop_reason); });
    return stopped ? static_cast<int>(ExitCode::interrupted) : 0;  // the outputs so far; --resume rewrites them
}

int run_biaxial_scene(Scene& scene, const RunControl& o) {
    BiaxialConfig c = read_biaxial_config(scene);
    scene.finish();
    if (o.quick) c = quick_biaxial(c);
    if (scene.has("biaxial.realizations") == false && o.realizations > 1) c.realizations = o.realizations;
    if (o.quick || c.realizations != 1) schema::record(scene, c);  // the resolved scene holds what runs
    c.threads = o.threads;
    c.validate(&scene);
    fs::create_directories(o.out);
    scene.write_resolved(o.out / "scene.resolved.toml");
    const std::vector<BiaxialPoint> pts = run_biaxial(c, o);  // checkpoints: docs/scenes/lattice_checkpoint.md
    run::write_rows_csv(o.out / "locus.csv", kBiaxialPointTable, pts);
    double wall = 0.0;
    for (const auto& p : pts) wall += p.wall_time_s;
    nlohmann::json fit = nlohmann::json::object();
    if (pts.size() >= 2) {
        const LineFit f = fit_failure_line(pts);
        std::vector<double> p2, t2;
        for (const auto& p : pts) {
            p2.push_back(p.p2d_over_K0);
            t2.push_back(p.tau_over_K0);
        }
        const LineFit f2 = fit_line(p2, t2);
        fit = {{"tau0_over_K0", f.intercept},  {"tau0_over_K0_se", f.intercept_se}, {"m0", f.slope},
               {"m0_se", f.slope_se},          {"r2", f.r2},                        {"points", f.n},
               {"pressure", c.pressure == PressureMeasure::plane_strain ? "plane_strain" : "two_d"},
               {"two_d", {{"tau0_over_K0", f2.intercept}, {"tau0_over_K0_se", f2.intercept_se}, {"m0", f2.slope}, {"m0_se", f2.slope_se}}},
               {"predamage", c.predamage}};
        write_file_atomic(o.out / "fit.json", fit.dump(2) + "\n");
        fmt::print("brittle-lattice biaxial: {} points, tau0/K0 = {:.4g} +- {:.2g}, m0 = {:.4g} +- {:.2g} -> {}\n", f.n,
                   f.intercept, f.intercept_se, f.slope, f.slope_se, o.out.string());
    }
    RunInfo info;
    info.program = "brittle-lattice";
    info.scene_name = scene.name();
    info.scene_toml = scene.resolved();
    info.seed = c.seed;
    info.wall_time_s = wall;
    info.extra = {{"experiment", "biaxial"}, {"realizations", c.realizations}, {"threads", o.threads}, {"quick", o.quick},
                  {"lattice_nx", c.lattice.nx}, {"lattice_ny", c.lattice.ny}, {"fit", fit}};
    write_sidecar(o.out / "run.json", info);
    const bool stopped = pts.size() < c.ratios.size() * static_cast<std::size_t>(c.realizations);
    return stopped ? static_cast<int>(ExitCode::interrupted) : 0;  // the finished points; --resume adds the others
}

}  // namespace brittle::lattice
