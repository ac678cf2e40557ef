// The link force loops for the avx2 path (compiler flags: lattice/CMakeLists.txt).
#define BRITTLE_KERNEL_PATH avx2
#include "LinkKernelBodies.hpp"
