# bench/lattice: particle-steps/s of the brittle cavity scene (timed harness; the
# LAMMPS side-by-side is scripts/bench-lattice-throughput).
brittle_add_executable(lattice_throughput SOURCES throughput.cpp LIBS brittle::lattice fmt::fmt)
# One core's memory bandwidth (STREAM triad): the roofline of the lattice kernel.
brittle_add_executable(stream_triad SOURCES stream_triad.cpp LIBS fmt::fmt)
# Areas add their own test/bench targets in <area>.cmake beside this file.
foreach(area md experiments checkpoint lammps)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
