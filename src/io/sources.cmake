# Sources of the io module (file formats).
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/pose_csv.cpp)
