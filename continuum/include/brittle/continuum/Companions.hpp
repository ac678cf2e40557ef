#pragma once
/// \file Companions.hpp
/// Closed-form companions of the cavity model (§3.4.3, §4.2): peak traction (3.6)/(4.17),
/// saturation estimate (3.7)/(4.18b), static traction (3.8)/(4.18a), transition
/// velocity (4.19), and the bilinear (4.18) and parabolic (4.20) fits.  Dimensionless:
/// σ/K0 and ȧ/C_L.
#include <vector>

#include "brittle/common/Schema.hpp"

namespace brittle::continuum {

/// (3.6) = (4.17): σr^F/K0 = E0(1-ν0)/((1+ν0)(1-2ν0)) ȧ/C_L / K0 = β ȧ/C_L, β = 3(1-ν0)/(1+ν0).
double peak_traction(double nu0, double adot_over_CL);

/// (3.7) = (4.18b): saturation traction ≈ peak/3 = (1-ν0)/(1+ν0) ȧ/C_L.
/// `peak_ratio` is the peak/saturation ratio (book: 3, range [2.78, 3.12]).
double saturation_traction(double nu0, double adot_over_CL, double peak_ratio = 3.0);

/// Closed forms for the static traction (3.8)/(4.18a): σ_st/K0 = [C(ν0) σm/K0]^{1/2}.
enum class StaticCoefficient {
    penetration_note,     ///< C = 3(1-2ν)/((1+ν)(3-2ν)) = E0/((1+ν)(3-2ν)K0): reading of
                          ///< shared/reference/equations/kromm_penetration.md; 0.00866 at the
                          ///< book's lattice (printed 0.0086); the reading penetration and
                          ///< validation use too  [default]
    half_bracket,         ///< C = 3(1-2ν)/(2(1+ν)(2-3ν)): half the legible bracket (continuum note);
                          ///< equal to penetration_note at ν = 1/4, differs at ν = 0.22
    printed_bracket,      ///< C = 3(1-2ν)/((1+ν)(2-3ν)): the bracket legible in (4.19)
    compressible_zone,    ///< C = 3(1-2ν)/(4(1-ν²)): derived, compressible cracked zone (leading order)
    incompressible_zone,  ///< C = G0/K0 = 3(1-2ν)/(2(1+ν)): derived, incompressible cracked zone
    count
};
inline constexpr auto kStaticCoefficientChoices = schema::choices<StaticCoefficient>(
    {{"penetration_note", StaticCoefficient::penetration_note},
     {"half_bracket", StaticCoefficient::half_bracket},
     {"printed_bracket", StaticCoefficient::printed_bracket},
     {"compressible_zone", StaticCoefficient::compressible_zone},
     {"incompressible_zone", StaticCoefficient::incompressible_zone}});
double static_coefficient(double nu0, StaticCoefficient which);
double static_traction(double nu0, double sigma_m_over_K0, StaticCoefficient which = StaticCoefficient::penetration_note);

/// (4.19): intersection of (4.18a) and (4.18b): v_nT/C_L = (1+ν0)/(1-ν0) σ_st/K0.
double transition_velocity(double nu0, double sigma_static_over_K0);

/// (4.18): bilinear law σ = max(σ_st, slope·ȧ) with slope through the high-rate points
/// (least squares through the origin) — the book's (4.18b) slope is (1-ν0)/(1+ν0).
struct BilinearFit {
    double sigma_static;  ///< plateau σ_st/K0
    double slope;         ///< σ/K0 per ȧ/C_L on the inclined branch
    double transition() const { return sigma_static / slope; }  ///< ȧ_T/C_L
    double operator()(double adot) const { return adot < transition() ? sigma_static : slope * adot; }
};
/// Fits the slope through (ȧ_i, σ_i), i ≥ 1 (least squares through the origin); σ_st given.
BilinearFit fit_bilinear(double sigma_static, const std::vector<double>& adot, const std::vector<double>& sigma);

/// (4.20): parabola σ = σ_st + k ȧ² (zero slope at ȧ = 0), k by least squares through the points.
struct ParabolicFit {
    double sigma_static;
    double k;
    double operator()(double adot) const { return sigma_static + k * adot * adot; }
};
ParabolicFit fit_parabolic(double sigma_static, const std::vector<double>& adot, const std::vector<double>& sigma);

}  // namespace brittle::continuum
