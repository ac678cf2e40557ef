// brittle-kromm: Kromm's elastic cavity solution (Appendix B) on a time grid.
//   brittle-kromm SCENE.toml --out DIR [--set table.key=value ...]
//   brittle-kromm keys [--markdown]   the key table of the scene (--markdown: between the docs' markers)
// writes DIR/kromm.csv, DIR/scene.resolved.toml and the sidecar DIR/run.json.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "brittle/common/Cli.hpp"
#include "brittle/common/CliParse.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/kromm/Kromm.hpp"
#include "brittle/kromm/SceneIO.hpp"

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::kromm;

int main(int argc, char** argv) {
    return guarded_main("brittle-kromm", [&]() -> int {
        if (argc >= 2 && std::string(argv[1]) == "keys") {
            CLI::App keys{"brittle-kromm keys: the key tables of the scene, from the keys' declarations"};
            bool markdown = false;
            keys.add_flag("--markdown", markdown, "the key table of docs/scenes/kromm.md");
            if (const auto rc = parse_command_line(keys, argc - 1, argv + 1)) return *rc;
            if (markdown) std::cout << "<!-- keys:kromm begin -->\n" << keys_markdown() << "<!-- keys:kromm end -->\n";
            else std::cout << keys_markdown();
            return 0;
        }
        CLI::App app{"brittle-kromm: Kromm's elastic cylindrical cavity, wall at constant velocity (Appendix B)"};
        std::string scene_file, out_dir;
        std::vector<std::string> sets;
        app.add_option("scene", scene_file, "scene TOML file (docs/scenes/kromm.md)")->required();
        app.add_option("--out", out_dir, "output folder")->required();
        app.add_option("--set", sets, "override a scene key: table.key=value");
        if (const auto rc = parse_command_line(app, argc, argv)) return *rc;
        const auto t0 = std::chrono::steady_clock::now();
        Scene scene = Scene::load(scene_file, sets);
        const KrommScene k = read_scene(scene);
        const Medium& medium = k.medium;
        const std::vector<double>& radii = k.radii;
        const SolveOptions& o = k.solve;
        const auto every = k.every;
        const auto sol = solve(medium, radii, o);
        for (const auto& w : sol.warnings) std::cerr << "brittle-kromm: warning: " << w << "\n";

        const fs::path dir(out_dir);
        fs::create_directories(dir);
        CsvWriter csv(dir / "kromm.csv", {"r_over_a", "t_CL_over_a", "u_CL_over_a_adot", "v_over_adot",
                                          "sigma_r_over_rhoCLadot", "sigma_theta_over_rhoCLadot"});
        for (const auto& s : sol.series)
            for (std::size_t j = 0; j < s.t.size(); ++j)
                if (j % static_cast<std::size_t>(every) == 0 || j + 1 == s.t.size())
                    csv.row(std::vector<double>{s.r_over_a, s.t[j], s.u[j], s.v[j], s.sigma_r[j], s.sigma_theta[j]});
        csv.commit();
        scene.write_resolved(dir / "scene.resolved.toml");

        RunInfo info;
        info.program = "brittle-kromm";
        info.scene_name = scene.name();
        info.scene_toml = scene.resolved();
        nlohmann::json jumps = nlohmann::json::array();
        for (double r : radii) {
            const auto J = front_jump(medium, r);
            jumps.push_back({{"r_over_a", r}, {"t_arrival", J.t_arrival}, {"v_over_adot", J.v},
                             {"sigma_r_over_rhoCLadot", J.sigma_r}, {"sigma_theta_over_rhoCLadot", J.sigma_theta}});
        }
        info.extra = {{"scheme", sol.scheme},
                      {"declared_order", sol.order},
                      {"step_a_over_CL", sol.step},
                      {"algorithm", std::string(kAlgorithmChoices.name(sol.algorithm))},
                      {"nu_2d", medium.nu_2d()},
                      {"error_estimate", sol.error_estimate},
                      {"error_estimate_method", "Richardson: max |w_h - w_2h| / (2^p - 1) over nodes, fields, radii"},
                      {"stress_unit", "rho C_L a_dot (tension positive)"},
                      {"front_jumps", jumps},
                      {"warnings", sol.warnings}};
        info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        info.extra["wall_time_s"] = info.wall_time_s;
        write_sidecar(dir / "run.json", info);
        fmt::print("brittle-kromm: scheme {} (order {}), h = {}, {} radii, error estimate {:.3g} -> {}\n", sol.scheme,
                   sol.order, sol.step, radii.size(), sol.error_estimate, (dir / "kromm.csv").string());
        return 0;
    });
}
