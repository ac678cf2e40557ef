// Sweeps of lattice runs: table reader, restart skips finished rows, a bad
// row fails alone with its message, --row K runs only row K, collect's columns.
// Rows run the real brittle-lattice binary with --quick (under a second each).
#include <catch2/catch.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "TestFiles.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/lattice/Sweep.hpp"
#include "brittle/common/CsvRead.hpp"

namespace fs = std::filesystem;
using namespace brittle;
using namespace brittle::lattice;

namespace {

fs::path exe() { return brittle::testing::program_path("brittle-lattice"); }

fs::path book_scene() { return fs::path(BRITTLE_SOURCE_DIR) / "scenes" / "cavity_book.toml"; }

fs::path fresh_dir(const std::string& name) { return brittle::testing::fresh_dir("brittle_sweep_test_", name); }

fs::path write_table(const fs::path& dir, const std::string& text) {
    const fs::path p = dir / "table.csv";
    std::ofstream(p) << text;
    return p;
}

using brittle::testing::slurp;

// Row 1 asks for a cavity rate above C_L: the scene reader refuses it (ConfigError,
// exit 2) and the row fails; rows 0 and 2 are fine.
const char* kTable =
    "cavity.rate_over_CL,seed,realizations,description\n"
    "0.135,1,1,\"book rate, 0.135\"\n"
    "5.0,2,1,too fast\n"
    "0.08,3,1,slow\n";

SweepOptions options(const fs::path& out) {
    SweepOptions o;
    o.out = out;
    o.executable = exe();
    o.workers = 2;
    o.quick = true;
    o.progress = false;
    return o;
}

}  // namespace

TEST_CASE("lattice: sweep table: columns, scene keys, quoting, base scene", "[lattice][sweep]") {
    const fs::path d = fresh_dir("table");
    const auto t = read_sweep_table(write_table(d, std::string("# comment\n\n") + kTable), book_scene());
    REQUIRE(t.rows.size() == 3);
    REQUIRE(t.scene_keys == std::vector<std::string>{"cavity.rate_over_CL"});
    CHECK(t.rows[0].description == "book rate, 0.135");
    CHECK(t.rows[0].line == 4);
    CHECK(t.rows[2].seed == "3");
    CHECK(t.rows[1].sets == std::vector<std::pair<std::string, std::string>>{{"cavity.rate_over_CL", "5.0"}});
    CHECK(fs::path(t.rows[0].scene) == fs::absolute(book_scene()).lexically_normal());
    // the seed goes to the seed key of the scene's experiment
    const auto a = sweep_row_arguments(t.rows[2], options(d / "out"));
    CHECK(std::find(a.begin(), a.end(), "cavity.seed=3") != a.end());
    CHECK(std::find(a.begin(), a.end(), "--quick") != a.end());
}

TEST_CASE("lattice: sweep table: malformed tables are refused with file and line", "[lattice][sweep]") {
    const fs::path d = fresh_dir("bad_table");
    CHECK_THROWS_AS(read_sweep_table(write_table(d, "seed,description\n1\n"), book_scene()), ConfigError);  // ragged
    CHECK_THROWS_AS(read_sweep_table(write_table(d, "seed,seed\n1,2\n"), book_scene()), ConfigError);      // duplicate
    CHECK_THROWS_AS(read_sweep_table(write_table(d, "seed,\"open\n1,2\n"), book_scene()), ConfigError);    // quote
    try {  // no scene column and no base scene
        read_sweep_table(write_table(d, "seed\n1\n"));
        FAIL("expected a ConfigError");
    } catch (const ConfigError& e) {
        CHECK(e.line() == 2);
        CHECK(std::string(e.what()).find("scene") != std::string::npos);
    }
}

TEST_CASE("lattice: sweep: a bad row fails alone, a restart skips finished rows, collect gathers", "[lattice][sweep]") {
    REQUIRE(fs::exists(exe()));
    const fs::path d = fresh_dir("run");
    const auto t = read_sweep_table(write_table(d, kTable), book_scene());
    const fs::path out = d / "out";
    const auto rep = run_sweep(t, options(out));
    REQUIRE(rep.rows.size() == 3);
    CHECK(rep.ran == 2);
    CHECK(rep.failed == 1);
    CHECK(rep.rows[0].status == "done");
    CHECK(rep.rows[2].status == "done");
    REQUIRE(rep.rows[1].status == "failed");
    CHECK(rep.rows[1].exit_code == static_cast<int>(ExitCode::config));
    CHECK(rep.rows[1].message.find("rate_over_CL") != std::string::npos);
    CHECK(fs::exists(out / "row_0000" / "done.json"));
    CHECK(fs::exists(out / "row_0000" / "traction_mean.csv"));
    CHECK(fs::exists(out / "row_0001" / "failed.json"));
    CHECK_FALSE(fs::exists(out / "row_0001" / "done.json"));
    const std::string marker0 = slurp(out / "row_0000" / "done.json");

    // restart: the finished rows are not run again (their marker is untouched), the
    // failed row is tried again and fails again
    const auto again = run_sweep(t, options(out));
    CHECK(again.skipped == 2);
    CHECK(again.ran == 0);
    CHECK(again.failed == 1);
    CHECK(again.rows[0].status == "skipped");
    CHECK(slurp(out / "row_0000" / "done.json") == marker0);

    // collect
    const fs::path s = collect_sweep(out);
    std::ifstream in(s);
    std::string header, line;
    std::getline(in, header);
    const auto cols = brittle::split_csv_line(header);
    CHECK(cols == summary_columns({"cavity.rate_over_CL"}));
    std::vector<std::vector<std::string>> rows;
    while (std::getline(in, line)) rows.push_back(brittle::split_csv_line(line));
    REQUIRE(rows.size() == 3);
    const auto at = [&](std::size_t r, const char* c) {
        return rows[r][static_cast<std::size_t>(std::find(cols.begin(), cols.end(), c) - cols.begin())];
    };
    CHECK(at(0, "status") == "done");
    CHECK(at(1, "status") == "failed");
    CHECK(at(2, "status") == "done");
    CHECK(at(0, "description") == "book rate, 0.135");
    CHECK(at(2, "cavity.rate_over_CL") == "0.08");
    // the quick cavity pushes the rim outwards: a compressive (positive) peak traction
    CHECK(std::stod(at(0, "peak_sigma_r_over_K0")) > 0.0);
    CHECK(std::stod(at(0, "particles")) > 0.0);
    CHECK(at(1, "peak_sigma_r_over_K0").empty());
    CHECK(at(1, "message").find("rate_over_CL") != std::string::npos);
}

TEST_CASE("lattice: sweep --row K runs only row K, an out-of-range K is refused", "[lattice][sweep]") {
    REQUIRE(fs::exists(exe()));
    const fs::path d = fresh_dir("row");
    const auto t = read_sweep_table(write_table(d, kTable), book_scene());
    const fs::path out = d / "out";
    auto o = options(out);
    o.row = 2;
    const auto rep = run_sweep(t, o);
    REQUIRE(rep.rows.size() == 1);
    CHECK(rep.rows[0].index == 2);
    CHECK(rep.rows[0].status == "done");
    CHECK(fs::exists(out / "row_0002" / "done.json"));
    CHECK_FALSE(fs::exists(out / "row_0000"));
    CHECK_FALSE(fs::exists(out / "row_0001"));
    // the other rows show as pending in the summary
    collect_sweep(out);
    const std::string s = slurp(out / "summary.csv");
    CHECK(s.find("\n0,pending") != std::string::npos);
    o.row = 3;
    CHECK_THROWS_AS(run_sweep(t, o), ConfigError);
}

// A row that an earlier sweep stopped (SIGTERM → checkpoint, exit 130, no marker) is
// continued with `run --resume` by the next sweep, not rerun from the start, and its
// outputs equal those of the same row run without interruption (checkpoint guarantee,
// docs/scenes/lattice_checkpoint.md); the done marker keeps the row's own arguments, so a
// third sweep skips it.
TEST_CASE("lattice: sweep: a row stopped by an earlier sweep resumes from its checkpoint", "[lattice][sweep]") {
    const fs::path d = fresh_dir("resume");
    const auto table = read_sweep_table(write_table(d, "cavity.rate_over_CL,seed,realizations,description\n0.135,1,1,book rate\n"),
                                        book_scene());
    // the reference: the same row, uninterrupted
    const fs::path ref = d / "reference";
    SweepOptions ro = options(ref);
    REQUIRE(run_sweep(table, ro).ran == 1);
    // an interrupted row: its own command line, stopped by the test hook at step 900
    const fs::path out = d / "sweep";
    SweepOptions o = options(out);
    const fs::path row0 = fs::absolute(out) / "row_0000";
    fs::create_directories(row0);
    // (quoted with fmt: GCC 12 warns -Wrestrict falsely on "'" + std::string)
    std::string cmd = fmt::format("'{}'", exe().string());
    for (const auto& a : sweep_row_arguments(table.rows[0], o)) cmd += fmt::format(" '{}'", a);
    cmd += fmt::format(" --checkpoint-every-steps 300 --test-sigterm-at-step 900 > '{}' 2>&1", (row0 / "first.txt").string());
    const int rc = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(rc));
    REQUIRE(WEXITSTATUS(rc) == static_cast<int>(ExitCode::interrupted));
    REQUIRE(sweep_resume_arguments(row0, o).has_value());
    // the sweep continues it
    const SweepReport rep = run_sweep(table, o);
    REQUIRE(rep.ran == 1);
    REQUIRE(rep.failed == 0);
    const auto done = nlohmann::json::parse(slurp(row0 / "done.json"));
    CHECK(done.at("args") == nlohmann::json(sweep_row_arguments(table.rows[0], o)));
    const auto run = nlohmann::json::parse(slurp(row0 / "run.json"));
    CHECK(run.dump().find("\"resumed\":true") != std::string::npos);
    for (const char* f : {"traction.csv", "regions.csv", "fronts.csv"})
        CHECK(slurp(row0 / f) == slurp(fs::absolute(ref) / "row_0000" / f));
    // finished: nothing left to resume, and a third sweep skips the row
    CHECK_FALSE(sweep_resume_arguments(row0, o).has_value());
    CHECK(run_sweep(table, o).skipped == 1);
}
