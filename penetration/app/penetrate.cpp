// brittle-penetrate SCENE.toml --out DIR [--sweep FILE.csv] [--set key=value ...]
// brittle-penetrate sweep TABLE.csv --out DIR [--scene BASE.toml] [--workers N] [--row K]
// brittle-penetrate collect DIR
// brittle-penetrate keys [--markdown]    the key tables of the scene (--markdown: between the docs' markers)
// Depth of penetration of a rigid projectile (§4.2): writes DIR/depth.csv, DIR/force.csv,
// (DIR/history.csv, DIR/sweep.csv), DIR/scene.resolved.toml and the sidecar DIR/run.json.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "brittle/common/Cli.hpp"
#include "brittle/common/CliParse.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/common/SweepCli.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/penetration/SceneIO.hpp"
#include "brittle/penetration/Sweep.hpp"

int main(int argc, char** argv) {
    return brittle::guarded_main("brittle-penetrate", [&]() -> int {
        namespace bp = brittle::penetration;
        if (brittle::sweep::is_sweep_command(argc, argv))
            return brittle::sweep::cli_main({bp::kSweepProgram, "one penetration run per row of a parameter table",
                                             "scene keys, description, scene", bp::read_table_sweep,
                                             bp::table_sweep_arguments, bp::table_sweep_collector},
                                            argc, argv);
        if (argc >= 2 && std::string(argv[1]) == "keys") {
            CLI::App keys{"brittle-penetrate keys: the key tables of the scene, from the keys' declarations"};
            bool markdown = false;
            keys.add_flag("--markdown", markdown, "the key tables of docs/scenes/penetration.md");
            if (const auto rc = brittle::parse_command_line(keys, argc - 1, argv + 1)) return *rc;
            const std::string tables = bp::keys_markdown();
            if (markdown) std::printf("<!-- keys:penetration begin -->\n%s<!-- keys:penetration end -->\n", tables.c_str());
            else std::fputs(tables.c_str(), stdout);
            return 0;
        }
        CLI::App app{"brittle-penetrate: depth of a rigid projectile from the cavity-expansion resistance (Section 4.2)"};
        std::string scene_file, out = "out/penetration", sweep;
        std::vector<std::string> overrides;
        app.add_option("scene", scene_file, "scene file (TOML)")->required();
        app.add_option("--out", out, "output folder");
        app.add_option("--sweep", sweep, "CSV of (target, projectile, v_s, mu) rows to run as a batch");
        app.add_option("--set", overrides, "override a scene key: table.key=value");
        if (const auto rc = brittle::parse_command_line(app, argc, argv)) return *rc;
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
