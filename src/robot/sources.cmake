# Sources of the robot module: URDF models, chains, kinematics, IK, time parameterization,
# collision, planning along an object path.
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/urdf_xml.cpp
  ${CMAKE_CURRENT_LIST_DIR}/resource_path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/urdf_model.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/chain.cpp
  ${CMAKE_CURRENT_LIST_DIR}/kinematics.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ik.cpp
  ${CMAKE_CURRENT_LIST_DIR}/path_ik.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/time_parameterization.cpp
  ${CMAKE_CURRENT_LIST_DIR}/trajectory_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/link_poses.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_collision.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_planner.cpp
  ${CMAKE_CURRENT_LIST_DIR}/robot_plan.cpp)
target_link_libraries(demoplan_objects PUBLIC urdfdom::urdfdom_model)
