#include "brittle/lattice/RunProgress.hpp"

#include <algorithm>
#include <cmath>

namespace brittle::lattice {

void report_progress(const ProgressHook& hook, std::uint64_t realization, double done, double total) {
    if (!hook) return;
    hook(realization, total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 1.0);
}

RunProgress::RunProgress(std::string label, int realizations, std::FILE* out, double interval_s)
    : total_(std::max(1, realizations)), line_(std::move(label), total_, "realizations", out, interval_s) {}

void RunProgress::report(std::uint64_t realization, double f) {
    if (!(f >= 0.0)) return;  // NaN or negative: nothing to count
    f = std::min(f, 1.0);
    std::lock_guard<std::mutex> lock(m_);
    const auto [it, first] = fraction_.try_emplace(realization, 0.0);
    if (first) {
        line_.add_done_before(f);  // where it starts (a resumed position): not in the rate
        if (static_cast<double>(fraction_.size()) > total_) {
            total_ = static_cast<double>(fraction_.size());
            line_.set_total(total_);
        }
    }
    if (f <= it->second) return;  // monotone: a fraction never goes back
    sum_ += f - it->second;       // adding a positive amount: the sum never decreases either
    it->second = f;
    if (f >= 1.0) ++complete_;
    line_.update(std::min(sum_, total_));
    // every realization complete: end the line before the run prints its summary
    if (static_cast<double>(complete_) >= total_) line_.finish();
}

ProgressHook RunProgress::hook() {
    return [this](std::uint64_t r, double f) { report(r, f); };
}

double RunProgress::done() const {
    std::lock_guard<std::mutex> lock(m_);
    return sum_;
}

double RunProgress::total() const {
    std::lock_guard<std::mutex> lock(m_);
    return total_;
}

void RunProgress::finish() {
    std::lock_guard<std::mutex> lock(m_);
    line_.finish();
}

void RunProgress::set_terminal(bool is_terminal) {
    std::lock_guard<std::mutex> lock(m_);
    line_.set_terminal(is_terminal);
}

}  // namespace brittle::lattice
