// md: SI conversion of the reduced MD units.
#include "brittle/lattice/md/Units.hpp"

#include <cmath>

namespace brittle::lattice::md {

double MdPreset::time_unit_s() const { return r0_m * std::sqrt(mass_kg / epsilon_J); }

}  // namespace brittle::lattice::md
