#pragma once
/// \file Progress.hpp
/// A progress line on stderr for long runs: percent, rate, elapsed time and ETA
/// from the running average.  On a terminal it redraws one line (at most ~10
/// times a second); otherwise it prints a plain line every `interval_s` seconds.
#include <chrono>
#include <cstdio>
#include <string>

namespace brittle {

class Progress {
public:
    /// `total`: the amount of work (steps, rows, …) named by `unit`.
    Progress(std::string label, double total, std::string unit = "steps", std::FILE* out = stderr,
             double interval_s = 10.0);
    ~Progress();
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    /// Report that `done` units are complete.  Cheap when nothing is printed.
    void update(double done);
    /// Final line (rate over the whole run); called by the destructor if not before.
    void finish();
    /// Work done before this session (a resumed run's): counted in the percent, not in
    /// the rate and ETA.  Adds to what earlier calls gave.
    void add_done_before(double done) { done_before_ += done; }
    /// A new total (work discovered while running).
    void set_total(double total) { total_ = total; }
    /// Force terminal / non-terminal behaviour (tests).
    void set_terminal(bool is_terminal) { terminal_ = is_terminal; }
    /// The text a line would show at `done` after `elapsed_s` seconds (tests).
    std::string line(double done, double elapsed_s) const;

private:
    using clock = std::chrono::steady_clock;
    std::string label_, unit_;
    double total_;
    std::FILE* out_;
    double interval_s_;
    bool terminal_;
    bool finished_ = false;
    double done_ = 0.0;
    double done_before_ = 0.0;  ///< add_done_before: not in the rate
    clock::time_point start_, last_print_;
};

/// Human-readable duration: "42 s", "3 min 12 s", "1 h 05 min".
std::string format_duration(double seconds);

}  // namespace brittle
