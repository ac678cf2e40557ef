# Checkpoints of lattice runs: the library API and the brittle-lattice binary
# (SIGTERM + --resume), so the binary is built first.
brittle_add_test(lattice_checkpoint_tests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/checkpoint/test_checkpoint.cpp
  LIBS brittle::lattice nlohmann_json::nlohmann_json
  LABELS lattice)
add_dependencies(lattice_checkpoint_tests brittle-lattice)
# ... and of the book's experiments on the Engine's state (concrete impact, Appendix D, the LJ Taylor and plate runs)
brittle_add_test(lattice_checkpoint_experiment_tests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/checkpoint/test_checkpoint_experiments.cpp
          ${CMAKE_CURRENT_LIST_DIR}/checkpoint/test_checkpoint_md.cpp
  LIBS brittle::lattice_experiments nlohmann_json::nlohmann_json
  LABELS lattice)
add_dependencies(lattice_checkpoint_experiment_tests brittle-lattice)
# Tables of observer rows (run/Series.hpp) and the shipped tables' headers and layouts.
brittle_add_test(lattice_series_tests
  SOURCES ${CMAKE_CURRENT_LIST_DIR}/checkpoint/test_series.cpp
  LIBS brittle::lattice
  LABELS lattice)
