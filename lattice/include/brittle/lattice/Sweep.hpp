#pragma once
/// \file Sweep.hpp
/// Parameter sweeps of lattice runs: a CSV table, one row per run, each
/// row run as its own `brittle-lattice run` process in its own folder
/// `DIR/row_NNNN/`, on N workers or one row at a time (`--row K`, for a cluster job
/// array).  A row that finished is marked by `done.json` (written atomically, last)
/// and is never run again; a failed row gets `failed.json` with its error and does
/// not stop the others.  `collect` gathers the rows into `DIR/summary.csv`.
/// Table format and files: docs/scenes/lattice_sweep.md, docs/scenes/sweeps.md; the
/// generic machinery is common/Sweep.hpp.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "brittle/common/Sweep.hpp"

namespace brittle::lattice {

/// The generic table, rows and outcome (common/Sweep.hpp); this header adds the
/// lattice's command line and summary.
using SweepRow = sweep::Row;
using SweepTable = sweep::Table;
using SweepRowResult = sweep::RowResult;
using SweepReport = sweep::Report;

/// Column names with a meaning of their own; every other column names a scene key.
inline constexpr const char* kSweepScene = sweep::kScene;
inline constexpr const char* kSweepSeed = sweep::kSeed;
inline constexpr const char* kSweepRealizations = sweep::kRealizations;
inline constexpr const char* kSweepDescription = sweep::kDescription;

/// Reads a sweep table (sweep::read_table): `base_scene` (may be empty) is used for
/// rows without a `scene` cell.  Throws ConfigError (file, line, column, value,
/// expected) for a malformed table: a ragged row, an empty or duplicate column name,
/// a row with no scene.
SweepTable read_sweep_table(const std::filesystem::path& file, const std::filesystem::path& base_scene = {});

struct SweepOptions {
    std::filesystem::path out;        ///< sweep folder
    std::filesystem::path executable; ///< the brittle-lattice binary run for each row
    int workers = 1;                  ///< rows run at the same time
    std::optional<int> row;           ///< run only this row (0-based)
    int threads = 1;                  ///< --threads passed to each row
    bool quick = false;               ///< --quick passed to each row
    bool progress = true;             ///< progress line for the whole sweep on stderr
    std::function<bool()> stop_requested;  ///< polled: launch no new rows once true
};

/// The command line that continues a row stopped by an earlier sweep, when its folder
/// holds checkpoints (`run --resume DIR --threads T`); nullopt: run it from the start.
std::optional<std::vector<std::string>> sweep_resume_arguments(const std::filesystem::path& row_dir, const SweepOptions& o);

/// The command line (after the program name) that runs row `r`.
std::vector<std::string> sweep_row_arguments(const SweepRow& r, const SweepOptions& o);

/// Folder of row `index` inside the sweep folder: `row_%04d`.
std::filesystem::path sweep_row_dir(const std::filesystem::path& out, int index);

/// Runs the sweep (all rows, or only `o.row`).  Writes `DIR/sweep.csv` (a copy of the
/// table) and, per row, `row_NNNN/{stdout.txt,stderr.txt,done.json|failed.json}` plus
/// the run's own outputs.  Throws ConfigError when `o.row` is not a row of the table.
SweepReport run_sweep(const SweepTable& table, const SweepOptions& o);

/// The columns of summary.csv: `row,status,exit_code,description,seed,realizations`,
/// the table's scene-key columns, then `peak_sigma_r_over_K0,delta_a_at_peak_over_lc,
/// final_sigma_r_over_K0,final_delta_a_over_lc,particles,steps,wall_time_s,message`.
std::vector<std::string> summary_columns(const std::vector<std::string>& scene_keys);

/// Gathers the rows of a sweep folder into `DIR/summary.csv`; returns its path.  Rows
/// with neither marker are listed with status `pending`.  Throws ConfigError when DIR
/// holds no sweep (no sweep.csv).
std::filesystem::path collect_sweep(const std::filesystem::path& dir);

}  // namespace brittle::lattice
