// Triangular lattice construction and quenched disorder (§2.2, Figs. 2.4, 2.5).
#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"
#include "LatticeGeometry.hpp"

namespace brittle::lattice {
namespace {

/// Standard deviation of each node-displacement component as a fraction of the
/// admissible half-range (1 − α_l)/2 (docs/equations/lattice.md "Disorder", D1): 1/3,
/// so the truncation at |δ| ≤ (1 − α_l)/2 sits at 3 sd per component.
constexpr double kDisplacementSdFraction = 1.0 / 3.0;
/// D1c (`node_normal_wide`): s = (√2/3)(1 − α)/2, so that the link-length sd is (1 − α)/3
/// before truncation (the range [α, 2 − α] λ̄ as ±3 sd; docs/equations/lattice.md).
const double kWideDisplacementSdFraction = std::sqrt(2.0) / 3.0;
/// Entity offset separating link streams from node streams in RandomStream.
constexpr std::uint64_t kLinkStreamOffset = std::uint64_t{1} << 31;
/// Maximum passes that redraw nodes of inverted triangles before giving up.
constexpr int kMaxInversionPasses = 200;

/// Minimum image of an x separation on a lattice of period L (PB2; L = 0: not periodic).
double image_dx(double dx, double L) { return L > 0.0 ? dx - L * std::nearbyint(dx / L) : dx; }

void add_link(Geometry& g, int a, int b, double k, LinkState st) {
    if (a > b) std::swap(a, b);
    g.link_i.push_back(a);
    g.link_j.push_back(b);
    const double dx = image_dx(g.x[b] - g.x[a], g.period_x), dy = g.y[b] - g.y[a];
    g.link_r0.push_back(std::sqrt(dx * dx + dy * dy));
    g.link_k.push_back(k);
    g.link_state.push_back(st);
}

/// Triangles of the lattice as index triples (counter-clockwise in the ideal lattice);
/// periodic: the columns wrap, so the triangles across the seam are included (PB1).
std::vector<std::array<int, 3>> triangles(int nx, int ny, bool periodic) {
    std::vector<std::array<int, 3>> t;
    auto wrap = [&](int c) { return (c % nx + nx) % nx; };
    for (int r = 0; r + 1 < ny; ++r) {
        for (int c = 0; c < nx; ++c) {
            const int i = r * nx + c;
            // neighbours in row r+1: for even r at columns c-1, c; for odd r at c, c+1
            const int ul = (r % 2 == 0) ? c - 1 : c;
            const int ur = ul + 1;
            if (periodic) {
                t.push_back({i, r * nx + wrap(c + 1), (r + 1) * nx + wrap(ur)});
                t.push_back({i, (r + 1) * nx + wrap(ur), (r + 1) * nx + wrap(ul)});
                continue;
            }
            if (ur < nx && c + 1 < nx && ur >= 0) t.push_back({i, i + 1, (r + 1) * nx + ur});
            if (ul >= 0 && ur < nx) t.push_back({i, (r + 1) * nx + ur, (r + 1) * nx + ul});
        }
    }
    return t;
}

void sort_links(Geometry& g) {
    std::vector<std::size_t> order(g.links());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return g.link_i[a] != g.link_i[b] ? g.link_i[a] < g.link_i[b] : g.link_j[a] < g.link_j[b];
    });
    auto permute = [&](auto& v) {
        auto w = v;
        for (std::size_t n = 0; n < order.size(); ++n) w[n] = v[order[n]];
        v.swap(w);
    };
    permute(g.link_i);
    permute(g.link_j);
    permute(g.link_r0);
    permute(g.link_k);
    permute(g.link_state);
}

}  // namespace

Geometry make_ideal_lattice(int nx, int ny, double k, bool periodic_x) {
    if (nx < 2 || ny < 2) throw Error("lattice: need at least 2 x 2 particles, got " + std::to_string(nx) + " x " + std::to_string(ny));
    if (periodic_x && nx < kMinPeriodicColumns)
        throw Error("lattice: a periodic lattice needs at least " + std::to_string(kMinPeriodicColumns) + " columns, got " +
                    std::to_string(nx));
    Geometry g;
    g.nx = nx;
    g.ny = ny;
    // PB1: rows are nx λ̄ long and offset by λ̄/2, so the period nx λ̄ closes every row
    g.period_x = periodic_x ? nx * kMeanLinkLength : 0.0;
    const std::size_t n = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
    g.x.resize(n);
    g.y.resize(n);
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c) {
            const std::size_t i = static_cast<std::size_t>(r) * nx + c;
            g.x[i] = c + 0.5 * (r % 2);
            g.y[i] = r * kRowSpacing;
        }
    g.xmin = 0.0;
    g.xmax = (nx - 1) + 0.5;
    g.ymin = 0.0;
    g.ymax = (ny - 1) * kRowSpacing;
    for (int r = 0; r < ny; ++r)
        for (int c = 0; c < nx; ++c) {
            const int i = r * nx + c;
            if (c + 1 < nx) add_link(g, i, i + 1, k, LinkState::intact);
            else if (periodic_x) add_link(g, i, r * nx, k, LinkState::intact);  // seam: (r, nx−1)–(r, 0)
            if (r + 1 < ny) {
                const int ul = (r % 2 == 0) ? c - 1 : c;
                const int ur = ul + 1;
                if (ul >= 0) add_link(g, i, (r + 1) * nx + ul, k, LinkState::intact);
                else if (periodic_x) add_link(g, i, (r + 1) * nx + nx - 1, k, LinkState::intact);  // seam, even r, c = 0
                if (ur < nx) add_link(g, i, (r + 1) * nx + ur, k, LinkState::intact);
                else if (periodic_x) add_link(g, i, (r + 1) * nx, k, LinkState::intact);  // seam, odd r, c = nx−1
            }
        }
    sort_links(g);
    return g;
}

Geometry make_disordered_lattice(const LatticeParams& p, std::uint64_t seed, std::uint64_t realization) {
    Geometry g = make_ideal_lattice(p.nx, p.ny, p.k_mean, p.periodic_x);
    const double L = g.period_x;
    const std::size_t n = g.size();
    if (4 * n >= kLinkStreamOffset) throw Error("lattice: too many particles for the random streams (" + std::to_string(n) + ")");
    // --- geometric disorder (D1): node displacement δ_i, components N(0, s) with
    // s = kDisplacementSdFraction (1 − α)/2, truncated to |δ_i| ≤ (1 − α)/2 by
    // rejection.  Then every link length lies in [α λ̄, (2 − α) λ̄] (triangle inequality).
    const double half_range = 0.5 * (1.0 - p.alpha_l);
    if (half_range > 0.0) {
        std::vector<RandomStream> streams;
        streams.reserve(n);
        for (std::size_t i = 0; i < n; ++i) streams.emplace_back(seed, realization, i);
        const std::vector<double> x0 = g.x, y0 = g.y;
        auto draw = [&](std::size_t i) {
            if (p.disorder_model == DisorderModel::node_disk) {  // D1b: uniform in the disk (rejection)
                for (;;) {
                    const double dx = streams[i].uniform(-half_range, half_range);
                    const double dy = streams[i].uniform(-half_range, half_range);
                    if (dx * dx + dy * dy <= half_range * half_range) {
                        g.x[i] = x0[i] + dx;
                        g.y[i] = y0[i] + dy;
                        return;
                    }
                }
            }
            const double s = (p.disorder_model == DisorderModel::node_normal_wide ? kWideDisplacementSdFraction
                                                                                  : kDisplacementSdFraction) *
                             half_range;
            for (;;) {
                const double dx = streams[i].normal(0.0, s), dy = streams[i].normal(0.0, s);
                if (dx * dx + dy * dy <= half_range * half_range) {
                    g.x[i] = x0[i] + dx;
                    g.y[i] = y0[i] + dy;
                    return;
                }
            }
        };
        for (std::size_t i = 0; i < n; ++i) draw(i);
        // Redraw the nodes of inverted triangles (a folded mesh is not a lattice).
        const auto tri = triangles(p.nx, p.ny, p.periodic_x);
        for (int pass = 0;; ++pass) {
            std::vector<std::size_t> bad;
            for (const auto& t : tri) {
                const double ax = image_dx(g.x[t[1]] - g.x[t[0]], L), ay = g.y[t[1]] - g.y[t[0]];
                const double bx = image_dx(g.x[t[2]] - g.x[t[0]], L), by = g.y[t[2]] - g.y[t[0]];
                if (ax * by - ay * bx <= 0.0) bad.insert(bad.end(), t.begin(), t.end());
            }
            if (bad.empty()) break;
            if (pass == kMaxInversionPasses)
                throw Error("lattice: could not draw an unfolded lattice for alpha_l = " + std::to_string(p.alpha_l));
            std::sort(bad.begin(), bad.end());
            bad.erase(std::unique(bad.begin(), bad.end()), bad.end());
            for (std::size_t i : bad) draw(i);
        }
        for (std::size_t l = 0; l < g.links(); ++l) {
            const double dx = image_dx(g.x[g.link_j[l]] - g.x[g.link_i[l]], L), dy = g.y[g.link_j[l]] - g.y[g.link_i[l]];
            g.link_r0[l] = std::sqrt(dx * dx + dy * dy);  // stress-free initial state (seam links: minimum image)
        }
        // Never-linked pairs that start closer than λ̄ would repel at t = 0 (Fig. 2.6b);
        // to keep the initial state stress-free they get a contact at their initial
        // distance instead (LinkState::contact_only).
        const std::size_t nl = g.links();
        std::vector<std::vector<int>> partners(n);
        for (std::size_t l = 0; l < nl; ++l) {
            partners[g.link_i[l]].push_back(g.link_j[l]);
            partners[g.link_j[l]].push_back(g.link_i[l]);
        }
        const int nx = p.nx;
        for (int i = 0; p.stress_free_overlaps && i < static_cast<int>(n); ++i) {
            const int r = i / nx, c = i % nx;
            for (int dr = 0; dr <= 2; ++dr)
                for (int dc = -3; dc <= 3; ++dc) {
                    // periodic: the window wraps (nx ≥ kMinPeriodicColumns > 7 keeps its columns distinct)
                    const int rr = r + dr, cc = p.periodic_x ? ((c + dc) % nx + nx) % nx : c + dc;
                    if (rr >= p.ny || cc < 0 || cc >= nx) continue;
                    const int j = rr * nx + cc;
                    if (j <= i) continue;
                    if (std::find(partners[i].begin(), partners[i].end(), j) != partners[i].end()) continue;
                    const double dx = image_dx(g.x[j] - g.x[i], L), dy = g.y[j] - g.y[i];
                    if (dx * dx + dy * dy < kMeanLinkLength * kMeanLinkLength)
                        add_link(g, i, j, p.k_mean, LinkState::contact_only);
                }
        }
        sort_links(g);
    }
    // --- structural disorder: k_ij uniform in [β k̄, (2 − β) k̄] (Fig. 2.4b).
    if (p.beta_l < 1.0) {
        for (std::size_t l = 0; l < g.links(); ++l) {
            if (g.link_state[l] != LinkState::intact) continue;
            // stream per link keyed by (lower end i, direction 0..3): right, up-left, up (, up-right)
            const std::int64_t di = g.link_j[l] - g.link_i[l];
            // seam links (PB1) reuse directions that their lower end has no interior link in:
            // the row seam (r,0)–(r,nx−1) has di = nx − 1 → 1 (only even rows with c ≥ 1 have
            // an interior one), the odd-row seam (r,nx−1)–(r+1,0) has di = 1 → 0, and the
            // even-row seam (r,0)–(r+1,nx−1), di = 2nx − 1, takes 3 (even rows have no di = nx + 1)
            const std::uint64_t dir = di == 1 ? 0u
                                      : di == 2 * std::int64_t{p.nx} - 1 ? 3u
                                                                         : static_cast<std::uint64_t>(1 + di - (p.nx - 1));
            const std::uint64_t id = static_cast<std::uint64_t>(g.link_i[l]) * 4u + dir;
            RandomStream rs(seed, realization, kLinkStreamOffset + id);
            g.link_k[l] = rs.uniform(p.beta_l * p.k_mean, (2.0 - p.beta_l) * p.k_mean);
        }
    }
    return g;
}

}  // namespace brittle::lattice
