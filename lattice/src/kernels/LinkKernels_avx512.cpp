// The link force loops for the avx512 path (compiler flags: lattice/CMakeLists.txt).
#define BRITTLE_KERNEL_PATH avx512
#include "LinkKernelBodies.hpp"
