#pragma once
/// \file md/Box.hpp
/// The simulation cell of the MD mode: two edge vectors a, b (the columns of h, §2.1.4,
/// r = h s) and a periodic flag per axis.  Coordinates stay UNWRAPPED in the engine
/// (particles may leave the primary cell; nothing rewrites x, y): distances are taken by
/// minimum image, and the Verlet list stores each pair's image so the force loop never
/// rounds.  A non-periodic axis has no images (free surfaces); its edge vector only sets
/// the cell's orientation.
#include <cmath>

namespace brittle::lattice::md {

struct Box {
    double ax = 1, ay = 0;   ///< edge vector a = h·(1,0) [length]
    double bx = 0, by = 1;   ///< edge vector b = h·(0,1) [length]
    bool periodic_a = false, periodic_b = false;

    /// An axis-aligned box Lx × Ly.
    static Box rectangular(double Lx, double Ly, bool px, bool py) { return {Lx, 0, 0, Ly, px, py}; }
    double area() const { return ax * by - ay * bx; }  ///< Ω_b = det h
    /// Fractional coordinates s = h⁻¹ r.
    void to_fractional(double x, double y, double& sa, double& sb) const {
        const double id = 1.0 / area();
        sa = (by * x - bx * y) * id;
        sb = (-ay * x + ax * y) * id;
    }
    /// Widths between opposite edges (area over the other edge's length).
    double width_a() const { return std::abs(area()) / std::hypot(bx, by); }
    double width_b() const { return std::abs(area()) / std::hypot(ax, ay); }
    /// Minimum image of a separation (dx, dy) in place: for this cell the nearest image
    /// in fractional coordinates (exact for rectangular cells and for separations below
    /// half the smaller width, which is what the pair term guarantees).
    void minimum_image(double& dx, double& dy) const {
        double sa, sb;
        to_fractional(dx, dy, sa, sb);
        const double na = periodic_a ? std::nearbyint(sa) : 0.0, nb = periodic_b ? std::nearbyint(sb) : 0.0;
        dx -= na * ax + nb * bx;
        dy -= na * ay + nb * by;
    }
};

}  // namespace brittle::lattice::md
