// The planning defaults are defined once (plan/plan_defaults.hpp): dp_plan_def_init, the
// core's ObjectPlanOptions and GuidedOptions must all say the same; and
// dp_robot_plan_def_init must be RobotPlanOptions'.
#include <gtest/gtest.h>

#include <string>

#include "demoplan.h"
#include "plan/object_planning.hpp"
#include "robot/robot_plan.hpp"

namespace {

TEST(PlanDefaults, TheCApiReadsTheCore) {
  dp_plan_def d;
  dp_plan_def_init(&d);
  const dp::plan::ObjectPlanOptions o;
  EXPECT_EQ(std::string(d.planner), o.planner);
  EXPECT_EQ(d.seed, o.seed);
  EXPECT_EQ(d.segment_time, o.segment_time);
  EXPECT_EQ(d.time_limit, o.time_limit);
  EXPECT_EQ(d.first_try_time, o.first_try_time);
  EXPECT_EQ(d.budget_growth, o.budget_growth);
  EXPECT_EQ(d.split_try_time, o.split_try_time);
  EXPECT_EQ(d.range, o.range);
  EXPECT_EQ(d.checks_per_second, o.checks_per_second);
  EXPECT_EQ(d.max_checks, o.max_checks);
  EXPECT_EQ(d.resolution, o.resolution);
  EXPECT_EQ(d.clearance_margin, o.clearance_margin);
  EXPECT_EQ(d.max_candidates, o.max_candidates);
  EXPECT_EQ(d.min_separation_s, o.min_separation_s);
  EXPECT_EQ(d.free_pose_radius, o.free_pose_radius);
  EXPECT_EQ(d.postprocess != 0, o.postprocess);
  EXPECT_EQ(d.subdivide != 0, o.subdivide);
  EXPECT_EQ(d.local_moves != 0, o.local_moves);
  // The documented values themselves (the header's comments say these).
  EXPECT_EQ(std::string(d.planner), "DDRRTConnect");
  EXPECT_EQ(d.segment_time, 5.0);
  EXPECT_EQ(d.time_limit, 30.0);
  EXPECT_EQ(d.budget_growth, 2.0);
}

TEST(PlanDefaults, TheGuidedLoopSharesThem) {
  const dp::plan::ObjectPlanOptions o;
  const dp::plan::GuidedRequest g;
  EXPECT_EQ(g.planner, o.planner);
  EXPECT_EQ(g.seed, o.seed);
  EXPECT_EQ(g.segment_time, o.segment_time);
  EXPECT_EQ(g.time_limit, o.time_limit);
  EXPECT_EQ(g.first_try_time, o.first_try_time);
  EXPECT_EQ(g.budget_growth, o.budget_growth);
  EXPECT_EQ(g.split_try_time, o.split_try_time);
  EXPECT_EQ(g.range, o.range);
}

TEST(PlanDefaults, RobotPlanningReadsTheCore) {
  dp_robot_plan_def d;
  dp_robot_plan_def_init(&d);
  const dp::RobotPlanOptions o;
  EXPECT_EQ(d.max_translation_step, o.max_translation_step);
  EXPECT_EQ(d.max_rotation_step, o.max_rotation_step);
  EXPECT_EQ(d.max_joint_step, o.max_joint_step);
  EXPECT_EQ(d.check_resolution, o.check_resolution);
  EXPECT_EQ(d.rate_hz, o.timing.rate_hz);
  EXPECT_EQ(d.time_limit_s, o.time_limit);
  EXPECT_EQ(d.self_collision != 0, o.self_collision);
  EXPECT_EQ(d.check_held_object != 0, o.held_object);
  EXPECT_EQ(d.path_tolerance, dp::kRobotPathTolerance);
  EXPECT_EQ(d.default_max_acceleration, dp::kDefaultMaxAcceleration);
}

}  // namespace
