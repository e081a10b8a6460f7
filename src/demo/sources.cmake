target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/demo.cpp
  ${CMAKE_CURRENT_LIST_DIR}/ranking.cpp
  ${CMAKE_CURRENT_LIST_DIR}/curve_fit_inputs.cpp
  ${CMAKE_CURRENT_LIST_DIR}/curve_fit_polynomial.cpp
  ${CMAKE_CURRENT_LIST_DIR}/curve_fit_spline.cpp)
