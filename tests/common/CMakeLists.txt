brittle_add_test(test_common
  SOURCES test_scene.cpp test_csvread.cpp test_writers.cpp test_random.cpp test_progress.cpp test_errors.cpp
          test_sweep.cpp test_schema.cpp
  LIBS brittle::common OpenMP::OpenMP_CXX
  LABELS "unit;common")

# Every module executable: a bad scene gives one clear message and exit status 2
# (ExitCode::config).  Registered only for the executables that exist in this tree.
set(_bad ${CMAKE_CURRENT_SOURCE_DIR}/bad_scenes)
set(_expect ${CMAKE_CURRENT_SOURCE_DIR}/expect_exit.sh)
foreach(spec "brittle-kromm|" "brittle-cavity|" "brittle-penetrate|" "brittle-lattice|run" "brittle-validate|")
  string(REPLACE "|" ";" parts "${spec}")
  list(GET parts 0 exe)
  list(LENGTH parts n)
  set(sub "")
  if(n GREATER 1)
    list(GET parts 1 sub)
  endif()
  if(TARGET ${exe})
    foreach(case syntax unknown_key)
      add_test(NAME common.exit_code.${exe}.${case}
               COMMAND bash ${_expect} 2 "${_bad}/${case}.toml" $<TARGET_FILE:${exe}> ${sub} ${_bad}/${case}.toml
                       --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out_${exe})
      set_tests_properties(common.exit_code.${exe}.${case} PROPERTIES LABELS "cli;common")
    endforeach()
  endif()
endforeach()

# Numerical hostility (issue 10): a lattice run whose time step would go unstable ends in
# NumericalError (exit 3) naming the integrator, and leaves no CSV, no sidecar, no temp
# file — only the complete files written before the run starts: scene.resolved.toml and
# the checkpoint's run descriptor checkpoint/run.json (lattice checkpoints); in a sweep the
# same row fails alone (failed.json, exit 3) and the other rows run.
if(TARGET brittle-lattice)
  add_test(NAME common.hostile.lattice_dt_unstable
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_clean.sh 3 lattice.velocity_verlet
                   ${CMAKE_CURRENT_BINARY_DIR}/hostile_lattice scene.resolved.toml,checkpoint/run.json
                   $<TARGET_FILE:brittle-lattice> run ${_bad}/lattice_dt_unstable.toml --out ${CMAKE_CURRENT_BINARY_DIR}/hostile_lattice)
  add_test(NAME common.hostile.lattice_sweep_unstable_row
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_table_sweep.sh $<TARGET_FILE:brittle-lattice>
                   ${CMAKE_CURRENT_SOURCE_DIR}/sweep_data/lattice_dt.csv ${_bad}/lattice_dt_unstable.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/hostile_lattice_sweep 1 3 peak_sigma_r_over_K0)
  add_test(NAME common.hostile.lattice_energy_midrun
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expect_clean.sh 3 "energy error"
                   ${CMAKE_CURRENT_BINARY_DIR}/hostile_lattice_midrun scene.resolved.toml,checkpoint/run.json
                   $<TARGET_FILE:brittle-lattice> run ${_bad}/lattice_energy_midrun.toml --out ${CMAKE_CURRENT_BINARY_DIR}/hostile_lattice_midrun)
  set_tests_properties(common.hostile.lattice_dt_unstable common.hostile.lattice_sweep_unstable_row
                       common.hostile.lattice_energy_midrun PROPERTIES LABELS "cli;common")
endif()

# A choice table that misses an enumerator, or names one twice, does not compile;
# the complete table does (the control that shows the first two can pass).
set(_choices ${CMAKE_CURRENT_SOURCE_DIR}/schema_incomplete_choices.cpp)
set(_inc -I${PROJECT_SOURCE_DIR}/common/include)
add_test(NAME common.schema.incomplete_choice_table_is_rejected
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only ${_inc} ${_choices})
add_test(NAME common.schema.duplicate_choice_is_rejected
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -DDUPLICATE ${_inc} ${_choices})
add_test(NAME common.schema.complete_choice_table_compiles
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -DCOMPLETE ${_inc} ${_choices})
set_tests_properties(common.schema.incomplete_choice_table_is_rejected common.schema.duplicate_choice_is_rejected
                     PROPERTIES WILL_FAIL TRUE LABELS "unit;common")
set_tests_properties(common.schema.complete_choice_table_compiles PROPERTIES LABELS "unit;common")
