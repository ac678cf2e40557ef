// Targets, the static/dynamic traction readings (4.17–4.19), the presets of Tables 4.3/4.4.
#include "brittle/penetration/Target.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "brittle/common/Error.hpp"

namespace brittle::penetration {

void validate(const Target& t) {
    const std::string model = "target " + t.name;
    auto pos = [&](const char* what, double x) {
        if (!(std::isfinite(x) && x > 0.0)) throw ValidityError(model, fmt::format("{} must be positive, got {}", what, x));
    };
    pos("K0", t.K0_Pa);
    pos("E0", t.E0_Pa);
    pos("sigma_m", t.sigma_m_Pa);
    pos("rho0", t.rho0_kg_m3);
    pos("C_L", t.C_L_m_s);
    if (!(t.nu0 > -1.0 && t.nu0 < 0.5)) throw ValidityError(model, fmt::format("nu0 must lie in (-1, 0.5), got {}", t.nu0));
    if (t.fc_Pa) pos("f_c", *t.fc_Pa);
}

StaticForm parse_static_form(const std::string& s) {
    if (const auto f = kStaticFormChoices.parse(s)) return *f;
    throw std::invalid_argument("unknown static form '" + s + "'");
}
std::string to_string(StaticForm f) { return f == StaticForm::count ? "?" : std::string(kStaticFormChoices.name(f)); }
DynamicForm parse_dynamic_form(const std::string& s) {
    if (const auto f = kDynamicFormChoices.parse(s)) return *f;
    throw std::invalid_argument("unknown dynamic form '" + s + "'");
}
std::string to_string(DynamicForm f) { return f == DynamicForm::count ? "?" : std::string(kDynamicFormChoices.name(f)); }

double static_traction_Pa(const Target& t, StaticForm form) {
    validate(t);
    const double nu = t.nu0;
    switch (form) {
        case StaticForm::kromm:  // (3.8)/(4.18a), kromm_penetration.md reading
            return std::sqrt(t.E0_Pa * t.sigma_m_Pa / ((1.0 + nu) * (3.0 - 2.0 * nu)));
        case StaticForm::legible_bracket:  // glyph reading of the bracket of (4.19), continuum.md
            return std::sqrt(3.0 * (1.0 - 2.0 * nu) * t.K0_Pa * t.sigma_m_Pa / ((1.0 + nu) * (2.0 - 3.0 * nu)));
        case StaticForm::cracked_compressible:  // elastic + radially cracked zone, continuum.md
            return std::sqrt(3.0 * (1.0 - 2.0 * nu) * t.K0_Pa * t.sigma_m_Pa / (4.0 * (1.0 - nu * nu)));
        case StaticForm::cracked_incompressible:  // sqrt(G0 σ_m), G0 = E0/(2(1+ν0))
            return std::sqrt(t.E0_Pa / (2.0 * (1.0 + nu)) * t.sigma_m_Pa);
        case StaticForm::count: break;
    }
    throw std::invalid_argument("static form");
}

double dynamic_slope_Pa_s_per_m(const Target& t, DynamicForm form) {
    validate(t);
    const double nu = t.nu0;
    switch (form) {
        case DynamicForm::bulk:  // (4.18b)/(4.28): K0 (1−ν0)/(1+ν0) · ȧ/C_L
            return t.K0_Pa * (1.0 - nu) / ((1.0 + nu) * t.C_L_m_s);
        case DynamicForm::young:  // σ_r^F/3 with (4.17): E0(1−ν0)/((1+ν0)(1−2ν0)) ȧ/C_L / 3
            return t.E0_Pa * (1.0 - nu) / (3.0 * (1.0 + nu) * (1.0 - 2.0 * nu) * t.C_L_m_s);
        case DynamicForm::impedance:  // σ_r^F/3 with σ_r^F = ρ0 C_L ȧ
            return t.rho0_kg_m3 * t.C_L_m_s / 3.0;
        case DynamicForm::count: break;
    }
    throw std::invalid_argument("dynamic form");
}

BilinearLaw bilinear_law(const Target& t, StaticForm sf, DynamicForm df) {
    return BilinearLaw(static_traction_Pa(t, sf), dynamic_slope_Pa_s_per_m(t, df));
}

ParabolicLaw parabolic_law(const Target& t, double x_hv, std::optional<double> hv_Pa, StaticForm sf, DynamicForm df) {
    const double st = static_traction_Pa(t, sf);
    const double hv = hv_Pa ? *hv_Pa : dynamic_slope_Pa_s_per_m(t, df) * x_hv * t.C_L_m_s;  // (4.18b) at x_hv
    return ParabolicLaw::zero_slope(st, hv, x_hv, t.C_L_m_s);
}

// Table 4.3.  Concrete: Forrestal et al. (1996), Forrestal and Tzou (1997).
Target concrete_table_4_3() {
    return Target{"concrete", 6.7e9, 11.3e9, 0.22, 13.0e6, 2260.0, 2390.0, 13.0e6};
}
// Table 4.3.  Limestone: Green (1992), Frew et al. (1996).
Target limestone_table_4_3() {
    return Target{"limestone", 22.0e9, 37.0e9, 0.22, 5.0e6, 2300.0, 4285.0, std::nullopt};
}

// Table 4.4: ogive ψ = 3.0.
namespace {
constexpr double kTable44Psi = 3.0;
}
Projectile concrete_projectile_table_4_4() {
    return Projectile{"concrete_table_4_4", 1.6, std::make_shared<OgiveNose>(15.25e-3, kTable44Psi), kSteelYieldNominal_Pa};
}
Projectile limestone_projectile_table_4_4() {
    return Projectile{"limestone_table_4_4", 0.117, std::make_shared<OgiveNose>(6.35e-3, kTable44Psi), kSteelYieldNominal_Pa};
}

Target target_preset(const std::string& name) {
    if (name == "concrete") return concrete_table_4_3();
    if (name == "limestone") return limestone_table_4_3();
    throw std::invalid_argument("unknown target preset '" + name + "' (concrete, limestone)");
}
Projectile projectile_preset(const std::string& name) {
    if (name == "concrete") return concrete_projectile_table_4_4();
    if (name == "limestone") return limestone_projectile_table_4_4();
    throw std::invalid_argument("unknown projectile preset '" + name + "' (concrete, limestone)");
}

}  // namespace brittle::penetration
