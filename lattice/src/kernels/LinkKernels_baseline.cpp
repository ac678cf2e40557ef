// The link force loops for the baseline path (compiler flags: lattice/CMakeLists.txt).
#define BRITTLE_KERNEL_PATH baseline
#include "LinkKernelBodies.hpp"
