// Task constraints (rotation ranges, locked axes): checks and projection, sampling inside
// them, guided planning that keeps every state inside them, the repair of tracker-like
// key poses (projection, neighbours, search), and bad constraints rejected.
#include "geometry/task_constraints.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <memory>

#include "core/error.hpp"
#include "path_check.hpp"
#include "plan/constrained_sampler.hpp"
#include "plan/guided_planner.hpp"
#include "plan/key_pose_repair.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;
using dp::test::pose;

constexpr double kDeg = M_PI / 180;

// What an insertion allows: y locked, roll and yaw within 2 degrees, pitch free in a range.
TaskConstraints insertion_constraints() {
  TaskConstraints c;
  c.locked[1] = true;  // y
  c.rotation_bounded = {true, true, true};
  c.rpy_min = {-2 * kDeg, -20 * kDeg, -2 * kDeg};
  c.rpy_max = {2 * kDeg, 20 * kDeg, 2 * kDeg};
  return c;
}

TEST(TaskConstraints, ViolationsNameTheAxisAndProjectionFixesThem) {
  const Eigen::Isometry3d start = pose(0.1, 0.02, 0.3, 0, 10 * kDeg, 0);
  const ConstraintFrame f(insertion_constraints(), start);
  EXPECT_EQ(f.violation(start), "");
  // Relative to the start's own axes: 15 more degrees of pitch is allowed.
  EXPECT_EQ(f.violation(pose(0.2, 0.02, 0.1, 0, 25 * kDeg, 0)), "");
  const Eigen::Isometry3d drifted = pose(0.2, 0.023, 0.1, 0, 10 * kDeg, 0);
  EXPECT_NE(f.violation(drifted).find("y is locked"), std::string::npos) << f.violation(drifted);
  Eigen::Isometry3d wobbly = start;
  wobbly.linear() = start.linear() * rpy_to_matrix(3 * kDeg, 0, -4 * kDeg);
  EXPECT_NE(f.violation(wobbly).find("roll"), std::string::npos) << f.violation(wobbly);
  const Eigen::Isometry3d p = f.project(drifted);
  EXPECT_EQ(f.violation(p), "");
  EXPECT_DOUBLE_EQ(p.translation().y(), 0.02);
  EXPECT_DOUBLE_EQ(p.translation().x(), 0.2);
  const Eigen::Isometry3d q = f.project(wobbly);
  EXPECT_EQ(f.violation(q), "");
  const Eigen::Vector3d rpy = f.relative_rpy(q);
  EXPECT_NEAR(rpy[0], 2 * kDeg, 1e-9);
  EXPECT_NEAR(rpy[2], -2 * kDeg, 1e-9);
  // Frame "scene": the same ranges about the scene's axes.
  TaskConstraints s = insertion_constraints();
  s.frame = TaskConstraints::Frame::scene;
  const ConstraintFrame g(s, start);
  EXPECT_EQ(g.violation(pose(0, 0.02, 0, 0, 19 * kDeg, 0)), "");
  EXPECT_NE(g.violation(pose(0, 0.02, 0, 0, 21 * kDeg, 0)), "");
}

TEST(TaskConstraints, BadRangesAreRejectedWithTheAxisNamed) {
  TaskConstraints c;
  c.rotation_bounded[2] = true;
  c.rpy_min[2] = 0.5;
  c.rpy_max[2] = 0.1;
  try {
    c.validate();
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE);
    EXPECT_NE(std::string(e.what()).find("yaw"), std::string::npos) << e.what();
  }
  c.rpy_min[2] = -0.1;
  c.rpy_max[2] = NAN;
  try {
    c.validate();
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_NOT_FINITE);
  }
  c.rotation_bounded = {false, true, false};
  c.rpy_min[1] = -2.0;  // pitch beyond -90 degrees
  c.rpy_max[1] = 0.0;
  try {
    c.validate();
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE);
    EXPECT_NE(std::string(e.what()).find("pitch"), std::string::npos) << e.what();
  }
}

TEST(ConstrainedSampler, SamplesStayInsideAndCoverTheRanges) {
  plan::Se3Options o;
  o.position_min = {-0.1, -0.1, -0.1};
  o.position_max = {0.1, 0.1, 0.1};
  const Eigen::Isometry3d start = pose(0.01, 0.03, 0, 0.2, 0, 0);
  o.constraints = std::make_shared<ConstraintFrame>(insertion_constraints(), start);
  plan::Se3Setup setup(o, [](const Eigen::Isometry3d &) { return true; });
  setup.seed_samplers(5);
  const auto sampler = setup.space()->allocStateSampler();
  ompl::base::ScopedState<> s(setup.space()), near(setup.space());
  plan::write_pose(start, near.get());
  double pitch_lo = 1, pitch_hi = -1;
  for (int i = 0; i < 2000; ++i) {
    if (i % 3 == 0)
      sampler->sampleUniform(s.get());
    else if (i % 3 == 1)
      sampler->sampleUniformNear(s.get(), near.get(), 0.05);
    else
      sampler->sampleGaussian(s.get(), near.get(), 0.02);
    const Eigen::Isometry3d T = plan::pose_of(s.get());
    ASSERT_EQ(o.constraints->violation(T), "") << i;
    EXPECT_TRUE(setup.is_valid(T));
    const double p = o.constraints->relative_rpy(T)[1];
    pitch_lo = std::min(pitch_lo, p);
    pitch_hi = std::max(pitch_hi, p);
  }
  EXPECT_LT(pitch_lo, -18 * kDeg);
  EXPECT_GT(pitch_hi, 18 * kDeg);
}

// The slot world's bar lies down about x (roll) instead of y, so the constraints of an
// insertion apply: y locked at 0, pitch and yaw within 2 degrees, roll in [-5, 95] deg.
struct RolledSlot {
  test::SlotWorld world;
  TaskConstraints constraints;
  std::vector<plan::Candidate> demo;  // tracker-like: y drift, yaw wobble, poses in collision
  std::vector<Eigen::Isometry3d> demo_poses;

  RolledSlot() {
    world.slot_half_width = 0.06;
    constraints.locked[1] = true;
    constraints.rotation_bounded = {true, true, true};
    constraints.rpy_min = {-5 * kDeg, -2 * kDeg, -2 * kDeg};
    constraints.rpy_max = {95 * kDeg, 2 * kDeg, 2 * kDeg};
    auto add = [&](double x, double roll) {
      const std::size_t i = demo.size();
      const double drift = 0.003 * i / 40.0, wobble = 3 * kDeg * std::sin(0.4 * i);
      demo.push_back({pose(x, drift, 0.0, roll, 0, wobble), i / 30.0, i});
      demo_poses.push_back(demo.back().pose);
    };
    for (int i = 0; i < 10; ++i) add(-0.12 + 0.002 * i, M_PI / 2 * i / 9.0);
    for (int i = 1; i <= 20; ++i) add(-0.10 + 0.2 * i / 21.0, M_PI / 2);
    for (int i = 0; i < 10; ++i) add(0.10 + 0.002 * i, M_PI / 2 * (9 - i) / 9.0);
  }
  plan::Se3Options options() const {
    plan::Se3Options o = world.options();
    o.part_radius = world.bar_half.norm();
    o.constraints = std::make_shared<ConstraintFrame>(constraints, world.start());
    return o;
  }
};

TEST(ConstrainedPlanning, EveryStateOfThePathSatisfiesTheConstraints) {
  const RolledSlot s;
  int colliding = 0;
  for (const auto &c : s.demo) colliding += !s.world.valid(c.pose);
  std::printf("[ measured ] rolled slot demonstration: %d of %zu poses collide\n", colliding,
              s.demo.size());
  for (std::uint64_t seed = 0; seed < 4; ++seed) {
    plan::Se3Setup setup(s.options(), s.world.validity());
    plan::GuidedRequest q;
    q.start = s.world.start();
    q.goal = s.world.goal();
    q.candidates = {s.demo[19], s.demo[10], s.demo[29]};
    for (const auto &c : s.demo) q.candidates.push_back(c);
    q.demonstration = s.demo_poses;
    q.seed = seed;
    q.checks_per_second = 1e5;
    q.max_checks = 5000000;
    const plan::GuidedResult r = plan::plan_guided(setup, q);
    ASSERT_EQ(r.status, plan::PlanStatus::solved) << r.message;
    for (const auto &paths : {r.raw_path, r.path})
      for (std::size_t i = 0; i < paths.size(); ++i)
        EXPECT_EQ(s.options().constraints->violation(paths[i]), "")
            << "seed " << seed << " pose " << i;
    const auto valid = [&](const Eigen::Isometry3d &T) { return s.world.valid(T); };
    EXPECT_EQ(test::recheck(r.path, valid, 0.05e-3, 0.05 * kDeg), "");
    // Drifted key poses were repaired, and the repair says how and how far.
    for (const auto &k : r.replaced) {
      EXPECT_FALSE(k.method.empty());
      EXPECT_NEAR(k.distance, setup.distance(k.original, k.replacement), 1e-9);
      EXPECT_EQ(s.options().constraints->violation(k.replacement), "");
    }
  }
}

TEST(ConstrainedPlanning, StartOrGoalOutsideTheConstraintsIsReported) {
  const RolledSlot s;
  plan::Se3Setup setup(s.options(), s.world.validity());
  plan::GuidedRequest q;
  q.start = s.world.start();
  q.goal = s.world.goal();
  q.goal.linear() = rpy_to_matrix(0, 0, 5 * kDeg);
  try {
    plan::plan_guided(setup, q);
    FAIL();
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_BOUNDS);
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("yaw"), std::string::npos) << e.what();
  }
}

TEST(KeyPoseRepair, ProjectionComesFirstAndReportsHowFar) {
  const RolledSlot s;
  plan::Se3Setup setup(s.options(), s.world.validity());
  const dp::StopCheck never(dp::SteadyClock::now() + std::chrono::hours(1), {});
  // In the slot, lying down, 3 mm to the side and 3 degrees of yaw: outside the
  // constraints; projected (y = 0, yaw 2 deg) it is free.
  const Eigen::Isometry3d off = pose(0.0, 0.003, 0.0, M_PI / 2, 0, 3 * kDeg);
  ASSERT_FALSE(setup.is_valid(off));
  const plan::KeyPoseRepair r =
      plan::repair_key_pose(setup, off, {}, 0, 1, plan::FreePoseSearchOptions(), never);
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.changed);
  EXPECT_EQ(r.method, "projection into the bounds and constraints");
  EXPECT_NEAR(r.translation_m, 0.003, 1e-9);
  EXPECT_NEAR(r.rotation_rad, 1 * kDeg, 1e-6);
  // Outside the position bounds: projected into them.
  const Eigen::Isometry3d outside = pose(-0.25, 0.0, 0.0, 0, 0, 0);
  const plan::KeyPoseRepair b =
      plan::repair_key_pose(setup, outside, {}, 0, 1, plan::FreePoseSearchOptions(), never);
  ASSERT_TRUE(b.found);
  EXPECT_TRUE(setup.in_bounds(b.pose));
  EXPECT_NEAR(b.translation_m, 0.05, 1e-6);
}

TEST(KeyPoseRepair, ANeighbourOfTheDemonstrationBeatsARandomSearch) {
  test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  const dp::StopCheck never(dp::SteadyClock::now() + std::chrono::hours(1), {});
  // Frame 5 pressed 4 mm into the top of the slot; frames 4 and 6 are free.
  std::vector<Eigen::Isometry3d> demo;
  for (int i = 0; i < 11; ++i) demo.push_back(pose(-0.02 + 0.004 * i, 0, 0, 0, M_PI / 2, 0));
  demo[5].translation().z() += 0.006;
  ASSERT_FALSE(setup.is_valid(demo[5]));
  const plan::KeyPoseRepair r =
      plan::repair_key_pose(setup, demo[5], demo, 5, 1, plan::FreePoseSearchOptions(), never);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.method.rfind("demonstration neighbour", 0), 0u) << r.method;
  EXPECT_TRUE(setup.is_valid(r.pose));
  // Without the demonstration the search still frees it, somewhere nearby.
  const plan::KeyPoseRepair q =
      plan::repair_key_pose(setup, demo[5], {}, 5, 1, plan::FreePoseSearchOptions(), never);
  ASSERT_TRUE(q.found);
  EXPECT_EQ(q.method, "neighbourhood search");
}

}  // namespace
