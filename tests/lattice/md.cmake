# md: tests of the molecular-dynamics toolbox.
brittle_add_test(lattice_md_tests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/md/test_potentials.cpp ${CMAKE_CURRENT_LIST_DIR}/md/test_neighbours.cpp
          ${CMAKE_CURRENT_LIST_DIR}/md/test_integrators.cpp ${CMAKE_CURRENT_LIST_DIR}/md/test_thermo.cpp
          ${CMAKE_CURRENT_LIST_DIR}/md/test_cell.cpp ${CMAKE_CURRENT_LIST_DIR}/md/test_config_stress.cpp
          ${CMAKE_CURRENT_LIST_DIR}/md/test_integrator_history.cpp
  LIBS brittle::md
  LABELS lattice)
