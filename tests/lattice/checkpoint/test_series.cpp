// Tables of observer rows (run/Series.hpp): the CSV header derived from name and unit, a
// column group, a checkpoint order other than the CSV's, save/load and CSV write/read round
// trips, malformed sections refused, summaries over a column; and the shipped tables: their
// CSV headers are the text users and scripts read, and their checkpoint sections keep the
// layout the field-by-field serializers wrote before the tables (written out here as the
// reference), so that earlier checkpoints still resume.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "TestFiles.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/lattice/Biaxial.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Output.hpp"
#include "brittle/lattice/Tension.hpp"
#include "brittle/lattice/experiments/ConcreteImpact.hpp"
#include "brittle/lattice/experiments/ElasticTransition.hpp"
#include "brittle/lattice/experiments/PlateImpact.hpp"
#include "brittle/lattice/experiments/TaylorImpact.hpp"
#include "brittle/lattice/run/Series.hpp"

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::lattice;

namespace {

struct Row {
    double t = 0;
    std::int64_t n = 0;
    int zone = 0;
    std::vector<double> g;
    double e = 0;
    bool operator==(const Row&) const = default;
};

// CSV order: t, zone (as a letter), the group g, e, n; the checkpoint: n, zone, t, e, g.
constexpr run::Column<Row> kRowColumns[] = {
    {"time", run::units::reduced_time, &Row::t},
    {"zone", run::units::one, &Row::zone, "a zone, A first", run::CsvForm::letter},
    {"g", run::units::one, &Row::g, "one per gauge"},
    {"e", run::units::l_c, &Row::e, "a length", run::CsvForm::value, "_mean"},
    {"n", run::units::one, &Row::n}};
constexpr std::string_view kRowStored[] = {"n", "zone", "time", "e_over_lc_mean", "g"};
constexpr run::Table<Row> kRowTable{kRowColumns, kRowStored};

std::vector<Row> sample_rows() {
    return {{0.0, 3, 0, {0.1, -2.5e-7}, 1.0 / 3.0, },
            {0.25, -7, 2, {1e-300, 1e300}, -0.0},
            {0.5, std::numeric_limits<std::int64_t>::max(), 25, {3.0, 4.0}, 2.0}};
}

// A text and an unsigned integer column: CSV order index, name, v; stored in the same order.
struct Named {
    std::uint64_t index = 0;
    std::string name;
    double v = 0;
    bool operator==(const Named&) const = default;
};
constexpr run::Column<Named> kNamedColumns[] = {
    {"index", run::units::one, &Named::index},
    {"name", run::units::one, &Named::name, "a method's name"},
    {"v", run::units::l_c, &Named::v}};
constexpr run::Table<Named> kNamedTable{kNamedColumns};

std::vector<Named> named_rows() {
    return {{0, "dynamic", 0.5}, {static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()), "quasi_static", -1e-300}, {7, "", 2.0}};
}

std::string join(const std::vector<std::string>& h) {
    std::string s;
    for (const auto& x : h) s += (s.empty() ? "" : ",") + x;
    return s;
}

fs::path fresh_dir(const std::string& name) { return brittle::testing::fresh_dir("brittle_series_test_", name); }

}  // namespace

TEST_CASE("series: the CSV header is the name, the unit's suffix and the qualifier; a group numbers its entries", "[series]") {
    CHECK(join(run::header(kRowTable, sample_rows())) == "time,zone,g1,g2,e_over_lc_mean,n");
    CHECK(join(run::header(kRowTable)) == "time,zone,e_over_lc_mean,n");  // no rows: an empty group
    const auto& e = kRowTable.column("e_over_lc_mean");
    CHECK(e.unit.symbol == "l_c");
    CHECK(e.description == "a length");
    CHECK_THROWS_AS(kRowTable.column("e"), Error);  // columns are found by their header text
}

TEST_CASE("series: the shipped tables' CSV headers are the names users and scripts read", "[series]") {
    CHECK(join(run::header<TractionPoint>(kTractionColumns)) == "time,delta_a_over_lc,sigma_r_over_K0");
    CHECK(join(run::header<TractionMeanPoint>(kTractionMeanColumns)) ==
          "time,delta_a_over_lc,sigma_r_over_K0_mean,sigma_r_over_K0_std,realizations");
    CHECK(join(run::header<FrontSample>(kFrontColumns)) ==
          "time,rim_radius_over_lc,comminuted_front_over_lc,damage_front_over_lc");
    CHECK(join(run::header(kRegionTable)) ==
          "time,delta_a_over_lc,region,r_inner_over_lc,r_outer_over_lc,links,broken_fraction,kinetic_energy,"
          "potential_energy,rupture_energy,sigma_r_over_K0,sigma_theta_over_K0,p_over_K0,tau_over_K0,"
          "volumetric_strain,C_rrrr_over_K0,C_tttt_over_K0,C_rrtt_over_K0,E_over_E0,nu");
    TensionSample s;
    s.eps_gauge = {0.0, 0.0, 0.0};
    CHECK(join(run::header(kTensionCurveTable, std::vector<TensionSample>{s})) ==
          "time,eps_y,eps_x,sigma_y_over_E0,sigma_x_over_E0,sigma_xy_over_E0,sigma_y_grip_over_E0,damage_n_over_N,"
          "eps_A1,eps_A2,eps_A3,kinetic,potential,rupture,work_in");
    CHECK(join(run::header<ConcreteImpactSample>(kConcreteHistoryColumns)) ==
          "time,kinetic,potential,broken_energy,broken_links,broken_target,broken_flyer,momentum_y,v_flyer,v_target");
    CHECK(join(run::header<ConcreteProfileBin>(kConcreteProfileColumns)) == "depth_over_lc,broken_fraction");
    CHECK(join(run::header<ConcreteFinalParticle>(kConcreteParticleColumns)) == "x,y,aggregate,flyer,damage");
    CHECK(join(run::header<ConcreteBrokenSegment>(kConcreteBrokenLinkColumns)) == "x,y,dx,dy,aggregate_link");
    CHECK(join(run::header<TensionStrengthRow>(kTensionStrengthColumns)) ==
          "realization,sigma_m_over_E0,sigma_m_over_K0,eps_at_peak,damage_at_peak,steps,dt,wall_time_s,method,stop_reason");
    CHECK(join(run::header<BiaxialPoint>(kBiaxialLocusColumns)) ==
          "ratio,realization,eps_y,eps_x,sigma_x_over_K0,sigma_y_over_K0,sigma_xy_over_K0,p_over_K0,p2d_over_K0,tau_over_K0,"
          "damage_n_over_N,link,link_angle_deg,evaluations,fire_iterations,wall_time_s");
    // every shipped table's stored order names each of its columns once
    CHECK(kRegionTable.storage_order().size() == kRegionTable.columns.size());
    CHECK(kTensionCurveTable.storage_order().size() == kTensionCurveTable.columns.size());
}

TEST_CASE("series: save and load give the rows back, in the stored order", "[series]") {
    const std::vector<Row> rows = sample_rows();
    const std::string bytes = run::save_rows(kRowTable, rows);
    CHECK(run::load_rows(kRowTable, bytes, "test") == rows);
    // the layout: count, then per row n (i64), zone (i64), t, e (f64), g (u64 count, f64 each)
    ByteWriter w;
    w.u64(rows.size());
    for (const Row& r : rows) {
        w.i64(r.n);
        w.i64(r.zone);
        w.f64(r.t);
        w.f64(r.e);
        w.vec(r.g);
    }
    CHECK(bytes == w.bytes());
    CHECK(run::load_rows(kRowTable, run::save_rows(kRowTable, std::vector<Row>{}), "test").empty());
}

TEST_CASE("series: malformed sections are refused", "[series]") {
    const std::string bytes = run::save_rows(kRowTable, sample_rows());
    CHECK_THROWS_AS(run::load_rows(kRowTable, bytes.substr(0, bytes.size() - 1), "test"), CheckpointError);  // truncated
    CHECK_THROWS_AS(run::load_rows(kRowTable, bytes + "x", "test"), CheckpointError);                         // trailing
    CHECK_THROWS_AS(run::load_rows(kRowTable, std::string_view{}, "test"), CheckpointError);                  // empty
    {   // a row count far beyond the bytes: "truncated", not an allocation of that many rows
        std::string huge = bytes;
        huge[7] = '\x7f';
        CHECK_THROWS_WITH(run::load_rows(kRowTable, huge, "test [rows]"), Catch::Contains("test [rows]") && Catch::Contains("truncated"));
    }
    {   // an int column out of its range
        ByteWriter w;
        w.u64(1);
        w.i64(0);
        w.i64(std::int64_t{1} << 40);
        w.f64(0.0);
        w.f64(0.0);
        w.vec(std::vector<double>{});
        CHECK_THROWS_WITH(run::load_rows(kRowTable, w.bytes(), "test"), Catch::Contains("zone") && Catch::Contains("out of range"));
    }
    {   // groups of different widths in two rows
        std::vector<Row> rows = sample_rows();
        rows[1].g.push_back(1.0);
        const std::string uneven = run::save_rows(kRowTable, rows);
        CHECK_THROWS_AS(run::load_rows(kRowTable, uneven, "test"), CheckpointError);
        CHECK_THROWS_AS(run::write_rows_csv(fresh_dir("uneven") / "rows.csv", kRowTable, rows), Error);
    }
}

TEST_CASE("series: a stored order must name every column once", "[series]") {
    constexpr std::string_view missing[] = {"n", "zone", "time", "g"};
    constexpr std::string_view twice[] = {"n", "zone", "time", "g", "n"};
    constexpr std::string_view unknown[] = {"n", "zone", "time", "g", "e"};
    CHECK_THROWS_AS(run::Table<Row>(kRowColumns, missing).storage_order(), Error);
    CHECK_THROWS_AS(run::Table<Row>(kRowColumns, twice).storage_order(), Error);
    CHECK_THROWS_AS(run::Table<Row>(kRowColumns, unknown).storage_order(), Error);
}

TEST_CASE("series: the CSV reads back to the rows; a missing column or a bad cell is refused", "[series]") {
    const fs::path dir = fresh_dir("csv");
    const std::vector<Row> rows = sample_rows();
    run::write_rows_csv(dir / "rows.csv", kRowTable, rows);
    const std::string text = brittle::testing::slurp(dir / "rows.csv");
    CHECK(text.rfind("time,zone,g1,g2,e_over_lc_mean,n\n0,A,", 0) == 0);
    CHECK(text.find("\n0.25,C,") != std::string::npos);
    CHECK(run::read_rows_csv(dir / "rows.csv", kRowTable) == rows);

    write_file_atomic(dir / "no_n.csv", "time,zone,e_over_lc_mean\n0,A,1\n");
    CHECK_THROWS_AS(run::read_rows_csv(dir / "no_n.csv", kRowTable), ConfigError);
    write_file_atomic(dir / "word.csv", "time,zone,e_over_lc_mean,n\n0,AB,1,2\n");
    CHECK_THROWS_AS(run::read_rows_csv(dir / "word.csv", kRowTable), ConfigError);
    write_file_atomic(dir / "fraction.csv", "time,zone,e_over_lc_mean,n\n0,A,1,2.5\n");
    CHECK_THROWS_AS(run::read_rows_csv(dir / "fraction.csv", kRowTable), ConfigError);
}

TEST_CASE("series: summaries over a declared column", "[series]") {
    std::vector<Row> rows = sample_rows();
    CHECK(run::values(kRowTable, rows, "n") ==
          std::vector<double>{3.0, -7.0, static_cast<double>(std::numeric_limits<std::int64_t>::max())});
    CHECK_THROWS_AS(run::values(kRowTable, rows, "g"), Error);  // a group has no one value per row
    rows[0].e = 2.0;  // equal to the last row's: the first is the peak
    CHECK(run::max_row(kRowTable, rows, "e_over_lc_mean") == &rows[0]);
    CHECK(run::max_row(kRowTable, std::vector<Row>{}, "e_over_lc_mean") == nullptr);
}

TEST_CASE("series: a text and an unsigned integer column round-trip through every form", "[series]") {
    const std::vector<Named> rows = named_rows();
    const std::string bytes = run::save_rows(kNamedTable, rows);
    CHECK(run::load_rows(kNamedTable, bytes, "test") == rows);
    // the layout: count, then per row index (u64), name (str), v (f64)
    ByteWriter w;
    w.u64(rows.size());
    for (const Named& r : rows) {
        w.u64(r.index);
        w.str(r.name);
        w.f64(r.v);
    }
    CHECK(bytes == w.bytes());
    CHECK(run::load_cells(kNamedTable, run::save_cells(kNamedTable, rows), "test") == rows);
    CHECK(run::load_columns(kNamedTable, run::save_columns(kNamedTable, rows), "test") == rows);
    CHECK_THROWS_AS(run::load_columns(kNamedTable, run::save_columns(kNamedTable, rows).substr(0, 40), "test"), CheckpointError);

    const fs::path dir = fresh_dir("named");
    run::write_rows_csv(dir / "named.csv", kNamedTable, rows);
    CHECK(brittle::testing::slurp(dir / "named.csv") ==
          "index,name,v_over_lc\n0,dynamic,0.5\n9223372036854775807,quasi_static,-1e-300\n7,,2\n");
    CHECK(run::read_rows_csv(dir / "named.csv", kNamedTable) == rows);
    CHECK(run::values(kNamedTable, rows, "index") == std::vector<double>{0.0, 9223372036854775807.0, 7.0});
    CHECK_THROWS_AS(run::values(kNamedTable, rows, "name"), Error);  // a text is no number

    // an index a CSV integer cannot hold, a negative one in a CSV or a cell
    std::vector<Named> big = rows;
    big[0].index = std::numeric_limits<std::uint64_t>::max();
    CHECK_THROWS_AS(run::write_rows_csv(dir / "big.csv", kNamedTable, big), Error);
    write_file_atomic(dir / "negative.csv", "index,name,v_over_lc\n-1,a,0\n");
    CHECK_THROWS_AS(run::read_rows_csv(dir / "negative.csv", kNamedTable), ConfigError);
    CsvRows negative({"index", "name", "v_over_lc"});
    negative.row({std::int64_t{-1}, std::string("a"), 0.0});
    CHECK_THROWS_AS(run::load_cells(kNamedTable, negative.save(), "test"), CheckpointError);
}

// ---- the shipped checkpoint sections keep their layout ------------------------------------

TEST_CASE("series: the cavity's region rows keep the checkpoint layout of the field-by-field serializer", "[series]") {
    std::vector<RegionSample> rows(2);
    double v = 0.5;
    for (auto& g : rows) {
        for (double* f : {&g.time, &g.delta_a_over_lc, &g.r_inner, &g.r_outer, &g.broken_fraction, &g.kinetic, &g.potential,
                          &g.rupture, &g.sigma_r_over_K0, &g.sigma_theta_over_K0, &g.p_over_K0, &g.tau_over_K0, &g.vol_strain,
                          &g.C_rrrr_over_K0, &g.C_tttt_over_K0, &g.C_rrtt_over_K0, &g.E_over_E0, &g.nu})
            *f = (v += 1.25);
        g.region = static_cast<int>(v) % 5;
        g.links = static_cast<std::int64_t>(v) * 7;
    }
    ByteWriter w;  // the serializer the table replaced
    w.u64(rows.size());
    for (const auto& g : rows) {
        w.i64(g.region);
        w.i64(g.links);
        for (double x : {g.time, g.delta_a_over_lc, g.r_inner, g.r_outer, g.broken_fraction, g.kinetic, g.potential, g.rupture,
                         g.sigma_r_over_K0, g.sigma_theta_over_K0, g.p_over_K0, g.tau_over_K0, g.vol_strain, g.C_rrrr_over_K0,
                         g.C_tttt_over_K0, g.C_rrtt_over_K0, g.E_over_E0, g.nu})
            w.f64(x);
    }
    CHECK(run::save_rows(kRegionTable, rows) == w.bytes());
    const auto back = run::load_rows(kRegionTable, w.bytes(), "regions");
    REQUIRE(back.size() == rows.size());
    CHECK(back[1].region == rows[1].region);
    CHECK(back[1].links == rows[1].links);
    CHECK(back[1].nu == rows[1].nu);
    CHECK(back[1].time == rows[1].time);
}

TEST_CASE("series: the tension curve keeps the checkpoint layout of the field-by-field serializer", "[series]") {
    std::vector<TensionSample> rows(3);
    double v = 0.0;
    for (auto& s : rows) {
        for (double* f : {&s.time, &s.eps_y, &s.eps_x, &s.sigma_y_over_E0, &s.sigma_x_over_E0, &s.sigma_xy_over_E0,
                          &s.sigma_y_grip_over_E0, &s.damage, &s.kinetic, &s.potential, &s.rupture, &s.work_in})
            *f = (v += 0.125);
        s.eps_gauge = {v + 1.0, v + 2.0, v + 3.0};
    }
    ByteWriter w;  // the serializer the table replaced (after the peak bookkeeping)
    w.u64(rows.size());
    for (const auto& s : rows) {
        for (double x : {s.time, s.eps_y, s.eps_x, s.sigma_y_over_E0, s.sigma_x_over_E0, s.sigma_xy_over_E0,
                         s.sigma_y_grip_over_E0, s.damage, s.kinetic, s.potential, s.rupture, s.work_in})
            w.f64(x);
        w.vec(s.eps_gauge);
    }
    CHECK(run::save_rows(kTensionCurveTable, rows) == w.bytes());
    const auto back = run::load_rows(kTensionCurveTable, w.bytes(), "curve");
    REQUIRE(back.size() == rows.size());
    CHECK(back[2].eps_gauge == rows[2].eps_gauge);
    CHECK(back[2].work_in == rows[2].work_in);
    CHECK(back[2].damage == rows[2].damage);
}

TEST_CASE("series: the biaxial points keep the checkpoint layout of the field-by-field serializer, index first", "[series]") {
    std::vector<BiaxialPoint> pts(2);  // distinct values, exact in binary: any misplaced field shows
    double v = 0.0;
    for (std::size_t k = 0; k < pts.size(); ++k) {
        BiaxialPoint& p = pts[k];
        p.index = 7 + 3 * k;
        p.realization = 11 + k;
        p.link = -1 + static_cast<std::int64_t>(k) * 40;
        p.evaluations = 5 + static_cast<int>(k);
        p.iterations = 900 + static_cast<std::int64_t>(k);
        for (double* f : {&p.ratio, &p.eps_y, &p.eps_x, &p.sigma_x_over_K0, &p.sigma_y_over_K0, &p.sigma_xy_over_K0,
                          &p.p_over_K0, &p.p2d_over_K0, &p.tau_over_K0, &p.damage, &p.link_angle_deg, &p.wall_time_s})
            *f = (v += 0.375);
    }
    ByteWriter w;  // the serializer the table replaced
    w.u64(pts.size());
    for (const auto& p : pts) {
        w.u64(p.index);
        w.u64(p.realization);
        w.i64(p.link);
        w.i64(p.evaluations);
        w.i64(p.iterations);
        for (double x : {p.ratio, p.eps_y, p.eps_x, p.sigma_x_over_K0, p.sigma_y_over_K0, p.sigma_xy_over_K0, p.p_over_K0,
                         p.p2d_over_K0, p.tau_over_K0, p.damage, p.link_angle_deg, p.wall_time_s})
            w.f64(x);
    }
    CHECK(run::save_rows(kBiaxialPointTable, pts) == w.bytes());
    const auto back = run::load_rows(kBiaxialPointTable, w.bytes(), "points");
    REQUIRE(back.size() == 2);
    CHECK(back[1].index == 10);
    CHECK(back[1].link == 39);
    CHECK(back[1].wall_time_s == pts[1].wall_time_s);
    // the index is the checkpoint's only: locus.csv has the locus columns and no more
    const auto h = run::header(kBiaxialPointTable, pts);
    CHECK(h.size() == std::size(kBiaxialLocusColumns));
    CHECK(std::find(h.begin(), h.end(), "index") == h.end());
}

TEST_CASE("series: the Maxwell-Boltzmann tests keep the Taylor section's layout (numbers, counts, one-byte flags)", "[series]") {
    std::vector<TaylorMbSample> rows(2);  // distinct values, exact in binary: any misplaced field shows
    rows[0] = {0.5, -0.25, 0.75, 3.5, 0.625, 120, 4, true, false};
    rows[1] = {1.5, -0.125, 0.875, 9.25, 0.0625, 97, 5, false, true};
    ByteWriter w;  // the serializer the table replaced
    w.u64(rows.size());
    for (const auto& m : rows) {
        for (double x : {m.time, m.v_mean, m.temperature, m.chi2, m.p_value}) w.f64(x);
        w.u64(static_cast<std::uint64_t>(m.atoms));
        w.i64(m.dof);
        for (bool b : {m.tested, m.consistent}) w.u8(b);
    }
    CHECK(run::save_rows(kTaylorMbTable, rows) == w.bytes());
    const auto back = run::load_rows(kTaylorMbTable, w.bytes(), "taylor");
    REQUIRE(back.size() == 2);
    CHECK(back[0].tested);
    CHECK(!back[0].consistent);
    CHECK(back[1].consistent);
    CHECK(back[1].atoms == 97);
    CHECK(back[1].dof == 5);
    CHECK(back[1].p_value == 0.0625);
}

TEST_CASE("series: traction_mean.csv reads back to its rows, and the sweep's peak is their first maximum", "[series]") {
    TractionStats st;
    st.time = {0.0, 0.5, 1.0, 1.5};
    st.delta_a_over_lc = {0.0, 0.0675, 0.135, 0.2025};
    st.mean = {0.0, 0.25, 0.25, 0.125};
    st.std = {0.0, 0.01, 0.02, 0.03};
    const fs::path f = fresh_dir("traction_mean") / "traction_mean.csv";
    write_traction_mean_csv(f, st, 3);
    const auto rows = run::read_rows_csv<TractionMeanPoint>(f, kTractionMeanColumns);
    REQUIRE(rows.size() == 4);
    CHECK(rows[3].std == 0.03);
    CHECK(rows[3].realizations == 3);
    const TractionMeanPoint* peak = run::max_row<TractionMeanPoint>(kTractionMeanColumns, rows, "sigma_r_over_K0_mean");
    REQUIRE(peak == &rows[1]);
    CHECK(peak->delta_a_over_lc == 0.0675);
}

// ---- the MD tests' tables -------------------------------------------------------------------

TEST_CASE("series: the Taylor and planar-impact tables' CSV headers are the names users and scripts read", "[series]") {
    CHECK(join(run::header<TaylorSample>(kTaylorHistoryColumns)) == "time,v_mean,kinetic,potential,wall_force");
    CHECK(join(run::header<TaylorGaugeRow>(kTaylorGaugeColumns, {{0.0, std::vector<double>(6, 0.0)}})) ==
          "time,M1_vy,M2_vy,M3_vy,M4_vy,M5_vy,M6_vy");
    // the temperature groups labelled by the radii, as a run labels them
    const std::vector<std::string> radii{"3", "6.5"};
    std::vector<run::Column<TaylorTemperatureRow>> tc(std::begin(kTaylorTemperatureColumns), std::end(kTaylorTemperatureColumns));
    for (auto& c : tc)
        if (c.is_group()) c.labels = radii;
    CHECK(join(run::header(run::Table<TaylorTemperatureRow>(tc), {{0.0, 0.0, {1.0, 2.0}, {3.0, 4.0}}})) ==
          "time,time_ps,T_R3,T_R6.5,T_R3_K,T_R6.5_K");
    CHECK(join(run::header<TaylorFieldPoint>(kTaylorFieldColumns)) == "x,y,T,T_K");
    CHECK(join(run::header<TaylorDefectAtom>(kTaylorDefectColumns)) == "frame,time,time_ps,atom,x,y,coordination");
    CHECK(join(run::header<TaylorDefectCount>(kTaylorDefectCountColumns)) ==
          "frame,time,time_ps,defects,dislocations,closed_regions,open_regions,max_rotation_deg");
    CHECK(join(run::header<TaylorDislocation>(kTaylorDislocationColumns)) ==
          "frame,time,time_ps,x,y,n1,n2,bx,by,bx_lab,by_lab,glide_deg,rotation_deg,triangles,circuit_bonds,corner_distance,height");
    CHECK(join(run::header<TaylorFragmentRow>(kTaylorFragmentColumns)) == "size,cumulative_count");
    CHECK(join(run::header<TaylorMbSample>(kTaylorMbColumns)) == "time,v_mean,atoms,tested,temperature,chi2,dof,p_value,consistent");
    CHECK(join(run::header<PlateStressRow>(kPlateStressColumns, {{0.0, 0.0, std::vector<double>(5, 0.0)}})) ==
          "time,time_ps,P1_sigma_y_GPa,P2_sigma_y_GPa,P3_sigma_y_GPa,P4_sigma_y_GPa,P5_sigma_y_GPa");
    CHECK(join(run::header<PlateDamageRow>(kPlateDamageColumns)) == "depth_from_free_surface,bond_loss");
    // a group of gauges is found by its stem, gauge first
    CHECK(run::Table<PlateSample>(kPlateSampleColumns).column("P_sigma_y").gauge == "P");
}

TEST_CASE("series: a table in the cell form keeps the layout of the CsvRows the Taylor series were", "[series]") {
    // the gauges (a group) and the Maxwell-Boltzmann tests (integers and flags) as the run
    // wrote them before the tables, cell by cell
    const std::vector<TaylorGaugeRow> gauges{{0.5, {-1.0, 0.25, 1e-300}}, {1.0, {-0.0, 2.0, 3.5}}};
    CsvRows gauge_cells({"time", "M1_vy", "M2_vy", "M3_vy"});
    for (const auto& g : gauges) gauge_cells.row({g.time, g.vy[0], g.vy[1], g.vy[2]});
    const run::Table<TaylorGaugeRow> gauge_table(kTaylorGaugeColumns);
    const std::string bytes = run::save_cells(gauge_table, gauges);
    CHECK(bytes == gauge_cells.save());
    const auto back = run::load_cells(gauge_table, bytes, "gauges", 3);
    REQUIRE(back.size() == 2);
    for (std::size_t k = 0; k < back.size(); ++k) CHECK((back[k].time == gauges[k].time && back[k].vy == gauges[k].vy));
    CHECK_THROWS_WITH(run::load_cells(gauge_table, bytes, "gauges", 6), Catch::Contains("another number of columns"));

    std::vector<TaylorMbSample> mb(2);
    mb[0] = {0.1, -0.5, 0.0, 0.0, 0.0, 12, 0, false, false};
    mb[1] = {0.2, -0.25, 0.03, 4.5, 0.8, 64, 7, true, true};
    CsvRows mb_cells({"time", "v_mean", "atoms", "tested", "temperature", "chi2", "dof", "p_value", "consistent"});
    for (const auto& q : mb)
        mb_cells.row({q.time, q.v_mean, q.atoms, std::int64_t{q.tested}, q.temperature, q.chi2, std::int64_t{q.dof}, q.p_value,
                      std::int64_t{q.consistent}});
    const run::Table<TaylorMbSample> mb_table(kTaylorMbColumns);
    const std::string mb_bytes = run::save_cells(mb_table, mb);
    CHECK(mb_bytes == mb_cells.save());
    const auto mb_back = run::load_cells(mb_table, mb_bytes, "mb");
    REQUIRE(mb_back.size() == 2);
    CHECK((mb_back[1].atoms == 64 && mb_back[1].dof == 7 && mb_back[1].tested && mb_back[1].consistent && mb_back[1].chi2 == 4.5));
    CHECK((!mb_back[0].tested && !mb_back[0].consistent));
    // a number where the table has an integer, and a flag other than 0/1, are refused
    CsvRows wrong({"time", "v_mean", "atoms", "tested", "temperature", "chi2", "dof", "p_value", "consistent"});
    wrong.row({0.1, -0.5, 12.0, std::int64_t{0}, 0.0, 0.0, std::int64_t{0}, 0.0, std::int64_t{0}});
    CHECK_THROWS_WITH(run::load_cells(mb_table, wrong.save(), "mb"), Catch::Contains("atoms holds a cell of another kind"));
    CsvRows flag({"time", "v_mean", "atoms", "tested", "temperature", "chi2", "dof", "p_value", "consistent"});
    flag.row({0.1, -0.5, std::int64_t{12}, std::int64_t{2}, 0.0, 0.0, std::int64_t{0}, 0.0, std::int64_t{0}});
    CHECK_THROWS_WITH(run::load_cells(mb_table, flag.save(), "mb"), Catch::Contains("no flag"));
    // the CSV of the flags and integers is the one CsvRows wrote
    const fs::path dir = fresh_dir("mb");
    run::csv_rows(mb_table, mb).write(dir / "a.csv");
    mb_cells.write(dir / "b.csv");
    CHECK(brittle::testing::slurp(dir / "a.csv") == brittle::testing::slurp(dir / "b.csv"));
    CHECK(run::read_rows_csv(dir / "a.csv", mb_table)[1].consistent);
}

TEST_CASE("series: a table in the column form keeps the layout of the planar impact's series", "[series]") {
    const std::vector<PlateSample> samples{{0.0, {1.0, 2.0, 3.0, 4.0, 5.0}}, {0.5, {-1.0, -2.0, -3.0, -4.0, 1e-300}}};
    // the section as the run wrote it before the table: the times, then one vector per gauge
    ByteWriter w;
    w.vec(std::vector<double>{0.0, 0.5});
    for (int k = 0; k < 5; ++k) w.vec(std::vector<double>{samples[0].sigma_y[k], samples[1].sigma_y[k]});
    const run::Table<PlateSample> table(kPlateSampleColumns);
    const std::string bytes = run::save_columns(table, samples, 5);
    CHECK(bytes == w.bytes());
    const auto back = run::load_columns(table, bytes, "plate", 5);
    REQUIRE(back.size() == 2);
    for (std::size_t k = 0; k < 2; ++k) CHECK((back[k].time == samples[k].time && back[k].sigma_y == samples[k].sigma_y));
    CHECK(run::save_columns(table, std::vector<PlateSample>{}, 5).size() == 6 * sizeof(std::uint64_t));  // six empty series
    CHECK_THROWS_AS(run::save_columns(table, samples, 4), Error);
    CHECK_THROWS_WITH(run::load_columns(table, bytes, "plate", 4), Catch::Contains("plate"));  // bytes left over
    ByteWriter uneven;
    uneven.vec(std::vector<double>{0.0, 0.5});
    for (int k = 0; k < 5; ++k) uneven.vec(std::vector<double>(k == 3 ? 1 : 2, 0.0));
    CHECK_THROWS_WITH(run::load_columns(table, uneven.bytes(), "plate", 5), Catch::Contains("series of unequal length"));
}

TEST_CASE("series: the elastic transition's history leaves its derived columns out of the checkpoint, in the layout of the field-by-field serializer", "[series]") {
    CHECK(join(run::header(kElasticTransitionHistoryTable)) == "time,t_over_t0,eps_y,eps_x,sigma_y,sigma_x,sigma_y_over_rate,nu");
    const std::vector<ElasticTransitionSample> rows{{0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
                                                    {0.5, 0.125, 1e-4, -2.5e-5, 3.0, -1e-300, 30000.0, 0.25}};
    ByteWriter w;  // the history as written field by field: t, eps_y, eps_x, sigma_y, sigma_x, nu
    w.u64(rows.size());
    for (const auto& r : rows)
        for (double v : {r.time, r.eps_y, r.eps_x, r.sigma_y, r.sigma_x, r.nu}) w.f64(v);
    const std::string bytes = run::save_rows(kElasticTransitionHistoryTable, rows);
    CHECK(bytes == w.bytes());
    const auto back = run::load_rows(kElasticTransitionHistoryTable, bytes, "history");
    REQUIRE(back.size() == 2);
    CHECK((back[1].time == 0.5 && back[1].eps_y == 1e-4 && back[1].sigma_x == -1e-300 && back[1].nu == 0.25));
    CHECK((back[1].t_over_t0 == 0.0 && back[1].sigma_y_over_rate == 0.0));  // derived: the run computes them again
    // a derived column may not also be stored, and a stored order must name every other column
    constexpr std::string_view both[] = {"time", "t_over_t0", "eps_y", "eps_x", "sigma_y", "sigma_x", "nu"};
    CHECK_THROWS_WITH((run::Table<ElasticTransitionSample>(kElasticTransitionHistoryColumns, both, kElasticTransitionDerived).storage_order()),
                      Catch::Contains("both stored and derived"));
    constexpr std::string_view fewer[] = {"time", "eps_y", "eps_x", "sigma_y", "nu"};
    CHECK_THROWS_WITH((run::Table<ElasticTransitionSample>(kElasticTransitionHistoryColumns, fewer, kElasticTransitionDerived).storage_order()),
                      Catch::Contains("leaves out columns"));
}
