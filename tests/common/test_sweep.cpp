// The generic sweep machinery (common/Sweep.hpp) on its own: the rows are
// /bin/sh one-liners, so no module is needed.  Workers, a failed row that does not
// stop the others, done markers that make a restart skip a row, --row K, collect
// with a module's columns, and the checks for deterministic models.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>
#include <string>

#include "TestFiles.hpp"
#include "brittle/common/CsvRead.hpp"
#include "brittle/common/Error.hpp"
#include "brittle/common/Sweep.hpp"

namespace fs = std::filesystem;
using namespace brittle;

namespace {

fs::path fresh_dir(const std::string& name) { return brittle::testing::fresh_dir("brittle_common_sweep_", name); }

using brittle::testing::slurp;

// Column `value` is passed to the row's shell: "fail" makes it exit 3 with one line on
// stderr (as guarded_main does for a NumericalError); anything else writes value.txt.
const char* kTable =
    "value,description\n"
    "1,one\n"
    "fail,\"broken, on purpose\"\n"
    "3,three\n";

fs::path write_table(const fs::path& d) {
    std::ofstream(d / "table.csv") << kTable;
    std::ofstream(d / "base.toml") << "# a scene the rows name (never read by /bin/sh)\n";
    return d / "table.csv";
}

sweep::Options shell_options(const fs::path& out) {
    sweep::Options o;
    o.program = "test-sweep";
    o.out = out;
    o.executable = "/bin/sh";
    o.workers = 2;
    o.progress = false;
    o.arguments = [](const sweep::Row& r, const fs::path& rd) {
        const std::string v = r.sets.at(0).second;
        const std::string script = v == "fail" ? "echo 'prog: numerical error: solver failed (code 1) at row' >&2; exit 3"
                                               : "echo " + v + " > '" + (rd / "value.txt").string() + "'";
        return std::vector<std::string>{"-c", script};
    };
    return o;
}

sweep::Collector value_collector() {
    sweep::Collector c;
    c.columns = {"value_read"};
    c.summarize = [](const fs::path& rd, const std::string& status, const nlohmann::json&) {
        std::vector<std::vector<CsvCell>> lines;
        if (status == "done") lines.push_back({std::stod(slurp(rd / "value.txt"))});
        return lines;
    };
    return c;
}

}  // namespace

TEST_CASE("common.sweep: table columns, base scene, rows without a scene refused", "[common][sweep]") {
    const fs::path d = fresh_dir("table");
    const auto t = sweep::read_table(write_table(d), d / "base.toml");
    REQUIRE(t.rows.size() == 3);
    CHECK(t.scene_keys == std::vector<std::string>{"value"});
    CHECK(t.rows[1].description == "broken, on purpose");
    CHECK(t.rows[2].line == 4);
    CHECK(fs::path(t.rows[0].scene) == fs::absolute(d / "base.toml").lexically_normal());
    CHECK(sweep::row_dir("out", 7) == fs::path("out") / "row_0007");
    try {
        (void)sweep::read_table(d / "table.csv");
        FAIL("expected a ConfigError: no scene column, no base scene");
    } catch (const ConfigError& e) {
        CHECK(e.line() == 2);
        CHECK(e.key() == "scene");
    }
    CHECK_THROWS_AS(sweep::read_table(d / "missing.csv", d / "base.toml"), ConfigError);
}

TEST_CASE("common.sweep: seed and realizations refused for deterministic models, by line", "[common][sweep]") {
    const fs::path d = fresh_dir("seed");
    std::ofstream(d / "t.csv") << "x,seed,realizations\n1,,\n2,7,\n";
    const auto t = sweep::read_table(d / "t.csv", d / "base.toml");
    CHECK_NOTHROW(sweep::require_empty_column(t, sweep::kRealizations, "deterministic"));
    try {
        sweep::require_empty_column(t, sweep::kSeed, "deterministic");
        FAIL("expected a ConfigError for the seed cell of line 3");
    } catch (const ConfigError& e) {
        CHECK(e.line() == 3);
        CHECK(e.key() == "seed");
        CHECK(e.value() == "7");
    }
}

TEST_CASE("common.sweep: a failed row alone, restart skips done rows, collect gathers", "[common][sweep]") {
    const fs::path d = fresh_dir("run");
    const auto t = sweep::read_table(write_table(d), d / "base.toml");
    const fs::path out = d / "out";
    const auto rep = sweep::run(t, shell_options(out));
    REQUIRE(rep.rows.size() == 3);
    CHECK(rep.ran == 2);
    CHECK(rep.failed == 1);
    REQUIRE(rep.rows[1].status == "failed");
    CHECK(rep.rows[1].exit_code == 3);
    CHECK(rep.rows[1].message == "prog: numerical error: solver failed (code 1) at row");
    CHECK(fs::exists(out / "row_0000" / "done.json"));
    CHECK(fs::exists(out / "row_0001" / "failed.json"));
    CHECK_FALSE(fs::exists(out / "row_0001" / "done.json"));
    CHECK(fs::exists(out / "sweep.csv"));
    const auto marker = nlohmann::json::parse(slurp(out / "row_0000" / "done.json"));
    CHECK(marker["format"] == "test-sweep sweep row");
    CHECK(marker["version"] == sweep::kFormatVersion);
    CHECK(sweep::report_and_status("test-sweep", rep, out, false) == 1);
    CHECK(sweep::report_and_status("test-sweep", rep, out, true) == 130);

    // restart: a finished row is not run again (its output, removed here, stays absent)
    fs::remove(out / "row_0002" / "value.txt");
    const std::string marker0 = slurp(out / "row_0000" / "done.json");
    const auto again = sweep::run(t, shell_options(out));
    CHECK(again.skipped == 2);
    CHECK(again.ran == 0);
    CHECK(again.failed == 1);
    CHECK_FALSE(fs::exists(out / "row_0002" / "value.txt"));
    CHECK(slurp(out / "row_0000" / "done.json") == marker0);
    std::ofstream(out / "row_0002" / "value.txt") << "3\n";

    const fs::path s = sweep::collect(out, value_collector());
    const CsvTable c = read_csv(s);
    CHECK(c.header == sweep::summary_columns({"value"}, {"value_read"}));
    REQUIRE(c.rows.size() == 3);
    CHECK(c.text(0, c.column("status")) == "done");
    CHECK(c.number(2, c.column("value_read")) == 3.0);
    CHECK(c.text(1, c.column("status")) == "failed");
    CHECK(c.text(1, c.column("exit_code")) == "3");
    CHECK(c.text(1, c.column("value_read")).empty());
    CHECK(c.text(1, c.column("message")).find("numerical error") != std::string::npos);
    CHECK_THROWS_AS(sweep::collect(d, value_collector()), ConfigError);  // no sweep.csv there
}

TEST_CASE("common.sweep: --row K runs only row K; the others are pending", "[common][sweep]") {
    const fs::path d = fresh_dir("row");
    const auto t = sweep::read_table(write_table(d), d / "base.toml");
    const fs::path out = d / "out";
    auto o = shell_options(out);
    o.row = 2;
    const auto rep = sweep::run(t, o);
    REQUIRE(rep.rows.size() == 1);
    CHECK(rep.rows[0].index == 2);
    CHECK(rep.rows[0].status == "done");
    CHECK_FALSE(fs::exists(out / "row_0000"));
    const CsvTable c = read_csv(sweep::collect(out, value_collector()));
    CHECK(c.text(0, c.column("status")) == "pending");
    CHECK(c.text(0, c.column("exit_code")) == "-1");
    CHECK(c.text(2, c.column("status")) == "done");
    o.row = 3;
    CHECK_THROWS_AS(sweep::run(t, o), ConfigError);
}

TEST_CASE("common.sweep: a row whose command line cannot be made fails with its error", "[common][sweep]") {
    const fs::path d = fresh_dir("args");
    const auto t = sweep::read_table(write_table(d), d / "base.toml");
    auto o = shell_options(d / "out");
    o.arguments = [](const sweep::Row& r, const fs::path&) -> std::vector<std::string> {
        if (r.index == 0) throw ConfigError("row.toml", 3, "k", "v", "something else");
        return {"-c", "true"};
    };
    const auto rep = sweep::run(t, o);
    CHECK(rep.failed == 1);
    CHECK(rep.ran == 2);
    CHECK(rep.rows[0].exit_code == static_cast<int>(ExitCode::config));
    CHECK(rep.rows[0].message.find("row.toml:3") != std::string::npos);
}

TEST_CASE("common.sweep: a stop request: running rows get SIGTERM and no marker, the rest not run", "[common][sweep]") {
    const fs::path d = fresh_dir("stop");
    const auto t = sweep::read_table(write_table(d), d / "base.toml");
    auto o = shell_options(d / "out");
    o.workers = 1;
    // row 0 would run for a minute; the stop comes while it runs
    o.arguments = [](const sweep::Row&, const fs::path&) { return std::vector<std::string>{"-c", "exec sleep 60"}; };
    int polls = 0;
    o.stop_requested = [&polls] { return ++polls > 3; };
    const auto rep = sweep::run(t, o);
    REQUIRE(rep.rows.size() == 3);
    CHECK(rep.not_run == 3);
    CHECK(rep.ran == 0);
    CHECK(rep.failed == 0);
    CHECK(rep.rows[0].status == "not_run");
    CHECK_FALSE(fs::exists(d / "out" / "row_0000" / "done.json"));
    CHECK_FALSE(fs::exists(d / "out" / "row_0000" / "failed.json"));
    CHECK_FALSE(fs::exists(d / "out" / "row_0001"));  // never started
}
