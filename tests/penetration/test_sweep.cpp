// Hostile resistance tables: nan, inf, a negative rate or traction, a
// single row — each one ConfigError naming file, line and column, never a depth from
// a nan.  And the pieces of `brittle-penetrate sweep` that are not common's: the
// table refuses seed/realizations, the row's command line, collect's lines.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "brittle/common/Error.hpp"
#include "brittle/penetration/Resistance.hpp"
#include "brittle/penetration/Sweep.hpp"

namespace fs = std::filesystem;
using brittle::ConfigError;
using brittle::penetration::TabulatedLaw;

namespace {
fs::path write_tmp(const std::string& name, const std::string& text) {
    const auto p = fs::temp_directory_path() / ("brittle_pen_sweep_" + name);
    std::ofstream(p) << text;
    return p;
}

struct Refusal {
    int line;
    std::string key, value;
};

Refusal refusal(const fs::path& f) {
    try {
        (void)TabulatedLaw::from_csv(f, 1.0, 1.0);
    } catch (const ConfigError& e) {
        CHECK(e.file() == f.string());
        return {e.line(), e.key(), e.value()};
    }
    FAIL("table accepted: " << f.string());
    return {};
}
}  // namespace

TEST_CASE("penetration.table: nan, inf, negative and one-row tables refused by file, line, column", "[penetration][hostile]") {
    // a continuum resistance.csv whose middle rate did not converge (converged = 0, nan)
    auto r = refusal(write_tmp("nan.csv", "adot_over_CL,sigma_r_over_K0,xD,xC,converged\n0.04,0.03,0.6,0.25,1\n"
                                          "0.08,nan,nan,nan,0\n0.135,0.11,0.7,0.25,1\n"));
    CHECK(r.line == 3);
    CHECK(r.key == "sigma_r_over_K0");
    CHECK(r.value == "nan");
    r = refusal(write_tmp("nan_rate.csv", "adot_over_CL,sigma_r_over_K0\n0.0,0.03\nNaN,0.05\n"));
    CHECK(r.line == 3);
    CHECK(r.key == "adot_over_CL");
    r = refusal(write_tmp("inf.csv", "adot_over_CL,sigma_r_over_K0\n0.0,0.03\n0.1,inf\n"));
    CHECK(r.line == 3);
    CHECK(r.key == "sigma_r_over_K0");
    r = refusal(write_tmp("neg_rate.csv", "adot_over_CL,sigma_r_over_K0\n-0.1,0.03\n0.1,0.05\n"));
    CHECK(r.line == 2);
    CHECK(r.key == "adot_over_CL");
    r = refusal(write_tmp("neg_sigma.csv", "adot_over_CL,sigma_r_over_K0\n0.0,-0.03\n0.1,0.05\n"));
    CHECK(r.line == 2);
    CHECK(r.key == "sigma_r_over_K0");
    r = refusal(write_tmp("zero_sigma.csv", "adot_over_CL,sigma_r_over_K0\n0.0,0\n0.1,0.05\n"));
    CHECK(r.key == "sigma_r_over_K0");
    r = refusal(write_tmp("one_row.csv", "adot_over_CL,sigma_r_over_K0\n0.0,0.03\n"));
    CHECK(r.line == 2);
    // a repeated rate is non-monotone (x strictly increasing)
    r = refusal(write_tmp("repeat.csv", "adot_over_CL,sigma_r_over_K0\n0.0,0.03\n0.1,0.04\n0.1,0.05\n"));
    CHECK(r.line == 4);
    CHECK(r.key == "adot_over_CL");
}

TEST_CASE("penetration.sweep: table, row command line, seed refused", "[penetration][sweep]") {
    const fs::path t = write_tmp("table.csv", "projectile.mass_kg,description\n1.6,book\n3.2,double\n");
    const fs::path scene = fs::path(BRITTLE_SOURCE_DIR) / "scenes" / "penetration_concrete.toml";
    const auto table = brittle::penetration::read_table_sweep(t, scene);
    REQUIRE(table.rows.size() == 2);
    const auto a = brittle::penetration::table_sweep_arguments(table.rows[1], "/x/row_0001");
    CHECK(a == std::vector<std::string>{fs::absolute(scene).lexically_normal().string(), "--out", "/x/row_0001", "--set",
                                        "projectile.mass_kg=3.2"});
    const fs::path s = write_tmp("seeded.csv", "projectile.mass_kg,seed\n1.6,\n3.2,4\n");
    try {
        (void)brittle::penetration::read_table_sweep(s, scene);
        FAIL("a seed accepted for a deterministic model");
    } catch (const ConfigError& e) {
        CHECK(e.line() == 3);
        CHECK(e.key() == "seed");
    }
}

TEST_CASE("penetration.sweep: collect gives one line per depth of a done row, one blank line otherwise", "[penetration][sweep]") {
    const fs::path d = fs::temp_directory_path() / "brittle_pen_sweep_collect";
    fs::remove_all(d);
    fs::create_directories(d / "row_0000");
    fs::create_directories(d / "row_0001");
    std::ofstream(d / "sweep.csv") << "scene,projectile.mass_kg\nx.toml,1.6\nx.toml,-1\nx.toml,2\n";
    std::ofstream(d / "row_0000" / "depth.csv")
        << "v_s,depth_m,model,mu,abs_error_m,target,projectile,warnings\n"
           "100,0.03,bilinear,0.1,0,concrete,p,\n200,0.09,bilinear,0.1,0,concrete,p,crater_dominated\n";
    std::ofstream(d / "row_0000" / "done.json") << R"({"exit_code": 0, "wall_time_s": 0.5, "message": ""})";
    std::ofstream(d / "row_0001" / "failed.json") << R"({"exit_code": 2, "wall_time_s": 0.1, "message": "bad mass"})";
    const fs::path sum = brittle::sweep::collect(d, brittle::penetration::table_sweep_collector());
    std::ifstream in(sum);
    std::string header, line;
    std::getline(in, header);
    CHECK(header ==
          "row,status,exit_code,description,seed,realizations,projectile.mass_kg,model,mu,v_s_m_s,depth_m,abs_error_m,"
          "target,projectile,warnings,wall_time_s,message");
    std::vector<std::string> lines;
    while (std::getline(in, line)) lines.push_back(line);
    REQUIRE(lines.size() == 4);  // two depths of row 0, the failed row 1, the pending row 2
    CHECK(lines[0] == "0,done,0,,,,1.6,bilinear,0.1,100,0.03,0,concrete,p,,0.5,");
    CHECK(lines[1].find(",200,0.09,") != std::string::npos);
    CHECK(lines[2] == "1,failed,2,,,,-1,,,,,,,,,0.1,bad mass");
    CHECK(lines[3].rfind("2,pending,-1,", 0) == 0);
}
