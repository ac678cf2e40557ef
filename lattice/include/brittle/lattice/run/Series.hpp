#pragma once
/// \file Series.hpp
/// An observer's record as a table: rows of a plain struct whose columns are declared once
/// (name, unit, member, what it is), from which the CSV file, the checkpoint section, the
/// reading back of both and the summaries over a column derive.
///
/// A column holds a number (double), an integer (std::int64_t, int or std::uint64_t), a flag
/// (bool, 0 or 1), a text (std::string: a name such as a method or a stop reason, in the CSV as
/// it is) or a group of numbers (std::vector<double>, one CSV column per entry: the gauges of
/// a curve).  Its CSV header is its name followed by its unit's suffix (`delta_a` in l_c:
/// `delta_a_over_lc`); a group's headers number the entries (`eps_A1`, `eps_A2`, …), or label
/// them (`T_R3`, `T_R6`: the radii of a run), or name the gauge first (`P1_sigma_y_GPa`).
/// A table lists its columns in CSV order and may keep its checkpoint section in another
/// order (`stored`, by header), so that a section keeps its layout when the CSV puts a column
/// elsewhere, and without the columns it names `derived` (a value the run computes from the
/// others, again after loading the section).
///
/// The checkpoint holds the row count, then per row each column in stored order: a number
/// f64, an integer or flag i64, an unsigned integer u64, a text str, a group u64 count then
/// f64 each (little-endian, Checkpoint.hpp).  A table may instead keep the cell form of CsvRows (save_cells: column
/// count, row count, each CSV cell tagged), or the column form (save_columns: each CSV column
/// as a vector): the layouts of the Taylor and planar-impact sections.
#include <algorithm>
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Checkpoint.hpp"

namespace brittle::lattice::run {

/// A column's unit: how a person reads it, and the text its CSV header puts after the
/// column's name (the headers carry their normalisation: `delta_a_over_lc`, `sigma_y_over_E0`).
struct Unit {
    std::string_view symbol;  ///< e.g. "l_c", "K0", "reduced time", "1"
    std::string_view suffix;  ///< appended to the name in the CSV header; empty when the header shows no unit
};

/// The units of the lattice's tables: reduced units (Constants.hpp: l_c = 1, m = 1, the time
/// of the integrator's dt; k̄ a scene parameter), and stresses over the pristine moduli.
namespace units {
inline constexpr Unit one{"1", ""};                              ///< dimensionless: a strain, a ratio, a count
inline constexpr Unit reduced_time{"reduced time", ""};          ///< the unit of integrator.dt
inline constexpr Unit reduced_energy{"reduced energy", ""};      ///< m l_c² / reduced time²
inline constexpr Unit reduced_velocity{"reduced velocity", ""};  ///< l_c / reduced time
inline constexpr Unit reduced_momentum{"reduced momentum", ""};  ///< m l_c / reduced time
inline constexpr Unit reduced_stress{"reduced stress", ""};      ///< reduced force / l_c (a 2D stress)
inline constexpr Unit l_c{"l_c", "_over_lc"};                    ///< a length over the mean link length
inline constexpr Unit position{"l_c", ""};                       ///< a coordinate or a segment's extent in l_c, its header without a suffix (x, dx)
inline constexpr Unit seconds{"s", "_s"};                        ///< seconds of wall-clock time
inline constexpr Unit K0{"K0", "_over_K0"};                      ///< a stress or modulus over the pristine bulk modulus
inline constexpr Unit E0{"E0", "_over_E0"};                      ///< a stress or modulus over the pristine Young's modulus
inline constexpr Unit n_over_N{"n/N", "_n_over_N"};              ///< broken links over all links
inline constexpr Unit ps{"ps", "_ps"};                           ///< picoseconds (an MD run in SI units)
inline constexpr Unit kelvin{"K", "_K"};                         ///< kelvin (an MD run in SI units)
inline constexpr Unit GPa{"GPa", "_GPa"};                        ///< gigapascal (an MD run in SI units)
inline constexpr Unit deg{"deg", "_deg"};                        ///< an angle in degrees
}  // namespace units

/// How a column's value appears in the CSV: as the number it is, or a signed integer 0, 1, …
/// as the letter A, B, … (the regions of the cavity).
enum class CsvForm { value, letter };

/// Where a row keeps a column's value.
template <class T>
using Member = std::variant<double T::*, std::int64_t T::*, int T::*, std::uint64_t T::*, bool T::*, std::string T::*,
                            std::vector<double> T::*>;

/// One column of rows of type T.
template <class T>
struct Column {
    std::string_view name;             ///< the quantity (`sigma_r`); the header adds the unit's suffix
    Unit unit;
    Member<T> member;
    std::string_view description = {}; ///< one line: what the value is
    CsvForm form = CsvForm::value;
    /// Text after the unit in the header: which statistic of the quantity it is (`_mean`).
    std::string_view qualifier = {};
    /// A group of gauges: entry k's header is the gauge, its number, `_` and the name
    /// (`P1_sigma_y_GPa`); empty: the name, then the entry's number (`eps_A1`).
    std::string_view gauge = {};
    /// A group's entries' labels in place of their numbers (`T_R` with "3", "6": `T_R3`, `T_R6`).
    std::span<const std::string> labels = {};
    /// A flag (bool) the checkpoint holds as one byte (u8) rather than as an integer (i64).
    bool stored_as_byte = false;

    bool is_group() const { return std::holds_alternative<std::vector<double> T::*>(member); }
    /// The CSV header of a single column; of a group, the stem of its headers (no entry number).
    std::string header() const {
        return std::string(gauge) + (gauge.empty() ? "" : "_") + std::string(name) + std::string(unit.suffix) + std::string(qualifier);
    }
    /// The CSV header of entry k (from 0) of a group.
    std::string header(std::size_t k) const {
        const std::string entry = k < labels.size() ? labels[k] : std::to_string(k + 1);
        const std::string stem = gauge.empty() ? std::string(name) + entry : std::string(gauge) + entry + "_" + std::string(name);
        return stem + std::string(unit.suffix) + std::string(qualifier);
    }
};

/// The columns of rows of type T: in CSV order, and the checkpoint's order when it differs.
template <class T>
struct Table {
    std::span<const Column<T>> columns;          ///< in CSV order
    std::span<const std::string_view> stored{};  ///< the checkpoint section's order by header(); empty: CSV order
    std::span<const std::string_view> derived{}; ///< columns the checkpoint section leaves out, by header()
    std::span<const Column<T>> kept{};           ///< columns only the checkpoint section holds (not in the CSV)

    constexpr Table(std::span<const Column<T>> c, std::span<const std::string_view> s = {}, std::span<const std::string_view> d = {},
                    std::span<const Column<T>> k = {})
        : columns(c), stored(s), derived(d), kept(k) {}
    template <std::size_t N>
    constexpr Table(const Column<T> (&c)[N]) : columns(c) {}

    /// The column whose header() is `header` (a CSV column or a kept one); Error naming the
    /// headers when there is none.
    const Column<T>& column(std::string_view header) const {
        for (const auto& c : columns)
            if (c.header() == header) return c;
        for (const auto& c : kept)
            if (c.header() == header) return c;
        std::string known;
        for (const auto& c : columns) known += (known.empty() ? "" : ", ") + c.header();
        for (const auto& c : kept) known += (known.empty() ? "" : ", ") + c.header();
        throw Error("table: no column '" + std::string(header) + "' (columns: " + known + ")");
    }
    /// The columns in the checkpoint's order: without the derived ones, with the kept ones
    /// (last, unless `stored` places them); Error when `stored` is not an order of those.
    std::vector<const Column<T>*> storage_order() const {
        std::vector<const Column<T>*> left_out;
        for (std::string_view h : derived) left_out.push_back(&column(h));
        const auto is_left_out = [&](const Column<T>* c) { return std::find(left_out.begin(), left_out.end(), c) != left_out.end(); };
        std::vector<const Column<T>*> order;
        if (stored.empty()) {
            for (const auto& c : columns)
                if (!is_left_out(&c)) order.push_back(&c);
            for (const auto& c : kept) order.push_back(&c);
            return order;
        }
        for (std::string_view h : stored) {
            const Column<T>* c = &column(h);
            if (is_left_out(c)) throw Error("table: column '" + std::string(h) + "' both stored and derived");
            for (const auto* o : order)
                if (o == c) throw Error("table: column '" + std::string(h) + "' stored twice");
            order.push_back(c);
        }
        if (order.size() + left_out.size() != columns.size() + kept.size())
            throw Error("table: the stored order leaves out columns");
        return order;
    }
};

/// The entries of each of the table's groups in these rows (0 when there are no rows; 1 for a
/// single column); Error when the rows' groups differ in width.
template <class T>
std::vector<std::size_t> group_widths(const Table<T>& table, const std::vector<T>& rows) {
    std::vector<std::size_t> w(table.columns.size(), 1);
    for (std::size_t k = 0; k < table.columns.size(); ++k) {
        const auto* g = std::get_if<std::vector<double> T::*>(&table.columns[k].member);
        if (!g) continue;
        w[k] = rows.empty() ? 0 : (rows.front().**g).size();
        for (const T& r : rows)
            if ((r.**g).size() != w[k])
                throw Error("table: rows of different widths in column group " + table.columns[k].header() + " (" +
                            std::to_string((r.**g).size()) + " and " + std::to_string(w[k]) + ")");
    }
    return w;
}

/// The CSV header of `table` for these rows (a group has as many columns as its entries).
template <class T>
std::vector<std::string> header(const Table<T>& table, const std::vector<T>& rows = {}) {
    const std::vector<std::size_t> widths = group_widths(table, rows);
    std::vector<std::string> h;
    for (std::size_t k = 0; k < table.columns.size(); ++k) {
        const auto& c = table.columns[k];
        if (!c.is_group()) h.push_back(c.header());
        else
            for (std::size_t j = 0; j < widths[k]; ++j) h.push_back(c.header(j));
    }
    return h;
}

/// Appends the rows to `w` (a part of a checkpoint section).
template <class T>
void save_rows(ByteWriter& w, const Table<T>& table, const std::vector<T>& rows) {
    const auto order = table.storage_order();
    w.u64(rows.size());
    for (const T& r : rows)
        for (const Column<T>* c : order)
            std::visit([&](auto m) {
                using M = decltype(m);
                if constexpr (std::is_same_v<M, double T::*>) w.f64(r.*m);
                else if constexpr (std::is_same_v<M, std::vector<double> T::*>) w.vec(r.*m);
                else if constexpr (std::is_same_v<M, std::uint64_t T::*>) w.u64(r.*m);
                else if constexpr (std::is_same_v<M, std::string T::*>) w.str(r.*m);
                else if constexpr (std::is_same_v<M, bool T::*>) {
                    if (c->stored_as_byte) w.u8(r.*m ? 1 : 0);
                    else w.i64(r.*m ? 1 : 0);
                } else w.i64(static_cast<std::int64_t>(r.*m));
            }, c->member);
}

/// The rows as a checkpoint section.
template <class T>
std::string save_rows(const Table<T>& table, const std::vector<T>& rows) {
    ByteWriter w;
    save_rows(w, table, rows);
    return std::move(w.bytes());
}

/// Reads rows that save_rows appended, from `rd`'s position; CheckpointError when they are
/// truncated, an integer does not fit its column or a group's width differs between rows
/// (`what` names the section in the message).
template <class T>
std::vector<T> load_rows(ByteReader& rd, const Table<T>& table, const std::string& what) {
    const auto order = table.storage_order();
    const std::uint64_t n = rd.u64();
    std::vector<T> rows;
    for (std::uint64_t k = 0; k < n; ++k) {  // row by row: a corrupt count ends as "truncated"
        T& r = rows.emplace_back();
        for (const Column<T>* c : order)
            std::visit([&](auto m) {
                using M = decltype(m);
                if constexpr (std::is_same_v<M, double T::*>) r.*m = rd.f64();
                else if constexpr (std::is_same_v<M, std::vector<double> T::*>) r.*m = rd.vec<double>();
                else if constexpr (std::is_same_v<M, std::int64_t T::*>) r.*m = rd.i64();
                else if constexpr (std::is_same_v<M, std::uint64_t T::*>) r.*m = rd.u64();
                else if constexpr (std::is_same_v<M, std::string T::*>) r.*m = rd.str();
                else if constexpr (std::is_same_v<M, bool T::*>) {
                    const std::int64_t v = c->stored_as_byte ? static_cast<std::int64_t>(rd.u8()) : rd.i64();
                    if (v != 0 && v != 1) throw CheckpointError(what + ": " + c->header() + " = " + std::to_string(v) + " is no flag 0/1");
                    r.*m = v != 0;
                } else {
                    const std::int64_t v = rd.i64();
                    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
                        throw CheckpointError(what + ": " + c->header() + " = " + std::to_string(v) + " out of range");
                    r.*m = static_cast<int>(v);
                }
            }, c->member);
    }
    try {
        group_widths(table, rows);
    } catch (const Error& e) {
        throw CheckpointError(what + ": " + e.what());
    }
    return rows;
}

/// The rows of a section save_rows wrote; CheckpointError (`what`: truncated, …) when malformed.
template <class T>
std::vector<T> load_rows(const Table<T>& table, std::string_view bytes, const std::string& what) {
    ByteReader rd(bytes, what);
    std::vector<T> rows = load_rows(rd, table, what);
    rd.expect_done();
    return rows;
}

/// Row `r`'s CSV cells, appended to `cells`: a number, an integer (a flag 0 or 1), a letter
/// or a text as text, a group's numbers; Error for an unsigned integer beyond a CSV integer's
/// range.
template <class T>
void append_cells(std::vector<CsvCell>& cells, const Table<T>& table, const T& r) {
    for (const auto& c : table.columns)
        std::visit([&](auto m) {
            using M = decltype(m);
            if constexpr (std::is_same_v<M, double T::*>) cells.emplace_back(r.*m);
            else if constexpr (std::is_same_v<M, std::vector<double> T::*>) cells.insert(cells.end(), (r.*m).begin(), (r.*m).end());
            else if constexpr (std::is_same_v<M, bool T::*>) cells.emplace_back(std::int64_t{r.*m ? 1 : 0});
            else if constexpr (std::is_same_v<M, std::string T::*>) cells.emplace_back(r.*m);
            else if constexpr (std::is_same_v<M, std::uint64_t T::*>) {
                if (r.*m > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
                    throw Error("table: " + c.header() + " = " + std::to_string(r.*m) + " does not fit a CSV integer");
                cells.emplace_back(static_cast<std::int64_t>(r.*m));
            }
            else if (c.form == CsvForm::letter) {
                if (r.*m < 0 || r.*m >= 26)
                    throw Error("table: " + c.header() + " = " + std::to_string(r.*m) + " has no letter A-Z");
                cells.emplace_back(std::string(1, static_cast<char>('A' + r.*m)));
            }
            else cells.emplace_back(static_cast<std::int64_t>(r.*m));
        }, c.member);
}

/// The rows as a CSV file (header: header(table, rows)), written atomically.
template <class T>
void write_rows_csv(const std::filesystem::path& file, const Table<T>& table, const std::vector<T>& rows) {
    CsvWriter w(file, header(table, rows));
    std::vector<CsvCell> cells;
    for (const T& r : rows) {
        cells.clear();
        append_cells(cells, table, r);
        w.row(cells);
    }
    w.commit();
}

/// The rows in the column form: per CSV column, in CSV order, a vector (u64 count, then the
/// values: f64 for a number or a group's entry, i64 for an integer (an unsigned one by its
/// bits), a flag or a letter, str for a text); each of the table's groups `group_width` wide
/// (Error when a row's is not).
template <class T>
std::string save_columns(const Table<T>& table, const std::vector<T>& rows, std::size_t group_width = 0) {
    const std::vector<std::size_t> widths = group_widths(table, rows);
    for (std::size_t k = 0; k < table.columns.size(); ++k)
        if (table.columns[k].is_group() && !rows.empty() && widths[k] != group_width)
            throw Error("table: column group " + table.columns[k].header() + " of " + std::to_string(widths[k]) + " entries, not " +
                        std::to_string(group_width));
    ByteWriter w;
    for (std::size_t k = 0; k < table.columns.size(); ++k)
        std::visit([&](auto m) {
            using M = decltype(m);
            if constexpr (std::is_same_v<M, std::vector<double> T::*>) {
                for (std::size_t j = 0; j < group_width; ++j) {
                    std::vector<double> v;
                    for (const T& r : rows) v.push_back((r.*m)[j]);
                    w.vec(v);
                }
            } else if constexpr (std::is_same_v<M, std::string T::*>) {
                w.u64(rows.size());
                for (const T& r : rows) w.str(r.*m);
            } else {
                std::vector<std::conditional_t<std::is_same_v<M, double T::*>, double, std::int64_t>> v;
                for (const T& r : rows) v.push_back(static_cast<typename decltype(v)::value_type>(r.*m));
                w.vec(v);
            }
        }, table.columns[k].member);
    return std::move(w.bytes());
}

/// The rows of a section save_columns wrote with this `group_width`;
/// CheckpointError (`what`: series of unequal length, truncated, a value out of range).
template <class T>
std::vector<T> load_columns(const Table<T>& table, std::string_view bytes, const std::string& what, std::size_t group_width = 0) {
    ByteReader rd(bytes, what);
    std::vector<T> rows;
    bool first = true;
    auto sized = [&](std::size_t n) {  // the first column sets the row count, the others must match
        if (first) rows.resize(n), first = false;
        else if (n != rows.size()) throw CheckpointError(what + ": series of unequal length");
    };
    for (const auto& c : table.columns)
        std::visit([&](auto m) {
            using M = decltype(m);
            if constexpr (std::is_same_v<M, std::vector<double> T::*>) {
                for (std::size_t j = 0; j < group_width; ++j) {
                    const std::vector<double> v = rd.vec<double>();
                    sized(v.size());
                    for (std::size_t i = 0; i < v.size(); ++i) (rows[i].*m).push_back(v[i]);
                }
            } else if constexpr (std::is_same_v<M, double T::*>) {
                const std::vector<double> v = rd.vec<double>();
                sized(v.size());
                for (std::size_t i = 0; i < v.size(); ++i) rows[i].*m = v[i];
            } else if constexpr (std::is_same_v<M, std::string T::*>) {
                const std::uint64_t n = rd.u64();
                std::vector<std::string> v;  // text by text: a corrupt count ends as "truncated"
                for (std::uint64_t i = 0; i < n; ++i) v.push_back(rd.str());
                sized(v.size());
                for (std::size_t i = 0; i < v.size(); ++i) rows[i].*m = std::move(v[i]);
            } else {
                const std::vector<std::int64_t> v = rd.vec<std::int64_t>();
                sized(v.size());
                for (std::size_t i = 0; i < v.size(); ++i) {
                    if constexpr (std::is_same_v<M, bool T::*>) {
                        if (v[i] != 0 && v[i] != 1) throw CheckpointError(what + ": " + c.header() + " = " + std::to_string(v[i]) + " is no flag 0/1");
                        rows[i].*m = v[i] != 0;
                    } else if constexpr (std::is_same_v<M, int T::*>) {
                        if (v[i] < std::numeric_limits<int>::min() || v[i] > std::numeric_limits<int>::max())
                            throw CheckpointError(what + ": " + c.header() + " = " + std::to_string(v[i]) + " out of range");
                        rows[i].*m = static_cast<int>(v[i]);
                    } else if constexpr (std::is_same_v<M, std::uint64_t T::*>) {
                        rows[i].*m = static_cast<std::uint64_t>(v[i]);
                    } else rows[i].*m = v[i];
                }
            }
        }, c.member);
    rd.expect_done();
    return rows;
}

/// The rows as CsvRows (header(table, rows)): what a run publishes (RunControl::on_table).
template <class T>
CsvRows csv_rows(const Table<T>& table, const std::vector<T>& rows) {
    CsvRows out(header(table, rows));
    for (const T& r : rows) {
        std::vector<CsvCell> cells;
        append_cells(cells, table, r);
        out.row(std::move(cells));
    }
    return out;
}

/// The rows as a checkpoint section in CsvRows' cell form (CsvRows::save).
template <class T>
std::string save_cells(const Table<T>& table, const std::vector<T>& rows) {
    return csv_rows(table, rows).save();
}

/// The rows of a section save_cells wrote, each of the table's groups `group_width` wide;
/// CheckpointError (`what`: another number of columns, a cell of another kind, truncated)
/// when it is not such a section.
template <class T>
std::vector<T> load_cells(const Table<T>& table, std::string_view bytes, const std::string& what, std::size_t group_width = 0) {
    std::vector<std::string> names;
    for (const auto& c : table.columns) {
        if (!c.is_group()) names.push_back(c.header());
        else
            for (std::size_t j = 0; j < group_width; ++j) names.push_back(c.header(j));
    }
    CsvRows cells(names);
    cells.load(bytes, what);
    std::vector<T> rows;
    for (const auto& cs : cells.cells()) {
        T r{};
        std::size_t k = 0;
        auto take = [&](auto kind) {  // the next cell, of kind decltype(kind)
            const auto* v = std::get_if<decltype(kind)>(&cs[k]);
            if (!v) throw CheckpointError(what + ": " + names[k] + " holds a cell of another kind");
            ++k;
            return *v;
        };
        for (const auto& c : table.columns)
            std::visit([&](auto m) {
                using M = decltype(m);
                if constexpr (std::is_same_v<M, double T::*>) r.*m = take(double{});
                else if constexpr (std::is_same_v<M, std::vector<double> T::*>) {
                    for (std::size_t j = 0; j < group_width; ++j) (r.*m).push_back(take(double{}));
                } else if constexpr (std::is_same_v<M, std::string T::*>) {
                    r.*m = take(std::string{});
                } else if constexpr (std::is_same_v<M, std::uint64_t T::*>) {
                    const std::int64_t v = take(std::int64_t{});
                    if (v < 0) throw CheckpointError(what + ": " + c.header() + " = " + std::to_string(v) + " out of range");
                    r.*m = static_cast<std::uint64_t>(v);
                } else if constexpr (std::is_same_v<M, bool T::*>) {
                    const std::int64_t v = take(std::int64_t{});
                    if (v != 0 && v != 1) throw CheckpointError(what + ": " + c.header() + " = " + std::to_string(v) + " is no flag 0/1");
                    r.*m = v != 0;
                } else if (c.form == CsvForm::letter) {
                    const std::string s = take(std::string{});
                    if (s.size() != 1 || s[0] < 'A' || s[0] > 'Z') throw CheckpointError(what + ": " + c.header() + " = '" + s + "' is no letter A-Z");
                    r.*m = s[0] - 'A';
                } else {
                    const std::int64_t v = take(std::int64_t{});
                    if constexpr (std::is_same_v<M, int T::*>) {
                        if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
                            throw CheckpointError(what + ": " + c.header() + " = " + std::to_string(v) + " out of range");
                        r.*m = static_cast<int>(v);
                    } else r.*m = v;
                }
            }, c.member);
        rows.push_back(std::move(r));
    }
    return rows;
}

/// The rows of a CSV file that write_rows_csv wrote (columns found by header, others ignored;
/// a group takes header(0), header(1), … as far as they go).  ConfigError naming the file,
/// line and column when a column is missing or a cell is not its column's value.
template <class T>
std::vector<T> read_rows_csv(const std::filesystem::path& file, const Table<T>& table) {
    const CsvTable csv = read_csv(file);
    std::vector<T> rows(csv.rows.size());
    for (const auto& c : table.columns) {
        std::visit([&](auto m) {
            using M = decltype(m);
            if constexpr (std::is_same_v<M, std::vector<double> T::*>) {
                for (std::size_t j = 0;; ++j) {
                    const auto col = csv.find_column(c.header(j));
                    if (!col) break;
                    for (std::size_t i = 0; i < rows.size(); ++i) (rows[i].*m).push_back(csv.number(i, *col));
                }
            } else {
                const std::size_t col = csv.column(c.header());
                for (std::size_t i = 0; i < rows.size(); ++i) {
                    if constexpr (std::is_same_v<M, double T::*>) {
                        rows[i].*m = csv.number(i, col);
                    } else if constexpr (std::is_same_v<M, std::string T::*>) {
                        rows[i].*m = csv.text(i, col);
                    } else if constexpr (std::is_same_v<M, bool T::*>) {
                        const std::string& s = csv.text(i, col);
                        if (s != "0" && s != "1") throw ConfigError(csv.file, csv.lines[i], csv.header[col], s.empty() ? "(empty)" : s, "0 or 1");
                        rows[i].*m = s == "1";
                    } else if (c.form == CsvForm::letter) {
                        const std::string& s = csv.text(i, col);
                        if (s.size() != 1 || s[0] < 'A' || s[0] > 'Z')
                            throw ConfigError(csv.file, csv.lines[i], csv.header[col], s, "a letter A-Z");
                        rows[i].*m = s[0] - 'A';
                    } else {
                        const std::string& s = csv.text(i, col);
                        using V = std::remove_reference_t<decltype(rows[i].*m)>;
                        V v{};
                        const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
                        if (res.ec != std::errc{} || res.ptr != s.data() + s.size())
                            throw ConfigError(csv.file, csv.lines[i], csv.header[col], s.empty() ? "(empty)" : s, "an integer");
                        rows[i].*m = v;
                    }
                }
            }
        }, c.member);
    }
    return rows;
}

/// The values of a number or integer column over the rows (a summary's input); Error for a
/// group or a text.
template <class T>
std::vector<double> values(const Table<T>& table, const std::vector<T>& rows, std::string_view header) {
    const Column<T>& c = table.column(header);
    std::vector<double> v;
    v.reserve(rows.size());
    std::visit([&](auto m) {
        using M = decltype(m);
        if constexpr (std::is_same_v<M, std::vector<double> T::*>)
            throw Error("table: " + std::string(header) + " is a column group, not one value per row");
        else if constexpr (std::is_same_v<M, std::string T::*>)
            throw Error("table: " + std::string(header) + " is a text, not a number");
        else
            for (const T& r : rows) v.push_back(static_cast<double>(r.*m));
    }, c.member);
    return v;
}

/// The row at which column `header` is largest (the first of equal ones); nullptr without rows.
template <class T>
const T* max_row(const Table<T>& table, const std::vector<T>& rows, std::string_view header) {
    const std::vector<double> v = values(table, rows, header);
    std::size_t best = 0;
    for (std::size_t k = 1; k < v.size(); ++k)
        if (v[k] > v[best]) best = k;
    return rows.empty() ? nullptr : &rows[best];
}

}  // namespace brittle::lattice::run
