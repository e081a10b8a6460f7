# Benchmarks: each program prints JSON (and compares with its peer in the same run).
# docs/benchmarks.md records the figures and the commands.
foreach(b IN ITEMS bench_rank bench_collision bench_ik bench_markers bench_mesh_load bench_limits bench_apriltag)
  add_executable(${b} ${b}.cpp)
  target_link_libraries(${b} PRIVATE demoplan_internal benchmark::benchmark demoplan_warnings)
  add_dependencies(${b} ${DEMOPLAN_LOADERS})
  target_compile_definitions(${b} PRIVATE DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# bench_ik compares with KDL's ChainIkSolverPos_LMA; KDL is linked to it alone.
if(TARGET demoplan_kdl)
  target_link_libraries(bench_ik PRIVATE demoplan_kdl)
  target_compile_definitions(bench_ik PRIVATE DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}")
else()
  set_target_properties(bench_ik PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
# bench_markers renders its frames with the vision module's synthetic renderer.
target_link_libraries(bench_markers PRIVATE demoplan_render)
# bench_limits calibrates the vision tests' rendered ChArUco rig.
target_sources(bench_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision/board_frames.cpp)
target_include_directories(bench_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision)
target_link_libraries(bench_limits PRIVATE demoplan_render)
# bench_apriltag reads the shared AprilTag photos and the tests' reference reader.
target_include_directories(bench_apriltag PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision)
target_compile_definitions(bench_apriltag PRIVATE DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}")
# The pose-array-only C client of bench/startup.py (issue 12): linked with the shared
# library, as a user's program is.
add_executable(startup_client startup_client.c)
target_link_libraries(startup_client PRIVATE demoplan m demoplan_warnings)
target_include_directories(startup_client PRIVATE ${PROJECT_SOURCE_DIR}/tests/capi)
