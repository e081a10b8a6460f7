target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/approach_pose.cpp
  ${CMAKE_CURRENT_LIST_DIR}/bisection_bridge.cpp
  ${CMAKE_CURRENT_LIST_DIR}/constrained_sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/dd_rrt_connect.cpp
  ${CMAKE_CURRENT_LIST_DIR}/free_pose_search.cpp
  ${CMAKE_CURRENT_LIST_DIR}/guided_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/key_pose_repair.cpp
  ${CMAKE_CURRENT_LIST_DIR}/object_planning.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ompl_log.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_json_read.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_postprocess.cpp
  ${CMAKE_CURRENT_LIST_DIR}/planner_registry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/se3_motion_validator.cpp
  ${CMAKE_CURRENT_LIST_DIR}/se3_setup.cpp
  ${CMAKE_CURRENT_LIST_DIR}/seeded_sampler.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stop.cpp)
