// md: the [md] scene table; stress (2.10) and stiffness (2.11) of a region.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/md/Config.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/Stress.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Thermostat.hpp"
#include "brittle/lattice/md/VariableCell.hpp"

using namespace brittle;
using namespace brittle::lattice;
using namespace brittle::lattice::md;

TEST_CASE("md config: [md] keys, defaults, thermostat decoration and bad values", "[md]") {
    Scene s = Scene::parse("[md]\npotential = \"morse\"\nmorse_alpha = 5.0\nintegrator = \"beeman\"\n"
                           "run_anyway = true\nthermostat = true\nT0 = 0.02\nunits = \"tungsten\"\n[integrator]\ndt = 0.004\n",
                           "test.toml");
    const MdConfig c = read_md_config(s);
    s.finish();
    CHECK(std::holds_alternative<Morse>(c.pair_potential()));
    CHECK(std::get<Morse>(c.pair_potential()).alpha == 5.0);
    CHECK(std::string(c.make_integrator()->name()) == "nose_hoover");
    CHECK(c.guards().allow_unstable);
    CHECK_FALSE(c.guards().check_energy);  // E is not conserved under the thermostat
    CHECK(c.dt == 0.004);
    CHECK(c.integrator == IntegratorKind::beeman);
    CHECK(c.preset() == &kTungsten);
    Scene d = Scene::parse("", "empty.toml");
    const MdConfig e = read_md_config(d);
    CHECK(std::holds_alternative<LennardJones>(e.pair_potential()));
    CHECK(std::string(e.make_integrator()->name()) == "velocity_verlet");
    CHECK_FALSE(e.guards().allow_unstable);
    CHECK(e.guards().check_energy);
    Scene b = Scene::parse("[md]\nintegrator = \"rk4\"\n", "bad.toml");
    // an unknown integrator is a scene error naming the registry's choices
    CHECK_THROWS_MATCHES(read_md_config(b), ConfigError,
                         Catch::Matchers::Predicate<ConfigError>([](const ConfigError& x) {
                             const std::string m = x.what();
                             for (const auto& n : integrator_names())
                                 if (m.find(n) == std::string::npos) return false;
                             return m.find("md.integrator") != std::string::npos;
                         }, "names md.integrator and every integrator"));
    // a starting instance gives the defaults; MdKeys without the potential leaves md.potential unread
    MdConfig start;
    start.cutoff = 1.5;
    start.integrator = IntegratorKind::gear5;
    Scene p = Scene::parse("[md]\npotential = \"morse\"\n", "fixed.toml");
    MdKeys fixed;
    fixed.potential = false;
    const MdConfig f = read_md_config(p, start, fixed);
    CHECK(f.cutoff == 1.5);
    CHECK(f.integrator == IntegratorKind::gear5);
    CHECK(f.potential == PotentialKind::lennard_jones);
    CHECK_THROWS_AS(p.finish(), ConfigError);  // md.potential is not a key of that run
    Scene n = Scene::parse("[integrator]\ndt = -1.0\n", "bad.toml");
    CHECK_THROWS_AS(read_md_config(n), ConfigError);
}

TEST_CASE("md config: every declared key enters the hash, and docs/scenes/md.md lists every key", "[md]") {
    // the schema's coverage check: changing any one key changes the hash (none is marked no_hash)
    CHECK(schema::hash_coverage_failures(MdConfig{}).empty());
    schema::KeyList keys;
    MdConfig c;
    describe(keys, c);
    REQUIRE(keys.keys().size() == 15);  // the six potential keys and nine of the run
    std::ifstream in(std::filesystem::path(BRITTLE_SOURCE_DIR) / "docs" / "scenes" / "md.md");
    REQUIRE(in);
    std::stringstream doc;
    doc << in.rdbuf();
    for (const auto& k : keys.keys()) {
        INFO(k.name);
        CHECK(doc.str().find("| `" + k.name + "` |") != std::string::npos);
    }
}

TEST_CASE("md stress and stiffness: nearest-neighbour LJ crystal gives C11 = (3 sqrt3/4) 72, Cauchy C12 = C66 = C11/3", "[md]") {
    // cutoff 1.2 r0: nearest neighbours only, k = V''(r0) = 72 ε/r0²; the lattice's C11 = (3√3/4) k
    // (Constants.hpp, L-equations); a disc of R = 8 in a 40 × 40 crystal: ±4 % from the edge of the disc
    Crystal c = triangular_crystal(40, 40, 1.0, true, true);
    Engine e(c.geometry, md_params(), 0.002);
    attach_pair_term(e, LennardJones{}, 1.2, c.box, 0.1);
    const RegionTensors t = region_tensors(e, 20.0, 17.0, 8.0);
    const double C11 = 0.75 * kSqrt3 * 72.0;
    CHECK(t.c1111 == Approx(C11).epsilon(0.04));
    CHECK(t.c2222 == Approx(C11).epsilon(0.04));
    CHECK(t.c1122 == Approx(C11 / 3).epsilon(0.05));
    CHECK(t.sxx == Approx(0.0).margin(1e-9));  // at r0 the nearest-neighbour force is zero
    // stretched by 1 %: σ = (C11 + C12) ε per axis (biaxial), tension positive; the region's
    // stress agrees with the whole cell's virial pressure within the sampling of the disc
    Crystal s = triangular_crystal(40, 40, 1.01, true, true);
    Engine es(s.geometry, md_params(), 0.002);
    auto pair = attach_pair_term(es, LennardJones{}, kLammpsLjCutoff, s.box, 0.3);
    const RegionTensors u = region_tensors(es, 20.0, 17.0, 8.0);
    VariableCell vc(pair, CellDynamics::li_johnson, 1.0, 0.0);
    const auto pi = vc.pressure(es);
    CHECK(u.sxx > 0.0);
    CHECK(u.sxx == Approx(-pi[0]).epsilon(0.05));
    CHECK(u.syy == Approx(-pi[1]).epsilon(0.05));
    CHECK(u.mean_normal() == Approx(-0.5 * (pi[0] + pi[1])).epsilon(0.05));
}
