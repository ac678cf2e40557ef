// §3.2 particle-dynamics "concrete" plate impact (Figs. 3.16–3.17), quick size.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "../LatticeTestConfigs.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/experiments/ConcreteImpact.hpp"

using namespace brittle;
using namespace brittle::lattice;

namespace {
ConcreteImpactConfig quick(double v_over_CL) {
    ConcreteImpactConfig c = brittle::lattice::testing::quick_book_concrete();
    c.v_over_CL = v_over_CL;
    c.t_end_over_transit = 1.5;
    return c;
}
}  // namespace

TEST_CASE("experiments: concrete geometry has aggregates at area fraction 0.5, no links across the interface, and is deterministic",
          "[experiments][concrete]") {
    const ConcreteImpactConfig c = quick(0.04);
    const ConcreteGeometry a = make_concrete_geometry(c), b = make_concrete_geometry(c);
    const double frac = static_cast<double>(std::accumulate(a.aggregate.begin(), a.aggregate.end(), 0)) / a.aggregate.size();
    // §3.2: "the area fraction of the aggregates is approximately 0.5"; the discs stop at the
    // first one that reaches it, so the excess is at most one disc (r ≤ 4 here, 1218 atoms)
    CHECK(frac >= 0.5);
    CHECK(frac < 0.56);
    for (std::size_t l = 0; l < a.geometry.links(); ++l) REQUIRE(a.in_flyer[a.geometry.link_i[l]] == a.in_flyer[a.geometry.link_j[l]]);
    CHECK(a.geometry.x == b.geometry.x);
    CHECK(a.geometry.link_k == b.geometry.link_k);
    // aggregate links are k_a/k = 4 stiffer than the same link of the plain lattice
    std::size_t stiff = 0;
    for (auto s : a.link_aggregate) stiff += s;
    CHECK(stiff > 0);
}

TEST_CASE("experiments: concrete impact keeps the centre of mass at rest and breaks nothing without impact",
          "[experiments][concrete]") {
    // v → 0: the initial state is stress-free (the disordered faces start beyond contact), so no link breaks
    const ConcreteImpactResult still = run_concrete_impact(quick(1e-6));
    CHECK(still.broken_links == 0);
    CHECK_FALSE(still.transected);  // nothing broken: the whole target hangs together (P5)
    CHECK(still.scab_thickness == Approx(still.target_thickness).epsilon(1e-12));
    // §3.2 (Holian et al. 1992): flyer at 2v_P/3, target at −v_P/3 — total momentum 0
    const ConcreteImpactResult r = run_concrete_impact(quick(0.24));
    const double vP = 0.24 * ReducedConstants::make(50.0).C_L;
    const double scale = vP * static_cast<double>(r.particles);
    CHECK(std::abs(r.history.front().momentum_y) < 1e-12 * scale);
    CHECK(std::abs(r.momentum_y) < 1e-9 * scale);  // rollers and contacts exert no net y force
    CHECK(r.history.front().v_target - r.history.front().v_flyer == Approx(vP).epsilon(1e-12));
    CHECK(r.broken_links > 0);
    // the high-velocity impact damages most of the target (Fig. 3.17b: crushing)
    CHECK(r.damaged_band_fraction > 0.5);
    CHECK(r.transected);  // crushed: no intact path from the free surface to the impact face
    CHECK(r.scab_thickness < 0.5 * r.target_thickness);
}

TEST_CASE("experiments: concrete scene rejects lattice.ny (the rows are flyer + target)", "[experiments][concrete]") {
    Scene s = Scene::parse("experiment = \"concrete_impact\"\n[lattice]\nny = 10\n", "bad.toml");
    CHECK_THROWS_AS(read_concrete_impact_config(s), ConfigError);
}
