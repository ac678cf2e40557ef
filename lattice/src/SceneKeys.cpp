// The scene keys of the lattice experiments, each declared once (docs/scenes/lattice*.md
// and docs/scenes/md_experiments.md show the tables generated from these lines).
#include "brittle/lattice/SceneKeys.hpp"

#include <limits>
#include <optional>

#include "brittle/common/Error.hpp"

namespace brittle::lattice {
namespace {
constexpr std::int64_t kMaxSeed = std::numeric_limits<std::int64_t>::max();
/// Largest particle count per row or column a scene may ask for [-].
constexpr std::int64_t kMaxSide = 20000;
/// Largest step count of a cadence key (output rows, guard checks) [steps].
constexpr std::int64_t kMaxEvery = 1000000000;

/// How never-linked pairs closer than λ̄ start (LatticeParams::stress_free_overlaps).
enum class Overlaps { stress_free, printed, count };
constexpr auto kOverlapChoices = schema::choices<Overlaps>({{"stress_free", Overlaps::stress_free}, {"printed", Overlaps::printed}});

void describe_fire(schema::Visitor& v, FireOptions& f) {
    v.number("quasi_static.force_tol", f.force_tol, Range::positive(), "force (reduced)",
             "FIRE converged when max |f_i| is below this");
    v.integer("quasi_static.max_iterations", f.max_iterations, {1, kMaxSeed}, "-",
              "FIRE iterations per relaxation before NumericalError");
}
}  // namespace

void describe(schema::Visitor& v, LatticeParams& p) {
    v.integer("lattice.nx", p.nx, {3, kMaxSide}, "-", "particles per row");
    v.integer("lattice.ny", p.ny, {3, kMaxSide}, "-", "rows (spacing √3/2 l_c)");
    v.number("lattice.k_mean", p.k_mean, Range::positive(), "force/length (reduced)", "mean link stiffness k̄ (C_L = √(9k̄/8))");
    v.number("lattice.alpha_l", p.alpha_l, Range::left_open(0.0, 1.0), "-",
             "geometric order α_l: link lengths in [α_l, 2 − α_l] l_c (1: ideal lattice)");
    v.number("lattice.beta_l", p.beta_l, Range::closed(0.0, 1.0), "-",
             "structural order β_l: stiffness uniform in [β_l k̄, (2 − β_l) k̄]");
    v.number("lattice.eps_cr", p.eps_cr, Range::positive(), "-", "critical link strain ε_cr");
    v.boolean("lattice.breaking", p.breaking, "links break at ε_cr");
    v.choice("lattice.compression", p.compression, kCompressionChoices, "compression branch: (2.16) or Hookean \"H\"");
    v.number("lattice.wall_B", p.wall_B, Range::positive(), "-", "repulsive-wall parameter B of (2.16)");
    v.boolean("lattice.contacts", p.contacts, "compressive contacts between never-linked particles (Fig. 2.6b), cell list");
    v.number("lattice.contact_skin", p.contact_skin, Range::left_open(0.0, 2.0), "l_c",
             "skin of the contact candidate list (rebuilt after a travel of skin/2)");
    v.choice("lattice.disorder_model", p.disorder_model, kDisorderChoices,
             "geometric-disorder generator D1, D1b, D1c (docs/equations/lattice.md \"Disorder\"; compared in "
             "docs/results/lattice_tension_disorder.md)");
    Overlaps o = p.stress_free_overlaps ? Overlaps::stress_free : Overlaps::printed;
    v.choice("lattice.initial_overlaps", o, kOverlapChoices,
             "never-linked pairs closer than λ̄ at t = 0: a contact at their initial distance (stress-free start), or "
             "repulsion below λ̄ as Fig. 2.6b reads (pre-stresses the lattice)");
    p.stress_free_overlaps = o == Overlaps::stress_free;
}

void describe(schema::Visitor& v, Guards& g) {
    std::string scheme = "velocity_verlet";  // the one integrator of the lattice experiments
    v.string("integrator.scheme", scheme, {"velocity_verlet"}, "time integrator (Störmer form 2.4)");
    v.number("integrator.max_energy_error", g.max_energy_error, Range::positive(), "-",
             "energy guard: |ΔE_total| / max(work, E0)");
    v.integer("integrator.check_every", g.check_every, {1, kMaxEvery}, "steps", "steps between stability and energy checks (also at step 1)");
    v.number("integrator.max_step_displacement", g.max_step_displacement, Range::left_open(0.0, 1.0), "l_c",
             "a particle moving farther in one step stops the run");
}

void describe(schema::Visitor& v, CavityConfig& c) {
    describe(v, c.lattice);
    describe(v, c.guards);
    v.number("integrator.dt", c.dt, Range::positive(), "reduced time", "time step δt");
    v.number("cavity.rate_over_CL", c.rate_over_CL, Range::left_open(0.0, 1.0), "-", "expansion rate ȧ/C_L");
    v.number("cavity.a0_over_lc", c.a0_over_lc, Range::non_negative(), "l_c",
             "initial radius: 0 removes the central particle, else all particles with r < a0");
    v.optional_number("cavity.delta_a_over_lc", c.delta_a_over_lc, Range::positive(), "l_c",
                      "requested expansion Δa; unset: run until the wave reaches the edge");
    v.integer("cavity.seed", c.seed, {0, kMaxSeed}, "-", "disorder seed; realization r uses (seed, r)");
    v.choice("cavity.rim", c.rim, kRimChoices, "how the rim loads the particles it reaches (docs/equations/lattice.md L17–L18)");
    v.number("cavity.wall_stiffness_over_k", c.wall_stiffness_over_k, Range::positive(), "-",
             "wall rim: penalty stiffness k_w/k̄, with √(k_w/m) δt ≤ 0.2");
    v.number("cavity.wall_damping_ratio", c.wall_damping_ratio, Range::closed(0.0, 1.0), "-",
             "wall rim: damping ratio ζ_w of its normal dashpot (1: inelastic contact, 0: elastic wall)");
    v.number("cavity.comminuted_fraction", c.comminuted_fraction, Range::left_open(0.0, 1.0), "-",
             "n/N at or above which a 1 l_c ring next to the rim counts as comminuted (fronts.csv)");
    v.choice("boundary.mode", c.boundary, kBoundaryChoices, "how the medium stays infinite");
    v.number("boundary.absorbing_width_over_lc", c.absorbing_width, Range::positive(), "l_c", "width w of the absorbing layer");
    v.number("boundary.absorbing_gamma", c.absorbing_gamma, Range::positive(), "1/reduced time",
             "peak damping rate γ_max, profile γ_max (s/w)²");
    v.integer("regions.count", c.region_count, {1, 100}, "-", "annular regions A, B, … (Fig. 3.30)");
    v.optional_number("regions.outer_radius_over_lc", c.region_outer_radius, Range::positive(), "l_c",
                      "outer radius of the regions (unset: the inscribed radius, minus the absorbing layer)");
    v.number("regions.min_width_over_lc", c.min_region_width, Range::positive(), "l_c",
             "a region narrower than this at t = 0 is a ConfigError");
    v.integer("output.every", c.output_every, {1, kMaxEvery}, "steps",
              "steps between rows of traction.csv / regions.csv / fronts.csv");
    v.integer("output.snapshot_every", c.snapshot_every, {0, kMaxEvery}, "steps", "steps between snapshots (0: none)",
              schema::no_hash);
}

TensionConfig tension_scene_defaults() {
    /// Book specimen of §3.3.1 (85 × 243 particles).
    constexpr int kBookTensionNx = 85, kBookTensionNy = 243;
    /// Curve rows per ε_cr of a scene run [-].
    constexpr int kSceneSamplesPerEpsCr = 100;
    TensionConfig c;
    c.lattice.nx = kBookTensionNx;
    c.lattice.ny = kBookTensionNy;
    c.samples_per_eps_cr = kSceneSamplesPerEpsCr;
    return c;
}

void describe(schema::Visitor& v, TensionConfig& c) {
    describe(v, c.lattice);
    describe(v, c.guards);
    v.number("integrator.dt", c.dt, Range::non_negative(), "reduced time (0: automatic)",
             "time step; 0: automatic min(dt_cap, (ε_cr/ε̇*)/steps_per_eps_cr) (T7)");
    v.number("integrator.dt_cap", c.dt_cap, Range::positive(), "reduced time", "largest automatic step (objectivity study)");
    v.integer("integrator.steps_per_eps_cr", c.steps_per_eps_cr, {10, 100000000}, "-",
              "the automatic step resolves the time to reach ε_cr with this many steps");
    v.number("tension.strain_rate_per_s", c.strain_rate_per_s, Range::positive(), "1/s", "applied ε̇");
    // the preset sets the time unit; tension.time_unit_s, when set, overrides it
    const std::string preset = c.material.name;
    v.string("tension.material", c.material.name, strain_rate_preset_names(),
             "reduced-time preset: 1e-8 s (the book's rounding) or 7.5e-9 s");
    if (c.material.name != preset) c.material = strain_rate_preset(c.material.name);
    std::optional<double> time_unit;
    if (c.material.time_unit_s != strain_rate_preset(c.material.name).time_unit_s) time_unit = c.material.time_unit_s;
    v.optional_number("tension.time_unit_s", time_unit, Range::positive(), "s",
                      "overrides the preset's reduced time unit (unset: the preset's)");
    if (time_unit) c.material.time_unit_s = *time_unit;
    v.choice("tension.setup", c.setup, kTensionSetupChoices, "with or without the initial field (3.3)");
    v.choice("tension.method", c.method, kTensionMethodChoices,
             "Newtonian dynamics, or load-stepped equilibrium (FIRE, T5–T6; rate-independent)");
    v.number("tension.nu_eps", c.nu_eps, Range::right_open(0.0, 1.0), "-",
             "lateral ratio ν^(ε) of the initial field and of the grips");
    v.integer("tension.grip_rows", c.grip_rows, {1, 100}, "rows", "rows driven at each end, fewer than (ny − 2)/2");
    v.number("tension.max_strain", c.max_strain, Range::positive(), "-", "stop at this ε_y");
    v.number("tension.stop_fraction", c.stop_fraction, Range::open(0.0, 1.0), "-",
             "stop when σ_y < this × peak after damage began");
    v.integer("tension.seed", c.seed, {0, kMaxSeed}, "-", "disorder seed; realization r uses (seed, r)");
    v.number("tension.thermal_kinetic", c.thermal_kinetic, Range::non_negative(), "reduced energy per particle (kT)",
             "initial random kinetic energy per free particle ⟨m v²/2⟩ = kT (2D), Maxwell–Boltzmann, no net momentum "
             "(T13); dynamic method only");
    v.numbers("gauges.positions", c.gauge_positions, Range::open(-1.0, 1.0), "L/2",
              "gauges A1, A2, … on the axis, offset from the centre; each must fit inside the specimen "
              "(|pos|·L/2 + length/2 + 1 < L/2 − grip_rows)");
    v.number("gauges.length_over_lc", c.gauge_length, Range::positive(), "l_c", "gauge length");
    v.number("gauges.width_over_lc", c.gauge_width, Range::positive(), "l_c", "gauge window width, < nx − 1");
    v.integer("output.samples_per_eps_cr", c.samples_per_eps_cr, {1, 1000000}, "rows",
              "curve rows per ε_cr of global strain (the peak is taken over these rows)");
    v.number("quasi_static.strain_increment", c.qs_strain_increment, Range::positive(), "-",
             "Δε_y per load step of the quasi-static method, ≤ 0.1 ε_cr");
    describe_fire(v, c.fire);
}

void describe(schema::Visitor& v, BiaxialConfig& c) {
    describe(v, c.lattice);
    v.numbers("biaxial.ratios", c.ratios, Range::any(), "-", "contraction ratios r_c = −ε_x/ε_y, each in (−10, 10)");
    v.number("biaxial.predamage", c.predamage, Range::right_open(0.0, 1.0), "-",
             "fraction of links broken beforehand at random (book: 0.3)");
    v.choice("biaxial.pressure", c.pressure, kPressureChoices,
             "p = −(1+ν0)(σx+σy)/3 or −(σx+σy)/2 for the fit (T9)");
    v.number("biaxial.first_strain_over_eps_cr", c.first_strain_over_eps_cr, Range::open(0.0, 10.0), "-",
             "first trial ε_y/ε_cr");
    v.number("biaxial.tolerance", c.tolerance, Range::open(0.0, 0.1), "-",
             "|max link strain/ε_cr − 1| at the located state");
    v.integer("biaxial.max_evaluations", c.max_evaluations, {2, 10000}, "-", "equilibrium solves per point before giving up");
    v.integer("biaxial.realizations", c.realizations, {1, 100000}, "-", "specimens per ratio");
    v.integer("biaxial.seed", c.seed, {0, kMaxSeed}, "-", "disorder seed");
    describe_fire(v, c.fire);
}

void describe(schema::Visitor& v, ConcreteImpactConfig& c) {
    describe(v, c.lattice);
    v.integer("impact.flyer_rows", c.ny_flyer, {3, kMaxSide}, "-", "flyer rows (mass m_P); lattice.ny is flyer + target rows");
    v.integer("impact.target_rows", c.ny_target, {3, kMaxSide}, "-", "target rows (≈ 2 m_P)");
    v.number("impact.v_over_CL", c.v_over_CL, Range::open(0.0, 1.0), "C_L", "relative speed v_P (book 0.04 and 0.24)");
    v.number("impact.gap", c.gap, Range::left_open(0.0, 10.0), "l_c", "clearance of the closest flyer–target pair beyond λ̄");
    v.number("aggregates.area_fraction", c.aggregate_fraction, Range::right_open(0.0, 0.95), "-",
             "particle fraction inside aggregates");
    v.number("aggregates.stiffness_ratio", c.aggregate_ratio, Range::positive(), "-", "k_a / k of aggregate links (P2)");
    v.number("aggregates.r_min", c.aggregate_r_min, Range::positive(), "l_c", "smallest disc radius");
    v.number("aggregates.r_max", c.aggregate_r_max, Range::positive(), "l_c", "largest disc radius, ≥ r_min");
    v.boolean("lattice.periodic_x", c.lattice.periodic_x,
              "periodic in x with period nx λ̄ (PB1–PB2; nx ≥ max(8, ⌈3 (1 + contact_skin)⌉)); the rollers are then off");
    v.boolean("impact.rollers", c.rollers,
              "lateral mirror planes (P3; default: not lattice.periodic_x); true with lattice.periodic_x is a ConfigError");
    v.number("impact.t_end_over_transit", c.t_end_over_transit, Range::positive(), "h_target/C_L", "run length");
    v.number("integrator.courant", c.courant, Range::left_open(0.0, 1.0), "-", "δt = courant / ω_bound");
    v.integer("output.samples", c.samples, {2, 1000000}, "-", "history rows");
    v.integer("output.profile_bins", c.profile_bins, {2, 100000}, "-", "bins of the damage profile");
    v.integer("impact.seed", c.seed, {0, kMaxSeed}, "-", "disorder and aggregates");
}

void describe(schema::Visitor& v, ElasticTransitionConfig& c) {
    describe(v, c.lattice);
    v.number("transition.rate", c.rate, Range::positive(), "1/reduced time", "ε̇* of the driven rows (±ε̇* L/2)");
    v.number("transition.nu_grip", c.nu_grip, Range::right_open(0.0, 1.0), "-",
             "lateral velocity of the driven rows −ν ε̇ (x − x_c)");
    v.integer("transition.grip_rows", c.grip_rows, {1, 100}, "-", "driven rows at each end, fewer than (ny − 4)/2");
    v.number("integrator.dt", c.dt, Range::positive(), "reduced time", "time step");
    v.number("transition.t_end_over_t0", c.t_end_over_t0, Range::positive(), "t0", "run length, t0 = 2π l_c/C_L (D2)");
    v.integer("output.sample_every", c.sample_every, {1, 1000000}, "steps", "steps between history rows");
    v.number("transition.short_fit_over_t0", c.short_fit_over_t0, Range::positive(), "t0", "E_st: slope over t ≤ this · t0");
    v.number("transition.long_fit_from_over_t0", c.long_fit_from_over_t0, Range::positive(), "t0",
             "E_lt, ν_lt: fit over t ≥ this · t0, below t_end");
    v.integer("transition.seed", c.seed, {0, kMaxSeed}, "-", "disorder seed");
    v.integer("transition.realization", c.realization, {0, kMaxSeed}, "-", "disorder realization");
}

}  // namespace brittle::lattice
