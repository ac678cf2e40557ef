// Contact candidates of the lattice by a cell list (free or periodic in x).
#include "ContactList.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <omp.h>

#include "LatticeGeometry.hpp"
#include "LinkForce.hpp"
#include "ThreadBlocks.hpp"

namespace brittle::lattice {

ContactList::ContactList(std::size_t n, bool on, double skin, double period_x)
    : on_(on), skin_(skin), period_x_(period_x), inv_period_x_(period_x > 0.0 ? 1.0 / period_x : 0.0), start_(n + 1, 0) {}

void ContactList::rebuild(const ParticleState& s, const LinkForce& links, int threads) {
    const std::size_t n = s.size();
    const std::vector<double>& x = s.x;
    const std::vector<double>& y = s.y;
    const std::vector<std::uint8_t>& removed = s.removed;
    const std::vector<std::int64_t>& slot_start = links.slot_start();
    const std::vector<std::int32_t>& slot_j = links.slot_j();
    travel_ = 0.0;
    ++rebuilds_;
    const double cut = kContactDistance + skin_;
    // the bounding box, per thread's block and then over the blocks (a minimum and a maximum:
    // the same in any order)
    const int nt = threads;
    struct Box {
        double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
    };
    std::vector<Box> boxes(static_cast<std::size_t>(nt));
#pragma omp parallel for num_threads(nt) if (nt > 1) schedule(static)
    for (int t = 0; t < nt; ++t) {
        Box b;
        const auto [i0, i1] = block_of(n, t, nt);
        for (std::size_t i = i0; i < i1; ++i) {
            if (removed[i]) continue;
            b.xmin = std::min(b.xmin, x[i]);
            b.xmax = std::max(b.xmax, x[i]);
            b.ymin = std::min(b.ymin, y[i]);
            b.ymax = std::max(b.ymax, y[i]);
        }
        boxes[static_cast<std::size_t>(t)] = b;
    }
    double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
    for (const Box& b : boxes) {
        xmin = std::min(xmin, b.xmin);
        xmax = std::max(xmax, b.xmax);
        ymin = std::min(ymin, b.ymin);
        ymax = std::max(ymax, b.ymax);
    }
    if (!(xmax >= xmin) || !std::isfinite(xmax - xmin) || !std::isfinite(ymax - ymin)) {
        start_.assign(n + 1, 0);
        j_.clear();
        owners_.clear();
        return;
    }
    // periodic (PB3): cells tile one period [0, L) and x is wrapped into it for binning only
    const bool periodic = period_x_ > 0.0;
    const long cx = periodic ? static_cast<long>(period_x_ / cut) : std::max(1L, static_cast<long>((xmax - xmin) / cut));
    const long cy = std::max(1L, static_cast<long>((ymax - ymin) / cut));
    const double sx = periodic ? cx * inv_period_x_ : cx / (xmax - xmin + 1e-12), sy = cy / (ymax - ymin + 1e-12);
    std::vector<std::int32_t> cell_a(n, 0), cell_b(n, 0);  // a live particle's cell column and row
    std::vector<std::int64_t> cstart(static_cast<std::size_t>(cx * cy) + 1, 0);
#pragma omp parallel for num_threads(nt) if (nt > 1) schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
        if (removed[i]) continue;
        const long a = periodic ? ((static_cast<long>(std::floor(x[i] * sx)) % cx) + cx) % cx
                                : std::min(cx - 1, static_cast<long>((x[i] - xmin) * sx));
        const long b = std::min(cy - 1, static_cast<long>((y[i] - ymin) * sy));
        cell_a[i] = static_cast<std::int32_t>(a);
        cell_b[i] = static_cast<std::int32_t>(b);
    }
    auto cell = [&](std::size_t i) { return static_cast<std::size_t>(cell_b[i]) * static_cast<std::size_t>(cx) + static_cast<std::size_t>(cell_a[i]); };
    for (std::size_t i = 0; i < n; ++i)
        if (!removed[i]) ++cstart[cell(i) + 1];
    for (std::size_t c = 0; c + 1 < cstart.size(); ++c) cstart[c + 1] += cstart[c];
    std::vector<std::int32_t> members(static_cast<std::size_t>(cstart.back()));
    {
        std::vector<std::int64_t> fill(cstart.begin(), cstart.end() - 1);
        for (std::size_t i = 0; i < n; ++i)
            if (!removed[i]) members[fill[cell(i)]++] = static_cast<std::int32_t>(i);
    }
    const double cut2 = cut * cut;
    // one scan: each thread collects the candidates of its contiguous block of particles
    // (static schedule), then the blocks are concatenated in particle order — the list is
    // the same for any thread count.  Linked partners are excluded through a stamp array.
    // A thread grows its own vectors and hands them over at the end: vectors side by side
    // in one array would share a cache line, which every push_back would then pull over.
    // Per particle, the neighbour cells of one cell row are one run of `members` (two where
    // the period wraps), scanned in the order of the cells; each member is written to the
    // list and kept when it qualifies, without a branch on the test (which would mispredict).
    std::vector<std::vector<std::int32_t>> part_j(static_cast<std::size_t>(nt));
    std::vector<std::vector<std::int64_t>> part_count(static_cast<std::size_t>(nt));
    std::vector<std::size_t> part_lo(static_cast<std::size_t>(nt), n);
    auto scan = [&]<bool kPeriodic>() {
#pragma omp parallel num_threads(nt) if (nt > 1)
        {
            const int t = omp_get_thread_num();
            std::vector<std::int32_t> pj;
            std::vector<std::int64_t> pc;
            pc.reserve(n / static_cast<std::size_t>(omp_get_num_threads()) + 1);
            std::vector<std::int32_t> stamp(n, -1);
            std::size_t kept = 0;  // pj's entries in use (pj.size() is its room)
            std::size_t lo = n;
            auto run = [&](std::size_t i, std::int64_t m0, std::int64_t m1) {
                if (kept + static_cast<std::size_t>(m1 - m0) > pj.size())
                    pj.resize(std::max(2 * pj.size(), kept + static_cast<std::size_t>(m1 - m0)));
                const auto me = static_cast<std::int32_t>(i);
                const double xi = x[i], yi = y[i];
                std::int32_t* out = pj.data();
                for (std::int64_t m = m0; m < m1; ++m) {
                    const std::int32_t j = members[m];
                    const double dx = kPeriodic ? links.image_dx(x[j] - xi) : x[j] - xi, dy = y[j] - yi;
                    out[kept] = j;
                    kept += static_cast<std::size_t>((j != me) & (stamp[j] != me) & !(dx * dx + dy * dy >= cut2));
                }
            };
#pragma omp for schedule(static)
            for (std::size_t i = 0; i < n; ++i) {
                lo = std::min(lo, i);
                const std::size_t before = kept;
                if (!removed[i]) {
                    for (std::int64_t sl = slot_start[i]; sl < slot_start[i + 1]; ++sl) stamp[slot_j[sl]] = static_cast<std::int32_t>(i);
                    const long a = cell_a[i], b = cell_b[i];
                    for (long bb = std::max(0L, b - 1); bb <= std::min(cy - 1, b + 1); ++bb) {
                        const long row = bb * cx;
                        if (!kPeriodic) {
                            const long a_lo = std::max(0L, a - 1), a_hi = std::min(cx - 1, a + 1);
                            run(i, cstart[row + a_lo], cstart[row + a_hi + 1]);
                        } else {
                            // cells a − 1, a, a + 1 modulo cx, in that order: runs split where they wrap
                            long c_begin = -1, c_prev = -2;
                            for (long a_raw = a - 1; a_raw <= a + 1; ++a_raw) {
                                const long aa = (a_raw + cx) % cx;
                                if (aa != c_prev + 1) {
                                    if (c_begin >= 0) run(i, cstart[row + c_begin], cstart[row + c_prev + 1]);
                                    c_begin = aa;
                                }
                                c_prev = aa;
                            }
                            run(i, cstart[row + c_begin], cstart[row + c_prev + 1]);
                        }
                    }
                }
                pc.push_back(static_cast<std::int64_t>(kept - before));
            }
            pj.resize(kept);
            part_lo[static_cast<std::size_t>(t)] = lo;
            part_j[static_cast<std::size_t>(t)] = std::move(pj);
            part_count[static_cast<std::size_t>(t)] = std::move(pc);
        }
    };
    if (periodic) scan.template operator()<true>();
    else scan.template operator()<false>();
    start_.assign(n + 1, 0);
    j_.clear();
    for (int t = 0; t < nt; ++t) {
        const auto ts = static_cast<std::size_t>(t);
        for (std::size_t k = 0; k < part_count[ts].size(); ++k) start_[part_lo[ts] + k + 1] = part_count[ts][k];
        j_.insert(j_.end(), part_j[ts].begin(), part_j[ts].end());
    }
    for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
    index_owners();
}

std::size_t ContactList::active(const ParticleState& s, const LinkForce& links) const {
    std::size_t c = 0;
    for (std::size_t i = 0; i + 1 < start_.size(); ++i)
        for (std::int64_t q = start_[i]; q < start_[i + 1]; ++q) {
            const std::int32_t j = j_[q];
            const double dx = links.image_dx(s.x[j] - s.x[i]), dy = s.y[j] - s.y[i];
            if (dx * dx + dy * dy < kContactDistance * kContactDistance) ++c;
        }
    return c / 2;
}

void ContactList::index_owners() {
    owners_.clear();
    for (std::size_t i = 0; i + 1 < start_.size(); ++i)
        if (start_[i + 1] > start_[i]) owners_.push_back(static_cast<std::int32_t>(i));
}

}  // namespace brittle::lattice
