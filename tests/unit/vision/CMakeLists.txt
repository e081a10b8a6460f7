dp_add_gtest(vision_tests
  aruco_stages_test.cpp
  board_frames.cpp
  calibration_test.cpp
  camera_test.cpp
  hostile_calibration_test.cpp
  capi_vision_test.cpp
  detector_test.cpp
  fusion_test.cpp
  marker_objects_test.cpp
  object_pose_test.cpp
  real_images_test.cpp
  synthetic_accuracy_test.cpp
  synthetic_frames.cpp
  tracker_test.cpp)
target_link_libraries(vision_tests PRIVATE demoplan_render)

# The example recording of the L insertion (issue 5, item 8): rendered at test time from
# examples/scenes/l_insertion/demo.csv, captured with `demoplan capture`, ranked with
# `demoplan rank`, and the captured poses checked against the demonstration.
add_executable(vision_recording recording_tool.cpp)
target_link_libraries(vision_recording PRIVATE demoplan_render)
set(DEMOPLAN_RECORDING_DIR ${CMAKE_CURRENT_BINARY_DIR}/l_insertion_recording CACHE INTERNAL
    "Where the tests write the example recording")
add_test(NAME vision.recording.make
  COMMAND vision_recording make ${PROJECT_SOURCE_DIR}/examples/scenes/l_insertion ${DEMOPLAN_RECORDING_DIR})
set_tests_properties(vision.recording.make PROPERTIES FIXTURES_SETUP vision_recording TIMEOUT 900)
if(DEMOPLAN_BUILD_TOOLS)
  add_test(NAME vision.recording.capture
    COMMAND demoplan_cli capture --rig ${DEMOPLAN_RECORDING_DIR}/rig.json
            --objects ${DEMOPLAN_RECORDING_DIR}/objects.json --moving L --fixed G
            --out ${DEMOPLAN_RECORDING_DIR}/captured.csv --json)
  set_tests_properties(vision.recording.capture PROPERTIES
    FIXTURES_REQUIRED vision_recording FIXTURES_SETUP vision_captured TIMEOUT 600)
  add_test(NAME vision.recording.rank
    COMMAND demoplan_cli rank --demo ${DEMOPLAN_RECORDING_DIR}/captured.csv --top 3 --json)
  add_test(NAME vision.recording.accuracy
    COMMAND vision_recording check ${DEMOPLAN_RECORDING_DIR}/captured.csv ${DEMOPLAN_RECORDING_DIR}/truth.csv)
  set_tests_properties(vision.recording.rank vision.recording.accuracy PROPERTIES
    FIXTURES_REQUIRED "vision_recording;vision_captured")
  # The captured insertion ranks by pitch (the L's tilt), as the demonstration it was
  # rendered from does, with the capture's confidence column read back, and yields the
  # three key poses asked for (the JSON's keys are sorted).
  set_tests_properties(vision.recording.rank PROPERTIES
    PASS_REGULAR_EXPRESSION "\"coordinate\": \"pitch\".*\"has_confidence\": true.*\"rank\": 3")
endif()

# Issue 13's capture checks: the slips of a user's rig on a small recording, rendered
# once per ctest run by a fixture (a second) and read by every test process.
set(DEMOPLAN_SMALL_RECORDING_DIR ${CMAKE_CURRENT_BINARY_DIR}/small_recording CACHE INTERNAL
    "Where the tests write the capture checks' small recording")
add_test(NAME vision.small_recording.make
  COMMAND vision_recording make ${PROJECT_SOURCE_DIR}/examples/scenes/l_insertion ${DEMOPLAN_SMALL_RECORDING_DIR} small)
set_tests_properties(vision.small_recording.make PROPERTIES FIXTURES_SETUP vision_small_recording TIMEOUT 300)
add_executable(capture_checks_tests capture_checks_test.cpp small_recording.cpp)
target_link_libraries(capture_checks_tests PRIVATE demoplan_render GTest::gtest GTest::gtest_main)
target_include_directories(capture_checks_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit)
target_compile_definitions(capture_checks_tests PRIVATE
  DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}" DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(capture_checks_tests DISCOVERY_TIMEOUT 120
  PROPERTIES FIXTURES_REQUIRED vision_small_recording
             ENVIRONMENT "DEMOPLAN_SHARED_DIR=${DEMOPLAN_SHARED_DIR};DEMOPLAN_SMALL_RECORDING=${DEMOPLAN_SMALL_RECORDING_DIR}")
