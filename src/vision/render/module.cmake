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
