// md pair term: Verlet list over a cell list, and the half-list force loop.
#include "brittle/lattice/md/PairTerm.hpp"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <immintrin.h>
#endif
#include <limits>
#include <string>
#include <type_traits>
#include <unordered_map>

#include "brittle/common/Error.hpp"

namespace brittle::lattice::md {

// ---- Verlet list -------------------------------------------------------------------------
VerletList::VerletList(double cutoff, double skin) : rc_(cutoff), skin_(skin) {
    if (!(cutoff > 0.0) || !(skin >= 0.0)) throw Error("md: Verlet list needs cutoff > 0 and skin >= 0");
}

void VerletList::shift(const Box& b, std::uint8_t code, double& sx, double& sy) {
    const int na = code / 3 - 1, nb = code % 3 - 1;
    sx = na * b.ax + nb * b.bx;
    sy = na * b.ay + nb * b.by;
}

void VerletList::ghost_positions(const std::vector<double>& x, const std::vector<double>& y, const Box& b,
                                 std::vector<double>& gx, std::vector<double>& gy) const {
    const std::size_t ng = ghost_src_.size();
    gx.resize(ng);
    gy.resize(ng);
    for (std::size_t g = 0; g < ng; ++g) {
        const double ma = ghost_ma_[g], mb = ghost_mb_[g];
        gx[g] = x[ghost_src_[g]] + (ma * b.ax + mb * b.bx);
        gy[g] = y[ghost_src_[g]] + (ma * b.ay + mb * b.by);
    }
}

bool VerletList::update(const std::vector<double>& x, const std::vector<double>& y, const Box& b,
                        std::vector<double>& gx, std::vector<double>& gy) {
    // the largest displacement since the build (one read-only pass), then the ghosts
    const std::size_t n = x.size();
    bool rebuilt = false;
    if (!built_ || n != x0_.size()) {
        build(x, y, b);
        rebuilt = true;
    } else {
        const double* __restrict xs = x.data();
        const double* __restrict ys = y.data();
        const double* __restrict x0 = x0_.data();
        const double* __restrict y0 = y0_.data();
        double m2 = 0.0;
#pragma omp simd reduction(max : m2)
        for (std::size_t i = 0; i < n; ++i) {
            const double dx = xs[i] - x0[i], dy = ys[i] - y0[i];
            const double d2 = dx * dx + dy * dy;
            m2 = d2 > m2 ? d2 : m2;
        }
        const double da = std::hypot(b.ax - box0_.ax, b.ay - box0_.ay), db = std::hypot(b.bx - box0_.bx, b.by - box0_.by);
        if (!(2.0 * std::sqrt(m2) + da + db <= skin_)) {  // also when a position is not finite
            build(x, y, b);
            rebuilt = true;
        }
    }
    ghost_positions(x, y, b, gx, gy);
    return rebuilt;
}

bool VerletList::needs_rebuild(const std::vector<double>& x, const std::vector<double>& y, const Box& b) const {
    if (!built_ || x.size() != x0_.size()) return true;
    double m2 = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double dx = x[i] - x0_[i], dy = y[i] - y0_[i];
        m2 = std::max(m2, dx * dx + dy * dy);
    }
    const double da = std::hypot(b.ax - box0_.ax, b.ay - box0_.ay), db = std::hypot(b.bx - box0_.bx, b.by - box0_.by);
    return !(2.0 * std::sqrt(m2) + da + db <= skin_);
}

void VerletList::build(const std::vector<double>& x, const std::vector<double>& y, const Box& b) {
    const std::size_t n = x.size();
    const double cut = rc_ + skin_, cut2 = cut * cut;
    if (!(std::abs(b.area()) > 0.0)) throw Error("md: degenerate cell (zero area)");
    if (b.periodic_a && !(b.width_a() > 2.0 * cut))
        throw Error("md: periodic cell width along a " + std::to_string(b.width_a()) + " must exceed 2 (r_c + skin) = " + std::to_string(2 * cut));
    if (b.periodic_b && !(b.width_b() > 2.0 * cut))
        throw Error("md: periodic cell width along b " + std::to_string(b.width_b()) + " must exceed 2 (r_c + skin) = " + std::to_string(2 * cut));
    ++rebuilds_;
    built_ = true;
    n_ = n;
    x0_ = x;
    y0_ = y;
    box0_ = b;
    std::vector<std::int32_t> ka(n, 0), kb(n, 0);  // wrap counts: atom i sits in the cell at s − (ka, kb)
    std::vector<double> sa(n), sb(n);
    double amin = std::numeric_limits<double>::infinity(), amax = -amin, bmin = amin, bmax = -amin;
    for (std::size_t i = 0; i < n; ++i) {
        b.to_fractional(x[i], y[i], sa[i], sb[i]);
        if (!std::isfinite(sa[i]) || !std::isfinite(sb[i])) throw Error("md: non-finite position of atom " + std::to_string(i));
        if (b.periodic_a) {
            const double f = std::floor(sa[i]);
            ka[i] = static_cast<std::int32_t>(f);
            sa[i] -= f;
        }
        if (b.periodic_b) {
            const double f = std::floor(sb[i]);
            kb[i] = static_cast<std::int32_t>(f);
            sb[i] -= f;
        }
        amin = std::min(amin, sa[i]);
        amax = std::max(amax, sa[i]);
        bmin = std::min(bmin, sb[i]);
        bmax = std::max(bmax, sb[i]);
    }
    // cells in fractional coordinates, each at least `cut` wide (perpendicular width)
    auto cells = [&](bool periodic, double lo, double hi, double width, double& origin, double& span) {
        if (periodic) {
            origin = 0.0;
            span = 1.0;
        } else {
            origin = lo;
            span = std::max(hi - lo, 1e-12);
        }
        return std::max(1L, static_cast<long>(span * width / cut));
    };
    double oa = 0.0, spa = 1.0, ob = 0.0, spb = 1.0;
    const long na = n ? cells(b.periodic_a, amin, amax, b.width_a(), oa, spa) : 1;
    const long nb = n ? cells(b.periodic_b, bmin, bmax, b.width_b(), ob, spb) : 1;
    std::vector<std::int32_t> cell(n);
    std::vector<std::int64_t> cst(static_cast<std::size_t>(na * nb) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        const long ca = std::clamp(static_cast<long>((sa[i] - oa) / spa * na), 0L, na - 1);
        const long cb = std::clamp(static_cast<long>((sb[i] - ob) / spb * nb), 0L, nb - 1);
        cell[i] = static_cast<std::int32_t>(cb * na + ca);
        ++cst[cell[i] + 1];
    }
    for (std::size_t c = 0; c + 1 < cst.size(); ++c) cst[c + 1] += cst[c];
    std::vector<std::int32_t> members(n);
    {
        std::vector<std::int64_t> fill(cst.begin(), cst.end() - 1);
        for (std::size_t i = 0; i < n; ++i) members[fill[cell[i]]++] = static_cast<std::int32_t>(i);
    }
    std::vector<double> xw(n), yw(n);  // wrapped positions, for the search only
    for (std::size_t i = 0; i < n; ++i) {
        xw[i] = x[i] - (ka[i] * b.ax + kb[i] * b.bx);
        yw[i] = y[i] - (ka[i] * b.ay + kb[i] * b.by);
    }
    // half list per atom (partners j > i), atoms first, ghosts after.  In unwrapped coordinates
    // the separation is x_j − x_i + h m with m = n + k_i − k_j (n: the edge crossed in the
    // search): m = 0 → the atom itself, else a ghost (j, m)
    ghost_src_.clear();
    ghost_ma_.clear();
    ghost_mb_.clear();
    std::unordered_map<std::uint64_t, std::int32_t> ghost_of;  // (atom, m) → ghost index
    hs_.assign(n + 1, 0);
    hm_.assign(n, 0);
    hj_.clear();
    std::vector<std::int32_t> inner, outer;
    const std::int32_t ni = static_cast<std::int32_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
        inner.clear();
        outer.clear();
        const long ca = cell[i] % na, cb = cell[i] / na;
        for (long db = -1; db <= 1; ++db) {
            long cbb = cb + db, ib = 0;
            if (cbb < 0 || cbb >= nb) {
                if (!b.periodic_b) continue;
                ib = cbb < 0 ? -1 : 1;
                cbb -= ib * nb;
            }
            for (long da = -1; da <= 1; ++da) {
                long caa = ca + da, ia = 0;
                if (caa < 0 || caa >= na) {
                    if (!b.periodic_a) continue;
                    ia = caa < 0 ? -1 : 1;
                    caa -= ia * na;
                }
                const std::uint8_t code = static_cast<std::uint8_t>((ia + 1) * 3 + (ib + 1));
                double sx, sy;
                shift(b, code, sx, sy);
                const long c = cbb * na + caa;
                for (std::int64_t m = cst[c]; m < cst[c + 1]; ++m) {
                    const std::int32_t j = members[m];
                    if (static_cast<std::size_t>(j) <= i) continue;
                    const double dx = xw[j] + sx - xw[i], dy = yw[j] + sy - yw[i];
                    if (dx * dx + dy * dy >= cut2) continue;
                    const std::int32_t ma = static_cast<std::int32_t>(ia) + ka[i] - ka[j];
                    const std::int32_t mb = static_cast<std::int32_t>(ib) + kb[i] - kb[j];
                    if (ma == 0 && mb == 0) {
                        inner.push_back(j);
                        continue;
                    }
                    const std::uint64_t key = (static_cast<std::uint64_t>(static_cast<std::uint32_t>(j)) << 32) |
                                              (static_cast<std::uint64_t>(static_cast<std::uint16_t>(ma)) << 16) |
                                              static_cast<std::uint64_t>(static_cast<std::uint16_t>(mb));
                    auto [it, fresh] = ghost_of.try_emplace(key, static_cast<std::int32_t>(ghost_src_.size()));
                    if (fresh) {
                        ghost_src_.push_back(j);
                        ghost_ma_.push_back(ma);
                        ghost_mb_.push_back(mb);
                    }
                    outer.push_back(ni + it->second);
                }
            }
        }
        std::sort(inner.begin(), inner.end());
        std::sort(outer.begin(), outer.end());
        hj_.insert(hj_.end(), inner.begin(), inner.end());
        hm_[i] = static_cast<std::int64_t>(hj_.size());
        hj_.insert(hj_.end(), outer.begin(), outer.end());
        hs_[i + 1] = static_cast<std::int64_t>(hj_.size());
    }
}

// ---- the force loop ------------------------------------------------------------------------
namespace {

/// Lanes of the LJ force loop: four doubles (one AVX register), two without AVX (an SSE2
/// register: a wider GCC vector would change the call ABI there).  Measured on the in.lj2d
/// crystal with AVX-512 (bench/md_throughput, 2026-12-13, whole step, per CPU-s):
/// 2 lanes 3.6e7, 4 lanes 4.1e7, 8 lanes 3.3e7 atom-steps/s, the scalar loop 3.25e7.
#ifdef __AVX__
constexpr int kLanes = 4;
#else
constexpr int kLanes = 2;
#endif
typedef double Lanes __attribute__((vector_size(8 * kLanes)));  // GCC vector extension
typedef std::int64_t LaneBits __attribute__((vector_size(8 * kLanes)));

/// √ and |·| per lane (the correctly rounded vector square root; |x| clears the sign bit, as std::abs).
[[gnu::always_inline]] inline Lanes lanes_sqrt(Lanes v) {
#if defined(__AVX__)
    return _mm256_sqrt_pd(v);
#elif defined(__SSE2__)
    return _mm_sqrt_pd(v);
#else  // not x86: lane by lane (std::sqrt is correctly rounded too: the same values)
    for (int l = 0; l < kLanes; ++l) v[l] = std::sqrt(v[l]);
    return v;
#endif
}
[[gnu::always_inline]] inline Lanes lanes_abs(Lanes v) {
    return reinterpret_cast<Lanes>(reinterpret_cast<LaneBits>(v) & std::numeric_limits<std::int64_t>::max());
}

/// VerletList::for_each_pair for the diagnostics of LJ, the atom partners kLanes at a time:
/// lane(i, j[kLanes], dx, dy, r2) gets each group (lanes beyond r_c included: it masks them
/// by r2 < rc2, as for_each_pair skips them), scalar(i, j, dx, dy, r) the rest in list order.
template <class Lane, class Scalar>
void for_each_pair_lanes(const VerletList& L, const double* __restrict x, const double* __restrict y,
                         const double* __restrict gx, const double* __restrict gy, double rc, Lane&& lane,
                         Scalar&& scalar) {
    const double rc2 = rc * rc;
    const std::size_t n = L.atoms();
    const std::int64_t* hs = L.start().data();
    const std::int64_t* hm = L.mid().data();
    const std::int32_t* hj = L.partners().data();
    const std::int32_t* gs = L.ghost_source().data();
    for (std::size_t i = 0; i < n; ++i) {
        const double xi = x[i], yi = y[i];
        std::int64_t k = hs[i];
        for (; k + kLanes <= hm[i]; k += kLanes) {
            Lanes xj, yj;
            for (int l = 0; l < kLanes; ++l) {
                xj[l] = x[hj[k + l]];
                yj[l] = y[hj[k + l]];
            }
            const Lanes dx = xj - xi, dy = yj - yi;
            lane(static_cast<std::int32_t>(i), hj + k, dx, dy, dx * dx + dy * dy);
        }
        for (; k < hs[i + 1]; ++k) {  // as VerletList::for_each_pair
            const std::size_t e = static_cast<std::size_t>(hj[k]);
            const std::size_t j = e < n ? e : static_cast<std::size_t>(gs[e - n]);
            const double xe = e < n ? x[e] : gx[e - n], ye = e < n ? y[e] : gy[e - n];
            const double dx = xe - xi, dy = ye - yi;
            const double r2 = dx * dx + dy * dy;
            if (r2 < rc2) scalar(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), dx, dy, std::sqrt(r2));
        }
    }
}

/// One pair of the half-list loop: the pair's force f/r · d goes to the sum of atom i
/// (ax, ay) and, as the reaction, to atom j.  Inlined into each loop of pair_forces.
[[gnu::always_inline]] inline void add_pair(double fr, double dx, double dy, double& ax, double& ay,
                                            double* __restrict fx, double* __restrict fy, std::int32_t j) {
    ax -= fr * dx;
    ay -= fr * dy;
    fx[j] += fr * dx;
    fy[j] += fr * dy;
}

/// Half-list forces of one potential (branch-free: the cutoff is a select).  For LJ the
/// partners that are atoms go kLanes at a time: separations and f/r in vector lanes (the
/// division too), then the sums and reactions lane by lane in list order — the same
/// operations in the same order as the scalar loop, so the forces are bit-identical to it.
/// The rest of the partners (fewer than kLanes, and the ghosts) and the other potentials
/// (an exp per pair: no vector form here) take the scalar loop.
template <class P>
void pair_forces(const P& pot_in, double rc2, const VerletList& L, const double* __restrict xw,
                 const double* __restrict yw, const double* __restrict gx, const double* __restrict gy,
                 double* __restrict fx, double* __restrict fy, std::size_t n) {
    const P pot = pot_in;  // a local copy: no aliasing with the force arrays
    const std::int64_t* __restrict hs = L.start().data();
    const std::int64_t* __restrict hm = L.mid().data();
    const std::int32_t* __restrict hj = L.partners().data();
    const std::int32_t* __restrict gs = L.ghost_source().data();
    const std::int32_t ni = static_cast<std::int32_t>(n);
    for (std::size_t i = 0; i < n; ++i) {
        const double xi = xw[i], yi = yw[i];
        double ax = 0.0, ay = 0.0;
        const std::int64_t k1 = hm[i], k2 = hs[i + 1];
        std::int64_t k = hs[i];
        if constexpr (std::is_same_v<P, LennardJones>) {
            for (; k + kLanes <= k1; k += kLanes) {
                Lanes xj, yj;
                for (int l = 0; l < kLanes; ++l) {
                    xj[l] = xw[hj[k + l]];
                    yj[l] = yw[hj[k + l]];
                }
                const Lanes dx = xj - xi, dy = yj - yi;
                const Lanes r2 = dx * dx + dy * dy;
                const Lanes f = pot.force_over_r(r2);
                const Lanes fr = r2 < rc2 ? f : 0.0;
                for (int l = 0; l < kLanes; ++l) add_pair(fr[l], dx[l], dy[l], ax, ay, fx, fy, hj[k + l]);
            }
        }
        for (; k < k1; ++k) {
            const std::int32_t j = hj[k];
            const double dx = xw[j] - xi, dy = yw[j] - yi;
            const double r2 = dx * dx + dy * dy;
            const double f = pot.force_over_r(r2);
            add_pair(r2 < rc2 ? f : 0.0, dx, dy, ax, ay, fx, fy, j);
        }
        for (; k < k2; ++k) {
            const std::int32_t g = hj[k] - ni;
            const double dx = gx[g] - xi, dy = gy[g] - yi;
            const double r2 = dx * dx + dy * dy;
            const double f = pot.force_over_r(r2);
            add_pair(r2 < rc2 ? f : 0.0, dx, dy, ax, ay, fx, fy, gs[g]);
        }
        fx[i] += ax;
        fy[i] += ay;
    }
}

}  // namespace

PairTerm::PairTerm(PairPotential pot, double cutoff, const Box& box, double skin)
    : pot_(pot), rc_(cutoff), box_(box), list_(cutoff, skin) {}

void PairTerm::refresh(const Engine& e) const {
    if (list_.needs_rebuild(e.x(), e.y(), box_)) list_.build(e.x(), e.y(), box_);
}

void PairTerm::add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) {
    list_.update(e.x(), e.y(), box_, gx_, gy_);
    const double rc2 = rc_ * rc_;
    std::visit([&](const auto& p) {
        pair_forces(p, rc2, list_, e.x().data(), e.y().data(), gx_.data(), gy_.data(), fx.data(), fy.data(), e.size());
    }, pot_);
}

double PairTerm::energy(const Engine& e) const {
    refresh(e);
    std::vector<double> gx, gy;
    list_.ghost_positions(e.x(), e.y(), box_, gx, gy);
    double v = 0.0;
    std::visit([&](const auto& p) {
        const Shifted s(p, rc_);
        auto pair = [&](std::int32_t, std::int32_t, double, double, double r) { v += s.energy(r); };
        if constexpr (std::is_same_v<std::decay_t<decltype(p)>, LennardJones>) {
            const double rc2 = rc_ * rc_;
            for_each_pair_lanes(list_, e.x().data(), e.y().data(), gx.data(), gy.data(), rc_,
                                [&](std::int32_t, const std::int32_t*, Lanes, Lanes, Lanes r2) {
                                    const Lanes ev = s.energy(lanes_sqrt(r2));
                                    const Lanes in = r2 < rc2 ? ev : 0.0;  // + 0 beyond r_c: the sum unchanged
                                    for (int l = 0; l < kLanes; ++l) v += in[l];
                                }, pair);
        } else {
            list_.for_each_pair(e.x(), e.y(), gx, gy, rc_, pair);
        }
    }, pot_);
    return v;
}

void PairTerm::visit_pairs(const Engine& e, const std::function<void(const PairView&)>& visit) const {
    refresh(e);
    std::vector<double> gx, gy;
    list_.ghost_positions(e.x(), e.y(), box_, gx, gy);
    std::visit([&](const auto& p) {
        const Shifted s(p, rc_);
        list_.for_each_pair(e.x(), e.y(), gx, gy, rc_, [&](std::int32_t i, std::int32_t j, double dx, double dy, double r) {
            PairView pv{i, j, -1, LinkState::contact_only, r, rc_, 0.0, s.force(r), s.tangent(r), s.energy(r), dx, dy};
            visit(pv);
        });
    }, pot_);
}

void PairTerm::add_frequency_rows(const Engine& e, std::vector<double>& row) const {
    refresh(e);
    std::vector<double> gx, gy;
    list_.ghost_positions(e.x(), e.y(), box_, gx, gy);
    std::visit([&](const auto& p) {
        const Shifted s(p, rc_);
        auto pair = [&](std::int32_t i, std::int32_t j, double, double, double r) {
            const double v = std::abs(s.tangent(r)) + std::abs(s.force(r)) / r;
            row[i] += v;
            row[j] += v;
        };
        if constexpr (std::is_same_v<std::decay_t<decltype(p)>, LennardJones>) {
            const double rc2 = rc_ * rc_;
            for_each_pair_lanes(list_, e.x().data(), e.y().data(), gx.data(), gy.data(), rc_,
                                [&](std::int32_t i, const std::int32_t* j, Lanes, Lanes, Lanes r2) {
                                    const Lanes r = lanes_sqrt(r2);
                                    const Lanes v = lanes_abs(s.tangent(r)) + lanes_abs(s.force(r)) / r;
                                    const Lanes in = r2 < rc2 ? v : 0.0;  // + 0 beyond r_c: the rows unchanged
                                    for (int l = 0; l < kLanes; ++l) {
                                        row[i] += in[l];
                                        row[j[l]] += in[l];
                                    }
                                }, pair);
        } else {
            list_.for_each_pair(e.x(), e.y(), gx, gy, rc_, pair);
        }
    }, pot_);
}

std::array<double, 3> PairTerm::virial(const Engine& e) const {
    refresh(e);
    std::vector<double> gx, gy;
    list_.ghost_positions(e.x(), e.y(), box_, gx, gy);
    std::array<double, 3> w{0, 0, 0};
    std::visit([&](const auto& p) {
        const Shifted s(p, rc_);
        list_.for_each_pair(e.x(), e.y(), gx, gy, rc_, [&](std::int32_t, std::int32_t, double dx, double dy, double r) {
            const double fr = s.force(r) / r;
            w[0] += fr * dx * dx;
            w[1] += fr * dy * dy;
            w[2] += fr * dx * dy;
        });
    }, pot_);
    return w;
}

std::shared_ptr<PairTerm> attach_pair_term(Engine& e, PairPotential pot, double cutoff, const Box& box, double skin) {
    auto t = std::make_shared<PairTerm>(pot, cutoff, box, skin);
    e.add_force_term(t);
    return t;
}

}  // namespace brittle::lattice::md
