# Catch2 v2 tests: one executable per module in tests/<module>/, each TEST_CASE a ctest test.
add_library(brittle_test_main STATIC support/catch_main.cpp)
target_link_libraries(brittle_test_main PUBLIC Catch2::Catch2)
target_include_directories(brittle_test_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(brittle_test_main PUBLIC BRITTLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" BRITTLE_BUILD_DIR="${CMAKE_BINARY_DIR}")

add_subdirectory(fuzz)

foreach(module common lattice continuum kromm penetration validation)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# docs/equations.md and docs/scenes.md are assembled from the per-module parts.
add_test(NAME docs.assembled_up_to_date COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/gen-docs --check)
set_tests_properties(docs.assembled_up_to_date PROPERTIES LABELS "docs")
# ... and the key tables in docs/scenes/*.md are those of the declared keys (brittle-lattice keys).
if(TARGET brittle-lattice)
  set_tests_properties(docs.assembled_up_to_date PROPERTIES ENVIRONMENT "BRITTLE_LATTICE=$<TARGET_FILE:brittle-lattice>")
endif()
