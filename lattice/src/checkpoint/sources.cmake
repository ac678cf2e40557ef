# Checkpoints of lattice runs: docs/scenes/lattice_checkpoint.md.
target_sources(brittle_lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR}/Checkpoint.cpp)
# ... and of the step-loop runs (LJ Taylor, planar impact)
target_sources(brittle_lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR}/StepLoop.cpp)
