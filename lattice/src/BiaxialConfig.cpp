// Scene keys of the biaxial test (documented in docs/scenes/lattice_tension.md).
#include <sstream>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Biaxial.hpp"
#include "brittle/lattice/SceneKeys.hpp"

namespace brittle::lattice {
namespace {
/// `--quick` specimen, also nearly square (20.5 × 20.8 l_c).
constexpr int kQuickNx = 21, kQuickNy = 25;
}  // namespace

BiaxialConfig read_biaxial_config(Scene& s) {
    s.string("experiment", "cavity", {"cavity", "tension", "biaxial"});
    BiaxialConfig c;  // the book specimen of §3.3.2 (101 × 117) and its defaults
    schema::read(s, c);  // the keys: SceneKeys.cpp
    c.validate(&s);
    return c;
}

void BiaxialConfig::validate(const Scene* scene) const {
    auto fail = [&](const char* key, const std::string& expected) -> void {
        if (scene) throw scene->error(key, expected);
        throw Error(std::string("lattice.biaxial: ") + key + ": expected " + expected);
    };
    if (ratios.empty()) fail("biaxial.ratios", "at least one contraction ratio");
    for (double r : ratios)
        if (!(r > -1.0 / 0.1) || !(r < 10.0)) fail("biaxial.ratios", "ratios r_c in (-10, 10)");
    if (lattice.nx < 5 || lattice.ny < 5) fail("lattice.nx", "a specimen of at least 5 x 5 particles (the frame is one layer)");
}

BiaxialConfig quick_biaxial(BiaxialConfig c) {
    c.lattice.nx = kQuickNx;
    c.lattice.ny = kQuickNy;
    return c;
}

}  // namespace brittle::lattice
