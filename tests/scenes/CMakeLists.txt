# Every shipped scene runs at a small size (lattice scenes with --quick), and rerunning the
# scene.resolved.toml it wrote reproduces its CSVs: the record is what ran.  The MD scenes
# (Taylor, planar impact) are only run (no rerun) while --quick is not yet written into their
# resolved scene.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
file(GLOB brittle_shipped_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
set(brittle_norerun_scenes "^(taylor|plate_impact)_")
foreach(scene ${brittle_shipped_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  if(NOT stem MATCHES "${brittle_norerun_scenes}")
    set(name scenes.run_and_rerun_resolved.${stem})
    set(flag "")
  else()
    set(name scenes.run.${stem})
    set(flag --no-rerun)
  endif()
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.py
                   ${CMAKE_BINARY_DIR}/bin ${scene} ${CMAKE_CURRENT_BINARY_DIR}/${stem} ${flag})
  set_tests_properties(${name} PROPERTIES LABELS "scenes")
endforeach()
