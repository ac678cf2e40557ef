#pragma once
/// \file SceneIO.hpp
/// Reading the cavity model's parameters from a TOML scene (keys documented in
/// docs/scenes/continuum.md) and, optionally, from the lattice tests' JSON
/// (data/material_parameters.json).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/continuum/Companions.hpp"
#include "brittle/continuum/Parameters.hpp"

namespace brittle::continuum {

/// Inputs of the companion formulas (§3.4.3, §4.2).
struct CompanionInputs {
    double sigma_m_over_K0 = 1.67e-4;  ///< uniaxial tensile strength, §3.3.1/§4.1.7
    StaticCoefficient static_coefficient = StaticCoefficient::penetration_note;
    double peak_ratio = 3.0;           ///< peak/saturation ratio, §4.2 ("equal to 3")
    /// When set, replaces (4.18a) in (4.19) and the fits (the book quotes σ_st = 0.0086 K0, §3.4.3).
    std::optional<double> sigma_static_over_K0;
    /// Fit points (ȧ/C_L, σ/K0) of (4.18)/(4.20): §4.2 "{(0.08, 0.046), (0.135, 0.081)}".
    std::vector<double> fit_rates{0.08, 0.135};
    std::vector<double> fit_sigma{0.046, 0.081};
};

/// material.required and material.json: the measured parameters that, when read, are
/// the starting values of the other keys.
struct MaterialKeys {
    bool required = false;
    std::optional<std::string> json;
};
void describe(schema::Visitor& v, MaterialKeys& k);

/// ν at xD⁻ over ν0 when damaged.nu is not given: the ≈20 % drop of §4.1.6.
inline constexpr double kDamagedNuOverNu0 = 0.8;

struct CavityScene {
    Parameters params;
    CompanionInputs companions;
    std::optional<double> rate;   ///< cavity.rate_over_CL
    std::vector<double> rates;    ///< cavity.rates (resistance curve), may be empty
    int profile_points = 41;      ///< cavity.profile_points per region
    Method curve_method = Method::dopri5;  ///< solver.curve_method: integrator of resistance curves
    std::optional<std::filesystem::path> material_json;  ///< what was read, if anything
    /// Defaults that follow other keys until their own key is declared: damaged.nu =
    /// 0.8 ν0, damaged.m = m0 (unless material.json measured it), comminuted.m = m0.
    struct Follow {
        bool damaged_nu = true, damaged_m = true, comminuted_m = true;
    } follow;
};
/// Every key of the scene but material.* (their values are the defaults).
void describe(schema::Visitor& v, CavityScene& k);

/// Reads every key of the continuum scene; values out of range throw ConfigError with
/// file/line/key; cross-key checks (front order) too.  Calls scene.finish().
/// `base_dir` resolves a relative material.json path (the scene's folder, else the cwd).
CavityScene read_cavity_scene(Scene& scene, const std::filesystem::path& base_dir = {});

/// The canonical text of every key a scene read to (material.* and the rest).
std::string canonical(const MaterialKeys& m, const CavityScene& cs);

/// The key tables of docs/scenes/continuum.md (`brittle-cavity keys --markdown`).
std::string keys_markdown();

/// Keys read from material_parameters.json when present (all optional, dimensionless;
/// the schema written by the lattice tension/biaxial tests — each an object
/// {"value", "uncertainty", "scene"} or a bare number): "sigma_m_over_K0",
/// "tau0_over_K0", "m0", "tau0_damaged_over_K0", "m0_damaged", "Ec_over_E0"
/// (comminuted E over E0), and also "nu0", "E_damaged_over_E0".
/// Values override the built-in defaults; explicit scene keys override both.
/// Returns the keys it applied.
std::vector<std::string> apply_material_json(const std::filesystem::path& file, Parameters& p, CompanionInputs& c);

/// Parses "a:b:n" (n evenly spaced rates from a to b) or "r1,r2,...".  Throws ConfigError.
std::vector<double> parse_rates(const std::string& text);

}  // namespace brittle::continuum
