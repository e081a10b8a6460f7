# The task module (dp_task_run): a task file and the pipeline of its stages. It sits
# above the C facade and composes the stages' C calls (task_run.hpp says why).
target_sources(demoplan_objects PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/section.cpp
  ${CMAKE_CURRENT_LIST_DIR}/task_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/task_run.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages_load.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stage_capture.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stages_plan.cpp
  ${CMAKE_CURRENT_LIST_DIR}/stage_trajectory.cpp
  ${CMAKE_CURRENT_LIST_DIR}/task_report.cpp)
