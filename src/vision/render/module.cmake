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
# The renderer is the tests' instrument, not code under test: in the clang ASan+UBSan
# build (-O1, libFuzzer's coverage hooks on every object) it is compiled like a release
# build, -O2 without sanitizers or hooks. Instrumented, rendering the example recording
# took 700 s and each test that renders frames about 250 s (a Detector test: 274 s
# instrumented, 69 s at -O2 with ASan and UBSan, 20 s uninstrumented, under load 4).
if(DEMOPLAN_FUZZ)
  target_compile_options(demoplan_render PRIVATE -O2 -fno-sanitize=address,undefined
    -fno-sanitize-coverage=inline-8bit-counters,indirect-calls,trace-cmp,pc-table)
endif()
