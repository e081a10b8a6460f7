# vision: cameras and calibration files, marker layouts, detection, pose estimation,
# multi-camera fusion and the capture tracker, whose result is a demonstration (demo's
# Demo: the record where vision hands over to demo). The only module that sees OpenCV's
# headers and links OpenCV and the AprilTag library; its objects make the vision module
# library (src/CMakeLists.txt), loaded on the first vision call.
dp_module(vision
  DEPENDS core demo
  LIBS ${OpenCV_LIBS} PkgConfig::apriltag demoplan_cholmod
  SOURCES
    apriltag_library.cpp aruco_stages.cpp bundle_adjustment.cpp calibration.cpp
    calibration_parse.cpp calibration_screen.cpp calibration_wire.cpp camera.cpp capture.cpp
    charuco.cpp consensus.cpp dictionary.cpp detector.cpp file_name_times.cpp files.cpp
    frame_source.cpp video_backend.cpp fusion.cpp image_input.cpp marker_objects.cpp
    object_pose.cpp quad_refine.cpp rig.cpp smoothing.cpp sync.cpp timestamps.cpp tracker.cpp
    verdict.cpp)
