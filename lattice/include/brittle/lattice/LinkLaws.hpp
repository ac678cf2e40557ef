#pragma once
/// \file LinkLaws.hpp
/// Link force laws as small value types (inlined into the force loops by template).
/// Convention: f(r) = −dV/dr, positive = repulsive (pushes the pair apart).
/// Every law is written in terms of the rest length r0 and the stiffness k of one
/// link, so one value of the law type serves every link.  Equations: docs/equations/lattice.md.
///
/// A link law (concept LinkLaw) holds the whole behaviour of a link: its tension and
/// compression branches while intact, its rupture test and the energy it loses at
/// rupture, and the compressive-only branch of a broken link or a contact.  The engine's
/// force loops, its diagnostics (energies, stiffness, stability bound) and the LAMMPS
/// tables all call the one law object that lattice::link_law (Engine.hpp) makes from the
/// scene's parameters, so the law that moves the particles is the law that is measured.
/// A law also names its parameters (kParameters, parameters(), from_parameters()): the
/// LAMMPS export writes them and brittle-lammps's styles read them back through the law
/// (LinkLawValues.hpp), so a new law is added here and in link_law only.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <concepts>
#include <cstddef>
#include <type_traits>
#include <variant>

namespace brittle::lattice {

/// Range of x where fast_expm1 is exact to ~1e-13 relative; beyond it x is clamped
/// (x = B(1 − r/r0) > 8 means r < (1 − 8/B) r0: 60 % compression at B = 5, far past
/// the point where the guards stop a run).
inline constexpr double kExpm1Clamp = 8.0;

/// exp(x) − 1 for the force loop, written so that it vectorizes (no calls, no
/// branches): x is clamped to [−8, 8], scaled by 1/8, a degree-15 Taylor polynomial
/// (truncation 1/16! ≈ 5e-14) gives e = expm1(x/8), and three doublings
/// expm1(2y) = e (e + 2) restore expm1(x).  Agrees with std::expm1 to ~1e-13 relative
/// on |x| ≤ 8 (tests); force and energy use the same function, so F = −dV/dr holds exactly.
/// Always inlined: a call in the force loops would stop them from vectorizing.
[[gnu::always_inline]] inline double fast_expm1(double x) noexcept {
    x = x > kExpm1Clamp ? kExpm1Clamp : (x < -kExpm1Clamp ? -kExpm1Clamp : x);
    const double y = x * 0.125;
    // Estrin evaluation of Σ_{n=1}^{15} y^n / n!
    const double y2 = y * y, y4 = y2 * y2, y8 = y4 * y4;
    const double a0 = 1.0 + y * (1.0 / 2.0), a1 = 1.0 / 6.0 + y * (1.0 / 24.0);
    const double a2 = 1.0 / 120.0 + y * (1.0 / 720.0), a3 = 1.0 / 5040.0 + y * (1.0 / 40320.0);
    const double a4 = 1.0 / 362880.0 + y * (1.0 / 3628800.0), a5 = 1.0 / 39916800.0 + y * (1.0 / 479001600.0);
    const double a6 = 1.0 / 6227020800.0 + y * (1.0 / 87178291200.0), a7 = 1.0 / 1307674368000.0;
    const double b0 = a0 + y2 * a1, b1 = a2 + y2 * a3, b2 = a4 + y2 * a5, b3 = a6 + y2 * a7;
    const double c0 = b0 + y4 * b1, c1 = b2 + y4 * b3;
    double e = y * (c0 + y8 * c1);
    e = e * (e + 2.0);
    e = e * (e + 2.0);
    e = e * (e + 2.0);
    return e;
}

/// c ? a : b, as a bitwise blend where the instruction set has the vector integer operations
/// for it (AVX2 and wider): the same value as the conditional, written without control flow
/// so that the compiler cannot turn the force loops' selects back into branches and masked
/// stores (slow on AMD CPUs) when it threads jumps.  Below AVX2 (no 64-bit vector compares,
/// no masked stores) the conditional itself is what vectorizes.
[[gnu::always_inline]] inline double bit_select(bool c, double a, double b) noexcept {
#if defined(__AVX2__)
    const std::uint64_t m = std::uint64_t{0} - static_cast<std::uint64_t>(c);
    return std::bit_cast<double>((std::bit_cast<std::uint64_t>(a) & m) | (std::bit_cast<std::uint64_t>(b) & ~m));
#else
    return c ? a : b;
#endif
}

/// One parameter of a link law, as brittle-lammps's styles take it on their command lines
/// (`bond_style brittle LAW P1 P2 …`, `pair_style brittle/contact LAW C1 C2 … LAMBDA K`) and
/// keep it in their restart files.  A law lists its parameters in kParameters and gives
/// their values in the same order (parameters()); from_parameters() makes the law from them.
struct LawParameter {
    const char* name = "";  ///< as the styles' usage lines name it
    bool contact = false;   ///< the contact branch uses it (pair_style brittle/contact takes only these)
    bool flag = false;      ///< a yes/no switch: written "yes" / "no", held as 1 / 0
};

/// a followed by b (the parameter lists of a law made of parts).
template <class T, std::size_t A, std::size_t B>
constexpr std::array<T, A + B> join(const std::array<T, A>& a, const std::array<T, B>& b) {
    std::array<T, A + B> out{};
    for (std::size_t i = 0; i < A; ++i) out[i] = a[i];
    for (std::size_t i = 0; i < B; ++i) out[A + i] = b[i];
    return out;
}

/// Hookean law in compression (the book's option "H", Fig. 3.38a):
/// f = k (r0 − r), V = k (r0 − r)²/2, for r < r0.
struct HookeCompression {
    static constexpr const char* kName = "hooke";      ///< the scene's lattice.compression value
    static constexpr const char* kLabel = "Hookean";   ///< for file headers
    static constexpr std::array<LawParameter, 0> kParameters{};  ///< none
    std::array<double, 0> parameters() const noexcept { return {}; }
    static HookeCompression from_parameters(const std::array<double, 0>& /*v*/) noexcept { return {}; }
    double force(double r, double r0, double k) const noexcept { return k * (r0 - r); }
    /// force() with 1/r0 precomputed (the force loop)
    double force(double r, double r0, double /*inv_r0*/, double k) const noexcept { return k * (r0 - r); }
    /// The per-link factor of force() that the force loops precompute once per link: none (k).
    double factor(double /*r0*/, double k) const noexcept { return k; }
    /// force() from 1/r0 and factor(r0, k), precomputed (the same bits)
    double force(double r, double r0, double /*inv_r0*/, double k, double /*factor*/) const noexcept { return k * (r0 - r); }
    double energy(double r, double r0, double k) const noexcept { const double d = r0 - r; return 0.5 * k * d * d; }
    double tangent(double /*r*/, double /*r0*/, double k) const noexcept { return k; }
};

/// Born–Mayer-type repulsive wall, eq. (2.16) as reconstructed (Fig. 2.3;
/// Krajcinovic & Mastilovic 1999): f = (k r0/B) [exp(B (1 − r/r0)) − 1] for r < r0.
/// Tangent stiffness at r = r0 is k (continuous with the Hookean tension branch);
/// it stiffens as k exp(B(1 − r/r0)) under compression.  B → 0 recovers HookeCompression.
struct BornMayerCompression {
    static constexpr const char* kName = "born_mayer";          ///< the scene's lattice.compression value
    static constexpr const char* kLabel = "Born-Mayer (2.16)";  ///< for file headers
    double B = 5.0;  ///< wall steepness [-] (book: 5, 8, 10)
    static constexpr std::array<LawParameter, 1> kParameters{{{"B", true, false}}};  ///< B, also of the contacts
    std::array<double, 1> parameters() const noexcept { return {B}; }
    static BornMayerCompression from_parameters(const std::array<double, 1>& v) noexcept { return {v[0]}; }
    double force(double r, double r0, double k) const noexcept {
        return k * r0 / B * fast_expm1(B * (1.0 - r / r0));
    }
    /// force() with 1/r0 precomputed (the force loop; saves a division)
    double force(double r, double r0, double inv_r0, double k) const noexcept {
        return force(r, r0, inv_r0, k, factor(r0, k));
    }
    /// The per-link factor of force() that the force loops precompute once per link: k r0/B
    /// (a division per link and step otherwise, on the divider the square root also needs).
    double factor(double r0, double k) const noexcept { return k * r0 / B; }
    /// force() from 1/r0 and factor(r0, k), precomputed (the same bits)
    double force(double r, double /*r0*/, double inv_r0, double /*k*/, double factor) const noexcept {
        return factor * fast_expm1(B * (1.0 - r * inv_r0));
    }
    /// V(r) = ∫_r^{r0} f ds = (k r0/B) [ (r0/B)(exp(B(1−r/r0)) − 1) − (r0 − r) ].
    double energy(double r, double r0, double k) const noexcept {
        return k * r0 / B * (r0 / B * fast_expm1(B * (1.0 - r / r0)) - (r0 - r));
    }
    double tangent(double r, double r0, double k) const noexcept { return k * std::exp(B * (1.0 - r / r0)); }
};

/// What a link law provides, for one link of rest length r0 and stiffness k at length r
/// (inv_r0 = 1/r0, precomputed by the force loops):
/// - kName, the scene's name of the law (lattice.compression), and kLabel, for file headers;
/// - kParameters (std::array<LawParameter, N>), parameters() (their values, in that order)
///   and from_parameters(values) (the law they make: from_parameters(law.parameters()) is law);
/// - intact link: force (f = −dV/dr), energy V, tangent d²V/dr²; the hot-loop force with inv_r0;
/// - rupture: ruptures(r, r0) (the link breaks for good at this length), rupture_length(r0)
///   (the shortest length at which it does), rupture_energy (the V an intact link holds
///   when it breaks at r, booked by the energy balance), nominal_rupture_energy(r0, k) (the V
///   it holds at exactly rupture_length(r0): the energy a broken link has cost, as the
///   cavity's region energies count it);
/// - broken link or contact (compressive only, below r0): contact_force, contact_energy,
///   contact_tangent, and the hot-loop contact_force with inv_r0;
/// - pair_force(r, r0, inv_r0, k, intact): force() if intact, else contact_force(), with
///   one evaluation of what the two share (the force loops' primitive; bit-identical to
///   the two calls), and stretched_pair_force(r, r0, k, intact), the same for r ≥ r0
///   without the compression branch (the compression branch acts below r0 only);
/// - link_factor(r0, k), a per-link factor the force loops precompute when they lay the links
///   out, and pair_force(r, r0, inv_r0, k, factor, intact) with it (the same bits).
template <class T>
concept LinkLaw = requires(const T& law, double r, double r0, double inv_r0, double k, bool intact) {
    { T::kName } -> std::convertible_to<const char*>;
    { T::kLabel } -> std::convertible_to<const char*>;
    { T::kParameters } -> std::convertible_to<std::array<LawParameter, T::kParameters.size()>>;
    { law.parameters() } -> std::same_as<std::array<double, T::kParameters.size()>>;
    { T::from_parameters(law.parameters()) } -> std::same_as<T>;
    { law.force(r, r0, k) } -> std::same_as<double>;
    { law.force(r, r0, inv_r0, k) } -> std::same_as<double>;
    { law.energy(r, r0, k) } -> std::same_as<double>;
    { law.tangent(r, r0, k) } -> std::same_as<double>;
    { law.ruptures(r, r0) } -> std::same_as<bool>;
    { law.rupture_length(r0) } -> std::same_as<double>;
    { law.rupture_energy(r, r0, k) } -> std::same_as<double>;
    { law.nominal_rupture_energy(r0, k) } -> std::same_as<double>;
    { law.contact_force(r, r0, k) } -> std::same_as<double>;
    { law.contact_force(r, r0, inv_r0, k) } -> std::same_as<double>;
    { law.contact_energy(r, r0, k) } -> std::same_as<double>;
    { law.contact_tangent(r, r0, k) } -> std::same_as<double>;
    { law.pair_force(r, r0, inv_r0, k, intact) } -> std::same_as<double>;
    { law.stretched_pair_force(r, r0, k, intact) } -> std::same_as<double>;
    { law.link_factor(r0, k) } -> std::same_as<double>;
    { law.pair_force(r, r0, inv_r0, k, law.link_factor(r0, k), intact) } -> std::same_as<double>;
};

/// The book's link (§2.2, L9–L12): Hookean and perfectly brittle in tension
/// (f = −k (r − r0), V = k (r − r0)²/2 for r ≥ r0; it breaks for good at strain ε_cr,
/// r ≥ r0 (1 + ε_cr)), `Compression` below r0; broken, or as a contact, it keeps the
/// compression branch below r0 and carries nothing above it (Fig. 2.6).
template <class Compression>
struct BrittleLink {
    static constexpr const char* kName = Compression::kName;
    static constexpr const char* kLabel = Compression::kLabel;
    /// The compression branch's parameters, then ε_cr and whether links break.
    static constexpr auto kParameters =
        join(Compression::kParameters, std::array<LawParameter, 2>{{{"eps_cr", false, false}, {"breaking", false, true}}});
    Compression compression;

    BrittleLink() = default;
    /// eps_cr: the rupture strain ε_cr [-]; breaking = false: links never rupture (lattice.breaking).
    BrittleLink(Compression c, double eps_cr, bool breaking) noexcept
        : compression(c), eps_cr_(eps_cr), stretch_cr_(1.0 + eps_cr), breaking_(breaking) {}

    double eps_cr() const noexcept { return eps_cr_; }
    bool breaking() const noexcept { return breaking_; }
    std::array<double, kParameters.size()> parameters() const noexcept {
        std::array<double, kParameters.size()> v{};
        const auto c = compression.parameters();
        for (std::size_t i = 0; i < c.size(); ++i) v[i] = c[i];
        v[c.size()] = eps_cr_;
        v[c.size() + 1] = breaking_ ? 1.0 : 0.0;
        return v;
    }
    static BrittleLink from_parameters(const std::array<double, kParameters.size()>& v) noexcept {
        std::array<double, Compression::kParameters.size()> c{};
        for (std::size_t i = 0; i < c.size(); ++i) c[i] = v[i];
        return BrittleLink(Compression::from_parameters(c), v[c.size()], v[c.size() + 1] != 0.0);
    }

    // ---- intact ----
    double force(double r, double r0, double k) const noexcept {
        return r < r0 ? compression.force(r, r0, k) : k * (r0 - r);
    }
    double force(double r, double r0, double inv_r0, double k) const noexcept {
        return r < r0 ? compression.force(r, r0, inv_r0, k) : k * (r0 - r);
    }
    double energy(double r, double r0, double k) const noexcept {
        if (r < r0) return compression.energy(r, r0, k);
        return tension_energy(r, r0, k);
    }
    double tangent(double r, double r0, double k) const noexcept { return r < r0 ? compression.tangent(r, r0, k) : k; }

    // ---- rupture ----
    double rupture_length(double r0) const noexcept { return r0 * stretch_cr_; }
    bool ruptures(double r, double r0) const noexcept { return breaking_ && r >= rupture_length(r0); }
    /// The energy an intact link holds when it breaks at r: V(r) (its tension branch, as
    /// links break in tension, r ≥ r0 (1 + ε_cr) > r0).
    double rupture_energy(double r, double r0, double k) const noexcept { return energy(r, r0, k); }
    /// The tension energy at exactly r0 (1 + ε_cr): k r0² ε_cr²/2 (the book's D per broken link, §3.4).
    double nominal_rupture_energy(double r0, double k) const noexcept { return 0.5 * k * r0 * r0 * (eps_cr_ * eps_cr_); }

    // ---- broken link or contact ----
    double contact_force(double r, double r0, double k) const noexcept { return r < r0 ? compression.force(r, r0, k) : 0.0; }
    double contact_force(double r, double r0, double inv_r0, double k) const noexcept {
        return r < r0 ? compression.force(r, r0, inv_r0, k) : 0.0;
    }
    double contact_energy(double r, double r0, double k) const noexcept { return r < r0 ? compression.energy(r, r0, k) : 0.0; }
    double contact_tangent(double r, double r0, double k) const noexcept { return r < r0 ? compression.tangent(r, r0, k) : 0.0; }

    // ---- the force loops' primitive ----
    double pair_force(double r, double r0, double inv_r0, double k, bool intact) const noexcept {
        return pair_force(r, r0, inv_r0, k, link_factor(r0, k), intact);
    }
    /// The per-link factor of the compression branch that the force loops precompute when
    /// they lay the links out (the compression law's factor(r0, k); for the stiffness k ≥ 0).
    double link_factor(double r0, double k) const noexcept { return compression.factor(r0, k); }
    /// pair_force() with link_factor(r0, k) precomputed: the same bits.
    double pair_force(double r, double r0, double inv_r0, double k, double factor, bool intact) const noexcept {
        // the compression branch holds for both states; Hookean tension only for an intact link
        const double fc = compression.force(r, r0, inv_r0, k, factor);
        return bit_select(r < r0, fc, stretched_pair_force(r, r0, k, intact));
    }
    /// pair_force() of a link at or beyond its rest length (r ≥ r0), bit for bit, without
    /// evaluating the compression branch: the force loops take it for a block of links
    /// none of which is compressed.
    double stretched_pair_force(double r, double r0, double k, bool intact) const noexcept {
        return bit_select(intact, k * (r0 - r), 0.0);
    }

private:
    double eps_cr_ = 0.001;      ///< ε_cr [-] (the book's 0.1 %)
    double stretch_cr_ = 1.001;  ///< 1 + ε_cr: the rupture stretch r/r0 [-] (kept: the force loops' rupture test)
    bool breaking_ = true;       ///< false: links never rupture

    static double tension_energy(double r, double r0, double k) noexcept {
        const double d = r - r0;
        return 0.5 * k * d * d;
    }
};

/// The book's link with the reconstructed Born–Mayer wall (lattice.compression = "born_mayer").
using BornMayerLink = BrittleLink<BornMayerCompression>;
/// The book's link with the Hookean compression branch (lattice.compression = "hooke").
using HookeLink = BrittleLink<HookeCompression>;

/// Every link law a lattice can run, one alternative per value of lattice.compression;
/// lattice::link_law (Engine.hpp) chooses one.  The engine visits it once per force
/// evaluation; tests/lattice/test_laws.cpp checks every alternative against the contract.
using AnyLinkLaw = std::variant<BornMayerLink, HookeLink>;

/// Whether every alternative of a std::variant satisfies LinkLaw.
template <class V>
struct AllLinkLaws : std::false_type {};
template <class... L>
struct AllLinkLaws<std::variant<L...>> : std::bool_constant<(LinkLaw<L> && ...)> {};
static_assert(AllLinkLaws<AnyLinkLaw>::value, "every alternative of AnyLinkLaw must satisfy LinkLaw");

}  // namespace brittle::lattice
