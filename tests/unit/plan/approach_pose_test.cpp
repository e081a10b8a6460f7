// The approach slide out of an assembled pose: the longest free axis slide, its end
// short of the contact, never along a locked axis, none for a trapped or free-floating
// pose; and the guided loop offering it when the segment into the goal fails.
#include "plan/approach_pose.hpp"

#include <gtest/gtest.h>

#include "slot_world.hpp"

namespace {

using namespace dp;

// The bar lying in the slot (its long axis along the wall's normal, x): it can leave the
// slot along x without touching, across the slot (y) for 50 mm, up and down for 5 mm.
Eigen::Isometry3d lying_in_slot() { return test::pose(0, 0, 0, 0, M_PI / 2, 0); }

plan::ApproachOptions engaged_at_5mm() {
  plan::ApproachOptions o;
  o.engaged_clearance = 0.01;  // the slot leaves 5 mm above and below the bar
  return o;
}

TEST(ApproachPose, TakesTheLongestFreeSlide) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity(), world.clearance_fn());
  const Eigen::Isometry3d from = lying_in_slot();
  ASSERT_TRUE(world.valid(from));
  const auto a = plan::find_approach(setup, from, engaged_at_5mm());
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(std::abs(a->direction.x()), 1.0, 1e-9) << a->direction.transpose();
  // Never touched within max_distance: the waypoint is at the full length, same rotation.
  EXPECT_NEAR(a->free_distance, 0.1, 1e-9);
  EXPECT_NEAR((a->pose.translation() - from.translation()).norm(), 0.1, 1e-9);
  EXPECT_TRUE(a->pose.linear().isApprox(from.linear(), 1e-12));
  EXPECT_TRUE(setup.check_motion(a->pose, from));
}

TEST(ApproachPose, StopsShortOfTheContactAndKeepsTheConstraints) {
  // x locked: the slide out of the slot is not the task's; the next longest is across
  // the slot (y), which touches the slot's side after 50 mm.
  const test::SlotWorld world;
  plan::Se3Options o = world.options();
  TaskConstraints c;
  c.locked[0] = true;
  o.constraints = std::make_shared<const ConstraintFrame>(c, lying_in_slot());
  plan::Se3Setup setup(o, world.validity(), world.clearance_fn());
  const auto a = plan::find_approach(setup, lying_in_slot(), engaged_at_5mm());
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR(std::abs(a->direction.y()), 1.0, 1e-9) << a->direction.transpose();
  EXPECT_NEAR(a->free_distance, 0.05, 2e-4);
  EXPECT_NEAR(std::abs(a->pose.translation().y()), 0.9 * a->free_distance, 1e-9);
  EXPECT_GT(world.clearance(a->pose), 0.004);
}

TEST(ApproachPose, NoneForATrappedOrAFreePose) {
  // A box around the bar with 0.5 mm of play: no slide reaches the 1 mm minimum.
  test::SlotWorld cage;
  const Eigen::Vector3d h = cage.bar_half + Eigen::Vector3d::Constant(5e-4);
  cage.blocks = {{{-1, -1, h.z()}, {1, 1, 1}},   {{-1, -1, -1}, {1, 1, -h.z()}},
                 {{-1, -1, -1}, {1, -h.y(), 1}}, {{-1, h.y(), -1}, {1, 1, 1}},
                 {{-1, -1, -1}, {-h.x(), 1, 1}}, {{h.x(), -1, -1}, {1, 1, 1}}};
  const Eigen::Isometry3d upright = Eigen::Isometry3d::Identity();
  ASSERT_TRUE(cage.valid(upright));
  plan::Se3Setup caged(cage.options(), cage.validity(), cage.clearance_fn());
  EXPECT_FALSE(plan::find_approach(caged, upright).has_value());
  // In the open (the slot world's start, 12 cm before the wall): nothing to approach.
  const test::SlotWorld world;
  plan::Se3Setup open(world.options(), world.validity(), world.clearance_fn());
  EXPECT_FALSE(plan::find_approach(open, world.start()).has_value());
}

TEST(ApproachPose, TheGuidedLoopOffersTheGoalsSlide) {
  // The goal lies in the slot; no demonstration; first tries far too short to find the
  // way in: the loop adds the goal's approach (a solved straight segment) and reports it.
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity(), world.clearance_fn());
  plan::GuidedRequest q;
  q.start = world.start();
  q.goal = lying_in_slot();
  q.approach_options = engaged_at_5mm();
  q.seed = 3;
  q.time_limit = 5.0;
  q.checks_per_second = 1e6;  // budgets in checks: the same run on any machine
  q.max_checks = 20000000;
  const plan::GuidedResult r = plan::plan_guided(setup, q);
  bool offered = false;
  for (const auto &a : r.attempts) offered = offered || a.planner == "approach slide";
  EXPECT_TRUE(offered);
  ASSERT_EQ(r.status, plan::PlanStatus::solved) << r.message;
  bool in_segments = false;
  for (const auto &s : r.segments)
    in_segments = in_segments || (s.to == "goal" && s.from == "goal approach");
  EXPECT_TRUE(in_segments);
  EXPECT_TRUE(r.used_key_poses.empty());  // the approach is no demonstration pose
}

}  // namespace
