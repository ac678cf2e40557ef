#pragma once
/// \file DataDir.hpp
/// Where the cases find the measured data of the suite (data/material_parameters.json,
/// data/README.md): the folder given by --data DIR, else the one installed or copied
/// beside the executables (share/brittle/data next to bin/, or bin/data).  Never a
/// source-tree path compiled into the program.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace brittle::validation {

/// The data folder of one harness run; brittle-validate stores it in the Memo under
/// kDataDirKey before the cases run.  `path` is empty when no folder was found;
/// `searched` lists the places looked at (for the message of a case that needs it).
struct DataDir {
    std::filesystem::path path;
    std::vector<std::filesystem::path> searched;
};
inline constexpr const char* kDataDirKey = "data_dir";

/// `option` when given (throws ConfigError when it is not a folder), else the first of
/// exe_dir/../share/brittle/data and exe_dir/data that is a folder, else an empty path.
DataDir find_data_dir(const std::optional<std::filesystem::path>& option, const std::filesystem::path& exe_dir);

/// The folder of the running executable (/proc/self/exe), or of argv0 where that fails.
std::filesystem::path executable_dir(const char* argv0);

}  // namespace brittle::validation
