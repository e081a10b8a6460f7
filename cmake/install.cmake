# Install rules: the shared library, the header, demoplan.pc and the CMake package
# (demoplanConfig.cmake with the demoplan::demoplan target, and its version file).
include(CMakePackageConfigHelpers)

install(TARGETS demoplan EXPORT demoplanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/demoplan.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(_dp_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/demoplan)
install(EXPORT demoplanTargets NAMESPACE demoplan:: DESTINATION ${_dp_cmake_dir})
if(DEMOPLAN_BUILD_STATIC)
  # The archive is for pkg-config --static users; the CMake package exports the shared
  # library only, whose C++ dependencies stay private.
  install(TARGETS demoplan_static ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
configure_package_config_file(cmake/demoplanConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/demoplanConfig.cmake INSTALL_DESTINATION ${_dp_cmake_dir})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/demoplanConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demoplanConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/demoplanConfigVersion.cmake DESTINATION ${_dp_cmake_dir})

configure_file(pkgconfig/demoplan.pc.in ${CMAKE_CURRENT_BINARY_DIR}/demoplan.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demoplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
