# Tests of the demoplan command-line tool: the standard library's unittest under the
# system Python runs the built executable (one ctest test per test_*.py file) and checks
# what it prints and writes. Under ASan+UBSan (make test-asan) the executable is the instrumented
# one (the interpreter is not), so these also run in `make test-asan`.
if(NOT DEMOPLAN_BUILD_TOOLS)
  return()  # no tool to test
endif()
set(DEMOPLAN_TEST_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter of the binding tests")
if(NOT EXISTS "${DEMOPLAN_TEST_PYTHON}")
  message(FATAL_ERROR "The CLI tests need ${DEMOPLAN_TEST_PYTHON} (scripts/install-deps "
                      "installs python3), or -DDEMOPLAN_TEST_PYTHON=<interpreter>")
endif()

# The ChArUco views of the calibration tests, written to disk for `demoplan calibrate`
# (a fixture: rendered once per ctest run, a few seconds).
set(DEMOPLAN_CLI_BOARD_DIR ${CMAKE_CURRENT_BINARY_DIR}/board_images)
add_executable(cli_board_images board_images.cpp ${PROJECT_SOURCE_DIR}/tests/unit/vision/board_frames.cpp)
target_include_directories(cli_board_images PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision)
target_link_libraries(cli_board_images PRIVATE demoplan_render demoplan_warnings)
add_test(NAME cli.board_images COMMAND cli_board_images ${DEMOPLAN_CLI_BOARD_DIR})
set_tests_properties(cli.board_images PROPERTIES FIXTURES_SETUP cli_board_images TIMEOUT 300 LABELS cli)

set(_dp_cli_env
  "DEMOPLAN_CLI=$<TARGET_FILE:demoplan_cli>"
  "DEMOPLAN_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
  "PYTHONDONTWRITEBYTECODE=1")

file(GLOB _dp_cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(_dp_test IN LISTS _dp_cli_tests)
  get_filename_component(_dp_name ${_dp_test} NAME_WE)
  add_test(NAME cli.${_dp_name}
    COMMAND ${DEMOPLAN_TEST_PYTHON} -m unittest -v ${_dp_name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(cli.${_dp_name} PROPERTIES ENVIRONMENT "${_dp_cli_env}" LABELS cli TIMEOUT 300)
endforeach()
set_tests_properties(cli.test_calibrate PROPERTIES FIXTURES_REQUIRED cli_board_images
  ENVIRONMENT "${_dp_cli_env};DEMOPLAN_BOARD_IMAGES=${DEMOPLAN_CLI_BOARD_DIR}")
set_tests_properties(cli.test_capture PROPERTIES FIXTURES_REQUIRED vision_small_recording
  ENVIRONMENT "${_dp_cli_env};DEMOPLAN_SMALL_RECORDING=${DEMOPLAN_SMALL_RECORDING_DIR}")
