#include "brittle/common/Progress.hpp"

#include <unistd.h>

#include <cmath>

#include <fmt/format.h>

namespace brittle {
namespace {
constexpr double kTerminalRedraw_s = 0.1;  // redraw a terminal line at most 10 times a second
constexpr double kDoneTolerance = 1e-9;    // done ≥ (1 − this) · total counts as the whole work (sums of fractions round)
}

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "?";
    if (s < 60) return fmt::format("{:.0f} s", s);
    if (s < 3600) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60.0));
    return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::floor(std::fmod(s, 3600.0) / 60));
}

Progress::Progress(std::string label, double total, std::string unit, std::FILE* out, double interval_s)
    : label_(std::move(label)), unit_(std::move(unit)), total_(total), out_(out), interval_s_(interval_s),
      terminal_(out != nullptr && ::isatty(::fileno(out))), start_(clock::now()), last_print_(start_) {}

Progress::~Progress() { finish(); }

std::string Progress::line(double done, double elapsed) const {
    const double frac = total_ > 0 ? done / total_ : 0.0;
    const double rate = elapsed > 0 ? (done - done_before_) / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : NAN;
    return fmt::format("{}: {:5.1f}% {:.3g} {}/s elapsed {} ETA {}", label_, 100.0 * frac, rate, unit_,
                       format_duration(elapsed), format_duration(eta));
}

void Progress::update(double done) {
    done_ = done;
    if (!out_ || finished_) return;
    const auto now = clock::now();
    const double since = std::chrono::duration<double>(now - last_print_).count();
    if (since < (terminal_ ? kTerminalRedraw_s : interval_s_)) return;
    last_print_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (terminal_) std::fprintf(out_, "\r\033[K%s", line(done, elapsed).c_str());
    else std::fprintf(out_, "%s\n", line(done, elapsed).c_str());
    std::fflush(out_);
}

void Progress::finish() {
    if (finished_ || !out_) return;
    finished_ = true;
    const double elapsed = std::chrono::duration<double>(clock::now() - start_).count();
    // Only runs that were long enough to have printed anything get a final line.
    if (elapsed < (terminal_ ? kTerminalRedraw_s : interval_s_)) {
        if (terminal_) std::fprintf(out_, "\r\033[K");
        return;
    }
    const char* clear = terminal_ ? "\r\033[K" : "";
    if (done_ < (1.0 - kDoneTolerance) * total_)  // stopped early (a signal, a checkpoint stop, an error): say so, not "done"
        std::fprintf(out_, "%s%s: stopped at %.1f%% (%.3g of %.3g %s) after %s\n", clear, label_.c_str(),
                     total_ > 0 ? 100.0 * done_ / total_ : 0.0, done_, total_, unit_.c_str(), format_duration(elapsed).c_str());
    else
        std::fprintf(out_, "%s%s: done, %.3g %s in %s (%.3g %s/s)\n", clear, label_.c_str(), done_, unit_.c_str(),
                     format_duration(elapsed).c_str(), elapsed > 0 ? (done_ - done_before_) / elapsed : 0.0, unit_.c_str());
    std::fflush(out_);
}

}  // namespace brittle
