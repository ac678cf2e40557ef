# brittle::warnings — the warning set our own code must build cleanly with.
add_library(brittle_warnings INTERFACE)
add_library(brittle::warnings ALIAS brittle_warnings)
target_compile_options(brittle_warnings INTERFACE -Wall -Wextra -Wpedantic)

# brittle::sanitize — AddressSanitizer + UBSan when BRITTLE_SANITIZE is on (preset "asan").
add_library(brittle_sanitize INTERFACE)
if(BRITTLE_SANITIZE)
  # -Wno-maybe-uninitialized: under the sanitizers GCC 12 reports it inside libstdc++'s
  # std::regex and std::function (false positives in system headers, seen in four of our
  # files); the Release build keeps the warning for our code.
  target_compile_options(brittle_sanitize INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                         -Wno-maybe-uninitialized)
  target_link_options(brittle_sanitize INTERFACE -fsanitize=address,undefined)
endif()

# brittle_add_module(NAME SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# A module library brittle_<name> with alias brittle::<name>, public headers in <name>/include.
function(brittle_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(brittle_${name} ${M_SOURCES})
  add_library(brittle::${name} ALIAS brittle_${name})
  target_include_directories(brittle_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_features(brittle_${name} PUBLIC cxx_std_20)
  target_link_libraries(brittle_${name} PUBLIC ${M_PUBLIC_LIBS} brittle_sanitize PRIVATE ${M_PRIVATE_LIBS} brittle::warnings)
endfunction()

# brittle_add_executable(NAME SOURCES ... LIBS ...) — a thin command-line front end.
function(brittle_add_executable name)
  cmake_parse_arguments(E "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${E_SOURCES})
  target_link_libraries(${name} PRIVATE ${E_LIBS} brittle::warnings brittle_sanitize)
endfunction()

# brittle_add_test(NAME SOURCES ... LIBS ... [LABELS ...]) — a Catch2 test executable,
# its TEST_CASEs discovered as separate ctest tests.  Tests find the build folder in
# $BRITTLE_BUILD (or the macro BRITTLE_BUILD_DIR) and the sources in BRITTLE_SOURCE_DIR.
function(brittle_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} brittle_test_main brittle::warnings brittle_sanitize)
  # catch_discover_tests forwards PROPERTIES as a flat list, so a list-valued
  # ENVIRONMENT would be split: pass one variable (BRITTLE_BUILD) through the
  # environment; the source folder is the compile definition BRITTLE_SOURCE_DIR
  # (and the build folder also BRITTLE_BUILD_DIR) of brittle_test_main.
  catch_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR}
                       PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "BRITTLE_BUILD=${CMAKE_BINARY_DIR}")
endfunction()
