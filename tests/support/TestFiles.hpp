#pragma once
/// \file TestFiles.hpp
/// What the tests that write files or run our executables share: a fresh temporary
/// folder, a whole file as a string, and a brittle program run through the shell.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace brittle::testing {

/// `<temp>/<prefix><name>`, emptied and created.
inline std::filesystem::path fresh_dir(const std::string& prefix, const std::string& name) {
    const std::filesystem::path d = std::filesystem::temp_directory_path() / (prefix + name);
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

/// The bytes of `p` (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

#ifdef BRITTLE_BUILD_DIR
/// `$BRITTLE_BUILD/bin/<program>` (default: the build folder these tests were built in).
inline std::filesystem::path program_path(const std::string& program) {
    const char* b = std::getenv("BRITTLE_BUILD");
    return std::filesystem::path(b ? b : BRITTLE_BUILD_DIR) / "bin" / program;
}
#endif

/// Runs `exe args` through the shell with stdout and stderr into `log`; returns the
/// exit status (−1 when it did not exit normally).
inline int run_program(const std::filesystem::path& exe, const std::string& args, const std::filesystem::path& log) {
    std::string cmd = "'";  // built by appending (GCC 12 warns falsely on "literal" + string)
    cmd.append(exe.string()).append("' ").append(args).append(" > '").append(log.string()).append("' 2>&1");
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

}  // namespace brittle::testing
