// Parameter sweeps of lattice runs: the lattice's command line per row and its summary;
// the table, row folders, markers, workers and collect are common's (common/Sweep.hpp).
// Format and files: docs/scenes/lattice_sweep.md, docs/scenes/sweeps.md.
#include "brittle/lattice/Sweep.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace brittle::lattice {
namespace fs = std::filesystem;

namespace {

/// Program name in the markers ("brittle-lattice sweep row").
constexpr const char* kProgram = "brittle-lattice";
/// The checkpoint folder inside a run folder (docs/scenes/lattice_checkpoint.md).
constexpr const char* kCheckpointFolder = "checkpoint";

/// The scene key that holds the seed of the scene's experiment.
std::string seed_key(const SweepRow& r) {
    std::vector<std::string> sets;
    for (const auto& [k, v] : r.sets) sets.push_back(k + "=" + v);
    Scene s = Scene::load(r.scene, sets);
    return s.string("experiment", "cavity", {}) + ".seed";
}

/// The lattice's columns of summary.csv (between the table's and wall_time_s, message).
const std::vector<std::string>& lattice_columns() {
    static const std::vector<std::string> c{"peak_sigma_r_over_K0", "delta_a_at_peak_over_lc",
                                            "final_sigma_r_over_K0", "final_delta_a_over_lc", "particles", "steps"};
    return c;
}

/// One summary line of a lattice row: the peak and the last row of the ensemble-mean traction
/// (traction_mean.csv, kTractionMeanColumns; blank for a scene without one) and the size of
/// realization 0 (run.json).
std::vector<std::vector<CsvCell>> summarize_row(const fs::path& rd, const std::string& status) {
    if (status != "done") return {};
    std::int64_t particles = 0, steps = 0;
    const fs::path traction = rd / "traction_mean.csv";
    const std::vector<TractionMeanPoint> mean =
        fs::exists(traction) ? run::read_rows_csv<TractionMeanPoint>(traction, kTractionMeanColumns) : std::vector<TractionMeanPoint>{};
    const nlohmann::json info = sweep::read_json_or_null(rd / "run.json");
    // the sidecar (sidecar_json, Writers.hpp) holds the run's `extra` at its top level
    if (info.is_object() && info.contains("runs") && info["runs"].is_array() && !info["runs"].empty()) {
        particles = info["runs"][0].value("particles", std::int64_t{0});
        steps = info["runs"][0].value("steps", std::int64_t{0});
    }
    std::vector<CsvCell> row;
    if (const TractionMeanPoint* peak = run::max_row<TractionMeanPoint>(kTractionMeanColumns, mean, "sigma_r_over_K0_mean")) {
        row = {CsvCell{peak->mean}, CsvCell{peak->delta_a_over_lc}, CsvCell{mean.back().mean}, CsvCell{mean.back().delta_a_over_lc}};
    } else {
        row.assign(4, CsvCell{std::string{}});
    }
    row.emplace_back(particles);
    row.emplace_back(steps);
    return {row};
}

}  // namespace

SweepTable read_sweep_table(const fs::path& file, const fs::path& base_scene) {
    return sweep::read_table(file, base_scene);
}

fs::path sweep_row_dir(const fs::path& out, int index) { return sweep::row_dir(out, index); }

std::vector<std::string> sweep_row_arguments(const SweepRow& r, const SweepOptions& o) {
    std::vector<std::string> a{"run"};
    for (auto& s : sweep::scene_arguments(r, sweep_row_dir(fs::absolute(o.out), r.index))) a.push_back(std::move(s));
    if (!r.seed.empty()) {
        a.push_back("--set");
        a.push_back(seed_key(r) + "=" + r.seed);
    }
    if (!r.realizations.empty()) {
        a.push_back("--realizations");
        a.push_back(r.realizations);
    }
    a.push_back("--threads");
    a.push_back(std::to_string(o.threads));
    if (o.quick) a.push_back("--quick");
    a.push_back("--no-progress");  // the sweep prints one line for all rows
    return a;
}

std::optional<std::vector<std::string>> sweep_resume_arguments(const fs::path& row_dir, const SweepOptions& o) {
    // a row stopped mid-run left checkpoints (docs/scenes/lattice_checkpoint.md):
    // DIR/checkpoint/run.json and at least one DIR/checkpoint/realization_NNN/checkpoint.G.bin
    const fs::path ck = row_dir / kCheckpointFolder;
    std::error_code ec;
    if (!fs::is_regular_file(ck / "run.json", ec)) return std::nullopt;
    bool any = false;
    for (fs::recursive_directory_iterator it(ck, ec), end; !ec && it != end; it.increment(ec))
        if (it->is_regular_file() && it->path().extension() == ".bin") any = true;
    if (!any) return std::nullopt;
    return std::vector<std::string>{"run", "--resume", row_dir.string(), "--threads", std::to_string(o.threads), "--no-progress"};
}

SweepReport run_sweep(const SweepTable& table, const SweepOptions& o) {
    sweep::Options so;
    so.program = kProgram;
    so.out = o.out;
    so.executable = o.executable;
    so.workers = o.workers;
    so.row = o.row;
    so.progress = o.progress;
    so.stop_requested = o.stop_requested;
    so.arguments = [&o](const SweepRow& r, const fs::path&) { return sweep_row_arguments(r, o); };
    so.resume = [&o](const SweepRow&, const fs::path& dir) { return sweep_resume_arguments(dir, o); };
    return sweep::run(table, so);
}

std::vector<std::string> summary_columns(const std::vector<std::string>& scene_keys) {
    return sweep::summary_columns(scene_keys, lattice_columns());
}

fs::path collect_sweep(const fs::path& dir) {
    sweep::Collector c;
    c.columns = lattice_columns();
    c.summarize = [](const fs::path& rd, const std::string& status, const nlohmann::json&) {
        return summarize_row(rd, status);
    };
    return sweep::collect(dir, c);
}

}  // namespace brittle::lattice
