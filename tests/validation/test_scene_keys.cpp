// The brittle-validate scene through its declared keys: the embedded default scene
// parses to the declared defaults, a scene and its resolved scene read to the same keys,
// a bad size names the choices.
#include <catch2/catch.hpp>

#include <string>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/validation/ReportScene.hpp"

using namespace brittle;
namespace v = brittle::validation;

namespace {
v::ReportScene read(Scene& s) {
    v::ReportScene r;
    schema::read(s, r);
    s.finish();
    return r;
}
}  // namespace

TEST_CASE("validation scene: the embedded scene is the declared defaults and round-trips", "[validation][scene]") {
    for (const char* text : {v::kDefaultScene, "", "[report]\nsize = \"full\"\ncases = \"saturation,penetration\"\n"}) {
        INFO(text);
        Scene s = Scene::parse(text, "<embedded validation scene>");
        const v::ReportScene a = read(s);
        Scene again = Scene::parse(s.resolved(), s.name());
        const v::ReportScene b = read(again);
        CHECK(schema::canonical(a) == schema::canonical(b));
    }
    Scene e = Scene::parse(v::kDefaultScene, "<embedded validation scene>");
    CHECK(schema::canonical(read(e)) == schema::canonical(v::ReportScene{}));
}

TEST_CASE("validation scene: a bad size names the choices, an unknown key is refused", "[validation][scene]") {
    Scene s = Scene::parse("[report]\nsize = \"quik\"\n", "bad.toml");
    try {
        (void)read(s);
        FAIL("accepted");
    } catch (const ConfigError& e) {
        CHECK(e.key() == "report.size");
        CHECK(e.line() == 2);
        CHECK(std::string(e.what()).find("one of \"quick\", \"full\" (did you mean \"quick\"?)") != std::string::npos);
    }
    Scene u = Scene::parse("[report]\ncase = \"*\"\n", "bad.toml");
    CHECK_THROWS_AS(read(u), ConfigError);
}
