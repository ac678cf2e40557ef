#pragma once
/// \file Sweep.hpp
/// Rate sweeps (and any other parameter sweep) of the continuum cavity model:
/// `brittle-cavity sweep TABLE.csv --out DIR`, one `brittle-cavity SCENE --out
/// DIR/row_KKKK --set key=value ...` child process per row (typically a column
/// `cavity.rate_over_CL`), and `brittle-cavity collect DIR` → `DIR/summary.csv` with one
/// line per row: the cavity traction σ_r/K0 at the row's rate, the fronts x_D, x_C and
/// whether the front iteration converged.  The table, row folders, markers and workers
/// are common's (common/Sweep.hpp).  Format: docs/scenes/sweeps.md.
#include <filesystem>
#include <string>
#include <vector>

#include "brittle/common/Sweep.hpp"

namespace brittle::continuum {

/// Program name in the sweep markers ("brittle-cavity sweep row").
inline constexpr const char* kSweepProgram = "brittle-cavity";

/// Reads a sweep table (sweep::read_table).  The model is deterministic: a non-empty
/// `seed` or `realizations` cell is a ConfigError naming its line.
sweep::Table read_table_sweep(const std::filesystem::path& file, const std::filesystem::path& base_scene = {});

/// The command line of one row: `SCENE --out ROW_DIR [--set key=value]...`.
std::vector<std::string> table_sweep_arguments(const sweep::Row& r, const std::filesystem::path& row_dir);

/// The continuum columns of summary.csv: `adot_over_CL, sigma_r_over_K0, xD, xC,
/// converged, iterations, residual, mass_integral`.  A failed row (ValidityError exit 4,
/// NumericalError exit 3) has converged = 0 and the other cells empty: no number that
/// was not solved for.
const std::vector<std::string>& table_sweep_columns();

/// What collect reads of a row: the single-rate report of its run.json ("cavity").
sweep::Collector table_sweep_collector();

}  // namespace brittle::continuum
