// Rate sweeps of the continuum cavity model: the row's command line and its summary
// line (from the run's sidecar).  Format: docs/scenes/sweeps.md.
#include "brittle/continuum/Sweep.hpp"

#include "brittle/common/Writers.hpp"

namespace brittle::continuum {
namespace fs = std::filesystem;

sweep::Table read_table_sweep(const fs::path& file, const fs::path& base_scene) {
    return sweep::read_deterministic_table(file, base_scene, "the continuum model");
}

std::vector<std::string> table_sweep_arguments(const sweep::Row& r, const fs::path& row_dir) {
    return sweep::scene_arguments(r, row_dir);
}

const std::vector<std::string>& table_sweep_columns() {
    static const std::vector<std::string> c{"adot_over_CL", "sigma_r_over_K0", "xD", "xC",
                                            "converged", "iterations", "residual", "mass_integral"};
    return c;
}

sweep::Collector table_sweep_collector() {
    sweep::Collector c;
    c.columns = table_sweep_columns();
    c.summarize = [](const fs::path& rd, const std::string& status, const nlohmann::json&) {
        const CsvCell empty{std::string{}};
        std::vector<CsvCell> line(table_sweep_columns().size(), empty);
        if (status == "failed") {  // the front iteration did not give an answer (or the scene was refused)
            line[4] = std::int64_t{0};
            return std::vector<std::vector<CsvCell>>{line};
        }
        // run.json of brittle-cavity: "cavity" holds the single-rate report (report_json, brittle_cavity.cpp)
        const nlohmann::json info = sweep::read_json_or_null(rd / "run.json");
        if (!info.is_object() || !info.contains("cavity") || !info["cavity"].is_object()) return std::vector<std::vector<CsvCell>>{};
        const nlohmann::json& j = info["cavity"];
        auto num = [&](const char* k) -> CsvCell {
            return j.contains(k) && j[k].is_number() ? CsvCell{j[k].get<double>()} : empty;
        };
        line = {num("adot_over_CL"), num("sigma_r_over_K0"), num("xD"), num("xC"),
                CsvCell{std::int64_t{j.value("converged", false) ? 1 : 0}},
                CsvCell{j.value("iterations", std::int64_t{0})}, num("residual"), num("mass_integral")};
        return std::vector<std::vector<CsvCell>>{line};
    };
    return c;
}

}  // namespace brittle::continuum
