#pragma once
/// \file Scene.hpp
/// Scene files in TOML.  A Scene is read by typed getters that declare every key
/// they accept (with a default, a range and a unit); `finish()` then rejects any key
/// of the file that no getter asked for, naming the nearest valid key ("did you
/// mean").  Overrides `--set table.key=value` replace file values (the command line
/// wins).  `resolved()` is the scene as actually used, defaults filled in, for
/// writing next to the outputs.
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "brittle/common/Error.hpp"

namespace brittle {

/// An admissible interval for a number; each end open or closed.
struct Range {
    double lo = -std::numeric_limits<double>::infinity();
    double hi = std::numeric_limits<double>::infinity();
    bool lo_open = false;
    bool hi_open = false;

    static Range any() { return {}; }
    static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
    static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
    static Range closed(double a, double b) { return {a, b, false, false}; }
    static Range open(double a, double b) { return {a, b, true, true}; }
    static Range left_open(double a, double b) { return {a, b, true, false}; }   ///< (a, b]
    static Range right_open(double a, double b) { return {a, b, false, true}; }  ///< [a, b)
    static Range at_least(double a) { return {a, std::numeric_limits<double>::infinity(), false, false}; }
    bool contains(double x) const;
    std::string describe() const;  ///< e.g. "a number in (0, 1]"
};

class Scene {
public:
    /// Reads a TOML file; `overrides` are "table.key=value" strings (TOML values;
    /// a bare word is taken as a string).  Throws ConfigError on a syntax error.
    static Scene load(const std::filesystem::path& file, const std::vector<std::string>& overrides = {});
    /// Parses TOML text; `name` stands in for the file name in messages (e.g. an
    /// embedded default scene).
    static Scene parse(std::string_view text, std::string name, const std::vector<std::string>& overrides = {});

    Scene(Scene&&) noexcept;
    Scene& operator=(Scene&&) noexcept;
    ~Scene();

    /// Typed getters.  `key` is dotted ("cavity.rate_over_CL").  A getter with a
    /// default returns it when the key is absent; one without throws (missing
    /// required key).  Units are documentation and go into the resolved scene.
    double number(std::string_view key, double fallback, Range range = {}, std::string_view unit = {});
    double number(std::string_view key, Range range = {}, std::string_view unit = {});  // required
    std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t lo = std::numeric_limits<std::int64_t>::min(),
                         std::int64_t hi = std::numeric_limits<std::int64_t>::max());
    bool boolean(std::string_view key, bool fallback);
    /// A string; when `choices` is non-empty the value must be one of them.
    std::string string(std::string_view key, std::string fallback, const std::vector<std::string>& choices = {});
    std::vector<double> numbers(std::string_view key, std::vector<double> fallback, Range range = {}, std::string_view unit = {});
    std::optional<double> optional_number(std::string_view key, Range range = {}, std::string_view unit = {});
    std::optional<std::string> optional_string(std::string_view key);

    bool has(std::string_view key) const;      ///< present in the file or the overrides
    /// Declares a key as known without reading it (a table another reader handles).
    void accept(std::string_view key);
    /// Throws ConfigError for the first key that no getter asked for, with "did you mean".
    void finish() const;

    /// A ConfigError located at `key` (its file and line), for checks that need
    /// several values (e.g. "fronts in the wrong order").
    [[nodiscard]] ConfigError error(std::string_view key, std::string_view expected) const;

    /// What the resolved scene records for `key`, replaced by a value the program set
    /// after reading (a `--quick` size, a command-line count): the resolved scene then
    /// holds what ran.  `forget` drops the key (an optional value the program cleared).
    void record(std::string_view key, double value, std::string_view unit = {});
    void record(std::string_view key, std::int64_t value);
    void record(std::string_view key, bool value);
    void record(std::string_view key, const std::string& value);
    void record(std::string_view key, const std::vector<double>& value, std::string_view unit = {});
    void forget(std::string_view key);

    const std::string& name() const;           ///< file name (or embedded name)
    std::string resolved() const;              ///< TOML text of the values used, defaults included
    void write_resolved(const std::filesystem::path& file) const;  ///< atomic

private:
    struct Impl;
    explicit Scene(std::unique_ptr<Impl>);
    std::unique_ptr<Impl> impl_;
};

/// Levenshtein distance, for "did you mean".
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace brittle
