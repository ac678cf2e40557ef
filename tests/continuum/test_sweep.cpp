// The continuum's part of `brittle-cavity sweep`/`collect`: the table refuses
// seed/realizations (a deterministic model), the row's command line, and the summary
// line of a done row (from run.json) and of a failed row (converged = 0, no numbers).
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/continuum/Sweep.hpp"

namespace fs = std::filesystem;
using namespace brittle;

TEST_CASE("continuum.sweep: table, row command line, realizations refused", "[continuum][sweep]") {
    const fs::path d = fs::temp_directory_path() / "brittle_cont_sweep_table";
    fs::remove_all(d);
    fs::create_directories(d);
    std::ofstream(d / "t.csv") << "cavity.rate_over_CL,description\n0.08,a\n0.135,b\n";
    const fs::path scene = fs::path(BRITTLE_SOURCE_DIR) / "scenes" / "cavity_continuum_0135.toml";
    const auto t = continuum::read_table_sweep(d / "t.csv", scene);
    REQUIRE(t.rows.size() == 2);
    CHECK(continuum::table_sweep_arguments(t.rows[0], "/x/row_0000") ==
          std::vector<std::string>{fs::absolute(scene).lexically_normal().string(), "--out", "/x/row_0000", "--set",
                                   "cavity.rate_over_CL=0.08"});
    std::ofstream(d / "r.csv") << "cavity.rate_over_CL,realizations\n0.08,\n0.135,10\n";
    try {
        (void)continuum::read_table_sweep(d / "r.csv", scene);
        FAIL("realizations accepted for a deterministic model");
    } catch (const ConfigError& e) {
        CHECK(e.line() == 3);
        CHECK(e.key() == "realizations");
    }
}

TEST_CASE("continuum.sweep: collect: traction and fronts of a done row, converged = 0 for a failed one", "[continuum][sweep]") {
    const fs::path d = fs::temp_directory_path() / "brittle_cont_sweep_collect";
    fs::remove_all(d);
    fs::create_directories(d / "row_0000");
    fs::create_directories(d / "row_0001");
    std::ofstream(d / "sweep.csv") << "scene,cavity.rate_over_CL\nx.toml,0.135\nx.toml,0.01\n";
    // the run.json "cavity" block as brittle-cavity writes it (report_json); Table 4.1 numbers
    std::ofstream(d / "row_0000" / "run.json")
        << R"({"cavity": {"adot_over_CL": 0.135, "sigma_r_over_K0": 0.1126, "xD": 0.695, "xC": 0.25,
              "converged": true, "iterations": 5, "residual": 1e-14, "mass_integral": 0.5}})";
    std::ofstream(d / "row_0000" / "done.json") << R"({"exit_code": 0, "wall_time_s": 0.02, "message": ""})";
    std::ofstream(d / "row_0001" / "failed.json")
        << R"({"exit_code": 4, "wall_time_s": 0.02, "message": "no admissible damage front"})";
    const CsvTable c = read_csv(sweep::collect(d, continuum::table_sweep_collector()));
    REQUIRE(c.rows.size() == 2);
    CHECK(c.number(0, c.column("sigma_r_over_K0")) == 0.1126);
    CHECK(c.number(0, c.column("xD")) == 0.695);
    CHECK(c.text(0, c.column("converged")) == "1");
    CHECK(c.text(0, c.column("iterations")) == "5");
    CHECK(c.text(1, c.column("status")) == "failed");
    CHECK(c.text(1, c.column("exit_code")) == "4");
    CHECK(c.text(1, c.column("converged")) == "0");
    CHECK(c.text(1, c.column("sigma_r_over_K0")).empty());
    CHECK(c.text(1, c.column("xD")).empty());
    CHECK(c.text(1, c.column("message")) == "no admissible damage front");
}
