# The analysis of the study scripts (studies/*.py: fits, statistics, page generation), one
# ctest per test module, standard-library unittest.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  foreach(t fits book png pages penetration_shots kromm geometry_depth throughput)
    add_test(NAME studies.${t} COMMAND ${Python3_EXECUTABLE} -m unittest -v test_${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(studies.${t} PROPERTIES LABELS "unit;studies" ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
