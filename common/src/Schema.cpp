#include "brittle/common/Schema.hpp"

#include <cmath>

#include <fmt/format.h>

#include "brittle/common/Writers.hpp"

namespace brittle::schema {

namespace {
/// FNV-1a 64 prime (Fowler–Noll–Vo, http://www.isthe.com/chongo/tech/comp/fnv/).
constexpr std::uint64_t kFnvPrime = 0x100000001b3ULL;

std::string quote_text(std::string_view s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out + '"';
}

std::string number_list(const std::vector<double>& v) {
    std::string text = "[";
    for (std::size_t i = 0; i < v.size(); ++i) text += (i ? ", " : "") + format_number(v[i]);
    return text + "]";
}

/// An interval in the notation of the docs: "(0, 1]", "> 0", ">= 1", "any".
std::string interval(const Range& r) {
    const bool has_lo = std::isfinite(r.lo), has_hi = std::isfinite(r.hi);
    if (!has_lo && !has_hi) return "any";
    if (has_lo && !has_hi) return fmt::format("{} {}", r.lo_open ? ">" : "≥", format_number(r.lo));
    if (!has_lo) return fmt::format("{} {}", r.hi_open ? "<" : "≤", format_number(r.hi));
    return fmt::format("{}{}, {}{}", r.lo_open ? "(" : "[", format_number(r.lo), format_number(r.hi), r.hi_open ? ")" : "]");
}

std::string interval(const IntRange& r) {
    constexpr auto kMin = std::numeric_limits<std::int64_t>::min(), kMax = std::numeric_limits<std::int64_t>::max();
    if (r.lo == kMin && r.hi == kMax) return "any";
    if (r.hi == kMax) return fmt::format("≥ {}", r.lo);
    if (r.lo == kMin) return fmt::format("≤ {}", r.hi);
    return fmt::format("[{}, {}]", r.lo, r.hi);
}

std::string name_list(std::span<const std::string_view> names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) out += fmt::format("{}`\"{}\"`", i ? ", " : "", names[i]);
    return out;
}

std::string name_list(const std::vector<std::string>& names) {
    std::vector<std::string_view> v(names.begin(), names.end());
    return name_list(std::span<const std::string_view>(v));
}

/// A value of `range` other than `x`, or none (a range that holds `x` only).
std::optional<double> other_number(double x, const Range& range) {
    const double base = std::isfinite(x) ? x : 1.0;
    const double candidates[] = {base * 1.5, base + 1.0, base - 1.0, base * 0.5,  0.5 * (range.lo + range.hi),
                                 range.lo,   range.hi,   1.0,        0.0,         std::nextafter(base, range.hi),
                                 std::nextafter(base, range.lo)};
    for (double c : candidates)
        if (std::isfinite(c) && c != x && range.contains(c)) return c;
    return std::nullopt;
}
}  // namespace

std::string hash_version_mismatch(int found) {
    return fmt::format("configuration hash version {} (written by {} build); this build writes version {}: the "
                       "configuration cannot be compared, so start the run again without --resume",
                       found, found < kHashVersion ? "an older" : "a newer", kHashVersion);
}

std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h) {
    for (unsigned char c : bytes) {
        h ^= c;
        h *= kFnvPrime;
    }
    return h;
}

// ---- SceneReader ------------------------------------------------------------------

void SceneReader::on_integer(const Key& k, std::int64_t& value, const IntRange& range) {
    value = scene_.integer(k.name, value, range.lo, range.hi);
}
void SceneReader::on_number(const Key& k, double& value, const Range& range) {
    value = scene_.number(k.name, value, range, k.unit);
}
void SceneReader::on_optional_number(const Key& k, std::optional<double>& value, const Range& range) {
    if (value && !scene_.has(k.name)) {
        value = scene_.number(k.name, *value, range, k.unit);  // a default that is set: recorded like any other
        return;
    }
    if (auto v = scene_.optional_number(k.name, range, k.unit)) value = v;
}
void SceneReader::on_boolean(const Key& k, bool& value) { value = scene_.boolean(k.name, value); }
void SceneReader::on_string(const Key& k, std::string& value, const std::vector<std::string>& names) {
    value = scene_.string(k.name, value, names);
}
void SceneReader::on_numbers(const Key& k, std::vector<double>& value, const Range& range) {
    value = scene_.numbers(k.name, value, range, k.unit);
}
void SceneReader::on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) {
    const std::vector<std::string> list(names.begin(), names.end());
    const std::string got = scene_.string(k.name, std::string(names[index]), list);
    for (std::size_t i = 0; i < names.size(); ++i)
        if (names[i] == got) index = i;
}

// ---- Canonical / Hasher -----------------------------------------------------------

void Canonical::add(std::string_view name, std::string_view value) { text_ += fmt::format("{}={}\n", name, value); }
void Canonical::line(const Key& k, const std::string& value) {
    if (hashed_only_ && !k.flags.hashed) return;
    add(k.name, value);
}
void Canonical::on_integer(const Key& k, std::int64_t& value, const IntRange&) { line(k, std::to_string(value)); }
void Canonical::on_number(const Key& k, double& value, const Range&) { line(k, format_number(value)); }
void Canonical::on_optional_number(const Key& k, std::optional<double>& value, const Range&) {
    line(k, value ? format_number(*value) : "none");
}
void Canonical::on_boolean(const Key& k, bool& value) { line(k, value ? "true" : "false"); }
void Canonical::on_string(const Key& k, std::string& value, const std::vector<std::string>&) { line(k, quote_text(value)); }
void Canonical::on_numbers(const Key& k, std::vector<double>& value, const Range&) { line(k, number_list(value)); }
void Canonical::on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) {
    line(k, quote_text(names[index]));
}

Hasher::Hasher() : Canonical(true) { add("brittle configuration hash version", std::to_string(kHashVersion)); }

// ---- MarkdownTable ----------------------------------------------------------------

std::string MarkdownTable::markdown() const {
    return "| key | type | default | range / choices | unit | description |\n"
           "|---|---|---|---|---|---|\n" +
           rows_;
}
void MarkdownTable::row(const Key& k, std::string type, std::string def, std::string range) {
    std::string doc(k.doc);
    if (!k.flags.hashed) doc += " (does not affect results: not in the configuration hash)";
    auto cell = [](std::string_view text) {  // a '|' inside a cell would end it
        std::string out;
        for (char c : text) out += c == '|' ? std::string("\\|") : std::string(1, c);
        return out;
    };
    rows_ += fmt::format("| `{}` | {} | {} | {} | {} | {} |\n", k.name, type, cell(def), cell(range), cell(k.unit), cell(doc));
}
void MarkdownTable::on_integer(const Key& k, std::int64_t& value, const IntRange& range) {
    row(k, "integer", fmt::format("`{}`", value), interval(range));
}
void MarkdownTable::on_number(const Key& k, double& value, const Range& range) {
    row(k, "number", fmt::format("`{}`", format_number(value)), interval(range));
}
void MarkdownTable::on_optional_number(const Key& k, std::optional<double>& value, const Range& range) {
    row(k, "number (optional)", value ? fmt::format("`{}`", format_number(*value)) : "unset", interval(range));
}
void MarkdownTable::on_boolean(const Key& k, bool& value) {
    row(k, "boolean", value ? "`true`" : "`false`", "`true`, `false`");
}
void MarkdownTable::on_string(const Key& k, std::string& value, const std::vector<std::string>& names) {
    row(k, "string", fmt::format("`{}`", quote_text(value)), names.empty() ? "any" : name_list(names));
}
void MarkdownTable::on_numbers(const Key& k, std::vector<double>& value, const Range& range) {
    row(k, "array of numbers", fmt::format("`{}`", number_list(value)), "each " + interval(range));
}
void MarkdownTable::on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) {
    row(k, "choice", fmt::format("`\"{}\"`", names[index]), name_list(names));
}

// ---- Perturb ----------------------------------------------------------------------

void Perturb::on_integer(const Key&, std::int64_t& value, const IntRange& range) {
    if (!mine()) return;
    if (value < range.hi) ++value, changed_ = true;
    else if (value > range.lo) --value, changed_ = true;
}
void Perturb::on_number(const Key&, double& value, const Range& range) {
    if (!mine()) return;
    if (auto c = other_number(value, range)) value = *c, changed_ = true;
}
void Perturb::on_optional_number(const Key&, std::optional<double>& value, const Range& range) {
    if (!mine()) return;
    if (!value) {
        if (auto c = other_number(std::numeric_limits<double>::quiet_NaN(), range)) value = *c, changed_ = true;
    } else {
        value.reset();
        changed_ = true;
    }
}
void Perturb::on_boolean(const Key&, bool& value) {
    if (!mine()) return;
    value = !value;
    changed_ = true;
}
void Perturb::on_string(const Key&, std::string& value, const std::vector<std::string>& names) {
    if (!mine()) return;
    if (names.empty()) {
        value += "_changed";
        changed_ = true;
        return;
    }
    for (const auto& n : names)
        if (n != value) {
            value = n;
            changed_ = true;
            return;
        }
}
void Perturb::on_numbers(const Key&, std::vector<double>& value, const Range& range) {
    if (!mine()) return;
    if (!value.empty()) {
        if (auto c = other_number(value.front(), range)) value.front() = *c, changed_ = true;
    } else if (auto c = other_number(std::numeric_limits<double>::quiet_NaN(), range)) {
        value.push_back(*c);
        changed_ = true;
    }
}
void Perturb::on_choice(const Key&, std::size_t& index, std::span<const std::string_view> names) {
    if (!mine() || names.size() < 2) return;
    index = (index + 1) % names.size();
    changed_ = true;
}

}  // namespace brittle::schema
