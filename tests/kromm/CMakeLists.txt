brittle_add_test(test_kromm
  SOURCES test_kernel.cpp test_exact.cpp test_reference.cpp test_schemes.cpp test_solver.cpp test_scene_keys.cpp
  LIBS brittle::kromm brittle::common
  LABELS "unit;kromm")

# The command line: output files, and one clear error (exit 2) for each bad value;
# an inconsistent scheme without solver.allow_inconsistent is a validity error (exit 4).
if(TARGET brittle-kromm)
  add_test(NAME kromm.cli.book_scene
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_cli.sh $<TARGET_FILE:brittle-kromm>
                   ${PROJECT_SOURCE_DIR}/scenes/kromm_book.toml ${CMAKE_CURRENT_BINARY_DIR}/cli_out)
  set_tests_properties(kromm.cli.book_scene PROPERTIES LABELS "cli;kromm")
  set(_expect ${PROJECT_SOURCE_DIR}/tests/common/expect_exit.sh)
  foreach(case nu radius step scheme t_end)
    add_test(NAME kromm.cli.bad_${case}
             COMMAND bash ${_expect} 2 ${CMAKE_CURRENT_SOURCE_DIR}/bad/${case}.toml $<TARGET_FILE:brittle-kromm>
                     ${CMAKE_CURRENT_SOURCE_DIR}/bad/${case}.toml --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
    set_tests_properties(kromm.cli.bad_${case} PROPERTIES LABELS "cli;kromm")
  endforeach()
  add_test(NAME kromm.cli.naive_refused
           COMMAND bash ${_expect} 4 brittle-kromm $<TARGET_FILE:brittle-kromm>
                   ${CMAKE_CURRENT_SOURCE_DIR}/bad/naive.toml --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
  set_tests_properties(kromm.cli.naive_refused PROPERTIES LABELS "cli;kromm")
endif()
