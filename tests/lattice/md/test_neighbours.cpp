// md: Verlet list over the cell list against the O(N²) reference; MD on the Engine.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"

using namespace brittle::lattice;
using namespace brittle::lattice::md;

namespace {
/// The O(N²) reference (tests only): every pair by minimum image, forces by Shifted<LJ>.
struct Brute {
    std::set<std::pair<int, int>> pairs;
    std::vector<double> fx, fy;
    double energy = 0;
};
template <class P = LennardJones>
Brute brute_force(const Engine& e, const Box& box, double rc, P pot = P{}) {
    Brute b;
    const std::size_t n = e.size();
    b.fx.assign(n, 0.0);
    b.fy.assign(n, 0.0);
    const Shifted s(pot, rc);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            double dx = e.x()[j] - e.x()[i], dy = e.y()[j] - e.y()[i];
            box.minimum_image(dx, dy);
            const double r = std::hypot(dx, dy);
            if (r >= rc) continue;
            b.pairs.insert({static_cast<int>(i), static_cast<int>(j)});
            const double fr = s.force(r) / r;
            b.fx[i] -= fr * dx;
            b.fy[i] -= fr * dy;
            b.fx[j] += fr * dx;
            b.fy[j] += fr * dy;
            b.energy += s.energy(r);
        }
    return b;
}

void jiggle(Engine& e, double amp, std::uint64_t seed) {
    for (std::size_t i = 0; i < e.size(); ++i) {
        brittle::RandomStream rs(seed, 1, i);
        e.mutable_x()[i] += rs.uniform(-amp, amp);
        e.mutable_y()[i] += rs.uniform(-amp, amp);
    }
}

template <class P = LennardJones>
void compare(Engine& e, const PairTerm& t, double rc, P pot = P{}) {
    e.compute_forces();
    const Brute b = brute_force(e, t.box(), rc, pot);
    std::set<std::pair<int, int>> got;
    e.visit_pairs([&](const PairView& p) { got.insert({std::min(p.i, p.j), std::max(p.i, p.j)}); });
    CHECK(got == b.pairs);
    double maxdf = 0, maxf = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        maxdf = std::max({maxdf, std::abs(e.fx()[i] - b.fx[i]), std::abs(e.fy()[i] - b.fy[i])});
        maxf = std::max({maxf, std::abs(b.fx[i]), std::abs(b.fy[i])});
    }
    CHECK(maxdf <= 1e-10 * (1.0 + maxf));  // same pairs, other summation order: roundoff only
    CHECK(e.potential_energy() == Approx(b.energy).epsilon(1e-11));
}
}  // namespace

TEST_CASE("md neighbour list: same pairs and forces as the O(N^2) reference, periodic and free", "[md]") {
    for (int periodic = 0; periodic < 2; ++periodic) {
        Crystal c = triangular_crystal(14, 12, 1.0, periodic != 0, periodic != 0);
        Engine e(c.geometry, md_params(), 0.002);
        jiggle(e, 0.08, 7);
        auto t = attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, c.box, 0.3);
        compare(e, *t, kLammpsLjCutoff);
        // move by less than skin/2: no rebuild, still exact; then more: rebuilt, exact
        const int r0 = t->list().rebuilds();
        jiggle(e, 0.05, 8);
        compare(e, *t, kLammpsLjCutoff);
        CHECK(t->list().rebuilds() == r0);
        jiggle(e, 0.3, 9);
        compare(e, *t, kLammpsLjCutoff);
        CHECK(t->list().rebuilds() > r0);
        if (periodic) {
            // unwrapped coordinates: shift a whole row of atoms by one box length in x
            for (std::size_t i = 0; i < 14; ++i) e.mutable_x()[i] += c.box.ax;
            compare(e, *t, kLammpsLjCutoff);
        }
    }
}

TEST_CASE("md neighbour list: small periodic cells (one or two cells per axis) and an oblique cell", "[md]") {
    // widths just above 2 (r_c + skin): one or two cells per axis, each pair found once
    Crystal c = triangular_crystal(6, 6, 1.0, true, true);
    Engine e(c.geometry, md_params(), 0.002);
    jiggle(e, 0.05, 3);
    auto t = attach_pair_term(e, LennardJones{}, 2.0, c.box, 0.2);
    compare(e, *t, 2.0);
    // oblique cell: a = (6, 0), b = (3, 3√3)·(6/6): the triangular lattice's own cell
    Crystal o = triangular_crystal(6, 6, 1.0, false, false);
    Box ob{6.0, 0.0, 3.0, 3.0 * std::sqrt(3.0), true, true};
    for (std::size_t i = 0; i < o.geometry.size(); ++i) {  // put the atoms on the oblique lattice
        const int q = static_cast<int>(i % 6), r = static_cast<int>(i / 6);
        o.geometry.x[i] = q + 0.5 * r;
        o.geometry.y[i] = r * 0.5 * std::sqrt(3.0);
    }
    Engine e2(o.geometry, md_params(), 0.002);
    jiggle(e2, 0.05, 4);
    auto t2 = attach_pair_term(e2, LennardJones{}, 2.2, ob, 0.3);
    compare(e2, *t2, 2.2);
    // a periodic cell narrower than 2 (r_c + skin) is refused
    Crystal tiny = triangular_crystal(4, 4, 1.0, true, true);
    Engine e3(tiny.geometry, md_params(), 0.002);
    CHECK_THROWS_AS(attach_pair_term(e3, LennardJones{}, kLammpsLjCutoff, tiny.box, 0.3), brittle::Error);
}

TEST_CASE("md engine: LJ crystal in NVE conserves energy with velocity Verlet through the Engine", "[md]") {
    Crystal c = triangular_crystal(20, 20, 1.0, true, true);
    Engine e(c.geometry, md_params(), 0.004);
    thermalize(e, 0.05, 11);
    auto t = attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, c.box);
    e.reset_energy_reference();
    const double E0 = e.energies().total();
    double maxdev = 0;
    for (int s = 0; s < 2000; ++s) {
        e.step();
        if (s % 50 == 0) maxdev = std::max(maxdev, std::abs(e.energies().total() - E0));
    }
    // Verlet's energy oscillates with O((ω δt)²) of K: ω ≈ 30, δt = 0.004 → about 1e-2 K
    // = 1e-2 · 0.05 · 400 = 0.2; measured well below; no drift beyond it
    const double K = e.energies().kinetic;
    CHECK(K > 0.0);
    CHECK(maxdev < 0.01 * K);
    CHECK(t->list().rebuilds() >= 1);
    // the stability guard knows the pair term: ω_max from its Gershgorin rows
    CHECK(e.max_frequency_bound() > 20.0);
    CHECK(e.max_frequency_bound() < 60.0);
}

TEST_CASE("md pair term: Morse and Born-Mayer through the same list match the O(N^2) reference", "[md]") {
    Crystal c = triangular_crystal(12, 12, 1.0, true, false);  // periodic in x only: free top and bottom
    Engine e(c.geometry, md_params(), 0.002);
    jiggle(e, 0.06, 5);
    const Morse mo{1.3, 1.0, 5.0};
    auto t = attach_pair_term(e, mo, 2.0, c.box, 0.25);
    compare(e, *t, 2.0, mo);
    Engine e2(c.geometry, md_params(), 0.002);
    jiggle(e2, 0.06, 6);
    const BornMayer bm{50.0, 3.0};
    auto t2 = attach_pair_term(e2, bm, 1.8, c.box, 0.25);
    compare(e2, *t2, 1.8, bm);
}

TEST_CASE("md engine: results are bit-identical for 1 and 2 threads", "[md]") {
    std::vector<double> x[2];
    for (int t = 0; t < 2; ++t) {
        Crystal c = triangular_crystal(16, 16, 1.0, true, true);
        Engine e(c.geometry, md_params(), 0.01, t + 1);
        thermalize(e, 0.05, 3);
        attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, c.box);
        for (int s = 0; s < 60; ++s) e.step();
        x[t] = e.x();
    }
    CHECK(x[0] == x[1]);
}
