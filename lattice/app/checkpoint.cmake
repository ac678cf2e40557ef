# The cavity `run` path with checkpoints and --resume: docs/scenes/lattice_checkpoint.md.
target_sources(brittle-lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR}/checkpoint/CavityRun.cpp)
target_include_directories(brittle-lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR})
