target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/pose.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_limits.cpp
  ${CMAKE_CURRENT_LIST_DIR}/input_limits_text.cpp
  ${CMAKE_CURRENT_LIST_DIR}/xml_depth.cpp
  ${CMAKE_CURRENT_LIST_DIR}/utf8.cpp
  ${CMAKE_CURRENT_LIST_DIR}/worker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/log.cpp)

# The isolated loader (core/isolated_loader.hpp). The installed helpers' folder is compiled
# in for programs linked with the static library; loader_build_tree.cpp is compiled per
# library target (src/CMakeLists.txt).
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/isolated_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/loader_location.cpp)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/loader_location.cpp PROPERTIES
  COMPILE_DEFINITIONS "DEMOPLAN_INSTALLED_LOADER_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/demoplan\"")
