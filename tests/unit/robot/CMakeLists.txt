dp_add_gtest(robot_tests
  urdf_model_test.cpp
  link_geometry_test.cpp
  chain_test.cpp
  kinematics_test.cpp
  ik_test.cpp
  path_ik_test.cpp
  time_parameterization_test.cpp)
