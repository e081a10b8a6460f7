# robot: URDF models, chains, kinematics, IK, robot collision, joint-space planning (with
# plan's DD-RRT-Connect), time parameterization, planning along an object path.
dp_module(robot
  DEPENDS core geometry plan
  LIBS urdfdom::urdfdom_model demoplan_ompl fcl
  SOURCES
    urdf_xml.cpp resource_path.cpp urdf_model.cpp link_geometry.cpp chain.cpp kinematics.cpp
    ik.cpp path_ik.cpp joint_path.cpp time_parameterization.cpp link_poses.cpp
    robot_collision.cpp joint_planner.cpp robot_plan.cpp)
