#pragma once
/// \file CliParse.hpp
/// The command-line parse that every thin executable does the same way (CLI11,
/// header-only: include this only where the target links CLI11::CLI11).
#include <optional>

#include <CLI/CLI.hpp>

#include "brittle/common/Error.hpp"

namespace brittle {

/// Parses argv into `app`.  Empty when the program goes on; otherwise the exit status,
/// after CLI11 printed the help (0) or the command-line error (ExitCode::config).
/// Use: `if (const auto rc = parse_command_line(app, argc, argv)) return *rc;`
inline std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e) == 0 ? 0 : static_cast<int>(ExitCode::config);
    }
    return std::nullopt;
}

}  // namespace brittle
