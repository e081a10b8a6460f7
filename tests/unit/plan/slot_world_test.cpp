// The toy world the planning tests rely on: its box overlap test against a brute-force
// point test, and the facts that make it a narrow passage.
#include "slot_world.hpp"

#include <gtest/gtest.h>

#include <random>

namespace {

using dp::test::Aabb;
using dp::test::pose;

bool inside(const Eigen::Vector3d &p, const Aabb &b) {
  return (p.array() >= b.lo.array()).all() && (p.array() <= b.hi.array()).all();
}

TEST(SlotWorld, BoxOverlapAgreesWithPointSampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Vector3d half(0.1, 0.2, 0.4);
  const Aabb box{{-0.3, -0.2, -0.1}, {0.3, 0.2, 0.1}};
  int overlaps = 0, separated = 0;
  for (int c = 0; c < 3000; ++c) {
    Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
    q.normalize();
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = q.toRotationMatrix();
    T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 0.8;
    // A grid of points of the oriented box: any point inside the AABB proves overlap.
    bool hit = false;
    for (int i = 0; i <= 8 && !hit; ++i)
      for (int j = 0; j <= 8 && !hit; ++j)
        for (int k = 0; k <= 8 && !hit; ++k) {
          const Eigen::Vector3d local(half.x() * (i / 4.0 - 1), half.y() * (j / 4.0 - 1),
                                      half.z() * (k / 4.0 - 1));
          hit = inside(T * local, box);
        }
    const bool sat = dp::test::box_overlaps(T, half, box);
    if (hit) {
      EXPECT_TRUE(sat) << c;
    }
    sat ? ++overlaps : ++separated;
  }
  // Both outcomes occur often, so the check above means something.
  EXPECT_GT(overlaps, 300);
  EXPECT_GT(separated, 300);
}

TEST(SlotWorld, SeparationIsExactForAxisAlignedBoxes) {
  const Aabb box{{0, 0, 0}, {1, 1, 1}};
  const Eigen::Vector3d half(0.5, 0.5, 0.5);
  EXPECT_TRUE(dp::test::box_overlaps(pose(1.499, 0.5, 0.5, 0, 0, 0), half, box));
  EXPECT_FALSE(dp::test::box_overlaps(pose(1.501, 0.5, 0.5, 0, 0, 0), half, box));
  // Rotated 45 degrees about z, the box reaches sqrt(2)/2 along x.
  EXPECT_TRUE(dp::test::box_overlaps(pose(1.70, 0.5, 0.5, 0, 0, M_PI / 4), half, box));
  EXPECT_FALSE(dp::test::box_overlaps(pose(1.72, 0.5, 0.5, 0, 0, M_PI / 4), half, box));
}

TEST(SlotWorld, IsANarrowPassage) {
  const dp::test::SlotWorld w;
  EXPECT_TRUE(w.valid(w.start()));
  EXPECT_TRUE(w.valid(w.goal()));
  EXPECT_FALSE(w.valid(pose(0, 0, 0, 0, 0, 0)));                // upright in the wall
  EXPECT_TRUE(w.valid(pose(0, 0, 0, 0, M_PI / 2, 0)));          // lying along x, in the slot
  EXPECT_TRUE(w.valid(pose(0, 0, 0, M_PI / 2, 0, 0)));          // lying along y, in the slot
  EXPECT_FALSE(w.valid(pose(0, 0, 0.006, 0, M_PI / 2, 0)));     // 6 mm too high
  EXPECT_FALSE(w.valid(pose(0, 0, 0, 0, M_PI / 2 - 0.15, 0)));  // tilted 8.6 degrees
  EXPECT_TRUE(w.valid(pose(0, 0, 0, 0, M_PI / 2 - 0.08, 0)));   // tilted 4.6 degrees
  for (const auto &c : w.demonstration()) EXPECT_TRUE(w.valid(c.pose)) << c.index;
}

}  // namespace
