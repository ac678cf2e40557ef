# Every shipped scene runs at a small size (lattice scenes with --quick), and rerunning the
# scene.resolved.toml it wrote reproduces its CSVs: the record is what ran.  Under the
# sanitizers each scene is run once (the rerun checks the record, which a Release build does).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
file(GLOB brittle_shipped_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
set(rerun_flag "")
set(prefix scenes.run_and_rerun_resolved)
if(BRITTLE_SANITIZE)
  set(rerun_flag --no-rerun)
  set(prefix scenes.run)
endif()
foreach(scene ${brittle_shipped_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  set(name ${prefix}.${stem})
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.py
                   ${CMAKE_BINARY_DIR}/bin ${scene} ${CMAKE_CURRENT_BINARY_DIR}/${stem} ${rerun_flag})
  set_tests_properties(${name} PROPERTIES LABELS "scenes")
endforeach()
