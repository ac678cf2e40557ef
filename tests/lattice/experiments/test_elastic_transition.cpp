// Appendix D: the short-time → long-time elastic transition of the natural tension set-up.
#include <catch2/catch.hpp>

#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/experiments/ElasticTransition.hpp"

using namespace brittle::lattice;

namespace {
/// 21 × 61, elastic, long enough (40 t0) that the long-time slope averages over the
/// reflections (each transit of the half length is ≈ 3.5 t0 here).
ElasticTransitionConfig small(double alpha) {
    ElasticTransitionConfig c;
    c.lattice.nx = 21;
    c.lattice.ny = 61;
    c.lattice.alpha_l = alpha;
    c.lattice.beta_l = 1.0;
    c.lattice.breaking = false;
    c.t_end_over_t0 = 40.0;
    c.long_fit_from_over_t0 = 8.0;
    return c;
}
}  // namespace

TEST_CASE("experiments: Appendix D ideal lattice goes from C11 (short time) to the Born E^(eps) (long time), nu to 1/3",
          "[experiments][transition]") {
    const ElasticTransitionResult r = run_elastic_transition(small(1.0));
    const ReducedConstants k0 = ReducedConstants::make(50.0);
    // Appendix D (D1): E_st ≈ C11^(ε) (lateral inertia: uniaxial strain) — 3√3/4 k̄ = 64.95
    CHECK(r.E_st == Approx(k0.C11).epsilon(0.02));
    // long time: E_lt = (8/9) C11 = E^(ε) = (2/√3) k̄ = 57.74 (A9; Monette & Anderson's 57.7)
    CHECK(r.E_lt == Approx(k0.E_eps).epsilon(0.03));
    CHECK(r.E_st > r.E_lt);
    // ν^(ε) of the ideal triangular lattice 1/3 (A9)
    CHECK(r.nu_lt == Approx(1.0 / 3.0).epsilon(0.03));
    // the transition time is of the order of t0 = 2π l_c/C_L (D2): here within 0.5–4 t0
    CHECK(r.t_transition / r.t0 > 0.5);
    CHECK(r.t_transition / r.t0 < 4.0);
}

TEST_CASE("experiments: Appendix D strong geometric disorder lowers the long-time nu from 1/3 toward 1/4",
          "[experiments][transition]") {
    // Appendix D: for α_l = 0.02 "the lower bound of ν_lt settles at 1/4"; ideal: 1/3
    const ElasticTransitionResult r = run_elastic_transition(small(0.02));
    CHECK(r.nu_lt < 0.32);
    CHECK(r.nu_lt > 0.24);
    CHECK(r.E_lt < ReducedConstants::make(50.0).E_eps);  // disorder softens the lattice
}

TEST_CASE("experiments: fit_slope recovers a line", "[experiments][transition]") {
    std::vector<double> x, y;
    for (int k = 0; k < 20; ++k) x.push_back(k), y.push_back(3.0 - 2.5 * k);
    CHECK(fit_slope(x, y, 0.0, 19.0) == Approx(-2.5).epsilon(1e-12));
    CHECK(fit_slope(x, y, 5.0, 9.0) == Approx(-2.5).epsilon(1e-12));
}
