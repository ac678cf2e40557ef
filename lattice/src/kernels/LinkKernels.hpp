#pragma once
// The link force loops as a small table of plain functions per instruction set (private to
// brittle::lattice).  The same source (LinkKernelBodies.hpp) is compiled once per path:
// AVX-512 (x86-64-v4), AVX2 + FMA (x86-64-v3) and the x86-64 baseline (SSE2); LinkForce
// picks one table when it is built (the best the CPU runs, or the one LatticeParams::kernel
// names).  A kernel reads and writes only the arrays of its view: no allocation, no
// OpenMP (the caller splits the rows or chunks over its threads), no call into code
// compiled for another path.  Rows or chunks where a link reached its rupture length are
// flagged; the caller records those links (rare) with ordinary code.
#include <cstdint>
#include <tuple>
#include <variant>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/LinkLaws.hpp"

namespace brittle::lattice::kernels {

/// What the stencil loops read and write: the particles, the per-direction link arrays
/// (d = right, up-left, up-right from the lower end i).
struct StencilView {
    const double* x;
    const double* y;
    double* fx;
    double* fy;
    std::int64_t nx, ny;
    const double* r0[3];  ///< rest length; 0 where there is no link (k = 0)
    const double* inv_r0[3];
    const double* k[3];  ///< +k intact, −k broken, 0 none/removed
    const double* factor[3];  ///< the law's link_factor(r0, |k|)
};

/// One row's link forces on their lower ends, per direction, indexed by column (c < nx):
/// pass 1 writes a row, pass 2 reads it and the row below.  A thread keeps two of them and
/// alternates, so the link forces stay in its cache instead of travelling to memory and back.
struct StencilRow {
    double* x[3];
    double* y[3];
};

/// What the ELL loop reads and writes (chunks of kEllChunk particles, slot-major).
struct EllView {
    const double* x;
    const double* y;
    double* fx;
    double* fy;
    std::size_t n;
    std::size_t width;  ///< slots per particle in the block
    const std::int32_t* j;
    const double* r0;  ///< rest length; 0 in a padding slot (k = 0)
    const double* inv_r0;
    const double* k;  ///< +k intact, −k broken, 0 padding
    const double* factor;  ///< the law's link_factor(r0, |k|)
    double period, inv_period;  ///< lateral period and its inverse (0: not periodic)
};

/// What the contact term reads and adds to (Fig. 2.6): per particle i, its side list of
/// contact_only pairs (never linked but initially close: their own contact distance r0 and
/// stiffness) and its cell-list candidates (never-linked pairs, which repel below the
/// contact distance rc with stiffness kc, the law's compression branch).
struct ContactView {
    const double* x;
    const double* y;
    double* fx;
    double* fy;
    const std::int64_t* extra_start;  ///< side list of particle i: [extra_start[i], extra_start[i + 1])
    const std::int32_t* extra_j;
    const double* extra_r0;
    const double* extra_k;
    const std::int32_t* extra_owners;  ///< the particles with a side-list pair, ascending
    std::size_t n_extra_owners;
    const std::int64_t* contact_start;  ///< candidates of particle i: [contact_start[i], contact_start[i + 1])
    const std::int32_t* contact_j;
    const std::int32_t* contact_owners;  ///< the particles with a candidate, ascending
    std::size_t n_contact_owners;
    double contact_k;         ///< kc: stiffness of a contact between never-linked particles
    double contact_distance;  ///< rc
    double period, inv_period;  ///< lateral period and its inverse (0: not periodic)
};

/// Particles per chunk of the ELL layout (a multiple of every path's vector width).
inline constexpr std::size_t kEllChunk = 64;

/// The force loops of one path for one link law.
template <class L>
struct Kernels {
    /// Pass 1, row r: every link of the row once, from its lower end, its force on that end
    /// into `out`; *over = 1 where an intact link of the row reached its rupture length, else 0.
    void (*stencil_links)(const StencilView&, const L&, std::int64_t r, const StencilRow& out, std::uint8_t* over);
    /// Pass 2, row r: f_i = Σ_d F_d[i] − Σ_d F_d[source of i] (assigned), from pass 1's
    /// `row` r and `below` (row r − 1; not read for r = 0).
    void (*stencil_sum)(const StencilView&, const L&, std::int64_t r, const StencilRow& row, const StencilRow& below);
    /// Chunks [c0, c1) of the ELL block (the minimum image when view.period > 0): f_i = the
    /// sum of i's link slots (assigned); over[c] = 1 where an intact link of chunk c reached
    /// its rupture length.
    void (*ell)(const EllView&, const L&, std::size_t c0, std::size_t c1, std::uint8_t* over);
    /// The contact term, particles [i0, i1): adds to f_i its side-list pairs, then its
    /// candidates (the minimum image when view.period > 0).  Run after the link sums of the
    /// same particles, it gives the summation order links, side list, candidates.
    void (*contacts)(const ContactView&, const L&, std::size_t i0, std::size_t i1);
};

/// One Kernels per alternative of AnyLinkLaw.
template <class V>
struct KernelTableOf;
template <class... L>
struct KernelTableOf<std::variant<L...>> {
    using type = std::tuple<Kernels<L>...>;
};
using KernelTable = KernelTableOf<AnyLinkLaw>::type;

/// The tables of the paths this build has (defined in LinkKernels_<path>.cpp).
KernelTable table_baseline();
#if defined(BRITTLE_KERNELS_X86)
KernelTable table_avx2();
KernelTable table_avx512();
#endif

/// Whether this CPU runs `isa` (KernelIsa::automatic: always).
bool cpu_supports(KernelIsa isa);
/// The path `requested` resolves to on this CPU: automatic → the best one it runs;
/// a named path it does not run → brittle::Error naming the paths it does.
KernelIsa resolve(KernelIsa requested);
/// The table of a resolved path.
KernelTable table(KernelIsa resolved);

}  // namespace brittle::lattice::kernels
