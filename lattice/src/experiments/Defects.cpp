// Defect detector of the triangular LJ crystal (Fig. 3.8; docs/equations/md_experiments.md M11).
#include "brittle/lattice/experiments/Defects.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <functional>
#include <numbers>
#include <unordered_map>

#include <boost/polygon/voronoi.hpp>

#include <fmt/format.h>

#include "brittle/common/Error.hpp"

namespace brittle::lattice {
namespace {

/// Visits every pair (i < j) closer than `cutoff` through a square cell hash of side `cutoff`.
void for_each_pair(const std::vector<double>& x, const std::vector<double>& y, double cutoff,
                   const std::function<void(std::size_t, std::size_t, double, double)>& visit) {
    if (x.size() != y.size()) throw Error("defects: x and y differ in length");
    if (!(cutoff > 0.0)) throw Error("defects: cutoff must be positive");
    auto key = [](std::int64_t a, std::int64_t b) { return (a << 32) ^ (b & 0xffffffffLL); };
    std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
    auto cell = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cutoff)); };
    for (std::size_t i = 0; i < x.size(); ++i) cells[key(cell(x[i]), cell(y[i]))].push_back(i);
    const double c2 = cutoff * cutoff;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const std::int64_t cx = cell(x[i]), cy = cell(y[i]);
        for (std::int64_t a = cx - 1; a <= cx + 1; ++a)
            for (std::int64_t b = cy - 1; b <= cy + 1; ++b) {
                const auto it = cells.find(key(a, b));
                if (it == cells.end()) continue;
                for (std::size_t j : it->second) {
                    if (j <= i) continue;
                    const double dx = x[j] - x[i], dy = y[j] - y[i];
                    if (dx * dx + dy * dy < c2) visit(i, j, dx, dy);
                }
            }
    }
}

/// The six ideal nearest-neighbour vectors a_k (angle kπ/3, lattice frame) in the basis
/// a1 = (1, 0), a2 = (1/2, √3/2): integer coordinates, so closure sums are exact.
constexpr std::array<std::array<int, 2>, 6> kLatticeVector{{{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}}};
constexpr double kSixty = std::numbers::pi / 3.0;  // angle between neighbouring a_k [rad]
constexpr int kDirections = 6;                     // a_k of the triangular lattice
constexpr double kHalfSqrt3 = 0.8660254037844386;  // √3/2: y of a2 [r0]
/// Boost.Polygon's Voronoi diagram takes 32-bit integer sites: the atoms are scaled into
/// [0, kIntegerRange] (below 2^31 = 2.1e9) at most kResolution units per r0 (1e-6 r0 steps).
constexpr double kIntegerRange = 1.0e9;
constexpr double kResolution = 1.0e6;

/// Delaunay triangulation of the current configuration with each bond mapped to its a_k (M12).
struct Mesh {
    struct Edge {
        std::int32_t a = 0, b = 0;            // a < b
        std::array<std::int32_t, 2> tri{-1, -1};  // the triangles on its two sides (-1: none, the hull)
        int k = -1;                           // a_k of a → b (-1: not a bond)
        double phi = 0.0;                     // local lattice rotation [rad]
    };
    std::vector<std::array<std::int32_t, 3>> tri;     // counter-clockwise
    std::vector<std::array<std::int32_t, 3>> tri_edge;  // edges (v0 v1), (v1 v2), (v2 v0)
    std::vector<Edge> edges;
    std::vector<std::uint8_t> good;
    std::vector<std::int32_t> region;  // region of a triangle (-1: good)
    std::int32_t regions = 0;
    std::vector<std::complex<double>> psi6;

    /// a_k index of the edge e walked from atom p.
    int direction(std::int32_t e, std::int32_t p) const {
        const Edge& E = edges[static_cast<std::size_t>(e)];
        if (E.k < 0) return -1;
        return p == E.a ? E.k : (E.k + kDirections / 2) % kDirections;
    }
};

Mesh build_mesh(const std::vector<double>& x, const std::vector<double>& y, double cutoff) {
    namespace bp = boost::polygon;
    if (x.size() != y.size()) throw Error("burgers: x and y differ in length");
    if (!(cutoff > 0.0)) throw Error("burgers: bond cutoff must be positive");
    Mesh m;
    if (x.size() < 3) return m;
    const auto [xlo, xhi] = std::minmax_element(x.begin(), x.end());
    const auto [ylo, yhi] = std::minmax_element(y.begin(), y.end());
    const double extent = std::max({*xhi - *xlo, *yhi - *ylo, 1.0});
    const double scale = std::min(kResolution, kIntegerRange / extent);
    std::vector<bp::point_data<std::int32_t>> sites;
    sites.reserve(x.size());
    for (std::size_t i = 0; i < x.size(); ++i)
        sites.emplace_back(static_cast<std::int32_t>(std::lround((x[i] - *xlo) * scale)),
                           static_cast<std::int32_t>(std::lround((y[i] - *ylo) * scale)));
    bp::voronoi_diagram<double> vd;
    bp::construct_voronoi(sites.begin(), sites.end(), &vd);
    // each Voronoi vertex is a Delaunay triangle (a polygon of cocircular atoms: fanned)
    auto add_triangle = [&](std::int32_t a, std::int32_t b, std::int32_t c) {
        const double cross = (x[b] - x[a]) * (y[c] - y[a]) - (y[b] - y[a]) * (x[c] - x[a]);
        if (cross == 0.0) return;
        if (cross < 0.0) std::swap(b, c);
        m.tri.push_back({a, b, c});
    };
    std::vector<std::int32_t> around;
    for (const auto& v : vd.vertices()) {
        around.clear();
        const auto* e = v.incident_edge();
        do {
            around.push_back(static_cast<std::int32_t>(e->cell()->source_index()));
            e = e->rot_next();
        } while (e != v.incident_edge());
        for (std::size_t q = 1; q + 1 < around.size(); ++q) add_triangle(around[0], around[q], around[q + 1]);
    }
    std::unordered_map<std::uint64_t, std::int32_t> index;
    m.tri_edge.resize(m.tri.size());
    for (std::size_t t = 0; t < m.tri.size(); ++t)
        for (int s = 0; s < 3; ++s) {
            const std::int32_t p = m.tri[t][s], q = m.tri[t][(s + 1) % 3];
            const std::int32_t a = std::min(p, q), b = std::max(p, q);
            const std::uint64_t key = (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
            auto [it, fresh] = index.try_emplace(key, static_cast<std::int32_t>(m.edges.size()));
            if (fresh) m.edges.push_back({a, b});
            Mesh::Edge& E = m.edges[static_cast<std::size_t>(it->second)];
            if (E.tri[0] < 0) E.tri[0] = static_cast<std::int32_t>(t);
            else if (E.tri[1] < 0) E.tri[1] = static_cast<std::int32_t>(t);
            else throw NumericalError("burgers (Boost.Polygon Delaunay)", 0, fmt::format("edge {}-{}", a, b), "an edge with three triangles");
            m.tri_edge[t][s] = it->second;
        }
    // bonds, ψ6 per atom, and each bond's a_k after removing the local rotation
    m.psi6.assign(x.size(), {0.0, 0.0});
    const double c2 = cutoff * cutoff;
    std::vector<double> theta(m.edges.size(), 0.0);
    std::vector<std::uint8_t> bond(m.edges.size(), 0);
    for (std::size_t k = 0; k < m.edges.size(); ++k) {
        const auto& E = m.edges[k];
        const double dx = x[E.b] - x[E.a], dy = y[E.b] - y[E.a];
        if (dx * dx + dy * dy >= c2) continue;
        bond[k] = 1;
        theta[k] = std::atan2(dy, dx);
        const std::complex<double> z = std::polar(1.0, kDirections * theta[k]);  // the same from either end
        m.psi6[E.a] += z, m.psi6[E.b] += z;
    }
    for (std::size_t k = 0; k < m.edges.size(); ++k) {
        if (!bond[k]) continue;
        auto& E = m.edges[k];
        E.phi = std::arg(m.psi6[E.a] + m.psi6[E.b]) / kDirections;
        const long n = std::lround((theta[k] - E.phi) / kSixty);
        E.k = static_cast<int>(((n % kDirections) + kDirections) % kDirections);
    }
    // good triangles: three bonds whose a_k close
    m.good.assign(m.tri.size(), 0);
    for (std::size_t t = 0; t < m.tri.size(); ++t) {
        int s1 = 0, s2 = 0;
        bool bonds = true;
        for (int s = 0; s < 3; ++s) {
            const int d = m.direction(m.tri_edge[t][s], m.tri[t][s]);
            if (d < 0) { bonds = false; break; }
            s1 += kLatticeVector[d][0], s2 += kLatticeVector[d][1];
        }
        m.good[t] = bonds && s1 == 0 && s2 == 0;
    }
    // defect regions: edge-connected bad triangles (breadth first, in triangle order)
    m.region.assign(m.tri.size(), -1);
    std::vector<std::int32_t> queue;
    for (std::size_t t0 = 0; t0 < m.tri.size(); ++t0) {
        if (m.good[t0] || m.region[t0] >= 0) continue;
        m.region[t0] = m.regions;
        queue.assign(1, static_cast<std::int32_t>(t0));
        for (std::size_t h = 0; h < queue.size(); ++h)
            for (std::int32_t e : m.tri_edge[static_cast<std::size_t>(queue[h])])
                for (std::int32_t u : m.edges[static_cast<std::size_t>(e)].tri)
                    if (u >= 0 && !m.good[u] && m.region[u] < 0) m.region[u] = m.regions, queue.push_back(u);
        ++m.regions;
    }
    return m;
}

struct CircuitSum {
    int n1 = 0, n2 = 0, bonds = 0;
};

/// b = −Σ a_k over the boundary of the triangle set `in` (`list`), walked counter-clockwise
/// (FS/RH); none when the set reaches the hull or its boundary is not made of bonds.
std::optional<CircuitSum> circuit_sum(const Mesh& m, const std::vector<std::uint8_t>& in, const std::vector<std::int32_t>& list) {
    CircuitSum c;
    for (std::int32_t t : list)
        for (int s = 0; s < 3; ++s) {
            const std::int32_t e = m.tri_edge[static_cast<std::size_t>(t)][s];
            const auto& E = m.edges[static_cast<std::size_t>(e)];
            const std::int32_t other = E.tri[0] == t ? E.tri[1] : E.tri[0];
            if (other < 0) return std::nullopt;
            if (in[static_cast<std::size_t>(other)]) continue;
            const int d = m.direction(e, m.tri[static_cast<std::size_t>(t)][s]);
            if (d < 0) return std::nullopt;
            c.n1 -= kLatticeVector[d][0], c.n2 -= kLatticeVector[d][1];
            ++c.bonds;
        }
    return c;
}

void lattice_vector(int n1, int n2, double& bx, double& by) {
    bx = n1 + 0.5 * n2;
    by = kHalfSqrt3 * n2;
}

}  // namespace

std::vector<DefectRegion> BurgersAnalysis::dislocations() const {
    std::vector<DefectRegion> d;
    for (const auto& r : regions)
        if (r.dislocation()) d.push_back(r);
    return d;
}

BurgersAnalysis burgers_analysis(const std::vector<double>& x, const std::vector<double>& y, const BurgersCriteria& c) {
    const Mesh m = build_mesh(x, y, c.bond_cutoff);
    BurgersAnalysis a;
    a.triangles = m.tri.size();
    for (std::size_t t = 0; t < m.tri.size(); ++t)
        if (m.good[t])
            for (std::int32_t e : m.tri_edge[t]) a.max_rotation = std::max(a.max_rotation, std::abs(m.edges[static_cast<std::size_t>(e)].phi));
    std::vector<std::vector<std::int32_t>> members(static_cast<std::size_t>(m.regions));
    for (std::size_t t = 0; t < m.tri.size(); ++t)
        if (m.region[t] >= 0) members[static_cast<std::size_t>(m.region[t])].push_back(static_cast<std::int32_t>(t));
    std::vector<std::uint8_t> in(m.tri.size(), 0);
    for (const auto& list : members) {
        for (auto t : list) in[static_cast<std::size_t>(t)] = 1;
        const auto sum = circuit_sum(m, in, list);
        if (!sum) {
            ++a.open_regions;
        } else {
            DefectRegion r;
            r.n1 = sum->n1, r.n2 = sum->n2, r.circuit_bonds = sum->bonds;
            r.triangles = static_cast<int>(list.size());
            std::complex<double> psi{0.0, 0.0};
            for (auto t : list)
                for (std::int32_t v : m.tri[static_cast<std::size_t>(t)]) {
                    r.x += x[v] / 3.0, r.y += y[v] / 3.0;
                    psi += m.psi6[v];
                }
            r.x /= static_cast<double>(list.size()), r.y /= static_cast<double>(list.size());
            r.rotation = std::arg(psi) / kDirections;
            lattice_vector(r.n1, r.n2, r.bx, r.by);
            r.bx_lab = std::cos(r.rotation) * r.bx - std::sin(r.rotation) * r.by;
            r.by_lab = std::sin(r.rotation) * r.bx + std::cos(r.rotation) * r.by;
            a.regions.push_back(r);
        }
        for (auto t : list) in[static_cast<std::size_t>(t)] = 0;
    }
    return a;
}

std::optional<BurgersCircuit> burgers_circuit(const std::vector<double>& x, const std::vector<double>& y, double cx, double cy,
                                              double radius, const BurgersCriteria& c) {
    const Mesh m = build_mesh(x, y, c.bond_cutoff);
    std::vector<std::uint8_t> in(m.tri.size(), 0), cut(static_cast<std::size_t>(m.regions), 0);
    std::vector<std::int32_t> list;
    for (std::size_t t = 0; t < m.tri.size(); ++t) {
        const auto& T = m.tri[t];
        const double gx = (x[T[0]] + x[T[1]] + x[T[2]]) / 3.0 - cx, gy = (y[T[0]] + y[T[1]] + y[T[2]]) / 3.0 - cy;
        if (gx * gx + gy * gy > radius * radius) continue;
        in[t] = 1;
        if (m.region[t] >= 0) cut[static_cast<std::size_t>(m.region[t])] = 1;
    }
    BurgersCircuit b;
    for (std::size_t t = 0; t < m.tri.size(); ++t) {
        if (m.region[t] >= 0 && cut[static_cast<std::size_t>(m.region[t])]) in[t] = 1;  // whole regions, never cut
        if (in[t]) list.push_back(static_cast<std::int32_t>(t));
    }
    for (auto r : cut) b.regions_enclosed += r;
    if (list.empty()) return std::nullopt;
    const auto sum = circuit_sum(m, in, list);
    if (!sum) return std::nullopt;
    b.n1 = sum->n1, b.n2 = sum->n2, b.bonds = sum->bonds;
    lattice_vector(b.n1, b.n2, b.bx, b.by);
    return b;
}

std::vector<int> coordination_numbers(const std::vector<double>& x, const std::vector<double>& y, double cutoff) {
    std::vector<int> n(x.size(), 0);
    for_each_pair(x, y, cutoff, [&](std::size_t i, std::size_t j, double, double) { ++n[i], ++n[j]; });
    return n;
}

std::vector<std::uint8_t> interior_atoms(const std::vector<double>& x, const std::vector<double>& y, const DefectCriteria& c) {
    std::vector<std::vector<double>> angles(x.size());
    for_each_pair(x, y, c.surface_radius, [&](std::size_t i, std::size_t j, double dx, double dy) {
        angles[i].push_back(std::atan2(dy, dx));
        angles[j].push_back(std::atan2(-dy, -dx));
    });
    constexpr std::size_t kMinNeighbours = 3;  // fewer cannot enclose an atom
    std::vector<std::uint8_t> in(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        auto& a = angles[i];
        if (a.size() < kMinNeighbours) continue;
        std::sort(a.begin(), a.end());
        double gap = a.front() + 2.0 * std::numbers::pi - a.back();
        for (std::size_t k = 1; k < a.size(); ++k) gap = std::max(gap, a[k] - a[k - 1]);
        in[i] = gap < c.surface_gap;
    }
    return in;
}

std::vector<DefectAtom> find_defects(const std::vector<double>& x, const std::vector<double>& y, const DefectCriteria& c) {
    const auto n = coordination_numbers(x, y, c.cutoff);
    const auto in = interior_atoms(x, y, c);
    std::vector<DefectAtom> d;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (in[i] && n[i] != c.coordination) d.push_back({static_cast<std::int32_t>(i), n[i]});
    return d;
}

}  // namespace brittle::lattice
