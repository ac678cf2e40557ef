// Atomic writers: CSV, sidecar, and the crash case (a writer killed midway leaves
// the previous file intact).
#include <catch2/catch.hpp>

#include <csignal>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "TestFiles.hpp"
#include "brittle/common/Writers.hpp"

namespace fs = std::filesystem;

namespace {
// `<temp>/brittle_test_writers_<pid>/<name>`, with no file of that name in it: a pid
// is reused (a container's pids are small), so a file left by an earlier run must
// not look like one this run wrote.
fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("brittle_test_writers_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::remove_all(dir / name);
    return dir / name;
}
using brittle::testing::slurp;
}  // namespace

TEST_CASE("common.writers: CSV has one header row and round-trip numbers", "[common][writers]") {
    const auto file = scratch("t.csv");
    brittle::CsvWriter w(file, {"time", "sigma_r_over_K0", "model"});
    w.row({0.1, 1.0 / 3.0, std::string("bilinear")});
    w.row({std::int64_t{2}, -1e-300, std::string("a,b")});
    CHECK_THROWS(w.row({1.0}));  // wrong cell count
    CHECK_FALSE(fs::exists(file));  // nothing visible before commit
    w.commit();
    const std::string text = slurp(file);
    CHECK(text == "time,sigma_r_over_K0,model\n0.1,0.3333333333333333,bilinear\n2,-1e-300,\"a,b\"\n");
    CHECK(std::stod("0.3333333333333333") == 1.0 / 3.0);
}

TEST_CASE("common.writers: an abandoned writer leaves the old file", "[common][writers]") {
    const auto file = scratch("old.csv");
    brittle::write_file_atomic(file, "old content\n");
    {
        brittle::CsvWriter w(file, {"a"});
        w.row({1.0});
    }  // destroyed without commit (an exception unwinding, say)
    CHECK(slurp(file) == "old content\n");
}

TEST_CASE("common.writers: a writer killed midway leaves the old file intact", "[common][writers]") {
    const auto file = scratch("killed.csv");
    brittle::write_file_atomic(file, "old content\n");
    const pid_t pid = ::fork();
    REQUIRE(pid >= 0);
    if (pid == 0) {
        brittle::CsvWriter w(file, {"a", "b"});
        for (int i = 0; i < 100000; ++i) w.row({double(i), double(i)});
        w.row({1.0, 2.0});
        ::raise(SIGKILL);  // dies before commit(): no destructor, no flush
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    CHECK(WIFSIGNALED(status));
    CHECK(slurp(file) == "old content\n");
}

TEST_CASE("common.writers: a failing write reports and keeps the old file", "[common][writers]") {
    if (!fs::exists("/dev/full")) return;
    // /dev/full makes every write fail with ENOSPC: emulate through a writer whose
    // stream is in a failed state.
    const auto file = scratch("full.csv");
    brittle::write_file_atomic(file, "good\n");
    brittle::AtomicFile f(file);
    f.stream().setstate(std::ios::badbit);
    CHECK_THROWS_WITH(f.commit(), Catch::Contains("disk full"));
    CHECK(slurp(file) == "good\n");
}

TEST_CASE("common.writers: JSON sidecar carries provenance", "[common][writers]") {
    brittle::RunInfo info;
    info.program = "brittle-test";
    info.scene_name = "x.toml";
    info.scene_toml = "a = 1\n";
    info.seed = 42;
    info.realization = 3;
    info.extra["steps"] = 10;
    const auto j = brittle::sidecar_json(info);
    CHECK(j.at("seed") == 42);
    CHECK(j.at("realization") == 3);
    CHECK(j.at("steps") == 10);
    CHECK(j.at("version") == std::string(brittle::version()));
    CHECK_FALSE(j.at("git_revision").get<std::string>().empty());
    const auto file = scratch("run.json");
    brittle::write_sidecar(file, info);
    CHECK(nlohmann::json::parse(slurp(file)).at("scene") == "a = 1\n");
}
