# The demoplan command-line tool: a client of the public C API only (it links the
# shared library, never the internals). Each command group lives in its own cmd_*.cpp.
# path_recheck.cpp, the independent re-check of `demoplan bench`, links FCL itself: it
# builds its own hierarchies and calls fcl::collide, none of the library's collision code.
file(GLOB DEMOPLAN_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_executable(demoplan_cli main.cpp cli_util.cpp path_recheck.cpp ${DEMOPLAN_CLI_COMMANDS})
target_link_libraries(demoplan_cli PRIVATE demoplan CLI11::CLI11 nlohmann_json::nlohmann_json fcl)
target_link_libraries(demoplan_cli PRIVATE demoplan_warnings)
dp_precompile(demoplan_cli ${DEMOPLAN_PCH_TOOLS})
set_target_properties(demoplan_cli PROPERTIES OUTPUT_NAME demoplan
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
install(TARGETS demoplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
