# Difficulty and feasibility of the project's own scenes (examples/scenes/), through the
# public C API only: scene loading, validation and collision queries, pose CSV loading.
dp_add_gtest(scene_tests scene_test.cpp)
