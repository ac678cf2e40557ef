#include <catch2/catch.hpp>

#include <cstdio>

#include "brittle/common/Progress.hpp"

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
    std::FILE* f = std::tmpfile();
    REQUIRE(f);
    {
        brittle::Progress p("x", 10, "rows", f, /*interval_s*/ 0.0);
        p.set_terminal(false);
        p.update(5);
        p.update(10);
    }
    std::rewind(f);
    char buf[512] = {0};
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    const std::string out(buf, n);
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
    std::FILE* f = std::tmpfile();
    REQUIRE(f);
    {
        brittle::Progress p("x", 10, "realizations", f, /*interval_s*/ 0.0);
        p.set_terminal(false);
        p.update(4);
    }  // the destructor's final line: 4 of 10
    std::rewind(f);
    char buf[512] = {0};
    const std::size_t n = std::fread(buf, 1, sizeof buf - 1, f);
    std::fclose(f);
    const std::string out(buf, n);
    CHECK_THAT(out, Catch::Contains("x: stopped at 40.0% (4 of 10 realizations)"));
    CHECK_THAT(out, !Catch::Contains("done"));
}
