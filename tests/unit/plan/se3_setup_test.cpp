// The SE(3) setup: distance weighting, conversions, option checks, and the motion
// validator's resolution in metres and radians, checked against recorded poses.
#include "plan/se3_setup.hpp"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <random>

#include "core/error.hpp"
#include "path_check.hpp"
#include "plan/se3_motion_validator.hpp"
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

// The corners of a box of half extents h (its radius about the origin is |h|).
std::vector<Eigen::Vector3d> corners(const Eigen::Vector3d &h) {
  std::vector<Eigen::Vector3d> c;
  for (int k = 0; k < 8; ++k)
    c.emplace_back(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z());
  return c;
}

// Sorts the checked poses of an edge from A by their parameter along it and returns the
// largest motion of a box corner (half extents h) between consecutive ones, A first.
double largest_corner_step(const Eigen::Isometry3d &A,
                           std::vector<std::pair<double, Eigen::Isometry3d>> &along,
                           const Eigen::Vector3d &h) {
  std::sort(along.begin(), along.end(),
            [](const auto &x, const auto &y) { return x.first < y.first; });
  Eigen::Isometry3d prev = A;
  double worst = 0;
  for (const auto &[t, T] : along) {
    for (const Eigen::Vector3d &p : corners(h)) worst = std::max(worst, (T * p - prev * p).norm());
    prev = T;
  }
  return worst;
}

TEST(Se3MotionValidator, NoPointOfThePartMovesMoreThanTheResolutionBetweenCheckedPoses) {
  // A part of radius R = |h| = 0.0906 m (a corner 89 mm out, as in the issue): checked
  // poses so close that no corner moves more than 0.1 mm between two of them.
  const Eigen::Vector3d h(0.05, 0.075, 0.0075);
  plan::Se3Options o = open_box();
  o.part_radius = h.norm();
  o.rotation_length = 0.03;  // the planning distance's L does not change the bound
  std::mt19937 rng(17);
  for (int c = 0; c < 60; ++c) {
    Recorder rec;
    plan::Se3Setup setup(o, rec.fn());
    const Eigen::Isometry3d A = random_pose(rng, 0.05);
    Eigen::Isometry3d B = random_pose(rng, 0.05);
    if (c % 3 == 0) B.linear() = A.linear();            // pure translation
    if (c % 3 == 1) B.translation() = A.translation();  // pure rotation
    ASSERT_TRUE(setup.check_motion(A, B));
    // Order the checked poses along the edge by their parameter (position or angle).
    std::vector<std::pair<double, Eigen::Isometry3d>> along;
    const double dt = (B.translation() - A.translation()).norm(), dr = test::rotation_angle(A, B);
    for (const auto &T : rec.poses) {
      const double t = dt > 0 ? (T.translation() - A.translation()).norm() / dt
                              : test::rotation_angle(A, T) / dr;
      along.push_back({t, T});
    }
    const double worst = largest_corner_step(A, along, h);
    EXPECT_TRUE(along.back().second.isApprox(B, 1e-9)) << "the end pose is checked";
    EXPECT_GT(along.front().first, 0.0) << "the start pose is not re-checked";
    EXPECT_LE(worst, o.resolution + 1e-12) << c;
    // And no more poses than the bound needs.
    const std::size_t need = static_cast<std::size_t>(
        std::max(1.0, std::ceil((dt + o.part_radius * dr) / o.resolution)));
    EXPECT_EQ(rec.poses.size(), need) << c;
    EXPECT_EQ(setup.validity_calls(), need);
  }
}

TEST(Se3MotionValidator, APartBoxBoundsARotationByTheRadiusAboutItsAxis) {
  // A key 150 mm long and 28 mm wide: rolled about its own axis its corners sweep
  // 14.6 mm of radius, not 75 mm. The checked poses thin out accordingly, and still no
  // corner moves more than the resolution between two of them, on any edge.
  const Eigen::Vector3d h(0.075, 0.014, 0.004);
  plan::Se3Options o = open_box();
  o.part_radius = h.norm();
  o.part_min = -h;
  o.part_max = h;
  const double about_x = std::hypot(h.y(), h.z());
  EXPECT_NEAR(plan::radius_about(o, Eigen::Vector3d::UnitX()), about_x, 1e-15);
  EXPECT_NEAR(plan::radius_about(o, Eigen::Vector3d::UnitZ()), std::hypot(h.x(), h.y()), 1e-15);
  plan::Se3Options no_box = o;
  no_box.part_min = no_box.part_max = Eigen::Vector3d::Zero();
  EXPECT_EQ(plan::radius_about(no_box, Eigen::Vector3d::UnitX()), h.norm());
  std::mt19937 rng(5);
  for (int c = 0; c < 40; ++c) {
    Recorder rec;
    plan::Se3Setup setup(o, rec.fn());
    const Eigen::Isometry3d A = random_pose(rng, 0.05);
    Eigen::Isometry3d B = random_pose(rng, 0.05);
    if (c % 2 == 0) {  // a roll about the key's own axis by up to 90 degrees
      B = A;
      B.linear() =
          A.linear() * Eigen::AngleAxisd(0.04 * c, Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    ASSERT_TRUE(setup.check_motion(A, B));
    const double dr = test::rotation_angle(A, B);
    std::vector<std::pair<double, Eigen::Isometry3d>> along;
    for (const auto &T : rec.poses) along.push_back({plan::edge_sweep(A, T, o), T});
    EXPECT_LE(largest_corner_step(A, along, h), o.resolution + 1e-12) << c;
    if (c % 2 == 0 && c > 0) {
      EXPECT_EQ(rec.poses.size(), static_cast<std::size_t>(std::ceil(about_x * dr / o.resolution)))
          << c;
    }
  }
}

TEST(Se3MotionValidator, ResolutionAndOptionalCapsAreConfigurable) {
  Recorder rec;
  plan::Se3Options o = open_box();
  o.resolution = 2e-3;
  o.part_radius = 0.05;
  plan::Se3Setup setup(o, rec.fn());
  EXPECT_TRUE(setup.check_motion(pose(0, 0, 0, 0, 0, 0), pose(0.1, 0, 0, 0, 0, 0)));
  EXPECT_EQ(rec.poses.size(), 50u);  // 100 mm / 2 mm
  rec.poses.clear();
  EXPECT_TRUE(setup.check_motion(pose(0, 0, 0, 0, 0, 0), pose(0, 0, 0, 0, 0, M_PI / 2)));
  EXPECT_EQ(rec.poses.size(), 40u);  // 50 mm x pi/2 = 78.5 mm of corner motion / 2 mm
  // A cap on the rotation per step adds poses where it is tighter.
  o.max_step_rad = 1 * M_PI / 180;
  Recorder capped;
  plan::Se3Setup setup2(o, capped.fn());
  EXPECT_TRUE(setup2.check_motion(pose(0, 0, 0, 0, 0, 0), pose(0, 0, 0, 0, 0, M_PI / 2)));
  EXPECT_EQ(capped.poses.size(), 90u);
}

TEST(Se3MotionValidator, RejectsAnEdgeThatGrazesACornerBetweenCoarseChecks) {
  // A thin post 0.15 mm across at 80 mm from the rotation axis: a 10 degree turn about
  // z sweeps the tip of a 90 mm arm through it. Checked every 0.5 degree (the old rule)
  // the tip jumps 0.79 mm per step and can miss the post; certified at 0.1 mm it cannot.
  const double arm = 0.09, post_angle = 9.5 * 0.5 * M_PI / 180;  // between two 0.5 degree steps
  const Eigen::Vector2d post(0.08 * std::cos(post_angle), 0.08 * std::sin(post_angle));
  auto valid = [&](const Eigen::Isometry3d &T) {
    // The arm is the segment from the origin to (arm, 0, 0) in the part frame.
    const Eigen::Vector3d tip = T * Eigen::Vector3d(arm, 0, 0), o = T.translation();
    const Eigen::Vector2d a(o.x(), o.y()), b(tip.x(), tip.y());
    const double t = std::clamp((post - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    return (a + t * (b - a) - post).norm() > 0.075e-3;
  };
  plan::Se3Options coarse = open_box();
  coarse.resolution = 1.0;  // effectively off: only the old caps
  coarse.max_step_m = 0.5e-3;
  coarse.max_step_rad = 0.5 * M_PI / 180;
  coarse.part_radius = arm;
  plan::Se3Setup old_rule(coarse, valid);
  const Eigen::Isometry3d A = pose(0, 0, 0, 0, 0, 0), B = pose(0, 0, 0, 0, 0, 10 * M_PI / 180);
  ASSERT_TRUE(valid(A) && valid(B));
  EXPECT_TRUE(old_rule.check_motion(A, B)) << "the coarse rule misses the post (the bug)";
  plan::Se3Options fine = open_box();
  fine.part_radius = arm;  // default resolution 0.1 mm
  plan::Se3Setup certified(fine, valid);
  EXPECT_FALSE(certified.check_motion(A, B));
}

TEST(Se3MotionValidator, ClearanceMarginHoldsAlongTheWholeEdge) {
  // A wall at x = 0.05; the part is a point (radius 0): clearance = 0.05 - x.
  plan::Se3Options o = open_box();
  o.part_radius = 0.01;
  Recorder rec;
  // The least a clearance function may answer (no more than the cap): the certification
  // must hold on it.
  auto clearance = [&](const Eigen::Isometry3d &T, double cap) {
    rec.poses.push_back(T);
    return std::min(cap, std::max(0.0, 0.05 - T.translation().x()));
  };
  plan::Se3Setup setup(
      o, [](const Eigen::Isometry3d &T) { return T.translation().x() < 0.05; }, clearance);
  // Up to 1 mm before the wall: keeps a 0.5 mm margin; up to 0.3 mm before: does not.
  EXPECT_TRUE(
      setup.check_motion_clear(pose(-0.1, 0, 0, 0, 0, 0), pose(0.049, 0, 0, 0, 0, 0), 0.5e-3));
  // Far from the wall the steps are long (conservative advancement), not 0.1 mm.
  EXPECT_LT(rec.poses.size(), 100u);
  EXPECT_FALSE(
      setup.check_motion_clear(pose(-0.1, 0, 0, 0, 0, 0), pose(0.0497, 0, 0, 0, 0, 0), 0.5e-3));
  EXPECT_TRUE(setup.check_motion(pose(-0.1, 0, 0, 0, 0, 0), pose(0.0497, 0, 0, 0, 0, 0)));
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
  EXPECT_GT(x, 0.05 - 0.1e-3 - 1e-9);  // within one step (the 0.1 mm resolution) of the wall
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
