#include <catch2/catch.hpp>

#include <cstdio>

#include "brittle/common/Progress.hpp"

namespace {
/// What a non-terminal Progress("x", total, unit, interval 0) printed while `use` ran on it
/// and when it was destroyed.
template <class Use> std::string printed(double total, const char* unit, Use use) {
    std::FILE* f = std::tmpfile();
    REQUIRE(f);
    {
        brittle::Progress p("x", total, unit, f, /*interval_s*/ 0.0);
        p.set_terminal(false);
        use(p);
    }
    std::rewind(f);
    char buf[512] = {0};
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    return std::string(buf, n);
}
}  // namespace

TEST_CASE("common.progress: line shows percent, rate, elapsed and ETA", "[common][progress]") {
    brittle::Progress p("cavity", 1000, "steps", nullptr);
    const std::string l = p.line(250, 10.0);
    CHECK_THAT(l, Catch::Contains("25.0%"));
    CHECK_THAT(l, Catch::Contains("25 steps/s"));
    CHECK_THAT(l, Catch::Contains("elapsed 10 s"));
    CHECK_THAT(l, Catch::Contains("ETA 30 s"));  // (1000-250)/25
}

TEST_CASE("common.progress: durations", "[common][progress]") {
    CHECK(brittle::format_duration(42) == "42 s");
    CHECK(brittle::format_duration(192) == "3 min 12 s");
    CHECK(brittle::format_duration(3900) == "1 h 05 min");
}

TEST_CASE("common.progress: a non-terminal prints at its interval only", "[common][progress]") {
    const std::string out = printed(10, "rows", [](brittle::Progress& p) {
        p.update(5);
        p.update(10);
    });
    CHECK_THAT(out, Catch::Contains("x:  50.0%"));
    CHECK_THAT(out, Catch::Contains("x: 100.0%"));
}

TEST_CASE("common.progress: work done before the session counts in the percent, not in the rate", "[common][progress]") {
    brittle::Progress p("resumed", 1000, "steps", nullptr);
    p.add_done_before(500);  // a resumed run at 50 %
    const std::string l = p.line(750, 10.0);
    CHECK_THAT(l, Catch::Contains("75.0%"));
    CHECK_THAT(l, Catch::Contains("25 steps/s"));  // (750-500)/10
    CHECK_THAT(l, Catch::Contains("ETA 10 s"));    // (1000-750)/25
    p.set_total(2000);
    CHECK_THAT(p.line(750, 10.0), Catch::Contains("37.5%"));
}

TEST_CASE("common.progress: a run that ends short of its total says it stopped, not done", "[common][progress]") {
    const std::string out = printed(10, "realizations", [](brittle::Progress& p) { p.update(4); });  // final line: 4 of 10
    CHECK_THAT(out, Catch::Contains("x: stopped at 40.0% (4 of 10 realizations)"));
    CHECK_THAT(out, !Catch::Contains("done"));
}
