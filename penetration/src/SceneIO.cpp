// The penetration scene and the runs of brittle-penetrate (keys: docs/scenes/penetration.md).
#include "brittle/penetration/SceneIO.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

#include <fmt/format.h>

#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/penetration/Depth.hpp"
#include "brittle/penetration/Force.hpp"
#include "brittle/penetration/Forrestal.hpp"
#include "brittle/penetration/Validity.hpp"

namespace brittle::penetration {
namespace {
constexpr double kGPa = 1e9, kMPa = 1e6, kMm = 1e-3;

std::optional<double> scaled(std::optional<double> x, double unit) {
    if (!x) return std::nullopt;
    return *x / unit;
}

double num(Scene& s, const std::string& key, std::optional<double> fallback, Range r, std::string_view unit) {
    return fallback ? s.number(key, *fallback, r, unit) : s.number(key, r, unit);
}

std::vector<double> linspace(double a, double b, std::int64_t n) {
    std::vector<double> v;
    for (std::int64_t i = 0; i < n; ++i) v.push_back(n == 1 ? a : a + (b - a) * static_cast<double>(i) / static_cast<double>(n - 1));
    return v;
}

/// Law + force model for one (target, projectile, model, μ).
struct Built {
    std::shared_ptr<const ResistanceLaw> law;
    std::unique_ptr<ForceModel> force;
    bool closed_parabola = false;
};

Built build(const RunConfig& c, const Target& t, const Projectile& p, const std::string& model, double mu, bool is_scene_target) {
    Built b;
    const double st = (is_scene_target && c.sigma_st_Pa) ? *c.sigma_st_Pa : static_traction_Pa(t, c.static_form);
    const double k = dynamic_slope_Pa_s_per_m(t, c.dynamic_form);
    const auto* ogive = dynamic_cast<const OgiveNose*>(p.nose.get());
    const bool closed = ogive && c.force_method == "closed_form";
    const QuadratureOptions qo{c.quad_epsrel};
    if (model == "bilinear") {
        auto law = std::make_shared<BilinearLaw>(st, k);
        b.law = law;
        if (closed)
            b.force = std::make_unique<OgiveBilinearForce>(*ogive, *law, mu);
        else
            b.force = std::make_unique<QuadratureForce>(p.nose, law, mu, qo);
    } else if (model == "parabolic") {
        const double hv = (is_scene_target && c.sigma_hv_Pa) ? *c.sigma_hv_Pa : k * c.x_hv * t.C_L_m_s;  // (4.18b) at x_hv
        auto law = std::make_shared<ParabolicLaw>(ParabolicLaw::zero_slope(st, hv, c.x_hv, t.C_L_m_s));
        b.law = law;
        if (closed) {
            b.force = std::make_unique<OgiveParabolicForce>(*ogive, *law, mu);
            b.closed_parabola = true;
        } else {
            b.force = std::make_unique<QuadratureForce>(p.nose, law, mu, qo);
        }
    } else if (model == "table") {
        auto law = std::make_shared<TabulatedLaw>(TabulatedLaw::from_csv(c.table, t.K0_Pa, t.C_L_m_s));
        b.law = law;
        if (closed)
            b.force = std::make_unique<OgiveTableForce>(*ogive, law, mu);
        else
            b.force = std::make_unique<QuadratureForce>(p.nose, law, mu, qo);
    } else {
        throw std::invalid_argument("unknown model " + model);
    }
    return b;
}

std::string join_codes(const std::vector<std::string>& w) {
    std::string s;
    for (const auto& x : w) s += (s.empty() ? "" : ";") + x;
    return s;
}

struct WarnAgg {
    double vmin, vmax;
    std::string message;
};
using WarnMap = std::map<std::tuple<std::string, std::string, double, std::string>, WarnAgg>;

void add_warnings(WarnMap& m, DepthRow& row, const std::vector<Warning>& ws) {
    for (const Warning& w : ws) {
        row.warnings.push_back(w.code);
        auto key = std::make_tuple(row.target, row.model, row.mu, w.code);
        auto it = m.find(key);
        if (it == m.end())
            m.emplace(key, WarnAgg{row.v_s, row.v_s, w.message});
        else {
            it->second.vmin = std::min(it->second.vmin, row.v_s);
            it->second.vmax = std::max(it->second.vmax, row.v_s);
        }
    }
}

void flush_warnings(const WarnMap& m, std::vector<std::string>* out) {
    if (!out) return;
    for (const auto& [k, a] : m)
        out->push_back(fmt::format("warning: {} {} mu={}: {} for v_s in [{:.6g}, {:.6g}] m/s (first: {})", std::get<0>(k),
                                   std::get<1>(k), std::get<2>(k), std::get<3>(k), a.vmin, a.vmax, a.message));
}

std::vector<std::string> enabled_models(const RunConfig& c) { return c.models; }
}  // namespace

RunConfig read_config(Scene& s) {
    RunConfig c;
    // ---- target ----
    const std::string tp = s.string("target.preset", "concrete", {"concrete", "limestone", "none"});
    std::optional<Target> pre;
    if (tp != "none") pre = target_preset(tp);
    auto pv = [&](auto get) -> std::optional<double> { return pre ? std::optional<double>(get(*pre)) : std::nullopt; };
    c.target.name = s.string("target.name", pre ? pre->name : std::string("target"));
    c.target.K0_Pa = num(s, "target.K0_GPa", scaled(pv([](const Target& t) { return t.K0_Pa; }), kGPa), Range::positive(), "GPa") * kGPa;
    c.target.E0_Pa = num(s, "target.E0_GPa", scaled(pv([](const Target& t) { return t.E0_Pa; }), kGPa), Range::positive(), "GPa") * kGPa;
    c.target.nu0 = num(s, "target.nu0", pv([](const Target& t) { return t.nu0; }), Range::open(-1.0, 0.5), "1");
    c.target.sigma_m_Pa =
        num(s, "target.sigma_m_MPa", scaled(pv([](const Target& t) { return t.sigma_m_Pa; }), kMPa), Range::positive(), "MPa") * kMPa;
    c.target.rho0_kg_m3 = num(s, "target.rho0_kg_m3", pv([](const Target& t) { return t.rho0_kg_m3; }), Range::positive(), "kg/m^3");
    c.target.C_L_m_s = num(s, "target.C_L_m_s", pv([](const Target& t) { return t.C_L_m_s; }), Range::positive(), "m/s");
    {
        const std::optional<double> fc = s.optional_number("target.fc_MPa", Range::positive(), "MPa");
        c.target.fc_Pa = fc ? std::optional<double>(*fc * kMPa) : (pre ? pre->fc_Pa : std::nullopt);
    }
    c.static_form = parse_static_form(
        s.string("target.static_form", "kromm", {"kromm", "legible_bracket", "cracked_compressible", "cracked_incompressible"}));
    c.dynamic_form = parse_dynamic_form(s.string("target.dynamic_form", "bulk", {"bulk", "young", "impedance"}));
    if (auto st = s.optional_number("target.sigma_st_MPa", Range::positive(), "MPa")) c.sigma_st_Pa = *st * kMPa;

    // ---- projectile ----
    const std::string pp = s.string("projectile.preset", tp == "none" ? "none" : tp, {"concrete", "limestone", "none"});
    std::optional<Projectile> ppre;
    if (pp != "none") ppre = projectile_preset(pp);
    const auto* pog = ppre ? dynamic_cast<const OgiveNose*>(ppre->nose.get()) : nullptr;
    c.projectile.name = s.string("projectile.name", ppre ? ppre->name : std::string("projectile"));
    c.projectile.mass_kg = num(s, "projectile.mass_kg", ppre ? std::optional<double>(ppre->mass_kg) : std::nullopt, Range::positive(), "kg");
    const double a = num(s, "projectile.shank_radius_mm", pog ? std::optional<double>(pog->shank_radius_m() / kMm) : std::nullopt,
                         Range::positive(), "mm") * kMm;
    const std::string nose = s.string("projectile.nose", "ogive", {"ogive", "cone", "hemisphere", "flat"});
    if (nose == "ogive") {
        const double psi = num(s, "projectile.psi", pog ? std::optional<double>(pog->psi()) : std::nullopt, Range::at_least(0.5), "1");
        c.projectile.nose = std::make_shared<OgiveNose>(a, psi);
    } else if (nose == "cone") {
        const double l = s.number("projectile.nose_length_mm", Range::positive(), "mm") * kMm;
        c.projectile.nose = std::make_shared<ConeNose>(a, l);
    } else if (nose == "hemisphere") {
        c.projectile.nose = std::make_shared<HemisphereNose>(a);
    } else {
        c.projectile.nose = std::make_shared<FlatNose>(a);
    }
    c.projectile.yield_strength_Pa =
        s.number("projectile.yield_strength_MPa", kSteelYieldNominal_Pa / kMPa, Range::positive(), "MPa") * kMPa;

    // ---- laws ----
    c.x_hv = s.number("laws.x_hv", 0.1, Range::left_open(0.0, 1.0), "adot/C_L");
    if (auto hv = s.optional_number("laws.sigma_hv_MPa", Range::positive(), "MPa")) c.sigma_hv_Pa = *hv * kMPa;
    c.force_method = s.string("laws.force_method", "closed_form", {"closed_form", "quadrature"});
    if (s.boolean("laws.bilinear", true)) c.models.push_back("bilinear");
    if (s.boolean("laws.parabolic", true)) c.models.push_back("parabolic");
    if (auto tbl = s.optional_string("laws.table")) {
        std::filesystem::path p(*tbl);
        if (p.is_relative()) {
            const auto beside = std::filesystem::path(s.name()).parent_path() / p;
            if (std::filesystem::exists(beside)) p = beside;
        }
        if (!std::filesystem::exists(p)) throw s.error("laws.table", "an existing CSV file (relative to the scene or the working directory)");
        c.table = p;
        c.models.push_back("table");
    }
    if (s.boolean("laws.forrestal", c.target.fc_Pa.has_value())) c.models.push_back("forrestal");
    if (auto S = s.optional_number("forrestal.S", Range::positive(), "1")) c.forrestal_S = *S;

    // ---- run ----
    c.mu = s.numbers("run.mu", {0.1, 0.2}, Range::closed(0.0, 1.0), "1");
    if (c.mu.empty()) throw s.error("run.mu", "at least one friction coefficient");
    c.v_s = s.numbers("run.v_s_m_s", {}, Range::positive(), "m/s");
    const double vmin = s.number("run.v_min_m_s", 100.0, Range::positive(), "m/s");
    const double vmax = s.number("run.v_max_m_s", 1500.0, Range::positive(), "m/s");
    const std::int64_t nv = s.integer("run.v_count", 141, 1, 1000000);
    if (vmax < vmin) throw s.error("run.v_max_m_s", fmt::format("a value >= run.v_min_m_s = {}", vmin));
    if (c.v_s.empty()) c.v_s = linspace(vmin, vmax, nv);
    const double fmax = s.number("run.force_v_max_m_s", vmax, Range::positive(), "m/s");
    const std::int64_t nf = s.integer("run.force_count", 151, 2, 1000000);
    c.v_z_force = linspace(0.0, fmax, nf);
    c.history_v_s = s.numbers("run.history_v_s_m_s", {}, Range::positive(), "m/s");
    c.quad_epsrel = s.number("run.force_epsrel", 1e-12, Range::closed(1e-15, 1e-2), "1");
    c.depth_epsrel = s.number("run.depth_epsrel", 1e-10, Range::closed(1e-14, 1e-2), "1");
    s.finish();

    validate(c.target);
    validate(c.projectile);
    if (std::find(c.models.begin(), c.models.end(), "forrestal") != c.models.end()) {
        if (!c.target.fc_Pa) throw s.error("laws.forrestal", "false, or target.fc_MPa given (the Forrestal model needs f_c)");
        if (!dynamic_cast<const OgiveNose*>(c.projectile.nose.get()))
            throw s.error("laws.forrestal", "false for a non-ogive nose (the Forrestal equation is for ogives)");
    }
    return c;
}

std::vector<DepthRow> compute_depths(const RunConfig& c, std::vector<std::string>* warn_text) {
    std::vector<DepthRow> rows;
    WarnMap wm;
    for (const std::string& model : enabled_models(c)) {
        if (model == "forrestal") {
            const ForrestalModel fm = ForrestalModel::make(c.target, c.projectile, c.forrestal_S);
            for (double v : c.v_s) rows.push_back({c.target.name, c.projectile.name, model, v, 0.0, fm.depth_m(v), 0.0, {}});
            continue;
        }
        for (double mu : c.mu) {
            const Built b = build(c, c.target, c.projectile, model, mu, true);
            std::vector<DepthResult> d;
            if (b.closed_parabola) {
                for (double v : c.v_s)
                    d.push_back({parabolic_depth_m(dynamic_cast<const OgiveParabolicForce&>(*b.force), c.projectile.mass_kg, v), 0.0, 0});
            } else {
                d = depth_curve(*b.force, c.projectile.mass_kg, c.v_s, DepthOptions{c.depth_epsrel});
            }
            for (std::size_t i = 0; i < c.v_s.size(); ++i) {
                DepthRow r{c.target.name, c.projectile.name, model, c.v_s[i], mu, d[i].depth_m, d[i].abs_error_m, {}};
                add_warnings(wm, r, check_validity(c.projectile, *b.law, c.v_s[i], d[i].depth_m));
                rows.push_back(std::move(r));
            }
        }
    }
    flush_warnings(wm, warn_text);
    return rows;
}

void write_outputs(const RunConfig& c, const std::vector<DepthRow>& rows, const std::filesystem::path& dir) {
    {
        CsvWriter w(dir / "depth.csv", {"v_s", "depth_m", "model", "mu", "abs_error_m", "target", "projectile", "warnings"});
        for (const DepthRow& r : rows)
            w.row({r.v_s, r.depth_m, r.model, r.mu, r.abs_error_m, r.target, r.projectile, join_codes(r.warnings)});
        w.commit();
    }
    {
        CsvWriter w(dir / "force.csv", {"v_z", "F_z_N", "model", "mu", "F_z_abs_error_N", "evaluations"});
        for (const std::string& model : c.models) {
            if (model == "forrestal") {
                const ForrestalModel fm = ForrestalModel::make(c.target, c.projectile, c.forrestal_S);
                for (double v : c.v_z_force) w.row({v, fm.tunnel_force_N(v), model, 0.0, 0.0, std::int64_t{0}});
                continue;
            }
            for (double mu : c.mu) {
                const Built b = build(c, c.target, c.projectile, model, mu, true);
                const auto* q = dynamic_cast<const QuadratureForce*>(b.force.get());
                for (double v : c.v_z_force) {
                    ForceEstimate e = q ? q->evaluate(v) : ForceEstimate{b.force->force_N(v), 0.0, 0};
                    w.row({v, e.value_N, model, mu, e.abs_error_N, static_cast<std::int64_t>(e.evaluations)});
                }
            }
        }
        w.commit();
    }
    if (!c.history_v_s.empty()) {
        CsvWriter w(dir / "history.csv", {"model", "mu", "v_s", "t_s", "z_m", "v_m_s"});
        for (const std::string& model : c.models) {
            if (model == "forrestal") continue;
            for (double mu : c.mu) {
                const Built b = build(c, c.target, c.projectile, model, mu, true);
                for (double vs : c.history_v_s) {
                    const DepthHistory h = depth_history(*b.force, c.projectile.mass_kg, vs, OdeOptions{1e-10, 1e-12});
                    for (std::size_t i = 0; i < h.t_s.size(); ++i) w.row({model, mu, vs, h.t_s[i], h.z_m[i], h.v_m_s[i]});
                }
            }
        }
        w.commit();
    }
}

std::vector<DepthRow> run_sweep(const RunConfig& c, const std::filesystem::path& file, const std::filesystem::path& dir,
                                std::vector<std::string>* warn_text) {
    const brittle::CsvTable t = brittle::read_csv(file);
    const std::size_t it = t.column("target"), ip = t.column("projectile"), iv = t.column("v_s"), im = t.column("mu");
    std::vector<DepthRow> rows;
    WarnMap wm;
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::string tn = t.text(r, it), pn = t.text(r, ip);
        Target target;
        Projectile proj;
        try {
            target = tn == "scene" ? c.target : target_preset(tn);
            proj = pn == "scene" ? c.projectile : projectile_preset(pn);
        } catch (const std::invalid_argument&) {
            throw ConfigError(t.file, t.lines[r], tn == "scene" || tn == "concrete" || tn == "limestone" ? "projectile" : "target",
                              tn == "scene" || tn == "concrete" || tn == "limestone" ? pn : tn, "scene, concrete or limestone");
        }
        const double v = t.number(r, iv), mu = t.number(r, im);
        if (!(v > 0.0)) throw ConfigError(t.file, t.lines[r], "v_s", t.text(r, iv), "a positive striking velocity [m/s]");
        if (!(mu >= 0.0)) throw ConfigError(t.file, t.lines[r], "mu", t.text(r, im), "a friction coefficient >= 0");
        for (const std::string& model : c.models) {
            DepthRow row{target.name, proj.name, model, v, mu, 0.0, 0.0, {}};
            if (model == "forrestal") {
                if (!target.fc_Pa || !dynamic_cast<const OgiveNose*>(proj.nose.get())) continue;  // not applicable
                row.depth_m = ForrestalModel::make(target, proj, tn == "scene" ? c.forrestal_S : std::nullopt).depth_m(v);
                row.mu = 0.0;
                rows.push_back(std::move(row));
                continue;
            }
            const Built b = build(c, target, proj, model, mu, tn == "scene");
            const DepthResult d = b.closed_parabola
                                      ? DepthResult{parabolic_depth_m(dynamic_cast<const OgiveParabolicForce&>(*b.force), proj.mass_kg, v), 0.0, 0}
                                      : depth_quadrature(*b.force, proj.mass_kg, v, DepthOptions{c.depth_epsrel});
            row.depth_m = d.depth_m;
            row.abs_error_m = d.abs_error_m;
            add_warnings(wm, row, check_validity(proj, *b.law, v, d.depth_m));
            rows.push_back(std::move(row));
        }
    }
    CsvWriter w(dir / "sweep.csv", {"target", "projectile", "v_s", "mu", "model", "depth_m", "abs_error_m", "warnings"});
    for (const DepthRow& r : rows) w.row({r.target, r.projectile, r.v_s, r.mu, r.model, r.depth_m, r.abs_error_m, join_codes(r.warnings)});
    w.commit();
    flush_warnings(wm, warn_text);
    return rows;
}

}  // namespace brittle::penetration
