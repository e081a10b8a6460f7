# render: the synthetic renderer (ground truth for tests, benchmarks and the example
# recording, which it writes as pose CSV through io). Not part of libdemoplan: a static
# library for those programs, which link the internal library (its objects) themselves.
dp_module(render
  DIR vision/render
  TARGET demoplan_render
  STATIC
  DEPENDS core vision io
  SOURCES recording.cpp renderer.cpp scenario.cpp)
target_link_libraries(demoplan_render INTERFACE demoplan_internal)
add_dependencies(demoplan_render ${DEMOPLAN_LOADERS})
# The clang ASan+UBSan build (-O1 with libFuzzer's coverage hooks on every object) made
# rendering the example recording take over 15 minutes (53 s in gcc's -O2 ASan build):
# the renderer is the tests' instrument, not code under test, so there it keeps the
# sanitizers but is compiled at -O2 without the coverage hooks.
if(DEMOPLAN_FUZZ)
  target_compile_options(demoplan_render PRIVATE -O2
    -fno-sanitize-coverage=inline-8bit-counters,indirect-calls,trace-cmp,pc-table)
endif()
