#pragma once
/// \file ReportScene.hpp
/// The scene of brittle-validate (keys documented in docs/scenes/validation.md), each
/// key declared once, and the embedded scene used when no scene file is given.
#include <string>

#include "brittle/common/Schema.hpp"
#include "brittle/validation/Case.hpp"

namespace brittle::validation {

/// Scene names of the run sizes (report.size).
inline constexpr auto kRunSizeChoices = schema::choices<RunSize>({{"quick", RunSize::quick}, {"full", RunSize::full}});

/// The [report] table.  Command-line flags win over it (--quick/--full, --case).
struct ReportScene {
    RunSize size = RunSize::quick;
    std::string cases = "*";
};

inline void describe(schema::Visitor& v, ReportScene& k) {
    v.choice("report.size", k.size, kRunSizeChoices,
             "quick: the ctest/demo size (seconds per case); full: the report size (`scripts/validate-full`)");
    v.string("report.cases", k.cases, "which cases run: shell globs, comma-separated, matching case names");
}

/// The embedded default scene (used without a scene file).
inline constexpr const char* kDefaultScene = R"(# brittle-validate default scene
[report]
size = "quick"
cases = "*"
)";

}  // namespace brittle::validation
