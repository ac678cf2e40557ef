// The declared scene schema: one describe function drives reading (with the
// Scene's errors), the resolved scene, the Markdown key table and the hash.
#include <catch2/catch.hpp>

#include <algorithm>

#include <fmt/format.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Schema.hpp"

namespace sc = brittle::schema;
using brittle::ConfigError;
using brittle::Range;
using brittle::Scene;

namespace demo {
enum class Law { linear, cubic, count };
inline constexpr auto kLawChoices = sc::choices<Law>({{"linear", Law::linear}, {"cubic", Law::cubic}});

struct Config {
    int rows = 11;
    std::uint64_t seed = 1;
    double stiffness = 50.0;
    std::optional<double> time_unit;
    bool breaking = true;
    std::string title = "demo";
    std::string material = "steel";
    std::vector<double> gauges{0.8, 0.4};
    Law law = Law::linear;
    int threads = 1;
};

void describe(sc::Visitor& v, Config& c) {
    v.integer("grid.rows", c.rows, {3, 1000}, "-", "rows of particles");
    v.integer("grid.seed", c.seed, {0, std::numeric_limits<std::int64_t>::max()}, "-", "random seed");
    v.number("grid.stiffness", c.stiffness, Range::positive(), "force/length", "mean stiffness");
    v.optional_number("grid.time_unit", c.time_unit, Range::positive(), "s", "time unit (unset: the material's)");
    v.boolean("grid.breaking", c.breaking, "links break");
    v.string("title", c.title, "a title");
    v.string("grid.material", c.material, {"steel", "glass"}, "material preset");
    v.numbers("gauges.positions", c.gauges, Range::open(-1.0, 1.0), "L/2", "gauge positions");
    v.choice("grid.law", c.law, kLawChoices, "force law");
    v.integer("run.threads", c.threads, {1, 1024}, "-", "threads", sc::no_hash);
}

/// Another experiment's defaults: a different starting instance.
Config stiff_defaults() {
    Config c;
    c.stiffness = 200.0;
    c.law = Law::cubic;
    return c;
}

bool same(const Config& a, const Config& b) { return sc::canonical(a) == sc::canonical(b); }
}  // namespace demo

namespace {
template <class F>
ConfigError config_error(F&& f) {
    try {
        f();
    } catch (const ConfigError& e) {
        return e;
    }
    FAIL("no ConfigError thrown");
    throw;  // unreachable
}

constexpr const char* kScene = R"(title = "run"
[grid]
rows = 21
stiffness = 70
time_unit = 1e-6
breaking = false
material = "glass"
law = "cubic"
[gauges]
positions = [0.5]
[run]
threads = 4
)";
}  // namespace

// The table must name each enumerator once: checked at compile time by choices<E>.
static_assert(demo::kLawChoices.size() == 2);
static_assert(demo::kLawChoices.name(demo::Law::cubic) == "cubic");
static_assert(demo::kLawChoices.parse("linear") == demo::Law::linear);
static_assert(!demo::kLawChoices.parse("quadratic").has_value());

TEST_CASE("common.schema: the reader fills the struct; absent keys keep the struct's values", "[common][schema]") {
    Scene s = Scene::parse(kScene, "mem.toml");
    demo::Config c;
    sc::read(s, c);
    CHECK_NOTHROW(s.finish());
    CHECK(c.rows == 21);
    CHECK(c.seed == 1);
    CHECK(c.stiffness == 70.0);
    REQUIRE(c.time_unit.has_value());
    CHECK(*c.time_unit == 1e-6);
    CHECK_FALSE(c.breaking);
    CHECK(c.title == "run");
    CHECK(c.material == "glass");
    CHECK(c.gauges == std::vector<double>{0.5});
    CHECK(c.law == demo::Law::cubic);
    CHECK(c.threads == 4);
}

TEST_CASE("common.schema: an experiment's defaults are recorded in the resolved scene", "[common][schema]") {
    Scene s = Scene::parse("[grid]\nrows = 5\n", "mem.toml");
    demo::Config c = demo::stiff_defaults();
    sc::read(s, c);
    CHECK(c.stiffness == 200.0);
    CHECK(c.law == demo::Law::cubic);
    const std::string r = s.resolved();
    CHECK_THAT(r, Catch::Contains("stiffness = 200  # [force/length]"));
    CHECK_THAT(r, Catch::Contains("law = \"cubic\""));
    CHECK_THAT(r, Catch::Contains("rows = 5"));
    CHECK_THAT(r, !Catch::Contains("time_unit"));  // an unset optional is not recorded
}

TEST_CASE("common.schema: read, write resolved, re-read gives the same struct", "[common][schema]") {
    for (const demo::Config& start : {demo::Config{}, demo::stiff_defaults()}) {
        Scene s = Scene::parse(kScene, "mem.toml");
        demo::Config a = start;
        sc::read(s, a);
        Scene again = Scene::parse(s.resolved(), "resolved.toml");
        demo::Config b;  // the generic defaults: the resolved scene must carry every value
        b.time_unit.reset();
        sc::read(again, b);
        CHECK_NOTHROW(again.finish());
        CHECK(demo::same(a, b));
        CHECK(sc::hash(a) == sc::hash(b));
    }
    // Awkward numbers survive the text: shortest exact form.
    const double third = 1.0 / 3.0, two_thirds = 2.0 / 3.0;
    Scene w = Scene::parse(fmt::format("[grid]\nstiffness = {}\n[gauges]\npositions = [{}, {}]\n", two_thirds, third, 1e-300),
                           "mem.toml");
    demo::Config b;
    sc::read(w, b);
    Scene back = Scene::parse(w.resolved(), "resolved.toml");
    demo::Config c;
    sc::read(back, c);
    CHECK(sc::canonical(b) == sc::canonical(c));
    CHECK(c.stiffness == two_thirds);
    CHECK(c.gauges == std::vector<double>{third, 1e-300});
}

TEST_CASE("common.schema: errors carry file, line, key and expectation", "[common][schema][bad]") {
    SECTION("out of range") {
        const auto e = config_error([] {
            Scene s = Scene::parse("[grid]\nrows = 1\n", "bad.toml");
            demo::Config c;
            sc::read(s, c);
        });
        CHECK(e.file() == "bad.toml");
        CHECK(e.line() == 2);
        CHECK(e.key() == "grid.rows");
        CHECK(e.expected() == "an integer in [3, 1000]");
    }
    SECTION("bad choice names the choices and the nearest") {
        const auto e = config_error([] {
            Scene s = Scene::parse("[grid]\n\nlaw = \"cubik\"\n", "bad.toml");
            demo::Config c;
            sc::read(s, c);
        });
        CHECK(e.line() == 3);
        CHECK(e.key() == "grid.law");
        CHECK(e.value() == "\"cubik\"");
        CHECK_THAT(e.expected(), Catch::Contains("one of \"linear\", \"cubic\""));
        CHECK_THAT(e.expected(), Catch::Contains("did you mean \"cubic\"?"));
    }
    SECTION("wrong type") {
        const auto e = config_error([] {
            Scene s = Scene::parse("[grid]\nbreaking = 1\n", "bad.toml");
            demo::Config c;
            sc::read(s, c);
        });
        CHECK(e.key() == "grid.breaking");
        CHECK(e.expected() == "true or false");
    }
    SECTION("unknown key: finish() suggests a declared one") {
        const auto e = config_error([] {
            Scene s = Scene::parse("[grid]\nstifness = 3\n", "bad.toml");
            demo::Config c;
            sc::read(s, c);
            s.finish();
        });
        CHECK(e.line() == 2);
        CHECK(e.key() == "grid.stifness");
        CHECK_THAT(e.expected(), Catch::Contains("did you mean 'grid.stiffness'?"));
    }
}

TEST_CASE("common.schema: the hash follows every hashed key and ignores no_hash keys", "[common][schema][hash]") {
    const auto failures = sc::hash_coverage_failures(demo::Config{});
    CHECK(failures.empty());
    for (const auto& f : failures) UNSCOPED_INFO(f);
    // The generic check does visit every key (and can fail): a hasher that skips one is caught.
    sc::KeyList list;
    demo::Config c;
    describe(list, c);
    CHECK(list.keys().size() == 10);
    CHECK(std::count_if(list.keys().begin(), list.keys().end(), [](const auto& k) { return !k.hashed; }) == 1);
    const auto forgetful = sc::hash_coverage_failures(demo::Config{}, [](sc::Visitor& v, demo::Config& x) {
        if (dynamic_cast<sc::Hasher*>(&v)) {
            demo::Config tmp = x;
            tmp.stiffness = 1.0;  // the hash ignores stiffness
            describe(v, tmp);
        } else {
            describe(v, x);
        }
    });
    REQUIRE(forgetful.size() == 1);
    CHECK_THAT(forgetful[0], Catch::Contains("grid.stiffness"));
    // A no_hash key changes nothing, a hashed one changes the hash.
    demo::Config a, b;
    b.threads = 8;
    CHECK(sc::hash(a) == sc::hash(b));
    b.rows = 12;
    CHECK(sc::hash(a) != sc::hash(b));
}

TEST_CASE("common.schema: the hash is versioned FNV-1a 64 of the canonical text", "[common][schema][hash]") {
    // FNV-1a 64 reference values (Fowler–Noll–Vo test vectors: "" and "a").
    CHECK(sc::fnv1a64("") == 0xcbf29ce484222325ULL);
    CHECK(sc::fnv1a64("a") == 0xaf63dc4c8601ec8cULL);
    sc::Hasher h;
    demo::Config c;
    describe(h, c);
    CHECK(h.text().rfind("brittle configuration hash version=2\n", 0) == 0);
    CHECK_THAT(h.text(), Catch::Contains("grid.law=\"linear\"\n"));
    CHECK_THAT(h.text(), !Catch::Contains("run.threads"));
    CHECK(h.value() == sc::fnv1a64(h.text()));
    const std::string m = sc::hash_version_mismatch(1);
    CHECK_THAT(m, Catch::Contains("configuration hash version 1"));
    CHECK_THAT(m, Catch::Contains("this build writes version 2"));
}

TEST_CASE("common.schema: the Markdown key table", "[common][schema][docs]") {
    const std::string t = sc::markdown(demo::stiff_defaults());
    CHECK(t.rfind("| key | type | default | range / choices | unit | description |\n|---|---|---|---|---|---|\n", 0) == 0);
    CHECK_THAT(t, Catch::Contains("| `grid.rows` | integer | `11` | [3, 1000] | - | rows of particles |\n"));
    CHECK_THAT(t, Catch::Contains("| `grid.stiffness` | number | `200` | > 0 | force/length | mean stiffness |\n"));
    CHECK_THAT(t, Catch::Contains("| `grid.time_unit` | number (optional) | unset | > 0 | s |"));
    CHECK_THAT(t, Catch::Contains("| `grid.law` | choice | `\"cubic\"` | `\"linear\"`, `\"cubic\"` |  | force law |\n"));
    CHECK_THAT(t, Catch::Contains("| `gauges.positions` | array of numbers | `[0.8, 0.4]` | each (-1, 1) | L/2 |"));
    CHECK_THAT(t, Catch::Contains("| `run.threads` | integer | `1` | [1, 1024] | - | threads (does not affect results"));
    CHECK(std::count(t.begin(), t.end(), '\n') == 2 + 10);
    // a '|' in a description is escaped, so that it does not end the cell
    struct Piped {
        double x = 1.0;
    };
    sc::MarkdownTable m;
    Piped p;
    struct Describe {
        static void run(sc::Visitor& v, Piped& q) { v.number("a.x", q.x, Range::any(), "-", "|f| below this"); }
    };
    Describe::run(m, p);
    CHECK_THAT(m.markdown(), Catch::Contains("| \\|f\\| below this |"));
}
