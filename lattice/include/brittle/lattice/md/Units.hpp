#pragma once
/// \file md/Units.hpp
/// Reduced MD units ↔ SI in one place (§3.1.4).  Reduced: ε_LJ = 1 (energy), r0 = 1
/// (length), m = 1 (mass), k_B = 1 (temperature in ε/k_B); time unit t0 = r0 sqrt(m/ε).
/// Stress in 2D is force per length [ε/r0²]; it is turned into Pa per unit thickness r0
/// (the 2D crystal read as a slab one interatomic distance thick): σ[Pa] = σ* ε/r0³.
namespace brittle::lattice::md {

/// Boltzmann's constant [J/K] (SI 2019, exact).
inline constexpr double kBoltzmann = 1.380649e-23;

/// A material preset: the SI values of the three reduced base units.
struct MdPreset {
    const char* name;
    double mass_kg;     ///< m [kg]
    double r0_m;        ///< r0 [m]
    double epsilon_J;   ///< ε [J]

    double time_unit_s() const;          ///< t0 = r0 sqrt(m/ε) [s]
    double velocity_unit_m_s() const { return r0_m / time_unit_s(); }   ///< r0/t0 [m/s]
    double temperature_unit_K() const { return epsilon_J / kBoltzmann; } ///< ε/k_B [K]
    double stress_unit_Pa() const { return epsilon_J / (r0_m * r0_m * r0_m); } ///< ε/r0³ [Pa] (2D stress per thickness r0)
    double time_s(double t) const { return t * time_unit_s(); }
    double velocity_m_s(double v) const { return v * velocity_unit_m_s(); }
    double velocity_reduced(double v_m_s) const { return v_m_s / velocity_unit_m_s(); }
    double temperature_K(double T) const { return T * temperature_unit_K(); }
    double temperature_reduced(double T_K) const { return T_K / temperature_unit_K(); }
    double stress_Pa(double s) const { return s * stress_unit_Pa(); }
};

/// Tungsten of §3.1.4: m = 3e-25 kg (183.85 g/mol), r0 ≈ 2.8e-10 m, ε_LJ ≈ 8e-20 J (from
/// the sublimation energy).  Then t0 = 5.42e-13 s, r0/t0 = 516.4 m/s, ε/k_B = 5794 K,
/// ε/r0³ = 3.644 GPa; C_L = 9 r0/t0 = 4648 m/s.
inline constexpr MdPreset kTungsten{"tungsten", 3e-25, 2.8e-10, 8e-20};

}  // namespace brittle::lattice::md
