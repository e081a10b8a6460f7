// The neighbourhood search that replaces a colliding key pose: it finds a nearby free
// pose, reports the displacement it made, is deterministic, and gives up beyond its
// radius.
#include "plan/free_pose_search.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;
using dp::test::pose;

dp::StopCheck never() { return dp::StopCheck(dp::SteadyClock::now() + std::chrono::hours(1), {}); }

TEST(FreePoseSearch, MovesAGrazingPoseOutByLittle) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  // Lying in the slot, 2 mm too high: the bar's top is 2 mm into the wall.
  const Eigen::Isometry3d bad = pose(0, 0, 0.007, 0, M_PI / 2, 0);
  ASSERT_FALSE(world.valid(bad));
  const auto stop = never();
  const auto r = plan::find_free_pose_near(setup, bad, 1, plan::FreePoseSearchOptions(), stop);
  ASSERT_TRUE(r.found);
  EXPECT_FALSE(r.stopped);
  EXPECT_TRUE(world.valid(r.pose));
  // Reported displacement is the true one, in the planning distance.
  EXPECT_NEAR(r.translation_m, (r.pose.translation() - bad.translation()).norm(), 1e-12);
  EXPECT_NEAR(r.rotation_rad, Eigen::AngleAxisd(bad.linear().transpose() * r.pose.linear()).angle(),
              1e-9);
  EXPECT_NEAR(r.distance, setup.distance(bad, r.pose), 1e-9);
  // Moving 2 mm down is enough; the search must not wander much farther.
  EXPECT_GE(r.distance, 0.002 - 1e-9);
  EXPECT_LE(r.distance, 0.006);
  // Deterministic.
  const auto again = plan::find_free_pose_near(setup, bad, 1, plan::FreePoseSearchOptions(), stop);
  EXPECT_TRUE(again.pose.isApprox(r.pose, 0));
}

TEST(FreePoseSearch, GivesUpDeepInsideAnObstacle) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  const auto r = plan::find_free_pose_near(setup, pose(0, 0, 0.08, 0, 0, 0), 1,
                                           plan::FreePoseSearchOptions(), never());
  EXPECT_FALSE(r.found);
  EXPECT_FALSE(r.stopped);
  EXPECT_GT(r.shells, 5);
}

TEST(FreePoseSearch, BringsAPoseBackInsideTheBounds) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  const Eigen::Isometry3d outside = pose(-0.2035, 0, 0, 0, 0, 0);  // 3.5 mm beyond x_min
  const auto r =
      plan::find_free_pose_near(setup, outside, 2, plan::FreePoseSearchOptions(), never());
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(setup.in_bounds(r.pose));
  EXPECT_LE(r.distance, 0.012);
}

TEST(FreePoseSearch, StopsWhenAsked) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  const dp::StopCheck stop(dp::SteadyClock::now(), {});  // already expired
  const auto r = plan::find_free_pose_near(setup, pose(0, 0, 0.08, 0, 0, 0), 1,
                                           plan::FreePoseSearchOptions(), stop);
  EXPECT_TRUE(r.stopped);
  EXPECT_FALSE(r.found);
}

TEST(FreePoseSearch, RejectsBadOptions) {
  plan::FreePoseSearchOptions o;
  o.growth = 1.0;
  EXPECT_THROW(plan::validate_options(o), Error);
  o = plan::FreePoseSearchOptions();
  o.max_radius = 0.0001;  // below first_radius
  EXPECT_THROW(plan::validate_options(o), Error);
  o = plan::FreePoseSearchOptions();
  o.samples_per_shell = 0;
  try {
    plan::validate_options(o);
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE);
    EXPECT_NE(std::string(e.what()).find("samples_per_shell"), std::string::npos);
  }
}

}  // namespace
