// Scene keys of the cavity experiment (documented in docs/scenes/lattice.md).
#include "brittle/common/Scene.hpp"
#include "brittle/lattice/Cavity.hpp"
#include "brittle/lattice/SceneKeys.hpp"

namespace brittle::lattice {

CavityConfig read_cavity_config(Scene& s) {
    CavityConfig c;  // the book's cavity specimen of §3.4 (101 × 117) and its defaults
    schema::read(s, c);  // the keys: SceneKeys.cpp
    c.validate(&s);
    return c;
}

}  // namespace brittle::lattice
