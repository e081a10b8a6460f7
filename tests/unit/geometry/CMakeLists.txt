dp_add_gtest(geometry_tests
  mesh_files.cpp
  mesh_load_test.cpp
  mesh_arrays_test.cpp
  collision_world_test.cpp
  solid_test.cpp
  scene_test.cpp
  scene_json_test.cpp)
