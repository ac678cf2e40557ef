#pragma once
/// \file Experiments.hpp
/// The tests of the monograph on the lattice engine (§3.1 Taylor test, §3.2 planar impact,
/// §3.2 "concrete" plate impact, Appendix D elastic transition), each one scene
/// experiment of `brittle-lattice run`.  Scene keys: docs/scenes/md_experiments.md;
/// equations: docs/equations/md_experiments.md.
#include <string>
#include <vector>

#include "brittle/lattice/Tension.hpp"

namespace brittle {
class Scene;
}

namespace brittle::lattice {

/// Values of the top-level `experiment` key handled here.
std::vector<std::string> experiment_names();
/// Whether `name` is one of experiment_names().
bool is_experiment(const std::string& name);
/// A runner: reads the scene, runs it, writes its outputs into o.out; returns the exit code.
/// Every one of them, given o.checkpoint_for, writes checkpoints and resumes (see
/// docs/scenes/lattice_checkpoint.md); a stopped run writes no outputs and returns 130.
using SceneRunner = int (*)(Scene&, const SceneRunOptions&);
/// The runner of experiment `name` (Error when it is none of experiment_names()).
SceneRunner experiment_runner(const std::string& name);
/// experiment_runner(name)(scene, o).
int run_experiment_scene(const std::string& name, Scene& scene, const SceneRunOptions& o);
/// The concrete plate impact and the Appendix D transition (what run_experiment_scene calls).
int run_concrete_impact_scene(Scene& scene, const SceneRunOptions& o);
int run_elastic_transition_scene(Scene& scene, const SceneRunOptions& o);

}  // namespace brittle::lattice
