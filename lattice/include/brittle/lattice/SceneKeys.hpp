#pragma once
/// \file SceneKeys.hpp
/// The scene keys of the lattice experiments, each declared once (brittle/common/Schema.hpp):
/// one `describe` per configuration struct serves the scene reader (defaults: the values
/// the struct holds), the resolved scene, the docs key tables (`brittle-lattice keys`)
/// and the configuration hash of checkpoints.  An experiment with other defaults starts
/// from another instance (`tension_scene_defaults()`, `concrete_lattice_defaults()`).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "brittle/common/Schema.hpp"
#include "brittle/lattice/Biaxial.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/Engine.hpp"
#include "brittle/lattice/Tension.hpp"
#include "brittle/lattice/experiments/ConcreteImpact.hpp"
#include "brittle/lattice/experiments/ElasticTransition.hpp"

namespace brittle::lattice {

inline constexpr auto kCompressionChoices =
    schema::choices<CompressionKind>({{"born_mayer", CompressionKind::born_mayer}, {"hooke", CompressionKind::hooke}});
inline constexpr auto kDisorderChoices = schema::choices<DisorderModel>({{"node_normal", DisorderModel::node_normal},
                                                                         {"node_disk", DisorderModel::node_disk},
                                                                         {"node_normal_wide", DisorderModel::node_normal_wide}});
inline constexpr auto kBoundaryChoices = schema::choices<BoundaryMode>(
    {{"stop_at_wave", BoundaryMode::stop_at_wave}, {"enlarge", BoundaryMode::enlarge}, {"absorbing", BoundaryMode::absorbing}});
inline constexpr auto kRimChoices = schema::choices<RimLaw>({{"kinematic", RimLaw::kinematic}, {"wall", RimLaw::wall}});
inline constexpr auto kTensionSetupChoices =
    schema::choices<TensionSetup>({{"homogeneous", TensionSetup::homogeneous}, {"natural", TensionSetup::natural}});
inline constexpr auto kTensionMethodChoices =
    schema::choices<TensionMethod>({{"dynamic", TensionMethod::dynamic}, {"quasi_static", TensionMethod::quasi_static}});
inline constexpr auto kPressureChoices =
    schema::choices<PressureMeasure>({{"plane_strain", PressureMeasure::plane_strain}, {"two_d", PressureMeasure::two_d}});

/// [lattice] keys every lattice experiment shares (not lattice.periodic_x: only the
/// experiments that support it declare it).
void describe(schema::Visitor& v, LatticeParams& p);
/// The integrator guards (and integrator.scheme, which has one value).
void describe(schema::Visitor& v, Guards& g);
void describe(schema::Visitor& v, CavityConfig& c);
void describe(schema::Visitor& v, TensionConfig& c);
void describe(schema::Visitor& v, BiaxialConfig& c);
void describe(schema::Visitor& v, ConcreteImpactConfig& c);
void describe(schema::Visitor& v, ElasticTransitionConfig& c);

/// The tension test's scene defaults: the book specimen 85 × 243 (§3.3.1) and 100 curve
/// rows per ε_cr.
TensionConfig tension_scene_defaults();

/// The configuration hash (schema::kHashVersion) of one experiment's configuration:
/// the experiment's name, then every hashed key.
template <class T>
std::uint64_t experiment_config_hash(std::string_view experiment, T c) {
    schema::Hasher h;
    h.add("experiment", experiment);
    describe(h, c);
    return h.value();
}

/// The Markdown key tables of the lattice experiments ("cavity", "tension", "biaxial",
/// "concrete_impact", "elastic_transition"), as docs/scenes/*.md show them (defined in
/// brittle::lattice_experiments, which holds the experiments' default configurations).
std::vector<std::string> keyed_experiments();
/// The key table of one of keyed_experiments() (Error for another name).
std::string key_table(const std::string& experiment);

}  // namespace brittle::lattice
