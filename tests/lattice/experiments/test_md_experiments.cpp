// LJ Taylor test (§3.1) and planar impact (§3.2), small sizes; the shared MD pieces.
#include <catch2/catch.hpp>

#include <cmath>

#include "brittle/lattice/experiments/PlateImpact.hpp"
#include "brittle/lattice/experiments/TaylorImpact.hpp"
#include "brittle/lattice/experiments/MdTools.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Units.hpp"

using namespace brittle::lattice;

TEST_CASE("experiments: the rigid wall force is -dV/dh and it repels only below r0", "[experiments][md]") {
    const WallTerm w(0.0);
    for (double h : {0.85, 0.9, 0.95, 0.99}) {
        const double d = 1e-6;
        CHECK(w.wall_force(h) == Approx(-(w.wall_energy(h + d) - w.wall_energy(h - d)) / (2 * d)).epsilon(1e-6));
        CHECK(w.wall_force(h) > 0.0);
    }
    CHECK(w.wall_energy(1.0) == Approx(0.0).margin(1e-15));
    CHECK(w.wall_force(1.2) == 0.0);
}

TEST_CASE("experiments: fragments by connectivity and the bilinear-exponential fit", "[experiments][md]") {
    Geometry g;
    append_block(g, 4, 4, 0.0, 0.0);
    append_block(g, 3, 2, 20.0, 0.0);  // far away: a second fragment
    Engine e(g, md::md_params(), 0.005);
    auto pair = md::attach_pair_term(e, md::LennardJones{}, 1.5, md::Box::rectangular(40, 20, false, false));
    const auto sizes = fragment_sizes(fragment_labels(e, *pair, 1.5));
    REQUIRE(sizes.size() == 2);
    CHECK(sizes[0] == 16);
    CHECK(sizes[1] == 6);
    // synthetic N(≥m) = 100 e^{−m/5} + 10 e^{−m/200} (Holian & Grady 1988 form): the
    // two-line fit finds decay sizes near 5 and 200 and beats one exponential
    std::vector<double> m, n;
    for (int k = 1; k <= 400; k += 7) m.push_back(k), n.push_back(100 * std::exp(-k / 5.0) + 10 * std::exp(-k / 200.0));
    const BilinearFit f = fit_bilinear_exponential(m, n);
    REQUIRE(f.ok);
    CHECK(f.m1 < 12.0);
    CHECK(f.m2 == Approx(200.0).epsilon(0.1));
    CHECK(f.rms_log < 0.5 * f.rms_log_single);
}

TEST_CASE("experiments: Taylor disturbance velocity of the smallest bar is C_L = 9 within 5 %", "[experiments][taylor]") {
    // Table 3.1: 5 × 67 at v = 0.10 r0/t0 gives 8.52 ("even for the smallest projectile the
    // relative error is within 5 %"); exact C_L = sqrt(9·72/8) = 9.0 reduced
    TaylorConfig c;
    c.nx = 5;
    c.ny = 67;
    c.v_over_CL = 0.1 / kLjCL;
    c.t_end_over_transit = 1.2;
    const TaylorResult r = run_taylor(c);
    CHECK(r.c_disturbance == Approx(kLjCL).epsilon(0.05));
    // elastic at this speed: one body, barely shortened, energy conserved with the wall
    CHECK(r.fragment_sizes.size() == 1);
    CHECK(r.L1 / r.L0 > 0.97);
    CHECK(r.energy_drift < 1e-5);
}

TEST_CASE("experiments: a Taylor bar at 0.22 C_L shortens and fragments, and a faster one shortens more", "[experiments][taylor]") {
    // Figs. 3.1–3.2: fragmentation at 0.22 C_L; L1/L0 falls with the striking velocity
    TaylorConfig c = quick_taylor(TaylorConfig{});
    c.t_end_over_transit = 2.5;
    c.gauges = false;
    c.v_over_CL = 0.08;
    const TaylorResult slow = run_taylor(c);
    c.v_over_CL = 0.22;
    const TaylorResult fast = run_taylor(c);
    CHECK(fast.fragment_sizes.size() > 5);
    CHECK(fast.L1 / fast.L0 < slow.L1 / slow.L0);
    CHECK(fast.energy_drift < 1e-3);
}

TEST_CASE("experiments: planar impact peak stress obeys the Rankine-Hugoniot jump rho0 U_s u_p", "[experiments][plate]") {
    // symmetric impact: u_p = v/2 in the target; σ_y = ρ0 U_s u_p behind the front (momentum
    // balance across the shock), ρ0 = 2m/(√3 r0²).  Quick 21 × 13 onto 21 × 33 at 700 m/s.
    PlateImpactConfig c = quick_plate_impact(PlateImpactConfig{});
    const PlateImpactResult r = run_plate_impact(c);
    REQUIRE(r.shock_velocity > 0.0);
    const double rho0 = 2.0 / std::sqrt(3.0);
    CHECK(r.peak_sigma_y[0] == Approx(rho0 * r.shock_velocity * 0.5 * r.v).epsilon(0.2));
    // the LJ crystal stiffens in compression: the shock outruns C_L (book: 5500 m/s vs C_L ≈ 4650)
    CHECK(r.shock_velocity > kLjCL);
    CHECK(md::kTungsten.velocity_m_s(r.shock_velocity) < 8000.0);
}

TEST_CASE("experiments: planar impact spalls only when the plates are wide enough", "[experiments][md]") {
    // docs/results/md.md (§3.2 spall study): at 700 m/s 51-wide plates (our reading of the book's sizes) show
    // no spall plane, 151 and wider do.  Half size here: flyer 11 rows onto a 21-row target
    // (h_f = 8.66 r0): 51 wide no row loses 25 % of its bonds; 101 wide a row at 10.8 r0 from the
    // free surface (1.25 h_f) does.  Tolerance: the plane within [1, 1.5] h_f.
    PlateImpactConfig c;
    c.flyer_ny = 11, c.target_ny = 21;
    c.gauge_radius = 1.2;  // five disjoint gauges in the thinner target
    c.samples = 100;
    c.flyer_nx = c.target_nx = 51;
    const PlateImpactResult narrow = run_plate_impact(c);
    CHECK(narrow.spall_depth < 0.0);
    c.flyer_nx = c.target_nx = 101;
    const PlateImpactResult wide = run_plate_impact(c);
    REQUIRE(wide.spall_depth > 0.0);
    CHECK(wide.spall_damage >= 0.25);
    CHECK(wide.spall_depth >= wide.flyer_thickness);
    CHECK(wide.spall_depth <= 1.5 * wide.flyer_thickness);
}
