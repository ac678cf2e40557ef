# Every shipped scene runs at a small size (lattice scenes with --quick), and rerunning the
# scene.resolved.toml it wrote reproduces its CSVs: the record is what ran.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
file(GLOB brittle_shipped_scenes CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.toml)
foreach(scene ${brittle_shipped_scenes})
  get_filename_component(stem ${scene} NAME_WE)
  set(name scenes.run_and_rerun_resolved.${stem})
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_scene.py
                   ${CMAKE_BINARY_DIR}/bin ${scene} ${CMAKE_CURRENT_BINARY_DIR}/${stem})
  set_tests_properties(${name} PROPERTIES LABELS "scenes")
endforeach()
