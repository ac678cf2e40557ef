// Scene keys of the tension test (documented in docs/scenes/lattice_tension.md).
#include <cmath>
#include <limits>
#include <sstream>

#include "brittle/common/Error.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Tension.hpp"

namespace brittle::lattice {
namespace {
/// Size of the `--quick` specimen: the smallest of the book's size study (Fig. 3.22b).
constexpr int kQuickNx = 21, kQuickNy = 61;
/// Gauge length of the quick specimen [l_c].
constexpr double kQuickGaugeLength = 4.0;
/// Book specimen of §3.3.1 (85 × 243 particles).
constexpr int kBookTensionNx = 85, kBookTensionNy = 243;
/// Largest strain increment of the quasi-static method, as a fraction of ε_cr [-]:
/// coarser steps skip over the avalanches that set the peak.
constexpr double kMaxIncrementOverEpsCr = 0.1;
}  // namespace

LatticeParams read_lattice_table(Scene& s, int nx_default, int ny_default) {
    LatticeParams p;
    p.nx = static_cast<int>(s.integer("lattice.nx", nx_default, 3, 20000));
    p.ny = static_cast<int>(s.integer("lattice.ny", ny_default, 3, 20000));
    p.k_mean = s.number("lattice.k_mean", kBookMeanStiffness, Range::positive(), "force/length (reduced)");
    p.alpha_l = s.number("lattice.alpha_l", 0.01, Range::left_open(0.0, 1.0), "-");
    p.beta_l = s.number("lattice.beta_l", 0.6, Range::closed(0.0, 1.0), "-");
    p.eps_cr = s.number("lattice.eps_cr", 0.001, Range::positive(), "-");
    p.breaking = s.boolean("lattice.breaking", true);
    const std::string law = s.string("lattice.compression", "born_mayer", {"born_mayer", "hooke"});
    p.compression = law == "hooke" ? CompressionKind::hooke : CompressionKind::born_mayer;
    p.wall_B = s.number("lattice.wall_B", 5.0, Range::positive(), "-");
    p.contacts = s.boolean("lattice.contacts", true);
    p.contact_skin = s.number("lattice.contact_skin", 0.3, Range::left_open(0.0, 2.0), "l_c");
    const std::string dm = s.string("lattice.disorder_model", "node_normal", {"node_normal", "node_disk", "node_normal_wide"});
    p.disorder_model = dm == "node_disk"          ? DisorderModel::node_disk
                       : dm == "node_normal_wide" ? DisorderModel::node_normal_wide
                                                  : DisorderModel::node_normal;
    p.stress_free_overlaps = s.string("lattice.initial_overlaps", "stress_free", {"stress_free", "printed"}) == "stress_free";
    return p;
}

Guards read_guards(Scene& s) {
    Guards g;
    s.string("integrator.scheme", "velocity_verlet", {"velocity_verlet"});
    g.max_energy_error = s.number("integrator.max_energy_error", 0.02, Range::positive(), "-");
    g.check_every = static_cast<int>(s.integer("integrator.check_every", 100, 1, 1000000000));
    g.max_step_displacement = s.number("integrator.max_step_displacement", 0.1, Range::left_open(0.0, 1.0), "l_c");
    return g;
}

TensionConfig read_tension_config(Scene& s) {
    TensionConfig c;
    s.string("experiment", "cavity", {"cavity", "tension", "biaxial"});
    c.lattice = read_lattice_table(s, kBookTensionNx, kBookTensionNy);
    c.guards = read_guards(s);
    c.dt = s.number("integrator.dt", 0.0, Range::non_negative(), "reduced time (0: automatic)");
    c.dt_cap = s.number("integrator.dt_cap", 0.01, Range::positive(), "reduced time");
    c.steps_per_eps_cr = static_cast<int>(s.integer("integrator.steps_per_eps_cr", 1000, 10, 100000000));
    c.strain_rate_per_s = s.number("tension.strain_rate_per_s", 1e7, Range::positive(), "1/s");
    c.material = strain_rate_preset(s.string("tension.material", "alumina_book", strain_rate_preset_names()));
    if (auto tu = s.optional_number("tension.time_unit_s", Range::positive(), "s")) c.material.time_unit_s = *tu;
    const std::string setup = s.string("tension.setup", "homogeneous", {"homogeneous", "natural"});
    c.setup = setup == "natural" ? TensionSetup::natural : TensionSetup::homogeneous;
    const std::string method = s.string("tension.method", "dynamic", {"dynamic", "quasi_static"});
    c.method = method == "quasi_static" ? TensionMethod::quasi_static : TensionMethod::dynamic;
    c.nu_eps = s.number("tension.nu_eps", 1.0 / 3.0, Range::right_open(0.0, 1.0), "-");
    c.grip_rows = static_cast<int>(s.integer("tension.grip_rows", 1, 1, 100));
    c.max_strain = s.number("tension.max_strain", 0.01, Range::positive(), "-");
    c.stop_fraction = s.number("tension.stop_fraction", 0.3, Range::open(0.0, 1.0), "-");
    c.seed = static_cast<std::uint64_t>(s.integer("tension.seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
    c.thermal_kinetic = s.number("tension.thermal_kinetic", 0.0, Range::non_negative(), "reduced energy per particle (kT)");
    c.gauge_positions = s.numbers("gauges.positions", {0.8, 0.4, 0.0}, Range::open(-1.0, 1.0), "L/2");
    c.gauge_length = s.number("gauges.length_over_lc", 10.0, Range::positive(), "l_c");
    c.gauge_width = s.number("gauges.width_over_lc", 6.0, Range::positive(), "l_c");
    c.samples_per_eps_cr = static_cast<int>(s.integer("output.samples_per_eps_cr", 100, 1, 1000000));
    c.qs_strain_increment = s.number("quasi_static.strain_increment", 5e-6, Range::positive(), "-");
    c.fire.force_tol = s.number("quasi_static.force_tol", 1e-7, Range::positive(), "force (reduced)");
    c.fire.max_iterations = s.integer("quasi_static.max_iterations", 200000, 1, std::numeric_limits<std::int64_t>::max());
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
