dp_add_gtest(vision_tests
  camera_test.cpp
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
