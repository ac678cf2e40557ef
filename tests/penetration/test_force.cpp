// penetration: axial force — closed forms (4.31, 4.32, 4.36) against adaptive quadrature of (4.24).
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "brittle/common/Error.hpp"
#include "brittle/penetration/Penetration.hpp"

using namespace brittle::penetration;
using Catch::Matchers::WithinRel;

namespace {
struct Case {
    Target target;
    Projectile proj;
};
Case concrete() { return {concrete_table_4_3(), concrete_projectile_table_4_4()}; }
Case limestone() { return {limestone_table_4_3(), limestone_projectile_table_4_4()}; }
const OgiveNose& ogive(const Projectile& p) { return dynamic_cast<const OgiveNose&>(*p.nose); }
}  // namespace

TEST_CASE("penetration.force.bilinear_closed_form_vs_quadrature", "[penetration]") {
    // Required: 1e-10 relative agreement; quadrature requested at 1e-13.
    for (const Case& c : {concrete(), limestone()}) {
        auto law = std::make_shared<BilinearLaw>(bilinear_law(c.target));
        for (double mu : {0.0, 0.1, 0.2, 0.5}) {
            const OgiveBilinearForce closed(ogive(c.proj), *law, mu);
            const QuadratureForce quad(c.proj.nose, law, mu, QuadratureOptions{1e-13});
            for (double v : {0.0, 50.0, 130.0, 200.0, 218.0, 250.0, 400.0, 800.0, 1500.0, 3000.0}) {
                INFO(c.target.name << " mu=" << mu << " v=" << v);
                const ForceEstimate q = quad.evaluate(v);
                CHECK_THAT(closed.force_N(v), WithinRel(q.value_N, 1e-10));
                CHECK(q.abs_error_N <= 1e-12 * q.value_N);
            }
        }
    }
}

TEST_CASE("penetration.force.parabolic_closed_form_vs_quadrature", "[penetration]") {
    for (const Case& c : {concrete(), limestone()}) {
        auto law = std::make_shared<ParabolicLaw>(parabolic_law(c.target));
        for (double mu : {0.0, 0.1, 0.2}) {
            const OgiveParabolicForce closed(ogive(c.proj), *law, mu);
            const QuadratureForce quad(c.proj.nose, law, mu, QuadratureOptions{1e-13});
            for (double v : {0.0, 100.0, 700.0, 1500.0}) {
                INFO(c.target.name << " mu=" << mu << " v=" << v);
                CHECK_THAT(closed.force_N(v), WithinRel(quad.force_N(v), 1e-10));
            }
        }
    }
}

TEST_CASE("penetration.force.static_regime_and_continuity", "[penetration]") {
    const Case c = concrete();
    const BilinearLaw law = bilinear_law(c.target);
    for (double mu : {0.0, 0.2}) {
        const OgiveBilinearForce f(ogive(c.proj), law, mu);
        const double vzT = f.v_zT_m_s();
        // Fully static below v_zT = v_nT / cos θ0 (4.30): F = F_st (4.31), flat.
        CHECK(f.force_N(0.0) == f.static_force_N());
        CHECK(f.force_N(vzT) == f.static_force_N());
        CHECK(f.theta_T(0.5 * vzT) == ogive(c.proj).theta0());
        // (4.32) at the switch equals (4.31): continuity to round-off, and a small step is small.
        CHECK_THAT(f.force_N(vzT * (1.0 + 1e-12)), WithinRel(f.static_force_N(), 1e-11));
        const double dv = 1e-3;
        CHECK(std::abs(f.force_N(vzT + dv) - f.static_force_N()) < 1e-6 * f.static_force_N());
        // F_st = π a² σ_st (1 + 4 μ ψ² (π/2 − θ0 − sin θ0 cos θ0)) (4.31): at μ = 0 exactly π a² σ_st.
        if (mu == 0.0) {
            const double a = c.proj.nose->shank_radius_m();
            CHECK_THAT(f.static_force_N(), WithinRel(std::numbers::pi * a * a * law.static_Pa(), 1e-14));
        }
    }
}

TEST_CASE("penetration.force.mu0_nose_factor", "[penetration]") {
    // μ = 0: B_F/(π a² A3/C_L²) = (8ψ−1)/(24ψ²), Forrestal's nose factor N (ψ = 3: 0.1064815).
    CHECK(ogive_dynamic_factor(3.0, 0.0) == Approx(0.1064815).epsilon(1e-6));
    for (double psi : {0.5, 1.0, 2.0, 3.0, 4.5, 10.0}) {
        INFO("psi=" << psi);
        CHECK_THAT(ogive_dynamic_factor(psi, 0.0), WithinRel(forrestal_nose_factor(psi), 1e-12));
        CHECK(ogive_static_factor(psi, 0.0) == 1.0);
        // Independent of the closed form: the quadrature of a pure quadratic law σ = ρ ȧ² (plus
        // 1 Pa so that the law is admissible) gives F = π a² (1 + N ρ v²).
        const double a = 0.01, rho = 2000.0, CL = 3000.0, v = 800.0;
        auto law = std::make_shared<ParabolicLaw>(1.0, 0.0, rho * CL * CL, CL);
        const QuadratureForce q(std::make_shared<OgiveNose>(a, psi), law, 0.0, QuadratureOptions{1e-13});
        const double N = (q.force_N(v) / (std::numbers::pi * a * a) - 1.0) / (rho * v * v);
        CHECK_THAT(N, WithinRel((8.0 * psi - 1.0) / (24.0 * psi * psi), 1e-11));
        // with friction, the closed-form factors against the same quadrature (1e-10)
        const double mu = 0.3;
        const QuadratureForce qm(std::make_shared<OgiveNose>(a, psi), law, mu, QuadratureOptions{1e-13});
        const double N_mu = (qm.force_N(v) / (std::numbers::pi * a * a) - ogive_static_factor(psi, mu)) / (rho * v * v);
        CHECK_THAT(N_mu, WithinRel(ogive_dynamic_factor(psi, mu), 1e-10));
    }
}

TEST_CASE("penetration.force.table_reproduces_bilinear", "[penetration]") {
    // A table holding the bilinear law's nodes (including the corner v_nT) is the same
    // piecewise-linear function: the tabulated force must match the closed form (4.32).
    const Case c = concrete();
    const BilinearLaw b = bilinear_law(c.target);
    const double K0 = c.target.K0_Pa, CL = c.target.C_L_m_s, xT = b.transition_velocity_m_s() / CL;
    auto table = std::make_shared<TabulatedLaw>(std::vector<double>{0.0, xT, 0.5},
                                                std::vector<double>{b.static_Pa() / K0, b.static_Pa() / K0, b.traction_Pa(0.5 * CL) / K0},
                                                K0, CL);
    const OgiveBilinearForce closed(ogive(c.proj), b, 0.2);
    const QuadratureForce quad(c.proj.nose, table, 0.2, QuadratureOptions{1e-13});
    for (double v : {100.0, 300.0, 1000.0, 1500.0}) CHECK_THAT(quad.force_N(v), WithinRel(closed.force_N(v), 1e-10));
}

TEST_CASE("penetration.force.quadrature_error_estimate_and_failure", "[penetration]") {
    const Case c = concrete();
    auto law = std::make_shared<BilinearLaw>(bilinear_law(c.target));
    const OgiveBilinearForce closed(ogive(c.proj), *law, 0.1);
    // The error estimate bounds the achieved error at a loose tolerance (no breakpoints help
    // here: v = 1000 m/s puts θ_T inside the nose).
    const QuadratureForce loose(c.proj.nose, law, 0.1, QuadratureOptions{1e-4, 0.0, 200, 1});
    const ForceEstimate e = loose.evaluate(1000.0);
    CHECK(std::abs(e.value_N - closed.force_N(1000.0)) <= e.abs_error_N + 1e-4 * e.value_N);
    CHECK(e.evaluations >= 15);
    // An unreachable request (round-off level with a one-interval workspace) fails loudly.
    const QuadratureForce impossible(c.proj.nose, law, 0.1, QuadratureOptions{1e-17, 0.0, 1, 1});
    CHECK_THROWS_AS(impossible.evaluate(1000.0), brittle::NumericalError);
}

TEST_CASE("penetration.force.bad_input", "[penetration]") {
    auto law = std::make_shared<BilinearLaw>(1e8, 1e6);
    CHECK_THROWS_AS(OgiveNose(0.01, 0.49), brittle::ValidityError);
    CHECK_THROWS_AS(OgiveNose(-0.01, 3.0), brittle::ValidityError);
    CHECK_THROWS_AS(QuadratureForce(std::make_shared<OgiveNose>(0.01, 3.0), law, -0.1), brittle::ValidityError);
    CHECK_THROWS_AS(OgiveBilinearForce(OgiveNose(0.01, 3.0), *law, -0.1), brittle::ValidityError);
    CHECK_THROWS_AS(BilinearLaw(-1.0, 1.0), brittle::ValidityError);
    CHECK_THROWS_AS(OgiveParabolicForce(OgiveNose(0.01, 3.0), ParabolicLaw(1e8, 1e6, 1e9, 1000.0), 0.1),
                    brittle::ValidityError);
    Projectile p = concrete_projectile_table_4_4();
    p.mass_kg = -1.0;
    CHECK_THROWS_AS(validate(p), brittle::ValidityError);
}

TEST_CASE("penetration.force.table_closed_form_vs_quadrature", "[penetration]") {
    // OgiveTableForce (exact piecewise integration) against GSL quadrature of the same
    // table: 1e-10 relative, inside the table, below its first node and extrapolated above.
    const Case c = concrete();
    const auto& nose = ogive(c.proj);
    const double K0 = c.target.K0_Pa, CL = c.target.C_L_m_s;
    const ParabolicLaw par = parabolic_law(c.target);
    std::vector<double> x, y;
    for (int i = 0; i <= 40; ++i) {
        x.push_back(0.02 + 0.3 * i / 40.0);  // starts above 0: the constant rule below is exercised
        y.push_back(par.traction_Pa(x.back() * CL) / K0);
    }
    auto table = std::make_shared<TabulatedLaw>(x, y, K0, CL);
    for (double mu : {0.0, 0.2}) {
        const OgiveTableForce closed(nose, table, mu);
        const QuadratureForce quad(c.proj.nose, table, mu, QuadratureOptions{1e-13});
        for (double v : {0.0, 50.0, 300.0, 1000.0, 1500.0, 2500.0}) {
            INFO("mu=" << mu << " v=" << v);
            CHECK_THAT(closed.force_N(v), WithinRel(quad.force_N(v), 1e-10));
        }
    }
    // and the bilinear corner table reproduces (4.32)
    const BilinearLaw b = bilinear_law(c.target);
    const double xT = b.transition_velocity_m_s() / CL;
    auto corner = std::make_shared<TabulatedLaw>(std::vector<double>{0.0, xT, 0.5},
                                                 std::vector<double>{b.static_Pa() / K0, b.static_Pa() / K0, b.traction_Pa(0.5 * CL) / K0},
                                                 K0, CL);
    const OgiveTableForce tf(nose, corner, 0.1);
    const OgiveBilinearForce bf(nose, b, 0.1);
    for (double v : {100.0, 219.0, 700.0, 1500.0}) CHECK_THAT(tf.force_N(v), WithinRel(bf.force_N(v), 1e-12));
}

TEST_CASE("penetration.force.table_kink_next_to_the_shank", "[penetration]") {
    // Regression: a table node whose crossing angle θ_k = arccos(ȧ_k/v) falls 5.5e-8 rad
    // above the ogive's θ0 leaves a sliver piece holding almost none of the force; asking
    // it for epsrel of its own value ended in GSL's roundoff error (validation, full size:
    // limestone, continuum table, v_z = 1472.85 m/s).  The tolerance is now relative to the
    // whole force.  Reference: the exact piecewise integration, 1e-10 relative.
    const Case c = limestone();
    const auto& nose = ogive(c.proj);
    const double K0 = c.target.K0_Pa, CL = c.target.C_L_m_s;
    const ParabolicLaw par = parabolic_law(c.target);
    std::vector<double> x, y;
    for (int i = 0; i <= 30; ++i) {
        x.push_back(0.04 + 0.16 * i / 30.0);
        y.push_back(par.traction_Pa(x.back() * CL) / K0);
    }
    auto table = std::make_shared<TabulatedLaw>(x, y, K0, CL);
    const double theta0 = std::asin(1.0 - 1.0 / (2.0 * 3.0));  // ψ = 3 (Table 4.4)
    for (double gap : {5.5e-8, 1e-10, 1e-13}) {
        const double v = x[20] * CL / std::cos(theta0 + gap);
        const OgiveTableForce closed(nose, table, 0.1);
        const QuadratureForce quad(c.proj.nose, table, 0.1);
        INFO("gap=" << gap << " v=" << v);
        CHECK_NOTHROW(quad.force_N(v));
        CHECK_THAT(quad.force_N(v), WithinRel(closed.force_N(v), 1e-10));
    }
}
