#pragma once
/// \file Registry.hpp
/// The explicit list of validation cases (validation/src/Registry.cpp: one line per
/// case, in chain order; no static-initialisation tricks).  A case whose
/// module is not built is still listed: it reports "not available: ..." when run.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "brittle/validation/Case.hpp"

namespace brittle::validation {

/// Every case, in report order.
std::vector<std::unique_ptr<Case>> all_cases();

/// The cases whose name matches the shell-style `glob` (`*`, `?`, `[abc]`).
/// Several globs may be given separated by commas.  Throws ConfigError when none matches.
std::vector<std::unique_ptr<Case>> select_cases(std::string_view glob);

/// Shell-style match of a whole name (`*` any run, `?` one character, `[...]` a set).
bool glob_match(std::string_view pattern, std::string_view name);

/// Which of the four modules this build linked ("lattice", "continuum", "kromm", "penetration").
std::vector<std::string> linked_modules();

}  // namespace brittle::validation
