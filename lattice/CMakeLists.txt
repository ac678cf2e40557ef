# The lattice module is three libraries, each on top of the one before it:
#   brittle::lattice              the engine core: particle dynamics of a disordered brittle
#                                 lattice (Engine, link laws, contacts, guards, the Integrator and
#                                 ForceTerm interfaces), the cavity, tension and biaxial runs,
#                                 sweeps, checkpoints (src/checkpoint) and the LAMMPS export
#                                 (src/lammps) (§2.2, §3.4);
#   brittle::md                   the molecular-dynamics toolbox on that engine (src/md): pair
#                                 potentials, PairTerm and VerletList, Box, the integrators and the
#                                 Nosé–Hoover thermostat, units, variable cells, temperature,
#                                 stress, the [md] scene table and its checkpoint sections (§2.1);
#   brittle::lattice_experiments  the tests of the monograph (src/experiments: §3.1, §3.2,
#                                 Appendix D), on the core and, for the MD ones, on brittle::md.
# brittle-lattice links the last.  The core never includes md/ headers and needs nothing of
# the other two to link; of experiments/ it includes only the two lattice experiments' config
# structs (SceneKeys declares their keys; their key tables are in the experiments library).
brittle_add_module(lattice
  SOURCES src/Geometry.cpp src/Engine.cpp src/Cavity.cpp src/Config.cpp src/Output.cpp
          src/QuasiStatic.cpp src/Tension.cpp src/TensionConfig.cpp src/TensionOutput.cpp src/Biaxial.cpp src/BiaxialConfig.cpp
          src/Sweep.cpp src/RunProgress.cpp src/SceneKeys.cpp
          src/checkpoint/Checkpoint.cpp src/checkpoint/Series.cpp src/run/StepLoop.cpp src/run/SceneRun.cpp src/CavityScene.cpp
          src/lammps/LammpsExport.cpp
          src/EnergyGuard.cpp src/LinkForce.cpp src/ContactList.cpp
  PUBLIC_LIBS brittle::common
  PRIVATE_LIBS OpenMP::OpenMP_CXX fmt::fmt)
# The link force loops (src/kernels), compiled once per instruction-set path from one source;
# the engine picks the best path the CPU runs at run time, so a portable build (what a
# distribution ships) is as fast as a native one.  An object library of their own, so that a
# test can check their object files export nothing another path could pick up.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(BRITTLE_KERNEL_PATHS baseline avx2 avx512)
else()
  set(BRITTLE_KERNEL_PATHS baseline)
endif()
set(brittle_kernel_flags_baseline "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(brittle_kernel_flags_baseline -march=x86-64)
endif()
set(brittle_kernel_flags_avx2 -march=x86-64-v3)
set(brittle_kernel_flags_avx512 -march=x86-64-v4 -mprefer-vector-width=512)
add_library(brittle_lattice_kernels OBJECT src/kernels/LinkKernels.cpp)
foreach(path ${BRITTLE_KERNEL_PATHS})
  target_sources(brittle_lattice_kernels PRIVATE src/kernels/LinkKernels_${path}.cpp)
  set_source_files_properties(src/kernels/LinkKernels_${path}.cpp PROPERTIES COMPILE_OPTIONS "${brittle_kernel_flags_${path}}")
endforeach()
# The kernels' paths set their own instruction sets and keep GCC's generic tuning in every
# build (-march=native would add its ISA flags to every path; -mtune=native made the baseline
# path's force loop 1.5-1.9x slower on Zen 5 and the wide paths no faster), so a native and a
# portable build run the same kernel code.
target_compile_options(brittle_lattice_kernels PRIVATE -fno-math-errno -fno-trapping-math)
target_include_directories(brittle_lattice_kernels PRIVATE include src)
target_link_libraries(brittle_lattice_kernels PRIVATE brittle::common brittle::warnings brittle_sanitize)
target_compile_features(brittle_lattice_kernels PRIVATE cxx_std_20)
# the kernels use OpenMP only for its simd directives (no threads inside a kernel)
target_compile_options(brittle_lattice_kernels PRIVATE -fopenmp-simd)
set_target_properties(brittle_lattice_kernels PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_compile_definitions(brittle_lattice_kernels PRIVATE BRITTLE_KERNELS_X86)
  target_compile_definitions(brittle_lattice PRIVATE BRITTLE_KERNELS_X86)
endif()
target_sources(brittle_lattice PRIVATE $<TARGET_OBJECTS:brittle_lattice_kernels>)
brittle_add_module(md
  SOURCES src/md/PairTerm.cpp src/md/Integrators.cpp src/md/System.cpp src/md/Thermostat.cpp src/md/Temperature.cpp
          src/md/VariableCell.cpp src/md/Config.cpp src/md/Stress.cpp src/md/Units.cpp src/md/Checkpoint.cpp
  PUBLIC_LIBS brittle::lattice
  PRIVATE_LIBS OpenMP::OpenMP_CXX fmt::fmt GSL::gsl Boost::headers)
brittle_add_module(lattice_experiments
  SOURCES src/experiments/Experiments.cpp src/experiments/ElasticTransition.cpp src/experiments/ConcreteImpact.cpp
          src/experiments/MdTools.cpp src/experiments/MdExperiment.cpp src/experiments/TaylorImpact.cpp
          src/experiments/PlateImpact.cpp src/experiments/Defects.cpp src/experiments/ExperimentKeys.cpp
  PUBLIC_LIBS brittle::lattice brittle::md
  PRIVATE_LIBS OpenMP::OpenMP_CXX fmt::fmt Boost::headers)
brittle_add_executable(brittle-lattice SOURCES app/main.cpp LIBS brittle::lattice_experiments CLI11::CLI11 fmt::fmt)
# The app's subcommands in their own folders add their files in app/<area>.cmake.
foreach(area lammps)
  include(${CMAKE_CURRENT_SOURCE_DIR}/app/${area}.cmake)
endforeach()
# The force loops (links, contacts, the md pair term) are the hot spot: let the compiler use
# the build machine's vector units (AVX2/AVX-512 gathers, vector sqrt) and drop errno from
# sqrt.  -fno-trapping-math: nothing here reads the floating-point exception flags, so the
# vectorizer may evaluate both sides of a select (r < r0 ? compression : tension) and blend;
# without it only AVX-512's masked instructions vectorize such loops and AVX2 / SSE builds run
# them scalar.  It changes no result (IEEE arithmetic is the same; only the flags may differ).
# The three libraries share the flags, so that code moved between them computes the same bits.  Binaries are built where they run (scripts/build); switch off for a portable build.
option(BRITTLE_LATTICE_NATIVE "Compile the lattice libraries for the build machine's CPU (-march=native)" ON)
foreach(lib brittle_lattice brittle_md brittle_lattice_experiments)
  target_compile_options(${lib} PRIVATE -fno-math-errno -fno-trapping-math)
  if(BRITTLE_LATTICE_NATIVE)
    target_compile_options(${lib} PRIVATE -march=native -mprefer-vector-width=512)
  endif()
endforeach()
