# plan: demonstration-guided object planning on OMPL (the SE(3) setup, DD-RRT-Connect,
# the key-pose loop, repair, path post-processing). Uses the demonstration's ranking
# (demo) and the collision world (geometry).
dp_module(plan
  DEPENDS core demo geometry
  LIBS demoplan_ompl
  SOURCES
    approach_pose.cpp bisection_bridge.cpp compliant_slide.cpp constrained_sampler.cpp
    contact_projection.cpp dd_rrt_connect.cpp free_pose_search.cpp guided_planner.cpp
    key_pose_repair.cpp object_planning.cpp ompl_log.cpp path_postprocess.cpp plan_params.cpp
    planner_registry.cpp se3_motion_validator.cpp se3_setup.cpp seeded_sampler.cpp)
