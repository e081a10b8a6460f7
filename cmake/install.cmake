# Install rules: the shared library, its vision module and its loader helpers, the header,
# demoplan.pc and the CMake package (demoplanConfig.cmake with the demoplan::demoplan
# target, and its version file).
include(CMakePackageConfigHelpers)

install(TARGETS demoplan EXPORT demoplanTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/demoplan.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The vision module, where the library looks for it: next to itself. Loaded by name and
# never linked against, so no libdemoplan-vision.so development link.
install(TARGETS demoplan_vision LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} NAMELINK_SKIP)
# The isolated loader's helpers, where the library looks for them: next to itself.
install(TARGETS ${DEMOPLAN_LOADERS} RUNTIME DESTINATION ${CMAKE_INSTALL_LIBDIR}/demoplan)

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

file(RELATIVE_PATH DEMOPLAN_PC_TO_PREFIX "/p/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/p")
set(DEMOPLAN_PC_LIBS_PRIVATE "-lompl -lfcl -lccd -lassimp -lcholmod -lsuitesparseconfig")
if(OpenCV_LIBS)
  string(APPEND DEMOPLAN_PC_LIBS_PRIVATE " -lopencv_aruco -lopencv_calib3d -lopencv_videoio -lopencv_imgcodecs -lopencv_imgproc -lopencv_core -lapriltag")
endif()
if(urdfdom_FOUND)
  string(APPEND DEMOPLAN_PC_LIBS_PRIVATE " -lurdfdom_model")
endif()
string(APPEND DEMOPLAN_PC_LIBS_PRIVATE " -lstdc++ -lm -lpthread")
# -Wl,-rpath,${libdir} in Libs: a prefix such as /opt/demoplan or a user's home is not
# searched by the dynamic linker, and a pkg-config user would otherwise get a program
# that links but does not start. A distribution's /usr install needs none.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_dp_pc_rpath_default OFF)
else()
  set(_dp_pc_rpath_default ON)
endif()
option(DEMOPLAN_PC_RPATH "demoplan.pc's Libs carry -Wl,-rpath,\${libdir}" ${_dp_pc_rpath_default})
set(DEMOPLAN_PC_RPATH_FLAG "")
if(DEMOPLAN_PC_RPATH)
  set(DEMOPLAN_PC_RPATH_FLAG "-Wl,-rpath,\${libdir} ")
endif()
configure_file(pkgconfig/demoplan.pc.in ${CMAKE_CURRENT_BINARY_DIR}/demoplan.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/demoplan.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
