// The defect detector of Fig. 3.8 (lattice/experiments/Defects.hpp; docs/equations/md_experiments.md M11):
// no defect atoms in a perfect triangular crystal (its surface atoms are not interior), the six
// 5-fold neighbours of a vacancy, the neighbours of a vacancy pair, and the 5–7 core of an edge
// dislocation built from the isotropic Volterra displacement field (Hirth & Lothe, eq. 3-45).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "brittle/lattice/experiments/Defects.hpp"
#include "brittle/lattice/experiments/TaylorImpact.hpp"

using namespace brittle::lattice;

namespace {

constexpr double kRowSpacing = 0.8660254037844386;  // √3/2 r0

struct Crystal {
    std::vector<double> x, y;
};

/// nx × ny triangular crystal, spacing r0 = 1, odd rows shifted by 1/2; atoms listed in `skip` are left out.
Crystal crystal(int nx, int ny, const std::vector<int>& skip = {}) {
    Crystal c;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const int id = j * nx + i;
            bool gone = false;
            for (int s : skip) gone = gone || s == id;
            if (gone) continue;
            c.x.push_back(i + 0.5 * (j % 2));
            c.y.push_back(j * kRowSpacing);
        }
    return c;
}

double dist(const Crystal& c, int i, double px, double py) { return std::hypot(c.x[i] - px, c.y[i] - py); }

}  // namespace

TEST_CASE("defects: a perfect triangular crystal has none and its surface atoms are not interior", "[lattice][experiments][defects]") {
    const Crystal c = crystal(21, 21);
    CHECK(find_defects(c.x, c.y).empty());
    const auto n = coordination_numbers(c.x, c.y, DefectCriteria{}.cutoff);
    const auto in = interior_atoms(c.x, c.y, DefectCriteria{});
    int interior = 0;
    for (std::size_t i = 0; i < n.size(); ++i) {
        interior += in[i];
        if (in[i]) CHECK(n[i] == 6);
    }
    CHECK(interior == 19 * 19);  // all but the outermost ring of atoms
}

TEST_CASE("defects: a vacancy gives its six neighbours, 5-fold", "[lattice][experiments][defects]") {
    const int nx = 21, ny = 21, gone = 10 * nx + 10;  // (10, 10): even row, x = 10
    const Crystal c = crystal(nx, ny, {gone});
    const auto d = find_defects(c.x, c.y);
    REQUIRE(d.size() == 6);
    for (const auto& a : d) {
        CHECK(a.coordination == 5);
        CHECK(dist(c, a.index, 10.0, 10 * kRowSpacing) == Approx(1.0).epsilon(1e-12));
    }
}

TEST_CASE("defects: a vacancy pair gives the atoms around it", "[lattice][experiments][defects]") {
    const int nx = 21, ny = 21;
    const Crystal c = crystal(nx, ny, {10 * nx + 10, 10 * nx + 11});  // two neighbours along x
    const auto d = find_defects(c.x, c.y);
    // the 8 atoms that border the pair: two touch both (4-fold), six touch one (5-fold)
    REQUIRE(d.size() == 8);
    int four = 0;
    for (const auto& a : d) {
        four += a.coordination == 4;
        CHECK((a.coordination == 4 || a.coordination == 5));
        CHECK(dist(c, a.index, 10.5, 10 * kRowSpacing) < 2.0);
    }
    CHECK(four == 2);
}

TEST_CASE("defects: an edge dislocation shows its core and nothing else", "[lattice][experiments][defects]") {
    // isotropic Volterra edge dislocation, Burgers vector b = r0 along x, core between atoms
    // (Hirth & Lothe 1982, eq. 3-45), ν = 1/3 (the triangular lattice's plane-stress value)
    Crystal c = crystal(41, 41);
    const double b = 1.0, nu = 1.0 / 3.0, cx = 20.25, cy = 20.5 * kRowSpacing;
    for (std::size_t i = 0; i < c.x.size(); ++i) {
        const double X = c.x[i] - cx, Y = c.y[i] - cy, r2 = X * X + Y * Y;
        const double ux = b / (2 * std::numbers::pi) * (std::atan2(Y, X) + X * Y / (2 * (1 - nu) * r2));
        const double uy = -b / (2 * std::numbers::pi) * ((1 - 2 * nu) / (4 * (1 - nu)) * std::log(r2) + (X * X - Y * Y) / (4 * (1 - nu) * r2));
        c.x[i] += ux, c.y[i] += uy;
    }
    const auto d = find_defects(c.x, c.y);
    // the unrelaxed Volterra core: two 5-fold atoms beside it (the would-be 7th neighbour of the
    // 5–7 pair sits at 1.32 r0, just beyond the cutoff until the core relaxes); the crystal's own
    // boundary (where the slip step of the cut meets it) is left out of the check
    int core = 0, five = 0;
    for (const auto& a : d) {
        const double xi = c.x[a.index], yi = c.y[a.index];
        const bool inner = xi > 3.0 && xi < 37.0 && yi > 3.0 && yi < 40 * kRowSpacing - 3.0;
        if (!inner) continue;
        CHECK(dist(c, a.index, cx, cy) < 2.0);
        ++core;
        five += a.coordination == 5;
    }
    CHECK(core >= 2);
    CHECK(core <= 4);
    CHECK(five >= 2);
}

TEST_CASE("defects: the Taylor run records defect frames and a slow elastic impact makes none", "[lattice][experiments][defects]") {
    // 9 × 41 at 0.01 C_L for 0.5 L0/C_L: the strain v/C_L = 1 % stays elastic, no dislocation
    TaylorConfig c;
    c.nx = 9, c.ny = 41, c.v_over_CL = 0.01, c.t_end_over_transit = 0.5;
    c.gauges = false;
    c.samples = 10;
    c.defect_frames = 4;
    const TaylorResult r = run_taylor(c);
    REQUIRE(r.defect_counts.size() == 4);
    REQUIRE(r.defect_times.size() == 4);
    for (auto n : r.defect_counts) CHECK(n == 0);
    REQUIRE(r.dislocation_counts.size() == 4);
    for (auto n : r.dislocation_counts) CHECK(n == 0);  // no Burgers vector anywhere (M12)
    CHECK(r.defect_times.back() == Approx(0.5 * r.L0 / kLjCL).margin(2 * c.md.dt));
}
