#pragma once
/// \file Schema.hpp
/// A declared scene schema: each configuration struct declares each of its scene
/// keys once, in a `describe` function found by argument-dependent lookup,
///
///     void describe(schema::Visitor& v, LatticeParams& p) {
///         v.integer("lattice.nx", p.nx, {3, 20000}, "-", "particles per row");
///         v.number("lattice.alpha_l", p.alpha_l, Range::left_open(0, 1), "-", "geometric order parameter");
///         v.choice("lattice.compression", p.compression, kCompressionChoices, "compression branch");
///         v.boolean("lattice.periodic_x", p.periodic_x, "periodic in x");
///         v.integer("run.threads", p.threads, {1, 1024}, "-", "OpenMP threads", schema::no_hash);
///     }
///
/// and every use of the keys comes from that one declaration, through a visitor:
///
/// - `SceneReader` (or `schema::read(scene, config)`) reads the keys from a Scene
///   with the Scene's own checks and messages (file, line, key, value, expectation;
///   unknown keys with "did you mean" from `Scene::finish()`).  The default of a
///   key is the value the struct holds when `describe` is called: an experiment
///   with other defaults starts from another instance (`concrete_defaults()`), and
///   the resolved scene records the value that ran.
/// - `MarkdownTable` (or `schema::markdown(config)`) writes the key table of the
///   docs: key, type, default, range or choices, unit, description.
/// - `Hasher` (or `schema::hash(config)`) hashes, with FNV-1a 64, the canonical
///   text `name=value` of every key not flagged `no_hash`, after a line naming the
///   hash version `kHashVersion`.  A checkpoint stores that version, and a build
///   refuses one of another version by name (`hash_version_mismatch`).
/// - `Canonical` writes the canonical text of every key (hashed or not): two
///   configurations with the same text are the same configuration.
/// - `KeyList` and `Perturb` serve tests: `hash_coverage_failures` changes each key
///   in turn and checks that the hash follows every hashed key and ignores the
///   others.
///
/// A choice maps names to the enumerators of an enum that ends with a `count`
/// enumerator; its table, made by `schema::choices<E>({...})`, must name each
/// enumerator exactly once, which is checked at compile time (a table that misses
/// an enumerator does not compile).  A value outside the table is a scene error
/// naming the choices.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"

namespace brittle::schema {

/// Version of the configuration hash that `Hasher` computes.  Version 1 was the
/// hand-written per-experiment hashes; checkpoints store the version they were
/// written with and a build refuses any other.
inline constexpr int kHashVersion = 2;

/// The message for a checkpoint (or any record) whose configuration hash has
/// version `found`: "configuration hash version 1 ...; this build writes version 2 ...".
std::string hash_version_mismatch(int found);

/// FNV-1a 64 offset basis (Fowler–Noll–Vo, http://www.isthe.com/chongo/tech/comp/fnv/).
inline constexpr std::uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
/// FNV-1a 64 over `bytes`, continuing from `h`.
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnvOffset);

/// An admissible interval for an integer, both ends closed.
struct IntRange {
    std::int64_t lo = std::numeric_limits<std::int64_t>::min();
    std::int64_t hi = std::numeric_limits<std::int64_t>::max();
};

/// Per-key flags.  `hashed` false: the key does not affect results (threads,
/// snapshot cadence, progress), so it is left out of the configuration hash.
struct Flags {
    bool hashed = true;
};
inline constexpr Flags no_hash{false};

/// One name of a choice and the enumerator it stands for.
template <class E>
struct Choice {
    std::string_view name;
    E value;
};

/// The names of an enum's enumerators, one per enumerator, indexed by the
/// enumerator's value.  Made by `choices<E>`.
template <class E, std::size_t N>
struct ChoiceTable {
    std::array<std::string_view, N> names{};  ///< names[static_cast<size_t>(e)]

    static constexpr std::size_t size() { return N; }
    constexpr std::string_view name(E e) const { return names[index(e)]; }
    static constexpr std::size_t index(E e) { return static_cast<std::size_t>(e); }
    static constexpr E value(std::size_t i) { return static_cast<E>(i); }
    /// The enumerator named `name`, or none.
    constexpr std::optional<E> parse(std::string_view name) const {
        for (std::size_t i = 0; i < N; ++i)
            if (names[i] == name) return value(i);
        return std::nullopt;
    }
};

namespace detail {
// Called only when a choice table is not exhaustive; not constexpr, so the
// consteval `choices` that reaches it fails to compile with this name in the message.
inline void choice_table_must_name_each_enumerator_exactly_once() {}
}  // namespace detail

/// The choice table of enum `E` (which must end with a `count` enumerator, and
/// whose enumerators run 0 .. count-1): `entries` must name each enumerator exactly
/// once with distinct non-empty names; otherwise the program does not compile.
template <class E, std::size_t N>
consteval ChoiceTable<E, N> choices(const Choice<E> (&entries)[N]) {
    static_assert(std::is_enum_v<E>, "a choice maps names to an enum");
    static_assert(N == static_cast<std::size_t>(E::count), "a choice table names every enumerator of the enum (E::count)");
    ChoiceTable<E, N> t;
    std::array<bool, N> seen{};
    for (std::size_t i = 0; i < N; ++i) {
        const auto k = static_cast<std::size_t>(entries[i].value);
        if (k >= N || seen[k] || entries[i].name.empty()) detail::choice_table_must_name_each_enumerator_exactly_once();
        for (std::size_t j = 0; j < i; ++j)
            if (entries[j].name == entries[i].name) detail::choice_table_must_name_each_enumerator_exactly_once();
        seen[k] = true;
        t.names[k] = entries[i].name;
    }
    return t;
}

/// What a visitor is told about a key besides its value.
struct Key {
    std::string_view name;  ///< dotted scene key, e.g. "lattice.nx"
    std::string_view unit;  ///< unit ("-" dimensionless, "" none)
    std::string_view doc;   ///< one-line description
    Flags flags;
};

/// The one interface a `describe` function talks to.  The front-end members take
/// the struct's field by reference (its value is the key's default) and hand it to
/// the visitor as one of seven value kinds.
class Visitor {
public:
    virtual ~Visitor() = default;

    template <class I>
        requires std::is_integral_v<I> && (!std::is_same_v<I, bool>)
    void integer(std::string_view key, I& field, IntRange range, std::string_view unit, std::string_view doc, Flags f = {}) {
        auto v = static_cast<std::int64_t>(field);
        on_integer(Key{key, unit, doc, f}, v, range);
        field = static_cast<I>(v);
    }
    void number(std::string_view key, double& field, Range range, std::string_view unit, std::string_view doc, Flags f = {}) {
        on_number(Key{key, unit, doc, f}, field, range);
    }
    /// A number that may be absent (no default).
    void optional_number(std::string_view key, std::optional<double>& field, Range range, std::string_view unit,
                         std::string_view doc, Flags f = {}) {
        on_optional_number(Key{key, unit, doc, f}, field, range);
    }
    void boolean(std::string_view key, bool& field, std::string_view doc, Flags f = {}) {
        on_boolean(Key{key, "", doc, f}, field);
    }
    /// A free string.
    void string(std::string_view key, std::string& field, std::string_view doc, Flags f = {}) {
        on_string(Key{key, "", doc, f}, field, {});
    }
    /// A string that must be one of `names` (for a name that selects data, not an
    /// enum, e.g. a material preset; an enum takes `choice`).
    void string(std::string_view key, std::string& field, const std::vector<std::string>& names, std::string_view doc,
                Flags f = {}) {
        on_string(Key{key, "", doc, f}, field, names);
    }
    void numbers(std::string_view key, std::vector<double>& field, Range range, std::string_view unit, std::string_view doc,
                 Flags f = {}) {
        on_numbers(Key{key, unit, doc, f}, field, range);
    }
    template <class E, std::size_t N>
    void choice(std::string_view key, E& field, const ChoiceTable<E, N>& table, std::string_view doc, Flags f = {}) {
        std::size_t i = ChoiceTable<E, N>::index(field);
        if (i >= N) throw Error(std::string("schema: ") + std::string(key) + " holds a value outside its choice table");
        on_choice(Key{key, "", doc, f}, i, std::span<const std::string_view>(table.names));
        field = ChoiceTable<E, N>::value(i);
    }

protected:
    virtual void on_integer(const Key& k, std::int64_t& value, const IntRange& range) = 0;
    virtual void on_number(const Key& k, double& value, const Range& range) = 0;
    virtual void on_optional_number(const Key& k, std::optional<double>& value, const Range& range) = 0;
    virtual void on_boolean(const Key& k, bool& value) = 0;
    virtual void on_string(const Key& k, std::string& value, const std::vector<std::string>& names) = 0;
    virtual void on_numbers(const Key& k, std::vector<double>& value, const Range& range) = 0;
    /// `index` is the position of the value in `names`.
    virtual void on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) = 0;
};

/// Reads every declared key from a Scene, with the Scene's checks and messages;
/// absent keys keep the field's value, which the resolved scene records.
class SceneReader final : public Visitor {
public:
    explicit SceneReader(Scene& scene) : scene_(scene) {}

protected:
    void on_integer(const Key& k, std::int64_t& value, const IntRange& range) override;
    void on_number(const Key& k, double& value, const Range& range) override;
    void on_optional_number(const Key& k, std::optional<double>& value, const Range& range) override;
    void on_boolean(const Key& k, bool& value) override;
    void on_string(const Key& k, std::string& value, const std::vector<std::string>& names) override;
    void on_numbers(const Key& k, std::vector<double>& value, const Range& range) override;
    void on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) override;

private:
    Scene& scene_;
};

/// The canonical text of the keys, one `name=value` line each (numbers in their
/// shortest exact form, strings quoted and escaped, absent optionals `none`).
/// `hashed_only`: leave out the keys flagged `no_hash`.
class Canonical : public Visitor {
public:
    explicit Canonical(bool hashed_only = false) : hashed_only_(hashed_only) {}
    const std::string& text() const { return text_; }
    /// Adds a line that no key declares (e.g. the experiment's name).
    void add(std::string_view name, std::string_view value);

protected:
    void on_integer(const Key& k, std::int64_t& value, const IntRange& range) override;
    void on_number(const Key& k, double& value, const Range& range) override;
    void on_optional_number(const Key& k, std::optional<double>& value, const Range& range) override;
    void on_boolean(const Key& k, bool& value) override;
    void on_string(const Key& k, std::string& value, const std::vector<std::string>& names) override;
    void on_numbers(const Key& k, std::vector<double>& value, const Range& range) override;
    void on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) override;

private:
    void line(const Key& k, const std::string& value);
    bool hashed_only_;
    std::string text_;
};

/// The configuration hash (version kHashVersion): FNV-1a 64 of the canonical text
/// of every hashed key, after the line "brittle configuration hash version 2".
class Hasher final : public Canonical {
public:
    Hasher();
    std::uint64_t value() const { return fnv1a64(text()); }
};

/// The Markdown key table: | key | type | default | range / choices | unit | description |.
class MarkdownTable final : public Visitor {
public:
    /// The table (header and one row per key, in declaration order), ending with a newline.
    std::string markdown() const;

protected:
    void on_integer(const Key& k, std::int64_t& value, const IntRange& range) override;
    void on_number(const Key& k, double& value, const Range& range) override;
    void on_optional_number(const Key& k, std::optional<double>& value, const Range& range) override;
    void on_boolean(const Key& k, bool& value) override;
    void on_string(const Key& k, std::string& value, const std::vector<std::string>& names) override;
    void on_numbers(const Key& k, std::vector<double>& value, const Range& range) override;
    void on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) override;

private:
    void row(const Key& k, std::string type, std::string def, std::string range);
    std::string rows_;
};

/// The declared keys, in order: name and whether it is hashed.
class KeyList final : public Visitor {
public:
    struct Entry {
        std::string name;
        bool hashed;
    };
    const std::vector<Entry>& keys() const { return keys_; }

protected:
    void on_integer(const Key& k, std::int64_t&, const IntRange&) override { add(k); }
    void on_number(const Key& k, double&, const Range&) override { add(k); }
    void on_optional_number(const Key& k, std::optional<double>&, const Range&) override { add(k); }
    void on_boolean(const Key& k, bool&) override { add(k); }
    void on_string(const Key& k, std::string&, const std::vector<std::string>&) override { add(k); }
    void on_numbers(const Key& k, std::vector<double>&, const Range&) override { add(k); }
    void on_choice(const Key& k, std::size_t&, std::span<const std::string_view>) override { add(k); }

private:
    void add(const Key& k) { keys_.push_back({std::string(k.name), k.flags.hashed}); }
    std::vector<Entry> keys_;
};

/// Changes the key at position `target` (declaration order) to another value its
/// range or choices admit, and leaves every other key alone.  `changed()` is false
/// when the key admits one value only.
class Perturb final : public Visitor {
public:
    explicit Perturb(std::size_t target) : target_(target) {}
    bool changed() const { return changed_; }

protected:
    void on_integer(const Key& k, std::int64_t& value, const IntRange& range) override;
    void on_number(const Key& k, double& value, const Range& range) override;
    void on_optional_number(const Key& k, std::optional<double>& value, const Range& range) override;
    void on_boolean(const Key& k, bool& value) override;
    void on_string(const Key& k, std::string& value, const std::vector<std::string>& names) override;
    void on_numbers(const Key& k, std::vector<double>& value, const Range& range) override;
    void on_choice(const Key& k, std::size_t& index, std::span<const std::string_view> names) override;

private:
    bool mine() { return index_++ == target_; }
    std::size_t target_, index_ = 0;
    bool changed_ = false;
};

// ---- one-line uses of a struct's `describe` (found by argument-dependent lookup) ----

/// Reads `config`'s keys from `scene` (absent keys keep the values `config` holds).
template <class T>
void read(Scene& scene, T& config) {
    SceneReader r(scene);
    describe(r, config);
}

/// The configuration hash (version kHashVersion) of `config`.
template <class T>
std::uint64_t hash(T config) {
    Hasher h;
    describe(h, config);
    return h.value();
}

/// The canonical text of every key of `config`, hashed or not.
template <class T>
std::string canonical(T config) {
    Canonical c;
    describe(c, config);
    return c.text();
}

/// The Markdown key table of `config` (its values are the defaults shown).
template <class T>
std::string markdown(T config) {
    MarkdownTable m;
    describe(m, config);
    return m.markdown();
}

/// Changes each declared key of `base` in turn (through `describe_fn(Visitor&, T&)`)
/// and returns one message per key whose change the hash does not follow (a hashed
/// key) or does follow (a `no_hash` key).  Empty: the hash covers exactly the hashed keys.
template <class T, class F>
std::vector<std::string> hash_coverage_failures(const T& base, F&& describe_fn) {
    KeyList list;
    T copy = base;
    describe_fn(list, copy);
    auto hash_of = [&](T c) {
        Hasher h;
        describe_fn(h, c);
        return h.value();
    };
    const std::uint64_t h0 = hash_of(base);
    std::vector<std::string> failures;
    for (std::size_t i = 0; i < list.keys().size(); ++i) {
        T changed = base;
        Perturb p(i);
        describe_fn(p, changed);
        if (!p.changed()) continue;
        const bool differs = hash_of(changed) != h0;
        const auto& key = list.keys()[i];
        if (key.hashed && !differs) failures.push_back(key.name + ": hashed, but changing it leaves the hash");
        if (!key.hashed && differs) failures.push_back(key.name + ": marked no_hash, but changing it changes the hash");
    }
    return failures;
}

template <class T>
std::vector<std::string> hash_coverage_failures(const T& base) {
    return hash_coverage_failures(base, [](Visitor& v, T& c) { describe(v, c); });
}

}  // namespace brittle::schema
