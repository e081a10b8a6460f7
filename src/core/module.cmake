# core: poses and units, errors, input limits, deadlines and stop checks, random numbers,
# logging, JSON field readers, the isolated loader. Depends on no other module.
dp_module(core
  LIBS Eigen3::Eigen nlohmann_json::nlohmann_json
  SOURCES
    pose.cpp input_file.cpp input_limits.cpp input_limits_text.cpp xml_depth.cpp utf8.cpp
    worker.cpp log.cpp json_fields.cpp stop_check.cpp
    # The isolated loader (core/isolated_loader.hpp). The installed helpers' folder is
    # compiled in for programs linked with the static library; loader_build_tree.cpp is
    # compiled per library target (src/CMakeLists.txt).
    isolated_loader.cpp loader_location.cpp)
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/loader_location.cpp PROPERTIES
  COMPILE_DEFINITIONS "DEMOPLAN_INSTALLED_LOADER_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/demoplan\"")
