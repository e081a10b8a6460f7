# Sources of the vision module: cameras, marker layouts, detection, pose estimation,
# multi-camera fusion and the capture tracker: vision objects (src/CMakeLists.txt), the
# only ones that see OpenCV's headers and link OpenCV and the AprilTag library.
target_sources(demoplan_vision_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/apriltag_library.cpp
  ${CMAKE_CURRENT_LIST_DIR}/aruco_stages.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bundle_adjustment.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_parse.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_screen.cpp
  ${CMAKE_CURRENT_LIST_DIR}/calibration_wire.cpp
  ${CMAKE_CURRENT_LIST_DIR}/camera.cpp
  ${CMAKE_CURRENT_LIST_DIR}/capture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/charuco.cpp
  ${CMAKE_CURRENT_LIST_DIR}/consensus.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dictionary.cpp
  ${CMAKE_CURRENT_LIST_DIR}/detector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/file_name_times.cpp
  ${CMAKE_CURRENT_LIST_DIR}/files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/frame_source.cpp
  ${CMAKE_CURRENT_LIST_DIR}/video_backend.cpp
  ${CMAKE_CURRENT_LIST_DIR}/fusion.cpp
  ${CMAKE_CURRENT_LIST_DIR}/image_input.cpp
  ${CMAKE_CURRENT_LIST_DIR}/marker_objects.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_pose.cpp
  ${CMAKE_CURRENT_LIST_DIR}/quad_refine.cpp
  ${CMAKE_CURRENT_LIST_DIR}/rig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/smoothing.cpp
  ${CMAKE_CURRENT_LIST_DIR}/sync.cpp
  ${CMAKE_CURRENT_LIST_DIR}/timestamps.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tracker.cpp
  ${CMAKE_CURRENT_LIST_DIR}/verdict.cpp)
target_link_libraries(demoplan_vision_objects PUBLIC ${OpenCV_LIBS} PkgConfig::apriltag)

# The synthetic renderer (ground truth for tests, benchmarks and the example
# recording). Not part of libdemoplan: a static library for those programs only.
add_library(demoplan_render STATIC
  ${CMAKE_CURRENT_LIST_DIR}/render/recording.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/renderer.cpp
  ${CMAKE_CURRENT_LIST_DIR}/render/scenario.cpp)
target_link_libraries(demoplan_render PUBLIC demoplan_internal)
add_dependencies(demoplan_render ${DEMOPLAN_LOADERS})
target_compile_options(demoplan_render PRIVATE -Wall -Wextra -Wpedantic)
