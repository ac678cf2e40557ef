// The key tables of the lattice experiments (SceneKeys.hpp), in the experiments library: they
// start from the experiments' default configurations (concrete_lattice_defaults(), …), which
// live here, not in the engine core.
#include "brittle/common/Error.hpp"
#include "brittle/lattice/SceneKeys.hpp"

namespace brittle::lattice {

std::vector<std::string> keyed_experiments() {
    return {"cavity", "tension", "biaxial", "concrete_impact", "elastic_transition"};
}

std::string key_table(const std::string& experiment) {
    if (experiment == "cavity") return schema::markdown(CavityConfig{});
    if (experiment == "tension") return schema::markdown(tension_scene_defaults());
    if (experiment == "biaxial") return schema::markdown(BiaxialConfig{});
    if (experiment == "concrete_impact") return schema::markdown(ConcreteImpactConfig{});
    if (experiment == "elastic_transition") return schema::markdown(ElasticTransitionConfig{});
    throw Error("lattice: no key table for experiment '" + experiment + "'");
}

}  // namespace brittle::lattice
