# Difficulty and feasibility of the project's own scenes (examples/scenes/), through the
# public C API only: scene loading, validation and collision queries, pose CSV loading.
dp_add_gtest(scene_tests scene_test.cpp)
# The harder scenes of scripts/make_hard_scenes.py: single-shell meshes, sub-mm clearance,
# human-like demonstrations, and unguided RRTConnect failing within a counted budget.
dp_add_gtest(hard_scene_tests hard_scene_test.cpp)
# Every shipped task file over 20 seeds: the trajectory re-checked independently (FCL
# mesh-mesh for the held object at 0.05 mm, the robot at 2 mrad, limits, start and goal).
dp_add_gtest(task_trajectory_tests task_trajectory_test.cpp)
