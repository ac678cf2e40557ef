// Specimen stress, link strains and the FIRE equilibrium solver (docs/equations/lattice_tension.md T1–T6).
#include "brittle/lattice/QuasiStatic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "brittle/common/Error.hpp"
#include "brittle/lattice/Constants.hpp"

namespace brittle::lattice {

double area_per_link() { return kSqrt3 / 6.0 * kMeanLinkLength * kMeanLinkLength; }

Stress2D virial_stress(const Engine& e, double area) {
    Stress2D s;
    e.visit_pairs([&](const PairView& p) {
        if (p.force == 0.0) return;
        const double dx = e.x()[p.j] - e.x()[p.i], dy = e.y()[p.j] - e.y()[p.i];
        // (T1) f r n n = f dx dy / r; f > 0 repulsive gives compression (negative)
        const double c = p.force / p.r;
        s.xx -= c * dx * dx;
        s.yy -= c * dy * dy;
        s.xy -= c * dx * dy;
    });
    s.xx /= area;
    s.yy /= area;
    s.xy /= area;
    return s;
}

std::int64_t material_links(const Engine& e) {
    std::int64_t n = 0;
    for (std::size_t l = 0; l < e.links(); ++l) {
        const LinkState st = e.link_state(l);
        n += st == LinkState::intact || st == LinkState::broken;
    }
    return n;
}

std::int64_t broken_links(const Engine& e) {
    std::int64_t n = 0;
    for (std::size_t l = 0; l < e.links(); ++l) n += e.link_state(l) == LinkState::broken;
    return n;
}

MaxLinkStrain max_link_strain(const Engine& e) {
    MaxLinkStrain m;
    m.strain = -std::numeric_limits<double>::infinity();
    for (std::size_t l = 0; l < e.links(); ++l) {
        if (e.link_state(l) != LinkState::intact) continue;
        const auto a = static_cast<std::size_t>(e.link_i(l)), b = static_cast<std::size_t>(e.link_j(l));
        const double r = std::hypot(e.x()[b] - e.x()[a], e.y()[b] - e.y()[a]);
        const double s = (r - e.link_r0(l)) / e.link_r0(l);
        if (s > m.strain) {
            m.strain = s;
            m.link = static_cast<std::int64_t>(l);
        }
    }
    return m;
}

void affine_scale(Engine& e, double cx, double cy, double sx, double sy) {
    for (std::size_t i = 0; i < e.size(); ++i) {
        e.mutable_x()[i] = cx + (e.x()[i] - cx) * sx;
        e.mutable_y()[i] = cy + (e.y()[i] - cy) * sy;
    }
}

namespace {
double max_free_force(const Engine& e) {
    double m2 = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (e.inv_mass()[i] == 0.0) continue;
        const double f2 = e.fx()[i] * e.fx()[i] + e.fy()[i] * e.fy()[i];
        if (!(f2 <= m2)) m2 = f2;  // NaN propagates
    }
    return std::sqrt(m2);
}
}  // namespace

RelaxResult relax_fire(Engine& e, const FireOptions& o) {
    // FIRE (Bitzek et al. 2006), semi-implicit Euler MD + velocity mixing (T5).
    RelaxResult res;
    const std::size_t n = e.size();
    const std::size_t breaks0 = e.broken_links().size();
    auto& vx = e.mutable_vx();  // FIRE writes them every iteration; kick and drift count the writes
    auto& vy = e.mutable_vy();
    std::fill(vx.begin(), vx.end(), 0.0);
    std::fill(vy.begin(), vy.end(), 0.0);
    e.compute_forces();
    double dt = o.dt_start, alpha = o.alpha_start;
    int positive = 0;
    for (res.iterations = 0;; ++res.iterations) {
        res.max_force = max_free_force(e);
        if (!std::isfinite(res.max_force)) {
            std::ostringstream w;
            w << "iteration " << res.iterations;
            throw NumericalError("lattice.fire", 2, w.str(), "non-finite force during the relaxation");
        }
        if (res.max_force < o.force_tol) break;
        if (res.iterations >= o.max_iterations) {
            std::ostringstream w, d;
            w << "iteration " << res.iterations;
            d << "no static equilibrium: max |f| = " << res.max_force << " > tolerance " << o.force_tol
              << " after " << o.max_iterations << " iterations (raise quasi_static.max_iterations or loosen force_tol)";
            throw NumericalError("lattice.fire", 4, w.str(), d.str());
        }
        // P = F·v, |v|, |F| over free particles
        double P = 0.0, v2 = 0.0, f2 = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            if (e.inv_mass()[i] == 0.0) continue;
            P += e.fx()[i] * vx[i] + e.fy()[i] * vy[i];
            v2 += vx[i] * vx[i] + vy[i] * vy[i];
            f2 += e.fx()[i] * e.fx()[i] + e.fy()[i] * e.fy()[i];
        }
        if (P > 0.0) {
            const double mix = f2 > 0.0 ? alpha * std::sqrt(v2 / f2) : 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                if (e.inv_mass()[i] == 0.0) continue;
                vx[i] = (1.0 - alpha) * vx[i] + mix * e.fx()[i];
                vy[i] = (1.0 - alpha) * vy[i] + mix * e.fy()[i];
            }
            if (++positive > o.n_min) {
                dt = std::min(dt * o.f_inc, o.dt_max);
                alpha *= o.f_alpha;
            }
        } else {
            positive = 0;
            dt *= o.f_dec;
            alpha = o.alpha_start;
            std::fill(vx.begin(), vx.end(), 0.0);
            std::fill(vy.begin(), vy.end(), 0.0);
        }
        e.kick(dt);
        e.drift(dt);
        e.compute_forces();
    }
    std::fill(vx.begin(), vx.end(), 0.0);
    std::fill(vy.begin(), vy.end(), 0.0);
    res.breaks = e.broken_links().size() - breaks0;
    return res;
}

}  // namespace brittle::lattice
