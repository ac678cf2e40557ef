// The continuum scene through its declared keys: every shipped continuum scene parses,
// a scene and its resolved scene read to the same keys, the defaults that follow other
// keys (damaged ν = 0.8 ν0, damaged m and comminuted m = m0) follow them, and every key
// is in the key tables.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/continuum/SceneIO.hpp"

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::continuum;

namespace {
std::vector<fs::path> shipped_scenes() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(BRITTLE_SOURCE_DIR) / "scenes"))
        if (e.path().extension() == ".toml" && e.path().filename().string().rfind("cavity_continuum_", 0) == 0)
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

MaterialKeys material_of(Scene& s) {
    MaterialKeys m;
    schema::read(s, m);
    return m;
}

/// The canonical text of the keys a scene reads to, and of those its resolved scene reads to.
std::pair<std::string, std::string> round_trip(Scene s, const fs::path& dir = {}) {
    const CavityScene a = read_cavity_scene(s, dir);
    Scene again = Scene::parse(s.resolved(), s.name());
    const CavityScene b = read_cavity_scene(again, dir);
    Scene m1 = Scene::parse(s.resolved(), s.name()), m2 = Scene::parse(again.resolved(), s.name());
    return {canonical(material_of(m1), a), canonical(material_of(m2), b)};
}
}  // namespace

TEST_CASE("continuum scenes: every shipped continuum scene parses and finishes", "[continuum][scene]") {
    const auto scenes = shipped_scenes();
    REQUIRE(scenes.size() >= 2);
    for (const auto& f : scenes) {
        INFO(f.string());
        Scene s = Scene::load(f);
        const CavityScene cs = read_cavity_scene(s, f.parent_path());  // calls finish()
        CHECK(cs.rate.has_value());
    }
}

TEST_CASE("continuum scenes: a scene and its resolved scene read to the same keys", "[continuum][scene]") {
    for (const auto& f : shipped_scenes()) {
        INFO(f.string());
        const auto [a, b] = round_trip(Scene::load(f), f.parent_path());
        CHECK(a == b);
    }
    for (const char* text : {"", "[pristine]\nnu0 = 0.3\nm0 = 0.5\n", "[fronts]\nclosure = \"fixed_ratio\"\n[solver]\nmethod = \"adams\"\n"}) {
        INFO(text);
        const auto [a, b] = round_trip(Scene::parse(text, "inline.toml"));
        CHECK(a == b);
    }
    // with measured parameters: their values are recorded and read back
    const fs::path dir = fs::temp_directory_path() / "brittle_continuum_scene_keys";
    fs::create_directories(dir);
    std::ofstream(dir / "m.json") << R"({"m0": 0.35, "m0_damaged": 0.3, "nu0": 0.2})";
    const auto [a, b] = round_trip(Scene::parse("[material]\njson = \"m.json\"\n", "inline.toml"), dir);
    CHECK(a == b);
    CHECK(a.find("damaged.m=0.3\n") != std::string::npos);
    fs::remove_all(dir);
}

TEST_CASE("continuum scenes: defaults that follow other keys", "[continuum][scene]") {
    Scene s = Scene::parse("[pristine]\nnu0 = 0.3\nm0 = 0.5\n", "inline.toml");
    const CavityScene cs = read_cavity_scene(s);
    CHECK(cs.params.damaged.nu == kDamagedNuOverNu0 * 0.3);
    CHECK(cs.params.damaged.m == 0.5);
    CHECK(cs.params.comminuted.m == 0.5);
    Scene t = Scene::parse("[pristine]\nm0 = 0.5\n[damaged]\nm = 0.42\nnu = 0.21\n", "inline.toml");
    const CavityScene ct = read_cavity_scene(t);
    CHECK(ct.params.damaged.m == 0.42);
    CHECK(ct.params.damaged.nu == 0.21);
    CHECK(ct.params.comminuted.m == 0.5);
}

TEST_CASE("continuum scenes: a bad choice names the choices and the nearest one", "[continuum][scene]") {
    Scene s = Scene::parse("[solver]\nmethod = \"bfd\"\n", "bad.toml");
    try {
        (void)read_cavity_scene(s);
        FAIL("accepted");
    } catch (const ConfigError& e) {
        CHECK(e.key() == "solver.method");
        CHECK(e.line() == 2);
        CHECK(std::string(e.what()).find("one of \"bdf\", \"adams\", \"dopri5\" (did you mean \"bdf\"?)") != std::string::npos);
    }
}

TEST_CASE("continuum scenes: the key tables list every declared key", "[continuum][scene]") {
    schema::KeyList list;
    MaterialKeys m;
    CavityScene cs;
    describe(list, m);
    describe(list, cs);
    const std::string md = keys_markdown();
    REQUIRE(list.keys().size() > 40);
    for (const auto& k : list.keys()) {
        INFO(k.name);
        CHECK(md.find("| `" + k.name + "` |") != std::string::npos);
    }
}
