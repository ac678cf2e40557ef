#pragma once
/// \file CavityRun.hpp
/// `brittle-lattice run` for the cavity experiment (§3.4): outputs, ensembles,
/// checkpoints and `--resume DIR` (docs/scenes/lattice_checkpoint.md).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Tension.hpp"

namespace brittle::lattice {

/// The checkpoint options of `brittle-lattice run`.
struct CheckpointOptions {
    std::filesystem::path resume;          ///< --resume DIR (empty: a fresh run)
    std::int64_t every_steps = 0;          ///< --checkpoint-every-steps N (0: off)
    double every_seconds = 600.0;          ///< --checkpoint-every-seconds T (0: off)
    double max_walltime_s = 0.0;           ///< --max-walltime T: checkpoint and stop after T s (0: none)
    bool keep = false;                     ///< --keep-checkpoints: keep DIR/checkpoint after a finished run
    std::int64_t test_sigterm_at_step = -1;  ///< raise SIGTERM after this step of realization 0 (tests)
};

/// The options of one `run` call for the cavity experiment.
struct CavityRunOptions {
    std::filesystem::path out;
    int realizations = 1;
    bool realizations_given = false;       ///< on the command line (checked against the run on --resume)
    int threads = 1;
    bool quick = false;
    bool quick_given = false;
    CheckpointOptions checkpoint;
    /// The progress line on stderr (RunProgress; --no-progress: false; sweep rows pass that).
    bool progress = true;
};

/// With --resume DIR: the scene file to load (DIR/scene.resolved.toml); refuses SCENE
/// and --set (the interrupted run's scene is used).  Throws Error.
std::filesystem::path resume_scene_path(const std::filesystem::path& dir, const std::string& scene_arg,
                                        const std::vector<std::string>& sets);

/// Runs the cavity experiment of `scene` (already loaded, not yet read); returns the exit code.
int run_cavity_scene(Scene& scene, const CavityRunOptions& o);

/// Runs the tension or biaxial test of `scene` through `body` (run_tension_scene,
/// run_biaxial_scene) with checkpoints: per realization (tension, at the curve's sample
/// points), or of the finished locus points (biaxial).
int run_scene_checkpointed(Scene& scene, const CavityRunOptions& o, const std::string& experiment,
                           int (*body)(Scene&, const SceneRunOptions&));

}  // namespace brittle::lattice
