# The hand-off to LAMMPS: docs/scenes/lattice_lammps.md.
target_sources(brittle_lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR}/LammpsExport.cpp)
