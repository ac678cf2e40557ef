# md: LJ throughput of the MD mode (the LAMMPS side-by-side is bench/md_throughput).
brittle_add_executable(md_throughput SOURCES ${CMAKE_CURRENT_LIST_DIR}/md_throughput.cpp LIBS brittle::md fmt::fmt)
# md: work-precision of the integrators (scripts/results-md-integrators).
brittle_add_executable(md_integrators SOURCES ${CMAKE_CURRENT_LIST_DIR}/md_integrators.cpp LIBS brittle::md fmt::fmt)
