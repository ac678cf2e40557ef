#pragma once
/// \file SweepCli.hpp
/// The `PROGRAM sweep TABLE --out DIR [--scene BASE] [--workers N] [--row K]` and
/// `PROGRAM collect DIR` subcommands that a module's thin executable shares
/// (docs/scenes/sweeps.md): the module supplies how a table is read, the command
/// line of one row and what a row adds to summary.csv; this file does the parsing,
/// the signal handling and the exit status.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "brittle/common/Sweep.hpp"

namespace brittle::sweep {

/// What a module plugs into the shared sweep/collect command line.
struct CliSpec {
    std::string program;            ///< e.g. "brittle-cavity": the markers and messages use it
    std::string description;        ///< one line for --help
    std::string table_columns;      ///< what the table's columns may be, for --help
    std::function<Table(const std::filesystem::path& table, const std::filesystem::path& base_scene)> read_table;
    std::function<std::vector<std::string>(const Row&, const std::filesystem::path& row_dir)> arguments;
    std::function<Collector()> collector;
};

/// True when argv[1] names the `sweep` or `collect` subcommand.
bool is_sweep_command(int argc, char** argv);

/// Parses argv (argv[1] is `sweep` or `collect`), runs it and returns the exit status:
/// collect 0; sweep as report_and_status (0, 1 when a row failed, 130 when stopped);
/// a command-line error ExitCode::config.  SIGINT/SIGTERM stop the sweep cleanly.
int cli_main(const CliSpec& spec, int argc, char** argv);

}  // namespace brittle::sweep
