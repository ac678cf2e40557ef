# md: the molecular-dynamics toolbox on the lattice Engine.
target_sources(brittle_lattice PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/PairTerm.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Integrators.cpp
  ${CMAKE_CURRENT_LIST_DIR}/System.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Thermostat.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Temperature.cpp
  ${CMAKE_CURRENT_LIST_DIR}/VariableCell.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Config.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Stress.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Units.cpp)
target_link_libraries(brittle_lattice PRIVATE GSL::gsl Boost::headers)
