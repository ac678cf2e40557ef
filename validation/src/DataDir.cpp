#include "brittle/validation/DataDir.hpp"

#include <system_error>

#include "brittle/common/Error.hpp"

namespace brittle::validation {

DataDir find_data_dir(const std::optional<std::filesystem::path>& option, const std::filesystem::path& exe_dir) {
    DataDir d;
    if (option) {
        d.searched.push_back(*option);
        if (!std::filesystem::is_directory(*option))
            throw ConfigError("command line", 0, "--data", option->string(), "an existing folder (the suite's data/)");
        d.path = *option;
        return d;
    }
    for (const auto& candidate : {exe_dir / ".." / "share" / "brittle" / "data", exe_dir / "data"}) {
        d.searched.push_back(candidate.lexically_normal());
        if (std::filesystem::is_directory(candidate)) {
            d.path = candidate.lexically_normal();
            return d;
        }
    }
    return d;
}

std::filesystem::path executable_dir(const char* argv0) {
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec && !self.empty()) return self.parent_path();
    const auto p = std::filesystem::absolute(argv0 ? argv0 : ".", ec);
    return ec ? std::filesystem::current_path() : p.parent_path();
}

}  // namespace brittle::validation
