// md: pair potentials (2.5)–(2.7), the shifted cutoff, the tungsten preset.
#include <catch2/catch.hpp>

#include <cmath>

#include "brittle/lattice/md/Potentials.hpp"
#include "brittle/lattice/md/Units.hpp"

using namespace brittle::lattice::md;

namespace {
/// f = −dV/dr and V'' = d(−f)/dr by central differences, step h: error O(h²) ≈ 1e-10 relative.
template <class P>
void check_derivatives(const P& p, double r) {
    const double h = 1e-5;
    const double f_fd = -(p.energy(r + h) - p.energy(r - h)) / (2 * h);
    const double t_fd = -(p.force(r + h) - p.force(r - h)) / (2 * h);
    const double scale = 1.0 + std::abs(p.force(r));
    CHECK(p.force(r) == Approx(f_fd).margin(1e-7 * scale));
    CHECK(p.tangent(r) == Approx(t_fd).margin(1e-6 * (1.0 + std::abs(p.tangent(r)))));
    CHECK(p.force_over_r(r * r) == Approx(p.force(r) / r).epsilon(1e-12));
}
}  // namespace

TEST_CASE("md potentials: force = -dV/dr and tangent = d2V/dr2 by finite differences", "[md]") {
    for (double r : {0.85, 0.95, 1.0, 1.1, 1.5, 2.0}) {
        check_derivatives(LennardJones{}, r);
        check_derivatives(LennardJones{0.7, 1.2}, r);
        check_derivatives(Morse{}, r);
        check_derivatives(Morse{2.0, 1.1, 3.5}, r);
        check_derivatives(BornMayer{3.0, 2.0}, r);
        check_derivatives(Shifted(LennardJones{}, kLammpsLjCutoff), r);
    }
}

TEST_CASE("md potentials: equilibrium at r0, curvature 72 eps/r0^2, shifted energy zero at the cutoff", "[md]") {
    // (2.5): V(r0) = −ε, f(r0) = 0, V''(r0) = 156 − 84 = 72 ε/r0²; Morse α = 6: 2 α² = 72
    const LennardJones lj{};
    CHECK(lj.energy(1.0) == Approx(-1.0));
    CHECK(lj.force(1.0) == Approx(0.0).margin(1e-14));
    CHECK(lj.tangent(1.0) == Approx(72.0));
    const Morse mo{};
    CHECK(mo.energy(1.0) == Approx(-1.0));
    CHECK(mo.tangent(1.0) == Approx(72.0));
    const Shifted s(lj, kLammpsLjCutoff);
    CHECK(s.energy(kLammpsLjCutoff * (1 - 1e-12)) == Approx(0.0).margin(1e-12));
    CHECK(s.energy(kLammpsLjCutoff * 1.01) == 0.0);
    CHECK(s.force(kLammpsLjCutoff * 1.01) == 0.0);
    // LAMMPS's σ = 2^(−1/6): 4ε[(σ/r)^12 − (σ/r)^6] is the same function
    const double sig = std::pow(2.0, -1.0 / 6.0);
    for (double r : {0.9, 1.3}) CHECK(lj.energy(r) == Approx(4 * (std::pow(sig / r, 12) - std::pow(sig / r, 6))));
}

TEST_CASE("md units: tungsten preset of section 3.1.4 converts time, velocity, temperature and stress", "[md]") {
    // t0 = r0 sqrt(m/ε) = 2.8e-10 sqrt(3e-25/8e-20) = 5.4222e-13 s; r0/t0 = 516.40 m/s;
    // ε/k_B = 5794.4 K; ε/r0³ = 3.6443e9 Pa (hand-computed from the §3.1.4 values)
    CHECK(kTungsten.time_unit_s() == Approx(5.42218e-13).epsilon(1e-5));
    CHECK(kTungsten.velocity_m_s(1.0) == Approx(516.398).epsilon(1e-5));
    CHECK(kTungsten.temperature_K(1.0) == Approx(5794.38).epsilon(1e-5));
    CHECK(kTungsten.stress_Pa(1.0) == Approx(3.64431e9).epsilon(1e-5));
    CHECK(kTungsten.velocity_reduced(kTungsten.velocity_m_s(0.37)) == Approx(0.37));
    // the book's 700 m/s striking velocity in reduced units (and as a fraction of C_L = 9)
    CHECK(kTungsten.velocity_reduced(700.0) / 9.0 == Approx(0.1506).epsilon(1e-3));
}
