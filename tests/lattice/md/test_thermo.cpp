// md: Nosé–Hoover decorator (2.18)–(2.19), temperature fields (2.13)–(2.14) and
// the Maxwell–Boltzmann test (Fig. 3.5).
#include <catch2/catch.hpp>

#include <cmath>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/md/Integrators.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Temperature.hpp"
#include "brittle/lattice/md/Thermostat.hpp"

using namespace brittle::lattice;
using namespace brittle::lattice::md;

namespace {
/// Long-time average kinetic temperature of an N-atom periodic LJ crystal under Nosé–Hoover.
double nvt_mean_temperature(int nx, int ny, double T0, const char* inner, double* drift = nullptr, int steps = 20000) {
    Crystal c = triangular_crystal(nx, ny, 1.0, true, true);
    Engine e(c.geometry, md_params(), 0.005);
    thermalize(e, 0.2 * T0, 21);  // start cold: the thermostat must heat it
    attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, c.box);
    auto nh = std::make_unique<NoseHoover>(make_integrator(inner), T0, 2.0);
    NoseHoover* p = nh.get();
    e.set_integrator(std::move(nh));
    Guards g;
    g.check_energy = false;  // E is not conserved under a thermostat: the extended energy is
    e.set_guards(g);
    for (int s = 0; s < 2000; ++s) e.step();  // equilibrate: 10 t0
    const double H0 = p->extended_energy(e);
    double sum = 0;
    // average over steps·δt (default 100 t0 ≈ 300 periods of the fastest mode)
    for (int s = 0; s < steps; ++s) {
        e.step();
        sum += kinetic_temperature(e);
    }
    if (drift) *drift = std::abs(p->extended_energy(e) - H0) / (e.size() * T0);
    return sum / steps;
}
}  // namespace

TEST_CASE("md Nose-Hoover: long-time mean temperature equals the set point within 0.5/sqrt(N)", "[md]") {
    // Canonical fluctuations of the 2D kinetic temperature: δT/T = 1/sqrt(N) per sample; the
    // 100 t0 average over ~300 correlation times shrinks it ~17×, so C = 0.5 is several σ wide
    // (measured: |⟨T⟩/T0 − 1| = 0.007 at N = 64, 0.0013 at N = 256).  The extended energy (2.18) is
    // conserved to O(δt²): drift below 2 % of N T0.
    const double T0 = 0.05;
    for (int side : {8, 16}) {
        const int N = side * side;
        double drift = 0;
        const double Tm = nvt_mean_temperature(side, side, T0, "velocity_verlet", &drift);
        INFO("N = " << N << ": <T> = " << Tm << ", extended-energy drift " << drift);
        CHECK(std::abs(Tm / T0 - 1.0) < 0.5 / std::sqrt(N));
        CHECK(drift < 0.02);
    }
    // composed with another integrator: same set point
    const double Tm = nvt_mean_temperature(8, 8, T0, "odeint_mclachlan_sb3a", nullptr, 6000);  // 30 t0
    CHECK(std::abs(Tm / T0 - 1.0) < 0.5 / 8.0);
}

TEST_CASE("md temperature field: uniform drift is not heat; thermal velocities give T; R_av decides the sample", "[md]") {
    Crystal c = triangular_crystal(30, 30, 1.0, true, true);
    Engine e(c.geometry, md_params(), 0.005);
    // pure translation + rigid shear-free drift: correlative motion only, T = 0 everywhere
    for (std::size_t i = 0; i < e.size(); ++i) {
        e.mutable_vx()[i] = 0.3;
        e.mutable_vy()[i] = -0.1;
    }
    TemperatureField f(3.0, c.box);
    f.sample(e);
    double tmax = 0;
    for (double t : f.last()) tmax = std::max(tmax, t);
    CHECK(tmax < 1e-20);
    // thermal velocities at T = 0.04 on top of the drift: field ≈ T (1 − 1/N_i) per disc
    thermalize(e, 0.04, 3);
    for (std::size_t i = 0; i < e.size(); ++i) e.mutable_vx()[i] += 0.3;
    TemperatureField g(6.0, c.box);
    g.sample(e);
    double mean = 0;
    for (double t : g.last()) mean += t;
    mean /= static_cast<double>(e.size());
    const double Ni = M_PI * 36.0 * 2.0 / std::sqrt(3.0);  // atoms in a disc of R = 6 (density 2/√3)
    CHECK(mean == Approx(0.04 * (1.0 - 1.0 / Ni)).epsilon(0.03));
    // a hot spot: heat one disc only, the field is high there and near zero far away
    Engine h(c.geometry, md_params(), 0.005);
    for (std::size_t i = 0; i < h.size(); ++i) {
        const double dx = h.x()[i] - 15.0, dy = h.y()[i] - 13.0;
        if (dx * dx + dy * dy < 9.0) {
            brittle::RandomStream rs(1, 0, i);
            h.mutable_vx()[i] = rs.normal(0.0, 0.3);
            h.mutable_vy()[i] = rs.normal(0.0, 0.3);
        }
    }
    TemperatureField k(3.0, c.box);
    k.sample(h);
    k.sample(h);
    CHECK(k.samples() == 2);
    const auto m = k.mean();
    double hot = 0, far = 0;
    for (std::size_t i = 0; i < h.size(); ++i) {
        const double dx = h.x()[i] - 15.0, dy = h.y()[i] - 13.0, r = std::hypot(dx, dy);
        if (r < 1.0) hot = std::max(hot, m[i]);
        if (r > 7.0) far = std::max(far, m[i]);
    }
    CHECK(hot > 0.02);
    CHECK(far == 0.0);
    CHECK_THROWS_AS(TemperatureField(20.0, c.box).sample(h), brittle::Error);  // R_av ≥ half the cell
}

TEST_CASE("md Maxwell-Boltzmann test: thermalised velocities pass at 95 %, a non-thermal sample fails", "[md]") {
    // equilibrated NVT crystal: speeds follow the 2D Maxwell–Boltzmann (Rayleigh) law
    Crystal c = triangular_crystal(20, 20, 1.0, true, true);
    Engine e(c.geometry, md_params(), 0.005);
    thermalize(e, 0.05, 8);
    attach_pair_term(e, LennardJones{}, kLammpsLjCutoff, c.box);
    e.set_integrator(std::make_unique<NoseHoover>(make_integrator("velocity_verlet"), 0.05, 2.0));
    Guards g;
    g.check_energy = false;
    e.set_guards(g);
    for (int s = 0; s < 3000; ++s) e.step();
    std::vector<double> vx, vy;
    for (int k = 0; k < 3; ++k) {  // three snapshots 5 t0 apart: 1200 speeds
        for (int s = 0; s < 1000; ++s) e.step();
        vx.insert(vx.end(), e.vx().begin(), e.vx().end());
        vy.insert(vy.end(), e.vy().begin(), e.vy().end());
    }
    const auto t = maxwell_boltzmann_test(vx, vy, 20);
    INFO("chi2 = " << t.chi2 << " dof " << t.dof << " p = " << t.p_value << " T = " << t.temperature);
    CHECK(t.consistent);
    CHECK(t.temperature == Approx(0.05).epsilon(0.15));
    // all speeds equal (a ring in velocity space): rejected
    std::vector<double> rx, ry;
    for (int i = 0; i < 1200; ++i) {
        rx.push_back(0.2 * std::cos(0.1 * i));
        ry.push_back(0.2 * std::sin(0.1 * i));
    }
    CHECK_FALSE(maxwell_boltzmann_test(rx, ry, 20).consistent);
    // uniform components in a square: rejected with 1200 samples
    std::vector<double> ux, uy;
    for (int i = 0; i < 1200; ++i) {
        brittle::RandomStream rs(2, 0, static_cast<std::uint64_t>(i));
        ux.push_back(rs.uniform(-1, 1));
        uy.push_back(rs.uniform(-1, 1));
    }
    CHECK_FALSE(maxwell_boltzmann_test(ux, uy, 20).consistent);
    CHECK_THROWS_AS(maxwell_boltzmann_test(std::vector<double>(10), std::vector<double>(10), 20), brittle::Error);
}
