# experiments: the tests of the monograph (§3.1, §3.2, Appendix D), small sizes.
brittle_add_test(lattice_experiments_tests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/experiments/test_elastic_transition.cpp
          ${CMAKE_CURRENT_LIST_DIR}/experiments/test_concrete.cpp
          ${CMAKE_CURRENT_LIST_DIR}/experiments/test_md_experiments.cpp
          ${CMAKE_CURRENT_LIST_DIR}/experiments/test_defects.cpp
          ${CMAKE_CURRENT_LIST_DIR}/experiments/test_burgers.cpp
  LIBS brittle::lattice_experiments
  LABELS lattice experiments)
