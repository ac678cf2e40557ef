#pragma once
/// \file RunControl.hpp
/// What controls a run of a lattice or MD experiment from outside its physics: where the
/// outputs go, how many realizations on how many threads, the quick variant, checkpoints
/// and `--resume`, the stop request (SIGINT/SIGTERM), progress, and the test hooks.  One
/// value is given by `brittle-lattice run` (or a test) to the experiment, which hands it
/// to the run loop of each realization (docs/scenes/lattice_checkpoint.md).
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "brittle/lattice/Checkpoint.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/RunProgress.hpp"

namespace brittle::lattice {

/// The checkpoint options of `brittle-lattice run`.
struct CheckpointOptions {
    std::filesystem::path resume;            ///< --resume DIR (empty: a fresh run)
    std::int64_t every_steps = 0;            ///< --checkpoint-every-steps N (0: off)
    double every_seconds = 600.0;            ///< --checkpoint-every-seconds T (0: off)
    double max_walltime_s = 0.0;             ///< --max-walltime T: checkpoint and stop after T s (0: none)
    bool keep = false;                       ///< --keep-checkpoints: keep DIR/checkpoint after a finished run
    std::int64_t test_sigterm_at_step = -1;  ///< raise SIGTERM after this step of realization 0 (tests)
};

/// What an observer outside the run sees of a state (a snapshot, the final picture).
struct Frame {
    std::int64_t step;
    double time;
    const Engine& engine;
    double rim_radius;  ///< the cavity's rim radius (0 without a cavity)
};

struct RunControl {
    // ---- the run, as the command line gives it
    std::filesystem::path out;        ///< output folder (empty: the experiment writes nothing)
    int realizations = 1;
    bool realizations_given = false;  ///< on the command line (checked against the run on --resume)
    int threads = 1;
    bool quick = false;               ///< the experiment's quick variant (a few seconds)
    bool quick_given = false;
    CheckpointOptions checkpoint_options;  ///< the command line's (run_scene turns them into checkpoint_for)
    bool show_progress = true;        ///< a progress line on stderr (--no-progress: false; sweep rows)
    /// The link force loops' instruction-set path (Engine::set_kernel; benchmarks and tests
    /// name one; a run takes the best this CPU runs).
    KernelIsa kernel = KernelIsa::automatic;

    // ---- what each realization's loop polls and reports (set by the runner or by a test)
    std::function<bool()> stop_requested;  ///< SIGINT/SIGTERM (and the deadline): checkpoint, then stop
    ProgressHook progress;                 ///< fraction done of each realization
    /// The checkpoints of realization r; when empty, `checkpoint` serves every realization
    /// (a single run, a test).  A policy without dir: none.
    std::function<CheckpointPolicy(std::uint64_t)> checkpoint_for;
    CheckpointPolicy checkpoint;
    /// After each step of a loop, before its stop poll (tests: a signal at a chosen step).
    std::function<void(std::uint64_t realization, std::int64_t step)> after_step;
    /// The states of realization r the experiment shows (its snapshot schedule), and its final state.
    std::function<void(std::uint64_t realization, const Frame&)> on_snapshot, on_finish;
    /// A table realization r publishes (a field map at its instant, a series at the end): the
    /// runner writes it as NAME.csv.  Empty: the run computes what only its tables need not at all.
    std::function<void(std::uint64_t realization, const std::string& name, const CsvRows& rows)> on_table;

    /// The checkpoint policy of realization r.
    CheckpointPolicy checkpoint_policy(std::uint64_t r) const { return checkpoint_for ? checkpoint_for(r) : checkpoint; }
    /// Whether this is a resumed run (its policy asks to continue from a checkpoint).
    bool resuming() const { return checkpoint_policy(0).resume; }
};

}  // namespace brittle::lattice
