// Dispatch of the tests of the book (`experiment = ...` in a scene) and their outputs.
#include "brittle/lattice/experiments/Experiments.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Output.hpp"
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/Biaxial.hpp"
#include "brittle/lattice/experiments/ConcreteImpact.hpp"
#include "brittle/lattice/experiments/ElasticTransition.hpp"
#include "brittle/lattice/experiments/PlateImpact.hpp"
#include "brittle/lattice/experiments/TaylorImpact.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {
namespace {

/// run.json's realization of the deterministic MD runs (no disorder realization).
constexpr std::int64_t kNoRealization = -1;
/// Quick Appendix D run: 40 t0 with the long-time fit from 8 t0 (the test's settings).
constexpr double kQuickTransitionT0 = 40.0, kQuickTransitionFit = 8.0;

/// NaN-safe JSON number (null when not finite).
nlohmann::json num(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

RunInfo base_info(const Scene& scene, std::uint64_t seed, double wall) {
    RunInfo info;
    info.program = "brittle-lattice";
    info.scene_name = scene.name();
    info.scene_toml = scene.resolved();
    info.seed = seed;
    info.realization = 0;
    info.wall_time_s = wall;
    return info;
}

/// What every runner does before it runs: the output folder and its scene.resolved.toml
/// (kept on --resume: the interrupted run's, which the resumed one read).
fs::path prepare_output(const Scene& scene, const RunControl& o) {
    const fs::path out(o.out);
    fs::create_directories(out);
    if (!o.resuming() || !fs::exists(out / "scene.resolved.toml")) scene.write_resolved(out / "scene.resolved.toml");
    return out;
}

/// run.json: the run's identity plus the experiment's summary and the --quick flag.
void write_run_json(const fs::path& out, const Scene& scene, std::uint64_t seed, std::int64_t realization, double wall,
                    nlohmann::json summary, bool quick) {
    RunInfo info = base_info(scene, seed, wall);
    std::ifstream resolved(out / "scene.resolved.toml");  // prepare_output's: the same text on --resume
    if (resolved) info.scene_toml.assign(std::istreambuf_iterator<char>(resolved), std::istreambuf_iterator<char>());
    info.realization = realization;
    info.extra = std::move(summary);
    info.extra["quick"] = quick;
    write_sidecar(out / "run.json", info);
}

}  // namespace

int run_elastic_transition_scene(Scene& scene, const RunControl& o) {
    ElasticTransitionConfig c = read_elastic_transition_config(scene);
    scene.finish();
    if (o.quick) {
        c.lattice.nx = std::min(c.lattice.nx, 21);
        c.lattice.ny = std::min(c.lattice.ny, 61);
        c.t_end_over_t0 = std::min(c.t_end_over_t0, kQuickTransitionT0);
        c.long_fit_from_over_t0 = std::min(c.long_fit_from_over_t0, kQuickTransitionFit);
        schema::record(scene, c);  // the resolved scene holds the quick variant that runs
    }
    c.threads = o.threads;
    const fs::path out = prepare_output(scene, o);
    const ElasticTransitionResult r = run_elastic_transition(c, o);
    if (run::resumable(r.stop_reason)) return static_cast<int>(ExitCode::interrupted);  // outputs on --resume
    run::write_rows_csv(out / "history.csv", kElasticTransitionHistoryTable, r.history);
    const nlohmann::json summary = {{"experiment", "elastic_transition"},
                  {"nx", c.lattice.nx},
                  {"ny", c.lattice.ny},
                  {"alpha_l", c.lattice.alpha_l},
                  {"beta_l", c.lattice.beta_l},
                  {"rate", c.rate},
                  {"t0", r.t0},
                  {"E_st", num(r.E_st)},
                  {"E_lt", num(r.E_lt)},
                  {"nu_lt", num(r.nu_lt)},
                  {"t_transition", num(r.t_transition)},
                  {"t_transition_over_t0", num(r.t_transition / r.t0)},
                  {"C11", r.C11},
                  {"E_born", r.E_born},
                  {"nu_born", r.nu_born},
                  {"steps", r.steps},
                  {"particles", r.particles}};
    write_run_json(out, scene, c.seed, static_cast<std::int64_t>(c.realization), r.wall_time_s, summary, o.quick);
    fmt::print("brittle-lattice elastic_transition: E_st {:.4g}, E_lt {:.4g} (Born E^(eps) {:.4g}, C11 {:.4g}), nu_lt {:.4g}, "
               "t_transition/t0 {:.3g}, {:.2f} s -> {}\n",
               r.E_st, r.E_lt, r.E_born, r.C11, r.nu_lt, r.t_transition / r.t0, r.wall_time_s, out.string());
    return 0;
}

int run_concrete_impact_scene(Scene& scene, const RunControl& o) {
    ConcreteImpactConfig c = read_concrete_impact_config(scene);
    scene.finish();
    if (o.quick) {
        c = quick_concrete(c);
        schema::record(scene, c);  // the resolved scene holds the quick variant that runs
    }
    c.threads = o.threads;
    const fs::path out = prepare_output(scene, o);
    const ConcreteImpactResult r = run_concrete_impact(c, o);
    if (run::resumable(r.stop_reason)) return static_cast<int>(ExitCode::interrupted);  // outputs on --resume
    write_concrete_impact(out, r);
    write_run_json(out, scene, c.seed, 0, r.wall_time_s, concrete_summary_json(c, r), o.quick);
    fmt::print("brittle-lattice concrete_impact: v_P {:.4g} C_L, broken links {} ({:.3g} %), momentum {:.3g}, "
               "damaged-band width {:.3g} of the target, {:.2f} s -> {}\n",
               c.v_over_CL, r.broken_links, 100.0 * r.damage, r.momentum_y, r.damaged_band_fraction, r.wall_time_s,
               out.string());
    return 0;
}

namespace {

int run_taylor_scene(Scene& scene, const RunControl& o) {
    TaylorConfig c = read_taylor_config(scene);
    scene.finish();
    if (o.quick) {
        c = quick_taylor(c);
        schema::record(scene, c);  // the resolved scene holds the quick variant that runs
    }
    c.threads = o.threads;
    const fs::path out = prepare_output(scene, o);
    OutputFolder folder(out, true, o.resuming());  // the tables and snapshots the run publishes
    const TaylorResult r = run_taylor(c, folder.attach(o));
    folder.finish();
    if (run::resumable(r.stop_reason)) return static_cast<int>(ExitCode::interrupted);  // outputs on --resume
    write_run_json(out, scene, 0, kNoRealization, r.wall_time_s, taylor_summary_json(c, r), o.quick);
    fmt::print("brittle-lattice taylor: {} x {} at {:.4g} C_L: L1/L0 {:.4g}, {} fragments (largest {}), disturbance velocity {:.4g} "
               "(C_L = 9), energy drift {:.2g}, {:.2f} s -> {}\n",
               c.nx, c.ny, c.striking_v_over_CL(), r.L1 / r.L0, r.fragment_sizes.size(), r.fragment_sizes.empty() ? 0 : r.fragment_sizes.front(),
               r.c_disturbance, r.energy_drift, r.wall_time_s, out.string());
    return 0;
}

int run_plate_scene(Scene& scene, const RunControl& o) {
    PlateImpactConfig c = read_plate_impact_config(scene);
    scene.finish();
    if (o.quick) {
        c = quick_plate_impact(c);
        schema::record(scene, c);  // the resolved scene holds the quick variant that runs
    }
    c.threads = o.threads;
    const fs::path out = prepare_output(scene, o);
    OutputFolder folder(out, true, o.resuming());  // the tables and snapshots the run publishes
    const PlateImpactResult r = run_plate_impact(c, folder.attach(o));
    folder.finish();
    if (run::resumable(r.stop_reason)) return static_cast<int>(ExitCode::interrupted);  // outputs on --resume
    const nlohmann::json summary = plate_summary_json(c, r);
    write_run_json(out, scene, 0, kNoRealization, r.wall_time_s, summary, o.quick);
    fmt::print("brittle-lattice plate_impact: {} m/s: peak sigma_y P1 {:.4g} GPa, p_m {:.4g} GPa, shock velocity {:.4g} m/s, "
               "spall at {:.3g} r0 from the free surface (flyer {:.3g} r0), {:.2f} s -> {}\n",
               c.v_m_s, summary["peak_sigma_y_GPa"][0].get<double>(), summary["p_m_GPa"].get<double>(),
               summary["shock_velocity_m_s"].get<double>(), r.spall_depth, r.flyer_thickness, r.wall_time_s, out.string());
    return 0;
}

}  // namespace

namespace {

/// The key table of an MD test: its [md] keys (describe_lj_test_md), then its own.
template <class C>
std::string md_test_key_table(C c) {
    schema::MarkdownTable m;
    describe_lj_test_md(m, c.md, c.bond_cutoff);
    describe(m, c);
    return m.markdown();
}

/// Each experiment of `brittle-lattice run`: its name, its keys' table and its scene runner.
class CavityExperiment final : public Experiment {
    std::string_view name() const override { return "cavity"; }
    std::string key_table() const override { return schema::markdown(CavityConfig{}); }
    void read(Scene& s) const override { read_cavity_config(s); }
    int run(Scene& s, const RunControl& c) const override { return run_cavity_scene(s, c); }
    int realizations(const RunControl& c) const override { return c.realizations; }
};
class TensionExperiment final : public Experiment {
    std::string_view name() const override { return "tension"; }
    std::string key_table() const override { return schema::markdown(tension_scene_defaults()); }
    void read(Scene& s) const override {
        read_tension_config(s);
        s.integer("tension.first_realization", 0, 0);  // read by the run (realizations first …)
    }
    int run(Scene& s, const RunControl& c) const override { return run_tension_scene(s, c); }
    int realizations(const RunControl& c) const override { return c.realizations; }
};
class BiaxialExperiment final : public Experiment {
    std::string_view name() const override { return "biaxial"; }
    std::string key_table() const override { return schema::markdown(BiaxialConfig{}); }
    void read(Scene& s) const override { read_biaxial_config(s); }
    int run(Scene& s, const RunControl& c) const override { return run_biaxial_scene(s, c); }
    std::string checkpoint_folder(std::uint64_t) const override { return "points"; }  // the run's finished points
};
class ConcreteImpactExperiment final : public Experiment {
    std::string_view name() const override { return "concrete_impact"; }
    std::string key_table() const override { return schema::markdown(ConcreteImpactConfig{}); }
    void read(Scene& s) const override { read_concrete_impact_config(s); }
    int run(Scene& s, const RunControl& c) const override { return run_concrete_impact_scene(s, c); }
};
class ElasticTransitionExperiment final : public Experiment {
    std::string_view name() const override { return "elastic_transition"; }
    std::string key_table() const override { return schema::markdown(ElasticTransitionConfig{}); }
    void read(Scene& s) const override { read_elastic_transition_config(s); }
    int run(Scene& s, const RunControl& c) const override { return run_elastic_transition_scene(s, c); }
    // one specimen, whichever `realization` it is: one folder
    std::string checkpoint_folder(std::uint64_t) const override { return Experiment::checkpoint_folder(0); }
};
class TaylorExperiment final : public Experiment {
    std::string_view name() const override { return "taylor"; }
    std::string key_table() const override { return md_test_key_table(TaylorConfig{}); }
    void read(Scene& s) const override { read_taylor_config(s); }
    int run(Scene& s, const RunControl& c) const override { return run_taylor_scene(s, c); }
};
class PlateImpactExperiment final : public Experiment {
    std::string_view name() const override { return "plate_impact"; }
    std::string key_table() const override { return md_test_key_table(PlateImpactConfig{}); }
    void read(Scene& s) const override { read_plate_impact_config(s); }
    int run(Scene& s, const RunControl& c) const override { return run_plate_scene(s, c); }
};

const CavityExperiment kCavity;
const TensionExperiment kTension;
const BiaxialExperiment kBiaxial;
const ConcreteImpactExperiment kConcreteImpact;
const ElasticTransitionExperiment kElasticTransition;
const TaylorExperiment kTaylor;
const PlateImpactExperiment kPlateImpact;

/// The registry: every experiment `brittle-lattice run` dispatches to, in the order of its docs.
constexpr const Experiment* kRegistry[] = {&kCavity,          &kTension, &kBiaxial,     &kConcreteImpact,
                                           &kElasticTransition, &kTaylor, &kPlateImpact};

}  // namespace

std::span<const Experiment* const> experiments() { return kRegistry; }

std::vector<std::string> experiment_names() {
    std::vector<std::string> n;
    for (const Experiment* e : kRegistry) n.emplace_back(e->name());
    return n;
}

const Experiment& find_experiment(std::string_view name) {
    for (const Experiment* e : kRegistry)
        if (e->name() == name) return *e;
    throw Error(fmt::format("lattice: unknown experiment '{}' (one of: {})", name, fmt::join(experiment_names(), ", ")));
}

}  // namespace brittle::lattice
