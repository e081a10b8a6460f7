# Sources of the io module (file formats).
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/pose_csv.cpp
  ${CMAKE_CURRENT_LIST_DIR}/json_fields.cpp
  ${CMAKE_CURRENT_LIST_DIR}/scene_json.cpp
  ${CMAKE_CURRENT_LIST_DIR}/joint_limits_yaml.cpp)
# SVG plots (svg_chart.hpp): no plotting dependency, deterministic text.
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/svg_text.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svg_layout.cpp
  ${CMAKE_CURRENT_LIST_DIR}/svg_chart.cpp)
