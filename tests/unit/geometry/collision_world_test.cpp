// Collision world: exact answers on unit cubes, rotated cases, the broad phase never
// changing an answer, and concurrent queries matching sequential ones.
#include "geometry/collision_world.hpp"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include "geometry/fcl_bvh.hpp"
#include "geometry/mesh_files.hpp"

namespace {

using dp::Isometry;

// A cube of side `side` centred on the origin.
std::shared_ptr<const dp::Mesh> cube(double side = 1.0) {
  const testfiles::Box b = testfiles::make_box(side, side, side);
  std::vector<double> v;
  for (const auto &c : b.corners)
    for (int k = 0; k < 3; ++k) v.push_back(c[k] - side / 2);
  std::vector<uint32_t> idx;
  for (const auto &t : b.triangles) idx.insert(idx.end(), t.begin(), t.end());
  return std::make_shared<const dp::Mesh>(dp::mesh_from_arrays(v.data(), 8, idx.data(), 12));
}

Isometry at(double x, double y = 0, double z = 0, double yaw = 0, double pitch = 0,
            double roll = 0) {
  Isometry T = Isometry::Identity();
  T.linear() = dp::rpy_to_matrix(roll, pitch, yaw);
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

dp::CollisionWorld one_cube_world() {
  return dp::CollisionWorld({{"block", cube(), Isometry::Identity()}}, cube(),
                            Isometry::Identity());
}

TEST(CollisionWorld, CubesApartOverlappingAndNearlyTouching) {
  const dp::CollisionWorld w = one_cube_world();
  for (double gap : {0.5, 0.1, 1e-3, 1e-6}) {
    SCOPED_TRACE(gap);
    EXPECT_EQ(w.first_collision(at(1 + gap)), -1);
    const dp::DistanceQuery q = w.distance(at(1 + gap));
    EXPECT_FALSE(q.colliding);
    EXPECT_EQ(q.obstacle, 0);
    EXPECT_NEAR(q.distance, gap, 1e-9);
    // Face to face: the points are not unique, but their x and their separation are.
    EXPECT_NEAR(q.point_object.x(), 0.5 + gap, 1e-9);
    EXPECT_NEAR(q.point_obstacle.x(), 0.5, 1e-9);
    EXPECT_NEAR((q.point_object - q.point_obstacle).norm(), gap, 1e-9);
  }
  for (double depth : {1e-6, 0.1, 0.5, 0.99}) {
    SCOPED_TRACE(depth);
    EXPECT_EQ(w.first_collision(at(1 - depth)), 0);
    const dp::DistanceQuery q = w.distance(at(1 - depth));
    EXPECT_TRUE(q.colliding);
    EXPECT_EQ(q.obstacle, 0);
    EXPECT_EQ(q.distance, 0.0);
    EXPECT_TRUE(q.point_object.hasNaN() && q.point_obstacle.hasNaN());
  }
  // Apart along other axes and diagonally (corner to corner: sqrt(3) * 0.2).
  EXPECT_NEAR(w.distance(at(0, -1.3)).distance, 0.3, 1e-9);
  EXPECT_NEAR(w.distance(at(0, 0, 1.25)).distance, 0.25, 1e-9);
  EXPECT_NEAR(w.distance(at(1.2, 1.2, 1.2)).distance, std::sqrt(3.0) * 0.2, 1e-9);
}

TEST(CollisionWorld, ExactlyTouchingFacesCountAsCollision) {
  // Coplanar faces that meet: FCL's triangle test is inclusive, and so is the broad phase.
  const dp::CollisionWorld w = one_cube_world();
  EXPECT_EQ(w.first_collision(at(1.0)), 0);
  EXPECT_EQ(w.first_collision(at(0, 1.0)), 0);
  EXPECT_EQ(w.first_collision(at(1.0, 1.0, 1.0)), 0);  // corners meet
}

TEST(CollisionWorld, RotatedCubes) {
  const dp::CollisionWorld w = one_cube_world();
  const double h = std::sqrt(0.5);  // half diagonal of a unit square
  // Object turned 45 deg about z: its vertical edge points at the obstacle's face.
  for (double x : {1.5, 1.3, 0.5 + h + 1e-6}) {
    SCOPED_TRACE(x);
    const dp::DistanceQuery q = w.distance(at(x, 0, 0, M_PI / 4));
    EXPECT_FALSE(q.colliding);
    EXPECT_NEAR(q.distance, x - h - 0.5, 1e-9);
    EXPECT_NEAR(q.point_object.x(), x - h, 1e-9);
    EXPECT_NEAR(q.point_object.y(), 0, 1e-9);
  }
  EXPECT_EQ(w.first_collision(at(0.5 + h - 1e-6, 0, 0, M_PI / 4)), 0);
  EXPECT_EQ(w.first_collision(at(1.05, 0, 0, M_PI / 4)), 0);  // axis-aligned would be free
  EXPECT_EQ(w.first_collision(at(1.05)), -1);

  // Both turned: edge to edge across a gap of x - 2h.
  const dp::CollisionWorld both({{"diamond", cube(), at(0, 0, 0, M_PI / 4)}}, cube(),
                                Isometry::Identity());
  EXPECT_NEAR(both.distance(at(2 * h + 0.2, 0, 0, M_PI / 4)).distance, 0.2, 1e-9);
  EXPECT_EQ(both.first_collision(at(2 * h - 1e-6, 0, 0, M_PI / 4)), 0);

  // Roll then pitch: a cube standing on a corner above the obstacle. Roll 45 deg brings
  // the (1,1,1) diagonal into the xz plane, pitch -atan(sqrt(1/2)) makes it vertical, so
  // the lowest corner sits sqrt(3)/2 below the centre, at x = y = 0.
  const double tilt = std::atan(std::sqrt(0.5));
  const Isometry corner_down = at(0, 0, 0.5 + std::sqrt(0.75) + 0.1, 0, -tilt, M_PI / 4);
  const dp::DistanceQuery q = w.distance(corner_down);
  EXPECT_NEAR(q.distance, 0.1, 1e-9);
  EXPECT_NEAR(q.point_object.z(), 0.6, 1e-9);
  EXPECT_NEAR(q.point_object.head<2>().norm(), 0, 1e-9);
  EXPECT_EQ(w.first_collision(at(0, 0, -0.0999) * corner_down), -1);
  EXPECT_EQ(w.first_collision(at(0, 0, -0.1001) * corner_down), 0);
}

TEST(CollisionWorld, MeshPoseAndObstaclePose) {
  // Object frame 0.25 behind the mesh; obstacle moved to (3, 0, 0) and turned.
  Isometry mesh_pose = at(0.25);
  const dp::CollisionWorld w({{"moved", cube(), at(3, 0, 0, M_PI / 2)}}, cube(), mesh_pose);
  // Mesh centre at 1.25 + 0.25: its face at 2.0, the obstacle's at 2.5.
  EXPECT_NEAR(w.distance(at(1.25)).distance, 0.5, 1e-9);
  EXPECT_EQ(w.first_collision(at(1.8)), 0);   // mesh at 2.05, obstacle face at 2.5
  EXPECT_EQ(w.first_collision(at(1.7)), -1);  // mesh face at 2.45
}

TEST(CollisionWorld, ObstacleOrderNearestAndEmpty) {
  const dp::CollisionWorld w(
      {{"left", cube(), at(-2)}, {"right", cube(), at(2)}, {"far", cube(), at(10)}}, cube(),
      Isometry::Identity());
  EXPECT_EQ(w.obstacle_count(), 3u);
  EXPECT_EQ(w.first_collision(at(0)), -1);
  EXPECT_EQ(w.first_collision(at(1.5)), 1);
  EXPECT_EQ(w.first_collision(at(-1.5)), 0);
  // A long object touching both: the first in insertion order wins.
  const dp::CollisionWorld bar({{"left", cube(), at(-2)}, {"right", cube(), at(2)}}, cube(4.0),
                               Isometry::Identity());
  EXPECT_EQ(bar.first_collision(at(0)), 0);
  EXPECT_EQ(bar.distance(at(0)).obstacle, 0);
  // Nearest obstacle for distance queries.
  dp::DistanceQuery q = w.distance(at(0.3));
  EXPECT_EQ(q.obstacle, 1);
  EXPECT_NEAR(q.distance, 2 - 1 - 0.3, 1e-9);
  q = w.distance(at(-0.6));
  EXPECT_EQ(q.obstacle, 0);
  EXPECT_NEAR(q.distance, 0.4, 1e-9);

  const dp::CollisionWorld none({}, cube(), Isometry::Identity());
  EXPECT_EQ(none.first_collision(at(0)), -1);
  q = none.distance(at(0));
  EXPECT_EQ(q.obstacle, -1);
  EXPECT_TRUE(std::isinf(q.distance));
  EXPECT_TRUE(q.point_object.hasNaN());
}

TEST(CollisionWorld, APartInsideAClosedObstacleCollides) {
  // No surface touches here: FCL alone would call it free; the solid test does not.
  const dp::CollisionWorld w({{"big", cube(4.0), Isometry::Identity()}}, cube(0.5),
                             Isometry::Identity());
  for (const Isometry &pose : {at(0), at(1.2, -1.0, 0.7, 0.3, 0.2, 0.1), at(-1.6, 1.6, 1.6)}) {
    EXPECT_EQ(w.first_collision(pose), 0);
    const dp::DistanceQuery q = w.distance(pose);
    EXPECT_TRUE(q.colliding);
    EXPECT_EQ(q.distance, 0);
  }
  EXPECT_EQ(w.first_collision(at(1.8)), 0);   // piercing the big cube's face
  EXPECT_EQ(w.first_collision(at(2.3)), -1);  // outside, 0.05 from its face
  EXPECT_NEAR(w.distance(at(2.3)).distance, 0.05, 1e-9);
}

TEST(CollisionWorld, AClosedPartEnclosingAnObstacleCollides) {
  const dp::CollisionWorld w({{"small", cube(0.5), Isometry::Identity()}}, cube(4.0),
                             Isometry::Identity());
  EXPECT_EQ(w.first_collision(at(0)), 0);
  EXPECT_EQ(w.first_collision(at(1.0, 0.5, -0.5, 0.4)), 0);
  EXPECT_EQ(w.first_collision(at(4.0)), -1);
}

TEST(CollisionWorld, AnOpenObstacleHasNoInside) {
  // The big cube without its top face (two triangles): a tray, not a solid.
  const testfiles::Box b = testfiles::make_box(4, 4, 4);
  std::vector<double> v;
  for (const auto &c : b.corners)
    for (int k = 0; k < 3; ++k) v.push_back(c[k] - 2);
  std::vector<uint32_t> idx;
  for (const auto &t : b.triangles) {
    bool top = true;
    for (uint32_t i : t) top = top && b.corners[i].z() > 3.9;
    if (!top) idx.insert(idx.end(), t.begin(), t.end());
  }
  ASSERT_EQ(idx.size(), 30u);
  auto tray = std::make_shared<const dp::Mesh>(dp::mesh_from_arrays(v.data(), 8, idx.data(), 10));
  const dp::CollisionWorld w({{"tray", tray, Isometry::Identity()}}, cube(0.5),
                             Isometry::Identity());
  EXPECT_EQ(w.first_collision(at(0)), -1);
  EXPECT_EQ(w.first_collision(at(0, 0, -1.9)), 0);  // through its floor
}

TEST(CollisionWorld, OneComponentInsideIsEnough) {
  // An object of two separate cubes, one inside the obstacle and one far outside it.
  const testfiles::Box b = testfiles::make_box(0.5, 0.5, 0.5);
  std::vector<double> v;
  std::vector<uint32_t> idx;
  for (double shift : {-0.25, 9.75}) {
    const uint32_t base = static_cast<uint32_t>(v.size() / 3);
    for (const auto &c : b.corners)
      for (int k = 0; k < 3; ++k) v.push_back(c[k] + (k == 0 ? shift : -0.25));
    for (const auto &t : b.triangles)
      for (uint32_t i : t) idx.push_back(base + i);
  }
  auto pair = std::make_shared<const dp::Mesh>(dp::mesh_from_arrays(v.data(), 16, idx.data(), 24));
  const dp::CollisionWorld w({{"big", cube(4.0), Isometry::Identity()}}, pair,
                             Isometry::Identity());
  EXPECT_EQ(w.first_collision(at(0)), 0);
  EXPECT_EQ(w.first_collision(at(0, 5)), -1);
}

// Reference answers without the broad phase or the seeded distance bound.
int raw_first_collision(const std::vector<dp::WorldObstacle> &obs, const dp::Mesh &object,
                        const Isometry &pose) {
  const auto obj = dp::build_bvh(object);
  for (size_t i = 0; i < obs.size(); ++i) {
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    fcl::collide(obj.get(), pose, dp::build_bvh(*obs[i].mesh).get(), obs[i].pose, req, res);
    if (res.isCollision()) return static_cast<int>(i);
  }
  return -1;
}

double raw_distance(const std::vector<dp::WorldObstacle> &obs, const dp::Mesh &object,
                    const Isometry &pose) {
  const auto obj = dp::build_bvh(object);
  double best = INFINITY;
  for (const auto &o : obs) {
    fcl::DistanceRequestd req;
    fcl::DistanceResultd res;
    fcl::distance(obj.get(), pose, dp::build_bvh(*o.mesh).get(), o.pose, req, res);
    best = std::min(best, res.min_distance);
  }
  return best;
}

struct RandomScene {
  std::vector<dp::WorldObstacle> obstacles;
  std::shared_ptr<const dp::Mesh> object = cube(0.6);
  std::vector<Isometry> poses;
  explicit RandomScene(size_t n_poses) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1, 1);
    for (int i = 0; i < 6; ++i)
      obstacles.push_back(
          {"o" + std::to_string(i), cube(0.4 + 0.1 * i),
           at(2 * u(rng), 2 * u(rng), 2 * u(rng), 3 * u(rng), 1.5 * u(rng), 3 * u(rng))});
    for (size_t i = 0; i < n_poses; ++i)
      poses.push_back(
          at(2.5 * u(rng), 2.5 * u(rng), 2.5 * u(rng), 3 * u(rng), 1.5 * u(rng), 3 * u(rng)));
  }
};

TEST(CollisionWorld, BroadPhaseAndPruningNeverChangeAnswers) {
  const RandomScene s(1500);
  const dp::CollisionWorld w(s.obstacles, s.object, Isometry::Identity());
  int collisions = 0;
  for (const Isometry &p : s.poses) {
    const int hit = w.first_collision(p);
    ASSERT_EQ(hit, raw_first_collision(s.obstacles, *s.object, p));
    collisions += hit >= 0;
    const dp::DistanceQuery q = w.distance(p);
    if (hit < 0) {
      ASSERT_NEAR(q.distance, raw_distance(s.obstacles, *s.object, p), 1e-12);
      ASSERT_NEAR((q.point_object - q.point_obstacle).norm(), q.distance, 1e-9);
    }
  }
  // Both outcomes must be well represented for the comparison to mean something.
  EXPECT_GT(collisions, 150);
  EXPECT_LT(collisions, 1350);
}

// A cap is a running minimum: the answer is min(cap, clearance), with or without boxes.
TEST(CollisionWorld, ClearanceWithACapIsTheSmallerOfBoth) {
  const RandomScene s(600);
  for (const bool box_test : {true, false}) {
    const dp::CollisionWorld w(s.obstacles, s.object, Isometry::Identity(), box_test);
    int capped = 0;
    for (const Isometry &p : s.poses) {
      const double free = w.clearance(p);
      for (const double cap : {0.0, 0.05, 0.3, 1.0, double(INFINITY)}) {
        // Boxes report their gap 1e-8 below GJK's: a pair just above the cap may
        // lower the uncapped answer below it by that much.
        const double got = w.clearance(p, cap);
        ASSERT_LE(got, cap);
        ASSERT_NEAR(got, std::min(cap, free), box_test ? 1e-8 : 0.0) << cap;
        capped += cap < free;
      }
      ASSERT_EQ(w.clearance(p, NAN), free);  // NaN is no cap
    }
    EXPECT_GT(capped, 300);
  }
}

TEST(CollisionWorld, ConcurrentQueriesMatchSequential) {
  const RandomScene s(3000);
  const dp::CollisionWorld w(s.obstacles, s.object, Isometry::Identity());
  std::vector<int> hits(s.poses.size());
  std::vector<double> dist(s.poses.size());
  for (size_t i = 0; i < s.poses.size(); ++i) {
    hits[i] = w.first_collision(s.poses[i]);
    dist[i] = w.distance(s.poses[i]).distance;
  }
  constexpr int kThreads = 4;
  std::vector<int> mismatches(kThreads, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t)
    threads.emplace_back([&, t] {
      // Each thread walks the poses from a different start so the same pose is queried
      // by several threads at the same moment less predictably.
      for (size_t k = 0; k < s.poses.size(); ++k) {
        const size_t i = (k + t * 997) % s.poses.size();
        if (w.first_collision(s.poses[i]) != hits[i]) ++mismatches[t];
        if (w.distance(s.poses[i]).distance != dist[i]) ++mismatches[t];
      }
    });
  for (auto &th : threads) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(mismatches[t], 0) << "thread " << t;
}

}  // namespace

// near_points: every pair within reach, nearest first, its points on the two surfaces;
// the nearest pair's gap is the clearance; a colliding pose gives none. Box unions and
// plain triangles answer alike.
TEST(CollisionWorld, NearPointsAreTheConstraintsOfAContactStep) {
  for (const bool box_test : {true, false}) {
    SCOPED_TRACE(box_test ? "box test" : "triangle pairs");
    const dp::CollisionWorld w(
        {{"left", cube(), at(-1.0004)}, {"right", cube(), at(1.0007)}, {"far", cube(), at(0, 5)}},
        cube(), Isometry::Identity(), box_test);
    std::vector<dp::NearPoints> near;
    ASSERT_TRUE(w.near_points(Isometry::Identity(), 1e-3, 256, near));
    ASSERT_FALSE(near.empty());
    EXPECT_NEAR(near.front().distance, 4e-4, 1e-9);
    EXPECT_NEAR(near.front().distance, w.clearance(Isometry::Identity()), 1e-8);
    bool left = false, right = false;
    for (std::size_t i = 0; i < near.size(); ++i) {
      const dp::NearPoints &p = near[i];
      if (i > 0) {
        EXPECT_LE(near[i - 1].distance, p.distance);
      }
      EXPECT_NE(p.obstacle, 2);  // 4 m away
      EXPECT_NEAR((p.point_object - p.point_obstacle).norm(), p.distance, 1e-12);
      const double face = p.obstacle == 0 ? -0.5 : 0.5;
      EXPECT_NEAR(p.point_object.x(), face, 1e-12);  // on the object's facing face
      EXPECT_NEAR(p.distance, p.obstacle == 0 ? 4e-4 : 7e-4, 1e-9);
      (p.obstacle == 0 ? left : right) = true;
    }
    EXPECT_TRUE(left && right);
    ASSERT_TRUE(w.near_points(Isometry::Identity(), 5e-4, 256, near));
    for (const dp::NearPoints &p : near) EXPECT_EQ(p.obstacle, 0);  // right is beyond reach
    ASSERT_TRUE(w.near_points(Isometry::Identity(), 1e-3, 3, near));
    EXPECT_EQ(near.size(), 3u);
    EXPECT_FALSE(w.near_points(at(-0.0005), 1e-3, 256, near));  // overlaps the left cube
    EXPECT_TRUE(near.empty());
  }
}
