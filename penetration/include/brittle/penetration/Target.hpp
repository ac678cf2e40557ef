#pragma once
/// \file Target.hpp
/// Target materials (SI) and the presets of Tables 4.3 (targets) and 4.4 (projectiles),
/// with the laws of §4.2 built from them.
#include <optional>
#include <string>

#include "brittle/common/Schema.hpp"
#include "brittle/penetration/Nose.hpp"
#include "brittle/penetration/Resistance.hpp"

namespace brittle::penetration {

/// Pristine target properties (Table 4.3).
struct Target {
    std::string name;
    double K0_Pa = 0.0;        ///< bulk modulus
    double E0_Pa = 0.0;        ///< Young's modulus
    double nu0 = 0.0;          ///< Poisson's ratio
    double sigma_m_Pa = 0.0;   ///< strength σ_m used in (4.18a) ("uniaxial tensile strength" in the book)
    double rho0_kg_m3 = 0.0;   ///< density
    double C_L_m_s = 0.0;      ///< longitudinal wave speed
    /// Unconfined compressive strength f_c for the Forrestal peer model (absent: not known).
    std::optional<double> fc_Pa;
};

/// Throws ValidityError for non-positive moduli, density, speed or strength, or ν0 ∉ (−1, 1/2).
void validate(const Target& t);

/// Which reading of the static traction (3.8)/(4.18a) to use (the printed equation is
/// missing; see docs/equations/penetration.md).  σ_st = sqrt(C σ_m ·M):
enum class StaticForm {
    kromm,                  ///< E0 σ_m / ((1+ν0)(3−2ν0))            (default; gives the book's 0.0086 K0)
    legible_bracket,        ///< 3(1−2ν0) K0 σ_m / ((1+ν0)(2−3ν0))   (glyph reading of (4.19))
    cracked_compressible,   ///< 3(1−2ν0) K0 σ_m / (4(1−ν0²))        (elastic-cracked derivation)
    cracked_incompressible, ///< G0 σ_m                              (incompressible cracked zone)
    count
};
/// The scene names of the readings (target.static_form).
inline constexpr auto kStaticFormChoices = schema::choices<StaticForm>({{"kromm", StaticForm::kromm},
                                                                        {"legible_bracket", StaticForm::legible_bracket},
                                                                        {"cracked_compressible", StaticForm::cracked_compressible},
                                                                        {"cracked_incompressible", StaticForm::cracked_incompressible}});
StaticForm parse_static_form(const std::string& s);   ///< throws std::invalid_argument
std::string to_string(StaticForm f);

/// Which expression of the inclined branch (4.18b) σ = k ȧ to use:
enum class DynamicForm {
    bulk,       ///< k = K0 (1−ν0)/((1+ν0) C_L)                    (4.28, default)
    young,      ///< k = E0 (1−ν0)/(3 (1+ν0)(1−2ν0) C_L) = σ_r^F/(3ȧ) with (4.17)
    impedance,  ///< k = ρ0 C_L / 3                                 (σ_r^F = ρ0 C_L ȧ)
    count
};
/// The scene names of the expressions (target.dynamic_form).
inline constexpr auto kDynamicFormChoices = schema::choices<DynamicForm>(
    {{"bulk", DynamicForm::bulk}, {"young", DynamicForm::young}, {"impedance", DynamicForm::impedance}});
DynamicForm parse_dynamic_form(const std::string& s);  ///< throws std::invalid_argument
std::string to_string(DynamicForm f);

/// (σ_r^c)_st [Pa] (4.18a) in the chosen reading.
double static_traction_Pa(const Target& t, StaticForm form = StaticForm::kromm);
/// k [Pa·s/m] of (4.18b).
double dynamic_slope_Pa_s_per_m(const Target& t, DynamicForm form = DynamicForm::bulk);
/// The bilinear law (4.18) of a target; v_nT (4.19) = σ_st / k.
BilinearLaw bilinear_law(const Target& t, StaticForm sf = StaticForm::kromm, DynamicForm df = DynamicForm::bulk);
/// The zero-slope parabola (4.35) through (0, σ_st) and (x_hv, σ_hv) with σ_hv on the
/// inclined branch (4.18b) at ȧ = x_hv C_L unless `hv_Pa` is given.
ParabolicLaw parabolic_law(const Target& t, double x_hv = 0.1, std::optional<double> hv_Pa = std::nullopt,
                           StaticForm sf = StaticForm::kromm, DynamicForm df = DynamicForm::bulk);

/// Table 4.3 concrete (Forrestal et al. 1996; Forrestal and Tzou 1997): K0 6.7 GPa,
/// E0 11.3 GPa, ν0 0.22, σ_m 13.0 MPa, ρ0 2260 kg/m³, C_L 2390 m/s; f_c = 13.0 MPa
/// (taken as the compressive strength for the Forrestal peer model, see docs).
Target concrete_table_4_3();
/// Table 4.3 limestone (Green 1992; Frew et al. 1996): 22 GPa, 37 GPa, 0.22, 5.0 MPa,
/// 2300 kg/m³, 4285 m/s; f_c unknown (absent).
Target limestone_table_4_3();
/// Table 4.4 projectiles, ogive ψ = 3.0: concrete 1.6 kg, a_P 15.25 mm; limestone
/// 0.117 kg, a_P 6.35 mm.  Yield strength: kSteelYieldNominal_Pa.
Projectile concrete_projectile_table_4_4();
Projectile limestone_projectile_table_4_4();

/// Nominal flow strength of the projectiles' steel [Pa] used as the default rigidity
/// limit: 4340 steel at about HRC 45 has a yield strength of about 1.5 GPa (typical
/// handbook value; set projectile.yield_strength_MPa for a real projectile).
inline constexpr double kSteelYieldNominal_Pa = 1.5e9;

/// A preset by name: "concrete" / "limestone" (throws std::invalid_argument otherwise).
Target target_preset(const std::string& name);
Projectile projectile_preset(const std::string& name);

}  // namespace brittle::penetration
