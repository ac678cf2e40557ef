#pragma once
/// \file SceneIO.hpp
/// The scene of brittle-kromm (keys documented in docs/scenes/kromm.md): the medium,
/// the radii, the time grid and the solver, each key declared once.
#include <cstdint>
#include <string>
#include <vector>

#include "brittle/common/Scene.hpp"
#include "brittle/common/Schema.hpp"
#include "brittle/kromm/Kromm.hpp"

namespace brittle::kromm {

/// Scene names of the 2-D readings (medium.formulation) and of the solvers (solver.algorithm).
inline constexpr auto kFormulationChoices = schema::choices<Formulation>(
    {{"plane_strain", Formulation::plane_strain}, {"plane_stress", Formulation::plane_stress}});
inline constexpr auto kAlgorithmChoices = schema::choices<Algorithm>(
    {{"auto", Algorithm::automatic}, {"direct", Algorithm::direct}, {"fast", Algorithm::fast}});

/// Every key of a brittle-kromm scene.  The defaults are the book's figures B.1-B.2
/// (plane strain, ν = 1/4, r/a = 1, 2.5, 4, t C_L/a ≤ 10) with the third-order rule.
struct KrommScene {
    Medium medium;
    std::vector<double> radii{1.0, 2.5, 4.0};
    SolveOptions solve = scene_solve_defaults();
    std::int64_t every = 1;  ///< output.every: write every n-th node (the last one always)

    static SolveOptions scene_solve_defaults() {
        SolveOptions o;
        o.scheme = "quadratic";
        return o;
    }
};
void describe(schema::Visitor& v, KrommScene& k);

/// Reads every key, calls scene.finish(), then the checks across keys (every radius
/// ≥ 1, t_end after every front arrival).  ConfigError (file, line, key) on a bad value.
KrommScene read_scene(Scene& scene);

/// The key table of docs/scenes/kromm.md (`brittle-kromm keys --markdown`).
std::string keys_markdown();

}  // namespace brittle::kromm
