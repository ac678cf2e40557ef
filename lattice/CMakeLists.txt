# brittle::lattice — particle dynamics of a disordered brittle lattice and the
# cylindrical cavity-expansion virtual experiment (§2.2, §3.4).
brittle_add_module(lattice
  SOURCES src/Geometry.cpp src/Engine.cpp src/Cavity.cpp src/Config.cpp src/Output.cpp
          src/QuasiStatic.cpp src/Tension.cpp src/TensionConfig.cpp src/TensionOutput.cpp src/Biaxial.cpp src/BiaxialConfig.cpp
          src/Sweep.cpp src/RunProgress.cpp src/SceneKeys.cpp
  PUBLIC_LIBS brittle::common
  PRIVATE_LIBS OpenMP::OpenMP_CXX fmt::fmt)
# Areas in their own folders add their sources to brittle_lattice (target_sources) in
# src/<area>/sources.cmake: md (issue 5 toolbox), experiments (issue 5 tests of the book), periodic (issue 5 lateral periodicity),
# checkpoint (issue 10), lammps (issue 10 export).  The app may add files in app/<area>.cmake.
foreach(area md experiments checkpoint lammps periodic)
  include(${CMAKE_CURRENT_SOURCE_DIR}/src/${area}/sources.cmake OPTIONAL)
endforeach()
brittle_add_executable(brittle-lattice SOURCES app/main.cpp LIBS brittle::lattice CLI11::CLI11 fmt::fmt)
foreach(area md experiments checkpoint lammps periodic)
  include(${CMAKE_CURRENT_SOURCE_DIR}/app/${area}.cmake OPTIONAL)
endforeach()
# The force loop is the hot spot: let the compiler use the build machine's vector
# units (AVX2/AVX-512 gathers, vector sqrt) and drop errno from sqrt.  Binaries are
# built where they run (scripts/build); switch off for a portable build.
option(BRITTLE_LATTICE_NATIVE "Compile brittle::lattice for the build machine's CPU (-march=native)" ON)
target_compile_options(brittle_lattice PRIVATE -fno-math-errno)
if(BRITTLE_LATTICE_NATIVE)
  target_compile_options(brittle_lattice PRIVATE -march=native -mprefer-vector-width=512)
endif()
