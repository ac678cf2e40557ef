#include "brittle/continuum/Companions.hpp"

#include <cmath>
#include <stdexcept>

#include "brittle/common/Error.hpp"

namespace brittle::continuum {

double peak_traction(double nu0, double adot) {
    // (3.6)/(4.17): σr^F = E0(1−ν0)/((1+ν0)(1−2ν0)) ȧ/C_L = ρ0 C_L ȧ; over K0 = E0/(3(1−2ν0)):
    // σr^F/K0 = 3(1−ν0)/(1+ν0) · ȧ/C_L = β ȧ/C_L.
    return 3.0 * (1.0 - nu0) / (1.0 + nu0) * adot;
}

double saturation_traction(double nu0, double adot, double peak_ratio) {
    // (3.7)/(4.18b): σ_sat = σ^F / peak_ratio (book: ratio 3 ⇒ (1−ν0)/(1+ν0) ȧ/C_L).
    return peak_traction(nu0, adot) / peak_ratio;
}

double static_coefficient(double nu, StaticCoefficient which) {
    switch (which) {
        case StaticCoefficient::penetration_note: return 3.0 * (1.0 - 2.0 * nu) / ((1.0 + nu) * (3.0 - 2.0 * nu));
        case StaticCoefficient::half_bracket: return 3.0 * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu) * (2.0 - 3.0 * nu));
        case StaticCoefficient::printed_bracket: return 3.0 * (1.0 - 2.0 * nu) / ((1.0 + nu) * (2.0 - 3.0 * nu));
        case StaticCoefficient::compressible_zone: return 3.0 * (1.0 - 2.0 * nu) / (4.0 * (1.0 - nu * nu));
        case StaticCoefficient::incompressible_zone: return 3.0 * (1.0 - 2.0 * nu) / (2.0 * (1.0 + nu));
        case StaticCoefficient::count: break;
    }
    throw Error("static_coefficient: unknown choice");
}

double static_traction(double nu0, double sigma_m, StaticCoefficient which) {
    // (3.8)/(4.18a): σ_st/K0 = [C(ν0) σm/K0]^{1/2}.
    if (!(sigma_m > 0.0)) throw ValidityError("continuum/static", "tensile strength σm/K0 must be > 0");
    return std::sqrt(static_coefficient(nu0, which) * sigma_m);
}

double transition_velocity(double nu0, double sigma_static) {
    // (4.19): σ_st = (1−ν0)/(1+ν0) v_nT/C_L  ⇒  v_nT/C_L = (1+ν0)/(1−ν0) σ_st/K0.
    return (1.0 + nu0) / (1.0 - nu0) * sigma_static;
}

BilinearFit fit_bilinear(double sigma_static, const std::vector<double>& adot, const std::vector<double>& sigma) {
    if (adot.size() != sigma.size() || adot.empty())
        throw ValidityError("continuum/fit", "bilinear fit needs equally many (ȧ, σ) points, at least one");
    double sxy = 0.0, sxx = 0.0;
    for (std::size_t i = 0; i < adot.size(); ++i) {
        sxy += adot[i] * sigma[i];
        sxx += adot[i] * adot[i];
    }
    if (!(sxx > 0.0)) throw ValidityError("continuum/fit", "bilinear fit needs a point with ȧ > 0");
    return {sigma_static, sxy / sxx};
}

ParabolicFit fit_parabolic(double sigma_static, const std::vector<double>& adot, const std::vector<double>& sigma) {
    if (adot.size() != sigma.size() || adot.empty())
        throw ValidityError("continuum/fit", "parabolic fit needs equally many (ȧ, σ) points, at least one");
    // minimise Σ (σ_st + k ȧ_i² − σ_i)²  ⇒  k = Σ ȧ²(σ − σ_st) / Σ ȧ⁴
    double num = 0.0, den = 0.0;
    for (std::size_t i = 0; i < adot.size(); ++i) {
        const double a2 = adot[i] * adot[i];
        num += a2 * (sigma[i] - sigma_static);
        den += a2 * a2;
    }
    if (!(den > 0.0)) throw ValidityError("continuum/fit", "parabolic fit needs a point with ȧ > 0");
    return {sigma_static, num / den};
}

}  // namespace brittle::continuum
