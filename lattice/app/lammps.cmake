# brittle-lattice export-lammps: the subcommand main.cpp registers.
target_sources(brittle-lattice PRIVATE ${CMAKE_CURRENT_LIST_DIR}/export_lammps.cpp)
