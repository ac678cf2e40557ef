// Engine: Newton's third law, energy conservation, time reversibility, wave speed,
// stiffness of the ideal lattice, cell-list contacts, stability guards, determinism.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Engine.hpp"

using namespace brittle;
using namespace brittle::lattice;

namespace {

LatticeParams small_params() {
    LatticeParams p;
    p.nx = 30;
    p.ny = 34;
    p.breaking = false;
    return p;
}

/// Random velocities (sd `v`) and displacements (sd `u`) from a Philox stream.
void perturb(Engine& e, double u, double v, std::uint64_t seed) {
    for (std::size_t i = 0; i < e.size(); ++i) {
        RandomStream rs(seed, 0, i);
        e.mutable_x()[i] += rs.normal(0.0, u);
        e.mutable_y()[i] += rs.normal(0.0, u);
        e.mutable_vx()[i] = rs.normal(0.0, v);
        e.mutable_vy()[i] = rs.normal(0.0, v);
    }
}

/// A 20 × 24 breaking lattice after 200 steps from random velocities (sd 0.3): links broken,
/// contacts active; the same on an engine of 1 thread and of 2.
std::pair<Engine, Engine> hot_lattice_on_1_and_2_threads() {
    LatticeParams p = small_params();
    p.breaking = true;
    p.nx = 20;
    p.ny = 24;
    const Geometry g = make_disordered_lattice(p, 3, 0);
    Engine a(g, p, 0.002, 1), b(g, p, 0.002, 2);
    perturb(a, 0.0, 0.3, 4);
    perturb(b, 0.0, 0.3, 4);
    for (int s = 0; s < 200; ++s) {
        a.step();
        b.step();
    }
    return {std::move(a), std::move(b)};
}
}  // namespace

TEST_CASE("lattice: disordered geometry respects the ranges of Fig. 2.4", "[lattice][geometry]") {
    LatticeParams p = small_params();
    p.alpha_l = 0.5;
    p.beta_l = 0.6;
    const Geometry g = make_disordered_lattice(p, 7, 3);
    std::size_t intact = 0;
    for (std::size_t l = 0; l < g.links(); ++l) {
        if (g.link_state[l] != LinkState::intact) continue;
        ++intact;
        CHECK(g.link_r0[l] >= p.alpha_l);
        CHECK(g.link_r0[l] <= 2.0 - p.alpha_l);
        CHECK(g.link_k[l] >= p.beta_l * p.k_mean);
        CHECK(g.link_k[l] <= (2.0 - p.beta_l) * p.k_mean);
    }
    // 3 links per particle minus the edges: 3 nx ny − 2 nx − 2 ny + 1 (ideal count)
    CHECK(intact == static_cast<std::size_t>(3 * p.nx * p.ny - 2 * p.nx - 2 * p.ny + 1));
    // deterministic in (seed, realization), different across realizations
    const Geometry g2 = make_disordered_lattice(p, 7, 3), g3 = make_disordered_lattice(p, 7, 4);
    CHECK(g.x == g2.x);
    CHECK(g.x != g3.x);
    // the initial state is stress-free: all forces vanish
    Engine e(g, p, 0.001);
    double fmax = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) fmax = std::max({fmax, std::abs(e.fx()[i]), std::abs(e.fy()[i])});
    CHECK(fmax < 1e-12);
}

TEST_CASE("lattice: Newton's third law — total force and torque vanish", "[lattice][engine]") {
    LatticeParams p = small_params();
    p.alpha_l = 0.3;
    const Geometry g = make_disordered_lattice(p, 1, 0);
    Engine e(g, p, 0.001);
    perturb(e, 0.05, 0.0, 11);  // large enough to close contacts and compress links
    e.compute_forces();
    double sx = 0, sy = 0, tq = 0, mag = 0;
    for (std::size_t i = 0; i < e.size(); ++i) {
        sx += e.fx()[i];
        sy += e.fy()[i];
        tq += e.x()[i] * e.fy()[i] - e.y()[i] * e.fx()[i];
        mag += std::abs(e.fx()[i]) + std::abs(e.fy()[i]);
    }
    INFO("sum |f| = " << mag << ", active contacts " << e.active_contacts());
    CHECK(mag > 1.0);
    CHECK(std::abs(sx) < 1e-12 * mag);
    CHECK(std::abs(sy) < 1e-12 * mag);
    CHECK(std::abs(tq) < 1e-10 * mag);
}

TEST_CASE("lattice: cell-list contacts equal a brute-force search", "[lattice][contacts]") {
    LatticeParams p = small_params();
    const Geometry g = make_disordered_lattice(p, 5, 1);
    Engine e(g, p, 0.001);
    perturb(e, 0.15, 0.0, 3);
    e.remove_particle(0);  // forces a rebuild at the next force evaluation
    e.compute_forces();
    // brute force over all pairs: never-linked (no link of any state) and r < λ̄
    std::vector<std::vector<int>> linked(e.size());
    for (std::size_t l = 0; l < e.links(); ++l) {
        linked[e.link_i(l)].push_back(e.link_j(l));
        linked[e.link_j(l)].push_back(e.link_i(l));
    }
    std::size_t brute = 0;
    for (std::size_t i = 1; i < e.size(); ++i)
        for (std::size_t j = i + 1; j < e.size(); ++j) {
            const double dx = e.x()[j] - e.x()[i], dy = e.y()[j] - e.y()[i];
            if (dx * dx + dy * dy >= 1.0) continue;
            if (std::find(linked[i].begin(), linked[i].end(), static_cast<int>(j)) != linked[i].end()) continue;
            ++brute;
        }
    INFO("brute-force contacts " << brute);
    CHECK(brute > 0);
    CHECK(e.active_contacts() == brute);
}

TEST_CASE("lattice: velocity Verlet conserves the energy of an intact elastic lattice", "[lattice][integrator]") {
    LatticeParams p = small_params();
    const Geometry g = make_disordered_lattice(p, 2, 0);
    const double dt = 0.005;
    Engine e(g, p, dt);
    perturb(e, 0.0, 0.05, 5);
    e.compute_forces();
    const double omega = e.max_frequency_bound();
    const double e0 = e.energies().total();
    double worst = 0.0;
    for (int s = 0; s < 4000; ++s) {
        e.step();
        worst = std::max(worst, std::abs(e.energies().total() - e0) / e0);
    }
    // Bound: velocity Verlet conserves a shadow energy H + O(δt²); for a harmonic mode the
    // relative oscillation of H is at most (ω δt)²/4 (exact result for the mode ω).  The
    // highest frequency is bounded by ω_G (Gershgorin); most energy sits in lower modes.
    const double bound = (omega * dt) * (omega * dt) / 4.0;
    INFO("max relative energy error " << worst << ", bound " << bound << ", omega_G " << omega);
    CHECK(worst < bound);
    CHECK(worst > 0.0);
    // no secular drift: the error after 4000 steps is of the size of the oscillation
    CHECK(std::abs(e.energies().total() - e0) / e0 < bound);
}

TEST_CASE("lattice: velocity Verlet is time reversible", "[lattice][integrator]") {
    LatticeParams p = small_params();
    p.alpha_l = 0.5;
    const Geometry g = make_disordered_lattice(p, 4, 0);
    Engine e(g, p, 0.002);
    perturb(e, 0.0, 0.2, 9);  // nonlinear regime: Born–Mayer compression and contacts
    e.compute_forces();
    const auto x0 = e.x(), y0 = e.y();
    for (int s = 0; s < 1000; ++s) e.step();
    double moved = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i) moved = std::max(moved, std::abs(e.x()[i] - x0[i]));
    for (std::size_t i = 0; i < e.size(); ++i) {
        e.mutable_vx()[i] = -e.vx()[i];
        e.mutable_vy()[i] = -e.vy()[i];
    }
    for (int s = 0; s < 1000; ++s) e.step();
    double err = 0.0;
    for (std::size_t i = 0; i < e.size(); ++i)
        err = std::max({err, std::abs(e.x()[i] - x0[i]), std::abs(e.y()[i] - y0[i])});
    INFO("max displacement " << moved << ", return error " << err);
    CHECK(moved > 0.05);
    CHECK(err < 1e-9);  // round-off only
}

TEST_CASE("lattice: ideal lattice wave speed C_L = 7.5 within 1 %", "[lattice][wave]") {
    // Piston at the left edge (velocity 0.01 C_L... in reduced units 0.01); arrival at a
    // probe column = first time its mean x-velocity reaches half the piston velocity.
    // The difference of two arrival times cancels the start-up offset.
    const int nx = 200, ny = 100;
    LatticeParams p;
    p.nx = nx;
    p.ny = ny;
    p.breaking = false;
    p.contacts = false;
    p.compression = CompressionKind::hooke;
    const Geometry g = make_ideal_lattice(nx, ny, p.k_mean);
    const double dt = 0.02, v = 0.01;
    Engine e(g, p, dt);
    Guards gd;
    gd.max_energy_error = std::numeric_limits<double>::infinity();  // the piston's work is not booked here
    e.set_guards(gd);
    for (int r = 0; r < ny; ++r) {
        const std::size_t i = static_cast<std::size_t>(r) * nx;
        e.inv_mass()[i] = 0.0;
        e.mutable_vx()[i] = v;
    }
    auto probe = [&](int c) {
        double s = 0.0;
        for (int r = 40; r < 60; ++r) s += e.vx()[static_cast<std::size_t>(r) * nx + c];
        return s / 20.0;
    };
    const int c1 = 50, c2 = 170;
    double t1 = -1, t2 = -1;
    while (t2 < 0 && e.time() < 40.0) {
        e.step();
        if (t1 < 0 && probe(c1) >= 0.5 * v) t1 = e.time();
        if (t2 < 0 && probe(c2) >= 0.5 * v) t2 = e.time();
    }
    REQUIRE(t1 > 0);
    REQUIRE(t2 > 0);
    const double c = (c2 - c1) / (t2 - t1);
    const ReducedConstants k = ReducedConstants::make(p.k_mean);
    INFO("measured C_L = " << c << " (theory " << k.C_L << ")");
    CHECK(k.C_L == Approx(7.5).epsilon(1e-15));
    CHECK(c == Approx(k.C_L).epsilon(0.01));
}

TEST_CASE("lattice: stiffness (2.11) of the ideal lattice gives E/C11 = 8/9 and nu = 1/3 (A9)", "[lattice][stiffness]") {
    LatticeParams p;
    p.nx = 60;
    p.ny = 70;
    const Geometry g = make_ideal_lattice(p.nx, p.ny, p.k_mean);
    Engine e(g, p, 0.001);
    const double cx = 0.5 * (g.xmin + g.xmax), cy = 0.5 * (g.ymin + g.ymax), R = 20.0;
    double c11 = 0, c22 = 0, c12 = 0;
    e.visit_pairs([&](const PairView& pv) {
        const double mx = 0.5 * (e.x()[pv.i] + e.x()[pv.j]) - cx, my = 0.5 * (e.y()[pv.i] + e.y()[pv.j]) - cy;
        if (mx * mx + my * my >= R * R || pv.state != LinkState::intact) return;
        const double nx = (e.x()[pv.j] - e.x()[pv.i]) / pv.r, ny = (e.y()[pv.j] - e.y()[pv.i]) / pv.r;
        const double b = (pv.tangent + pv.force / pv.r) * pv.r * pv.r;
        c11 += b * nx * nx * nx * nx;
        c22 += b * ny * ny * ny * ny;
        c12 += b * nx * nx * ny * ny;
    });
    const double area = 3.14159265358979323846 * R * R;
    const ReducedConstants k = ReducedConstants::make(p.k_mean);
    const double nu_eps = c12 / c11, e_eps = c11 * (1 - nu_eps * nu_eps);
    CHECK(e_eps / c11 == Approx(8.0 / 9.0).epsilon(0.01));
    CHECK(nu_eps == Approx(1.0 / 3.0).epsilon(0.01));
    CHECK(c22 / c11 == Approx(1.0).epsilon(0.01));  // isotropy (A7)
    // absolute value: the count of link midpoints in the disk fluctuates by O(R^{-4/3})
    CHECK(c11 / area == Approx(k.C11).epsilon(0.03));
    // E0 and nu0 (A8) and K0 from them
    CHECK(k.E0 == Approx(5.0 / 6.0 * k.C11).epsilon(1e-14));
    CHECK(k.nu0 == 0.25);
    CHECK(k.E_eps / k.C11 == Approx(8.0 / 9.0).epsilon(1e-14));
    CHECK(k.rho * k.C_L * k.C_L / k.K0 == Approx(1.8).epsilon(1e-14));  // β = 3(1−ν0)/(1+ν0)
}

TEST_CASE("lattice: a time step beyond the stability limit stops with a named error", "[lattice][guards]") {
    LatticeParams p = small_params();
    const Geometry g = make_disordered_lattice(p, 1, 0);
    Engine e(g, p, 0.2);
    perturb(e, 0.0, 0.01, 1);
    try {
        e.step();
        FAIL("no error");
    } catch (const NumericalError& err) {
        const std::string w = err.what();
        INFO(w);
        CHECK(err.code() == 1);
        CHECK(w.find("stability limit") != std::string::npos);
        CHECK(w.find("step 1") != std::string::npos);
        CHECK(w.find("dt <=") != std::string::npos);
    }
    // the suggested step is stable
    Engine ok(g, p, e.suggested_dt());
    perturb(ok, 0.0, 0.01, 1);
    for (int s = 0; s < 300; ++s) ok.step();
    CHECK(std::isfinite(ok.energies().total()));
}

TEST_CASE("lattice: NaN and energy-error guards name step and cause", "[lattice][guards]") {
    LatticeParams p = small_params();
    const Geometry g = make_disordered_lattice(p, 1, 0);
    {
        Engine e(g, p, 0.001);
        e.mutable_vx()[5] = std::numeric_limits<double>::quiet_NaN();
        CHECK_THROWS_WITH(e.step(), Catch::Contains("non-finite") && Catch::Contains("step 1"));
    }
    {
        Engine e(g, p, 0.01);
        perturb(e, 0.0, 0.05, 2);
        Guards gd;
        gd.max_energy_error = 1e-12;  // tighter than Verlet's O(δt²) oscillation
        gd.check_every = 10;
        e.set_guards(gd);
        CHECK_THROWS_WITH([&] { for (int s = 0; s < 100; ++s) e.step(); }(), Catch::Contains("energy error"));
    }
}

TEST_CASE("lattice: forces are bit-identical for 1 and 2 threads", "[lattice][determinism]") {
    auto [a, b] = hot_lattice_on_1_and_2_threads();
    CHECK(a.broken_links().size() > 0);
    CHECK(a.x() == b.x());
    CHECK(a.vy() == b.vy());
    CHECK(a.broken_links() == b.broken_links());
}

TEST_CASE("lattice: the pairs in parts are visit_pairs' pairs, in the same parts for any thread count", "[lattice][determinism]") {
    auto [a, b] = hot_lattice_on_1_and_2_threads();
    REQUIRE(a.active_contacts() > 0);  // the parts hold contacts as well as links
    REQUIRE(!a.broken_links().empty());
    struct Seen {
        std::int32_t i, j;
        std::int64_t link;
        double energy, row;
        bool operator==(const Seen&) const = default;
    };
    auto seen = [](const PairView& q) { return Seen{q.i, q.j, q.link, q.energy, std::abs(q.tangent) + std::abs(q.force) / q.r}; };
    std::vector<Seen> all;
    a.visit_pairs([&](const PairView& q) { all.push_back(seen(q)); });
    auto parts = [&](const Engine& e) {
        std::vector<std::vector<Seen>> out(Engine::pair_parts());
        e.visit_pair_parts([&](std::size_t part, const PairView& q) { out[part].push_back(seen(q)); });
        return out;
    };
    const auto pa = parts(a), pb = parts(b);
    CHECK(pa == pb);
    // the parts' links in part order, then their contacts: visit_pairs' order, pair for pair
    std::vector<Seen> joined;
    for (bool links : {true, false})
        for (const auto& part : pa)
            for (const Seen& q : part)
                if ((q.link >= 0) == links) joined.push_back(q);
    CHECK(joined == all);
    // the energy and the frequency bound (computed per part in parallel) are the sums in that order
    double v = 0.0;
    std::vector<double> row(a.size(), 0.0);
    for (const Seen& q : all) {
        v += q.energy;
        row[static_cast<std::size_t>(q.i)] += q.row;
        row[static_cast<std::size_t>(q.j)] += q.row;
    }
    double m = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, row[i] / kParticleMass);
    CHECK(a.potential_energy() == v);
    CHECK(b.potential_energy() == v);
    CHECK(a.max_frequency_bound() == std::sqrt(2.0 * m));
    CHECK(b.max_frequency_bound() == std::sqrt(2.0 * m));
}

TEST_CASE("lattice: the stencil force loop equals the ELL gather loop", "[lattice][engine]") {
    LatticeParams p = small_params();
    p.breaking = true;
    const Geometry g = make_disordered_lattice(p, 8, 0);
    Engine a(g, p, 0.001), b(g, p, 0.001);
    REQUIRE(a.set_stencil(true));
    REQUIRE_FALSE(b.set_stencil(false));
    perturb(a, 0.12, 0.0, 6);
    perturb(b, 0.12, 0.0, 6);
    a.remove_particle(400);
    b.remove_particle(400);
    a.compute_forces();
    b.compute_forces();
    double fmax = 0.0, diff = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        fmax = std::max(fmax, std::abs(b.fx()[i]));
        diff = std::max({diff, std::abs(a.fx()[i] - b.fx()[i]), std::abs(a.fy()[i] - b.fy()[i])});
    }
    INFO("max |f| " << fmax << ", max difference " << diff << ", broken " << a.broken_links().size());
    CHECK(fmax > 1.0);
    CHECK(diff < 1e-12 * fmax);  // same terms, different summation order
    CHECK(a.broken_links() == b.broken_links());
    CHECK(a.broken_links().size() > 0);
}

TEST_CASE("lattice: per-particle masses scale the kinetic energy and the frequency bound", "[lattice][mass]") {
    LatticeParams p = small_params();
    const Geometry g = make_disordered_lattice(p, 4, 0);
    Geometry heavy = g;
    heavy.mass.assign(g.size(), 4.0);
    Engine a(g, p, 0.002), b(heavy, p, 0.002);
    perturb(a, 0.02, 0.05, 9);
    perturb(b, 0.02, 0.05, 9);
    a.compute_forces();
    b.compute_forces();
    // ω_max ≤ sqrt(2 max_i Σ_j (k_t + |f|/r) / m_i): four times the mass halves it; the
    // scaling by a power of two is exact in floating point
    CHECK(b.max_frequency_bound() == 0.5 * a.max_frequency_bound());
    CHECK(b.kinetic_energy() == 4.0 * a.kinetic_energy());
    CHECK(b.potential_energy() == a.potential_energy());
    CHECK(b.mass()[7] == 4.0);
    CHECK(b.inv_mass()[7] == 0.25);
    Geometry wrong = g;
    wrong.mass.assign(g.size() - 1, 1.0);
    CHECK_THROWS_AS(Engine(wrong, p, 0.002), Error);
    wrong.mass.assign(g.size(), 1.0);
    wrong.mass[3] = 0.0;
    CHECK_THROWS_AS(Engine(wrong, p, 0.002), Error);
}

TEST_CASE("lattice: velocity Verlet conserves the energy of a lattice of unequal masses, damping layer included",
          "[lattice][mass][integrator]") {
    LatticeParams p = small_params();
    Geometry g = make_disordered_lattice(p, 2, 0);
    g.mass.resize(g.size());
    for (std::size_t i = 0; i < g.size(); ++i) g.mass[i] = 0.5 + 1.5 * RandomStream(11, 0, i).uniform();  // m ∈ [0.5, 2)
    const double dt = 0.005;
    Engine e(g, p, dt);
    std::vector<double> gamma(g.size(), 0.0);
    for (std::size_t i = 0; i < g.size(); ++i)
        if (g.x[i] < 4.0) gamma[i] = 0.5;  // a viscous band along the left edge [1/time]
    e.set_damping(gamma);
    perturb(e, 0.0, 0.05, 5);
    e.compute_forces();
    const double omega = e.max_frequency_bound();
    const double e0 = e.energies().total();
    double worst = 0.0;
    for (int s = 0; s < 2000; ++s) {
        e.step();
        worst = std::max(worst, std::abs(e.energies().total() - e0) / e0);
    }
    // the bound of the unit-mass test, (ω δt)²/4, with the mass-aware ω; the layer's
    // removed energy Σ m_i v_i² (1 − e^{−2γh})/2 closes the balance only with m_i
    const double bound = (omega * dt) * (omega * dt) / 4.0;
    INFO("max relative energy error " << worst << ", bound " << bound << ", damped " << e.energies().damped);
    CHECK(e.energies().damped > 0.1 * e0);
    CHECK(worst < bound);
}

namespace {
/// Each particle tied to its initial site by a spring of stiffness k [force/length]: a
/// ForceTerm without pairs, whose every mode has ω² = k/m.
class Tether final : public ForceTerm {
public:
    Tether(std::vector<double> x0, std::vector<double> y0, double k) : x0_(std::move(x0)), y0_(std::move(y0)), k_(k) {}
    const char* name() const override { return "tether"; }
    void add_forces(const Engine& e, std::span<double> fx, std::span<double> fy) override {
        for (std::size_t i = 0; i < e.size(); ++i) {
            fx[i] -= k_ * (e.x()[i] - x0_[i]);
            fy[i] -= k_ * (e.y()[i] - y0_[i]);
        }
    }
    double energy(const Engine& e) const override {
        double v = 0.0;
        for (std::size_t i = 0; i < e.size(); ++i) {
            const double dx = e.x()[i] - x0_[i], dy = e.y()[i] - y0_[i];
            v += 0.5 * k_ * (dx * dx + dy * dy);
        }
        return v;
    }
    void visit_pairs(const Engine&, const std::function<void(const PairView&)>&) const override {}
    // ω_max = sqrt(2 row/m) (Engine::max_frequency_bound) equals sqrt(k/m) for row = k/2
    void add_frequency_rows(const Engine&, std::vector<double>& row) const override {
        for (double& r : row) r += 0.5 * k_;
    }

private:
    std::vector<double> x0_, y0_;
    double k_;
};
}  // namespace

TEST_CASE("lattice: an engine of particles only has no link network and runs on its force terms", "[lattice][engine]") {
    const Geometry lattice = make_ideal_lattice(6, 6, 50.0);
    Geometry atoms;
    atoms.x = lattice.x;
    atoms.y = lattice.y;
    atoms.mass.assign(atoms.size(), 2.0);
    CHECK_THROWS_AS(Engine::particles(lattice, 0.01), Error);
    Engine e = Engine::particles(atoms, 0.01);
    CHECK_FALSE(e.has_links());
    CHECK(e.links() == 0);
    CHECK_FALSE(e.set_stencil(true));
    CHECK_THROWS_AS(e.law(), Error);
    e.compute_forces();
    CHECK(std::all_of(e.fx().begin(), e.fx().end(), [](double f) { return f == 0.0; }));
    const double k = 8.0;
    e.add_force_term(std::make_shared<Tether>(atoms.x, atoms.y, k));
    CHECK(e.max_frequency_bound() == Approx(std::sqrt(k / 2.0)).epsilon(1e-14));  // ω = sqrt(k/m), m = 2
    perturb(e, 0.0, 0.1, 3);
    e.compute_forces();
    const double e0 = e.energies().total();
    const double omega = std::sqrt(k / 2.0), dt = e.dt();
    double worst = 0.0;
    for (int s = 0; s < 1000; ++s) {
        e.step();
        worst = std::max(worst, std::abs(e.energies().total() - e0) / e0);
    }
    // velocity Verlet on a harmonic oscillator conserves p²/(2(1 − x)) + ω²q²/2 with
    // x = (ω δt)²/4, so from q = 0 the energy rises by at most x/(1 − x) of its start
    const double x = (omega * dt) * (omega * dt) / 4.0;
    CHECK(worst <= x / (1.0 - x) * (1.0 + 1e-9));
    CHECK(worst > 0.99 * x / (1.0 - x));  // every oscillator has the same ω: the bound is reached
    CHECK(e.broken_links().empty());
    CHECK(e.contact_rebuilds() == 0);
    // a lattice constructor given atoms without links and contacts off builds the same engine
    LatticeParams p;
    p.contacts = false;
    Engine same(atoms, p, 0.01);
    CHECK_FALSE(same.has_links());
}

TEST_CASE("lattice: move_by counts in the contact list's travel, so a move past half the skin rebuilds the list", "[lattice][contacts]") {
    const Geometry g = make_ideal_lattice(12, 12, 50.0);
    LatticeParams p;
    p.nx = p.ny = 12;
    Engine e(g, p, 0.01);
    const int rebuilds = e.contact_rebuilds();
    std::vector<double> dx(e.size(), 0.0), dy(e.size(), 0.0);
    dx[5] = 0.4 * p.contact_skin;  // 2 × travel < skin: no rebuild
    e.move_by(dx, dy);
    e.compute_forces();
    CHECK(e.contact_rebuilds() == rebuilds);
    e.move_by(dx, dy);  // 2 × 0.8 skin ≥ skin: the candidates may be stale
    e.compute_forces();
    CHECK(e.contact_rebuilds() == rebuilds + 1);
}

TEST_CASE("lattice: the force arrays begin half a page from the positions, and keep their place", "[lattice][engine]") {
    // 4 KiB aliasing (PageOffsetAllocator.hpp): a force loop's stores to f[j] must not share
    // the low 12 address bits of the loads of x[j]
    constexpr std::size_t kPage = PageOffsetAllocator<double>::kPage;
    for (int nx : {4, 200}) {  // small blocks (the heap) and large ones (pages of their own)
        const Geometry g = make_ideal_lattice(nx, nx, 50.0);
        LatticeParams p = small_params();
        p.nx = p.ny = nx;
        Engine e(g, p, 0.01);
        const ParticleState& s = e.state();
        // half a page on, rounded down to a cache line
        const std::size_t dx = (page_offset(s.fx.data()) + kPage - page_offset(s.x.data())) % kPage;
        const std::size_t dy = (page_offset(s.fy.data()) + kPage - page_offset(s.y.data())) % kPage;
        CHECK(dx > kPage / 2 - 64);
        CHECK(dx <= kPage / 2);
        CHECK(dy > kPage / 2 - 64);
        CHECK(dy <= kPage / 2);
        CHECK(reinterpret_cast<std::uintptr_t>(s.fx.data()) % 64 == 0);  // cache-line aligned
        const std::size_t at = page_offset(s.fx.data());
        e.import_state(e.export_state());
        CHECK(page_offset(e.state().fx.data()) == at);
    }
    ForceArray a(10, 1.0, PageOffsetAllocator<double>(1000));
    CHECK(page_offset(a.data()) == 960);  // rounded down to a cache line
    a.resize(100000, 2.0);  // growth keeps the offset
    CHECK(page_offset(a.data()) == 960);
    ForceArray b;
    b = a;  // the copy is placed as the original
    CHECK(page_offset(b.data()) == 960);
    CHECK(b == a);
}
