// md: temperature fields (2.13)–(2.14) and the Maxwell–Boltzmann χ² test.
#include "brittle/lattice/md/Temperature.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "brittle/common/Error.hpp"

namespace brittle::lattice::md {

TemperatureField::TemperatureField(double radius, const Box& box) : R_(radius), box_(box) {
    if (!(radius > 0.0)) throw Error("md: averaging radius R_av must be > 0, got " + std::to_string(radius));
    if ((box.periodic_a || box.periodic_b) && (box.ay != 0.0 || box.bx != 0.0))
        throw Error("md: TemperatureField supports periodic rectangular cells only");
}

void TemperatureField::reset() {
    samples_ = 0;
    sum_.clear();
    last_.clear();
}

void TemperatureField::sample(const Engine& e) {
    const std::size_t n = e.size();
    const auto& x = e.x();
    const auto& y = e.y();
    const auto& im = e.inv_mass();
    const bool px = box_.periodic_a, py = box_.periodic_b;
    const double Lx = box_.ax, Ly = box_.by;
    if ((px && !(2.0 * R_ < Lx)) || (py && !(2.0 * R_ < Ly)))
        throw Error("md: averaging radius R_av = " + std::to_string(R_) + " must be below half the periodic cell");
    // positions in the primary cell along periodic axes, binned in square cells of side ≥ R
    std::vector<double> xs(n), ys(n);
    double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = px ? x[i] - Lx * std::floor(x[i] / Lx) : x[i];
        ys[i] = py ? y[i] - Ly * std::floor(y[i] / Ly) : y[i];
        xmin = std::min(xmin, xs[i]);
        xmax = std::max(xmax, xs[i]);
        ymin = std::min(ymin, ys[i]);
        ymax = std::max(ymax, ys[i]);
    }
    if (px) xmin = 0.0, xmax = Lx;
    if (py) ymin = 0.0, ymax = Ly;
    const long cx = std::max(1L, static_cast<long>((xmax - xmin) / R_)), cy = std::max(1L, static_cast<long>((ymax - ymin) / R_));
    const double sx = cx / std::max(xmax - xmin, 1e-12), sy = cy / std::max(ymax - ymin, 1e-12);
    std::vector<std::vector<std::int32_t>> cells(static_cast<std::size_t>(cx * cy));
    std::vector<long> ca(n), cb(n);
    for (std::size_t i = 0; i < n; ++i) {
        ca[i] = std::clamp(static_cast<long>((xs[i] - xmin) * sx), 0L, cx - 1);
        cb[i] = std::clamp(static_cast<long>((ys[i] - ymin) * sy), 0L, cy - 1);
        if (im[i] != 0.0 && !e.removed(i)) cells[static_cast<std::size_t>(cb[i] * cx + ca[i])].push_back(static_cast<std::int32_t>(i));
    }
    const double R2 = R_ * R_;
    last_.assign(n, 0.0);
    std::vector<std::int32_t> disc;
    for (std::size_t i = 0; i < n; ++i) {
        if (im[i] == 0.0 || e.removed(i)) continue;
        disc.clear();
        // the (distinct) cells within one cell of i's: cells are at least R wide
        long as[3], bs[3];
        int na = 0, nb = 0;
        for (long d = -1; d <= 1; ++d) {
            long a = ca[i] + d, b = cb[i] + d;
            if (a < 0 || a >= cx) a = px ? (a + cx) % cx : -1;
            if (b < 0 || b >= cy) b = py ? (b + cy) % cy : -1;
            if (a >= 0 && std::find(as, as + na, a) == as + na) as[na++] = a;
            if (b >= 0 && std::find(bs, bs + nb, b) == bs + nb) bs[nb++] = b;
        }
        for (int ib = 0; ib < nb; ++ib)
            for (int ia = 0; ia < na; ++ia)
                for (std::int32_t j : cells[static_cast<std::size_t>(bs[ib] * cx + as[ia])]) {
                    double dx = xs[j] - xs[i], dy = ys[j] - ys[i];
                    if (px) dx -= Lx * std::nearbyint(dx / Lx);
                    if (py) dy -= Ly * std::nearbyint(dy / Ly);
                    if (dx * dx + dy * dy <= R2) disc.push_back(j);
                }
        double mx = 0, my = 0, m = 0;
        for (std::int32_t j : disc) {
            const double mj = 1.0 / im[j];
            mx += mj * e.vx()[j];
            my += mj * e.vy()[j];
            m += mj;
        }
        mx /= m;  // (2.14): velocity of correlative motion = mean (momentum-weighted) velocity of the disc
        my /= m;
        double k2 = 0;
        for (std::int32_t j : disc) {
            const double ux = e.vx()[j] - mx, uy = e.vy()[j] - my;
            k2 += (ux * ux + uy * uy) / im[j];
        }
        last_[i] = k2 / (2.0 * static_cast<double>(disc.size()));  // (2.13), 2D, k_B = 1
    }
    if (sum_.size() != n) sum_.assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) sum_[i] += last_[i];
    ++samples_;
}

std::vector<double> TemperatureField::mean() const {
    std::vector<double> m(sum_.size(), 0.0);
    if (samples_ == 0) return m;
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = sum_[i] / samples_;
    return m;
}

MaxwellBoltzmannTest maxwell_boltzmann_test(const std::vector<double>& vx, const std::vector<double>& vy, int bins, double level) {
    MaxwellBoltzmannTest t;
    const std::size_t n = vx.size();
    if (vy.size() != n) throw Error("md: maxwell_boltzmann_test: vx and vy of different sizes");
    if (bins < 3 || n < 5 * static_cast<std::size_t>(bins))
        throw Error("md: maxwell_boltzmann_test needs bins >= 3 and at least 5 samples per bin (" + std::to_string(n) + " samples, " +
                    std::to_string(bins) + " bins)");
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += vx[i];
        my += vy[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    std::vector<double> s2(n);
    double sum2 = 0;
    for (std::size_t i = 0; i < n; ++i) {
        s2[i] = (vx[i] - mx) * (vx[i] - mx) + (vy[i] - my) * (vy[i] - my);
        sum2 += s2[i];
    }
    // 2D: ⟨|u|²⟩ = 2 k_B T / m with two mean components removed: k_B T/m = Σ|u|²/(2(n − 1))
    const double sigma2 = sum2 / (2.0 * static_cast<double>(n - 1));
    t.samples = n;
    t.temperature = sigma2;
    // equal-probability bins of the Rayleigh law: F(s²) = 1 − exp(−s²/(2σ²)) → u = F uniform
    std::vector<double> count(static_cast<std::size_t>(bins), 0.0);
    for (double q : s2) {
        const double F = -std::expm1(-q / (2.0 * sigma2));
        const auto k = std::min(static_cast<std::size_t>(F * bins), static_cast<std::size_t>(bins - 1));
        count[k] += 1.0;
    }
    const double E = static_cast<double>(n) / bins;
    for (double c : count) t.chi2 += (c - E) * (c - E) / E;
    t.dof = bins - 2;  // one constraint (total) and one estimated parameter (T)
    t.p_value = gsl_cdf_chisq_Q(t.chi2, t.dof);
    t.consistent = t.p_value >= 1.0 - level;
    return t;
}

}  // namespace brittle::lattice::md
