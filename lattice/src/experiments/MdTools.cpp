// Shared pieces of the LJ tests (docs/equations/md_experiments.md M1–M6).
#include "brittle/lattice/experiments/MdTools.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Constants.hpp"

namespace brittle::lattice {

double WallTerm::wall_energy(double h) const {
    if (h >= r0_) return 0.0;
    const double s = r0_ / h, s6 = s * s * s * s * s * s;
    return eps_ * (s6 * s6 - 2.0 * s6 + 1.0);
}
double WallTerm::wall_force(double h) const {
    if (h >= r0_) return 0.0;
    const double s = r0_ / h, s6 = s * s * s * s * s * s;
    return 12.0 * eps_ * (s6 * s6 - s6) / h;
}
double WallTerm::wall_tangent(double h) const {
    if (h >= r0_) return 0.0;
    const double s = r0_ / h, s6 = s * s * s * s * s * s;
    return eps_ * (156.0 * s6 * s6 - 84.0 * s6) / (h * h);
}

void WallTerm::add_forces(const Engine& e, std::span<double> /*fx*/, std::span<double> fy) {
    double total = 0.0;
    const auto& y = e.y();
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double h = y[i] - y_;
        if (h >= r0_) continue;
        if (!(h > 0.0)) throw NumericalError("experiments.wall", 0, "atom " + std::to_string(i) + " passed through the rigid wall",
                                             "reduce integrator.dt");
        const double f = wall_force(h);
        fy[i] += f;
        total += f;
    }
    last_force_ = total;
}

double WallTerm::energy(const Engine& e) const {
    double v = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) v += wall_energy(e.y()[i] - y_);
    return v;
}

void WallTerm::add_frequency_rows(const Engine& e, std::vector<double>& row) const {
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double h = e.y()[i] - y_;
        if (h < r0_ && h > 0.0) row[i] += std::abs(wall_tangent(h)) + std::abs(wall_force(h)) / h;
    }
}

std::size_t append_block(Geometry& g, int nx, int ny, double x0, double y0) {
    const std::size_t first = g.x.size();
    const double h = 0.5 * kSqrt3;
    for (int r = 0; r < ny; ++r)
        for (int q = 0; q < nx; ++q) {
            g.x.push_back(x0 + q + (r % 2 ? 0.5 : 0.0));
            g.y.push_back(y0 + r * h);
        }
    g.nx = g.ny = 0;
    if (first == 0) {
        g.xmin = g.xmax = g.x[0];
        g.ymin = g.ymax = g.y[0];
    }
    for (std::size_t i = first; i < g.x.size(); ++i) {
        g.xmin = std::min(g.xmin, g.x[i]);
        g.xmax = std::max(g.xmax, g.x[i]);
        g.ymin = std::min(g.ymin, g.y[i]);
        g.ymax = std::max(g.ymax, g.y[i]);
    }
    return first;
}

void SupportDriver::apply(Engine& e, double /*t*/) {
    for (std::size_t m = 0; m < idx_.size(); ++m) {
        e.mutable_y()[idx_[m]] = y0_[m];
        e.mutable_vy()[idx_[m]] = 0.0;
    }
}

namespace {
std::int32_t find_root(std::vector<std::int32_t>& p, std::int32_t i) {
    while (p[i] != i) {
        p[i] = p[p[i]];
        i = p[i];
    }
    return i;
}
}  // namespace

std::vector<std::int32_t> fragment_labels(const Engine& e, const md::PairTerm& pair, double bond_cutoff) {
    const std::size_t n = e.size();
    std::vector<std::int32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0);
    if (bond_cutoff > pair.cutoff()) throw Error("experiments: fragment bond cutoff beyond the pair cutoff");
    pair.visit_pairs(e, [&](const PairView& p) {
        if (p.r >= bond_cutoff) return;
        const auto a = find_root(parent, p.i), b = find_root(parent, p.j);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
    });
    std::vector<std::int32_t> label(n, -1), root_label(n, -1);
    std::int32_t next = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const auto r = find_root(parent, static_cast<std::int32_t>(i));
        if (root_label[r] < 0) root_label[r] = next++;
        label[i] = root_label[r];
    }
    return label;
}

std::vector<std::int64_t> fragment_sizes(const std::vector<std::int32_t>& labels) {
    std::int32_t nmax = -1;
    for (auto l : labels) nmax = std::max(nmax, l);
    std::vector<std::int64_t> s(static_cast<std::size_t>(nmax + 1), 0);
    for (auto l : labels) ++s[l];
    std::sort(s.rbegin(), s.rend());
    return s;
}

void cumulative_distribution(const std::vector<std::int64_t>& sizes, std::vector<double>& m, std::vector<double>& n) {
    std::vector<std::int64_t> s = sizes;
    std::sort(s.begin(), s.end());
    m.clear();
    n.clear();
    for (std::size_t k = 0; k < s.size(); ++k) {
        if (k > 0 && s[k] == s[k - 1]) continue;
        m.push_back(static_cast<double>(s[k]));
        n.push_back(static_cast<double>(s.size() - k));  // fragments of size ≥ s[k]
    }
}

namespace {
/// Least-squares line y = a + b x over [lo, hi); returns the squared error.
double line_fit(const std::vector<double>& x, const std::vector<double>& y, std::size_t lo, std::size_t hi, double& a, double& b) {
    const double n = static_cast<double>(hi - lo);
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (std::size_t k = lo; k < hi; ++k) sx += x[k], sy += y[k], sxx += x[k] * x[k], sxy += x[k] * y[k];
    const double d = n * sxx - sx * sx;
    b = d > 0 ? (n * sxy - sx * sy) / d : 0.0;
    a = (sy - b * sx) / n;
    double e = 0;
    for (std::size_t k = lo; k < hi; ++k) e += (y[k] - a - b * x[k]) * (y[k] - a - b * x[k]);
    return e;
}
}  // namespace

BilinearFit fit_bilinear_exponential(const std::vector<double>& m, const std::vector<double>& n) {
    BilinearFit f;
    f.points = static_cast<int>(m.size());
    /// at least this many points on each branch
    constexpr std::size_t kMinBranch = 2;
    if (m.size() < 2 * kMinBranch) return f;
    std::vector<double> ln(n.size());
    for (std::size_t k = 0; k < n.size(); ++k) ln[k] = std::log(n[k]);
    double a, b;
    f.rms_log_single = std::sqrt(line_fit(m, ln, 0, m.size(), a, b) / static_cast<double>(m.size()));
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = kMinBranch; k + kMinBranch <= m.size(); ++k) {
        double a1, b1, a2, b2;
        const double e = line_fit(m, ln, 0, k, a1, b1) + line_fit(m, ln, k, m.size(), a2, b2);
        if (e < best && b1 < 0 && b2 < 0) {
            best = e;
            f.break_size = m[k];
            f.m1 = -1.0 / b1;
            f.m2 = -1.0 / b2;
        }
    }
    if (!std::isfinite(best)) return f;
    f.rms_log = std::sqrt(best / static_cast<double>(m.size()));
    f.ok = true;
    return f;
}

std::vector<std::int32_t> atoms_in_circle(const Engine& e, double cx, double cy, double R) {
    std::vector<std::int32_t> idx;
    const double R2 = R * R;
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double dx = e.x()[i] - cx, dy = e.y()[i] - cy;
        if (dx * dx + dy * dy <= R2) idx.push_back(static_cast<std::int32_t>(i));
    }
    return idx;
}

double local_temperature(const Engine& e, const std::vector<std::int32_t>& idx) {
    if (idx.size() < 2) return 0.0;
    double mx = 0, my = 0, m = 0;
    for (auto i : idx) {
        const double mi = 1.0 / e.inv_mass()[i];
        mx += mi * e.vx()[i];
        my += mi * e.vy()[i];
        m += mi;
    }
    mx /= m;
    my /= m;
    double s = 0.0;
    for (auto i : idx) {
        const double dx = e.vx()[i] - mx, dy = e.vy()[i] - my;
        s += (dx * dx + dy * dy) / e.inv_mass()[i];
    }
    return s / (2.0 * static_cast<double>(idx.size() - 1));
}

StressGauges::StressGauges(const Engine& e, std::vector<double> cx, std::vector<double> cy, double R)
    : cx_(std::move(cx)), cy_(std::move(cy)), R_(R), gauge_of_(e.size(), -1) {
    for (std::size_t g = 0; g < cx_.size(); ++g)
        for (auto i : atoms_in_circle(e, cx_[g], cy_[g], R_)) {
            if (gauge_of_[i] >= 0) throw Error("experiments: stress gauges overlap (reduce the gauge radius)");
            gauge_of_[i] = static_cast<std::int32_t>(g);
        }
}

std::vector<Stress2D> StressGauges::measure(const Engine& e, const md::PairTerm& pair) const {
    const std::size_t ng = cx_.size();
    std::vector<Stress2D> s(ng);
    std::vector<double> mvx(ng, 0), mvy(ng, 0), mass(ng, 0);
    for (std::size_t i = 0; i < e.size(); ++i) {
        const auto g = gauge_of_[i];
        if (g < 0) continue;
        mvx[g] += e.vx()[i] / e.inv_mass()[i];
        mvy[g] += e.vy()[i] / e.inv_mass()[i];
        mass[g] += 1.0 / e.inv_mass()[i];
    }
    for (std::size_t g = 0; g < ng; ++g)
        if (mass[g] > 0) mvx[g] /= mass[g], mvy[g] /= mass[g];
    for (std::size_t i = 0; i < e.size(); ++i) {
        const auto g = gauge_of_[i];
        if (g < 0) continue;
        const double m = 1.0 / e.inv_mass()[i], dx = e.vx()[i] - mvx[g], dy = e.vy()[i] - mvy[g];
        s[g].xx -= m * dx * dx;
        s[g].yy -= m * dy * dy;
        s[g].xy -= m * dx * dy;
    }
    pair.visit_pairs(e, [&](const PairView& p) {
        const auto gi = gauge_of_[p.i], gj = gauge_of_[p.j];
        if (gi < 0 && gj < 0) return;
        const double c = p.force / p.r;
        auto add = [&](std::int32_t g, double w) {
            s[g].xx -= w * c * p.dx * p.dx;
            s[g].yy -= w * c * p.dy * p.dy;
            s[g].xy -= w * c * p.dx * p.dy;
        };
        if (gi >= 0) add(gi, 0.5);
        if (gj >= 0) add(gj, 0.5);
    });
    const double area = 3.141592653589793 * R_ * R_;
    for (auto& v : s) v.xx /= area, v.yy /= area, v.xy /= area;
    return s;
}

}  // namespace brittle::lattice
