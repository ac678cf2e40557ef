// The link force loops and the contact term, compiled once per instruction-set path: a LinkKernels_<path>.cpp
// defines BRITTLE_KERNEL_PATH (its namespace and table function) and includes this file
// with that path's compiler flags.  Everything here is in the path's own namespace, and the
// kernels are flattened (every call inlined), so that no out-of-line copy of a shared
// inline function compiled for a wider instruction set can be picked by the linker for
// the rest of the library (ctest lattice_kernel_symbols checks the object files).
//
// Summation order is fixed and the same on every path: per particle, its link slots (ELL)
// or the directions right, up-left, up-right (stencil), then its contact_only pairs, then its
// contact candidates (the contact term, run on a row or chunk right after its link sums).  Paths with FMA (AVX2, AVX-512) contract the same expressions and give
// the same bits; the baseline path (no FMA) differs in the last bits (tests).
#ifndef BRITTLE_KERNEL_PATH
#error "define BRITTLE_KERNEL_PATH before including LinkKernelBodies.hpp"
#endif
#include <cmath>
#include <cstdint>

#include "Images.hpp"
#include "LinkKernels.hpp"

#define BRITTLE_KERNEL_CAT2(a, b) a##b
#define BRITTLE_KERNEL_CAT(a, b) BRITTLE_KERNEL_CAT2(a, b)

namespace brittle::lattice::kernels::BRITTLE_KERNEL_PATH {
namespace {

/// Smallest distance used as a divisor: a padding slot (self, r = 0) carries f = 0.
constexpr double kTinyDistance = 1e-300;
/// Links per block of the stencil loop's compression check (a few vectors on every path).
constexpr std::int64_t kLinkBlock = 32;
template <class L>
[[gnu::flatten]] void stencil_links(const StencilView& v, const L& law_in, std::int64_t r, const StencilRow& out,
                                    std::uint8_t* over_row) {
    // a local copy of the law: its parameters are then registers, not loads through a
    // pointer that the vectorizer must assume the force stores may alias
    const L law = law_in;
    const double* __restrict xs = v.x;
    const double* __restrict ys = v.y;
    const std::int64_t nx = v.nx, ny = v.ny;
    const bool even = r % 2 == 0;
    const std::int64_t off[3] = {1, even ? nx - 1 : nx, even ? nx : nx + 1};
    const std::int64_t i0 = r * nx;
    double over = 0.0;
    for (int d = 0; d < 3; ++d) {
        double* __restrict ox = out.x[d];  // by column
        double* __restrict oy = out.y[d];
        if (d > 0 && r + 1 >= ny) {  // top row: no up links
            for (std::int64_t c = 0; c < nx; ++c) ox[c] = oy[c] = 0.0;
            continue;
        }
        const std::int64_t o = off[d];
        // valid lower ends in this row: right c < nx−1; up-left (even) c ≥ 1; up-right (odd) c < nx−1
        const std::int64_t c0 = (d == 1 && even) ? 1 : 0;
        const std::int64_t c1 = (d == 0 || (d == 2 && !even)) ? nx - 1 : nx;
        const double* __restrict kr0 = v.r0[d];
        const double* __restrict kir0 = v.inv_r0[d];
        const double* __restrict kk = v.k[d];
        const double* __restrict kf = v.factor[d];
        for (std::int64_t c = 0; c < c0; ++c) ox[c] = oy[c] = 0.0;
        for (std::int64_t c = c1; c < nx; ++c) ox[c] = oy[c] = 0.0;
        // Blocks of kLinkBlock links: first their lengths, and whether any is compressed
        // (r < r0); a block with none skips the compression branch (the same bits as
        // pair_force for r ≥ r0), which is most of the arithmetic.  A slot without a link
        // (k = 0, padding) has r0 = 0 in the layouts, so it never counts as compressed.
        // The lengths wait in the output row, where their forces then go.
        auto links = [&]<bool kMayCompress>(std::int64_t cb, std::int64_t ce) {
#pragma omp simd reduction(+ : over)
            for (std::int64_t c = cb; c < ce; ++c) {
                const std::int64_t i = i0 + c;
                const double dx = xs[i + o] - xs[i], dy = ys[i + o] - ys[i];
                const double rr = ox[c];
                const double r0 = kr0[i], ks = kk[i];
                const double k = std::abs(ks);
                const bool intact = ks > 0.0;  // the layout's sign: +k intact, −k broken, 0 none
                const double f = kMayCompress ? law.pair_force(rr, r0, kir0[i], k, kf[i], intact)
                                              : law.stretched_pair_force(rr, r0, k, intact);
                const double fr = f / (rr > kTinyDistance ? rr : kTinyDistance);
                ox[c] = -fr * dx;  // force on the lower end i (the upper end gets the opposite)
                oy[c] = -fr * dy;
                over += (intact && law.ruptures(rr, r0)) ? 1.0 : 0.0;
            }
        };
        for (std::int64_t cb = c0; cb < c1; cb += kLinkBlock) {
            const std::int64_t ce = cb + kLinkBlock < c1 ? cb + kLinkBlock : c1;
            double compressed = 0.0;
#pragma omp simd reduction(+ : compressed)
            for (std::int64_t c = cb; c < ce; ++c) {
                const std::int64_t i = i0 + c;
                const double dx = xs[i + o] - xs[i], dy = ys[i + o] - ys[i];
                const double rr = std::sqrt(dx * dx + dy * dy);
                ox[c] = rr;
                compressed += rr < kr0[i] ? 1.0 : 0.0;
            }
            if (compressed > 0.0) links.template operator()<true>(cb, ce);
            else links.template operator()<false>(cb, ce);
        }
    }
    *over_row = over > 0.0 ? 1 : 0;
}

/// Σ of the six link forces of the particle in column c in the fixed order (its own three,
/// then the reactions of the left, up-left-source and up-right-source links where they
/// exist): a*: its row's link forces, b1*, b2*: the row below's up links, whose sources sit
/// in columns c + dul and c + dur there.
[[gnu::always_inline]] inline void reaction_sum(const double* __restrict a0x, const double* __restrict a0y,
                                                const double* __restrict a1x, const double* __restrict a1y,
                                                const double* __restrict a2x, const double* __restrict a2y,
                                                const double* __restrict b1x, const double* __restrict b1y,
                                                const double* __restrict b2x, const double* __restrict b2y,
                                                std::int64_t c, bool left, bool ul, std::int64_t dul, bool ur,
                                                std::int64_t dur, double& fx, double& fy) {
    fx = a0x[c] + a1x[c] + a2x[c];
    fy = a0y[c] + a1y[c] + a2y[c];
    if (left) {
        fx -= a0x[c - 1];
        fy -= a0y[c - 1];
    }
    if (ul) {
        fx -= b1x[c + dul];
        fy -= b1y[c + dul];
    }
    if (ur) {
        fx -= b2x[c + dur];
        fy -= b2y[c + dur];
    }
}

template <class L>
[[gnu::flatten]] void stencil_sum(const StencilView& v, const L& /*law*/, std::int64_t r, const StencilRow& row,
                                  const StencilRow& below_row) {
    const std::int64_t nx = v.nx, i0 = r * nx;
    double* __restrict fxs = v.fx + i0;
    double* __restrict fys = v.fy + i0;
    const double* __restrict a0x = row.x[0];
    const double* __restrict a0y = row.y[0];
    const double* __restrict a1x = row.x[1];
    const double* __restrict a1y = row.y[1];
    const double* __restrict a2x = row.x[2];
    const double* __restrict a2y = row.y[2];
    const double* __restrict b1x = below_row.x[1];
    const double* __restrict b1y = below_row.y[1];
    const double* __restrict b2x = below_row.x[2];
    const double* __restrict b2y = below_row.y[2];
    // sources in the row below (parity of r − 1): up-left from column c + dul, up-right from
    // c + dur; up-left exists for c + 1 < nx (below even) or always (odd), up-right for c ≥ 0
    // (below even) or c ≥ 1 (odd); the left neighbour for c ≥ 1
    const bool below = r > 0, below_even = (r - 1) % 2 == 0;
    const std::int64_t dul = below_even ? 1 : 0, dur = below_even ? 0 : -1;
    auto edge = [&](std::int64_t c) {
        const bool ul = below && (below_even ? c + 1 < nx : true);
        const bool ur = below && (below_even ? true : c >= 1);
        reaction_sum(a0x, a0y, a1x, a1y, a2x, a2y, b1x, b1y, b2x, b2y, c, c > 0, ul, dul, ur, dur, fxs[c], fys[c]);
    };
    edge(0);
    if (below) {
#pragma omp simd
        for (std::int64_t c = 1; c < nx - 1; ++c)
            reaction_sum(a0x, a0y, a1x, a1y, a2x, a2y, b1x, b1y, b2x, b2y, c, true, true, dul, true, dur, fxs[c],
                         fys[c]);
    } else {
#pragma omp simd
        for (std::int64_t c = 1; c < nx - 1; ++c)
            reaction_sum(a0x, a0y, a1x, a1y, a2x, a2y, b1x, b1y, b2x, b2y, c, true, false, dul, false, dur, fxs[c],
                         fys[c]);
    }
    if (nx > 1) edge(nx - 1);
}

template <class L, class Image>
[[gnu::always_inline]] inline void ell_chunks(const EllView& v, const L& law, const Image& image, std::size_t c_begin,
                                              std::size_t c_end, std::uint8_t* over_chunks) {
    const std::size_t n = v.n, w = v.width;
    const double* __restrict xs = v.x;
    const double* __restrict ys = v.y;
    double* __restrict fxs = v.fx;
    double* __restrict fys = v.fy;
    const std::int32_t* __restrict ej = v.j;
    const double* __restrict er0 = v.r0;
    const double* __restrict eir0 = v.inv_r0;
    const double* __restrict ek = v.k;
    const double* __restrict ef = v.factor;
    for (std::size_t c = c_begin; c < c_end; ++c) {
        const std::size_t i0 = c * kEllChunk;
        const std::size_t m = n - i0 < kEllChunk ? n - i0 : kEllChunk;
        alignas(64) double fx[kEllChunk] = {}, fy[kEllChunk] = {};
        double over = 0.0;
        alignas(64) double len[kEllChunk];
        for (std::size_t s = 0; s < w; ++s) {
            const std::size_t base = (c * w + s) * kEllChunk;
            // the slot's lengths first, and whether any link is compressed (as in stencil_links)
            double compressed = 0.0;
#pragma omp simd reduction(+ : compressed)
            for (std::size_t q = 0; q < m; ++q) {
                const std::int32_t j = ej[base + q];
                const double dx = image(xs[j] - xs[i0 + q]), dy = ys[j] - ys[i0 + q];
                const double r = std::sqrt(dx * dx + dy * dy);
                len[q] = r;
                compressed += r < er0[base + q] ? 1.0 : 0.0;
            }
            auto links = [&]<bool kMayCompress>() {
#pragma omp simd reduction(+ : over)
                for (std::size_t q = 0; q < m; ++q) {
                    const std::int32_t j = ej[base + q];
                    const double dx = image(xs[j] - xs[i0 + q]), dy = ys[j] - ys[i0 + q];
                    const double r = len[q];
                    const double r0 = er0[base + q], ks = ek[base + q];
                    const double k = std::abs(ks);
                    const bool intact = ks > 0.0;  // the layout's sign: +k intact, −k broken, 0 padding
                    const double f = kMayCompress ? law.pair_force(r, r0, eir0[base + q], k, ef[base + q], intact)
                                                  : law.stretched_pair_force(r, r0, k, intact);
                    const double fr = f / (r > kTinyDistance ? r : kTinyDistance);
                    fx[q] -= fr * dx;
                    fy[q] -= fr * dy;
                    over += (intact && law.ruptures(r, r0)) ? 1.0 : 0.0;
                }
            };
            if (compressed > 0.0) links.template operator()<true>();
            else links.template operator()<false>();
        }
        over_chunks[c] = over > 0.0 ? 1 : 0;
        for (std::size_t q = 0; q < m; ++q) {
            fxs[i0 + q] = fx[q];
            fys[i0 + q] = fy[q];
        }
    }
}

template <class L>
[[gnu::flatten]] void ell(const EllView& v, const L& law_in, std::size_t c_begin, std::size_t c_end,
                          std::uint8_t* over_chunks) {
    const L law = law_in;
    if (v.period > 0.0) ell_chunks(v, law, MinImage{v.period, v.inv_period}, c_begin, c_end, over_chunks);  // PB3
    else ell_chunks(v, law, NoImage{}, c_begin, c_end, over_chunks);
}

/// The first of the ascending particle indices owners[0, n) that is ≥ i (n if none).
[[gnu::always_inline]] inline std::size_t first_at_or_after(const std::int32_t* owners, std::size_t n, std::size_t i) {
    std::size_t lo = 0, hi = n;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (static_cast<std::size_t>(owners[mid]) < i) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

/// Contact forces (Fig. 2.6) on the particles [i0, i1) that have any: first each one's side
/// list of contact_only pairs (contact distance and stiffness per pair), then, in a second
/// sweep, its cell-list candidates, which repel below the contact distance rc with stiffness
/// kc.  Per particle that is the order side list, candidates, after its link sum; the sweeps
/// visit only the particles listed as owning a pair.
/// For each particle i of owners[0, n) in [i0, i1): f_i −= Σ over its slots [start[i],
/// start[i + 1]) of the pair force fr·(dx, dy) that pair(sl, dx, dy, fr) gives (false: none).
template <class Image, class Pair>
[[gnu::always_inline]] inline void add_pair_forces(const ContactView& v, const Image& image, const std::int32_t* owners,
                                                   std::size_t n, const std::int64_t* start, const std::int32_t* js,
                                                   std::size_t i0, std::size_t i1, const Pair& pair) {
    const double* __restrict xs = v.x;
    const double* __restrict ys = v.y;
    const std::size_t end = first_at_or_after(owners, n, i1);
    for (std::size_t p = first_at_or_after(owners, n, i0); p < end; ++p) {
        const auto i = static_cast<std::size_t>(owners[p]);
        const double xi = xs[i], yi = ys[i];
        double fxi = v.fx[i], fyi = v.fy[i];
        for (std::int64_t sl = start[i]; sl < start[i + 1]; ++sl) {
            const std::int32_t j = js[sl];
            const double dx = image(xs[j] - xi), dy = ys[j] - yi;
            double fr = 0.0;
            if (!pair(sl, dx, dy, fr)) continue;
            fxi -= fr * dx;
            fyi -= fr * dy;
        }
        v.fx[i] = fxi;
        v.fy[i] = fyi;
    }
}

/// Contact forces (Fig. 2.6) on the particles [i0, i1) that have any: first each one's side
/// list of contact_only pairs (contact distance and stiffness per pair), then, in a second
/// sweep, its cell-list candidates, which repel below the contact distance rc with stiffness
/// kc.  Per particle that is the order side list, candidates, after its link sum; the sweeps
/// visit only the particles listed as owning a pair.
template <class L, class Image>
[[gnu::always_inline]] inline void contact_range(const ContactView& v, const L& law, const Image& image, std::size_t i0,
                                                 std::size_t i1) {
    add_pair_forces(v, image, v.extra_owners, v.n_extra_owners, v.extra_start, v.extra_j, i0, i1,
                    [&](std::int64_t sl, double dx, double dy, double& fr) {
                        const double r = std::sqrt(dx * dx + dy * dy);
                        fr = law.contact_force(r, v.extra_r0[sl], v.extra_k[sl]) / r;
                        return true;
                    });
    const double rc = v.contact_distance, rc2 = rc * rc, kc = v.contact_k;
    add_pair_forces(v, image, v.contact_owners, v.n_contact_owners, v.contact_start, v.contact_j, i0, i1,
                    [&](std::int64_t, double dx, double dy, double& fr) {
                        const double r2 = dx * dx + dy * dy;
                        if (r2 >= rc2) return false;
                        const double r = std::sqrt(r2);
                        fr = law.contact_force(r, rc, kc) / r;
                        return true;
                    });
}

template <class L>
[[gnu::flatten]] void contacts(const ContactView& v, const L& law_in, std::size_t i0, std::size_t i1) {
    const L law = law_in;
    if (v.period > 0.0) contact_range(v, law, MinImage{v.period, v.inv_period}, i0, i1);  // PB3
    else contact_range(v, law, NoImage{}, i0, i1);
}

template <class... L>
KernelTable make_table(std::variant<L...>*) {
    return KernelTable{Kernels<L>{&stencil_links<L>, &stencil_sum<L>, &ell<L>, &contacts<L>}...};
}

}  // namespace
}  // namespace brittle::lattice::kernels::BRITTLE_KERNEL_PATH

namespace brittle::lattice::kernels {
KernelTable BRITTLE_KERNEL_CAT(table_, BRITTLE_KERNEL_PATH)() {
    return BRITTLE_KERNEL_PATH::make_table(static_cast<AnyLinkLaw*>(nullptr));
}
}  // namespace brittle::lattice::kernels
