# capi: the C facade (handles, status codes, last error, the exception barrier) over
# every stage. Two targets: capi for the library itself, and capi_vision, the entry
# points that need OpenCV, which are part of the vision module library. The files
# compiled into one library only (vision_loader.cpp, vision_calls.cpp,
# vision_module_entry.cpp) are added there (src/CMakeLists.txt).
dp_module(capi
  DEPENDS core demo geometry plan robot io task report
  SOURCES
    barrier.cpp last_error.cpp handle_registry.cpp handle_names.cpp capi_core.cpp
    capi_demo.cpp capi_robot.cpp capi_robot_plan.cpp trajectory_info.cpp capi_mesh.cpp
    capi_plan.cpp capi_plan_params.cpp capi_path_load.cpp capi_scene.cpp capi_vision_defs.cpp
    capi_task.cpp)
dp_module(capi_vision
  DIR capi
  DEPENDS core demo vision capi
  SOURCES capi_vision.cpp capi_calibration.cpp)
# Debug information for the C entry points, whose DWARF describes every public function
# and type: abidiff compares it with the released ABI (abi/README.md, ctest abi.abidiff).
# The rest of the library is built without, so the cost stays small. The sanitizer builds
# (clang, no ABI check) keep their own debug flags; these files skip a precompiled header
# built without -g (which the compiler could not use for them).
if(NOT DEMOPLAN_SANITIZE AND NOT DEMOPLAN_FUZZ AND NOT DEMOPLAN_TSAN)
  set_source_files_properties(
    ${CMAKE_CURRENT_LIST_DIR}/capi_core.cpp ${CMAKE_CURRENT_LIST_DIR}/capi_demo.cpp
    ${CMAKE_CURRENT_LIST_DIR}/capi_robot.cpp ${CMAKE_CURRENT_LIST_DIR}/capi_robot_plan.cpp
    ${CMAKE_CURRENT_LIST_DIR}/capi_mesh.cpp ${CMAKE_CURRENT_LIST_DIR}/capi_plan.cpp
    ${CMAKE_CURRENT_LIST_DIR}/capi_plan_params.cpp
    ${CMAKE_CURRENT_LIST_DIR}/capi_path_load.cpp ${CMAKE_CURRENT_LIST_DIR}/capi_scene.cpp
    ${CMAKE_CURRENT_LIST_DIR}/capi_vision_defs.cpp ${CMAKE_CURRENT_LIST_DIR}/capi_task.cpp
    ${CMAKE_CURRENT_LIST_DIR}/vision_calls.cpp
    PROPERTIES COMPILE_OPTIONS -g SKIP_PRECOMPILE_HEADERS ON)
endif()
