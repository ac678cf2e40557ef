#pragma once
// The link force term of a lattice Engine (private to brittle::lattice): the link network
// in the three layouts its force loops read (per-particle CSR slots, the chunked ELL block,
// the gather-free stencil) with the contact_only pairs beside them, the link law, and the
// driver of the two force loops and of the contact term (those are kernels/LinkKernels, one
// table per instruction-set path; this splits rows or chunks over the threads, runs the
// contact term on each right after its link sums, and records the links the loops flag as
// reaching their rupture length).  Each particle's force is summed by one thread in a fixed order — its
// link slots, then its contact_only pairs, then its contact candidates (ContactList) — so
// the result is bit-identical for any thread count.
#include <cmath>
#include <cstdint>
#include <variant>
#include <vector>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/LinkLaws.hpp"
#include "LatticeGeometry.hpp"
#include "kernels/Images.hpp"
#include "kernels/LinkKernels.hpp"

namespace brittle::lattice {

class ContactList;
class LinkRupture;

class LinkForce {
public:
    /// The network of `g` with the law and contact stiffness of `p`; throws Error if a
    /// lateral period is shorter than three contact cut-offs (PB4).
    LinkForce(const Geometry& g, const LatticeParams& p);

    const AnyLinkLaw& law() const { return law_; }
    std::size_t particles() const { return particles_; }
    std::size_t links() const { return link_i_.size(); }
    const std::vector<std::int32_t>& link_i() const { return link_i_; }
    const std::vector<std::int32_t>& link_j() const { return link_j_; }
    const std::vector<double>& link_r0() const { return link_r0_; }
    const std::vector<double>& link_k() const { return link_k_; }
    const std::vector<LinkState>& link_state() const { return link_state_; }
    /// Per-particle link slots (CSR): particle i's partners are slot_j()[slot_start()[i] ..
    /// slot_start()[i + 1]) (the contact list leaves them out).
    const std::vector<std::int64_t>& slot_start() const { return slot_start_; }
    const std::vector<std::int32_t>& slot_j() const { return slot_j_; }
    /// The minimum image of an x separation (PB2); dx itself if not periodic.
    double image_dx(double dx) const { return period_x_ > 0.0 ? kernels::MinImage{period_x_, inv_period_x_}(dx) : dx; }

    /// Drops the slots of removed links from the layouts (after remove_particle), before
    /// the contact list and the force loop read them.
    void prepare() {
        if (slots_dirty_) compact_slots();
    }
    /// Sets the forces of links, contact_only pairs and the candidates of `contacts` on every
    /// particle of `s` (assigned, not added), then lets `rupture` apply the breaks the loop found.
    void compute(ParticleState& s, const ContactList& contacts, LinkRupture& rupture, int threads);

    /// Chooses the stencil loop (when the topology allows) or the ELL gather loop.
    bool set_stencil(bool on) { stencil_ = on && stencil_ok_; return stencil_; }
    bool stencil() const { return stencil_; }
    KernelIsa set_kernel(KernelIsa requested) {
        kernel_ = kernels::resolve(requested);
        table_ = kernels::table(kernel_);
        return kernel_;
    }
    KernelIsa kernel() const { return kernel_; }

    /// Marks the links of particle i removed (the slots are dropped at the next compute).
    void remove_particle(std::size_t i);
    /// Link l breaks: tension off in every layout, the compressive branch kept.
    void mark_broken(std::int32_t l);
    /// The breaks the last force loop recorded, per thread (the rupture updater empties them).
    std::vector<std::vector<std::int32_t>>& new_breaks() { return new_breaks_; }
    /// Fraction of each particle's original links that are broken [-].
    std::vector<double> particle_damage() const;

    /// Replaces rest lengths, stiffnesses and states (a checkpoint of this network) and rebuilds
    /// the layouts as the run made them: the constructor's slot order minus the removed links.
    void restore(const std::vector<double>& r0, const std::vector<double>& k, const std::vector<LinkState>& state,
                 bool stencil);
    /// The network's part of a checkpoint (Engine::State::Links), and back (end points checked by the Engine).
    Engine::State::Links save() const { return {link_i(), link_j(), link_r0(), link_k(), link_state(), stencil()}; }
    void load(const Engine::State::Links& s) { restore(s.r0, s.k, s.state, s.stencil); }

    /// Calls visit(PairView) for every link that is not removed and every candidate of
    /// `contacts` closer than the contact distance (i < j), with the law's force, tangent
    /// and energy; one visit of the law for all of them.
    template <class F>
    void for_pairs(const ParticleState& s, const std::vector<std::int64_t>& cont_start,
                   const std::vector<std::int32_t>& cont_j, F&& visit) const {
        for_pairs_in(s, cont_start, cont_j, 0, links(), 0, cont_start.empty() ? 0 : cont_start.size() - 1, visit);
    }
    /// The same visits restricted to the links [l0, l1) and then the candidates owned by the
    /// particles [i0, i1), in that order.
    template <class F>
    void for_pairs_in(const ParticleState& s, const std::vector<std::int64_t>& cont_start,
                      const std::vector<std::int32_t>& cont_j, std::size_t l0, std::size_t l1, std::size_t i0,
                      std::size_t i1, F&& visit) const;

private:
    template <class Law> void compute_ell(const Law& law, ParticleState& s, const ContactList& contacts, int threads);
    template <class Law> void compute_stencil(const Law& law, ParticleState& s, const ContactList& contacts, int threads);
    /// The contact term's view of `ps`, the side lists and the candidates of `contacts`.
    kernels::ContactView contact_view(ParticleState& ps, const ContactList& contacts) const;
    void build_slots();
    void compact_slots();
    void build_ell();
    void build_stencil();
    /// The law's link_factor(r0, k) (the layouts precompute it per link).
    double link_factor(double r0, double k) const {
        return std::visit([&](const auto& law) { return law.link_factor(r0, k); }, law_);
    }

    AnyLinkLaw law_;            ///< link_law(p), visited once per compute and per for_pairs
    KernelIsa kernel_ = KernelIsa::baseline;  ///< the force loops' instruction-set path
    kernels::KernelTable table_;              ///< the force loops of that path, one per law
    std::vector<std::uint8_t> over_;          ///< per row / chunk: a link reached its rupture length
    double contact_k_;          ///< stiffness of a contact between never-linked particles (k̄)
    std::size_t particles_;
    int nx_ = 0, ny_ = 0;
    double period_x_ = 0.0, inv_period_x_ = 0.0;  ///< lateral period and 1/period (0: none)
    // links
    std::vector<std::int32_t> link_i_, link_j_;
    std::vector<double> link_r0_, link_k_;
    std::vector<LinkState> link_state_;
    std::vector<std::int64_t> link_slot_a_, link_slot_b_;
    // per-particle link slots (CSR)
    std::vector<std::int64_t> slot_start_;
    std::vector<std::int32_t> slot_j_, slot_link_;
    std::vector<double> slot_r0_, slot_k_;
    std::vector<std::uint8_t> slot_state_;
    bool slots_dirty_ = false;
    // the same slots in chunked ELL layout for the vectorized force loop: chunks of
    // kEllChunk particles, slot-major inside a chunk, padded with zero-stiffness self slots
    int ell_w_ = 0;
    std::vector<std::int32_t> ell_j_;
    std::vector<double> ell_r0_, ell_ir0_;          ///< rest length and its inverse
    std::vector<double> ell_k_;                     ///< +k intact (Hookean tension), −k broken (contact only)
    std::vector<double> ell_f_;                     ///< the law's link_factor(r0, |k|)
    std::vector<std::int64_t> link_ell_a_, link_ell_b_;
    // stencil layout (the default when every real link joins ideal-lattice neighbours):
    // per direction d ∈ {right, up-left, up-right} from the lower end i, the link data
    // sit at [d][i], neighbours at fixed offsets within a row, so the force loop streams
    // contiguous arrays without gathers and evaluates each link once (its reaction is a
    // shifted add in a second pass).  Falls back to the ELL gather loop otherwise.
    bool stencil_ = false, stencil_ok_ = false;
    std::vector<double> st_r0_[3], st_ir0_[3], st_k_[3];   ///< k: +intact, −broken, 0 none/removed
    std::vector<double> st_f_[3];                          ///< the law's link_factor(r0, |k|)
    std::vector<double> ring_;  ///< per thread, two rows of link forces on the lower ends (compute_stencil)
    std::vector<std::int32_t> st_link_[3];                 ///< link index (−1: none)
    std::vector<std::int64_t> link_st_;                    ///< link → d·N + i
    // contact_only links (never linked, initially closer than λ̄) outside the ELL block
    std::vector<std::int64_t> extra_start_;
    std::vector<std::int32_t> extra_owners_;  ///< the particles with a contact_only pair, ascending
    std::vector<std::int32_t> extra_j_;
    std::vector<double> extra_r0_, extra_k_;
    std::vector<std::vector<std::int32_t>> new_breaks_;  ///< per thread
};

template <class F>
void LinkForce::for_pairs_in(const ParticleState& s, const std::vector<std::int64_t>& cont_start,
                             const std::vector<std::int32_t>& cont_j, std::size_t l0, std::size_t l1, std::size_t i0,
                             std::size_t i1, F&& visit) const {
    const std::vector<double>& x = s.x;
    const std::vector<double>& y = s.y;
    std::visit([&](const auto& law) {
        for (std::size_t l = l0; l < l1; ++l) {
            const LinkState st = link_state_[l];
            if (st == LinkState::removed) continue;
            const std::int32_t a = link_i_[l], b = link_j_[l];
            const double dx = image_dx(x[b] - x[a]), dy = y[b] - y[a];
            const double r = std::sqrt(dx * dx + dy * dy), r0 = link_r0_[l], k = link_k_[l];
            PairView pv{a, b, static_cast<std::int64_t>(l), st, r, r0, k, 0, 0, 0, dx, dy};
            if (st == LinkState::intact) {
                pv.force = law.force(r, r0, k);
                pv.tangent = law.tangent(r, r0, k);
                pv.energy = law.energy(r, r0, k);
            } else {
                pv.force = law.contact_force(r, r0, k);
                pv.tangent = law.contact_tangent(r, r0, k);
                pv.energy = law.contact_energy(r, r0, k);
            }
            visit(pv);
        }
        for (std::size_t i = i0; i < i1; ++i)
            for (std::int64_t q = cont_start[i]; q < cont_start[i + 1]; ++q) {
                const std::int32_t j = cont_j[q];
                if (static_cast<std::size_t>(j) < i) continue;
                const double dx = image_dx(x[j] - x[i]), dy = y[j] - y[i];
                const double r = std::sqrt(dx * dx + dy * dy);
                if (r >= kContactDistance) continue;
                const double k = contact_k_;
                PairView pv{static_cast<std::int32_t>(i), j, -1, LinkState::contact_only, r, kContactDistance, k,
                            law.contact_force(r, kContactDistance, k), law.contact_tangent(r, kContactDistance, k),
                            law.contact_energy(r, kContactDistance, k), dx, dy};
                visit(pv);
            }
    }, law_);
}

}  // namespace brittle::lattice
