# The report module (report.html and its SVG plots): like the task module it sits
# above the C facade and reads a run only through the public C calls.
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/plot_ranking.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plot_path.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plot_joints.cpp
  ${CMAKE_CURRENT_LIST_DIR}/plot_clearance.cpp
  ${CMAKE_CURRENT_LIST_DIR}/report_html.cpp)
