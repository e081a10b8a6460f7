# Benchmarks: each program prints JSON (and compares with its peer in the same run).
# docs/benchmarks.md records the figures and the commands.
foreach(b IN ITEMS bench_rank bench_collision bench_ik bench_markers bench_mesh_load bench_limits bench_apriltag)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}.cpp)
    add_executable(${b} ${b}.cpp)
    target_link_libraries(${b} PRIVATE demoplan_internal benchmark::benchmark)
    add_dependencies(${b} ${DEMOPLAN_LOADERS})
    target_compile_definitions(${b} PRIVATE DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
# bench_ik compares with KDL's ChainIkSolverPos_LMA; KDL is linked to it alone.
if(TARGET bench_ik)
  if(TARGET demoplan_kdl)
    target_link_libraries(bench_ik PRIVATE demoplan_kdl)
    target_compile_definitions(bench_ik PRIVATE DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}")
  else()
    set_target_properties(bench_ik PROPERTIES EXCLUDE_FROM_ALL ON)
  endif()
endif()
# bench_markers renders its frames with the vision module's synthetic renderer.
if(TARGET bench_markers)
  target_link_libraries(bench_markers PRIVATE demoplan_render)
endif()
# bench_limits calibrates the vision tests' rendered ChArUco rig.
if(TARGET bench_limits)
  target_sources(bench_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision/board_frames.cpp)
  target_include_directories(bench_limits PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision)
  target_link_libraries(bench_limits PRIVATE demoplan_render)
endif()
# bench_apriltag reads the shared AprilTag photos and the tests' reference reader.
if(TARGET bench_apriltag)
  target_include_directories(bench_apriltag PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/vision)
  target_compile_definitions(bench_apriltag PRIVATE DEMOPLAN_SHARED_DIR="${DEMOPLAN_SHARED_DIR}")
endif()
# The pose-array-only C client of bench/startup.py (issue 12): linked with the shared
# library, as a user's program is.
add_executable(startup_client startup_client.c)
target_link_libraries(startup_client PRIVATE demoplan m)
target_include_directories(startup_client PRIVATE ${PROJECT_SOURCE_DIR}/tests/capi)
target_compile_options(startup_client PRIVATE -Wall -Wextra -pedantic)
