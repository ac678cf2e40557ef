// Parameter sweeps of penetration runs: the row's command line and its summary lines
// (the rows of its depth.csv).  Format: docs/scenes/sweeps.md.
#include "brittle/penetration/Sweep.hpp"

#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"

namespace brittle::penetration {
namespace fs = std::filesystem;

sweep::Table read_table_sweep(const fs::path& file, const fs::path& base_scene) {
    return sweep::read_deterministic_table(file, base_scene, "the penetration model");
}

std::vector<std::string> table_sweep_arguments(const sweep::Row& r, const fs::path& row_dir) {
    return sweep::scene_arguments(r, row_dir);
}

const std::vector<std::string>& table_sweep_columns() {
    static const std::vector<std::string> c{"model", "mu", "v_s_m_s", "depth_m", "abs_error_m",
                                            "target", "projectile", "warnings"};
    return c;
}

sweep::Collector table_sweep_collector() {
    sweep::Collector c;
    c.columns = table_sweep_columns();
    c.summarize = [](const fs::path& rd, const std::string& status, const nlohmann::json&) {
        std::vector<std::vector<CsvCell>> lines;
        if (status != "done" || !fs::exists(rd / "depth.csv")) return lines;
        // depth.csv of write_outputs (SceneIO.cpp): v_s, depth_m, model, mu, abs_error_m, target, projectile, warnings
        const CsvTable t = read_csv(rd / "depth.csv");
        const std::size_t iv = t.column("v_s"), id = t.column("depth_m"), im = t.column("model"), imu = t.column("mu"),
                          ie = t.column("abs_error_m"), it = t.column("target"), ip = t.column("projectile"),
                          iw = t.column("warnings");
        for (std::size_t r = 0; r < t.rows.size(); ++r)
            lines.push_back({t.text(r, im), t.number(r, imu), t.number(r, iv), t.number(r, id), t.number(r, ie),
                             t.text(r, it), t.text(r, ip), t.text(r, iw)});
        return lines;
    };
    return c;
}

}  // namespace brittle::penetration
