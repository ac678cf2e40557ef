// The particle-dynamics engine: force gather, contacts by cell list, integrator, guards.
#include "brittle/lattice/Engine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Constants.hpp"
#include "ContactList.hpp"
#include "EnergyGuard.hpp"
#include "LatticeGeometry.hpp"
#include "LinkForce.hpp"
#include "LinkRupture.hpp"
#include "ThreadBlocks.hpp"
#include "kernels/LinkKernels.hpp"

namespace brittle::lattice {
namespace {

/// Σ_{i<n} f(i) in a fixed association order: the Engine::kPairParts parts of the particles
/// (Engine::part_range) summed in parallel, then the partial sums added in part order.
/// Bit-identical for any thread count.
template <class F>
double deterministic_sum(std::size_t n, int threads, F&& f) {
    double part[Engine::kPairParts] = {};
#pragma omp parallel for num_threads(threads) if (threads > 1) schedule(static)
    for (std::size_t c = 0; c < Engine::kPairParts; ++c) {
        const auto [lo, hi] = Engine::part_range(n, c, Engine::kPairParts);
        double s = 0.0;
        for (std::size_t i = lo; i < hi; ++i) s += f(i);
        part[c] = s;
    }
    double s = 0.0;
    for (double p : part) s += p;
    return s;
}

}  // namespace

AnyLinkLaw link_law(const LatticeParams& p) {
    switch (p.compression) {  // no default: a new CompressionKind without a law is a compiler warning
    case CompressionKind::born_mayer: return BornMayerLink(BornMayerCompression{p.wall_B}, p.eps_cr, p.breaking);
    case CompressionKind::hooke: return HookeLink(HookeCompression{}, p.eps_cr, p.breaking);
    case CompressionKind::count: break;  // the choice tables' size, never a value
    }
    throw Error("lattice: unknown compression law");
}

Engine::Engine(const Geometry& g, const LatticeParams& p, double dt, int threads)
    : p_(p), dt_(dt), threads_(threads < 1 ? 1 : threads), integrator_(std::make_unique<VelocityVerlet>()),
      guard_(std::make_unique<EnergyGuard>()) {
    if (!(dt > 0.0) || !std::isfinite(dt)) throw Error("lattice: time step must be positive, got " + std::to_string(dt));
    const std::size_t n = g.size();
    s_.x = g.x;
    s_.y = g.y;
    s_.vx.assign(n, 0.0);
    s_.vy.assign(n, 0.0);
    // the force arrays half a page from the positions (PageOffsetAllocator.hpp)
    constexpr std::size_t kHalfPage = PageOffsetAllocator<double>::kPage / 2;
    s_.fx = ForceArray(n, 0.0, PageOffsetAllocator<double>(page_offset(s_.x.data()) + kHalfPage));
    s_.fy = ForceArray(n, 0.0, PageOffsetAllocator<double>(page_offset(s_.y.data()) + kHalfPage));
    if (g.mass.empty()) {
        s_.mass.assign(n, kParticleMass);
    } else {
        if (g.mass.size() != n)
            throw Error("lattice: " + std::to_string(g.mass.size()) + " particle masses for " + std::to_string(n) + " particles");
        for (double m : g.mass)
            if (!(m > 0.0) || !std::isfinite(m)) throw Error("lattice: particle mass must be positive, got " + std::to_string(m));
        s_.mass = g.mass;
    }
    s_.inv_m.resize(n);
    for (std::size_t i = 0; i < n; ++i) s_.inv_m[i] = 1.0 / s_.mass[i];
    s_.removed.assign(n, 0);
    if (g.links() > 0 || p_.contacts) {
        links_ = std::make_unique<LinkForce>(g, p_);  // checks the lateral period (PB4)
        if (g.period_x != 0.0) {
            period_x_ = g.period_x;
            inv_period_x_ = 1.0 / g.period_x;
        }
        contacts_ = std::make_unique<ContactList>(n, p_.contacts, p_.contact_skin, period_x_);
        rupture_ = std::make_unique<LinkRupture>();
        if (p_.contacts) contacts_->rebuild(s_, *links_, threads_);
    }
    compute_forces();
}

Engine Engine::particles(const Geometry& atoms, double dt, int threads) {
    if (atoms.links() != 0) throw Error("lattice: an engine of particles only needs a geometry without links");
    LatticeParams p;
    p.nx = p.ny = 0;
    p.contacts = false;
    p.breaking = false;
    return Engine(atoms, p, dt, threads);
}

Engine::Engine(Engine&&) noexcept = default;
Engine& Engine::operator=(Engine&&) noexcept = default;
Engine::~Engine() = default;

void Engine::reset_energy_reference() {
    compute_forces();
    guard_->set_reference(energies().total());
}

void Engine::set_guards(const Guards& g) { guard_->configure(g); }
const Guards& Engine::guards() const { return guard_->guards(); }

void Engine::set_integrator(std::unique_ptr<Integrator> integ) { integrator_ = std::move(integ); }

void Engine::remove_particle(std::size_t i) {
    ++s_.version;
    s_.removed[i] = 1;
    s_.inv_m[i] = 0.0;
    s_.vx[i] = s_.vy[i] = s_.fx[i] = s_.fy[i] = 0.0;
    if (!links_) return;
    links_->remove_particle(i);
    contacts_->invalidate();  // force a contact-list rebuild
}


std::vector<double> Engine::particle_damage() const {
    return links_ ? links_->particle_damage() : std::vector<double>(size(), 0.0);
}

std::size_t Engine::links() const { return links_ ? links_->links() : 0; }
std::int32_t Engine::link_i(std::size_t l) const { return links_->link_i()[l]; }
std::int32_t Engine::link_j(std::size_t l) const { return links_->link_j()[l]; }
double Engine::link_r0(std::size_t l) const { return links_->link_r0()[l]; }
double Engine::link_k(std::size_t l) const { return links_->link_k()[l]; }
LinkState Engine::link_state(std::size_t l) const { return links_->link_state()[l]; }
const std::vector<std::int32_t>& Engine::broken_links() const {
    static const std::vector<std::int32_t> kNone;  // an engine of particles only breaks nothing
    return rupture_ ? rupture_->log() : kNone;
}
int Engine::contact_rebuilds() const { return contacts_ ? contacts_->rebuilds() : 0; }
const AnyLinkLaw& Engine::law() const {
    if (!links_) throw Error("lattice: an engine of particles only has no link law");
    return links_->law();
}
bool Engine::set_stencil(bool on) { return links_ && links_->set_stencil(on); }
KernelIsa Engine::set_kernel(KernelIsa requested) {
    if (!links_) {
        (void)kernels::resolve(requested);  // refuses a path this CPU does not run
        return KernelIsa::baseline;
    }
    return links_->set_kernel(requested);
}
KernelIsa Engine::kernel() const { return links_ ? links_->kernel() : KernelIsa::baseline; }

KernelIsa resolve_kernel(KernelIsa requested) { return kernels::resolve(requested); }

const char* kernel_isa_name(KernelIsa isa) {
    switch (isa) {
        case KernelIsa::automatic: return "automatic";
        case KernelIsa::avx512: return "avx512";
        case KernelIsa::avx2: return "avx2";
        case KernelIsa::baseline: return "baseline";
    }
    return "?";
}

std::size_t Engine::active_contacts() const { return contacts_ ? contacts_->active(s_, *links_) : 0; }

// ---- forces -----------------------------------------------------------------------------
void Engine::compute_forces() {
    if (links_) {  // the link term sets the forces: links, then contacts, per particle
        links_->prepare();
        contacts_->update(s_, *links_, threads_);
        links_->compute(s_, *contacts_, *rupture_, threads_);
    } else {
        std::fill(s_.fx.begin(), s_.fx.end(), 0.0);
        std::fill(s_.fy.begin(), s_.fy.end(), 0.0);
    }
    for (auto& t : terms_) t->add_forces(*this, s_.fx, s_.fy);  // extra force terms (e.g. md/PairTerm.hpp)
}

// ---- integration ------------------------------------------------------------------------
void Engine::kick(double h) {
    ++s_.version;
    const std::size_t n = size();
    double* __restrict vxs = s_.vx.data();
    double* __restrict vys = s_.vy.data();
    const double* __restrict fxs = s_.fx.data();
    const double* __restrict fys = s_.fy.data();
    const double* __restrict im = s_.inv_m.data();
#pragma omp parallel for num_threads(threads_) if (threads_ > 1) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        vxs[i] += h * fxs[i] * im[i];
        vys[i] += h * fys[i] * im[i];
    }
    if (!damp_i_.empty()) {
        // exact decay v ← v exp(−γ h) of the viscous layer; the energy it removes is booked
        damped_energy_ += deterministic_sum(damp_i_.size(), threads_, [&](std::size_t m) {
            const std::int32_t i = damp_i_[m];
            if (s_.inv_m[i] == 0.0) return 0.0;
            const double q = std::exp(-damp_gamma_[m] * h);
            const double v2 = s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i];
            s_.vx[i] *= q;
            s_.vy[i] *= q;
            return 0.5 * s_.mass[i] * v2 * (1.0 - q * q);
        });
    }
}

namespace {
/// The largest squared speed (or displacement rate) of the particles a motion pass visited,
/// and a probe that is 0 while every one is finite and NaN after an inf or a NaN.  Both
/// combine in any order (max, and a sum of zeros or NaN), so the result does not depend on
/// the thread count.
struct MotionSummary {
    double vmax2 = 0.0, probe = 0.0;
};

/// Particles [i0, i1): with `Kick`, v += hk f / m, then x += hd v; without, x += hd u.  One
/// vector loop with the maximum as a vector reduction (no loop-carried scalar chain).
template <bool Kick>
MotionSummary move_range(std::size_t i0, std::size_t i1, double hk, double hd, double* __restrict xs,
                         double* __restrict ys, const double* __restrict ux, const double* __restrict uy,
                         double* __restrict vxs, double* __restrict vys, const double* __restrict fxs,
                         const double* __restrict fys, const double* __restrict im) {
    double vmax2 = 0.0, probe = 0.0;
#pragma omp simd reduction(max : vmax2) reduction(+ : probe)
    for (std::size_t i = i0; i < i1; ++i) {
        double vx, vy;
        if constexpr (Kick) {
            vx = vxs[i] + hk * fxs[i] * im[i];
            vy = vys[i] + hk * fys[i] * im[i];
            vxs[i] = vx;
            vys[i] = vy;
        } else {
            vx = ux[i];
            vy = uy[i];
        }
        xs[i] += hd * vx;
        ys[i] += hd * vy;
        const double v2 = vx * vx + vy * vy;
        vmax2 = v2 > vmax2 ? v2 : vmax2;
        probe += v2 - v2;
    }
    return {vmax2, probe};
}

/// part(i0, i1) over all n particles, split in one static chunk per thread, its maxima and
/// NaN probes reduced (in any order: the result does not depend on the thread count).
template <class Part>
MotionSummary over_chunks(std::size_t n, int threads, const Part& part) {
    if (threads <= 1) return part(0, n);
    double vmax2 = 0.0, probe = 0.0;
#pragma omp parallel for num_threads(threads) schedule(static) reduction(max : vmax2) reduction(+ : probe)
    for (int t = 0; t < threads; ++t) {
        const auto [i0, i1] = block_of(n, t, threads);
        const MotionSummary m = part(i0, i1);
        vmax2 = m.vmax2 > vmax2 ? m.vmax2 : vmax2;
        probe += m.probe;
    }
    return {vmax2, probe};
}

/// move_range over all n particles (Kick: the velocities and forces of `s`; else the rates ux, uy).
template <bool Kick>
MotionSummary move_all(std::size_t n, int threads, double hk, double hd, ParticleState& s, const double* ux,
                       const double* uy) {
    double* xs = s.x.data();
    double* ys = s.y.data();
    double* vxs = Kick ? s.vx.data() : nullptr;
    double* vys = Kick ? s.vy.data() : nullptr;
    const double* fxs = s.fx.data();
    const double* fys = s.fy.data();
    const double* im = s.inv_m.data();
    return over_chunks(n, threads, [&](std::size_t i0, std::size_t i1) {
        return move_range<Kick>(i0, i1, hk, hd, xs, ys, ux, uy, vxs, vys, fxs, fys, im);
    });
}

/// The largest v² of particles [i0, i1) and the NaN probe Σ (v² − v²) (non-zero, NaN, when
/// a speed is not finite), as one vector loop: max and sum are reductions in any order.
MotionSummary speed_range(std::size_t i0, std::size_t i1, const double* __restrict vxs, const double* __restrict vys) {
    double vmax2 = 0.0, probe = 0.0;
#pragma omp simd reduction(max : vmax2) reduction(+ : probe)
    for (std::size_t i = i0; i < i1; ++i) {
        const double v2 = vxs[i] * vxs[i] + vys[i] * vys[i];
        vmax2 = v2 > vmax2 ? v2 : vmax2;
        probe += v2 - v2;
    }
    return {vmax2, probe};
}

/// max |v| from a summary; NaN when a speed was not finite (the probe is then not 0).
double max_speed(const MotionSummary& m) {
    return m.probe == 0.0 ? std::sqrt(m.vmax2) : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

double Engine::finish_motion(double vmax2, double probe, double hd) {
    const double vmax = max_speed({vmax2, probe});
    if (contacts_) contacts_->add_travel(hd * (std::isnan(vmax) ? 0.0 : vmax));
    touch_positions();
    return vmax;
}

double Engine::advance_positions(const double* ux, const double* uy, double h) {
    const MotionSummary m = move_all<false>(size(), threads_, 0.0, h, s_, ux, uy);
    return finish_motion(m.vmax2, m.probe, h);
}

double Engine::drift(double h) {
    last_vmax_ = advance_positions(s_.vx.data(), s_.vy.data(), h);
    return last_vmax_;
}

void Engine::move_by(const std::vector<double>& dx, const std::vector<double>& dy, double h) {
    if (dx.size() != size() || dy.size() != size())
        throw Error("lattice: move_by needs one displacement per particle, got " + std::to_string(dx.size()) + " and " +
                    std::to_string(dy.size()) + " for " + std::to_string(size()));
    advance_positions(dx.data(), dy.data(), h);
}

double Engine::refresh_max_speed() {
    const double* vxs = s_.vx.data();
    const double* vys = s_.vy.data();
    const MotionSummary m =
        over_chunks(size(), threads_, [&](std::size_t i0, std::size_t i1) { return speed_range(i0, i1, vxs, vys); });
    last_vmax_ = max_speed(m);
    return last_vmax_;
}

double Engine::kick_drift(double hk, double hd) {
    if (!damp_i_.empty()) {  // the layer's damping sits between the kick and the drift
        kick(hk);
        return drift(hd);
    }
    const MotionSummary m = move_all<true>(size(), threads_, hk, hd, s_, nullptr, nullptr);
    last_vmax_ = finish_motion(m.vmax2, m.probe, hd);
    return last_vmax_;
}

void VelocityVerlet::step(Engine& e, Driver* driver) {
    const double h = e.dt();
    e.kick_drift(0.5 * h, h);
    if (driver) driver->apply(e, e.time() + h);
    e.compute_forces();
    e.kick(0.5 * h);
    e.advance_clock(h);
    if (driver) driver->after_forces(e, e.time());
}

void Engine::step(Driver* driver) {
    if (!guard_->has_reference()) reset_energy_reference();  // the state as the caller left it
    integrator_->step(*this, driver);
    if (guard_->due(s_.steps, last_vmax_, dt_)) check("step");
}

void Engine::set_damping(const std::vector<double>& gamma) {
    damp_i_.clear();
    damp_gamma_.clear();
    for (std::size_t i = 0; i < gamma.size(); ++i)
        if (gamma[i] > 0.0) {
            damp_i_.push_back(static_cast<std::int32_t>(i));
            damp_gamma_.push_back(gamma[i]);
        }
}

// ---- diagnostics ------------------------------------------------------------------------
template <class F>
void Engine::for_pairs(F&& visit) const {
    if (links_) links_->for_pairs(s_, contacts_->start(), contacts_->partners(), visit);
}

void Engine::visit_pairs(const std::function<void(const PairView&)>& visit) const {
    for_pairs(visit);
    for (const auto& t : terms_) t->visit_pairs(*this, visit);  // and the extra force terms' pairs
}

template <class F>
void Engine::for_pair_parts(F&& visit) const {
    if (!links_) return;
    const std::vector<std::int64_t>& start = contacts_->start();
    const std::size_t n_links = links_->links(), n = start.empty() ? 0 : start.size() - 1;
#pragma omp parallel for num_threads(threads_) if (threads_ > 1) schedule(static)
    for (std::size_t c = 0; c < kPairParts; ++c) {
        const auto [l0, l1] = part_range(n_links, c, kPairParts);
        const auto [i0, i1] = part_range(n, c, kPairParts);
        links_->for_pairs_in(s_, start, contacts_->partners(), l0, l1, i0, i1, [&](const PairView& p) { visit(c, p); });
    }
}

void Engine::visit_pair_parts(const std::function<void(std::size_t, const PairView&)>& visit) const {
    for_pair_parts(visit);
    for (const auto& t : terms_) t->visit_pairs(*this, [&](const PairView& p) { visit(kPairParts, p); });
}

double Engine::kinetic_energy() const {
    return deterministic_sum(size(), threads_, [&](std::size_t i) {
        return s_.removed[i] ? 0.0 : 0.5 * s_.mass[i] * (s_.vx[i] * s_.vx[i] + s_.vy[i] * s_.vy[i]);
    });
}

template <class T, class F>
Engine::PairValues<T> Engine::pair_values(F&& value) const {
    PairValues<T> out;
    out.links.resize(kPairParts);
    out.contacts.resize(kPairParts);
    const std::size_t n_links = links_ ? links_->links() : 0;
    for (std::size_t c = 0; c < kPairParts; ++c) {
        const auto [l0, l1] = part_range(n_links, c, kPairParts);
        out.links[c].reserve(l1 - l0);  // the part's links, at most: no copies as it grows
    }
    for_pair_parts([&](std::size_t c, const PairView& p) {
        (p.link >= 0 ? out.links[c] : out.contacts[c]).push_back(value(p));
    });
    return out;
}

double Engine::potential_energy() const {
    // the pairs' energies in parallel, added in the order of for_pairs (all links, then the contacts)
    const PairValues<double> v_pairs = pair_values<double>([](const PairView& p) { return p.energy; });
    double v = 0.0;
    v_pairs.in_order([&](double e) { v += e; });
    for (const auto& t : terms_) v += t->energy(*this);  // and the extra force terms' energy
    return v;
}

Energies Engine::energies() const {
    Energies e;
    e.kinetic = kinetic_energy();
    e.potential = potential_energy();
    e.broken = rupture_ ? rupture_->energy() : 0.0;
    e.damped = damped_energy_;
    e.work_in = work_in_;
    return e;
}

double Engine::max_frequency_bound() const {
    // each pair's k_t + |f|/r in parallel; the rows summed in the order of for_pairs (all links,
    // then the contacts), so that the bound does not depend on the thread count
    struct RowTerm {
        std::int32_t i, j;
        double s;
    };
    const PairValues<RowTerm> terms = pair_values<RowTerm>([](const PairView& p) {
        return RowTerm{p.i, p.j, std::abs(p.tangent) + std::abs(p.force) / p.r};
    });
    std::vector<double> row(size(), 0.0);
    terms.in_order([&](const RowTerm& q) {
        row[static_cast<std::size_t>(q.i)] += q.s;
        row[static_cast<std::size_t>(q.j)] += q.s;
    });
    for (const auto& t : terms_) t->add_frequency_rows(*this, row);  // and the extra force terms' rows
    const std::size_t n = size();
    double m = 0.0;  // max_i Σ_j (k_t + |f|/r) / m_i (a maximum: the same in any order)
#pragma omp parallel for num_threads(threads_) if (threads_ > 1) schedule(static) reduction(max : m)
    for (std::size_t i = 0; i < n; ++i)
        if (!s_.removed[i]) m = std::max(m, row[i] / s_.mass[i]);
    return std::sqrt(2.0 * m);
}

double Engine::stable_dt() const { return integrator_->stability_bound() / max_frequency_bound(); }

double Engine::suggested_dt() const { return guard_->suggested_dt(max_frequency_bound(), integrator_->stability_bound()); }

void Engine::check(const char* where) { guard_->check(*this, last_vmax_, where); }

// ==== extra force terms ====================================================================
void Engine::add_force_term(std::shared_ptr<ForceTerm> term) {
    if (!term) throw Error("lattice: add_force_term: null term");
    terms_.push_back(std::move(term));
    compute_forces();
}
// ==== end md ================================================================================

// ---- state export / import (checkpoints; docs/scenes/lattice_checkpoint.md) --------------
Engine::State Engine::export_state() const {
    State s;
    s.dt = dt_;
    State::Particles& p = s.particles;
    p.t = s_.t;
    p.steps = s_.steps;
    p.x = s_.x;
    p.y = s_.y;
    p.vx = s_.vx;
    p.vy = s_.vy;
    p.fx.assign(s_.fx.begin(), s_.fx.end());
    p.fy.assign(s_.fy.begin(), s_.fy.end());
    p.inv_m = s_.inv_m;
    p.removed = s_.removed;
    if (links_) {
        s.links = links_->save();
        s.rupture = rupture_->save();
        s.contacts = contacts_->save();
    } else {
        s.contacts.start.assign(size() + 1, 0);  // an empty contact list, as a lattice without contacts has
    }
    s.damping = {damp_i_, damp_gamma_, damped_energy_};
    s.guard = guard_->save();
    s.work_in = work_in_;
    s.last_vmax = last_vmax_;
    return s;
}

void Engine::import_state(const State& s) {
    const std::size_t n = size(), nl = links();
    auto refuse = [](const std::string& what) { throw Error("lattice: engine state does not fit this lattice: " + what); };
    const State::Particles& p = s.particles;
    for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.fx, &p.fy, &p.inv_m})
        if (v->size() != n) refuse("particle arrays of size " + std::to_string(v->size()) + ", lattice has " + std::to_string(n));
    if (p.removed.size() != n) refuse("removed flags of size " + std::to_string(p.removed.size()));
    const std::vector<std::int32_t> none;
    if (s.links.i != (links_ ? links_->link_i() : none) || s.links.j != (links_ ? links_->link_j() : none)) refuse("link end points differ (another lattice or realization)");
    if (s.links.r0.size() != nl || s.links.k.size() != nl || s.links.state.size() != nl) refuse("link arrays of another size");
    const State::Contacts& c = s.contacts;
    if (c.start.size() != n + 1 || (n > 0 && static_cast<std::size_t>(c.start.back()) != c.j.size()))
        refuse("contact list of another size");
    if (!contacts_ && !c.j.empty()) refuse("contacts for an engine of particles only");
    if (s.damping.i.size() != s.damping.gamma.size()) refuse("damping layer arrays of different sizes");
    if (s.dt != dt_) refuse("time step " + std::to_string(s.dt) + ", engine has " + std::to_string(dt_));
    for (std::int32_t l : s.rupture.log)
        if (l < 0 || static_cast<std::size_t>(l) >= nl) refuse("broken-link log names link " + std::to_string(l));
    for (std::int32_t i : s.damping.i)
        if (i < 0 || static_cast<std::size_t>(i) >= n) refuse("damping layer names particle " + std::to_string(i));
    for (std::int32_t j : c.j)
        if (j < 0 || static_cast<std::size_t>(j) >= n) refuse("contact list names particle " + std::to_string(j));
    s_.t = p.t;
    s_.steps = p.steps;
    s_.x = p.x;
    s_.y = p.y;
    s_.vx = p.vx;
    s_.vy = p.vy;
    s_.fx.assign(p.fx.begin(), p.fx.end());  // into the arrays as they are placed
    s_.fy.assign(p.fy.begin(), p.fy.end());
    s_.inv_m = p.inv_m;
    s_.removed = p.removed;
    touch_positions();
    if (links_) {
        links_->load(s.links);
        contacts_->load(c);
        rupture_->load(s.rupture);
    }
    damp_i_ = s.damping.i;
    damp_gamma_ = s.damping.gamma;
    damped_energy_ = s.damping.energy;
    work_in_ = s.work_in;
    guard_->load(s.guard);
    last_vmax_ = s.last_vmax;
}
// ---- end of state export / import ----------------------------------------------------------

}  // namespace brittle::lattice
