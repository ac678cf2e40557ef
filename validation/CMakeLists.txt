# brittle::validation — the harness that cross-checks the modules.  It links
# each physics module only when that module's target exists, and compiles the code of a
# case that needs a module only then (BRITTLE_VALIDATION_HAVE_<MODULE>), so the tree
# builds whatever is present; a case without its module reports "not available".
brittle_add_module(validation
  SOURCES src/Case.cpp src/Metrics.cpp src/Registry.cpp src/Report.cpp src/Answers.cpp
          cases/lattice_kromm_elastic.cpp cases/lattice_peak.cpp cases/saturation.cpp
          cases/resistance_curve.cpp cases/penetration.cpp cases/work_precision.cpp cases/Shared.cpp
  PUBLIC_LIBS brittle::common nlohmann_json::nlohmann_json
  PRIVATE_LIBS Eigen3::Eigen fmt::fmt)
foreach(module lattice continuum kromm penetration)
  string(TOUPPER ${module} MODULE)
  if(TARGET brittle::${module})
    target_link_libraries(brittle_validation PRIVATE brittle::${module})
    target_compile_definitions(brittle_validation PRIVATE BRITTLE_VALIDATION_HAVE_${MODULE}=1)
  else()
    target_compile_definitions(brittle_validation PRIVATE BRITTLE_VALIDATION_HAVE_${MODULE}=0)
  endif()
endforeach()

# Cases read docs/results/*.json of the source tree (our own measured parameters).
target_compile_definitions(brittle_validation PRIVATE BRITTLE_VALIDATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

brittle_add_executable(brittle-validate SOURCES app/validate.cpp LIBS brittle::validation CLI11::CLI11 fmt::fmt)
if(GNUPLOT_EXECUTABLE)
  target_compile_definitions(brittle-validate PRIVATE BRITTLE_GNUPLOT="${GNUPLOT_EXECUTABLE}")
endif()
