// The LJ Taylor test (§3.1) on the Engine + md::PairTerm (docs/equations/md_experiments.md M1–M9).
#include "brittle/lattice/experiments/TaylorImpact.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <limits>
#include <memory>
#include <span>

#include <fmt/format.h>

#include "brittle/common/Error.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/common/Scene.hpp"
#include "brittle/common/Writers.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Constants.hpp"
#include "brittle/lattice/Output.hpp"
#include "brittle/lattice/experiments/Defects.hpp"
#include "brittle/lattice/experiments/MdTools.hpp"
#include "brittle/lattice/md/PairTerm.hpp"
#include "brittle/lattice/md/System.hpp"
#include "brittle/lattice/md/Temperature.hpp"
#include "brittle/lattice/md/Units.hpp"

namespace fs = std::filesystem;

namespace brittle::lattice {
namespace {

/// Initial clearance between the projectile nose and the wall's range r0 [r0].
constexpr double kWallClearance = 0.01;
/// Gauges M1–M6 along the axis, distance from the nose / L0 (§3.1.3: M1 ≈ 0.1 L0 from the
/// nose, M6 ≈ 0.1 L0 from the distal end; the local pairs M1–M2, M3–M4, M5–M6 ≈ 0.05 L0 apart).
constexpr double kGaugeFractions[6] = {0.10, 0.15, 0.475, 0.525, 0.85, 0.90};
/// Temperature probe of Fig. 3.9: 0.2 L0 from the proximal end.
constexpr double kProbeFraction = 0.2;
/// Maxwell–Boltzmann test (Fig. 3.5): χ² bins of equal probability (md::maxwell_boltzmann_test
/// needs ≥ 5 expected counts per bin) and the book's 95 % level.
constexpr int kMbBins = 10;
constexpr double kMbLevel = 0.95;
/// Fewest atoms in an averaging circle for a reported field value.
constexpr std::size_t kMinFieldAtoms = 3;
/// Degrees per radian and half a turn [deg] (the dislocations' angles in dislocations.csv).
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kHalfTurnDeg = 180.0;
/// Quick variant: 7 × 101 (Table 3.1's second size).
constexpr int kQuickTaylorNx = 7, kQuickTaylorNy = 101;

double mean_vy(const Engine& e, const std::vector<std::int32_t>& idx) {
    double s = 0.0;
    for (auto i : idx) s += e.vy()[i];
    return idx.empty() ? 0.0 : s / static_cast<double>(idx.size());
}


/// The columns of `all` that a run shows: those in ps and K only with SI units (`si`); the
/// groups' entries labelled by `labels` when given.
template <class T>
std::vector<run::Column<T>> shown_columns(std::span<const run::Column<T>> all, bool si, std::span<const std::string> labels = {}) {
    std::vector<run::Column<T>> shown;
    for (run::Column<T> c : all) {
        if (!si && (c.unit.symbol == run::units::ps.symbol || c.unit.symbol == run::units::kelvin.symbol)) continue;
        if (c.is_group() && !labels.empty()) c.labels = labels;
        shown.push_back(c);
    }
    return shown;
}

/// A series as a checkpoint section `name` in the cell form of CsvRows (run::save_cells),
/// its groups `width` wide.
template <class T>
void keep_series(run::StepLoop& loop, const std::string& name, const run::Table<T>& table, std::vector<T>& rows, std::size_t width = 0) {
    loop.keep(
        name, [&table, &rows] { return run::save_cells(table, rows); },
        [&table, &rows, name, width](std::string_view b, const std::string& what) {
            rows = run::load_cells(table, b, what + " [" + name + "]", width);
        });
}

void put_f64s(ByteWriter& w, std::initializer_list<double> v) {
    for (double x : v) w.f64(x);
}

/// The Taylor loop's accumulators: arrivals, t_rest, the field count and maximum, the
/// Maxwell–Boltzmann tests and the defect frames.
std::string save_taylor_progress(const TaylorResult& r, int field_no) {
    ByteWriter w;
    w.vec(r.arrival);
    put_f64s(w, {r.t_rest, r.max_temperature});
    w.i64(field_no);
    run::save_rows(w, kTaylorMbTable, r.mb);
    w.vec(r.defect_times);
    for (const auto* v : {&r.defect_counts, &r.dislocation_counts}) w.vec(*v);
    return std::move(w.bytes());
}
void load_taylor_progress(std::string_view bytes, const std::string& what, TaylorResult& r, int& field_no) {
    ByteReader b(bytes, what + " [taylor]");
    const auto arrival = b.vec<double>();
    if (arrival.size() != r.arrival.size()) throw CheckpointError(what + " [taylor]: another number of gauges");
    r.arrival = arrival;
    r.t_rest = b.f64();
    r.max_temperature = b.f64();
    field_no = static_cast<int>(b.i64());
    r.mb = run::load_rows(b, kTaylorMbTable, what + " [taylor]");
    r.defect_times = b.vec<double>();
    for (auto* v : {&r.defect_counts, &r.dislocation_counts}) *v = b.vec<std::int64_t>();
    b.expect_done();
}

}  // namespace

void describe(schema::Visitor& v, TaylorConfig& c) {
    v.integer("taylor.nx", c.nx, {2, 10000}, "-", "atoms across the projectile");
    v.integer("taylor.ny", c.ny, {3, 100000}, "-", "rows along the projectile's axis");
    v.optional_number("taylor.v_m_s", c.v_m_s, Range::positive(), "m/s",
                      "striking velocity in m/s (md.units = \"tungsten\"); replaces taylor.v_over_CL");
    v.number("taylor.v_over_CL", c.v_over_CL, Range::open(0.0, 2.0), "C_L", "striking velocity v / C_L");
    v.number("taylor.t_end_over_transit", c.t_end_over_transit, Range::positive(), "L0/C_L", "run length");
    v.boolean("taylor.stop_at_rest", c.stop_at_rest, "stop when the mean v_y of all atoms reaches 0");
    v.number("taylor.stop_at_eroded", c.stop_at_eroded, Range::right_open(0.0, 1.0), "-",
             "stop when this fraction of the atoms left the largest fragment (0: off)");
    v.boolean("gauges.enabled", c.gauges, "axis gauges M1-M6");
    v.number("gauges.radius", c.gauge_radius, Range::positive(), "r0", "gauge circle");
    v.number("gauges.arrival_fraction", c.arrival_fraction, Range::open(0.0, 1.0), "v",
             "a gauge sees the signal when its mean v_y changed by this times v");
    v.numbers("temperature.radii", c.temperature_radii, Range::positive(), "r0", "R_av at 0.2 L0 from the nose");
    v.numbers("temperature.field_times_over_transit", c.field_times_over_transit, Range::positive(), "L0/C_L",
              "temperature-field snapshots");
    v.number("temperature.field_radius", c.field_radius, Range::positive(), "r0", "R_av of the field maps");
    v.number("temperature.field_spacing", c.field_spacing, Range::positive(), "r0", "grid spacing of the field maps");
    v.integer("output.samples", c.samples, {2, 10000000}, "-", "history rows");
    v.integer("output.snapshots", c.snapshots, {0, 10000}, "-", "snapshots besides the final one");
    v.integer("maxwell_boltzmann.samples", c.mb_samples, {0, 100000}, "-",
              "Maxwell-Boltzmann tests of the proximal area (0: off)");
    v.number("maxwell_boltzmann.center_over_L0", c.mb_center_over_L0, Range::left_open(0.0, 1.0), "L0",
             "proximal area: a disc on the axis this times L0 above the anvil");
    v.number("maxwell_boltzmann.region_radius", c.mb_region_radius, Range::positive(), "r0", "radius of the proximal area");
    v.number("maxwell_boltzmann.radius", c.mb_radius, Range::positive(), "r0",
             "local mean velocity removed over this radius before the test");
    v.integer("defects.frames", c.defect_frames, {0, 100000}, "-", "defect frames, evenly over the run (0: off)");
    v.number("defects.cutoff", c.defect_cutoff, Range::open(1.0, 1.7), "r0", "coordination cutoff of the defect detector");
}

double TaylorConfig::striking_v_over_CL() const {
    return v_m_s ? md::kTungsten.velocity_reduced(*v_m_s) / kLjCL : v_over_CL;
}

std::uint64_t taylor_config_hash(const TaylorConfig& c) {
    TaylorConfig copy = c;
    schema::Hasher h;
    h.add("experiment", "taylor");
    describe_lj_test_md(h, copy.md, copy.bond_cutoff);
    describe(h, copy);
    return h.value();
}

TaylorConfig read_taylor_config(Scene& s) {
    TaylorConfig c;
    c.md = read_lj_test_md(s, c.md, c.bond_cutoff);
    schema::read(s, c);
    if (c.v_m_s && !c.md.tungsten()) throw s.error("taylor.v_m_s", "md.units = \"tungsten\" for a velocity in m/s");
    return c;
}

TaylorConfig quick_taylor(TaylorConfig c) {
    c.nx = std::min(c.nx, kQuickTaylorNx);
    c.ny = std::min(c.ny, kQuickTaylorNy);
    return c;
}

TaylorResult run_taylor(const TaylorConfig& c, const RunControl& control) {
    const auto wall0 = std::chrono::steady_clock::now();
    TaylorResult r;
    Geometry g;
    const double y_nose = 1.0 + kWallClearance;  // wall at y = 0, range r0
    append_block(g, c.nx, c.ny, 0.0, y_nose);
    Engine e(g, md::md_params(), c.md.dt, c.threads);
    auto pair = set_up_md(e, g, c.md);
    auto wall = std::make_shared<WallTerm>(0.0);
    e.add_force_term(wall);
    r.L0 = (c.ny - 1) * kLjRow;
    r.W0 = c.nx - 1 + (c.ny > 1 ? 0.5 : 0.0);
    r.v = c.striking_v_over_CL() * kLjCL;
    for (std::size_t i = 0; i < e.size(); ++i) e.mutable_vy()[i] = -r.v;
    e.compute_forces();
    const Energies en0 = e.energies();
    const double E0 = en0.kinetic + en0.potential;
    const double xc = 0.5 * (g.xmin + g.xmax);
    // gauges M1–M6: the atoms within gauge_radius of the axis points (material gauges)
    std::vector<std::vector<std::int32_t>> gauges;
    if (c.gauges)
        for (double f : kGaugeFractions) {
            r.gauge_y0.push_back(f * r.L0);
            gauges.push_back(atoms_in_circle(e, xc, y_nose + f * r.L0, c.gauge_radius));
            if (gauges.back().empty()) throw Error("taylor: gauge without atoms (increase gauges.radius)");
        }
    r.arrival.assign(gauges.size(), -1.0);
    const double t_end = c.t_end_over_transit * r.L0 / kLjCL;
    const std::int64_t nsteps = static_cast<std::int64_t>(std::ceil(t_end / c.md.dt));
    const std::int64_t every = std::max<std::int64_t>(1, nsteps / c.samples);
    const std::int64_t snap_every = c.snapshots > 0 ? std::max<std::int64_t>(1, nsteps / (c.snapshots + 1)) : 0;
    // the series are held in memory until the end, so that a checkpoint holds them; they, the
    // field maps and the defect tables are made only when the runner takes tables
    const bool tables = static_cast<bool>(control.on_table);
    const bool si = c.md.tungsten();
    const auto ps = [&](double t) { return si ? md::kTungsten.time_s(t) * 1e12 : 0.0; };
    const auto kelvin = [&](const std::vector<double>& T) {
        std::vector<double> K;
        if (si)
            for (double x : T) K.push_back(md::kTungsten.temperature_K(x));
        return K;
    };
    std::vector<std::string> radius_labels;
    for (double R : c.temperature_radii) radius_labels.push_back(fmt::format("{}", R));
    const auto temperature_columns = shown_columns<TaylorTemperatureRow>(kTaylorTemperatureColumns, si, radius_labels);
    const auto field_columns = shown_columns<TaylorFieldPoint>(kTaylorFieldColumns, si);
    const auto defect_columns = shown_columns<TaylorDefectAtom>(kTaylorDefectColumns, si);
    const auto count_columns = shown_columns<TaylorDefectCount>(kTaylorDefectCountColumns, si);
    const auto dislocation_columns = shown_columns<TaylorDislocation>(kTaylorDislocationColumns, si);
    const run::Table<TaylorSample> history_table(kTaylorHistoryColumns);
    const run::Table<TaylorGaugeRow> gauge_table(kTaylorGaugeColumns);
    const run::Table<TaylorTemperatureRow> temperature_table(temperature_columns);
    const run::Table<TaylorFieldPoint> field_table(field_columns);
    const run::Table<TaylorDefectAtom> defect_table(defect_columns);
    const run::Table<TaylorDefectCount> count_table(count_columns);
    const run::Table<TaylorDislocation> dislocation_table(dislocation_columns);
    const auto publish = [&]<class T>(const std::string& name, const run::Table<T>& table, const std::vector<T>& rows) {
        control.on_table(0, name, run::csv_rows(table, rows));
    };
    std::vector<TaylorSample> history;
    std::vector<TaylorGaugeRow> gauge_rows;
    std::vector<TaylorTemperatureRow> temperature_rows;
    std::vector<TaylorDefectAtom> defect_rows;
    std::vector<TaylorDefectCount> count_rows;
    std::vector<TaylorDislocation> dislocation_rows;
    const bool keep_gauges = tables && c.gauges, keep_temperature = tables && !c.temperature_radii.empty();
    std::vector<double> field_steps;
    for (double f : c.field_times_over_transit) field_steps.push_back(std::round(f * r.L0 / kLjCL / c.md.dt));
    int field_no = 0;
    auto write_field = [&]() {
        // temperature map on a grid over the atoms' bounding box (M5), Figs. 3.6–3.7
        double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
        for (std::size_t i = 0; i < e.size(); ++i) {
            if (e.y()[i] > y_nose + 1.2 * r.L0) continue;  // far fragments
            x0 = std::min(x0, e.x()[i]), x1 = std::max(x1, e.x()[i]);
            y0 = std::min(y0, e.y()[i]), y1 = std::max(y1, e.y()[i]);
        }
        std::vector<TaylorFieldPoint> points;
        for (double y = y0; y <= y1; y += c.field_spacing)
            for (double x = x0; x <= x1; x += c.field_spacing) {
                const auto idx = atoms_in_circle(e, x, y, c.field_radius);
                if (idx.size() < kMinFieldAtoms) continue;
                const double T = local_temperature(e, idx);
                r.max_temperature = std::max(r.max_temperature, T);
                points.push_back({x, y, T, si ? md::kTungsten.temperature_K(T) : 0.0});
            }
        publish(fmt::format("field_{}", field_no++), field_table, points);
    };
    auto sample = [&]() {
        double vm = 0.0;
        for (std::size_t i = 0; i < e.size(); ++i) vm += e.vy()[i];
        vm /= static_cast<double>(e.size());
        if (tables) {
            const Energies en = e.energies();
            history.push_back({e.time(), vm, en.kinetic, en.potential, wall->last_force()});
        }
        if (keep_temperature) {
            std::vector<double> Ts;
            for (double R : c.temperature_radii) Ts.push_back(local_temperature(e, atoms_in_circle(e, xc, y_nose + kProbeFraction * r.L0, R)));
            temperature_rows.push_back({e.time(), ps(e.time()), Ts, kelvin(Ts)});
        }
        return vm;
    };
    const std::int64_t mb_every = c.mb_samples > 0 ? std::max<std::int64_t>(1, nsteps / c.mb_samples) : 0;
    auto mb_test = [&]() {
        // Fig. 3.5: velocities of the atoms in the proximal area against the 2D Maxwell–Boltzmann law
        TaylorResult::MbSample m;
        m.time = e.time();
        double vm = 0.0;
        std::vector<double> vx, vy;
        std::vector<std::int32_t> area;
        for (std::size_t i = 0; i < e.size(); ++i) {
            vm += e.vy()[i];
            const double dx = e.x()[i] - xc, dy = e.y()[i] - c.mb_center_over_L0 * r.L0;
            if (dx * dx + dy * dy <= c.mb_region_radius * c.mb_region_radius) area.push_back(static_cast<std::int32_t>(i));
        }
        // vibrational velocity: v minus the local mean (correlative motion, 2.14) over the
        // atoms of the area within mb_radius
        const double R2 = c.mb_radius * c.mb_radius;
        for (auto i : area) {
            double sx = 0.0, sy = 0.0;
            int cnt = 0;
            for (auto j : area) {
                const double dx = e.x()[j] - e.x()[i], dy = e.y()[j] - e.y()[i];
                if (dx * dx + dy * dy <= R2) sx += e.vx()[j], sy += e.vy()[j], ++cnt;
            }
            vx.push_back(e.vx()[i] - sx / cnt);
            vy.push_back(e.vy()[i] - sy / cnt);
        }
        m.v_mean = vm / static_cast<double>(e.size());
        m.atoms = static_cast<std::int64_t>(vx.size());
        double mx = 0.0, my = 0.0, var = 0.0;
        for (std::size_t q = 0; q < vx.size(); ++q) mx += vx[q], my += vy[q];
        if (!vx.empty()) mx /= static_cast<double>(vx.size()), my /= static_cast<double>(vx.size());
        for (std::size_t q = 0; q < vx.size(); ++q) var += (vx[q] - mx) * (vx[q] - mx) + (vy[q] - my) * (vy[q] - my);
        // untested: too few atoms for the χ² bins, or no vibration at all (the wave has not arrived)
        if (vx.size() >= 5 * static_cast<std::size_t>(kMbBins) && var > 0.0) {
            const md::MaxwellBoltzmannTest t = md::maxwell_boltzmann_test(vx, vy, kMbBins, kMbLevel);
            m.tested = t.temperature > 0.0;
            m.temperature = t.temperature;
            m.chi2 = t.chi2;
            m.p_value = t.p_value;
            m.dof = t.dof;
            m.consistent = t.consistent;
        }
        r.mb.push_back(m);
    };
    // Fig. 3.8: defect atoms (interior atoms with coordination ≠ 6, Defects.hpp, M11)
    const std::int64_t defect_every = c.defect_frames > 0 ? std::max<std::int64_t>(1, nsteps / c.defect_frames) : 0;
    const bool keep_defects = tables && defect_every > 0;
    // the nose corners: the first and last atom of row 0 (append_block's order), followed as they move
    const std::array<std::size_t, 2> corners{0, static_cast<std::size_t>(c.nx - 1)};
    auto defect_frame = [&]() {
        DefectCriteria dc;
        dc.cutoff = c.defect_cutoff;
        const auto d = find_defects(e.x(), e.y(), dc);
        BurgersCriteria bc;
        bc.bond_cutoff = c.defect_cutoff;
        const BurgersAnalysis ba = burgers_analysis(e.x(), e.y(), bc);
        const auto disl = ba.dislocations();
        const auto frame = static_cast<std::int64_t>(r.defect_times.size());
        r.defect_times.push_back(e.time());
        r.defect_counts.push_back(static_cast<std::int64_t>(d.size()));
        r.dislocation_counts.push_back(static_cast<std::int64_t>(disl.size()));
        if (!keep_defects) return;
        const double t = e.time(), t_ps = ps(t);
        count_rows.push_back({frame, t, t_ps, static_cast<std::int64_t>(d.size()), static_cast<std::int64_t>(disl.size()),
                              static_cast<std::int64_t>(ba.regions.size()), static_cast<std::int64_t>(ba.open_regions),
                              ba.max_rotation * kDegPerRad});
        for (const auto& q : disl) {
            double corner = 1e300;
            for (auto k : corners) corner = std::min(corner, std::hypot(q.x - e.x()[k], q.y - e.y()[k]));
            // glide direction of an edge dislocation in 2D: along b (the line is ±z), taken in [0°, 180°)
            const double glide = std::fmod(std::atan2(q.by_lab, q.bx_lab) * kDegPerRad + kHalfTurnDeg, kHalfTurnDeg);
            dislocation_rows.push_back({frame, t, t_ps, q.x, q.y, q.n1, q.n2, q.bx, q.by, q.bx_lab, q.by_lab, glide,
                                        q.rotation * kDegPerRad, q.triangles, q.circuit_bonds, corner, q.y});
        }
        for (const auto& a : d)
            defect_rows.push_back({frame, t, t_ps, a.index, e.x()[a.index], e.y()[a.index], a.coordination});
    };
    // checkpoints (docs/scenes/lattice_checkpoint.md): what the loop accumulated, the pair
    // list and the series; the gauges, corners and E0 above are of the initial state
    constexpr std::uint64_t kRealization = 0;  // one specimen per run
    run::StepLoop loop("taylor", kRealization, control, [&] { return taylor_config_hash(c); });
    keep_md_run(loop, e, *pair);
    if (tables) keep_series(loop, "rows.history", history_table, history);
    if (keep_gauges) keep_series(loop, "rows.gauges", gauge_table, gauge_rows, gauges.size());
    if (keep_temperature) keep_series(loop, "rows.temperature", temperature_table, temperature_rows, c.temperature_radii.size());
    if (keep_defects) {
        keep_series(loop, "rows.defects", defect_table, defect_rows);
        keep_series(loop, "rows.defect_counts", count_table, count_rows);
        keep_series(loop, "rows.dislocations", dislocation_table, dislocation_rows);
    }
    loop.keep(
        "taylor", [&] { return save_taylor_progress(r, field_no); },
        [&](std::string_view bytes, const std::string& what) { load_taylor_progress(bytes, what, r, field_no); });
    loop.meta([&] { return nlohmann::json{{"time", e.time()}, {"particles", e.size()}}; });
    double vm = 0.0;  // the mean velocity of the last sample
    loop.advance([&] { e.step(); }, [&] { return e.step_count(); }, nsteps)
        .on_start([&] {
            publish_snapshot(control, e);
            sample();
        })
        .observe(run::every(mb_every), mb_test)
        .observe(run::every(defect_every), defect_frame);
    if (c.gauges)  // every step (arrival times to δt)
        loop.observe(run::always(), [&] {
            std::vector<double> vs;
            for (std::size_t m = 0; m < gauges.size(); ++m) {
                const double v = mean_vy(e, gauges[m]);
                vs.push_back(v);
                if (r.arrival[m] < 0 && v + r.v > c.arrival_fraction * r.v) r.arrival[m] = e.time();
            }
            if (keep_gauges && e.step_count() % std::max<std::int64_t>(1, every / 4) == 0) gauge_rows.push_back({e.time(), vs});
        });
    if (tables)
        loop.observe(run::always(), [&] {  // a field per listed time (a time listed twice: two files)
            for (double fs_ : field_steps)
                if (static_cast<double>(e.step_count()) == fs_) write_field();
        });
    loop.observe(run::every(snap_every), [&] { publish_snapshot(control, e); })
        .observe(run::every_or_last(every, nsteps), [&] { vm = sample(); })
        .stop_when(run::every_or_last(every, nsteps), [&]() -> std::optional<run::StopReason> {
            if (r.t_rest < 0 && vm >= 0.0) {
                r.t_rest = e.time();
                if (c.stop_at_rest) return run::StopReason::at_rest;
            }
            if (c.stop_at_eroded > 0.0) {
                const auto sz = fragment_sizes(fragment_labels(e, *pair, c.bond_cutoff));
                if (1.0 - static_cast<double>(sz.front()) / static_cast<double>(e.size()) >= c.stop_at_eroded) return run::StopReason::eroded;
            }
            return std::nullopt;
        })
        .poll_when(run::every(every));  // at the sample points: the last work of the step, resume at k + 1
    const run::Outcome outcome = loop.run();
    r.stop_reason = outcome.reason;
    r.resumed_from_step = outcome.resumed_from;
    r.steps = e.step_count();
    r.atoms = e.size();
    if (outcome.stopped()) {  // no outputs: the run continues from the checkpoint
        r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        return r;
    }
    // fragments and the final length (largest fragment's extent along y)
    const auto labels = fragment_labels(e, *pair, c.bond_cutoff);
    r.fragment_sizes = fragment_sizes(labels);
    std::vector<std::int64_t> count(r.fragment_sizes.size() + 1, 0);
    for (auto l : labels) ++count[l];
    const auto big = static_cast<std::int32_t>(std::max_element(count.begin(), count.end()) - count.begin());
    double ylo = 1e300, yhi = -1e300;
    for (std::size_t i = 0; i < e.size(); ++i)
        if (labels[i] == big) ylo = std::min(ylo, e.y()[i]), yhi = std::max(yhi, e.y()[i]);
    r.L1 = yhi - ylo;
    r.eroded_fraction = 1.0 - static_cast<double>(r.fragment_sizes.front()) / static_cast<double>(e.size());
    if (c.gauges && r.arrival[0] > 0 && r.arrival[5] > r.arrival[0]) {
        r.c_disturbance = (r.gauge_y0[5] - r.gauge_y0[0]) / (r.arrival[5] - r.arrival[0]);
        auto local = [&](int a, int b) {
            return r.arrival[a] > 0 && r.arrival[b] > r.arrival[a] ? (r.gauge_y0[b] - r.gauge_y0[a]) / (r.arrival[b] - r.arrival[a]) : 0.0;
        };
        r.c_near = local(0, 1);
        r.c_mid = local(2, 3);
        r.c_far = local(4, 5);
    }
    const Energies en1 = e.energies();
    r.energy_drift = std::abs(en1.kinetic + en1.potential - E0) / std::abs(E0);
    publish_snapshot(control, e);  // the final state
    if (tables) {
        publish("history", history_table, history);
        if (keep_gauges) publish("gauges", gauge_table, gauge_rows);
        if (keep_temperature) publish("temperature", temperature_table, temperature_rows);
        if (keep_defects) {
            publish("defects", defect_table, defect_rows);
            publish("defect_counts", count_table, count_rows);
            publish("dislocations", dislocation_table, dislocation_rows);
        }
        std::vector<double> m, n;
        cumulative_distribution(r.fragment_sizes, m, n);
        std::vector<TaylorFragmentRow> fragments;
        for (std::size_t k = 0; k < m.size(); ++k) fragments.push_back({m[k], n[k]});
        publish("fragments", run::Table<TaylorFragmentRow>(kTaylorFragmentColumns), fragments);
        if (!r.mb.empty()) publish("maxwell_boltzmann", kTaylorMbTable, r.mb);
    }
    r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return r;
}

nlohmann::json taylor_summary_json(const TaylorConfig& c, const TaylorResult& r) {
    std::vector<double> m, n;
    cumulative_distribution(r.fragment_sizes, m, n);
    const BilinearFit fit = fit_bilinear_exponential(m, n);
    nlohmann::json j = {{"experiment", "taylor"},
                        {"nx", c.nx},
                        {"ny", c.ny},
                        {"atoms", r.atoms},
                        {"L0", r.L0},
                        {"W0", r.W0},
                        {"slenderness", r.L0 / r.W0},
                        {"v_over_CL", c.striking_v_over_CL()},
                        {"v_reduced", r.v},
                        {"cutoff", c.md.cutoff},
                        {"dt", c.md.dt},
                        {"md", md::md_config_json(c.md)},
                        {"steps", r.steps},
                        {"t_rest", r.t_rest},
                        {"L1", r.L1},
                        {"L1_over_L0", r.L1 / r.L0},
                        {"fragments", r.fragment_sizes.size()},
                        {"largest_fragment", r.fragment_sizes.empty() ? 0 : r.fragment_sizes.front()},
                        {"eroded_fraction", r.eroded_fraction},
                        {"energy_drift", r.energy_drift},
                        {"max_field_temperature", r.max_temperature},
                        {"gauge_distance_from_nose", r.gauge_y0},
                        {"arrival", r.arrival},
                        {"c_disturbance", r.c_disturbance},
                        {"c_disturbance_over_CL", r.c_disturbance / kLjCL},
                        {"c_near", r.c_near},
                        {"c_mid", r.c_mid},
                        {"c_far", r.c_far},
                        {"fit", {{"ok", fit.ok}, {"points", fit.points}, {"break_size", fit.break_size}, {"m1", fit.m1},
                                 {"m2", fit.m2}, {"rms_log", fit.rms_log}, {"rms_log_single", fit.rms_log_single}}}};
    if (!r.mb.empty()) {
        int tested = 0, consistent = 0;
        double first = -1.0;
        for (const auto& m : r.mb)
            if (m.tested) {
                ++tested;
                consistent += m.consistent;
                if (m.consistent && first < 0) first = m.time;
            }
        j["maxwell_boltzmann"] = {{"samples", r.mb.size()}, {"tested", tested}, {"consistent", consistent}, {"first_consistent_time", first}};
    }
    if (!r.defect_counts.empty()) {
        const auto most = std::max_element(r.defect_counts.begin(), r.defect_counts.end()) - r.defect_counts.begin();
        j["defects"] = {{"frames", r.defect_counts.size()}, {"cutoff", c.defect_cutoff}, {"times", r.defect_times},
                        {"counts", r.defect_counts}, {"max_count", r.defect_counts[most]}, {"time_of_max", r.defect_times[most]},
                        {"dislocations", r.dislocation_counts}};
    }
    if (c.md.tungsten()) {
        j["v_m_s"] = md::kTungsten.velocity_m_s(r.v);
        j["max_field_temperature_K"] = md::kTungsten.temperature_K(r.max_temperature);
        j["c_disturbance_m_s"] = md::kTungsten.velocity_m_s(r.c_disturbance);
    }
    return j;
}

}  // namespace brittle::lattice
