// The triangle pair test against FCL on the project's CAD-like meshes (one closed shell,
// large thin triangles): the same collisions and the same distances, near contact and
// far from it, with and without a hint, capped by `best` as documented.
#include "geometry/triangle_pairs.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <random>

#include "geometry/fcl_bvh.hpp"
#include "geometry/mesh.hpp"

namespace {

using dp::Isometry;

std::shared_ptr<const dp::Mesh> scene_mesh(const std::string &scene, const std::string &file) {
  const std::string path =
      std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/" + scene + "/" + file;
  return std::make_shared<const dp::Mesh>(dp::load_mesh(path, 1.0, 0));
}

Isometry random_pose(std::mt19937_64 &rng, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi,
                     double tilt) {
  std::uniform_real_distribution<double> u(0, 1);
  Isometry T = Isometry::Identity();
  T.translation() = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), u(rng)));
  T.linear() =
      dp::rpy_to_matrix(tilt * (u(rng) - 0.5), tilt * (u(rng) - 0.5), tilt * (u(rng) - 0.5));
  return T;
}

// Compares both answers with FCL's on n poses; returns how many collided.
int compare_with_fcl(const dp::Mesh &part, const dp::Mesh &obstacle, const Eigen::Vector3d &lo,
                     const Eigen::Vector3d &hi, int n) {
  const auto part_bvh = dp::build_bvh(part), obstacle_bvh = dp::build_bvh(obstacle);
  const dp::PlacedTriangles fixed(obstacle, dp::TriangleGroups(obstacle), Isometry::Identity());
  const dp::TriangleGroups part_groups(part);
  dp::PlacedTriangles moving;
  std::atomic<std::uint64_t> hint{0};
  std::mt19937_64 rng(11);
  int colliding = 0;
  for (int i = 0; i < n; ++i) {
    // Mostly the small tilts of an insertion (near contact), some large ones.
    const Isometry T = random_pose(rng, lo, hi, i % 4 == 0 ? 3.0 : 0.2);
    moving.place(part, part_groups, T);
    fcl::CollisionResultd c;
    fcl::collide(part_bvh.get(), T, obstacle_bvh.get(), Isometry::Identity(),
                 fcl::CollisionRequestd(1, false), c);
    // Half the queries without a hint: the answer must not depend on it.
    std::atomic<std::uint64_t> *h = i % 2 ? &hint : nullptr;
    EXPECT_EQ(dp::triangle_pairs_touch(moving, fixed, h), c.isCollision()) << "pose " << i;
    colliding += c.isCollision();
    if (c.isCollision()) continue;
    fcl::DistanceResultd d;
    fcl::distance(part_bvh.get(), T, obstacle_bvh.get(), Isometry::Identity(),
                  fcl::DistanceRequestd(false), d);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_NEAR(dp::triangle_pairs_distance(moving, fixed, inf, h), d.min_distance, 1e-10)
        << "pose " << i;
    // Capped: `best` itself when nothing is nearer, else the distance.
    const double cap = 1.5 * d.min_distance;
    EXPECT_NEAR(dp::triangle_pairs_distance(moving, fixed, cap, h), d.min_distance, 1e-10);
    EXPECT_EQ(dp::triangle_pairs_distance(moving, fixed, 0.5 * d.min_distance, h),
              0.5 * d.min_distance);
  }
  return colliding;
}

TEST(TrianglePairs, AgreeWithFclOnTheCadLikeL) {
  const auto l = scene_mesh("l_insertion_mesh", "L.stl");
  const auto g = scene_mesh("l_insertion_mesh", "G.stl");
  // L's origin over and in G's groove (x 0 .. 120, y +-10.35, z 0 .. 5.9 mm).
  const int n = 3000;
  const int colliding = compare_with_fcl(*l, *g, {0.045, -0.002, 0.0}, {0.075, 0.002, 0.012}, n);
  EXPECT_GT(colliding, n / 10);
  EXPECT_LT(colliding, 9 * n / 10);
}

TEST(TrianglePairs, AgreeWithFclOnTheRolledTenon) {
  const auto tenon = scene_mesh("tenon_rolled", "tenon.stl");
  const auto mortise = scene_mesh("tenon_rolled", "mortise_a.stl");
  const Eigen::Vector3d lo = mortise->min - Eigen::Vector3d::Constant(0.01);
  const Eigen::Vector3d hi = mortise->max + Eigen::Vector3d::Constant(0.01);
  const int n = 3000;
  const int colliding = compare_with_fcl(*tenon, *mortise, lo, hi, n);
  EXPECT_GT(colliding, n / 20);
  EXPECT_LT(colliding, 19 * n / 20);
}

TEST(TrianglePairs, DegenerateTrianglesNeverCullAPair) {
  // A sliver (three collinear corners) crossing a unit square: no plane to cull with, and
  // the intersection and distance must still be found.
  dp::Mesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  dp::Mesh sliver;
  sliver.vertices = {{0.5, 0.5, -0.5}, {0.5, 0.5, 0.0}, {0.5, 0.5, 0.5}};
  sliver.triangles = {{0, 1, 2}};
  const dp::TriangleGroups sliver_groups(sliver);
  const dp::PlacedTriangles a(square, dp::TriangleGroups(square), Isometry::Identity());
  Isometry up = Isometry::Identity();
  EXPECT_TRUE(dp::triangle_pairs_touch(dp::PlacedTriangles(sliver, sliver_groups, up), a, nullptr));
  up.translation() = Eigen::Vector3d(0, 0, 0.75);
  const double inf = std::numeric_limits<double>::infinity();
  const dp::PlacedTriangles raised(sliver, sliver_groups, up);
  EXPECT_FALSE(dp::triangle_pairs_touch(raised, a, nullptr));
  EXPECT_NEAR(dp::triangle_pairs_distance(raised, a, inf, nullptr), 0.25, 1e-12);
}

TEST(TrianglePairs, AHintFromAnotherMeshIsHarmless) {
  // Hints are indices of an earlier pair; out of range or stale, they only cost a test.
  dp::Mesh square;
  square.vertices = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  square.triangles = {{0, 1, 2}, {0, 2, 3}};
  dp::Mesh far_triangle;
  far_triangle.vertices = {{0, 0, 2}, {1, 0, 2}, {0, 1, 2}};
  far_triangle.triangles = {{0, 1, 2}};
  const dp::PlacedTriangles fixed(square, dp::TriangleGroups(square), Isometry::Identity());
  const dp::PlacedTriangles moving(far_triangle, dp::TriangleGroups(far_triangle),
                                   Isometry::Identity());
  const double inf = std::numeric_limits<double>::infinity();
  for (const std::uint64_t h :
       {std::uint64_t{0}, (std::uint64_t{7} << 32) | 9, ~std::uint64_t{0}}) {
    std::atomic<std::uint64_t> hint{h};
    EXPECT_FALSE(dp::triangle_pairs_touch(moving, fixed, &hint));
    EXPECT_NEAR(dp::triangle_pairs_distance(moving, fixed, inf, &hint), 2.0, 1e-12);
  }
}

}  // namespace
