// Burgers-circuit analysis of the triangular crystal (lattice/experiments/Defects.hpp;
// docs/equations/md_experiments.md M12): an isotropic Volterra edge dislocation (Hirth & Lothe
// 1982, eq. 3-45) has |b| = r0 along its slip vector and its core where it was put; a strained,
// rotated perfect crystal and a vacancy have none; a dipole gives two opposite b and a circuit
// around both closes.  All b are exact lattice vectors (integer sums), so the checks are exact.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "brittle/common/Random.hpp"
#include "brittle/lattice/experiments/Defects.hpp"

using namespace brittle::lattice;

namespace {

constexpr double kRowSpacing = 0.8660254037844386;  // √3/2 r0
constexpr double kNu = 1.0 / 3.0;                   // plane-stress ν of the triangular lattice (M11's test)

struct Crystal {
    std::vector<double> x, y;
};

/// nx × ny triangular crystal, spacing r0 = 1 (bonds at 0°, 60°, 120°), odd rows shifted by 1/2.
Crystal crystal(int nx, int ny, int skip = -1) {
    Crystal c;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            if (j * nx + i == skip) continue;
            c.x.push_back(i + 0.5 * (j % 2));
            c.y.push_back(j * kRowSpacing);
        }
    return c;
}

/// Adds the Volterra edge-dislocation field of Burgers vector (bx, 0), line +z, core at (cx, cy)
/// (Hirth & Lothe eq. 3-45, evaluated on the reference positions).
void add_edge_dislocation(Crystal& c, const Crystal& ref, double bx, double cx, double cy) {
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        const double X = ref.x[i] - cx, Y = ref.y[i] - cy, r2 = X * X + Y * Y;
        c.x[i] += bx / (2 * std::numbers::pi) * (std::atan2(Y, X) + X * Y / (2 * (1 - kNu) * r2));
        c.y[i] -= bx / (2 * std::numbers::pi) * ((1 - 2 * kNu) / (4 * (1 - kNu)) * std::log(r2) + (X * X - Y * Y) / (4 * (1 - kNu) * r2));
    }
}

}  // namespace

TEST_CASE("burgers: a Volterra edge dislocation has b = r0 along x and its core in place", "[lattice][experiments][defects]") {
    const Crystal ref = crystal(41, 41);
    Crystal c = ref;
    const double cx = 20.25, cy = 20.5 * kRowSpacing;  // between atoms (M11's test)
    add_edge_dislocation(c, ref, 1.0, cx, cy);
    const auto a = burgers_analysis(c.x, c.y);
    const auto d = a.dislocations();
    REQUIRE(d.size() == 1);
    CHECK(d[0].n1 == 1);  // b = +a1 (FS/RH, counter-clockwise circuit, line +z)
    CHECK(d[0].n2 == 0);
    CHECK(std::hypot(d[0].bx, d[0].by) == Approx(1.0).epsilon(1e-12));
    CHECK(std::hypot(d[0].x - cx, d[0].y - cy) < 1.0);  // core within one bond of the Volterra line
    CHECK(d[0].triangles <= 6);
    // circuits of 3 and 8 r0 around the core give the same b; one beside the core gives none
    for (double R : {3.0, 8.0}) {
        const auto b = burgers_circuit(c.x, c.y, cx, cy, R);
        REQUIRE(b.has_value());
        CHECK(b->n1 == 1);
        CHECK(b->n2 == 0);
    }
    const auto off = burgers_circuit(c.x, c.y, cx + 10.0, cy + 8.0, 4.0);
    REQUIRE(off.has_value());
    CHECK(off->n1 == 0);
    CHECK(off->n2 == 0);
    // a circuit that reaches the free surface is not closed
    CHECK_FALSE(burgers_circuit(c.x, c.y, cx, cy, 30.0).has_value());
}

TEST_CASE("burgers: a dislocation on the 60 degree plane has b along a2", "[lattice][experiments][defects]") {
    // the Volterra field rotated by 60°: b = a2, slip plane along 60°
    const Crystal ref = crystal(41, 41);
    const double cx = 20.25, cy = 20.5 * kRowSpacing, t = std::numbers::pi / 3;
    Crystal rot = ref, c = ref;
    for (std::size_t i = 0; i < ref.x.size(); ++i) {  // reference positions in the rotated frame
        const double X = ref.x[i] - cx, Y = ref.y[i] - cy;
        rot.x[i] = std::cos(t) * X + std::sin(t) * Y, rot.y[i] = -std::sin(t) * X + std::cos(t) * Y;
    }
    Crystal u = rot;
    add_edge_dislocation(u, rot, 1.0, 0.0, 0.0);
    for (std::size_t i = 0; i < ref.x.size(); ++i) {
        const double ux = u.x[i] - rot.x[i], uy = u.y[i] - rot.y[i];
        c.x[i] += std::cos(t) * ux - std::sin(t) * uy, c.y[i] += std::sin(t) * ux + std::cos(t) * uy;
    }
    const auto d = burgers_analysis(c.x, c.y).dislocations();
    REQUIRE(d.size() == 1);
    CHECK(d[0].n1 == 0);
    CHECK(d[0].n2 == 1);
    CHECK(std::atan2(d[0].by, d[0].bx) == Approx(t).epsilon(1e-12));
    CHECK(std::hypot(d[0].x - cx, d[0].y - cy) < 1.0);
}

TEST_CASE("burgers: a strained and rotated perfect crystal has no dislocation", "[lattice][experiments][defects]") {
    Crystal c = crystal(31, 31);
    // F = R(20°) · [[1.05, 0.10], [0, 0.88]]: 5 % stretch, 12 % compression (the Taylor nose's), shear 0.1
    const double t = 20.0 * std::numbers::pi / 180.0;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        const double X = 1.05 * c.x[i] + 0.10 * c.y[i], Y = 0.88 * c.y[i];
        c.x[i] = std::cos(t) * X - std::sin(t) * Y, c.y[i] = std::sin(t) * X + std::cos(t) * Y;
    }
    const auto a = burgers_analysis(c.x, c.y);
    CHECK(a.regions.empty());          // no closed defect region at all (the hull's slivers are open)
    CHECK(a.max_rotation == Approx(t).margin(0.1));
    const auto b = burgers_circuit(c.x, c.y, c.x[15 * 31 + 15], c.y[15 * 31 + 15], 8.0);
    REQUIRE(b.has_value());
    CHECK(b->n1 == 0);
    CHECK(b->n2 == 0);
    CHECK(b->bonds > 30);  // a ring of about 2π · 8 / r0 bonds
}

TEST_CASE("burgers: a dipole gives two opposite b and a circuit around both closes", "[lattice][experiments][defects]") {
    const Crystal ref = crystal(51, 41);
    Crystal c = ref;
    const double y0 = 20.5 * kRowSpacing, x1 = 15.25, x2 = 33.25;  // same glide plane, 18 r0 apart
    add_edge_dislocation(c, ref, 1.0, x1, y0);
    add_edge_dislocation(c, ref, -1.0, x2, y0);
    auto d = burgers_analysis(c.x, c.y).dislocations();
    REQUIRE(d.size() == 2);
    if (d[0].x > d[1].x) std::swap(d[0], d[1]);
    CHECK(d[0].n1 == 1);
    CHECK(d[1].n1 == -1);
    CHECK(d[0].n2 == 0);
    CHECK(d[1].n2 == 0);
    CHECK(std::hypot(d[0].x - x1, d[0].y - y0) < 1.0);
    CHECK(std::hypot(d[1].x - x2, d[1].y - y0) < 1.0);
    const auto both = burgers_circuit(c.x, c.y, 0.5 * (x1 + x2), y0, 13.0);
    REQUIRE(both.has_value());
    CHECK(both->n1 == 0);
    CHECK(both->n2 == 0);
    CHECK(both->regions_enclosed >= 2);
    const auto one = burgers_circuit(c.x, c.y, x2, y0, 4.0);
    REQUIRE(one.has_value());
    CHECK(one->n1 == -1);
}

TEST_CASE("burgers: a vacancy is a closed defect region without a Burgers vector", "[lattice][experiments][defects]") {
    const Crystal c = crystal(21, 21, 10 * 21 + 10);
    const auto a = burgers_analysis(c.x, c.y);
    REQUIRE(a.regions.size() == 1);
    CHECK(a.regions[0].n1 == 0);
    CHECK(a.regions[0].n2 == 0);
    CHECK(a.regions[0].circuit_bonds == 6);  // the hexagon of its six neighbours
    CHECK(std::hypot(a.regions[0].x - 10.0, a.regions[0].y - 10 * kRowSpacing) < 0.5);
    CHECK(a.dislocations().empty());
}

TEST_CASE("burgers: thermal noise of a hot crystal makes no dislocation", "[lattice][experiments][defects]") {
    // Gaussian displacements of σ = 0.07 r0 per component: the harmonic estimate at k_B T = 1.04 ε (≈ 6000 K in the
    // tungsten preset, the hottest Taylor map): <u_x²> = k_B T / (3 V''(r0)) with V''(r0) = 72 ε/r0² (LJ), σ = 0.069 r0.
    // Some bonds then stretch past 1.3 r0 (b = 0 regions); none may read as a dislocation.
    constexpr double kSigma = 0.07;
    Crystal c = crystal(41, 41);
    for (std::uint64_t realization = 0; realization < 5; ++realization) {
        Crystal n = c;
        brittle::RandomStream rs(2026, realization, 0);
        for (std::size_t i = 0; i < n.x.size(); ++i) n.x[i] += kSigma * rs.normal(), n.y[i] += kSigma * rs.normal();
        const auto a = burgers_analysis(n.x, n.y);
        CHECK(a.dislocations().empty());
        const auto b = burgers_circuit(n.x, n.y, 20.0, 20 * kRowSpacing, 12.0);
        REQUIRE(b.has_value());
        CHECK(b->n1 == 0);
        CHECK(b->n2 == 0);
    }
}
