brittle_add_test(lattice_tests
  SOURCES test_laws.cpp test_engine.cpp test_cavity.cpp test_cavity_rim.cpp test_tension.cpp test_biaxial.cpp
          test_progress.cpp test_scene_keys.cpp test_step_loop.cpp
  LIBS brittle::lattice_experiments
  LABELS lattice)
# Sweeps: the rows run the brittle-lattice binary, so build it first.
brittle_add_test(lattice_sweep_tests
  SOURCES test_sweep.cpp
  LIBS brittle::lattice nlohmann_json::nlohmann_json fmt::fmt
  LABELS lattice)
add_dependencies(lattice_sweep_tests brittle-lattice)
# Areas add their own test/bench targets in <area>.cmake beside this file.
foreach(area md experiments checkpoint lammps periodic)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
# The instruction-set paths of the link force loops: each against the others, and their
# object files export nothing another path could pick up (check_kernel_symbols.py).
brittle_add_test(lattice_kernel_tests
  SOURCES test_kernels.cpp
  LIBS brittle::lattice
  LABELS lattice)
add_test(NAME lattice.kernel_symbols
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_kernel_symbols.py "$<TARGET_OBJECTS:brittle_lattice_kernels>"
  COMMAND_EXPAND_LISTS)
set_tests_properties(lattice.kernel_symbols PROPERTIES LABELS "lattice;unit")
