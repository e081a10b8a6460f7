dp_add_gtest(demo_tests
  curve_fit_test.cpp
  ranking_test.cpp
  confidence_test.cpp
  numpy_reference_test.cpp)
