# Benchmarks: each program prints JSON (and compares with its peer in the same run).
# docs/benchmarks.md records the figures and the commands.
foreach(b IN ITEMS bench_rank bench_collision)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}.cpp)
    add_executable(${b} ${b}.cpp)
    target_link_libraries(${b} PRIVATE demoplan_internal benchmark::benchmark)
    target_compile_definitions(${b} PRIVATE DEMOPLAN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
