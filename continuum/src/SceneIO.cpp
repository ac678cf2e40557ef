#include "brittle/continuum/SceneIO.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "brittle/common/Error.hpp"

namespace brittle::continuum {

namespace {
Range nu_range() { return Range::open(0.0, 0.5); }
}  // namespace

std::vector<std::string> apply_material_json(const std::filesystem::path& file, Parameters& p, CompanionInputs& c) {
    std::vector<std::string> applied;
    std::ifstream in(file);
    if (!in) throw ConfigError(file.string(), 0, "material.json", file.string(), "a readable JSON file");
    nlohmann::json j;
    try {
        in >> j;
    } catch (const std::exception& e) {
        throw ConfigError(file.string(), 0, "material.json", file.string(), std::string("valid JSON: ") + e.what());
    }
    // Schema of docs/results/material_parameters.json (written by the lattice
    // tension/biaxial tests): each key is an object {value, uncertainty, scene}; a
    // bare number is accepted too.  Keys not listed here (notes, provenance) are
    // ignored.
    auto get = [&](const char* key, double& target, Range r) {
        if (!j.contains(key)) return;
        const nlohmann::json& entry = j[key].is_object() && j[key].contains("value") ? j[key]["value"] : j[key];
        if (!entry.is_number()) throw ConfigError(file.string(), 0, key, j[key].dump(), "a number or {\"value\": number, ...}");
        const double v = entry.get<double>();
        if (!r.contains(v)) throw ConfigError(file.string(), 0, key, entry.dump(), r.describe());
        target = v;
        applied.emplace_back(key);
    };
    get("nu0", p.nu0, nu_range());
    get("tau0_over_K0", p.tau0_over_K0, Range::positive());
    get("m0", p.m0, Range::non_negative());
    get("tau0_damaged_over_K0", p.damaged.tau_over_K0, Range::positive());
    get("m0_damaged", p.damaged.m, Range::non_negative());
    get("E_damaged_over_E0", p.damaged.E_over_E0, Range::positive());
    get("Ec_over_E0", p.comminuted.E_over_E0, Range::positive());
    get("sigma_m_over_K0", c.sigma_m_over_K0, Range::positive());
    return applied;
}

CavityScene read_cavity_scene(Scene& s, const std::filesystem::path& base_dir) {
    CavityScene cs;
    Parameters& p = cs.params;
    CompanionInputs& c = cs.companions;
    const bool required = s.boolean("material.required", false);
    std::vector<std::string> from_json;  // keys the JSON set
    if (auto js = s.optional_string("material.json")) {
        std::filesystem::path f(*js);
        if (f.is_relative() && !base_dir.empty()) f = base_dir / f;
        if (std::filesystem::exists(f)) {
            from_json = apply_material_json(f, p, c);
            cs.material_json = f;
        } else if (required) {
            throw s.error("material.json", "an existing file (material.required = true)");
        }
    } else if (required) {
        throw s.error("material.required", "material.json to be given");
    }
    // Pristine material (§3.3.2).
    p.nu0 = s.number("pristine.nu0", p.nu0, nu_range(), "1");
    p.tau0_over_K0 = s.number("pristine.tau0_over_K0", p.tau0_over_K0, Range::positive(), "K0");
    p.m0 = s.number("pristine.m0", p.m0, Range::non_negative(), "1");
    // Damaged side xD⁻ (§4.1.6).  The default ν follows ν0 (20 % drop).
    p.damaged.E_over_E0 = s.number("damaged.E_over_E0", p.damaged.E_over_E0, Range::positive(), "E0");
    p.damaged.nu = s.number("damaged.nu", 0.8 * p.nu0, nu_range(), "1");
    p.damaged.tau_over_K0 = s.number("damaged.tau_over_K0", p.damaged.tau_over_K0, Range::positive(), "K0");
    // The damaged slope defaults to m0 unless the JSON measured it.
    const bool json_m_damaged = std::find(from_json.begin(), from_json.end(), "m0_damaged") != from_json.end();
    p.damaged.m = s.number("damaged.m", json_m_damaged ? p.damaged.m : p.m0, Range::non_negative(), "1");
    // Comminuted material (§4.1.6).
    p.comminuted.E_over_E0 = s.number("comminuted.E_over_E0", p.comminuted.E_over_E0, Range::positive(), "E0");
    p.comminuted.nu = s.number("comminuted.nu", p.comminuted.nu, Range::left_open(0.0, 0.5), "1");
    p.comminuted.tau_over_K0 = s.number("comminuted.tau_over_K0", p.comminuted.tau_over_K0, Range::non_negative(), "K0");
    p.comminuted.m = s.number("comminuted.m", p.m0, Range::non_negative(), "1");
    // Fronts.
    p.xD = s.number("fronts.xD", p.xD, Range::open(0.0, 1.0), "C_L t");
    p.xC = s.number("fronts.xC", p.xC, Range::open(0.0, 1.0), "C_L t");
    p.xC_over_xa = s.number("fronts.xC_over_xa", p.xC_over_xa, Range::open(1.0, 1e6), "1");
    const auto closure = s.string("fronts.closure", "fixed_xC", {"fixed_xC", "fixed_ratio"});
    p.options.closure = closure == "fixed_xC" ? FrontClosure::fixed_xC : FrontClosure::fixed_ratio;
    if (!(p.xC < p.xD)) throw s.error("fronts.xC", "xC < xD (fronts ordered 1 > xD > xC > xa)");
    // Modelling choices (docs/equations/continuum.md, "Modelling choices").
    auto& o = p.options;
    o.density_law = s.string("model.density_law", "secant", {"secant", "incremental"}) == "secant"
                        ? DensityLaw::secant : DensityLaw::incremental;
    o.gradient_terms = s.boolean("model.gradient_terms", true);
    o.pressure = s.string("model.pressure", "plane_strain", {"plane_strain", "in_plane"}) == "plane_strain"
                     ? PressureMean::plane_strain : PressureMean::in_plane;
    o.bulk_modulus = s.string("model.bulk_modulus", "proportional_to_E", {"proportional_to_E", "from_E_and_nu"}) ==
                             "proportional_to_E"
                         ? BulkModulusRule::proportional_to_E : BulkModulusRule::from_E_and_nu;
    o.elastic_density = s.string("model.elastic_density", "continuity", {"continuity", "linear"}) == "continuity"
                            ? ElasticDensity::continuity : ElasticDensity::linear;
    o.comminuted_convection = s.boolean("model.comminuted_convection", true);
    // Solver.
    auto& v = p.solver;
    const auto method = s.string("solver.method", "bdf", {"bdf", "adams", "dopri5"});
    v.method = method == "bdf" ? Method::bdf : method == "adams" ? Method::adams : Method::dopri5;
    const auto cm = s.string("solver.curve_method", "dopri5", {"bdf", "adams", "dopri5"});
    cs.curve_method = cm == "bdf" ? Method::bdf : cm == "adams" ? Method::adams : Method::dopri5;
    v.rtol = s.number("solver.rtol", v.rtol, Range::open(0.0, 1.0), "1");
    v.atol = s.number("solver.atol", v.atol, Range::positive(), "1");
    v.max_steps = s.integer("solver.max_steps", v.max_steps, 1, 100000000);
    v.front_xtol = s.number("solver.front_xtol", v.front_xtol, Range::positive(), "C_L t");
    v.residual_tol = s.number("solver.residual_tol", v.residual_tol, Range::positive(), "C_L");
    v.max_iterations = static_cast<int>(s.integer("solver.max_iterations", v.max_iterations, 1, 100000));
    v.scan_points = static_cast<int>(s.integer("solver.scan_points", v.scan_points, 4, 100000));
    // What to compute.
    cs.rate = s.optional_number("cavity.rate_over_CL", Range::open(0.0, 1.0), "C_L");
    cs.rates = s.numbers("cavity.rates", {}, Range::open(0.0, 1.0), "C_L");
    p.min_rate_over_CL = s.number("cavity.min_rate_over_CL", p.min_rate_over_CL, Range::right_open(0.0, 1.0), "C_L");
    cs.profile_points = static_cast<int>(s.integer("cavity.profile_points", cs.profile_points, 2, 100000));
    if (cs.rate && p.options.closure == FrontClosure::fixed_xC && !(p.xC > *cs.rate))
        throw s.error("fronts.xC", "xC > xa = cavity.rate_over_CL (fronts ordered 1 > xD > xC > xa)");
    // Companions.
    c.sigma_m_over_K0 = s.number("companions.sigma_m_over_K0", c.sigma_m_over_K0, Range::positive(), "K0");
    const auto sc = s.string("companions.static_coefficient", "penetration_note",
                             {"penetration_note", "half_bracket", "printed_bracket", "compressible_zone", "incompressible_zone"});
    c.static_coefficient = sc == "penetration_note"    ? StaticCoefficient::penetration_note
                           : sc == "half_bracket"      ? StaticCoefficient::half_bracket
                           : sc == "printed_bracket"   ? StaticCoefficient::printed_bracket
                           : sc == "compressible_zone" ? StaticCoefficient::compressible_zone
                                                       : StaticCoefficient::incompressible_zone;
    c.sigma_static_over_K0 = s.optional_number("companions.sigma_static_over_K0", Range::positive(), "K0");
    c.peak_ratio = s.number("companions.peak_ratio", c.peak_ratio, Range::positive(), "1");
    c.fit_rates = s.numbers("companions.fit_rates", c.fit_rates, Range::open(0.0, 1.0), "C_L");
    c.fit_sigma = s.numbers("companions.fit_sigma", c.fit_sigma, Range::positive(), "K0");
    if (c.fit_rates.size() != c.fit_sigma.size())
        throw s.error("companions.fit_sigma", "as many values as companions.fit_rates");
    s.finish();
    validate(p);
    return cs;
}

std::vector<double> parse_rates(const std::string& text) {
    auto bad = [&](const std::string& why) { return ConfigError("command line", 0, "--rates", text, why); };
    std::vector<double> out;
    auto num = [&](const std::string& t) {
        std::size_t pos = 0;
        double v = 0.0;
        try {
            v = std::stod(t, &pos);
        } catch (...) {
            throw bad("numbers: 'a:b:n' or 'r1,r2,...'");
        }
        if (pos != t.size()) throw bad("numbers: 'a:b:n' or 'r1,r2,...'");
        return v;
    };
    if (text.find(':') != std::string::npos) {
        std::vector<std::string> parts;
        std::stringstream ss(text);
        std::string item;
        while (std::getline(ss, item, ':')) parts.push_back(item);
        if (parts.size() != 3) throw bad("'a:b:n' with three fields");
        const double a = num(parts[0]), b = num(parts[1]);
        const double nd = num(parts[2]);
        const int n = static_cast<int>(nd);
        if (n < 1 || double(n) != nd) throw bad("n an integer >= 1 in 'a:b:n'");
        for (int i = 0; i < n; ++i) out.push_back(n == 1 ? a : a + (b - a) * double(i) / double(n - 1));
    } else {
        std::stringstream ss(text);
        std::string item;
        while (std::getline(ss, item, ',')) out.push_back(num(item));
    }
    if (out.empty()) throw bad("at least one rate");
    for (double r : out)
        if (!(r > 0.0 && r < 1.0)) throw bad("rates in (0, 1) (x_a = ȧ/C_L < 1)");
    return out;
}

}  // namespace brittle::continuum
