// Scene keys of the tension test (documented in docs/scenes/lattice_tension.md).
#include <cmath>
#include <limits>
#include <sstream>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/SceneKeys.hpp"
#include "brittle/lattice/Tension.hpp"

namespace brittle::lattice {
namespace {
/// Size of the `--quick` specimen: the smallest of the book's size study (Fig. 3.22b).
constexpr int kQuickNx = 21, kQuickNy = 61;
/// Gauge length of the quick specimen [l_c].
constexpr double kQuickGaugeLength = 4.0;
/// Largest strain increment of the quasi-static method, as a fraction of ε_cr [-]:
/// coarser steps skip over the avalanches that set the peak.
constexpr double kMaxIncrementOverEpsCr = 0.1;
}  // namespace

TensionConfig read_tension_config(Scene& s) {
    s.string("experiment", "cavity", {"cavity", "tension", "biaxial"});
    TensionConfig c = tension_scene_defaults();
    schema::read(s, c);  // the keys: SceneKeys.cpp
    c.validate(&s);
    return c;
}

void TensionConfig::validate(const Scene* scene) const {
    auto fail = [&](const char* key, const std::string& expected) -> void {
        if (scene) throw scene->error(key, expected);
        throw Error(std::string("lattice.tension: ") + key + ": expected " + expected);
    };
    const double L0 = (lattice.ny - 1) * 0.5 * kSqrt3;
    for (double p : gauge_positions) {
        const double top = std::abs(p) * 0.5 * L0 + 0.5 * gauge_length + 1.0;
        if (top >= 0.5 * L0 - grip_rows) {
            std::ostringstream m;
            m << "gauges inside the specimen: |position| L/2 + length/2 + 1 < L/2 - grip rows (L/2 = " << 0.5 * L0
              << " l_c; gauge at " << p << " reaches " << top << ")";
            fail("gauges.positions", m.str());
        }
    }
    if (gauge_width >= lattice.nx - 1) fail("gauges.width_over_lc", "a width below the specimen width nx - 1");
    if (2 * grip_rows + 2 >= lattice.ny) fail("tension.grip_rows", "fewer grip rows than (ny - 2)/2");
    if (method == TensionMethod::quasi_static && qs_strain_increment > kMaxIncrementOverEpsCr * lattice.eps_cr)
        fail("quasi_static.strain_increment", "an increment <= 0.1 eps_cr (coarser steps skip the avalanches)");
    if (method == TensionMethod::quasi_static && thermal_kinetic > 0.0)
        fail("tension.thermal_kinetic", "0 with method = \"quasi_static\" (an equilibrium has no kinetic energy)");
    if (method == TensionMethod::quasi_static && setup == TensionSetup::natural)
        fail("tension.setup", "\"homogeneous\" with method = \"quasi_static\" (an equilibrium has no wave transits)");
    if (!(dt_used() > 0.0) || !std::isfinite(dt_used())) fail("integrator.dt", "a positive time step");
}

TensionConfig quick_tension(TensionConfig c) {
    c.lattice.nx = kQuickNx;
    c.lattice.ny = kQuickNy;
    c.gauge_length = kQuickGaugeLength;
    c.gauge_width = std::min(c.gauge_width, 4.0);
    return c;
}

}  // namespace brittle::lattice
