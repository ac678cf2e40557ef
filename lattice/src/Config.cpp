// Scene keys of the cavity experiment (documented in docs/scenes/lattice.md).
#include <limits>

#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Tension.hpp"  // read_lattice_table, read_guards: the keys both experiments share

namespace brittle::lattice {
namespace {
/// Book cavity specimen of §3.4: 101 × 117 particles.
constexpr int kBookCavityNx = 101, kBookCavityNy = 117;
}  // namespace

CavityConfig read_cavity_config(Scene& s) {
    CavityConfig c;
    // [lattice]
    c.lattice = read_lattice_table(s, kBookCavityNx, kBookCavityNy);
    // [integrator]
    c.guards = read_guards(s);
    c.dt = s.number("integrator.dt", 0.001, Range::positive(), "reduced time");
    // [cavity]
    c.rate_over_CL = s.number("cavity.rate_over_CL", 0.135, Range::left_open(0.0, 1.0), "-");
    c.a0_over_lc = s.number("cavity.a0_over_lc", 0.0, Range::non_negative(), "l_c");
    c.delta_a_over_lc = s.optional_number("cavity.delta_a_over_lc", Range::positive(), "l_c");
    c.seed = static_cast<std::uint64_t>(s.integer("cavity.seed", 1, 0, std::numeric_limits<std::int64_t>::max()));
    const std::string rim = s.string("cavity.rim", "kinematic", {"kinematic", "wall"});
    c.rim = rim == "wall" ? RimLaw::wall : RimLaw::kinematic;
    c.wall_stiffness_over_k = s.number("cavity.wall_stiffness_over_k", 100.0, Range::positive(), "-");
    c.wall_damping_ratio = s.number("cavity.wall_damping_ratio", 1.0, Range::closed(0.0, 1.0), "-");
    c.comminuted_fraction = s.number("cavity.comminuted_fraction", 0.5, Range::left_open(0.0, 1.0), "-");
    // [boundary]
    const std::string mode = s.string("boundary.mode", "stop_at_wave", {"stop_at_wave", "enlarge", "absorbing"});
    c.boundary = mode == "enlarge" ? BoundaryMode::enlarge : mode == "absorbing" ? BoundaryMode::absorbing : BoundaryMode::stop_at_wave;
    c.absorbing_width = s.number("boundary.absorbing_width_over_lc", 10.0, Range::positive(), "l_c");
    c.absorbing_gamma = s.number("boundary.absorbing_gamma", 2.0, Range::positive(), "1/reduced time");
    // [regions]
    c.region_count = static_cast<int>(s.integer("regions.count", 5, 1, 100));
    c.region_outer_radius = s.optional_number("regions.outer_radius_over_lc", Range::positive(), "l_c");
    c.min_region_width = s.number("regions.min_width_over_lc", 2.0, Range::positive(), "l_c");
    // [output]
    c.output_every = static_cast<int>(s.integer("output.every", 100, 1, 1000000000));
    c.snapshot_every = static_cast<int>(s.integer("output.snapshot_every", 0, 0, 1000000000));
    c.validate(&s);
    return c;
}

}  // namespace brittle::lattice
