#pragma once
/// \file Engine.hpp
/// The particle-dynamics engine of §2.2: a disordered triangular lattice of particles
/// (structure of arrays), breakable links, compressive contacts found by a cell list,
/// and a time integrator.  Reduced units: λ̄ = 1, m = 1 (Constants.hpp).
///
/// Forces are gathered per particle over a CSR list of its link slots and a CSR list
/// of contact candidates, so each particle's force is a sum in a fixed order written
/// by one thread only: results are bit-identical for any thread count.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "brittle/lattice/LinkLaws.hpp"
#include "brittle/lattice/PageOffsetAllocator.hpp"

namespace brittle::lattice {

/// Which compression branch the links and contacts use (§2.2, Fig. 2.3, Fig. 3.38a).
enum class CompressionKind { born_mayer, hooke, count };  ///< count: the number of kinds (scene choice table)

/// How the geometric disorder is drawn (docs/equations/lattice.md: D1, D1b, D1c;
/// the study that compares them: docs/results/lattice_tension_disorder.md).
enum class DisorderModel {
    node_normal,       ///< D1 (default): node displacement N(0, (1 − α_l)/6), truncated to |δ| ≤ (1 − α_l)/2
    node_disk,         ///< D1b: node displacement uniform in the disk |δ| ≤ (1 − α_l)/2
    node_normal_wide,  ///< D1c: as D1 with s = (√2/3)(1 − α_l)/2
    count,             ///< the number of models (scene choice table)
};

/// The instruction-set path of the link force loops (one source compiled per path; the
/// engine takes the best the CPU runs).  AVX-512 and AVX2 give the same bits; the baseline
/// path (x86-64, no FMA) differs in the last bits.
enum class KernelIsa {
    automatic,  ///< the best path this CPU runs
    avx512,     ///< x86-64-v4: AVX-512 F/DQ/VL/BW, 8 doubles per vector
    avx2,       ///< x86-64-v3: AVX2 + FMA, 4 doubles per vector
    baseline,   ///< x86-64 (SSE2, 2 doubles per vector); the only path off x86-64
};
/// The path's name: "automatic", "avx512", "avx2", "baseline".
const char* kernel_isa_name(KernelIsa isa);
/// The path `requested` resolves to on this CPU (automatic: the best it runs); a path it
/// does not run is a brittle::Error naming the ones it does.
KernelIsa resolve_kernel(KernelIsa requested);

/// Everything that defines one lattice (§2.2, §3.3): geometry, disorder and link law.
struct LatticeParams {
    int nx = 101;                 ///< particles per row [-]
    int ny = 117;                 ///< rows [-] (row spacing √3/2 λ̄)
    double k_mean = 50.0;         ///< mean link stiffness k̄ [force/length]
    double alpha_l = 0.01;        ///< geometric order parameter α_l ∈ (0, 1] (1: ideal lattice)
    double beta_l = 0.6;          ///< structural order parameter β_l ∈ [0, 1] (1: equal stiffness)
    double eps_cr = 0.001;        ///< critical link strain ε_cr [-] (0.1 %)
    bool breaking = true;         ///< links break at ε_cr
    CompressionKind compression = CompressionKind::born_mayer;
    double wall_B = 5.0;          ///< repulsive-wall parameter B of (2.16) [-]
    bool contacts = true;         ///< mechanical contacts between non-linked pairs (Fig. 2.6b)
    double contact_skin = 0.3;    ///< cell/Verlet-list skin [l_c]
    DisorderModel disorder_model = DisorderModel::node_normal;  ///< geometric-disorder generator (D1 default)
    /// Never-linked pairs closer than λ̄ at t = 0 get a contact at their initial distance
    /// (stress-free start, default); false: they repel below λ̄ as Fig. 2.6b reads (pre-stressed).
    bool stress_free_overlaps = true;
    /// Periodic in x with period nx λ̄ (docs/equations/lattice_periodic.md PB1–PB4):
    /// the row ends are linked across the seam and every pair uses the minimum image.
    bool periodic_x = false;
};

/// The link law of a lattice (LinkLaws.hpp): its compression branch (lattice.compression,
/// wall_B), its rupture strain eps_cr and whether links break.  The one place where the
/// scene's choice of law becomes a law; the engine, its diagnostics and the LAMMPS export
/// all use the object it returns.
AnyLinkLaw link_law(const LatticeParams& p);

/// Fewest columns of a periodic lattice: the overlap search of the disorder generator
/// spans ±3 columns (7 distinct ones) and the cell list needs ≥ 3 cells across the
/// period (docs/equations/lattice_periodic.md PB4) [-].
inline constexpr int kMinPeriodicColumns = 8;

/// State of one link.
enum class LinkState : std::uint8_t {
    intact = 0,        ///< Hookean tension + compression branch
    broken = 1,        ///< ruptured: compressive contact below its rest length only (Fig. 2.6a)
    contact_only = 2,  ///< never linked but initially closer than λ̄: contact below the initial distance
    removed = 3,       ///< an end particle was removed (cavity): ignored everywhere
};

/// One interacting pair as the observers see it (output steps only).
struct PairView {
    std::int32_t i, j;
    std::int64_t link;     ///< link index, or −1 for a contact between never-linked particles
    LinkState state;       ///< intact, broken or contact_only (links); contact_only for contacts
    double r, r0, k;       ///< distance, rest/contact distance, stiffness
    double force;          ///< f = −dV/dr, positive repulsive
    double tangent;        ///< d²V/dr²
    double energy;         ///< V
    double dx = 0, dy = 0; ///< branch vector r_j − r_i (minimum image for a periodic ForceTerm; use it, not x[j] − x[i])
};

/// A built lattice (positions and links), before any dynamics.
struct Geometry {
    int nx = 0, ny = 0;
    std::vector<double> x, y;                 ///< positions [l_c]
    std::vector<std::int32_t> link_i, link_j; ///< link end points (i < j), sorted by (i, j)
    std::vector<double> link_r0;              ///< rest length = initial distance λ0_ij [l_c]
    std::vector<double> link_k;               ///< stiffness k_ij [force/length]
    std::vector<LinkState> link_state;
    /// Particle masses m_i [reduced mass]; empty: every particle has kParticleMass (Constants.hpp).
    std::vector<double> mass;
    double xmin = 0, xmax = 0, ymin = 0, ymax = 0;  ///< bounding box of the ideal sites
    double period_x = 0;                      ///< lateral period nx λ̄ [l_c]; 0: not periodic
    std::size_t size() const { return x.size(); }
    std::size_t links() const { return link_i.size(); }
};

/// The ideal triangular lattice nx × ny (α_l = β_l = 1) with stiffness k; periodic_x:
/// the row ends are linked across the seam x = nx λ̄ (needs nx ≥ kMinPeriodicColumns).
Geometry make_ideal_lattice(int nx, int ny, double k, bool periodic_x = false);
/// The disordered lattice of `p` for realization `realization` of `seed`: node
/// displacements give the geometric disorder, uniform stiffnesses the structural
/// disorder (docs/equations/lattice.md §"Disorder").  Deterministic in (seed, realization).
Geometry make_disordered_lattice(const LatticeParams& p, std::uint64_t seed, std::uint64_t realization);

/// Snapshot of energies [reduced energy].
struct Energies {
    double kinetic = 0;     ///< Σ m v²/2
    double potential = 0;   ///< Σ V over intact links and active contacts (exact potentials)
    double broken = 0;      ///< potential lost by links at the step they broke (Σ V at rupture)
    double damped = 0;      ///< removed by the absorbing layer
    double work_in = 0;     ///< work done on the lattice by driven particles
    double total() const { return kinetic + potential + broken + damped - work_in; }
};

/// The particles of an engine (structure of arrays) and its clock: what the integrators
/// advance and every force term reads.
struct ParticleState {
    std::vector<double> x, y;    ///< positions [l_c]
    std::vector<double> vx, vy;  ///< velocities [l_c/time]
    /// Forces at the current positions [force]; their blocks begin half a page from the
    /// positions' (ForceArray, PageOffsetAllocator.hpp: no 4 KiB aliasing in the force loops).
    ForceArray fx, fy;
    std::vector<double> mass;    ///< m_i [reduced mass], configuration (from the Geometry)
    /// 1/m_i, or 0 for a particle whose motion is prescribed (driven or removed), which the
    /// integrators then leave to its driver.
    std::vector<double> inv_m;
    std::vector<std::uint8_t> removed;  ///< 1: taken out of the dynamics (cavity nucleation)
    double t = 0.0;                     ///< time [reduced time]
    std::int64_t steps = 0;             ///< steps taken
    /// Moves on with every write to x, y, vx or vy (Engine's mutable accessors, kick, drift,
    /// move_by, import_state, remove_particle): a multistep integrator keeps the version it
    /// left after its step and restarts its history when the state's version moved on.
    std::uint64_t version = 0;
    /// Moves on with every write to x or y: for a history that depends on the positions only.
    std::uint64_t positions_version = 0;
    std::size_t size() const { return x.size(); }
};

class Engine;

// ==== extra force terms ==================================================================
/// A force contribution that the engine evaluates after its links and contacts (if it has
/// them), e.g. a pair potential over a Verlet list (md/PairTerm.hpp).  The engine adds its forces in
/// compute_forces(), its energy to potential_energy(), its pairs to visit_pairs() (so the
/// stress (2.10) and stiffness (2.11) observers see them) and its Gershgorin rows to
/// max_frequency_bound() (so the stability guard covers it).  An MD system is an engine of
/// particles only (Engine::particles) plus one such term.
class ForceTerm {
public:
    virtual ~ForceTerm() = default;
    virtual const char* name() const = 0;
    /// Adds its forces at the engine's current positions to fx, fy (the engine's arrays).
    virtual void add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) = 0;
    /// Its potential energy at the current positions [reduced energy].
    virtual double energy(const Engine& e) const = 0;
    /// Calls `visit` for each interacting pair (link = −1, state contact_only, dx/dy set).
    virtual void visit_pairs(const Engine& e, const std::function<void(const PairView&)>& visit) const = 0;
    /// Adds Σ_j (|V''(r)| + |V'(r)|/r) of its pairs to row[i] and row[j] (the block-Gershgorin
    /// bound of Engine::max_frequency_bound).
    virtual void add_frequency_rows(const Engine& e, std::vector<double>& row) const = 0;
};
// ==== end md ===============================================================================

/// Something that prescribes motion between the drift and the force evaluation
/// (e.g. the cavity rim).  Called once per step with the time at the end of the step.
class Driver {
public:
    virtual ~Driver() = default;
    virtual void apply(Engine& engine, double t_new) = 0;
    /// Work rate bookkeeping: called after forces are known at time t.
    virtual void after_forces(Engine& /*engine*/, double /*t*/) {}
};

class ByteWriter;  // Checkpoint.hpp
class ByteReader;

/// A time integrator (§2.1 eq. 2.3/2.4).  One step advances the engine by dt.
class Integrator {
public:
    virtual ~Integrator() = default;
    virtual const char* name() const = 0;
    virtual int order() const = 0;
    /// Linear-stability limit ω_max δt < this value (2 for Verlet/leapfrog).
    virtual double stability_bound() const = 0;
    virtual void step(Engine& engine, Driver* driver) = 0;
    /// Force evaluations (Engine::compute_forces calls) of one step, for cost comparisons.
    virtual int force_evaluations_per_step() const { return 1; }
    /// The history a multistep integrator carries from one step to the next, as a checkpoint
    /// section: load() reads what save() wrote, after which the next step is the one the
    /// saved integrator would have taken, bit for bit.  `s` is the state of the engine it
    /// steps (the history's mark, md/Integrators.hpp).  Empty for a one-step method.
    virtual void save(const ParticleState& /*s*/, ByteWriter& /*out*/) const {}
    virtual void load(ByteReader& /*in*/) {}
};

/// Velocity Verlet in Störmer form (2.4): half kick, drift, forces, half kick.
class VelocityVerlet final : public Integrator {
public:
    const char* name() const override { return "velocity_verlet"; }
    int order() const override { return 2; }
    double stability_bound() const override { return 2.0; }
    void step(Engine& engine, Driver* driver) override;
};

/// Run-time guards: a step that exceeds the stability
/// limit, produces NaN, or whose energy error passes the threshold throws NumericalError.
struct Guards {
    bool check_energy = true;          ///< the energy-error test on (off where E is not conserved: a thermostat, a moving cell)
    double max_energy_error = 0.02;    ///< |ΔE_total| / E_scale allowed when check_energy [-]
    double energy_floor = 1e-9;        ///< E_scale = max(work_in, initial K+V, energy_floor)
    int check_every = 100;             ///< steps between frequency and energy checks
    double max_step_displacement = 0.1;///< |v| δt larger than this [l_c] is an instability
    bool allow_unstable = false;       ///< MD: run on beyond the linear stability limit (scene key md.run_anyway)
};

// the pieces of an Engine (private to brittle::lattice, lattice/src/)
class EnergyGuard;
class LinkForce;
class ContactList;
class LinkRupture;

class Engine {
public:
    /// The lattice of `g` with the link law, contacts and skin of `p`.  A geometry without
    /// links and with contacts off has nothing for a link network to do: the engine is then
    /// one of particles only, as particles() makes it.
    Engine(const Geometry& g, const LatticeParams& p, double dt, int threads = 1);
    /// An engine of particles only (an MD system): no links, no contacts, its forces those of
    /// the ForceTerms added to it (md/PairTerm.hpp).  `atoms` gives positions and masses and
    /// must have no links; throws Error otherwise.
    static Engine particles(const Geometry& atoms, double dt, int threads = 1);
    Engine(Engine&&) noexcept;
    Engine& operator=(Engine&&) noexcept;
    ~Engine();

    // ---- state (structure of arrays) ---------------------------------------------
    std::size_t size() const { return s_.size(); }
    /// The particles and the clock.
    const ParticleState& state() const { return s_; }
    /// Writable positions and velocities, by a name that says so.  Taking one counts as a
    /// write (the state's version moves on, ParticleState::version, and for positions
    /// positions_version), so take it afresh for each write rather than keep the reference
    /// across steps.  Reads (x(), vx(), …) never count, on a const or a mutable engine.
    std::vector<double>& mutable_x() { touch_positions(); return s_.x; }
    std::vector<double>& mutable_y() { touch_positions(); return s_.y; }
    std::vector<double>& mutable_vx() { ++s_.version; return s_.vx; }
    std::vector<double>& mutable_vy() { ++s_.version; return s_.vy; }
    const std::vector<double>& x() const { return s_.x; }
    const std::vector<double>& y() const { return s_.y; }
    const std::vector<double>& vx() const { return s_.vx; }
    const std::vector<double>& vy() const { return s_.vy; }
    const ForceArray& fx() const { return s_.fx; }
    const ForceArray& fy() const { return s_.fy; }
    /// m_i (Geometry::mass, or kParticleMass): the kinetic energy, the damping layer's energy
    /// and the stability bound use it, also for a driven particle, whose inverse mass is 0.
    const std::vector<double>& mass() const { return s_.mass; }
    /// 1/m_i; 0 marks a particle whose motion is prescribed (a driven or removed particle),
    /// which the integrators then leave to its driver (the drivers of the cavity, tension,
    /// biaxial and md set-ups write inv_mass()[i] = 0 directly).
    std::vector<double>& inv_mass() { return s_.inv_m; }
    const std::vector<double>& inv_mass() const { return s_.inv_m; }
    /// Removes particle i from the dynamics (cavity nucleation): it gets no forces,
    /// exerts none, and its links are dropped from the force loop.
    void remove_particle(std::size_t i);
    bool removed(std::size_t i) const { return s_.removed[i] != 0; }

    // ---- links ------------------------------------------------------------------
    /// Whether the engine has a link network (a lattice) rather than ForceTerms only.
    bool has_links() const { return links_ != nullptr; }
    std::size_t links() const;
    std::int32_t link_i(std::size_t l) const;
    std::int32_t link_j(std::size_t l) const;
    double link_r0(std::size_t l) const;
    double link_k(std::size_t l) const;
    LinkState link_state(std::size_t l) const;
    /// Links that broke since construction, in the order of breaking (sorted within a step).
    const std::vector<std::int32_t>& broken_links() const;
    /// Fraction of each particle's original links that are broken [-].
    std::vector<double> particle_damage() const;

    // ---- time stepping ------------------------------------------------------------
    double dt() const { return dt_; }
    double time() const { return s_.t; }
    std::int64_t step_count() const { return s_.steps; }
    void set_integrator(std::unique_ptr<Integrator> integ);
    Integrator& integrator() { return *integrator_; }
    const Integrator& integrator() const { return *integrator_; }
    void set_guards(const Guards& g);
    const Guards& guards() const;
    /// Advances one step with the integrator, then runs the guards.
    void step(Driver* driver = nullptr);

    // primitives the integrators are made of
    void kick(double h);           ///< v += h f/m (and the absorbing-layer damping)
    double drift(double h);        ///< x += h v; returns max |v| (for the list skin and the guards)
    /// x += h dx, y += h dy (h = 1: a displacement; else a drift along velocities that are not
    /// the engine's, e.g. leap-frog's half-step ones).  The contact list's travel counts
    /// h max |d| as a drift's h max |v|; the max |v| the guards test is left as it is.
    void move_by(const std::vector<double>& dx, const std::vector<double>& dy, double h = 1.0);
    /// Takes max |v| of the current velocities as the step's speed the guards test (after an
    /// integrator wrote the velocities itself instead of kicking them); returns it.
    double refresh_max_speed();
    /// kick(hk) then drift(hd) in one pass over the particles (same result, less memory traffic)
    double kick_drift(double hk, double hd);
    void compute_forces();         ///< f from links and contacts at the current positions
    void advance_clock(double h) { s_.t += h; ++s_.steps; }

    // ---- absorbing layer -----------------------------------------------------------
    /// Viscous damping rate γ_i [1/time] per particle (0 outside the layer).
    void set_damping(const std::vector<double>& gamma);

    // ---- diagnostics ----------------------------------------------------------------
    /// Energies (an O(N) pass; call at output steps only).
    Energies energies() const;
    double potential_energy() const;
    double kinetic_energy() const;
    void add_work(double w) { work_in_ += w; }
    /// Recomputes the forces and takes the current total energy as the reference of the
    /// energy guard (done automatically before the first step).
    void reset_energy_reference();
    /// Upper bound of the highest angular frequency of the lattice at the current
    /// state (block Gershgorin on the dynamical matrix: ω² ≤ max_i 2 Σ_j (k_t + |f|/r)/m_i).
    double max_frequency_bound() const;
    /// Largest δt that the stability bound allows now.
    double stable_dt() const;
    /// The δt an error message proposes: min(bound/2, sqrt(2 max_energy_error)) / ω_max, with the
    /// integrator's stability bound (bound/2 / ω_max without the energy test).
    double suggested_dt() const;
    /// Checks stability bound, NaN and energy; throws NumericalError naming step, cause and a δt.
    void check(const char* where);
    int contact_rebuilds() const;
    /// Calls `visit` for every link that is not removed (whether or not it carries a
    /// force) and for every active contact (r < λ̄) between never-linked particles (i < j).
    void visit_pairs(const std::function<void(const PairView&)>& visit) const;
    /// The pairs of visit_pairs in pair_parts() fixed parts, `visit(part, pair)`: part c <
    /// kPairParts holds the c-th of kPairParts equal ranges of the links and then the contacts
    /// owned by the c-th range of the particles; the last part holds the extra force terms'
    /// pairs.  The parts run in parallel over the engine's threads, each part's pairs in order
    /// on one thread, so `visit` may write per-part data only, and must not throw.  Which
    /// pair falls in which part depends on the lattice and not on the thread count: sums kept
    /// per part and added in part order are bit-identical for any thread count.
    void visit_pair_parts(const std::function<void(std::size_t part, const PairView&)>& visit) const;
    static constexpr std::size_t kPairParts = 64;
    static constexpr std::size_t pair_parts() { return kPairParts + 1; }
    /// [lo, hi) of the c-th of `parts` equal ranges of n items (the ranges of visit_pair_parts).
    static std::pair<std::size_t, std::size_t> part_range(std::size_t n, std::size_t c, std::size_t parts) {
        const std::size_t w = (n + parts - 1) / parts, lo = std::min(n, c * w);
        return {lo, std::min(n, lo + w)};
    }
    std::size_t active_contacts() const;
    const LatticeParams& params() const { return p_; }
    /// The link law the force loops and the diagnostics use (link_law(params()));
    /// throws Error for an engine of particles only.
    const AnyLinkLaw& law() const;
    /// Chooses the force loop: the gather-free stencil (default when the topology allows)
    /// or the ELL gather loop (the oracle in the tests).  Returns whether the stencil is on.
    bool set_stencil(bool on);
    /// Chooses the link force loops' instruction-set path (default: automatic, the best this
    /// CPU runs); returns the path it resolved to.  A path the CPU does not run is a
    /// brittle::Error naming the ones it does.
    KernelIsa set_kernel(KernelIsa requested);
    /// The path the link force loops run (baseline for an engine without links).
    KernelIsa kernel() const;
    /// Lateral period [l_c] (0: not periodic; from the Geometry, docs/equations/lattice_periodic.md).
    double period_x() const { return period_x_; }
    /// The minimum image of an x separation (PB2): dx − L round(dx/L); dx itself if not periodic.
    double image_dx(double dx) const { return period_x_ > 0.0 ? dx - period_x_ * std::nearbyint(dx * inv_period_x_) : dx; }
    int threads() const { return threads_; }
    void set_threads(int t) { threads_ = t < 1 ? 1 : t; }

    // ==== extra force terms (see ForceTerm) =========================================
    /// Adds a term and recomputes the forces (so the state stays consistent).
    void add_force_term(std::shared_ptr<ForceTerm> term);
    const std::vector<std::shared_ptr<ForceTerm>>& force_terms() const { return terms_; }
    // ==== end md =====================================================================

    // ---- state export / import (checkpoints; docs/scenes/lattice_checkpoint.md) --------------
    /// Everything the next step depends on that is not given by the constructor's
    /// arguments: particle and link state, forces, the contact candidate list with its
    /// travel counter, the energy accumulators and the guard's reference.  Derived arrays
    /// (per-particle slots, the ELL block, the stencil) are not part of it: import_state
    /// rebuilds them from the link states exactly as the run made them (the slot order
    /// is the constructor's, minus the slots of removed links), so the force loop sums in
    /// the same order.  The integrator and the guards are the caller's (set_integrator,
    /// set_guards); the damping layer is stored (set_damping is then not needed again).
    /// Extra ForceTerms (add_force_term, md) are not part of it: a caller that adds them
    /// saves and restores their own state.  The lateral period (periodic_x) is no state:
    /// it comes with the Geometry, and the minimum image needs nothing stored (the seam
    /// links make link_i/link_j differ, so a non-periodic state is refused on import).
    /// One part per piece of the engine: the particles, then what each term saves and loads
    /// itself (LinkForce, LinkRupture, ContactList, EnergyGuard), the damping layer.
    struct State {
        double dt = 0.0;  ///< checked against the engine's on import
        /// The ParticleState without its configuration (the masses come with the Geometry;
        /// the versions count writes within a run).
        struct Particles {
            double t = 0.0;
            std::int64_t steps = 0;
            std::vector<double> x, y, vx, vy, fx, fy, inv_m;
            std::vector<std::uint8_t> removed;
        } particles;
        /// The link network (LinkForce::save): end points, checked against the lattice on
        /// import; rest lengths, stiffnesses and states; which force loop was in use.
        struct Links {
            std::vector<std::int32_t> i, j;
            std::vector<double> r0, k;
            std::vector<LinkState> state;
            bool stencil = false;
        } links;
        /// The rupture updater (LinkRupture::save): the broken-link log and the energy of the breaks.
        struct Rupture {
            std::vector<std::int32_t> log;
            double energy = 0.0;
        } rupture;
        /// The contact candidates (ContactList::save): CSR as last rebuilt, Σ max|v| δt since, rebuilds.
        struct Contacts {
            std::vector<std::int64_t> start;
            std::vector<std::int32_t> j;
            double travel = 0.0;
            std::int64_t rebuilds = 0;
        } contacts;
        /// The absorbing layer: its particles, their γ and the energy it removed.
        struct Damping {
            std::vector<std::int32_t> i;
            std::vector<double> gamma;
            double energy = 0.0;
        } damping;
        /// The energy guard (EnergyGuard::save): its reference and whether it is set.
        struct Guard {
            double energy0 = 0.0;
            bool set = false;
        } guard;
        double work_in = 0.0;    ///< work done by the drivers
        double last_vmax = 0.0;  ///< max |v| of the last drift
    };
    /// A copy of the state (O(N + links)).
    State export_state() const;
    /// Replaces the state by `s` (from export_state of an engine built from the same
    /// Geometry, LatticeParams and dt); throws Error naming the first mismatch.
    void import_state(const State& s);
    // ---- end of state export / import ----------------------------------------------------

private:
    template <class F> void for_pairs(F&& visit) const;   ///< visit_pairs without std::function
    /// The link network's pairs of visit_pair_parts, visit(part, pair), without std::function.
    template <class F> void for_pair_parts(F&& visit) const;
    /// value(pair) of every pair of for_pairs, per part of visit_pair_parts (in parallel), the
    /// links' and the contacts' apart.
    template <class T> struct PairValues {
        std::vector<std::vector<T>> links, contacts;
        /// g(value) in for_pairs' order: the links part by part, then the contacts.
        template <class G> void in_order(G&& g) const {
            for (const auto* group : {&links, &contacts})
                for (const auto& part : *group)
                    for (const T& v : part) g(v);
        }
    };
    template <class T, class F> PairValues<T> pair_values(F&& value) const;
    /// After a motion pass by hd: max |v| from the pass's largest v² (NaN when `probe` says a
    /// speed was not finite); counts the contact list's travel and the state's version.
    double finish_motion(double vmax2, double probe, double hd);
    void touch_positions() { ++s_.version; ++s_.positions_version; }
    /// x += h ux, y += h uy; the contact list's travel += h max |u|; returns max |u| (NaN if not finite).
    double advance_positions(const double* ux, const double* uy, double h);

    LatticeParams p_;
    double dt_;
    int threads_;
    std::unique_ptr<Integrator> integrator_;
    std::unique_ptr<EnergyGuard> guard_;     ///< the Guards, the energy reference and the checks
    ParticleState s_;
    std::unique_ptr<LinkForce> links_;       ///< the link network, its law and its force loops
    std::unique_ptr<ContactList> contacts_;  ///< contact candidates of never-linked pairs
    std::unique_ptr<LinkRupture> rupture_;   ///< applies the breaks, books their energy
    std::vector<std::shared_ptr<ForceTerm>> terms_;  ///< extra force terms, evaluated after links and contacts
    double period_x_ = 0.0, inv_period_x_ = 0.0;     ///< lateral period and 1/period (0: none)
    // absorbing layer
    std::vector<std::int32_t> damp_i_;
    std::vector<double> damp_gamma_;
    double damped_energy_ = 0.0, work_in_ = 0.0;
    double last_vmax_ = 0.0;  ///< max |v| of the last drift
};

}  // namespace brittle::lattice
