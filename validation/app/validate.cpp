// brittle-validate: runs the validation cases and writes DIR/index.html + DIR/summary.json.
//   brittle-validate [SCENE] [--quick|--full] [--case GLOB] --out DIR [--list] [--estimate]
//   brittle-validate keys [--markdown]   the key table of the scene (--markdown: between the docs' markers)
// Exit 0 when every check passes (cases that are "not available" do not fail unless
// --require-all), 1 when a check fails or a case throws, 2 on a bad option/scene.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "brittle/common/Cli.hpp"
#include "brittle/common/CliParse.hpp"
#include "brittle/common/Progress.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/validation/Answers.hpp"
#include "brittle/validation/DataDir.hpp"
#include "brittle/validation/Registry.hpp"
#include "brittle/validation/ReportScene.hpp"
#include "brittle/validation/Report.hpp"

namespace {

#ifndef BRITTLE_GNUPLOT
#define BRITTLE_GNUPLOT "gnuplot"
#endif

}  // namespace

int main(int argc, char** argv) {
    return brittle::guarded_main("brittle-validate", [&]() -> int {
        namespace v = brittle::validation;
        if (argc >= 2 && std::string(argv[1]) == "keys") {
            CLI::App keys{"brittle-validate keys: the key tables of the scene, from the keys' declarations"};
            bool markdown = false;
            keys.add_flag("--markdown", markdown, "the key table of docs/scenes/validation.md");
            if (const auto rc = brittle::parse_command_line(keys, argc - 1, argv + 1)) return *rc;
            const std::string table = brittle::schema::markdown(v::ReportScene{});
            if (markdown) std::printf("<!-- keys:validation begin -->\n%s<!-- keys:validation end -->\n", table.c_str());
            else std::fputs(table.c_str(), stdout);
            return 0;
        }
        CLI::App app{"brittle-validate: simulated against analytical tractions, one report"};
        std::string scene_file, out_dir, case_glob, gnuplot;
        std::string answers_dir;
        std::optional<std::filesystem::path> data_dir;
        bool quick = false, full = false, list = false, estimate = false, require_all = false;
        std::vector<std::string> overrides;
        app.add_option("scene", scene_file, "scene file (TOML, optional; keys in docs/scenes/validation.md)");
        app.add_flag("--quick", quick, "the ctest size (default)");
        app.add_flag("--full", full, "the report size");
        app.add_option("--case", case_glob, "cases to run: shell glob(s), comma-separated (default: all)");
        app.add_option("--out", out_dir, "output folder for index.html, summary.json and the case folders");
        app.add_option("--set", overrides, "override a scene key: table.key=value");
        app.add_option("--gnuplot", gnuplot, "gnuplot executable (default: the one found at configure time)");
        app.add_flag("--list", list, "list the cases and exit");
        app.add_flag("--estimate", estimate, "print the estimated wall time of the selected cases and exit");
        app.add_option("--data", data_dir,
                       "the suite's data folder (material_parameters.json; default: share/brittle/data beside bin/, "
                       "or bin/data)");
        app.add_flag("--require-all", require_all, "fail (exit 1) also when a case is not available");
        app.add_option("--write-answers", answers_dir,
                       "also write each case's answer file <case>.json into this folder (target update-validation-answers)");
        if (const auto rc = brittle::parse_command_line(app, argc, argv)) return *rc;
        if (quick && full) throw brittle::ConfigError("command line", 0, "--quick/--full", "both", "at most one of them");

        brittle::Scene scene = scene_file.empty() ? brittle::Scene::parse(v::kDefaultScene, "<embedded validation scene>", overrides)
                                                  : brittle::Scene::load(scene_file, overrides);
        v::ReportScene report;
        brittle::schema::read(scene, report);
        scene.finish();
        if (quick) report.size = v::RunSize::quick;
        if (full) report.size = v::RunSize::full;
        if (case_glob.empty()) case_glob = report.cases;
        const v::RunSize size = report.size;
        const std::string size_name = v::to_string(size);

        auto cases = v::select_cases(case_glob);
        if (list) {
            for (const auto& c : cases) fmt::print("{:24} {}\n", c->name(), c->title());
            return 0;
        }
        double total_estimate = 0.0;
        for (const auto& c : cases) total_estimate += c->estimated_seconds(size);
        if (estimate) {
            for (const auto& c : cases)
                fmt::print("{:24} ~{}\n", c->name(), brittle::format_duration(c->estimated_seconds(size)));
            fmt::print("total ~{} ({} run, one core)\n", brittle::format_duration(total_estimate), v::to_string(size));
            return 0;
        }
        if (out_dir.empty()) throw brittle::ConfigError("command line", 0, "--out", "", "an output folder");
        if (gnuplot.empty()) gnuplot = BRITTLE_GNUPLOT;

        const auto t0 = std::chrono::steady_clock::now();
        std::fprintf(stderr, "brittle-validate: %zu case(s), %s size, estimated %s\n", cases.size(), size_name.c_str(),
                     brittle::format_duration(total_estimate).c_str());
        std::vector<v::CaseOutcome> outcomes;
        v::Memo memo;  // lattice runs etc. shared between the cases of this run
        const v::DataDir data = v::find_data_dir(data_dir, v::executable_dir(argv[0]));
        if (data_dir && !std::filesystem::exists(data.path / "material_parameters.json"))
            throw brittle::ConfigError("command line", 0, "--data", data.path.string(),
                                       "a folder holding material_parameters.json (the suite's data/)");
        memo.get<v::DataDir>(v::kDataDirKey, [&] { return data; });
        for (std::size_t k = 0; k < cases.size(); ++k) {
            std::fprintf(stderr, "[%zu/%zu] %s ...\n", k + 1, cases.size(), cases[k]->name().c_str());
            outcomes.push_back(v::run_case(*cases[k], size, memo));
            const auto& o = outcomes.back();
            std::size_t pass = 0;
            for (const auto& c : o.result.checks) pass += c.pass() ? 1 : 0;
            std::fprintf(stderr, "[%zu/%zu] %s: %s, %zu/%zu checks pass, %s%s\n", k + 1, cases.size(), o.name.c_str(),
                         o.status().c_str(), pass, o.result.checks.size(), brittle::format_duration(o.wall_s).c_str(),
                         o.result.unavailable ? (" — not available: " + *o.result.unavailable).c_str()
                                              : (o.error ? (" — " + *o.error).c_str() : ""));
        }
        v::ReportOptions opt;
        opt.out = out_dir;
        opt.size = size;
        opt.gnuplot = gnuplot;
        const int bad_plots = v::write_report(opt, outcomes);
        scene.write_resolved(std::filesystem::path(out_dir) / "scene.resolved.toml");
        brittle::RunInfo info;
        info.program = "brittle-validate";
        info.scene_name = scene.name();
        info.scene_toml = scene.resolved();
        info.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        info.extra = v::summary_json(outcomes, size);
        brittle::write_sidecar(std::filesystem::path(out_dir) / "validate.json", info);

        if (!answers_dir.empty()) {
            std::filesystem::create_directories(answers_dir);
            for (const auto& o : outcomes) {
                const auto file = std::filesystem::path(answers_dir) / (o.name + ".json");
                brittle::write_file_atomic(file, v::answer_json(o).dump(2) + "\n");
                std::fprintf(stderr, "brittle-validate: wrote %s (review with git diff)\n", file.string().c_str());
            }
        }
        const bool ok = v::all_passed(outcomes);
        std::size_t na = 0;
        for (const auto& o : outcomes) na += o.result.unavailable ? 1 : 0;
        std::fprintf(stderr, "brittle-validate: %s; %zu case(s) not available; %d plot(s) missing; report %s/index.html\n",
                     ok ? "all checks pass" : "CHECKS FAIL", na, bad_plots, out_dir.c_str());
        if (!answers_dir.empty()) return 0;  // answers record what is; the diff is reviewed
        if (!ok || bad_plots > 0) return static_cast<int>(brittle::ExitCode::failure);
        if (require_all && na > 0) return static_cast<int>(brittle::ExitCode::failure);
        return 0;
    });
}
