// The link force term: the link network's layouts, and the stencil and ELL force loops run
// through the kernel table of the CPU's instruction-set path (kernels/LinkKernels.hpp).
#include "LinkForce.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <omp.h>

#include "brittle/common/Error.hpp"
#include "ContactList.hpp"
#include "LinkRupture.hpp"
#include "ThreadBlocks.hpp"
#include "kernels/Images.hpp"

namespace brittle::lattice {
namespace {

/// Slot state for a link whose particle was removed (never evaluated).
constexpr std::uint8_t kSlotDead = static_cast<std::uint8_t>(LinkState::removed);
/// Fewest cells of the periodic cell list across the period (PB4): with 3 the neighbour
/// cells a − 1, a, a + 1 are distinct, so no candidate is listed twice [-].
constexpr long kPeriodicCells = 3;
using kernels::kEllChunk;

using kernels::MinImage;
using kernels::NoImage;

}  // namespace

LinkForce::LinkForce(const Geometry& g, const LatticeParams& p)
    : law_(link_law(p)), contact_k_(p.k_mean), particles_(g.size()), nx_(g.nx), ny_(g.ny) {
    link_i_ = g.link_i;
    link_j_ = g.link_j;
    link_r0_ = g.link_r0;
    link_k_ = g.link_k;
    link_state_ = g.link_state;
    build_slots();
    if (g.period_x != 0.0) {
        // PB4: the minimum image is unique and the periodic cell list has ≥ 3 distinct
        // cells across the period only if the period holds 3 contact cut-offs
        const double need = kPeriodicCells * (kContactDistance + p.contact_skin);
        if (!(g.period_x >= need) || !std::isfinite(g.period_x))
            throw Error("lattice: lateral period " + std::to_string(g.period_x) + " l_c is shorter than " +
                        std::to_string(kPeriodicCells) + " contact cut-offs (" + std::to_string(need) + " l_c)");
        period_x_ = g.period_x;
        inv_period_x_ = 1.0 / g.period_x;
    }
    build_ell();
    build_stencil();
    set_kernel(KernelIsa::automatic);
}

// Per-particle link slots (CSR) from the link arrays, in link order; each link gets a
// slot at both ends.  Used by the constructor and by restore (the same layout).
void LinkForce::build_slots() {
    const std::size_t n = particles_;
    const std::size_t nl = link_i_.size();
    slot_start_.assign(n + 1, 0);
    for (std::size_t l = 0; l < nl; ++l) {
        ++slot_start_[link_i_[l] + 1];
        ++slot_start_[link_j_[l] + 1];
    }
    for (std::size_t i = 0; i < n; ++i) slot_start_[i + 1] += slot_start_[i];
    const std::size_t ns = static_cast<std::size_t>(slot_start_[n]);
    slot_j_.resize(ns);
    slot_link_.resize(ns);
    slot_r0_.resize(ns);
    slot_k_.resize(ns);
    slot_state_.resize(ns);
    link_slot_a_.resize(nl);
    link_slot_b_.resize(nl);
    std::vector<std::int64_t> fill(slot_start_.begin(), slot_start_.end() - 1);
    for (std::size_t l = 0; l < nl; ++l) {
        const std::int32_t a = link_i_[l], b = link_j_[l];
        const std::int64_t sa = fill[a]++, sb = fill[b]++;
        slot_j_[sa] = b;
        slot_j_[sb] = a;
        slot_link_[sa] = slot_link_[sb] = static_cast<std::int32_t>(l);
        slot_r0_[sa] = slot_r0_[sb] = link_r0_[l];
        slot_k_[sa] = slot_k_[sb] = link_k_[l];
        slot_state_[sa] = slot_state_[sb] = static_cast<std::uint8_t>(link_state_[l]);
        link_slot_a_[l] = sa;
        link_slot_b_[l] = sb;
    }
}

void LinkForce::build_ell() {
    // ELL block: the real links (intact or broken) of each particle — at most the
    // coordination number, 6 in the bulk; contact_only links go to a small CSR side list.
    const std::size_t n = particles_;
    int w = 0;
    extra_start_.assign(n + 1, 0);
    extra_owners_.clear();
    extra_j_.clear();
    extra_r0_.clear();
    extra_k_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        int c = 0;
        for (std::int64_t sl = slot_start_[i]; sl < slot_start_[i + 1]; ++sl) {
            if (slot_state_[sl] == static_cast<std::uint8_t>(LinkState::contact_only)) {
                extra_j_.push_back(slot_j_[sl]);
                extra_r0_.push_back(slot_r0_[sl]);
                extra_k_.push_back(slot_k_[sl]);
            } else {
                ++c;
            }
        }
        extra_start_[i + 1] = static_cast<std::int64_t>(extra_j_.size());
        if (extra_start_[i + 1] > extra_start_[i]) extra_owners_.push_back(static_cast<std::int32_t>(i));
        w = std::max(w, c);
    }
    ell_w_ = w;
    const std::size_t chunks = (n + kEllChunk - 1) / kEllChunk;
    const std::size_t total = chunks * kEllChunk * static_cast<std::size_t>(w);
    ell_j_.assign(total, 0);
    ell_r0_.assign(total, 0.0);  // padding: r0 = 0 and k = 0 (never compressed, no force)
    ell_ir0_.assign(total, 1.0);
    ell_k_.assign(total, 0.0);
    ell_f_.assign(total, 0.0);
    link_ell_a_.assign(links(), -1);
    link_ell_b_.assign(links(), -1);
    for (std::size_t i = 0; i < chunks * kEllChunk; ++i) {
        const std::size_t c = i / kEllChunk, q = i % kEllChunk;
        const std::size_t self = std::min(i, n - 1);
        for (int s = 0; s < w; ++s)  // padding: self, zero stiffness
            ell_j_[(c * static_cast<std::size_t>(w) + static_cast<std::size_t>(s)) * kEllChunk + q] = static_cast<std::int32_t>(self);
        if (i >= n) continue;
        int s = 0;
        for (std::int64_t sl = slot_start_[i]; sl < slot_start_[i + 1]; ++sl) {
            if (slot_state_[sl] == static_cast<std::uint8_t>(LinkState::contact_only)) continue;
            const std::size_t e = (c * static_cast<std::size_t>(w) + static_cast<std::size_t>(s++)) * kEllChunk + q;
            ell_j_[e] = slot_j_[sl];
            ell_r0_[e] = slot_r0_[sl];
            ell_ir0_[e] = 1.0 / slot_r0_[sl];
            ell_k_[e] = slot_state_[sl] == 0 ? slot_k_[sl] : -slot_k_[sl];
            ell_f_[e] = link_factor(slot_r0_[sl], slot_k_[sl]);
            const std::int32_t l = slot_link_[sl];
            (link_slot_a_[l] == sl ? link_ell_a_[l] : link_ell_b_[l]) = static_cast<std::int64_t>(e);
        }
    }
}

void LinkForce::build_stencil() {
    const std::size_t n = particles_;
    // periodic (PB3): the seam links have no fixed in-row offset — the ELL loop with the minimum image
    stencil_ = period_x_ == 0.0 && nx_ >= 2 && ny_ >= 2 && static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_) == n;
    if (!stencil_) {
        stencil_ok_ = false;
        return;
    }
    for (int d = 0; d < 3; ++d) {
        st_r0_[d].assign(n, 0.0);  // no link: r0 = 0 and k = 0 (never compressed, no force)
        st_ir0_[d].assign(n, 1.0);
        st_k_[d].assign(n, 0.0);
        st_f_[d].assign(n, 0.0);
        st_link_[d].assign(n, -1);
    }
    link_st_.assign(links(), -1);
    const std::int64_t nx = nx_;
    for (std::size_t l = 0; l < links(); ++l) {
        const LinkState st = link_state_[l];
        if (st == LinkState::contact_only) continue;
        const std::int64_t i = link_i_[l], j = link_j_[l], r = i / nx;
        const bool even = r % 2 == 0;
        int d = -1;
        if (j == i + 1 && (j / nx) == r) d = 0;
        else if (j == i + (even ? nx - 1 : nx) && j / nx == r + 1) d = 1;
        else if (j == i + (even ? nx : nx + 1) && j / nx == r + 1) d = 2;
        if (d < 0 || st_link_[d][i] >= 0) {
            stencil_ = stencil_ok_ = false;  // not the ideal topology: use the ELL loop
            return;
        }
        st_link_[d][i] = static_cast<std::int32_t>(l);
        const bool gone = st != LinkState::intact && st != LinkState::broken;
        st_r0_[d][i] = gone ? 0.0 : link_r0_[l];
        st_ir0_[d][i] = 1.0 / link_r0_[l];
        st_k_[d][i] = st == LinkState::intact ? link_k_[l] : (st == LinkState::broken ? -link_k_[l] : 0.0);
        st_f_[d][i] = link_factor(link_r0_[l], link_k_[l]);
        link_st_[l] = static_cast<std::int64_t>(d) * static_cast<std::int64_t>(n) + i;
    }
    stencil_ok_ = true;
}

void LinkForce::remove_particle(std::size_t i) {
    for (std::int64_t s = slot_start_[i]; s < slot_start_[i + 1]; ++s) {
        const std::int32_t l = slot_link_[s];
        link_state_[l] = LinkState::removed;
        slot_state_[link_slot_a_[l]] = slot_state_[link_slot_b_[l]] = kSlotDead;
        if (stencil_ && link_st_[l] >= 0) {
            const auto d = static_cast<std::size_t>(link_st_[l] / static_cast<std::int64_t>(particles_));
            const auto at = static_cast<std::size_t>(link_st_[l] % static_cast<std::int64_t>(particles_));
            st_k_[d][at] = st_r0_[d][at] = 0.0;  // no link: k = 0 and r0 = 0
        }
    }
    slots_dirty_ = true;
}

void LinkForce::mark_broken(std::int32_t l) {
    link_state_[l] = LinkState::broken;
    slot_state_[link_slot_a_[l]] = slot_state_[link_slot_b_[l]] = static_cast<std::uint8_t>(LinkState::broken);
    ell_k_[link_ell_a_[l]] = -std::abs(ell_k_[link_ell_a_[l]]);
    ell_k_[link_ell_b_[l]] = -std::abs(ell_k_[link_ell_b_[l]]);
    if (stencil_ && link_st_[l] >= 0) {
        double& k = st_k_[link_st_[l] / static_cast<std::int64_t>(particles_)][link_st_[l] % static_cast<std::int64_t>(particles_)];
        k = -std::abs(k);
    }
}

void LinkForce::compact_slots() {
    // drop the slots of removed links so that the force loop never tests for them
    const std::size_t n = particles_;
    std::int64_t w = 0;
    std::vector<std::int64_t> start(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        start[i] = w;
        for (std::int64_t s = slot_start_[i]; s < slot_start_[i + 1]; ++s) {
            if (slot_state_[s] == kSlotDead) continue;
            const std::int32_t l = slot_link_[s];
            (link_slot_a_[l] == s ? link_slot_a_[l] : link_slot_b_[l]) = w;
            slot_j_[w] = slot_j_[s];
            slot_link_[w] = l;
            slot_r0_[w] = slot_r0_[s];
            slot_k_[w] = slot_k_[s];
            slot_state_[w] = slot_state_[s];
            ++w;
        }
    }
    start[n] = w;
    slot_start_.swap(start);
    for (auto* v : {&slot_r0_, &slot_k_}) v->resize(static_cast<std::size_t>(w));
    slot_j_.resize(static_cast<std::size_t>(w));
    slot_link_.resize(static_cast<std::size_t>(w));
    slot_state_.resize(static_cast<std::size_t>(w));
    slots_dirty_ = false;
    build_ell();
}

std::vector<double> LinkForce::particle_damage() const {
    std::vector<double> d(particles_, 0.0);
    for (std::size_t i = 0; i < particles_; ++i) {
        int total = 0, broken = 0;
        for (std::int64_t s = slot_start_[i]; s < slot_start_[i + 1]; ++s) {
            const auto st = link_state_[slot_link_[s]];
            if (st == LinkState::intact) ++total;
            else if (st == LinkState::broken) { ++total; ++broken; }
        }
        d[i] = total > 0 ? static_cast<double>(broken) / total : 0.0;
    }
    return d;
}

void LinkForce::restore(const std::vector<double>& r0, const std::vector<double>& k, const std::vector<LinkState>& state,
                        bool stencil) {
    link_r0_ = r0;
    link_k_ = k;
    link_state_ = state;
    // the per-particle slots in the constructor's order, with the states of the links;
    // compact_slots then drops the removed links' slots and builds the ELL block,
    // build_stencil the stencil — the layouts the interrupted run had
    build_slots();
    compact_slots();
    build_stencil();
    stencil_ = stencil && stencil_ok_;
    for (auto& v : new_breaks_) v.clear();
}

// ---- forces -----------------------------------------------------------------------------
void LinkForce::compute(ParticleState& s, const ContactList& contacts, LinkRupture& rupture, int threads) {
    std::visit([&](const auto& law) {  // the one dispatch on the link law per force evaluation
        if (stencil_ && period_x_ == 0.0) compute_stencil(law, s, contacts, threads);
        else compute_ell(law, s, contacts, threads);  // PB3: a periodic lattice uses the ELL loop
        rupture.apply(law, *this, s);
    }, law_);
}

namespace {
/// The page of the 4 KiB-aliasing rule (the low 12 address bits) [bytes], and in doubles.
constexpr std::size_t kPageBytes = PageOffsetAllocator<double>::kPage;
constexpr std::size_t kDoublesPerPage = kPageBytes / sizeof(double);
/// Where the stencil loop's six row arrays sit within a page from their row's positions
/// [bytes]: a quarter page on and 128 B apart, away from the loads at the positions' own offset,
/// at the up-neighbours' (+8 nx B), and the force stores half a page on.
constexpr std::size_t kRowArrayOffset = 1024;
constexpr std::size_t kRowArrayStep = 128;
/// The first page boundary at or after p (p from a buffer with a page to spare).
double* page_aligned(double* p) {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    return p + ((kPageBytes - a % kPageBytes) % kPageBytes) / sizeof(double);
}
}  // namespace

kernels::ContactView LinkForce::contact_view(ParticleState& ps, const ContactList& contacts) const {
    return {ps.x.data(),
            ps.y.data(),
            ps.fx.data(),
            ps.fy.data(),
            extra_start_.data(),
            extra_j_.data(),
            extra_r0_.data(),
            extra_k_.data(),
            extra_owners_.data(),
            extra_owners_.size(),
            contacts.start().data(),
            contacts.partners().data(),
            contacts.owners().data(),
            contacts.owners().size(),
            contact_k_,
            kContactDistance,
            period_x_,
            inv_period_x_};
}

template <class L>
void LinkForce::compute_ell(const L& law, ParticleState& ps, const ContactList& contacts, int threads) {
    const std::size_t n = particles_;
    if (static_cast<int>(new_breaks_.size()) < threads) new_breaks_.resize(threads);
    const std::size_t chunks = (n + kEllChunk - 1) / kEllChunk;
    over_.resize(chunks);
    const kernels::EllView v{ps.x.data(), ps.y.data(), ps.fx.data(), ps.fy.data(), n,
                             static_cast<std::size_t>(ell_w_), ell_j_.data(), ell_r0_.data(), ell_ir0_.data(),
                             ell_k_.data(), ell_f_.data(), period_x_, inv_period_x_};
    const kernels::ContactView cv = contact_view(ps, contacts);
    const auto& kernel = std::get<kernels::Kernels<L>>(table_);
    const auto record = [&](const auto& image, std::size_t c, std::vector<std::int32_t>& nb) {
        // rare: record the links at ε ≥ ε_cr once (from their lower end)
        const double* xs = ps.x.data();
        const double* ys = ps.y.data();
        for (std::size_t i = c * kEllChunk; i < std::min(n, (c + 1) * kEllChunk); ++i)
            for (std::int64_t sl = slot_start_[i]; sl < slot_start_[i + 1]; ++sl) {
                const std::int32_t j = slot_j_[sl];
                if (slot_state_[sl] != 0 || static_cast<std::size_t>(j) < i) continue;
                const double dx = image(xs[j] - xs[i]), dy = ys[j] - ys[i];
                if (law.ruptures(std::sqrt(dx * dx + dy * dy), slot_r0_[sl])) nb.push_back(slot_link_[sl]);
            }
    };
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int t = omp_get_thread_num();
        auto& nb = new_breaks_[t];
        nb.clear();
        const auto [c0, c1] = block_of(chunks, t, omp_get_num_threads());
        for (std::size_t c = c0; c < c1; ++c) {  // chunk by chunk, its contacts while its forces are in cache
            kernel.ell(v, law, c, c + 1, over_.data());
            kernel.contacts(cv, law, c * kEllChunk, std::min(n, (c + 1) * kEllChunk));
        }
        for (std::size_t c = c0; c < c1; ++c) {
            if (!over_[c]) continue;
            if (period_x_ > 0.0) record(MinImage{period_x_, inv_period_x_}, c, nb);
            else record(NoImage{}, c, nb);
        }
    }
}

template <class L>
void LinkForce::compute_stencil(const L& law, ParticleState& ps, const ContactList& contacts, int threads) {
    if (static_cast<int>(new_breaks_.size()) < threads) new_breaks_.resize(threads);
    over_.resize(static_cast<std::size_t>(ny_));
    const std::int64_t nx = nx_;
    kernels::StencilView v{ps.x.data(), ps.y.data(), ps.fx.data(), ps.fy.data(), nx, ny_,
                           {st_r0_[0].data(), st_r0_[1].data(), st_r0_[2].data()},
                           {st_ir0_[0].data(), st_ir0_[1].data(), st_ir0_[2].data()},
                           {st_k_[0].data(), st_k_[1].data(), st_k_[2].data()},
                           {st_f_[0].data(), st_f_[1].data(), st_f_[2].data()}};
    const kernels::ContactView cv = contact_view(ps, contacts);
    const auto& kernel = std::get<kernels::Kernels<L>>(table_);
    // two rows of link forces per thread (kernels::StencilRow); each of a row's six arrays is
    // placed, row by row, at a fixed distance within a page from the row's positions
    // (kRowArrayOffset), so that its stores never share their low 12 address bits with the
    // loads near them (4 KiB aliasing: the load would wait for the store), whatever the row and
    // the thread.  The link arrays the loop reads begin at the positions' page offset too
    // (both are large blocks, mapped on pages of their own), the force arrays half a page on.
    const std::size_t region = ((static_cast<std::size_t>(nx) + kDoublesPerPage - 1) / kDoublesPerPage + 1) * kDoublesPerPage;
    const std::size_t per_thread = 2 * 6 * region;
    if (ring_.size() < static_cast<std::size_t>(threads) * per_thread + kDoublesPerPage)
        ring_.assign(static_cast<std::size_t>(threads) * per_thread + kDoublesPerPage, 0.0);
    double* const ring0 = page_aligned(ring_.data());
    const double* const x0 = ps.x.data();
#pragma omp parallel num_threads(threads) if (threads > 1)
    {
        const int t = omp_get_thread_num();
        auto& nb = new_breaks_[t];
        nb.clear();
        const auto [r0, r1] = block_of<std::int64_t>(ny_, t, omp_get_num_threads());
        double* const mine = ring0 + static_cast<std::size_t>(t) * per_thread;
        auto row_buffer = [&](std::int64_t r) {  // the buffer of row r, placed for row r
            const std::size_t x_off = reinterpret_cast<std::uintptr_t>(x0 + r * nx) % kPageBytes;
            double* const base = mine + static_cast<std::size_t>(r & 1) * 6 * region;
            kernels::StencilRow row;
            for (std::size_t d = 0; d < 3; ++d)
                for (std::size_t comp = 0; comp < 2; ++comp) {
                    const std::size_t k = 2 * d + comp;
                    const std::size_t off = (x_off + kRowArrayOffset + k * kRowArrayStep) % kPageBytes / sizeof(double);
                    (comp == 0 ? row.x : row.y)[d] = base + k * region + off;
                }
            return row;
        };
        kernels::StencilRow below{};
        // row by row: pass 1 (each link once, from its lower end, constant offsets in a row),
        // then pass 2 on the same row (f_i = Σ_d F_d[i] − Σ_d F_d[source of i], which needs
        // this row's and the row below's link forces), then the contact term.  The row below
        // a thread's first row is another thread's: it is computed here again (without its
        // rupture flags), so that no thread waits for another.
        if (r0 > 0 && r0 < r1) {
            std::uint8_t again = 0;
            below = row_buffer(r0 - 1);
            kernel.stencil_links(v, law, r0 - 1, below, &again);
        }
        for (std::int64_t r = r0; r < r1; ++r) {
            const kernels::StencilRow row = row_buffer(r);
            kernel.stencil_links(v, law, r, row, &over_[static_cast<std::size_t>(r)]);
            kernel.stencil_sum(v, law, r, row, below);
            kernel.contacts(cv, law, static_cast<std::size_t>(r * nx), static_cast<std::size_t>((r + 1) * nx));
            below = row;
        }
        for (std::int64_t r = r0; r < r1; ++r) {
            if (!over_[static_cast<std::size_t>(r)]) continue;
            // rare: record the row's links at ε ≥ ε_cr
            const bool even = r % 2 == 0;
            const std::int64_t off[3] = {1, even ? nx - 1 : nx, even ? nx : nx + 1};
            for (int d = 0; d < 3; ++d) {
                if (d > 0 && r + 1 >= ny_) continue;
                for (std::int64_t c = 0; c < nx; ++c) {
                    const std::int64_t i = r * nx + c;
                    if (!(st_k_[d][i] > 0.0)) continue;
                    const std::int64_t j = i + off[d];
                    const double dx = ps.x[j] - ps.x[i], dy = ps.y[j] - ps.y[i];
                    if (law.ruptures(std::sqrt(dx * dx + dy * dy), st_r0_[d][i])) nb.push_back(st_link_[d][i]);
                }
            }
        }
    }
}

}  // namespace brittle::lattice
