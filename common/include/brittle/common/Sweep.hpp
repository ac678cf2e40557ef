#pragma once
/// \file Sweep.hpp
/// The machinery every parameter sweep of brittle shares: a CSV table, one
/// row per run; each row run as its own child process (the module's own executable)
/// in its own folder `DIR/row_KKKK/`, on N workers with one progress line, or one row
/// at a time (`--row K`, a cluster job array).  A row that finished is marked by
/// `done.json` (written atomically, after the run ended) and is never run again; a
/// failed row gets `failed.json` with its error and does not stop the others.
/// `collect` gathers the rows into `DIR/summary.csv`, the module supplying what one
/// row's summary is.  Modules add only their command line and their summary
/// (lattice/Sweep.hpp, penetration/Sweep.hpp, continuum/Sweep.hpp).
/// Table format and files: docs/scenes/sweeps.md.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "brittle/common/Writers.hpp"

namespace brittle::sweep {

/// Column names with a meaning of their own; every other column names a scene key.
inline constexpr const char* kScene = "scene";
inline constexpr const char* kSeed = "seed";
inline constexpr const char* kRealizations = "realizations";
inline constexpr const char* kDescription = "description";

/// Marker files of a row and the copy of the table in the sweep folder.
inline constexpr const char* kDoneMarker = "done.json";
inline constexpr const char* kFailedMarker = "failed.json";
inline constexpr const char* kTableCopy = "sweep.csv";
inline constexpr const char* kSummary = "summary.csv";
/// Format version of the markers and of summary.csv.
inline constexpr int kFormatVersion = 1;

/// One row of a sweep table.
struct Row {
    int index = 0;                 ///< 0-based data row (the `--row K` number, the folder row_KKKK)
    int line = 0;                  ///< line in the table file (for messages)
    std::string scene;             ///< scene file (absolute), from the `scene` column or the base scene
    std::string seed;              ///< text of the `seed` cell (may be empty: the scene's seed)
    std::string realizations;      ///< text of the `realizations` cell (may be empty)
    std::string description;
    std::vector<std::pair<std::string, std::string>> sets;  ///< scene key -> value (TOML text)
};

struct Table {
    std::filesystem::path file;
    std::vector<std::string> columns;     ///< header, as written
    std::vector<std::string> scene_keys;  ///< the columns that name scene keys, in order
    std::vector<Row> rows;
};

bool is_reserved_column(const std::string& name);

/// Reads a sweep table (CSV, header row, `#` comment lines and blank lines skipped,
/// RFC-4180 quoting; common/CsvRead.hpp).  `base_scene` (may be empty) is used for
/// rows without a `scene` cell; relative `scene` cells are taken relative to the
/// table's folder.  Throws ConfigError (file, line, column, value, expected) for a
/// malformed table: a missing file, a ragged row, an empty or duplicate column name,
/// a row with no scene.
Table read_table(const std::filesystem::path& file, const std::filesystem::path& base_scene = {});

/// For models without randomness: ConfigError naming the line when a row has a
/// non-empty `column` cell (`seed`, `realizations`), `why` saying why it has no meaning.
void require_empty_column(const Table& t, const std::string& column, const std::string& why);

/// read_table for a model without randomness (`model`, e.g. "the continuum model"): a
/// `seed` or `realizations` cell is refused by require_empty_column.
Table read_deterministic_table(const std::filesystem::path& file, const std::filesystem::path& base_scene,
                               const std::string& model);

/// The common part of a row's command line: `SCENE --out ROW_DIR [--set key=value]...`
/// (the row's scene, its folder and its scene-key cells, in column order).
std::vector<std::string> scene_arguments(const Row& r, const std::filesystem::path& row_dir);

/// Folder of row `index` inside the sweep folder: `row_%04d`.
std::filesystem::path row_dir(const std::filesystem::path& out, int index);

struct Options {
    std::string program;               ///< e.g. "brittle-lattice": markers say "<program> sweep row"
    std::filesystem::path out;         ///< sweep folder
    std::filesystem::path executable;  ///< the binary run for each row
    int workers = 1;                   ///< rows run at the same time
    std::optional<int> row;            ///< run only this row (0-based)
    bool progress = true;              ///< progress line for the whole sweep on stderr
    std::function<bool()> stop_requested;  ///< polled: launch no new rows once true
    /// The command line (after the program name) of a row whose outputs go to
    /// `row_dir` (absolute).  May throw (a row whose scene cannot be read): the row then
    /// fails with that error (exit status 2 for a ConfigError) and the others go on.
    std::function<std::vector<std::string>(const Row&, const std::filesystem::path& row_dir)> arguments;
    /// Optional: the command line that continues a row which an earlier sweep stopped
    /// (no done/failed marker) and which left something to resume from in `row_dir`
    /// (e.g. a checkpoint); empty: run `arguments` from the start.  The markers keep
    /// `arguments` (the row's identity), so a resumed row that finishes is "done" for it.
    std::function<std::optional<std::vector<std::string>>(const Row&, const std::filesystem::path& row_dir)> resume;
};

/// Outcome of one row in this invocation.
struct RowResult {
    int index = 0;
    std::string status;   ///< "done" (ran now), "skipped" (finished before), "failed", "not_run" (stopped)
    int exit_code = 0;
    double wall_time_s = 0.0;
    std::string message;  ///< the row's error (last line of its stderr) when failed
};

struct Report {
    std::vector<RowResult> rows;
    int ran = 0, skipped = 0, failed = 0, not_run = 0;
};

/// Runs the sweep (all rows, or only `o.row`).  Writes `DIR/sweep.csv` (a copy of the
/// table) and, per row, `row_KKKK/{stdout.txt,stderr.txt,done.json|failed.json}` plus
/// the run's own outputs.  A row whose `done.json` records the same command line is
/// skipped.  SIGINT/SIGTERM (`stop_requested`): no new rows, running rows get SIGTERM
/// and no marker.  Throws ConfigError when `o.row` is not a row of the table.
Report run(const Table& table, const Options& o);

/// One line "PROGRAM sweep: … ran, … skipped, … failed, … not run -> DIR" and one line
/// per failed row on stdout; returns the exit status of a sweep command: 0 when every
/// selected row finished, 1 (ExitCode::failure) when one failed, 130 when `interrupted`.
int report_and_status(const std::string& program, const Report& rep, const std::filesystem::path& out,
                      bool interrupted);

/// What a module adds to summary.csv.
struct Collector {
    /// The module's columns, placed between the table's columns and `wall_time_s,message`.
    std::vector<std::string> columns;
    /// The summary lines of one row (each as many cells as `columns`), from the row's
    /// folder and its marker (`status` "done" or "failed", `marker` its JSON).  An empty
    /// result gives one line of empty cells.  Not called for pending rows.
    std::function<std::vector<std::vector<CsvCell>>(const std::filesystem::path& row_dir, const std::string& status,
                                                    const nlohmann::json& marker)>
        summarize;
};

/// The columns of summary.csv: `row,status,exit_code,description,seed,realizations`,
/// the table's scene-key columns, the collector's columns, `wall_time_s,message`.
std::vector<std::string> summary_columns(const std::vector<std::string>& scene_keys,
                                         const std::vector<std::string>& collector_columns);

/// Gathers the rows of a sweep folder into `DIR/summary.csv` (written atomically);
/// returns its path.  Rows with neither marker are listed with status `pending`.
/// Throws ConfigError when DIR holds no sweep (no sweep.csv).
std::filesystem::path collect(const std::filesystem::path& dir, const Collector& c);

/// The JSON in `file`, or null when it is missing or cannot be parsed.
nlohmann::json read_json_or_null(const std::filesystem::path& file);

}  // namespace brittle::sweep
