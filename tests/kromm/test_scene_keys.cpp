// The brittle-kromm scene through its declared keys: the shipped scene parses, a scene
// and its resolved scene read to the same keys, the cross-key checks keep their messages.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/kromm/SceneIO.hpp"

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::kromm;

namespace {
std::vector<fs::path> shipped_scenes() {
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(fs::path(BRITTLE_SOURCE_DIR) / "scenes"))
        if (e.path().extension() == ".toml" && e.path().filename().string().rfind("kromm_", 0) == 0) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}
}  // namespace

TEST_CASE("kromm scenes: every shipped kromm scene parses and finishes", "[kromm][scene]") {
    const auto scenes = shipped_scenes();
    REQUIRE_FALSE(scenes.empty());
    for (const auto& f : scenes) {
        INFO(f.string());
        Scene s = Scene::load(f);
        const KrommScene k = read_scene(s);
        CHECK_FALSE(k.radii.empty());
    }
}

TEST_CASE("kromm scenes: a scene and its resolved scene read to the same keys", "[kromm][scene]") {
    std::vector<Scene> scenes;
    for (const auto& f : shipped_scenes()) scenes.push_back(Scene::load(f));
    scenes.push_back(Scene::parse("", "inline.toml"));
    scenes.push_back(Scene::parse("[medium]\nformulation = \"plane_stress\"\n[solver]\nalgorithm = \"fast\"\n", "inline.toml"));
    for (Scene& s : scenes) {
        INFO(s.name());
        const KrommScene a = read_scene(s);
        Scene again = Scene::parse(s.resolved(), s.name());
        const KrommScene b = read_scene(again);
        CHECK(schema::canonical(a) == schema::canonical(b));
        CHECK(again.resolved() == s.resolved());
    }
}

TEST_CASE("kromm scenes: defaults are the book's figures with the third-order rule", "[kromm][scene]") {
    Scene s = Scene::parse("", "inline.toml");
    const KrommScene k = read_scene(s);
    CHECK(k.solve.scheme == "quadratic");
    CHECK(k.solve.algorithm == Algorithm::automatic);
    CHECK(k.medium.formulation == Formulation::plane_strain);
    CHECK(k.medium.nu == 0.25);
    CHECK(k.radii == std::vector<double>{1.0, 2.5, 4.0});
    CHECK(k.solve.t_end == 10.0);
    CHECK(k.solve.step == 0.01);
}

TEST_CASE("kromm scenes: bad values keep their messages", "[kromm][scene]") {
    auto error_of = [](const std::string& text) -> ConfigError {
        Scene s = Scene::parse(text, "bad.toml");
        try {
            (void)read_scene(s);
        } catch (const ConfigError& e) {
            return e;
        }
        FAIL("accepted: " << text);
        throw std::logic_error("unreachable");
    };
    const ConfigError alg = error_of("[solver]\nalgorithm = \"fats\"\n");
    CHECK(alg.key() == "solver.algorithm");
    CHECK(std::string(alg.what()).find("one of \"auto\", \"direct\", \"fast\" (did you mean \"fast\"?)") != std::string::npos);
    const ConfigError r = error_of("[radii]\nr_over_a = [1.0, 0.5]\n");
    CHECK(r.value() == "0.5");
    CHECK(r.line() == 2);
    const ConfigError t = error_of("[time]\nt_end = 2.0\n");
    CHECK(std::string(t.what()).find("r/a = 4 needs t_end >= 3.04") != std::string::npos);
    CHECK(error_of("[output]\nevry = 2\n").key() == "output.evry");
}

TEST_CASE("kromm scenes: the key table lists every declared key", "[kromm][scene]") {
    schema::KeyList list;
    KrommScene k;
    describe(list, k);
    const std::string md = keys_markdown();
    REQUIRE(list.keys().size() == 10);
    for (const auto& key : list.keys()) {
        INFO(key.name);
        CHECK(md.find("| `" + key.name + "` |") != std::string::npos);
    }
}
