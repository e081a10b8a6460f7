# The module graph (cmake/modules.cmake, docs/architecture.md): the includes of src/
# against the modules' DEPENDS and the documented table, and a wrong include failing to
# compile with a module's include root while a right one compiles.
add_test(NAME modules.graph
  COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-module-graph ${DEMOPLAN_MODULE_GRAPH}
          ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/docs/architecture.md)
set(_dp_demo_root -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include
    -I${DEMOPLAN_MODULE_ROOTS}/demo)
add_test(NAME modules.wrong_include
  COMMAND ${CMAKE_CXX_COMPILER} ${_dp_demo_root} ${CMAKE_CURRENT_SOURCE_DIR}/wrong_include.cpp)
set_tests_properties(modules.wrong_include PROPERTIES
  PASS_REGULAR_EXPRESSION "geometry/mesh.hpp.*(No such file|not found)")
add_test(NAME modules.right_include
  COMMAND ${CMAKE_CXX_COMPILER} ${_dp_demo_root} ${CMAKE_CURRENT_SOURCE_DIR}/right_include.cpp)
