// Lateral periodicity of the lattice engine (§3.2 c; docs/equations/lattice_periodic.md
// PB1–PB5): stress-free start, seam links, minimum-image contacts, translation invariance,
// plane-wave uniformity, momentum, checkpoints, the periodic concrete impact and the
// validation of the width.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "LatticeTestConfigs.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/experiments/ConcreteImpact.hpp"

using namespace brittle;
using namespace brittle::lattice;
namespace fs = std::filesystem;

namespace {

/// Minimum image of dx on period L (PB2), written independently of the engine.
double mi(double dx, double L) { return dx - L * std::round(dx / L); }

/// Links whose ends sit more than half a period apart in raw x: the seam links (PB1).
bool crosses_seam(const Geometry& g, std::size_t l) {
    return std::abs(g.x[g.link_j[l]] - g.x[g.link_i[l]]) > 0.5 * g.period_x;
}

double max_abs(std::span<const double> v) {
    double m = 0.0;
    for (double a : v) m = std::max(m, std::abs(a));
    return m;
}

/// The quick periodic concrete impact (21 × (19 + 39)) at `v` C_L over 1.5 target transits.
ConcreteImpactConfig periodic_concrete(double v) {
    ConcreteImpactConfig c = brittle::lattice::testing::quick_book_concrete();
    c.lattice.periodic_x = true;
    c.rollers = false;
    c.t_end_over_transit = 1.5;
    c.v_over_CL = v;
    return c;
}

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

LatticeParams periodic_params(int nx, int ny) {
    LatticeParams p;
    p.nx = nx;
    p.ny = ny;
    p.alpha_l = 0.2;  // the concrete lattice of §3.2
    p.beta_l = 0.6;
    p.periodic_x = true;
    return p;
}

}  // namespace

TEST_CASE("periodic: an ideal and a disordered periodic strip are stress-free and stay at rest", "[lattice][periodic]") {
    const int nx = 12, ny = 10;
    const Geometry ideal = make_ideal_lattice(nx, ny, 50.0, true);
    REQUIRE(ideal.period_x == nx);
    // PB1: every row closes: one row seam per row, one diagonal seam per pair of rows
    std::size_t seam = 0;
    for (std::size_t l = 0; l < ideal.links(); ++l) {
        if (!crosses_seam(ideal, l)) continue;
        ++seam;
        CHECK(ideal.link_r0[l] == Approx(1.0).margin(1e-14));  // λ̄ = 1 across the seam as inside
    }
    CHECK(seam == static_cast<std::size_t>(2 * ny - 1));
    CHECK(ideal.links() == static_cast<std::size_t>(nx * ny + 2 * nx * (ny - 1)));  // 3 links per particle but the top row's
    // coordination 6 for every particle off the top and bottom rows (no lateral edge left)
    std::vector<int> z(ideal.size(), 0);
    for (std::size_t l = 0; l < ideal.links(); ++l) ++z[ideal.link_i[l]], ++z[ideal.link_j[l]];
    for (int i = nx; i < nx * (ny - 1); ++i) REQUIRE(z[i] == 6);

    for (const bool disordered : {false, true}) {
        LatticeParams p = periodic_params(nx, ny);
        const Geometry g = disordered ? make_disordered_lattice(p, 7, 0) : ideal;
        if (disordered) {
            // the generator measures the seam links with their real (minimum-image) length
            std::size_t s = 0;
            for (std::size_t l = 0; l < g.links(); ++l) {
                if (g.link_state[l] == LinkState::contact_only || !crosses_seam(g, l)) continue;
                ++s;
                const double dx = mi(g.x[g.link_j[l]] - g.x[g.link_i[l]], g.period_x), dy = g.y[g.link_j[l]] - g.y[g.link_i[l]];
                CHECK(g.link_r0[l] == Approx(std::hypot(dx, dy)).epsilon(1e-14));
                CHECK(g.link_r0[l] >= p.alpha_l);  // Fig. 2.4a: λ ∈ [α λ̄, (2 − α) λ̄]
                CHECK(g.link_r0[l] <= 2.0 - p.alpha_l);
            }
            CHECK(s >= static_cast<std::size_t>(2 * ny - 1));
        }
        Engine e(g, p, 0.01);
        INFO("disordered " << disordered);
        // stress-free start: |f| at round-off of k̄ λ̄ = 50
        CHECK(max_abs(e.fx()) < 1e-12);
        CHECK(max_abs(e.fy()) < 1e-12);
        for (int k = 0; k < 200; ++k) e.step();
        CHECK(max_abs(e.vx()) < 1e-12);
        CHECK(max_abs(e.vy()) < 1e-12);
        CHECK(e.broken_links().empty());
    }
}

TEST_CASE("periodic: a link across the seam has the rest length and force law of an interior link", "[lattice][periodic]") {
    const int nx = 10, ny = 6;
    const Geometry g = make_ideal_lattice(nx, ny, 50.0, true);
    LatticeParams p = periodic_params(nx, ny);
    p.breaking = false;
    Engine e(g, p, 0.01);
    // a uniform deformation that keeps the period: stretch in y by 0.5 %, simple shear 0.3 %
    for (std::size_t i = 0; i < e.size(); ++i) {
        e.mutable_x()[i] += 0.003 * g.y[i];
        e.mutable_y()[i] *= 1.005;
    }
    e.compute_forces();
    // every pair force depends on the branch vector only: seam pairs equal interior pairs
    struct Pair { double dx, dy, f; bool seam; };
    std::vector<Pair> pairs;
    e.visit_pairs([&](const PairView& v) {
        // the branch vector up to its sign (a row seam runs from column 0 to nx − 1: dx = −1)
        const double sgn = (v.dy < -1e-12 || (std::abs(v.dy) <= 1e-12 && v.dx < 0.0)) ? -1.0 : 1.0;
        if (v.link >= 0) pairs.push_back({sgn * v.dx, sgn * v.dy, v.force, crosses_seam(g, static_cast<std::size_t>(v.link))});
    });
    std::size_t matched = 0;
    for (const auto& s : pairs) {
        if (!s.seam) continue;
        for (const auto& q : pairs) {
            if (q.seam || std::abs(q.dx - s.dx) > 1e-9 || std::abs(q.dy - s.dy) > 1e-9) continue;
            CHECK(s.f == Approx(q.f).epsilon(1e-10));
            if (std::abs(s.dy) > 0.1) CHECK(std::abs(s.f) > 0.01);  // diagonals carry f ≈ k ε ≈ 0.2 (horizontals none)
            ++matched;
            break;
        }
    }
    CHECK(matched == static_cast<std::size_t>(2 * ny - 1));
    // the row ends feel the same net force as the middle of their row (no lateral edge)
    for (int r = 0; r < ny; ++r)
        for (int c : {0, nx - 1}) {
            const std::size_t i = static_cast<std::size_t>(r * nx + c), m = static_cast<std::size_t>(r * nx + nx / 2);
            CHECK(e.fx()[i] == Approx(e.fx()[m]).margin(1e-10));
            CHECK(e.fy()[i] == Approx(e.fy()[m]).margin(1e-10));
        }
    // the break criterion sees the seam too: at 1 % stretch in y every non-horizontal link breaks (ε_cr = 0.1 %)
    LatticeParams pb = periodic_params(nx, ny);
    Engine b(g, pb, 0.01);
    for (std::size_t i = 0; i < b.size(); ++i) b.mutable_y()[i] *= 1.01;
    b.compute_forces();
    std::size_t diagonal = 0, broken = 0;
    for (std::size_t l = 0; l < b.links(); ++l) {
        if (g.link_j[l] / nx == g.link_i[l] / nx) {
            CHECK(b.link_state(l) == LinkState::intact);  // horizontal, row seam included
            continue;
        }
        ++diagonal;
        broken += b.link_state(l) == LinkState::broken;
    }
    CHECK(diagonal == static_cast<std::size_t>(2 * nx * (ny - 1)));
    CHECK(broken == diagonal);
}

TEST_CASE("periodic: cell-list contacts across the seam equal a brute-force minimum-image search", "[lattice][periodic]") {
    LatticeParams p = periodic_params(16, 60);
    p.breaking = false;
    Geometry g = make_disordered_lattice(p, 5, 1);
    for (std::size_t i = 0; i < g.size(); ++i) {  // displacements after the rest lengths: close pairs appear
        RandomStream rs(3, 0, i);
        g.x[i] += rs.normal(0.0, 0.25);
        g.y[i] += rs.normal(0.0, 0.25);
    }
    const Engine e(g, p, 0.001);
    std::vector<std::vector<int>> linked(e.size());
    for (std::size_t l = 0; l < e.links(); ++l) {
        linked[e.link_i(l)].push_back(e.link_j(l));
        linked[e.link_j(l)].push_back(e.link_i(l));
    }
    std::size_t brute = 0, across = 0;
    for (std::size_t i = 0; i < e.size(); ++i)
        for (std::size_t j = i + 1; j < e.size(); ++j) {
            const double raw = e.x()[j] - e.x()[i], dx = mi(raw, g.period_x), dy = e.y()[j] - e.y()[i];
            if (dx * dx + dy * dy >= 1.0) continue;
            if (std::find(linked[i].begin(), linked[i].end(), static_cast<int>(j)) != linked[i].end()) continue;
            ++brute;
            across += std::abs(raw) > 0.5 * g.period_x;
        }
    INFO("brute-force contacts " << brute << ", across the seam " << across);
    CHECK(across > 0);
    CHECK(e.active_contacts() == brute);
}

TEST_CASE("periodic: a lattice shifted by s in x has the same forces", "[lattice][periodic]") {
    LatticeParams p = periodic_params(16, 12);
    p.breaking = false;
    Geometry g = make_disordered_lattice(p, 11, 0);
    for (std::size_t i = 0; i < g.size(); ++i) {  // pre-stress and close pairs (contacts) after the rest lengths
        RandomStream rs(4, 0, i);
        g.x[i] += rs.normal(0.0, 0.15);
        g.y[i] += rs.normal(0.0, 0.15);
    }
    const Engine a(g, p, 0.001);
    REQUIRE(a.active_contacts() > 0);
    REQUIRE(max_abs(a.fx()) > 1.0);
    // shifts inside a cell, across half the period, a whole period, and backwards
    for (const double s : {0.37, 8.5, 16.0, -7.3}) {
        Geometry h = g;
        for (double& x : h.x) x += s;
        const Engine b(h, p, 0.001);
        INFO("shift " << s);
        CHECK(b.active_contacts() == a.active_contacts());
        double d = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i)
            d = std::max({d, std::abs(a.fx()[i] - b.fx()[i]), std::abs(a.fy()[i] - b.fy()[i])});
        CHECK(d < 1e-10);  // round-off of x + s (|x| ≤ 24) times k̄ = 50
    }
}

TEST_CASE("periodic: a plane wave stays laterally uniform and conserves momentum", "[lattice][periodic]") {
    const int nx = 16, ny = 80, slab = 10;
    const double v0 = 0.05 * 7.5;  // 5 % of C_L = 7.5 (k̄ = 50)
    auto run = [&](bool periodic, double& spread, double& dpx, double& dpy) {
        LatticeParams p;
        p.nx = nx;
        p.ny = ny;
        p.breaking = false;
        p.periodic_x = periodic;
        const Geometry g = make_ideal_lattice(nx, ny, p.k_mean, periodic);
        Engine e(g, p, 0.02);
        for (std::size_t i = 0; i < e.size(); ++i) e.mutable_vy()[i] = static_cast<int>(i) / nx < slab ? v0 : 0.0;
        double px0 = 0, py0 = 0;
        for (std::size_t i = 0; i < e.size(); ++i) px0 += e.vx()[i], py0 += e.vy()[i];
        for (int k = 0; k < 250; ++k) e.step();  // t = 5: the front at ≈ 37 of 68 l_c
        // σ_y per column: Σ f dy²/r of the pairs whose lower end sits in the column (2.10)
        std::vector<double> col(static_cast<std::size_t>(nx), 0.0);
        e.visit_pairs([&](const PairView& v) { col[static_cast<std::size_t>(v.i % nx)] += v.force * v.dy * v.dy / v.r; });
        const double mx = max_abs(col), mn = *std::min_element(col.begin(), col.end()), mxv = *std::max_element(col.begin(), col.end());
        spread = (mxv - mn) / mx;
        double px = 0, py = 0;
        for (std::size_t i = 0; i < e.size(); ++i) px += e.vx()[i], py += e.vy()[i];
        dpx = std::abs(px - px0) / py0;
        dpy = std::abs(py - py0) / py0;
    };
    double spread, dpx, dpy;
    run(true, spread, dpx, dpy);
    INFO("periodic: column spread of sigma_y " << spread << ", momentum drift x " << dpx << " y " << dpy);
    CHECK(spread < 1e-9);  // translation symmetry by one column: equal up to round-off
    CHECK(dpx < 1e-12);    // Newton's third law with the minimum image: momentum to round-off
    CHECK(dpy < 1e-12);
    // the same strip with free lateral edges is not uniform (the test can tell)
    double free_spread, fx, fy;
    run(false, free_spread, fx, fy);
    INFO("free edges: column spread " << free_spread);
    CHECK(free_spread > 1e-3);
}

TEST_CASE("periodic: export/import of the engine state resumes byte-identically", "[lattice][periodic]") {
    LatticeParams p = periodic_params(12, 16);
    p.eps_cr = 0.001;
    const Geometry g = make_disordered_lattice(p, 2, 0);
    Engine a(g, p, 0.01);
    for (std::size_t i = 0; i < a.size(); ++i) a.mutable_vy()[i] = static_cast<int>(i) / p.nx < 4 ? 0.8 : 0.0;  // breaks links
    for (int k = 0; k < 100; ++k) a.step();
    Engine b(g, p, 0.01);
    b.import_state(a.export_state());
    for (int k = 0; k < 100; ++k) a.step(), b.step();
    CHECK(!a.broken_links().empty());
    CHECK(a.x() == b.x());
    CHECK(a.y() == b.y());
    CHECK(a.vx() == b.vx());
    CHECK(a.broken_links() == b.broken_links());
    // a non-periodic engine refuses the periodic state (the seam links differ)
    LatticeParams q = p;
    q.periodic_x = false;
    Engine c(make_disordered_lattice(q, 2, 0), q, 0.01);
    CHECK_THROWS_AS(c.import_state(a.export_state()), Error);
}

TEST_CASE("periodic: the concrete impact periodic keeps the centre of mass at rest within the energy guard",
          "[lattice][periodic][concrete]") {
    ConcreteImpactConfig c = periodic_concrete(0.24);
    // v → 0: stress-free start across the seam too, nothing breaks
    c.v_over_CL = 1e-6;
    CHECK(run_concrete_impact(c).broken_links == 0);
    c.v_over_CL = 0.24;
    const ConcreteImpactResult r = run_concrete_impact(c);  // the engine's energy guard (2 %) throws otherwise
    const double vP = 0.24 * ReducedConstants::make(50.0).C_L;
    const double scale = vP * static_cast<double>(r.particles);
    CHECK(std::abs(r.history.front().momentum_y) < 1e-12 * scale);
    CHECK(std::abs(r.momentum_y) < 1e-9 * scale);  // no roller, no external force: Σ m v_y stays 0
    for (const auto& s : r.history) {
        const double e = s.kinetic + s.potential + s.broken_energy;
        REQUIRE(std::abs(e - r.kinetic0) < 0.02 * r.kinetic0);  // Guards::max_energy_error
    }
    CHECK(r.broken_links > 0);
}

TEST_CASE("periodic: a periodic concrete impact stopped at a sample point resumes bit-identically", "[lattice][periodic][checkpoint]") {
    namespace fs = std::filesystem;
    ConcreteImpactConfig c = periodic_concrete(0.24);
    c.samples = 40;
    const fs::path d = fs::temp_directory_path() / "brittle_periodic_test_resume";
    fs::remove_all(d);
    fs::create_directories(d / "full");
    fs::create_directories(d / "resumed");
    const ConcreteImpactResult full = lattice::testing::run_concrete_into(c, d / "full");
    REQUIRE(full.broken_links > 0);
    RunControl h;
    h.checkpoint.dir = d / "ckpt";
    h.checkpoint.every_steps = 50;
    h.checkpoint.note = [](const std::string&) {};
    int polls = 0;
    h.stop_requested = [&polls] { return ++polls == 17; };  // a sample point in the middle, after breaks began
    REQUIRE(lattice::testing::run_concrete_into(c, d / "resumed", h).stop_reason == run::StopReason::interrupted);
    RunControl again;
    again.checkpoint.dir = d / "ckpt";
    again.checkpoint.resume = true;
    const ConcreteImpactResult resumed = lattice::testing::run_concrete_into(c, d / "resumed", again);
    CHECK(resumed.resumed_from_step > 0);
    for (const char* f : {"history.csv", "profile.csv", "particles.csv", "broken_links.csv"}) {
        INFO(f);
        CHECK(slurp(d / "resumed" / f) == slurp(d / "full" / f));
    }
    CHECK(std::memcmp(&resumed.damage, &full.damage, sizeof(double)) == 0);
    // the rollers' configuration does not take the periodic checkpoint (configuration hash)
    ConcreteImpactConfig rollers = c;
    rollers.lattice.periodic_x = false;
    rollers.rollers = true;
    CHECK_THROWS_AS(run_concrete_impact(rollers, again), CheckpointError);
    fs::remove_all(d);
}

TEST_CASE("periodic: a width that cannot be periodic is refused", "[lattice][periodic][config]") {
    CHECK_THROWS_AS(make_ideal_lattice(kMinPeriodicColumns - 1, 4, 50.0, true), Error);
    CHECK_NOTHROW(make_ideal_lattice(kMinPeriodicColumns, 4, 50.0, true));
    // a period shorter than 3 contact cut-offs (λ̄ + skin) for the engine's cell list
    Geometry g = make_ideal_lattice(kMinPeriodicColumns, 4, 50.0, true);
    LatticeParams p = periodic_params(kMinPeriodicColumns, 4);
    p.contact_skin = 2.0;  // 3 × 3 = 9 > 8
    CHECK_THROWS_AS(Engine(g, p, 0.01), Error);
    // the scene: too few columns, and rollers together with periodicity
    Scene narrow = Scene::parse("experiment = \"concrete_impact\"\n[lattice]\nnx = 6\nperiodic_x = true\n", "narrow.toml");
    CHECK_THROWS_AS(read_concrete_impact_config(narrow), ConfigError);
    Scene both = Scene::parse("experiment = \"concrete_impact\"\n[lattice]\nperiodic_x = true\n[impact]\nrollers = true\n", "both.toml");
    CHECK_THROWS_AS(read_concrete_impact_config(both), ConfigError);
    Scene good = Scene::parse("experiment = \"concrete_impact\"\n[lattice]\nperiodic_x = true\n", "good.toml");
    const ConcreteImpactConfig c = read_concrete_impact_config(good);
    CHECK(c.lattice.periodic_x);
    CHECK_FALSE(c.rollers);
}
