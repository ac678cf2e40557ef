// md: building an MD system on the lattice Engine.
#include "brittle/lattice/md/System.hpp"

#include <cmath>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Constants.hpp"

namespace brittle::lattice::md {

Crystal triangular_crystal(int nx, int ny, double a, bool px, bool py) {
    if (nx < 1 || ny < 1 || !(a > 0.0)) throw Error("md: triangular_crystal needs nx, ny >= 1 and spacing > 0");
    if (py && ny % 2 != 0) throw Error("md: a crystal periodic in y needs an even number of rows");
    Crystal c;
    Geometry& g = c.geometry;
    const double h = 0.5 * kSqrt3 * a;
    g.x.reserve(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
    for (int r = 0; r < ny; ++r)
        for (int q = 0; q < nx; ++q) {
            g.x.push_back(q * a + (r % 2 ? 0.5 * a : 0.0));
            g.y.push_back(r * h);
        }
    g.xmin = 0;
    g.xmax = (nx - 1) * a + (ny > 1 ? 0.5 * a : 0.0);
    g.ymin = 0;
    g.ymax = (ny - 1) * h;
    c.box = Box::rectangular(nx * a, ny * h, px, py);
    return c;
}

LatticeParams md_params() {
    LatticeParams p;
    p.nx = p.ny = 0;
    p.contacts = false;
    p.breaking = false;
    return p;
}

void thermalize(Engine& e, double T, std::uint64_t seed) {
    const std::size_t n = e.size();
    auto& vx = e.mutable_vx();
    auto& vy = e.mutable_vy();
    const auto& im = e.inv_mass();
    const auto& m = e.mass();
    double px = 0, py = 0, mass = 0;
    std::size_t free = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (im[i] == 0.0) continue;
        RandomStream rs(seed, 0, i);
        const double sd = std::sqrt(T * im[i]);
        vx[i] = rs.normal(0.0, sd);
        vy[i] = rs.normal(0.0, sd);
        px += m[i] * vx[i];
        py += m[i] * vy[i];
        mass += m[i];
        ++free;
    }
    if (free == 0) return;
    double k2 = 0.0;  // Σ m v² after removing the centre-of-mass velocity
    for (std::size_t i = 0; i < n; ++i) {
        if (im[i] == 0.0) continue;
        vx[i] -= px / mass;
        vy[i] -= py / mass;
        k2 += m[i] * (vx[i] * vx[i] + vy[i] * vy[i]);
    }
    // 2D: Σ m v² = 2 (N − 1) k_B T (two momentum components fixed)
    const double target = 2.0 * static_cast<double>(free > 1 ? free - 1 : 1) * T;
    const double s = k2 > 0.0 ? std::sqrt(target / k2) : 0.0;
    for (std::size_t i = 0; i < n; ++i)
        if (im[i] != 0.0) {
            vx[i] *= s;
            vy[i] *= s;
        }
}

}  // namespace brittle::lattice::md
