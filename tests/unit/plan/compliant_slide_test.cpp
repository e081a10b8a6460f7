// The compliant slide: a square peg and a square tube with 0.3 mm of play a side, as box
// meshes (box test for collisions) and as plain triangles (pair test). The slide turns
// the peg square before it enters, slides along a wall when the target lies inside it,
// stops short of a closed end, and every edge it returns is free when re-checked at a
// tenth of the planner's resolution.
#include "plan/compliant_slide.hpp"

#include <gtest/gtest.h>

#include "core/pose.hpp"
#include "geometry/collision_world.hpp"
#include "geometry/mesh.hpp"

namespace {

using Eigen::Isometry3d;
using Eigen::Vector3d;

// A closed box mesh [lo, hi] (12 triangles, outward).
std::shared_ptr<const dp::Mesh> box(const Vector3d &lo, const Vector3d &hi) {
  std::vector<double> v;
  for (int i = 0; i < 8; ++i) {
    v.push_back(i & 1 ? hi.x() : lo.x());
    v.push_back(i & 2 ? hi.y() : lo.y());
    v.push_back(i & 4 ? hi.z() : lo.z());
  }
  const std::vector<uint32_t> idx = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                     2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return std::make_shared<const dp::Mesh>(dp::mesh_from_arrays(v.data(), 8, idx.data(), 12));
}

constexpr double kHalfLength = 0.04, kHalfSide = 0.01, kPlay = 3e-4, kWall = 5e-3;
constexpr double kTubeLength = 0.1;

// Four walls along x from 0 to kTubeLength; `closed`: an end wall at kTubeLength.
std::vector<dp::WorldObstacle> tube(bool closed) {
  const double in = kHalfSide + kPlay, out = in + kWall;
  std::vector<dp::WorldObstacle> o = {
      {"top", box({0, -out, in}, {kTubeLength, out, out}), Isometry3d::Identity()},
      {"bottom", box({0, -out, -out}, {kTubeLength, out, -in}), Isometry3d::Identity()},
      {"left", box({0, in, -in}, {kTubeLength, out, in}), Isometry3d::Identity()},
      {"right", box({0, -out, -in}, {kTubeLength, -in, in}), Isometry3d::Identity()}};
  if (closed)
    o.push_back({"end", box({kTubeLength, -out, -out}, {kTubeLength + kWall, out, out}),
                 Isometry3d::Identity()});
  return o;
}

Isometry3d at(double x, double y = 0, double yaw = 0) {
  Isometry3d T = Isometry3d::Identity();
  T.linear() = dp::rpy_to_matrix(0, 0, yaw);
  T.translation() = Vector3d(x, y, 0);
  return T;
}

struct PegInTube {
  explicit PegInTube(bool closed, bool box_test = true)
      : world(tube(closed),
              box(Vector3d(-kHalfLength, -kHalfSide, -kHalfSide),
                  Vector3d(kHalfLength, kHalfSide, kHalfSide)),
              Isometry3d::Identity(), box_test),
        setup(options(1e-4), validity(), clearance()),
        fine(options(1e-5), validity(), clearance()) {
    setup.checker().set_near_points(
        [this](const Isometry3d &T, double reach, std::vector<dp::NearPoints> &out) {
          return world.near_points(T, reach, 256, out);
        });
  }
  static dp::plan::Se3Options options(double resolution) {
    dp::plan::Se3Options o;
    o.position_min = Vector3d(-0.2, -0.05, -0.05);
    o.position_max = Vector3d(0.2, 0.05, 0.05);
    o.rotation_length = o.part_radius = Vector3d(kHalfLength, kHalfSide, kHalfSide).norm();
    o.resolution = resolution;
    return o;
  }
  dp::plan::PoseValidity validity() const {
    return [this](const Isometry3d &T) { return world.first_collision(T) < 0; };
  }
  dp::plan::PoseClearance clearance() const {
    return [this](const Isometry3d &T, double cap) { return world.clearance(T, cap); };
  }
  // Every edge re-checked at 0.01 mm, by the discrete rule (no clearance function).
  ::testing::AssertionResult path_free(const dp::plan::Path &p) const {
    dp::plan::Se3Options o = options(1e-5);
    dp::plan::Se3Setup plain(o, validity());
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
      if (!plain.check_motion(p[i], p[i + 1]))
        return ::testing::AssertionFailure()
               << "edge " << i << " of " << p.size() - 1 << " collides";
    return ::testing::AssertionSuccess();
  }

  dp::CollisionWorld world;
  dp::plan::Se3Setup setup, fine;
};

dp::StopCheck no_stop() {
  return dp::StopCheck(dp::SteadyClock::now() + std::chrono::seconds(60), {});
}

TEST(CompliantSlide, TurnsThePegSquareBeforeItEnters) {
  for (const bool box_test : {true, false}) {
    SCOPED_TRACE(box_test ? "box test" : "triangle pairs");
    PegInTube s(false, box_test);
    // Outside, turned 3 degrees: its front corners stand 1.8 mm beyond the opening.
    const Isometry3d from = at(-0.05, 0, 3 * M_PI / 180), target = at(0.06);
    ASSERT_TRUE(s.setup.is_valid(from));
    ASSERT_TRUE(s.setup.is_valid(target));
    ASSERT_FALSE(s.setup.check_motion(from, target));  // it turns too late on the way
    const dp::plan::SlideResult r = dp::plan::slide_toward(s.setup, from, target, no_stop());
    EXPECT_TRUE(r.reached) << r.why << " after " << r.path.size() << " poses, at "
                           << r.path.back().translation().transpose() << " yaw "
                           << std::atan2(r.path.back().linear()(1, 0),
                                         r.path.back().linear()(0, 0)) *
                                  180 / M_PI;
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_TRUE(r.path.front().isApprox(from, 0));
    EXPECT_TRUE(r.path.back().isApprox(target, 0));
    EXPECT_TRUE(s.path_free(r.path));
  }
}

TEST(CompliantSlide, SlidesAlongTheWallWhenTheTargetIsInIt) {
  PegInTube s(false);
  // Inside, centred; the target 10 mm on and 2 mm into the left wall.
  const Isometry3d from = at(0.045), target = at(0.055, 0.002);
  ASSERT_TRUE(s.setup.is_valid(from));
  ASSERT_FALSE(s.setup.is_valid(target));
  const dp::plan::SlideResult r = dp::plan::slide_toward(s.setup, from, target, no_stop());
  EXPECT_FALSE(r.reached);
  EXPECT_FALSE(r.stopped);
  const Vector3d end = r.path.back().translation();
  EXPECT_GT(end.x(), 0.0545) << r.why;  // the motion along the tube happened
  EXPECT_LE(std::abs(end.y()), kPlay);  // and stayed in it
  EXPECT_TRUE(s.path_free(r.path));
}

TEST(CompliantSlide, StopsShortOfAClosedEnd) {
  PegInTube s(true);
  const Isometry3d from = at(0.045), target = at(kTubeLength);  // half the peg in the end wall
  const dp::plan::SlideResult r = dp::plan::slide_toward(s.setup, from, target, no_stop());
  EXPECT_FALSE(r.reached);
  const double front = r.path.back().translation().x() + kHalfLength;
  EXPECT_LT(front, kTubeLength);
  EXPECT_GT(front, kTubeLength - 1e-3) << r.why;  // within a millimetre of the wall
  EXPECT_TRUE(s.path_free(r.path));
}

TEST(CompliantSlide, NeedsNearPointsAndHonoursTheStop) {
  PegInTube s(false);
  dp::plan::Se3Setup bare(PegInTube::options(1e-4), s.validity(), s.clearance());
  const dp::plan::SlideResult none = dp::plan::slide_toward(bare, at(0.045), at(0.05), no_stop());
  EXPECT_FALSE(none.reached);
  EXPECT_EQ(none.path.size(), 1u);
  const dp::StopCheck stopped(dp::SteadyClock::now(), {});
  const dp::plan::SlideResult cut = dp::plan::slide_toward(s.setup, at(0.045), at(0.05), stopped);
  EXPECT_FALSE(cut.reached);
  EXPECT_TRUE(cut.stopped);
}

}  // namespace
