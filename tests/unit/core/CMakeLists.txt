dp_add_gtest(core_tests pose_test.cpp input_file_test.cpp)
