// The SE(3) setup: distance weighting, conversions, option checks, and the motion
// validator's resolution in metres and radians, checked against recorded poses.
#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <random>

#include "core/error.hpp"
#include "path_check.hpp"
#include "plan/se3_motion_validator.hpp"
#include "plan/se3_setup.hpp"
#include "plan/seeded_sampler.hpp"
#include "slot_world.hpp"

namespace {

using namespace dp;
using dp::test::pose;

plan::Se3Options open_box() {
  plan::Se3Options o;
  o.position_min = {-1, -1, -1};
  o.position_max = {1, 1, 1};
  return o;
}

Eigen::Isometry3d random_pose(std::mt19937 &rng, double extent = 0.9) {
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * extent;
  return T;
}

TEST(Se3Setup, DistanceCountsOneRadianAsRotationLength) {
  plan::Se3Options o = open_box();
  o.rotation_length = 0.07;
  plan::Se3Setup setup(o, [](const Eigen::Isometry3d &) { return true; });
  const auto &si = setup.si();
  ompl::base::State *a = si->allocState(), *b = si->allocState();
  std::mt19937 rng(3);
  for (int i = 0; i < 500; ++i) {
    const Eigen::Isometry3d A = random_pose(rng), B = random_pose(rng);
    plan::write_pose(A, a);
    plan::write_pose(B, b);
    const double expected =
        (A.translation() - B.translation()).norm() + 0.07 * test::rotation_angle(A, B);
    EXPECT_NEAR(si->distance(a, b), expected, 1e-9) << i;
    EXPECT_NEAR(setup.distance(A, B), expected, 1e-9) << i;
  }
  // A pure rotation of 1 rad counts 0.07.
  EXPECT_NEAR(setup.distance(pose(0, 0, 0, 0, 0, 0), pose(0, 0, 0, 1.0, 0, 0)), 0.07, 1e-12);
  si->freeState(a);
  si->freeState(b);
}

TEST(Se3Setup, StatesRoundTrip) {
  plan::Se3Setup setup(open_box(), [](const Eigen::Isometry3d &) { return true; });
  ompl::base::State *s = setup.si()->allocState();
  std::mt19937 rng(5);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Isometry3d T = random_pose(rng);
    plan::write_pose(T, s);
    EXPECT_TRUE(plan::pose_of(s).isApprox(T, 1e-12)) << i;
  }
  setup.si()->freeState(s);
}

TEST(Se3Setup, RejectsBadOptions) {
  auto status_of = [](plan::Se3Options o) {
    try {
      plan::Se3Setup s(o, [](const Eigen::Isometry3d &) { return true; });
    } catch (const Error &e) {
      return e.status();
    }
    return DP_OK;
  };
  plan::Se3Options o = open_box();
  o.position_min.x() = 2;
  EXPECT_EQ(status_of(o), DP_ERR_OUT_OF_RANGE);
  o = open_box();
  o.rotation_length = 0;
  EXPECT_EQ(status_of(o), DP_ERR_OUT_OF_RANGE);
  o = open_box();
  o.max_step_m = -1;
  EXPECT_EQ(status_of(o), DP_ERR_OUT_OF_RANGE);
  o = open_box();
  o.max_step_rad = std::nan("");
  EXPECT_EQ(status_of(o), DP_ERR_NOT_FINITE);
  o = open_box();
  o.position_max.z() = INFINITY;
  EXPECT_EQ(status_of(o), DP_ERR_NOT_FINITE);
  try {
    plan::Se3Setup s(open_box(), plan::PoseValidity());
    FAIL() << "an empty validity function was accepted";
  } catch (const Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_NULL_POINTER);
  }
}

// Records every pose the validator asks about.
struct Recorder {
  std::vector<Eigen::Isometry3d> poses;
  plan::PoseValidity fn() {
    return [this](const Eigen::Isometry3d &T) {
      poses.push_back(T);
      return true;
    };
  }
};

TEST(Se3MotionValidator, ChecksAtMostHalfAMillimetreAndHalfADegreeApart) {
  std::mt19937 rng(17);
  for (int c = 0; c < 60; ++c) {
    Recorder rec;
    plan::Se3Setup setup(open_box(), rec.fn());
    const Eigen::Isometry3d A = random_pose(rng, 0.05);
    Eigen::Isometry3d B = random_pose(rng, 0.05);
    if (c % 3 == 0) B.linear() = A.linear();            // pure translation
    if (c % 3 == 1) B.translation() = A.translation();  // pure rotation
    ASSERT_TRUE(setup.check_motion(A, B));
    // The checked poses, ordered along the edge, with A and B added as the ends.
    std::vector<std::pair<double, Eigen::Isometry3d>> along;
    const double len = (B.translation() - A.translation()).norm() + test::rotation_angle(A, B);
    for (const auto &T : rec.poses) {
      const double t =
          ((T.translation() - A.translation()).norm() + test::rotation_angle(A, T)) / len;
      along.push_back({t, T});
    }
    std::sort(along.begin(), along.end(),
              [](const auto &x, const auto &y) { return x.first < y.first; });
    EXPECT_TRUE(along.back().second.isApprox(B, 1e-9)) << "the end pose is checked";
    EXPECT_GT(along.front().first, 0.0) << "the start pose is not re-checked";
    Eigen::Isometry3d prev = A;
    for (const auto &[t, T] : along) {
      EXPECT_LE((T.translation() - prev.translation()).norm(), 0.5e-3 + 1e-12) << c;
      EXPECT_LE(test::rotation_angle(prev, T), 0.5 * M_PI / 180 + 1e-9) << c;
      prev = T;
    }
    // And no more poses than the resolution needs.
    const double dt = (B.translation() - A.translation()).norm(), dr = test::rotation_angle(A, B);
    const std::size_t need =
        std::max({1.0, std::ceil(dt / 0.5e-3), std::ceil(dr / (0.5 * M_PI / 180))});
    EXPECT_EQ(rec.poses.size(), need) << c;
    EXPECT_EQ(setup.validity_calls(), need);
  }
}

TEST(Se3MotionValidator, ResolutionIsConfigurable) {
  Recorder rec;
  plan::Se3Options o = open_box();
  o.max_step_m = 2e-3;
  o.max_step_rad = 2 * M_PI / 180;
  plan::Se3Setup setup(o, rec.fn());
  EXPECT_TRUE(setup.check_motion(pose(0, 0, 0, 0, 0, 0), pose(0.1, 0, 0, 0, 0, 0)));
  EXPECT_EQ(rec.poses.size(), 50u);  // 100 mm / 2 mm
  rec.poses.clear();
  EXPECT_TRUE(setup.check_motion(pose(0, 0, 0, 0, 0, 0), pose(0, 0, 0, 0, 0, M_PI / 2)));
  EXPECT_EQ(rec.poses.size(), 45u);  // 90 deg / 2 deg
}

TEST(Se3MotionValidator, CatchesAnObstacleThinnerThanTheEdge) {
  // A slab 0.6 mm thick: every edge across it has a checked pose inside.
  auto slab = [](const Eigen::Isometry3d &T) {
    return std::abs(T.translation().x() - 0.0123) > 0.3e-3;
  };
  plan::Se3Setup setup(open_box(), slab);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  for (int i = 0; i < 300; ++i) {
    const Eigen::Isometry3d A = pose(-0.1 + u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
    const Eigen::Isometry3d B = pose(0.1 + u(rng), u(rng), u(rng), u(rng), u(rng), u(rng));
    EXPECT_FALSE(setup.check_motion(A, B)) << i;
    ompl::base::ScopedState<> a(setup.space()), b(setup.space());
    plan::write_pose(A, a.get());
    plan::write_pose(B, b.get());
    EXPECT_FALSE(setup.si()->checkMotion(a.get(), b.get())) << i;  // through OMPL
  }
}

TEST(Se3MotionValidator, LastValidStopsBeforeTheObstacle) {
  auto wall = [](const Eigen::Isometry3d &T) { return T.translation().x() < 0.05; };
  plan::Se3Setup setup(open_box(), wall);
  const auto &si = setup.si();
  ompl::base::State *a = si->allocState(), *b = si->allocState(), *last = si->allocState();
  plan::write_pose(pose(0, 0, 0, 0, 0, 0), a);
  plan::write_pose(pose(0.1, 0, 0, 0, 0, 0), b);
  std::pair<ompl::base::State *, double> lv(last, -1.0);
  EXPECT_FALSE(si->getMotionValidator()->checkMotion(a, b, lv));
  EXPECT_GT(lv.second, 0.49 - 0.006);
  EXPECT_LT(lv.second, 0.5);
  const double x = plan::pose_of(last).translation().x();
  EXPECT_LT(x, 0.05);
  EXPECT_GT(x, 0.05 - 0.5e-3 - 1e-9);  // within one step of the wall
  std::pair<ompl::base::State *, double> no_state(nullptr, -1.0);
  EXPECT_FALSE(si->getMotionValidator()->checkMotion(a, b, no_state));
  EXPECT_DOUBLE_EQ(no_state.second, lv.second);
  plan::write_pose(pose(0.04, 0, 0, 0, 0, 0), b);
  EXPECT_TRUE(si->getMotionValidator()->checkMotion(a, b, lv));
  si->freeState(a);
  si->freeState(b);
  si->freeState(last);
}

TEST(Se3Setup, OutOfBoundsCostsNoValidityCall) {
  Recorder rec;
  plan::Se3Setup setup(open_box(), rec.fn());
  EXPECT_FALSE(setup.is_valid(pose(1.5, 0, 0, 0, 0, 0)));
  EXPECT_TRUE(rec.poses.empty());
  EXPECT_TRUE(setup.is_valid(pose(1.0, -1.0, 0, 0, 0, 0)));  // bounds are inclusive
  EXPECT_EQ(setup.validity_calls(), 1u);
}

TEST(Se3Setup, InterruptEndsALongEdgeCheckEarly) {
  Recorder rec;
  plan::Se3Setup setup(open_box(), rec.fn());
  {
    plan::InterruptScope scope(setup.checker(), [] { return true; });
    EXPECT_FALSE(setup.check_motion(pose(-0.9, 0, 0, 0, 0, 0), pose(0.9, 0, 0, 0, 0, 0)));
    EXPECT_TRUE(setup.checker().interrupted());
  }
  EXPECT_LE(rec.poses.size(), 8u);
  EXPECT_TRUE(setup.check_motion(pose(-0.9, 0, 0, 0, 0, 0), pose(0.9, 0, 0, 0, 0, 0)));
  EXPECT_FALSE(setup.checker().interrupted());
}

TEST(Se3Setup, SimpleSetupPlansWithOurValidator) {
  const test::SlotWorld world;
  plan::Se3Setup setup(world.options(), world.validity());
  auto ss = setup.simple_setup();
  ompl::base::ScopedState<> s(setup.space()), g(setup.space());
  plan::write_pose(pose(-0.15, 0, 0, 0, 0, 0), s.get());
  plan::write_pose(pose(-0.15, 0.1, 0.1, 0, 1.0, 0), g.get());
  ss->setStartAndGoalStates(s, g);
  ss->setPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.si()));
  ASSERT_EQ(ss->solve(2.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
  test::Path path;
  for (const auto *st : ss->getSolutionPath().getStates()) path.push_back(plan::pose_of(st));
  EXPECT_EQ(test::recheck(
                path, [&](const Eigen::Isometry3d &T) { return world.valid(T); }, 0.5e-3,
                0.5 * M_PI / 180),
            "");
}

TEST(SeededStateSampler, SameSeedSameSamplesInsideTheBounds) {
  plan::Se3Setup setup(open_box(), [](const Eigen::Isometry3d &) { return true; });
  const auto *space = setup.space().get();
  ASSERT_TRUE(plan::SeededStateSampler::supports(space));
  plan::SeededStateSampler a(space, 42), b(space, 42), c(space, 43);
  ompl::base::ScopedState<> x(setup.space()), y(setup.space()), z(setup.space());
  int differ = 0;
  double mean_x = 0;
  for (int i = 0; i < 2000; ++i) {
    a.sampleUniform(x.get());
    b.sampleUniform(y.get());
    c.sampleUniform(z.get());
    EXPECT_TRUE(plan::pose_of(x.get()).isApprox(plan::pose_of(y.get()), 0));
    differ += !plan::pose_of(x.get()).isApprox(plan::pose_of(z.get()), 1e-6);
    EXPECT_TRUE(setup.space()->satisfiesBounds(x.get()));
    mean_x += plan::pose_of(x.get()).translation().x() / 2000;
  }
  EXPECT_EQ(differ, 2000);
  EXPECT_NEAR(mean_x, 0.0, 0.05);  // uniform on [-1, 1]: standard error 0.013
  // Near samples stay near.
  ompl::base::ScopedState<> centre(setup.space());
  plan::write_pose(pose(0.2, 0.1, 0, 0.3, 0.2, 0.1), centre.get());
  for (int i = 0; i < 500; ++i) {
    a.sampleUniformNear(x.get(), centre.get(), 0.01);
    EXPECT_LE(
        (plan::pose_of(x.get()).translation() - Eigen::Vector3d(0.2, 0.1, 0)).cwiseAbs().maxCoeff(),
        0.01 + 1e-12);
    // SO(3) component within 0.01 / weight (0.1) of OMPL's half-angle distance: 0.2 rad.
    EXPECT_LE(test::rotation_angle(plan::pose_of(x.get()), plan::pose_of(centre.get())),
              0.2 + 1e-9);
  }
}

TEST(Se3Setup, SamplerStreamsRestartFromTheirSeed) {
  plan::Se3Setup setup(open_box(), [](const Eigen::Isometry3d &) { return true; });
  ompl::base::ScopedState<> x(setup.space()), y(setup.space());
  setup.seed_samplers(9);
  auto s1 = setup.si()->allocStateSampler();
  setup.seed_samplers(9);
  auto s2 = setup.si()->allocStateSampler();
  for (int i = 0; i < 100; ++i) {
    s1->sampleUniform(x.get());
    s2->sampleUniform(y.get());
    EXPECT_TRUE(plan::pose_of(x.get()).isApprox(plan::pose_of(y.get()), 0));
  }
}

}  // namespace
