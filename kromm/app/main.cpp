// brittle-kromm: Kromm's elastic cavity solution (Appendix B) on a time grid.
//   brittle-kromm SCENE.toml --out DIR [--set table.key=value ...]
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

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::kromm;

namespace {

const char* algorithm_name(Algorithm a) {
    switch (a) {
        case Algorithm::direct: return "direct";
        case Algorithm::fast: return "fast";
        default: return "auto";
    }
}

}  // namespace

int main(int argc, char** argv) {
    return guarded_main("brittle-kromm", [&]() -> int {
        CLI::App app{"brittle-kromm: Kromm's elastic cylindrical cavity, wall at constant velocity (Appendix B)"};
        std::string scene_file, out_dir;
        std::vector<std::string> sets;
        app.add_option("scene", scene_file, "scene TOML file (docs/scenes/kromm.md)")->required();
        app.add_option("--out", out_dir, "output folder")->required();
        app.add_option("--set", sets, "override a scene key: table.key=value");
        if (const auto rc = parse_command_line(app, argc, argv)) return *rc;
        const auto t0 = std::chrono::steady_clock::now();
        Scene scene = Scene::load(scene_file, sets);
        Medium medium;
        const std::string form = scene.string("medium.formulation", "plane_strain", {"plane_strain", "plane_stress"});
        medium.formulation = form == "plane_strain" ? Formulation::plane_strain : Formulation::plane_stress;
        medium.nu = scene.number("medium.nu", 0.25, Range::open(-1.0, 0.5), "1");
        const auto radii = scene.numbers("radii.r_over_a", {1.0, 2.5, 4.0}, Range::any(), "a");
        SolveOptions o;
        o.t_end = scene.number("time.t_end", 10.0, Range::positive(), "a/C_L");
        o.step = scene.number("time.step", 0.01, Range::left_open(0.0, 1.0), "a/C_L");
        o.scheme = scene.string("solver.scheme", "quadratic", scheme_names());
        const std::string alg = scene.string("solver.algorithm", "auto", {"auto", "direct", "fast"});
        o.algorithm = alg == "direct" ? Algorithm::direct : alg == "fast" ? Algorithm::fast : Algorithm::automatic;
        o.allow_inconsistent = scene.boolean("solver.allow_inconsistent", false);
        o.estimate_error = scene.boolean("solver.estimate_error", true);
        const auto every = scene.integer("output.every", 1, 1, 1000000);
        scene.finish();
        if (radii.empty()) throw scene.error("radii.r_over_a", "at least one radius r/a >= 1");
        for (double r : radii) {
            if (!(r >= 1.0)) {  // name the offending element (Scene prints a whole array over several lines)
                const ConfigError e = scene.error("radii.r_over_a", "every radius r/a >= 1 (the medium is outside the cavity)");
                throw ConfigError(e.file(), e.line(), e.key(), format_number(r), e.expected());
            }
        }
        for (double r : radii)
            if (o.t_end < r - 1.0 + 4.0 * o.step)
                throw scene.error("time.t_end", fmt::format("t_end >= r/a - 1 + 4 steps for every radius (r/a = {} "
                                                            "needs t_end >= {})",
                                                            r, r - 1.0 + 4.0 * o.step));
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
                      {"algorithm", algorithm_name(sol.algorithm)},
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
