# brittle::common — errors, scene files, writers, progress, random streams, units.
# Depends on nothing of ours.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE BRITTLE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT BRITTLE_GIT_REVISION)
  set(BRITTLE_GIT_REVISION "unknown")
endif()
configure_file(src/BuildInfo.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/BuildInfo.cpp @ONLY)

brittle_add_module(common
  SOURCES src/Error.cpp src/Scene.cpp src/Writers.cpp src/CsvRead.cpp src/Progress.cpp src/Random.cpp src/Signals.cpp src/Sweep.cpp
          src/Cli.cpp src/SweepCli.cpp src/Schema.cpp ${CMAKE_CURRENT_BINARY_DIR}/BuildInfo.cpp
  PUBLIC_LIBS nlohmann_json::nlohmann_json fmt::fmt
  PRIVATE_LIBS toml11::toml11 Random123::Random123 CLI11::CLI11)
