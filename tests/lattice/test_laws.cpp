// Link laws: the contract of every law in AnyLinkLaw (force = −dV/dr, tangent = d²V/dr²,
// the hot-loop forms, the contact branch, the rupture test at ε_cr and the rupture energy),
// then the Born–Mayer wall's own values (docs/equations/lattice.md L9–L12).
#include <catch2/catch.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/LinkLawValues.hpp"
#include "brittle/lattice/LinkLaws.hpp"
#include "brittle/lattice/SceneKeys.hpp"

using namespace brittle::lattice;

namespace {
/// Every value of lattice.compression: each must map to a law, and together they must
/// reach every alternative of AnyLinkLaw (checked below), so a new law is tested here.
constexpr CompressionKind kKinds[] = {CompressionKind::born_mayer, CompressionKind::hooke};

/// Central-difference step [l_c].
constexpr double kH = 1e-5;
/// Step of the coarser differences that estimate the higher derivatives in the budget [l_c].
constexpr double kD = 1e-3;
/// Relative error of fast_expm1 on |x| ≤ 8 (docs/equations/lattice.md; tested below).
constexpr double kExpm1Error = 1.5e-13;
/// Double precision unit round-off [-].
constexpr double kEps = 2.220446049250313e-16;
/// Safety factor on the estimated error budget [-].
constexpr double kSafety = 4.0;

/// The laws a scene can make, for the book's ranges: B = 5, 8, 10 (Fig. 3.38a), ε_cr = 0.1 %
/// (the book's value) and 1 %, breaking on and off.
std::vector<AnyLinkLaw> scene_laws() {
    std::vector<AnyLinkLaw> out;
    for (CompressionKind kind : kKinds)
        for (double B : {5.0, 8.0, 10.0})
            for (double eps_cr : {0.001, 0.01})
                for (bool breaking : {true, false}) {
                    LatticeParams p;
                    p.compression = kind;
                    p.wall_B = B;
                    p.eps_cr = eps_cr;
                    p.breaking = breaking;
                    out.push_back(link_law(p));
                }
    return out;
}

/// One of V(r) (intact or contact branch) with its force and tangent, for the checks below.
template <class L>
struct Branch {
    const L& law;
    bool intact;
    double V(double r, double r0, double k) const { return intact ? law.energy(r, r0, k) : law.contact_energy(r, r0, k); }
    double f(double r, double r0, double k) const { return intact ? law.force(r, r0, k) : law.contact_force(r, r0, k); }
    double t(double r, double r0, double k) const { return intact ? law.tangent(r, r0, k) : law.contact_tangent(r, r0, k); }
};

/// f = −dV/dr and tangent = −df/dr by central differences of step h on [0.7, 1.3] r0, away
/// from the branch switch at r0.  Error budget of a central difference of g: truncation
/// h² |g'''|/6 plus round-off (2 ε_g |g|)/(2h), ε_g = the relative error of g (fast_expm1's
/// 1.5e-13 plus ε); g''' is estimated from the law's own tangent by differences of step
/// kD (points within 2 kD of r0 are skipped, so those never straddle the switch), and the
/// sum is taken kSafety times.
template <class L>
void check_derivatives(const Branch<L>& b, double r0, double k) {
    const double eg = kExpm1Error + kEps;
    for (int n = 0; n <= 60; ++n) {
        const double r = r0 * (0.7 + 0.6 * n / 60.0);
        if (std::abs(r - r0) < 2 * kD) continue;
        const double tm = b.t(r - kD, r0, k), t0 = b.t(r, r0, k), tp = b.t(r + kD, r0, k);
        const double v3 = std::abs(tp - tm) / (2 * kD);            // |V'''|
        const double v4 = std::abs(tp - 2 * t0 + tm) / (kD * kD);  // |V''''|
        const double vmax = std::max({std::abs(b.V(r - kH, r0, k)), std::abs(b.V(r + kH, r0, k)), 1.0});
        const double fmax = std::max({std::abs(b.f(r - kH, r0, k)), std::abs(b.f(r + kH, r0, k)), 1.0});
        const double f_fd = -(b.V(r + kH, r0, k) - b.V(r - kH, r0, k)) / (2 * kH);
        const double t_fd = -(b.f(r + kH, r0, k) - b.f(r - kH, r0, k)) / (2 * kH);
        const double f_budget = kSafety * (kH * kH * v3 / 6 + eg * vmax / kH);
        const double t_budget = kSafety * (kH * kH * v4 / 6 + eg * fmax / kH);
        INFO("intact = " << b.intact << " r = " << r << " r0 = " << r0 << " k = " << k);
        INFO("f = " << b.f(r, r0, k) << " -dV/dr = " << f_fd << " budget " << f_budget);
        CHECK(std::abs(b.f(r, r0, k) - f_fd) <= f_budget);
        INFO("tangent = " << t0 << " -df/dr = " << t_fd << " budget " << t_budget);
        CHECK(std::abs(t0 - t_fd) <= t_budget);
    }
}

/// The whole contract for one law value.
template <class L>
void check_law(const L& law) {
    for (double r0 : {0.97, 1.0, 1.02})
        for (double k : {35.0, 50.0}) {
            INFO("law " << L::kName << " r0 = " << r0 << " k = " << k);
            check_derivatives(Branch<L>{law, true}, r0, k);
            check_derivatives(Branch<L>{law, false}, r0, k);
            // at rest: no force, no energy, on both branches
            CHECK(law.force(r0, r0, k) == 0.0);
            CHECK(law.energy(r0, r0, k) == 0.0);
            CHECK(law.contact_force(r0, r0, k) == 0.0);
            const double inv_r0 = 1.0 / r0;
            for (int n = 0; n <= 40; ++n) {
                const double r = r0 * (0.7 + 0.6 * n / 40.0);
                INFO("r = " << r);
                // the contact branch is the intact law below r0 and nothing above it
                if (r < r0) {
                    CHECK(law.contact_force(r, r0, k) == law.force(r, r0, k));
                    CHECK(law.contact_energy(r, r0, k) == law.energy(r, r0, k));
                    CHECK(law.contact_tangent(r, r0, k) == law.tangent(r, r0, k));
                } else {
                    CHECK(law.contact_force(r, r0, k) == 0.0);
                    CHECK(law.contact_energy(r, r0, k) == 0.0);
                    CHECK(law.contact_tangent(r, r0, k) == 0.0);
                }
                // the hot-loop forms: 1/r0 given (equal to round-off, r·(1/r0) vs r/r0) and
                // pair_force exactly the branch of the link's state
                CHECK(law.force(r, r0, inv_r0, k) == Approx(law.force(r, r0, k)).epsilon(1e-12).margin(1e-12 * k));
                CHECK(law.contact_force(r, r0, inv_r0, k) ==
                      Approx(law.contact_force(r, r0, k)).epsilon(1e-12).margin(1e-12 * k));
                CHECK(law.pair_force(r, r0, inv_r0, k, true) == law.force(r, r0, inv_r0, k));
                CHECK(law.pair_force(r, r0, inv_r0, k, false) == law.contact_force(r, r0, inv_r0, k));
                // with the layouts' precomputed factor: the same bits
                for (const bool intact : {true, false})
                    CHECK(std::bit_cast<std::uint64_t>(law.pair_force(r, r0, inv_r0, k, law.link_factor(r0, k), intact)) ==
                          std::bit_cast<std::uint64_t>(law.pair_force(r, r0, inv_r0, k, intact)));
                // the force loops' stretched-block form: the same bits wherever it applies
                if (r >= r0)
                    for (const bool intact : {true, false}) {
                        const double a = law.stretched_pair_force(r, r0, k, intact);
                        const double b = law.pair_force(r, r0, inv_r0, k, intact);
                        CHECK(std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b));
                    }
            }
            {  // at exactly the rest length, as a lattice at rest has it
                for (const bool intact : {true, false})
                    CHECK(std::bit_cast<std::uint64_t>(law.stretched_pair_force(r0, r0, k, intact)) ==
                          std::bit_cast<std::uint64_t>(law.pair_force(r0, r0, inv_r0, k, intact)));
            }
            // rupture: nothing below the rupture length, everything from it on, and the
            // energy lost is V there
            const double rc = law.rupture_length(r0);
            CHECK(rc > r0);
            CHECK_FALSE(law.ruptures(r0, r0));
            CHECK_FALSE(law.ruptures(std::nextafter(rc, 0.0), r0));
            CHECK(law.rupture_energy(rc, r0, k) == law.energy(rc, r0, k));
            CHECK(law.rupture_energy(1.1 * rc, r0, k) == law.energy(1.1 * rc, r0, k));
            // the nominal rupture energy is V at the rupture length (to the round-off of
            // r0 (1 + ε_cr) − r0: ~1e-13 relative at ε_cr = 0.1 %)
            CHECK(law.nominal_rupture_energy(r0, k) == Approx(law.energy(rc, r0, k)).epsilon(1e-9));
            // the law is its parameters: made back from them it computes the same bits
            const L back = L::from_parameters(law.parameters());
            CHECK(back.parameters() == law.parameters());
            for (double r : {0.8 * r0, r0, 1.0005 * r0, rc, 1.2 * rc}) {
                CHECK(back.pair_force(r, r0, inv_r0, k, true) == law.pair_force(r, r0, inv_r0, k, true));
                CHECK(back.pair_force(r, r0, inv_r0, k, false) == law.pair_force(r, r0, inv_r0, k, false));
                CHECK(back.energy(r, r0, k) == law.energy(r, r0, k));
                CHECK(back.ruptures(r, r0) == law.ruptures(r, r0));
            }
        }
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("lattice: every link law keeps the contract (F = -dV/dr, tangent, contact, rupture)",
                        "[lattice][laws]", AnyLinkLaw) {
    using L = TestType;
    STATIC_REQUIRE(LinkLaw<L>);
    check_law(L{});
    int made = 0;
    for (const AnyLinkLaw& any : scene_laws())
        if (const L* law = std::get_if<L>(&any)) {
            check_law(*law);
            ++made;
        }
    INFO(L::kName << ": no value of lattice.compression makes this law");
    CHECK(made > 0);
}

TEST_CASE("lattice: link_law maps lattice.compression, eps_cr and breaking onto the law", "[lattice][laws]") {
    for (CompressionKind kind : kKinds) {
        LatticeParams p;
        p.compression = kind;
        p.eps_cr = 0.002;
        const AnyLinkLaw law = link_law(p);
        std::visit([&](const auto& l) {
            INFO(l.kName);
            CHECK(std::string_view(l.kName) == kCompressionChoices.name(kind));  // the law's name is its scene choice
            // the book's rupture test: (λ − λ0)/λ0 ≥ ε_cr, i.e. r ≥ r0 (1 + ε_cr)
            const double r0 = 0.98, k = 50.0;
            CHECK(l.rupture_length(r0) == r0 * (1.0 + 0.002));
            CHECK(l.ruptures(r0 * (1.0 + 0.002), r0));
            CHECK_FALSE(l.ruptures(r0 * (1.0 + 0.0019), r0));
            // the energy lost at rupture is the tension energy k (r − r0)²/2 = k r0² ε_cr²/2 (D of §3.4)
            CHECK(l.rupture_energy(l.rupture_length(r0), r0, k) == Approx(0.5 * k * r0 * r0 * 0.002 * 0.002).epsilon(1e-9));
        }, law);
        p.breaking = false;
        std::visit([&](const auto& l) { CHECK_FALSE(l.ruptures(10.0, 1.0)); }, link_law(p));
    }
}

TEST_CASE("lattice: every scene law goes through its name and parameter values and back (the brittle-lammps styles)",
          "[lattice][laws]") {
    std::vector<std::string> names;
    for (const LinkLawValues& d : link_law_defaults()) {
        names.push_back(d.name);
        CHECK(d.values.size() == d.parameters.size());
    }
    CHECK(names.size() == std::variant_size_v<AnyLinkLaw>);
    std::sort(names.begin(), names.end());
    CHECK(std::adjacent_find(names.begin(), names.end()) == names.end());  // a name finds one law
    for (const AnyLinkLaw& law : scene_laws()) {
        const LinkLawValues v = link_law_values(law);
        const std::optional<AnyLinkLaw> back = make_link_law(v);
        REQUIRE(back);
        CHECK(back->index() == law.index());
        CHECK(link_law_values(*back).values == v.values);
        LinkLawValues wrong = v;
        wrong.values.push_back(1.0);
        CHECK_FALSE(make_link_law(wrong));  // a count that is not the law's
        wrong = v;
        wrong.name += "_x";
        CHECK_FALSE(make_link_law(wrong));  // a name that is no law's
    }
    // the Born-Mayer scene law as the export writes it: B, eps_cr, breaking (B also of the contacts)
    LatticeParams p;
    p.wall_B = 8.0;
    p.eps_cr = 0.002;
    p.breaking = false;
    const LinkLawValues bm = link_law_values(link_law(p));
    CHECK(bm.name == "born_mayer");
    REQUIRE(bm.values.size() == 3);
    CHECK(bm.values == std::vector<double>{8.0, 0.002, 0.0});
    CHECK(std::string(bm.parameters[0].name) == "B");
    CHECK(bm.parameters[0].contact);
    CHECK_FALSE(bm.parameters[1].contact);
    CHECK(bm.parameters[2].flag);
}

TEST_CASE("lattice: Born-Mayer wall has tangent stiffness k at zero strain and stiffens", "[lattice][laws]") {
    const BornMayerCompression bm{5.0};
    const double k = 50.0, r0 = 1.0;
    CHECK(bm.tangent(r0, r0, k) == Approx(k).epsilon(1e-14));
    CHECK(bm.force(r0, r0, k) == 0.0);
    // (2.16) at 10 % compression: f = (k r0/B)(e^{0.5} − 1) = 6.4872 (vs Hooke 5.0)
    CHECK(bm.force(0.9, r0, k) == Approx(k / 5.0 * (std::exp(0.5) - 1.0)).epsilon(1e-14));
    CHECK(bm.force(0.9, r0, k) > HookeCompression{}.force(0.9, r0, k));
    // small B recovers the Hookean law
    const BornMayerCompression soft{1e-6};
    CHECK(soft.force(0.95, r0, k) == Approx(HookeCompression{}.force(0.95, r0, k)).epsilon(1e-6));
}

TEST_CASE("lattice: fast_expm1 agrees with std::expm1 on |x| <= 8", "[lattice][laws]") {
    // the accuracy the derivative budget above and docs/equations/lattice.md state
    for (int n = -800; n <= 800; ++n) {
        const double x = n / 100.0;
        INFO("x = " << x);
        CHECK(std::abs(fast_expm1(x) - std::expm1(x)) <= kExpm1Error * std::max(std::abs(std::expm1(x)), 1e-300));
    }
    CHECK(fast_expm1(0.0) == 0.0);
}
