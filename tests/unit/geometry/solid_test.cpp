// Closed-mesh detection and point-in-solid tests (the volume half of collision checking).
#include "geometry/solid.hpp"

#include <gtest/gtest.h>

#include <random>

#include "geometry/mesh_files.hpp"

namespace {

// The box [0,sx]x[0,sy]x[0,sz]; `unwelded` repeats the corners per triangle, as STL does.
dp::Mesh box_mesh(double sx, double sy, double sz, bool unwelded = false, size_t drop = 0) {
  const testfiles::Box b = testfiles::make_box(sx, sy, sz);
  std::vector<double> v;
  std::vector<uint32_t> idx;
  for (size_t t = drop; t < b.triangles.size(); ++t)
    for (uint32_t i : b.triangles[t]) {
      if (unwelded) {
        idx.push_back(static_cast<uint32_t>(v.size() / 3));
        for (int k = 0; k < 3; ++k) v.push_back(b.corners[i][k]);
      } else {
        idx.push_back(i);
      }
    }
  if (!unwelded)
    for (const auto &c : b.corners)
      for (int k = 0; k < 3; ++k) v.push_back(c[k]);
  return dp::mesh_from_arrays(v.data(), v.size() / 3, idx.data(), idx.size() / 3);
}

TEST(Solid, ClosedBoxesWeldedOrNot) {
  EXPECT_TRUE(dp::mesh_is_closed(box_mesh(1, 2, 3)));
  EXPECT_TRUE(dp::mesh_is_closed(box_mesh(1, 2, 3, true)));
  EXPECT_FALSE(dp::mesh_is_closed(box_mesh(1, 2, 3, false, 1)));  // one triangle missing
  EXPECT_FALSE(dp::mesh_is_closed(box_mesh(1, 2, 3, true, 2)));
}

TEST(Solid, PointsInsideAndOutsideABox) {
  const dp::Mesh m = box_mesh(1, 2, 3, true);
  EXPECT_TRUE(dp::point_inside_closed_mesh(m, {0.5, 1, 1.5}));
  EXPECT_TRUE(dp::point_inside_closed_mesh(m, {0.01, 0.01, 0.01}));
  EXPECT_FALSE(dp::point_inside_closed_mesh(m, {1.01, 1, 1.5}));
  EXPECT_FALSE(dp::point_inside_closed_mesh(m, {-5, -5, -5}));
  // Random points against the exact answer, including points whose rays pass near edges.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.5, 3.5);
  int wrong = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const bool inside = p.x() > 0 && p.x() < 1 && p.y() > 0 && p.y() < 2 && p.z() > 0 && p.z() < 3;
    wrong += dp::point_inside_closed_mesh(m, p) != inside;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(Solid, OneProbePerComponent) {
  const dp::Mesh one = box_mesh(1, 1, 1, true);
  const auto probes = dp::component_probes(one);
  ASSERT_EQ(probes.size(), 1u);
  EXPECT_TRUE(probes[0].min.isApprox(Eigen::Vector3d::Zero()));
  EXPECT_TRUE(probes[0].max.isApprox(Eigen::Vector3d::Ones()));
}

}  // namespace
