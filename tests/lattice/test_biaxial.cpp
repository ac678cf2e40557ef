// Biaxial virtual test (§3.3.2): the fit, the ideal lattice, and the range of validity.
#include <catch2/catch.hpp>

#include <cmath>

#include "brittle/common/Error.hpp"
#include "brittle/common/Random.hpp"
#include "brittle/lattice/Biaxial.hpp"

using namespace brittle;
using namespace brittle::lattice;

TEST_CASE("lattice_biaxial: the line fit recovers a known straight line", "[lattice][biaxial]") {
    // exact points of τ = K0/1000 + 0.4 p (the book's B = 5 values): exact recovery
    std::vector<double> p, t;
    for (int i = 0; i < 8; ++i) {
        p.push_back(-2e-4 + 1e-4 * i);
        t.push_back(1e-3 + 0.4 * p.back());
    }
    LineFit f = fit_line(p, t);
    CHECK(f.intercept == Approx(1e-3).epsilon(1e-12));
    CHECK(f.slope == Approx(0.4).epsilon(1e-12));
    CHECK(f.r2 == Approx(1.0));
    // noisy points (σ = 2e-5), 400 trials: the stated standard errors must cover the
    // truth as often as Student's t with 6 degrees of freedom says, P(|t| < 2) = 0.908
    int covered_a = 0, covered_b = 0;
    const int trials = 400;
    for (int k = 0; k < trials; ++k) {
        RandomStream rs(7, static_cast<std::uint64_t>(k), 0);
        std::vector<double> tn = t;
        for (auto& v : tn) v += rs.normal(0.0, 2e-5);
        f = fit_line(p, tn);
        covered_a += std::abs(f.intercept - 1e-3) < 2.0 * f.intercept_se;
        covered_b += std::abs(f.slope - 0.4) < 2.0 * f.slope_se;
    }
    CHECK(covered_a / double(trials) == Approx(0.908).margin(0.05));  // binomial sd ≈ 0.014
    CHECK(covered_b / double(trials) == Approx(0.908).margin(0.05));
    CHECK_THROWS_AS(fit_line({1.0}, {2.0}), Error);
    CHECK_THROWS_AS(fit_line({1.0, 1.0}, {2.0, 3.0}), Error);
}

namespace {
BiaxialConfig ideal() {
    BiaxialConfig c;
    c = quick_biaxial(c);
    c.lattice.alpha_l = 1.0;
    c.lattice.beta_l = 1.0;
    c.lattice.compression = CompressionKind::hooke;  // linear in compression: the affine stress is exact
    return c;
}
/// First rupture of the ideal lattice under the affine strain (ε_x, ε_y) = (−r ε, ε):
/// the ±60° links reach ε_cr first, (1+ε_cr)² = ¼(1 − r ε)² + ¾(1 + ε)² (T11).
double ideal_first_rupture(double r, double ecr) {
    // a ε² + b ε + c = 0 with a = (r² + 3)/4, b = (3 − r)/2, c = 1 − (1 + ε_cr)²
    const double a = 0.25 * (r * r + 3.0), b = 0.5 * (3.0 - r), cc = 1.0 - (1.0 + ecr) * (1.0 + ecr);
    return (-b + std::sqrt(b * b - 4.0 * a * cc)) / (2.0 * a);
}
}  // namespace

TEST_CASE("lattice_biaxial: a pristine ideal lattice ruptures at the analytic strain", "[lattice][biaxial]") {
    const BiaxialConfig c = ideal();
    for (double r : {0.0, 0.5, 1.0, 2.0}) {
        const BiaxialPoint pt = run_biaxial_point(c, r, 0);
        const double expect = ideal_first_rupture(r, c.lattice.eps_cr);
        INFO("r_c = " << r);
        // search tolerance 1e-4 in link strain / ε_cr → ≤ 2e-4 relative in ε_y
        CHECK(pt.eps_y == Approx(expect).epsilon(2e-4));
        const double a = std::fmod(pt.link_angle_deg + 360.0, 180.0);
        CHECK(std::min(std::abs(a - 60.0), std::abs(a - 120.0)) < 1e-9);  // a 60° or 120° link
        // stress of the affine state: σ_y − σ_x = 2 C66 (ε_y − ε_x) in the linear range (C66 = √3 k̄/4)
        const auto k0 = c.constants();
        const double c66 = 0.25 * kSqrt3 * c.lattice.k_mean;
        CHECK(pt.tau_over_K0 == Approx(c66 * (1.0 + r) * pt.eps_y / k0.K0).epsilon(0.01));  // finite strain ~ 3e-3
    }
}

TEST_CASE("lattice_biaxial: the r_c = 0 state of an ideal lattice gives C11 and C12", "[lattice][biaxial]") {
    // T12 (docs/equations/lattice_tension.md): with eps_x = 0 no link is shortened, sigma_y = C11 eps_y and
    // sigma_x = C12 eps_y; the ideal triangular lattice has C11 = 3√3 k̄/4 and C12 = √3 k̄/4 (A9: E^(ε) = (2/√3) k̄,
    // ν^(ε) = 1/3).  Tolerance 1 %: the first rupture is at eps_y = eps_cr/0.75 ≈ 1.3e-3 (finite-strain terms
    // of that order), the same bound as the C66 check above.
    const BiaxialConfig c = ideal();
    const BiaxialPoint pt = run_biaxial_point(c, 0.0, 0);
    const auto k0 = c.constants();
    const double c11 = 0.75 * kSqrt3 * c.lattice.k_mean, c12 = 0.25 * kSqrt3 * c.lattice.k_mean;
    CHECK(pt.eps_x == Approx(0.0).margin(1e-15));
    CHECK(pt.sigma_y_over_K0 * k0.K0 / pt.eps_y == Approx(c11).epsilon(0.01));
    CHECK(pt.sigma_x_over_K0 * k0.K0 / pt.eps_y == Approx(c12).epsilon(0.01));
    const double e_eps = (c11 * c11 - c12 * c12) / c11;
    CHECK(e_eps == Approx(k0.E_eps).epsilon(1e-12));
}

TEST_CASE("lattice_biaxial: an all-compression ratio is outside the test's range and says so", "[lattice][biaxial]") {
    // r_c > 3 leaves every link of the ideal lattice in compression (−r ε < 0 and (3 − r)ε/4 < 0)
    CHECK_THROWS_AS(run_biaxial_point(ideal(), 3.5, 0), ValidityError);
}

TEST_CASE("lattice_biaxial: pre-damage breaks the requested fraction, reproducibly", "[lattice][biaxial]") {
    BiaxialConfig c;
    c = quick_biaxial(c);
    Geometry g = make_disordered_lattice(c.lattice, 1, 0);
    Geometry h = g;
    std::size_t mat = 0;
    for (auto s : g.link_state) mat += s == LinkState::intact;
    const std::size_t n = predamage_links(g, 0.3, 1, 0);
    CHECK(static_cast<double>(n) / mat == Approx(0.3).margin(0.03));  // binomial sd ≈ 0.013 for ~1300 links
    CHECK(predamage_links(h, 0.3, 1, 0) == n);
    CHECK(g.link_state == h.link_state);
}

TEST_CASE("lattice_biaxial: the disordered locus rises with pressure", "[lattice][biaxial]") {
    BiaxialConfig c;
    c = quick_biaxial(c);
    c.ratios = {0.8, 1.25, 2.0};
    const auto pts = run_biaxial(c);
    const LineFit f = fit_failure_line(pts);
    CHECK(f.slope > 0.0);
    CHECK(f.intercept > 0.0);
    CHECK(pts[0].p_over_K0 < pts[2].p_over_K0);
}
