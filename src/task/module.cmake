# task: a task file and the pipeline of its stages (dp_task_run). It sits above the C
# facade and composes the stages' public C calls (task_run.hpp says why), so it includes
# no stage module, only core and the public header.
dp_module(task
  DEPENDS core
  SOURCES
    section.cpp task_file.cpp task_run.cpp stages_load.cpp stage_capture.cpp stages_plan.cpp
    stage_trajectory.cpp task_report.cpp)
