#pragma once
/// \file md/Potentials.hpp
/// Pair potentials of §2.1.1 as small value types (docs/equations/md.md, eqs. 2.5–2.7).
/// Each gives V(r), the force f(r) = −dV/dr (positive repulsive), the tangent d²V/dr²
/// and force_over_r(r²) = f(r)/r, the quantity the force loop needs (LJ without a sqrt).
/// Reduced MD units: ε = 1, r0 = 1 (equilibrium spacing), m = 1; SI through md/Units.hpp.
///
/// `Shifted<P>` cuts a potential at r_c and shifts its energy, V_c(r) = V(r) − V(r_c) for
/// r < r_c and 0 beyond (LAMMPS `pair_modify shift yes`): the energy is continuous, the
/// force jumps by f(r_c) at r_c (1.6e-2 ε/r0 for LJ at the LAMMPS cutoff 2.5 σ).
#include <cmath>
#include <type_traits>
#include <variant>

namespace brittle::lattice::md {

/// The argument types of the templated members below: not an integer (a double or a GCC vector of doubles).
template <class T>
using IfReal = std::enable_if_t<!std::is_integral_v<T>, int>;

/// Lennard-Jones 6-12 (2.5) in the book's form, r0 the equilibrium distance:
/// V = ε [(r0/r)¹² − 2 (r0/r)⁶]  (= 4ε[(σ/r)¹² − (σ/r)⁶] with σ = 2^(−1/6) r0).
/// V''(r0) = 72 ε/r0²: nearest-neighbour triangular crystal C_L = sqrt(9·72/8) = 9 r0/t0.
struct LennardJones {
    double epsilon = 1.0;  ///< well depth ε_LJ [energy]
    double r0 = 1.0;       ///< equilibrium distance [length]
    // T: double, or a GCC vector of doubles (the lanes of PairTerm's loops: the same
    // arithmetic per lane, so the same bits as the scalar call).
    template <class T, IfReal<T> = 0>
    T energy(T r) const {
        const T s = r0 / r, s2 = s * s, s6 = s2 * s2 * s2;
        return epsilon * (s6 * s6 - 2.0 * s6);
    }
    template <class T, IfReal<T> = 0>
    T force(T r) const {
        const T s = r0 / r, s2 = s * s, s6 = s2 * s2 * s2;
        return 12.0 * epsilon * (s6 * s6 - s6) / r;
    }
    template <class T, IfReal<T> = 0>
    T tangent(T r) const {
        const T s = r0 / r, s2 = s * s, s6 = s2 * s2 * s2;
        return epsilon * (156.0 * s6 * s6 - 84.0 * s6) / (r * r);
    }
    /// f/r from r² (no square root): 12 ε (s¹² − s⁶)/r², s = r0/r.
    template <class T, IfReal<T> = 0>
    T force_over_r(T r2) const {
        const T ir2 = 1.0 / r2;
        const T s2 = r0 * r0 * ir2;
        const T s6 = s2 * s2 * s2;
        return 12.0 * epsilon * (s6 * s6 - s6) * ir2;
    }
};

/// Morse (2.6), dimensionless distance ρ = r/r0:  V = ε_M [e^{−2α(ρ−1)} − 2 e^{−α(ρ−1)}].
/// α_M sets the slope of the repulsive wall; V''(r0) = 2 ε_M α²/r0², so α = 6 matches LJ's
/// curvature at r0 (the default).
struct Morse {
    double epsilon = 1.0;  ///< well depth ε_M [energy]
    double r0 = 1.0;       ///< equilibrium distance [length]
    double alpha = 6.0;    ///< α_M [-]
    double energy(double r) const {
        const double e = std::exp(-alpha * (r / r0 - 1.0));
        return epsilon * (e * e - 2.0 * e);
    }
    double force(double r) const {
        const double e = std::exp(-alpha * (r / r0 - 1.0));
        return 2.0 * epsilon * alpha / r0 * (e * e - e);
    }
    double tangent(double r) const {
        const double e = std::exp(-alpha * (r / r0 - 1.0));
        return 2.0 * epsilon * alpha * alpha / (r0 * r0) * (2.0 * e * e - e);
    }
    double force_over_r(double r2) const {
        const double r = std::sqrt(r2);
        return force(r) / r;
    }
};

/// Born–Mayer (2.7): V = A_b exp(−B_b r), purely repulsive (closed-shell repulsion).
struct BornMayer {
    double A = 1.0;  ///< A_b [energy]
    double B = 1.0;  ///< B_b [1/length]
    double energy(double r) const { return A * std::exp(-B * r); }
    double force(double r) const { return A * B * std::exp(-B * r); }
    double tangent(double r) const { return A * B * B * std::exp(-B * r); }
    double force_over_r(double r2) const {
        const double r = std::sqrt(r2);
        return force(r) / r;
    }
};

/// A potential cut at r_c with its energy shifted to 0 there (see the file comment).
template <class P>
struct Shifted {
    P pot;
    double rc;
    double vc;  ///< V(r_c)
    Shifted(P p, double cutoff) : pot(p), rc(cutoff), vc(p.energy(cutoff)) {}
    template <class T, IfReal<T> = 0>  // T as for LennardJones (a vector only when P has the vector form)
    T energy(T r) const { return r < rc ? pot.energy(r) - vc : 0.0; }
    template <class T, IfReal<T> = 0>
    T force(T r) const { return r < rc ? pot.force(r) : 0.0; }
    template <class T, IfReal<T> = 0>
    T tangent(T r) const { return r < rc ? pot.tangent(r) : 0.0; }
    double force_over_r(double r2) const { return r2 < rc * rc ? pot.force_over_r(r2) : 0.0; }
};

/// Any of the three (the PairTerm dispatches once per force call, not per pair).
using PairPotential = std::variant<LennardJones, Morse, BornMayer>;

/// LAMMPS's LJ cutoff 2.5 σ in units of r0 (σ = 2^(−1/6) r0): the bench deck in.lj2d.
inline constexpr double kLammpsLjCutoff = 2.5 * 0.89089871814033930;  // 2.5 · 2^(−1/6)

}  // namespace brittle::lattice::md
