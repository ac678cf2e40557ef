#include "brittle/common/Scene.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <toml.hpp>

#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"

namespace brittle {

bool Range::contains(double x) const {
    if (std::isnan(x)) return false;
    const bool lo_ok = lo_open ? x > lo : x >= lo;
    const bool hi_ok = hi_open ? x < hi : x <= hi;
    return lo_ok && hi_ok;
}

std::string Range::describe() const {
    const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
    if (!has_lo && !has_hi) return "a finite number";
    if (has_lo && !has_hi) return fmt::format("a number {} {}", lo_open ? ">" : ">=", format_number(lo));
    if (!has_lo) return fmt::format("a number {} {}", hi_open ? "<" : "<=", format_number(hi));
    return fmt::format("a number in {}{}, {}{}", lo_open ? "(" : "[", format_number(lo), format_number(hi), hi_open ? ")" : "]");
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t sub = prev[j - 1] + (std::tolower(a[i - 1]) == std::tolower(b[j - 1]) ? 0 : 1);
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
        }
        std::swap(prev, cur);
    }
    return prev[b.size()];
}

namespace {
constexpr int kCommandLine = -1;  // "line" of a --set override

struct Entry {
    toml::value value;
    int line = 0;  // kCommandLine for overrides
};

std::string show(const toml::value& v) {
    std::ostringstream os;
    if (v.is_string()) os << '"' << v.as_string().str << '"';
    else if (v.is_floating()) os << format_number(v.as_floating());
    else os << v;
    // One line whatever toml11 does with arrays and inline tables.
    std::string s;
    for (char c : os.str()) {
        if (c == '\n') c = ' ';
        if (c == ' ' && !s.empty() && s.back() == ' ') continue;
        s += c;
    }
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

void flatten(const toml::value& table, const std::string& prefix, std::map<std::string, Entry>& out) {
    for (const auto& [k, v] : table.as_table()) {
        const std::string key = prefix.empty() ? k : prefix + "." + k;
        if (v.is_table()) flatten(v, key, out);
        else out[key] = Entry{v, static_cast<int>(v.location().line())};
    }
}

// TOML text must be valid UTF-8 without control characters other than tab, LF and
// CR (TOML 1.0, "Spec").  We check that before toml11 sees the text: Debian's toml11
// 3.7.1 reads past the end of its buffer on some such inputs (found by
// scripts/fuzz; corpus entry tests/fuzz/corpus/scene/toml11_overflow.toml).
void check_plain_text(std::string_view text, const std::string& name) {
    int line = 1;
    for (std::size_t i = 0; i < text.size();) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') ++line;
        if (c < 0x80) {
            if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
                throw ConfigError(name, line, "", "", fmt::format("valid TOML: control character 0x{:02x} in the text", c));
            ++i;
            continue;
        }
        const int len = (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
        bool ok = len > 0 && i + static_cast<std::size_t>(len) <= text.size();
        for (int k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) >> 6) == 0x2;
        if (!ok) throw ConfigError(name, line, "", "", "valid TOML: the text is not valid UTF-8");
        i += static_cast<std::size_t>(len);
    }
}

toml::value parse_toml(std::istream& in, const std::string& name) {
    try {
        return toml::parse(in, name);
    } catch (const toml::syntax_error& e) {
        // toml11's message spans several lines; keep its first informative line.
        std::string msg = e.what();
        for (auto& c : msg)
            if (c == '\n') c = ' ';
        throw ConfigError(name, static_cast<int>(e.location().line()), "", "", "valid TOML: " + msg);
    } catch (const toml::exception& e) {
        throw ConfigError(name, 0, "", "", std::string("valid TOML: ") + e.what());
    }
}
}  // namespace

struct Scene::Impl {
    std::string name;
    std::map<std::string, Entry> entries;
    std::set<std::string> used;        // keys read or accepted
    std::set<std::string> prefixes;    // accepted tables
    // Resolved scene: table -> ordered (key, value text, unit)
    struct Resolved { std::string key, text, unit; };
    std::vector<Resolved> resolved;

    const Entry* find(std::string_view key) {
        used.insert(std::string(key));
        auto it = entries.find(std::string(key));
        return it == entries.end() ? nullptr : &it->second;
    }
    std::string where(int line) const { return line == kCommandLine ? "command line (--set)" : name; }
    ConfigError error(std::string_view key, const Entry* e, std::string expected) const {
        if (!e) return ConfigError(name, 0, std::string(key), "<missing>", std::move(expected));
        return ConfigError(where(e->line), e->line == kCommandLine ? 0 : e->line, std::string(key), show(e->value),
                           std::move(expected));
    }
    void record(std::string_view key, std::string text, std::string_view unit) {
        for (auto& r : resolved)
            if (r.key == key) { r.text = std::move(text); return; }
        resolved.push_back({std::string(key), std::move(text), std::string(unit)});
    }
    void apply_override(const std::string& spec) {
        const auto eq = spec.find('=');
        if (eq == std::string::npos || eq == 0)
            throw ConfigError("command line (--set)", 0, spec, "", "an override of the form table.key=value");
        std::string key = spec.substr(0, eq), text = spec.substr(eq + 1);
        key.erase(0, key.find_first_not_of(' '));
        key.erase(key.find_last_not_of(' ') + 1);
        check_plain_text(text, "command line (--set)");
        std::istringstream in("v = " + text + "\n");
        toml::value v;
        try {
            v = toml::parse(in, "--set").at("v");
        } catch (const std::exception&) {
            v = toml::value(text);  // a bare word: a string
        }
        entries[key] = Entry{v, kCommandLine};
    }
};

Scene::Scene(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Scene::Scene(Scene&&) noexcept = default;
Scene& Scene::operator=(Scene&&) noexcept = default;
Scene::~Scene() = default;

Scene Scene::parse(std::string_view text, std::string name, const std::vector<std::string>& overrides) {
    auto impl = std::make_unique<Impl>();
    impl->name = std::move(name);
    check_plain_text(text, impl->name);
    std::string body(text);
    if (body.empty() || body.back() != '\n') body += '\n';  // toml11 3.7 is fragile at end of input
    std::istringstream in{body};
    const toml::value root = parse_toml(in, impl->name);
    flatten(root, "", impl->entries);
    for (const auto& o : overrides) impl->apply_override(o);
    return Scene(std::move(impl));
}

Scene Scene::load(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
    std::ifstream in(file);
    if (!in) throw ConfigError(file.string(), 0, "", "", "a readable scene file (cannot open it)");
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), file.string(), overrides);
}

double Scene::number(std::string_view key, Range range, std::string_view unit) {
    const Entry* e = impl_->find(key);
    if (!e) throw impl_->error(key, nullptr, "a value (required key): " + range.describe() +
                                                 (unit.empty() ? "" : fmt::format(" [{}]", unit)));
    double x = 0.0;
    if (e->value.is_floating()) x = e->value.as_floating();
    else if (e->value.is_integer()) x = static_cast<double>(e->value.as_integer());
    else throw impl_->error(key, e, range.describe());
    if (!range.contains(x)) throw impl_->error(key, e, range.describe() + (unit.empty() ? "" : fmt::format(" [{}]", unit)));
    impl_->record(key, format_number(x), unit);
    return x;
}

double Scene::number(std::string_view key, double fallback, Range range, std::string_view unit) {
    if (!has(key)) {
        impl_->used.insert(std::string(key));
        impl_->record(key, format_number(fallback), unit);
        return fallback;
    }
    return number(key, range, unit);
}

std::optional<double> Scene::optional_number(std::string_view key, Range range, std::string_view unit) {
    impl_->used.insert(std::string(key));
    if (!has(key)) return std::nullopt;
    return number(key, range, unit);
}

std::int64_t Scene::integer(std::string_view key, std::int64_t fallback, std::int64_t lo, std::int64_t hi) {
    const Entry* e = impl_->find(key);
    std::int64_t n = fallback;
    const std::string expect = fmt::format("an integer in [{}, {}]", lo, hi);
    if (e) {
        if (e->value.is_integer()) n = e->value.as_integer();
        else if (e->value.is_floating() && std::floor(e->value.as_floating()) == e->value.as_floating() &&
                 std::abs(e->value.as_floating()) < 9e15)
            n = static_cast<std::int64_t>(e->value.as_floating());
        else throw impl_->error(key, e, expect);
        if (n < lo || n > hi) throw impl_->error(key, e, expect);
    }
    impl_->record(key, std::to_string(n), "");
    return n;
}

bool Scene::boolean(std::string_view key, bool fallback) {
    const Entry* e = impl_->find(key);
    bool b = fallback;
    if (e) {
        if (!e->value.is_boolean()) throw impl_->error(key, e, "true or false");
        b = e->value.as_boolean();
    }
    impl_->record(key, b ? "true" : "false", "");
    return b;
}

std::string Scene::string(std::string_view key, std::string fallback, const std::vector<std::string>& choices) {
    const Entry* e = impl_->find(key);
    std::string s = std::move(fallback);
    std::string expect = "a string";
    if (!choices.empty()) {
        expect = "one of";
        for (std::size_t i = 0; i < choices.size(); ++i) expect += (i ? ", \"" : " \"") + choices[i] + "\"";
    }
    if (e) {
        if (!e->value.is_string()) throw impl_->error(key, e, expect);
        s = e->value.as_string().str;
        if (!choices.empty() && std::find(choices.begin(), choices.end(), s) == choices.end()) {
            std::string best;
            std::size_t best_d = 1000;
            for (const auto& c : choices)
                if (const auto d = edit_distance(s, c); d < best_d) { best_d = d; best = c; }
            if (best_d <= std::max<std::size_t>(2, best.size() / 3)) expect += fmt::format(" (did you mean \"{}\"?)", best);
            throw impl_->error(key, e, expect);
        }
    }
    impl_->record(key, show(toml::value(s)), "");
    return s;
}

std::optional<std::string> Scene::optional_string(std::string_view key) {
    impl_->used.insert(std::string(key));
    if (!has(key)) return std::nullopt;
    return string(key, "");
}

std::vector<double> Scene::numbers(std::string_view key, std::vector<double> fallback, Range range, std::string_view unit) {
    const Entry* e = impl_->find(key);
    std::vector<double> out = std::move(fallback);
    const std::string expect = "an array of numbers, each " + range.describe();
    if (e) {
        out.clear();
        if (e->value.is_floating() || e->value.is_integer()) {
            out.push_back(e->value.is_floating() ? e->value.as_floating() : static_cast<double>(e->value.as_integer()));
        } else if (e->value.is_array()) {
            for (const auto& v : e->value.as_array()) {
                if (v.is_floating()) out.push_back(v.as_floating());
                else if (v.is_integer()) out.push_back(static_cast<double>(v.as_integer()));
                else throw impl_->error(key, e, expect);
            }
        } else {
            throw impl_->error(key, e, expect);
        }
        for (double x : out)
            if (!range.contains(x)) throw impl_->error(key, e, expect);
    }
    std::string text = "[";
    for (std::size_t i = 0; i < out.size(); ++i) text += (i ? ", " : "") + format_number(out[i]);
    impl_->record(key, text + "]", unit);
    return out;
}

void Scene::record(std::string_view key, double value, std::string_view unit) { impl_->record(key, format_number(value), unit); }
void Scene::record(std::string_view key, std::int64_t value) { impl_->record(key, std::to_string(value), ""); }
void Scene::record(std::string_view key, bool value) { impl_->record(key, value ? "true" : "false", ""); }
void Scene::record(std::string_view key, const std::string& value) { impl_->record(key, show(toml::value(value)), ""); }
void Scene::record(std::string_view key, const std::vector<double>& value, std::string_view unit) {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) text += (i ? ", " : "") + format_number(value[i]);
    impl_->record(key, text + "]", unit);
}
void Scene::forget(std::string_view key) {
    auto& r = impl_->resolved;
    r.erase(std::remove_if(r.begin(), r.end(), [&](const Impl::Resolved& x) { return x.key == key; }), r.end());
}

bool Scene::has(std::string_view key) const { return impl_->entries.count(std::string(key)) != 0; }

void Scene::accept(std::string_view key) {
    impl_->used.insert(std::string(key));
    impl_->prefixes.insert(std::string(key) + ".");
}

void Scene::finish() const {
    for (const auto& [key, entry] : impl_->entries) {
        if (impl_->used.count(key)) continue;
        bool accepted = false;
        for (const auto& p : impl_->prefixes)
            if (key.rfind(p, 0) == 0) accepted = true;
        if (accepted) continue;
        std::string best;
        std::size_t best_d = 1000;
        for (const auto& k : impl_->used)
            if (const auto d = edit_distance(key, k); d < best_d) { best_d = d; best = k; }
        std::string expect = "a known key";
        if (!best.empty() && best_d <= std::max<std::size_t>(3, best.size() / 3))
            expect += fmt::format(" (did you mean '{}'?)", best);
        throw impl_->error(key, &entry, expect + "; this key is unknown");
    }
}

ConfigError Scene::error(std::string_view key, std::string_view expected) const {
    auto it = impl_->entries.find(std::string(key));
    return impl_->error(key, it == impl_->entries.end() ? nullptr : &it->second, std::string(expected));
}

const std::string& Scene::name() const { return impl_->name; }

std::string Scene::resolved() const {
    // Group by table (everything before the last dot), in first-use order.
    std::vector<std::string> tables;
    std::map<std::string, std::vector<const Impl::Resolved*>> by_table;
    for (const auto& r : impl_->resolved) {
        const auto dot = r.key.rfind('.');
        const std::string table = dot == std::string::npos ? "" : r.key.substr(0, dot);
        if (!by_table.count(table)) tables.push_back(table);
        by_table[table].push_back(&r);
    }
    std::stable_partition(tables.begin(), tables.end(), [](const std::string& t) { return t.empty(); });
    std::string out = fmt::format("# resolved scene (defaults filled in) from {}\n", impl_->name);
    for (const auto& t : tables) {
        if (!t.empty()) out += fmt::format("\n[{}]\n", t);
        for (const auto* r : by_table[t]) {
            const auto dot = r->key.rfind('.');
            const std::string leaf = dot == std::string::npos ? r->key : r->key.substr(dot + 1);
            out += fmt::format("{} = {}{}\n", leaf, r->text, r->unit.empty() ? "" : fmt::format("  # [{}]", r->unit));
        }
    }
    return out;
}

void Scene::write_resolved(const std::filesystem::path& file) const { write_file_atomic(file, resolved()); }

}  // namespace brittle
