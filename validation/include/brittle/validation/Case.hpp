#pragma once
/// \file Case.hpp
/// The validation case interface.  A case runs one or more modules at a chosen size
/// (quick: the ctest size; full: the report size), and returns data — tables, plot
/// descriptions and checks (ours against a reference, with a named tolerance).  It
/// writes nothing: the report writer (Report.hpp) turns results into files.
#include <any>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace brittle::validation {

/// quick: seconds, for ctest and scripts/demo; full: the report size (minutes to hours).
enum class RunSize { quick, full, count };

std::string to_string(RunSize size);

/// How a check's tolerance is read.
enum class ToleranceKind {
    relative,  ///< |ours − reference| ≤ tolerance · |reference|
    absolute,  ///< |ours − reference| ≤ tolerance
    upper_bound,  ///< ours ≤ reference (+ tolerance, absolute): an error that must stay below a bound
};

/// One line of the summary table.  `tolerance` comes from a named constant in the
/// case, whose comment says why that size is right; `why` repeats that reason for
/// the report reader.
struct Check {
    std::string quantity;   ///< what is compared, with its unit/normalisation, e.g. "sigma_r^c/K0 at a_dot=0.135 C_L"
    double ours = 0.0;
    double reference = 0.0;
    double tolerance = 0.0;
    ToleranceKind kind = ToleranceKind::relative;
    std::string reference_source;  ///< where the reference number comes from (equation, table, figure)
    std::string why;               ///< why the tolerance has this size

    /// |ours − reference| (absolute deviation).
    double deviation() const;
    /// Deviation in the units of the tolerance (relative or absolute).
    double scaled_deviation() const;
    bool pass() const;
};

/// A numeric table written as CSV with one header row; column names carry their
/// unit or normalisation (`t_CL_over_a`, `sigma_r_over_K0`).
struct Table {
    std::string name;                       ///< file stem, [a-z0-9_]+ ("traction_history")
    std::vector<std::string> columns;
    std::vector<std::vector<double>> rows;

    void add(std::vector<double> row);      ///< checks the width; throws Error
    std::size_t column(const std::string& column_name) const;  ///< index; throws Error if absent
    std::vector<double> values(const std::string& column_name) const;
};

/// One curve of a plot: columns of a Table of the same case.
struct Curve {
    std::string table;   ///< Table::name
    std::string x, y;    ///< column names
    std::string label;   ///< legend text
    std::string style = "lines";  ///< gnuplot style: "lines", "dashed", "points", "linespoints", "errorbars"
    std::string yerr;    ///< column of ±error (style "errorbars" only)
};

/// A plot drawn with gnuplot into SVG from the case's CSV files.
struct Plot {
    std::string name;     ///< file stem, [a-z0-9_]+
    std::string title;
    std::string xlabel, ylabel;
    bool logx = false, logy = false;
    std::vector<Curve> curves;
};

/// What a case returns.
struct CaseResult {
    std::vector<Table> tables;
    std::vector<Plot> plots;
    std::vector<Check> checks;
    /// The paragraph under the figures: what they show, where they depart from the book.
    std::string description;
    /// Set when the case could not run because a module lacks what it needs
    /// ("not available: <what is missing>"); the report shows it, never as a pass.
    std::optional<std::string> unavailable;
    /// Notes (one line each) shown under the description: validity limits met, etc.
    std::vector<std::string> notes;

    Table& table(const std::string& name);   ///< find or throw Error
    bool passed() const;                     ///< all checks pass and available
};

/// Results several cases share within one harness run (the lattice saturation runs,
/// the continuum resistance curve): computed by the first case that asks and kept for
/// the others.  Passed explicitly to Case::run — not global state; a fresh Memo gives a
/// case its own computations.
class Memo {
public:
    /// The value stored under `key`, made by `make()` on first use.  Throws Error when
    /// `key` holds another type.  If `make` throws, nothing is stored.
    template <class T, class Make>
    const T& get(const std::string& key, Make&& make) {
        auto it = items_.find(key);
        if (it == items_.end()) it = items_.emplace(key, std::any(T(make()))).first;
        const T* v = std::any_cast<T>(&it->second);
        if (!v) type_mismatch(key);
        return *v;
    }
    std::size_t size() const { return items_.size(); }

private:
    [[noreturn]] static void type_mismatch(const std::string& key);
    std::map<std::string, std::any> items_;
};

/// A validation case.  Implementations live in validation/cases/, one file each,
/// and are listed explicitly in validation/src/Registry.cpp.
class Case {
public:
    virtual ~Case() = default;
    /// Stable name, [a-z0-9_]+ ("lattice_kromm_elastic"); --case globs match it.
    virtual std::string name() const = 0;
    /// Title for the report ("Lattice vs Kromm, elastic regime (Fig. 3.37)").
    virtual std::string title() const = 0;
    /// Rough wall time on one core, for scripts/validate-full's announcement [s].
    virtual double estimated_seconds(RunSize size) const = 0;
    /// Runs the case.  Throws brittle::Error subclasses on failure; the harness
    /// records the error in the report as a failed case.  `memo` holds what earlier
    /// cases of the same run computed and the case may reuse.
    virtual CaseResult run(RunSize size, Memo& memo) const = 0;
};

}  // namespace brittle::validation
