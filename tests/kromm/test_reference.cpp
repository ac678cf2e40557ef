// The Volterra solution against an independent reference: branch-cut inversion of the
// exact Laplace transform (Reference.hpp), with library Bessel functions of real argument.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

#include "brittle/common/Error.hpp"
#include "brittle/kromm/Kromm.hpp"
#include "brittle/kromm/Reference.hpp"

using namespace brittle::kromm;

namespace {
constexpr Field kAll[4] = {Field::displacement, Field::velocity, Field::sigma_r, Field::sigma_theta};
}

TEST_CASE("kromm: reference reproduces the exact properties", "[kromm][reference]") {
    Medium m;
    for (double t : {0.01, 0.7, 3.0, 9.5}) {
        CHECK(reference(m, Field::displacement, 1.0, t) == Approx(t).epsilon(1e-13));  // u(a,t) = adot t
        CHECK(reference(m, Field::velocity, 1.0, t) == Approx(1.0).epsilon(1e-13));    // v(a,t) = adot
    }
    for (double r : {1.0, 2.5, 4.0}) {
        const auto J = front_jump(m, r);
        const double t = r - 1.0 + 1e-9;  // just behind the front: drift O(T) = 1e-9
        CHECK(reference(m, Field::velocity, r, t) == Approx(J.v).margin(1e-8).epsilon(0));
        CHECK(reference(m, Field::sigma_r, r, t) == Approx(J.sigma_r).margin(1e-8).epsilon(0));
        CHECK(reference(m, Field::sigma_theta, r, t) == Approx(J.sigma_theta).margin(1e-8).epsilon(0));
        CHECK(reference(m, Field::displacement, r, t) == Approx(0.0).margin(1e-8).epsilon(0));
        CHECK(reference(m, Field::sigma_r, r, r - 1.5) == 0.0);  // ahead of the front: at rest
    }
    // sigma_r(a, t) = -1 - t/6 + O(t^2) at small t (kromm_penetration.md, "An independent reference")
    CHECK(reference(m, Field::sigma_r, 1.0, 1e-3) == Approx(-1.0 - 1e-3 / 6.0).margin(1e-6).epsilon(0));
}

TEST_CASE("kromm: Volterra solution agrees with the Laplace-inversion reference to 1e-6 (t <= 10, r/a = 1, 2.5, 4)",
          "[kromm][reference]") {
    // Required: agreement to 1e-6 in rho C_L a_dot on t <= 10 at the three radii.  The
    // quadratic rule at h = 0.02 is ~2e-7 off (tests/kromm/test_schemes.cpp measures its order).
    for (Medium m : {Medium{Formulation::plane_strain, 0.25}, Medium{Formulation::plane_stress, 0.3}}) {
        SolveOptions o;
        o.scheme = "quadratic";
        o.step = 0.02;
        o.estimate_error = false;
        const auto sol = solve(m, {1.0, 2.5, 4.0}, o);
        double worst = 0.0;
        for (const auto& s : sol.series) {
            // every 10th node (0.2 in t) from the front to t = 10, all four fields
            for (std::size_t j = 1; j < s.t.size(); j += 10)
                for (Field f : kAll)
                    worst = std::max(worst, std::abs(s.field(f)[j] - reference(m, f, s.r_over_a, s.t[j])));
        }
        INFO("max |Volterra - reference| = " << worst);
        CHECK(worst < 1e-6);
        CHECK(worst > 0.0);
    }
}

TEST_CASE("kromm: reference satisfies the radial wave equation (B1a) and the constitutive law (B16)",
          "[kromm][reference]") {
    // A check independent of the transform algebra: central differences of the reference
    // u(r,t) must satisfy u_rr + u_r/r - u/r^2 = u_tt (B1a), u_t = v, and
    // sigma_r = u_r + nu_e u/r, sigma_theta = u/r + nu_e u_r (B16, units rho C_L a_dot),
    // at points behind the front.  d = 1e-3: truncation d^2 u_rrr/6 <~ 4e-6, round-off
    // 1e-12/d^2 ~ 1e-6 in the second differences.
    for (Medium m : {Medium{Formulation::plane_strain, 0.25}, Medium{Formulation::plane_stress, 0.2}}) {
        const double nu_e = m.nu_2d();
        const double d = 1e-3;
        for (auto [r, t] : {std::pair{1.7, 2.5}, std::pair{3.0, 5.0}, std::pair{1.2, 8.0}, std::pair{2.5, 1.8}}) {
            auto u = [&](double rr, double tt) { return reference(m, Field::displacement, rr, tt); };
            const double u0 = u(r, t);
            const double ur = (u(r + d, t) - u(r - d, t)) / (2 * d);
            const double urr = (u(r + d, t) - 2 * u0 + u(r - d, t)) / (d * d);
            const double ut = (u(r, t + d) - u(r, t - d)) / (2 * d);
            const double utt = (u(r, t + d) - 2 * u0 + u(r, t - d)) / (d * d);
            INFO("r/a = " << r << ", t = " << t);
            CHECK(urr + ur / r - u0 / (r * r) - utt == Approx(0.0).margin(2e-5).epsilon(0));
            CHECK(ut == Approx(reference(m, Field::velocity, r, t)).margin(1e-6).epsilon(0));
            CHECK(ur + nu_e * u0 / r == Approx(reference(m, Field::sigma_r, r, t)).margin(1e-5).epsilon(0));
            CHECK(u0 / r + nu_e * ur == Approx(reference(m, Field::sigma_theta, r, t)).margin(1e-5).epsilon(0));
        }
    }
}

TEST_CASE("kromm: complex e^z K0(z), e^z K1(z) against GSL, the derivative identity and the Hankel expansion",
          "[kromm][reference][bessel]") {
    // Real axis: GSL's scaled K0, K1 (gsl_sf_bessel_K*_scaled), both branches (|z| <= 2 series, > 2 CF2).
    // Values printed by GSL 2.7 (gsl_sf_bessel_K0_scaled, K1_scaled) at x = 0.5 and 3.
    struct Row {
        double x, k0, k1;
    };
    const Row rows[] = {{0.5, 1.5241093857739096, 2.7310097082117859}, {3.0, 0.69776159804385185, 0.80656348012878687}};
    for (const auto& row : rows) {
        const auto b = bessel_k01_scaled({row.x, 0.0});
        CHECK(b.k0.real() == Approx(row.k0).epsilon(1e-13));
        CHECK(b.k1.real() == Approx(row.k1).epsilon(1e-13));
        CHECK(std::abs(b.k0.imag()) < 1e-15);
    }
    // d/dz [e^z K0] = e^z K0 - e^z K1 (K0' = -K1), by central differences, across |z| = 2 and
    // up to arg z = 1.5 (close to the imaginary axis).
    for (double rad : {0.3, 1.5, 1.999, 2.001, 3.0, 12.0}) {
        for (double ang : {0.0, 0.7, 1.2, 1.5}) {
            const std::complex<double> z = std::polar(rad, ang), dz = 1e-5 * std::polar(1.0, ang);
            const auto p = bessel_k01_scaled(z + dz), m = bessel_k01_scaled(z - dz), c = bessel_k01_scaled(z);
            const std::complex<double> deriv = (p.k0 - m.k0) / (2.0 * dz);
            INFO("z = " << z);
            CHECK(std::abs(deriv - (c.k0 - c.k1)) < 1e-8 * std::abs(c.k1));
        }
    }
    // Hankel expansion at |z| = 60: e^z K_n(z) ~ sqrt(pi/2z) (1 + (4n^2 - 1)/(8z) + (4n^2-1)(4n^2-9)/(2 (8z)^2) + ...)
    const std::complex<double> z = std::polar(60.0, 1.3);
    const auto b = bessel_k01_scaled(z);
    auto hankel = [&](double n) {
        const double mu = 4 * n * n;
        std::complex<double> term = 1.0, sum = 1.0;
        for (int k = 1; k < 8; ++k) {
            term *= (mu - (2.0 * k - 1) * (2.0 * k - 1)) / (static_cast<double>(k) * 8.0 * z);
            sum += term;
        }
        return std::sqrt(3.14159265358979323846 / (2.0 * z)) * sum;
    };
    CHECK(std::abs(b.k0 - hankel(0)) < 1e-13 * std::abs(b.k0));
    CHECK(std::abs(b.k1 - hankel(1)) < 1e-13 * std::abs(b.k1));
    CHECK_THROWS_AS(bessel_k01_scaled({-1.0, 0.0}), brittle::ConfigError);
}

TEST_CASE("kromm: the two references (branch cut and Euler-summed Bromwich line) agree to 1e-9", "[kromm][reference]") {
    // Independent inversions of the same exact transforms: real Bessel functions on the cut
    // vs complex ones (implemented here) on Re s > 0.  Measured: <= 6e-11.
    for (Medium m : {Medium{Formulation::plane_strain, 0.25}, Medium{Formulation::plane_stress, 0.3}}) {
        double worst = 0.0;
        for (double r : {1.0, 2.5, 4.0})
            for (double T : {0.01, 0.3, 1.0, 2.5, 6.0})
                for (Field f : kAll) worst = std::max(worst, std::abs(reference_euler(m, f, r, r - 1 + T) - reference(m, f, r, r - 1 + T)));
        INFO("max |euler - branch cut| = " << worst);
        CHECK(worst < 1e-9);
    }
}
