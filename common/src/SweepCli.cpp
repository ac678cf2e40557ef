// The shared sweep/collect subcommands of the thin executables (SweepCli.hpp).
#include "brittle/common/CliParse.hpp"
#include "brittle/common/SweepCli.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <string_view>

#include "brittle/common/Error.hpp"
#include "brittle/common/Signals.hpp"

namespace brittle::sweep {
namespace {
/// Upper bound of --workers (rows run at once): far beyond any node, a guard against typos.
constexpr int kMaxWorkers = 1024;
/// Upper bound of --row (0-based): a table larger than this is not a sweep one writes by hand.
constexpr int kMaxRow = 100000000;
}  // namespace

bool is_sweep_command(int argc, char** argv) {
    if (argc < 2) return false;
    const std::string_view c = argv[1];
    return c == "sweep" || c == "collect";
}

int cli_main(const CliSpec& spec, int argc, char** argv) {
    namespace fs = std::filesystem;
    CLI::App app{spec.program + " sweep/collect: " + spec.description};
    app.require_subcommand(1);
    auto* sw = app.add_subcommand("sweep", "run one " + spec.program + " run per row of a parameter table (CSV)");
    std::string table_path, out, base_scene;
    int workers = 1, row = -1;
    sw->add_option("table", table_path, "sweep table (CSV: " + spec.table_columns + ")")->required();
    sw->add_option("--out", out, "sweep folder (one row_KKKK folder per row)")->required();
    sw->add_option("--scene", base_scene, "base scene for rows without a `scene` cell");
    sw->add_option("--workers", workers, "rows run at the same time")->check(CLI::Range(1, kMaxWorkers));
    sw->add_option("--row", row, "run only this row (0-based; e.g. $SLURM_ARRAY_TASK_ID)")->check(CLI::Range(0, kMaxRow));
    auto* co = app.add_subcommand("collect", "gather the rows of a sweep folder into DIR/summary.csv");
    std::string dir;
    co->add_option("dir", dir, "sweep folder")->required();
    if (const auto rc = parse_command_line(app, argc, argv)) return *rc;
    if (co->parsed()) {
        const fs::path p = collect(dir, spec.collector());
        fmt::print("{} collect: {}\n", spec.program, p.string());
        return 0;
    }
    const Table table = spec.read_table(table_path, base_scene);
    StopRequest stop;
    Options o;
    o.program = spec.program;
    o.out = out;
    o.executable = fs::read_symlink("/proc/self/exe");
    o.workers = workers;
    if (row >= 0) o.row = row;
    o.stop_requested = [&stop] { return stop.requested(); };
    o.arguments = spec.arguments;
    const Report rep = run(table, o);
    return report_and_status(spec.program, rep, out, stop.requested());
}

}  // namespace brittle::sweep
