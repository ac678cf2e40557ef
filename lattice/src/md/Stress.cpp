// md: stress (2.10) and stiffness (2.11) of an averaging region.
#include "brittle/lattice/md/Stress.hpp"

#include <cmath>

namespace brittle::lattice::md {

RegionTensors region_tensors(const Engine& e, double cx, double cy, double R, bool kinetic) {
    RegionTensors t;
    const double R2 = R * R, omega = M_PI * R2;
    e.visit_pairs([&](const PairView& p) {
        const double mx = e.x()[p.i] + 0.5 * p.dx - cx, my = e.y()[p.i] + 0.5 * p.dy - cy;
        if (mx * mx + my * my > R2 || !(p.r > 0.0)) return;
        const double nx = p.dx / p.r, ny = p.dy / p.r;
        const double fr = p.force * p.r;  // f r (repulsive f > 0 → compression)
        t.sxx -= fr * nx * nx;
        t.syy -= fr * ny * ny;
        t.sxy -= fr * nx * ny;
        const double b = (p.tangent + p.force / p.r) * p.r * p.r;  // Born term (V'' − V'/r) r², V' = −f
        t.c1111 += b * nx * nx * nx * nx;
        t.c2222 += b * ny * ny * ny * ny;
        t.c1122 += b * nx * nx * ny * ny;
        t.c1212 += b * nx * ny * nx * ny;
        ++t.pairs;
    });
    double mvx = 0, mvy = 0, m = 0;
    const auto& im = e.inv_mass();
    for (std::size_t i = 0; i < e.size(); ++i) {
        const double dx = e.x()[i] - cx, dy = e.y()[i] - cy;
        if (dx * dx + dy * dy > R2 || im[i] == 0.0) continue;
        mvx += e.vx()[i] / im[i];
        mvy += e.vy()[i] / im[i];
        m += 1.0 / im[i];
        ++t.atoms;
    }
    if (kinetic && m > 0.0) {
        const double ux0 = mvx / m, uy0 = mvy / m;
        for (std::size_t i = 0; i < e.size(); ++i) {
            const double dx = e.x()[i] - cx, dy = e.y()[i] - cy;
            if (dx * dx + dy * dy > R2 || im[i] == 0.0) continue;
            const double ux = e.vx()[i] - ux0, uy = e.vy()[i] - uy0, mi = 1.0 / im[i];
            t.sxx -= mi * ux * ux;
            t.syy -= mi * uy * uy;
            t.sxy -= mi * ux * uy;
        }
    }
    for (double* v : {&t.sxx, &t.syy, &t.sxy, &t.c1111, &t.c2222, &t.c1122, &t.c1212}) *v /= omega;
    return t;
}

}  // namespace brittle::lattice::md
