# Tests of the public C API, written in C99 and linked against the shared library only.
foreach(test IN ITEMS capi_core capi_demo capi_scene capi_robot capi_trajectory_file capi_plan capi_path_load capi_limits capi_call_limits capi_input_limits capi_quiet capi_mesh_side_files
                    capi_isolation capi_vision capi_task capi_task_setters capi_lean capi_vision_missing capi_vision_threads
                    capi_fuzz_regressions capi_handles capi_plan_params)
  add_executable(${test} ${test}.c)
  target_link_libraries(${test} PRIVATE demoplan m demoplan_warnings)
  target_compile_options(${test} PRIVATE -Werror)
  target_compile_definitions(${test} PRIVATE DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${test} COMMAND ${test} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# Issue 15: the API from several threads (capi_threads, also under TSan: make test-tsan)
# and byte-identical path and trajectory files (capi_determinism).
find_package(Threads REQUIRED)
foreach(test IN ITEMS capi_threads capi_determinism)
  add_executable(${test} ${test}.c)
  target_link_libraries(${test} PRIVATE demoplan m Threads::Threads demoplan_warnings)
  target_compile_options(${test} PRIVATE -Werror)
  target_compile_definitions(${test} PRIVATE DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${test} COMMAND ${test} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endforeach()
# capi_limits opens an undecodable video: OpenCV's videoio then loads and unloads backend
# plugins, one of which leaks 2502 one-byte callocs that LeakSanitizer cannot name (an
# unloaded module, so no suppression can match it). Under the sanitizers that test runs
# with ASan's memory checks but without leak detection.
if(DEMOPLAN_ASAN_UBSAN)
  set_tests_properties(capi_limits PROPERTIES ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# capi_vision runs on the example recording that the vision tests render (fixture).
target_compile_definitions(capi_vision PRIVATE DEMOPLAN_RECORDING_DIR="${DEMOPLAN_RECORDING_DIR}")
set_tests_properties(capi_vision PROPERTIES FIXTURES_REQUIRED vision_recording)

# The vision module missing (a file that does not exist), or not the module (the core
# library itself): every vision call says so and why, the rest works.
set(_dp_no_module ${CMAKE_CURRENT_BINARY_DIR}/no-such-dir/libdemoplan-vision.so.0)
set_tests_properties(capi_vision_missing PROPERTIES ENVIRONMENT "DEMOPLAN_VISION_MODULE=${_dp_no_module}")
add_test(NAME capi_vision_missing_reason COMMAND capi_vision_missing
  "cannot load ${_dp_no_module}: ${_dp_no_module}: cannot open shared object file"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(capi_vision_missing_reason PROPERTIES ENVIRONMENT "DEMOPLAN_VISION_MODULE=${_dp_no_module}")
add_test(NAME capi_vision_not_the_module COMMAND capi_vision_missing "has no demoplan_vision_module"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(capi_vision_not_the_module PROPERTIES ENVIRONMENT
  "DEMOPLAN_VISION_MODULE=$<TARGET_FILE:demoplan>")
target_link_libraries(capi_vision_threads PRIVATE Threads::Threads)
# pthread_barrier_t is POSIX 2001.
target_compile_definitions(capi_vision_threads PRIVATE _POSIX_C_SOURCE=200112L)
