#pragma once
/// \file RunProgress.hpp
/// Progress of one `brittle-lattice run` (docs/scenes/lattice.md, "Progress line"): each
/// run loop reports how far its realization is through a ProgressHook, where it polls
/// for a stop; RunProgress sums the realizations' fractions (they run on several
/// threads) into one brittle::Progress line on stderr, in units of realizations.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <mutex>
#include <string>
#include <unordered_map>

#include "brittle/common/Progress.hpp"

namespace brittle::lattice {

/// `fraction_done` ∈ [0, 1] of realization `realization`, from the thread that runs it.
/// The first call of a realization gives where it starts (0, a resumed run's position,
/// or 1 when it finished in an earlier session); the last, 1 when it completed.
using ProgressHook = std::function<void(std::uint64_t realization, double fraction_done)>;

/// Calls `hook` (when set) with done / total clamped to [0, 1]; total ≤ 0 counts as done.
void report_progress(const ProgressHook& hook, std::uint64_t realization, double done, double total);

/// The one progress reporter of a run: thread-safe, monotone (a realization's fraction
/// never goes back), cheap when nothing is printed (a lock and a clock read per call).
class RunProgress {
public:
    /// Seconds between plain lines when stderr is not a terminal (brittle::Progress).
    static constexpr double kIntervalS = 10.0;
    /// `realizations`: how many the run announces; a run that reports more (a biaxial
    /// scene's own `biaxial.realizations`) raises the total as they appear.
    RunProgress(std::string label, int realizations, std::FILE* out = stderr, double interval_s = kIntervalS);
    RunProgress(const RunProgress&) = delete;
    RunProgress& operator=(const RunProgress&) = delete;

    void report(std::uint64_t realization, double fraction_done);
    /// A hook that reports here (this object must outlive the run).
    ProgressHook hook();
    /// Sum of the realizations' fractions so far [realizations].
    double done() const;
    /// Realizations counted in the total (announced, or more if more reported).
    double total() const;
    /// Ends the line (called by itself once every realization is done, and by the destructor).
    void finish();
    /// Force terminal / non-terminal behaviour (tests).
    void set_terminal(bool is_terminal);

private:
    mutable std::mutex m_;
    std::unordered_map<std::uint64_t, double> fraction_;  ///< by realization
    double sum_ = 0.0, total_;
    std::size_t complete_ = 0;  ///< realizations at 1
    Progress line_;
};

}  // namespace brittle::lattice
