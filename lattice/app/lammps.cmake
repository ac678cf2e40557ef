# brittle-lattice export-lammps (issue 10): the subcommand main.cpp registers.
target_sources(brittle-lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR}/export_lammps.cpp)
