# The tests of the monograph (§3.1, §3.2, Appendix D): experiments on the lattice engine.
target_sources(brittle_lattice PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Experiments.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ElasticTransition.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ConcreteImpact.cpp)
target_sources(brittle_lattice PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/MdTools.cpp
  ${CMAKE_CURRENT_LIST_DIR}/LjTests.cpp
  ${CMAKE_CURRENT_LIST_DIR}/Defects.cpp)
