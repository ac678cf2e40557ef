// brittle-penetrate SCENE.toml --out DIR [--sweep FILE.csv] [--set key=value ...]
// brittle-penetrate sweep TABLE.csv --out DIR [--scene BASE.toml] [--workers N] [--row K]
// brittle-penetrate collect DIR
// Depth of penetration of a rigid projectile (§4.2): writes DIR/depth.csv, DIR/force.csv,
// (DIR/history.csv, DIR/sweep.csv), DIR/scene.resolved.toml and the sidecar DIR/run.json.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "brittle/common/Cli.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Signals.hpp"
#include "brittle/common/Sweep.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/penetration/SceneIO.hpp"
#include "brittle/penetration/Sweep.hpp"

namespace {

/// `sweep` and `collect` (issue 10, docs/scenes/sweeps.md): one child run of this
/// program per table row, and the summary of a sweep folder.
int sweep_main(int argc, char** argv) {
    namespace bp = brittle::penetration;
    namespace fs = std::filesystem;
    CLI::App app{"brittle-penetrate sweep/collect: one penetration run per row of a parameter table"};
    app.require_subcommand(1);
    auto* sw = app.add_subcommand("sweep", "run one penetration run per row of a parameter table (CSV)");
    std::string table_path, out, base_scene;
    int workers = 1, row = -1;
    sw->add_option("table", table_path, "sweep table (CSV: scene keys, description, scene)")->required();
    sw->add_option("--out", out, "sweep folder (one row_KKKK folder per row)")->required();
    sw->add_option("--scene", base_scene, "base scene for rows without a `scene` cell");
    sw->add_option("--workers", workers, "rows run at the same time")->check(CLI::Range(1, 1024));
    sw->add_option("--row", row, "run only this row (0-based; e.g. $SLURM_ARRAY_TASK_ID)")->check(CLI::Range(0, 100000000));
    auto* co = app.add_subcommand("collect", "gather the rows of a sweep folder into DIR/summary.csv");
    std::string dir;
    co->add_option("dir", dir, "sweep folder")->required();
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(brittle::ExitCode::config);
    }
    if (co->parsed()) {
        const fs::path p = brittle::sweep::collect(dir, bp::table_sweep_collector());
        std::printf("brittle-penetrate collect: %s\n", p.string().c_str());
        return 0;
    }
    const brittle::sweep::Table table = bp::read_table_sweep(table_path, base_scene);
    brittle::StopRequest stop;
    brittle::sweep::Options o;
    o.program = bp::kSweepProgram;
    o.out = out;
    o.executable = fs::read_symlink("/proc/self/exe");
    o.workers = workers;
    if (row >= 0) o.row = row;
    o.stop_requested = [&stop] { return stop.requested(); };
    o.arguments = [](const brittle::sweep::Row& r, const fs::path& rd) { return bp::table_sweep_arguments(r, rd); };
    const brittle::sweep::Report rep = brittle::sweep::run(table, o);
    return brittle::sweep::report_and_status(bp::kSweepProgram, rep, out, stop.requested());
}

}  // namespace

int main(int argc, char** argv) {
    return brittle::guarded_main("brittle-penetrate", [&]() -> int {
        if (argc > 1 && (std::string(argv[1]) == "sweep" || std::string(argv[1]) == "collect")) return sweep_main(argc, argv);
        namespace bp = brittle::penetration;
        CLI::App app{"brittle-penetrate: depth of a rigid projectile from the cavity-expansion resistance (Section 4.2)"};
        std::string scene_file, out = "out/penetration", sweep;
        std::vector<std::string> overrides;
        app.add_option("scene", scene_file, "scene file (TOML)")->required();
        app.add_option("--out", out, "output folder");
        app.add_option("--sweep", sweep, "CSV of (target, projectile, v_s, mu) rows to run as a batch");
        app.add_option("--set", overrides, "override a scene key: table.key=value");
        try {
            app.parse(argc, argv);
        } catch (const CLI::ParseError& e) {
            return app.exit(e) == 0 ? 0 : static_cast<int>(brittle::ExitCode::config);
        }
        const auto t0 = std::chrono::steady_clock::now();
        brittle::Scene scene = brittle::Scene::load(scene_file, overrides);
        const bp::RunConfig cfg = bp::read_config(scene);
        const std::filesystem::path dir(out);
        std::filesystem::create_directories(dir);
        std::vector<std::string> warnings;
        std::vector<bp::DepthRow> rows;
        if (sweep.empty()) {
            rows = bp::compute_depths(cfg, &warnings);
            bp::write_outputs(cfg, rows, dir);
        } else {
            rows = bp::run_sweep(cfg, sweep, dir, &warnings);
        }
        for (const auto& w : warnings) std::fprintf(stderr, "brittle-penetrate: %s\n", w.c_str());
        scene.write_resolved(dir / "scene.resolved.toml");
        brittle::RunInfo info;
        info.program = "brittle-penetrate";
        info.scene_name = scene.name();
        info.scene_toml = scene.resolved();
        info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        info.extra["model_note"] = bp::kModelNote;
        info.extra["static_form"] = bp::to_string(cfg.static_form);
        info.extra["dynamic_form"] = bp::to_string(cfg.dynamic_form);
        info.extra["warnings"] = warnings;
        info.extra["outputs"] = sweep.empty() ? std::vector<std::string>{"depth.csv", "force.csv"} : std::vector<std::string>{"sweep.csv"};
        brittle::write_sidecar(dir / "run.json", info);
        std::printf("brittle-penetrate: %zu depths (%s) written to %s\n", rows.size(), bp::kModelNote, dir.string().c_str());
        return 0;
    });
}
