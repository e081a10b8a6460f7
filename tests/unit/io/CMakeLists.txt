dp_add_gtest(io_tests pose_csv_test.cpp svg_chart_test.cpp)
