target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/barrier.cpp
  ${CMAKE_CURRENT_LIST_DIR}/last_error.cpp
  ${CMAKE_CURRENT_LIST_DIR}/handle_registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/handle_names.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_core.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_demo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_robot.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_robot_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trajectory_info.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_mesh.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_plan_params.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_path_load.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_scene.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_vision_defs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_task.cpp)
# The vision entry points need OpenCV: they are vision objects (src/CMakeLists.txt).
target_sources(demoplan_vision_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/capi_vision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capi_calibration.cpp)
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
