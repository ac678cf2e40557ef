# Lateral periodicity of the lattice engine (§3.2 c; docs/equations/lattice_periodic.md).
brittle_add_test(lattice_periodic_tests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_periodic.cpp
  LIBS brittle::lattice_experiments
  LABELS lattice)
