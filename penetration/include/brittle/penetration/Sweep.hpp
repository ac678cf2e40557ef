#pragma once
/// \file Sweep.hpp
/// Parameter sweeps of penetration runs: `brittle-penetrate sweep TABLE.csv
/// --out DIR`, one `brittle-penetrate SCENE --out DIR/row_KKKK --set key=value ...`
/// child process per row, and `brittle-penetrate collect DIR` → `DIR/summary.csv` with
/// one line per depth of every row (its depth.csv).  The table, row folders, markers
/// and workers are common's (common/Sweep.hpp).  Format: docs/scenes/sweeps.md.
/// (The in-process batch `brittle-penetrate SCENE --sweep ROWS.csv` of (target,
/// projectile, v_s, mu) rows is run_sweep in SceneIO.hpp.)
#include <filesystem>
#include <string>
#include <vector>

#include "brittle/common/Sweep.hpp"

namespace brittle::penetration {

/// Program name in the sweep markers ("brittle-penetrate sweep row").
inline constexpr const char* kSweepProgram = "brittle-penetrate";

/// Reads a sweep table (sweep::read_table).  The model has no randomness: a non-empty
/// `seed` or `realizations` cell is a ConfigError naming its line.
sweep::Table read_table_sweep(const std::filesystem::path& file, const std::filesystem::path& base_scene = {});

/// The command line of one row: `SCENE --out ROW_DIR [--set key=value]...`.
std::vector<std::string> table_sweep_arguments(const sweep::Row& r, const std::filesystem::path& row_dir);

/// The penetration columns of summary.csv (sweep::summary_columns places them):
/// `model, mu, v_s_m_s, depth_m, abs_error_m, target, projectile, warnings`.
const std::vector<std::string>& table_sweep_columns();

/// What collect reads of a row: one line per row of its depth.csv.
sweep::Collector table_sweep_collector();

}  // namespace brittle::penetration
