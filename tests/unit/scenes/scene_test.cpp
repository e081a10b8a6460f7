// The project's own scenes (examples/scenes/, made by scripts/make_scenes.py) are hard and
// feasible, proven through the public C API:
//  - start and goal are valid, and the straight start-to-goal motion collides;
//  - the obvious ways in fail: L dropped into G with its foot horizontal collides at
//    every x along the opening; the level tenon and the upright peg lowered from above
//    collide at every x;
//  - the true path is collision-free when checked densely (at most 0.1 mm and 0.1 degree
//    between checked poses) and keeps a positive clearance;
//  - the demonstration has 100-300 poses at 30 Hz, the true path's times, tremor of the
//    documented size (0.5 mm and 0.5 degree RMS per axis), and some colliding poses.
// Dimensions used here are those of the scenes' README.md files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "demoplan.h"
#include "scene_support.hpp"

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;
constexpr double kMaxStep = 0.1 * kMm;     // dense checks: at most 0.1 mm ...
constexpr double kMaxTurn = 0.1 * kDeg;    // ... and 0.1 degree between checked poses
constexpr double kTremorPos = 0.5 * kMm;   // documented tremor, RMS per axis
constexpr double kTremorRot = 0.5 * kDeg;  // documented tremor, RMS per rotation-vector axis
constexpr double kRate = 30.0;

using namespace scene_test_support;

// Number of intervals so that consecutive checked poses are at most kMaxStep and kMaxTurn
// apart (the position moves uniformly with s, slerp turns uniformly with s).
size_t intervals(const Pose &a, const Pose &b) {
  const double n = std::max(distance(a, b) / kMaxStep, turn_angle(a, b) / kMaxTurn);
  return std::max<size_t>(1, static_cast<size_t>(std::ceil(n)));
}

bool colliding(const dp_scene *scene, const Pose &p) {
  dp_contact c;
  const dp_status st = dp_scene_check_pose(scene, p.data(), &c);
  EXPECT_EQ(st, DP_OK) << dp_last_error();
  return c.colliding != 0;
}

struct Motion {
  size_t checks = 0;
  size_t collisions = 0;
  size_t first_collision_segment = SIZE_MAX;
};

// Checks every pose along the poses' polyline, densely.
Motion check_dense(const dp_scene *scene, const std::vector<Pose> &poses) {
  Motion m;
  for (size_t i = 0; i + 1 < poses.size(); ++i) {
    const size_t n = intervals(poses[i], poses[i + 1]);
    for (size_t k = (i == 0 ? 0 : 1); k <= n; ++k) {
      ++m.checks;
      if (colliding(scene, interpolate(poses[i], poses[i + 1], double(k) / double(n)))) {
        ++m.collisions;
        m.first_collision_segment = std::min(m.first_collision_segment, i);
      }
    }
  }
  return m;
}

std::vector<Pose> demo_poses(const dp_demo *d) {
  std::vector<Pose> out(dp_demo_count(d));
  size_t count = 0;
  EXPECT_EQ(dp_demo_poses(d, out.empty() ? nullptr : out[0].data(), out.size(), &count), DP_OK);
  EXPECT_EQ(count, out.size());
  return out;
}

std::vector<double> demo_times(const dp_demo *d) {
  std::vector<double> out(dp_demo_count(d));
  size_t count = 0;
  EXPECT_EQ(dp_demo_times(d, out.data(), out.size(), &count), DP_OK);
  return out;
}

Pose quat_pose(double x, double y, double z) { return {x, y, z, 1, 0, 0, 0}; }

// --------------------------------------------------------------------------------------
// Every scene
// --------------------------------------------------------------------------------------

struct SceneCase {
  const char *name;
  std::vector<std::string> obstacles;
  const char *object;
};

void PrintTo(const SceneCase &c, std::ostream *os) { *os << c.name; }

class Scene : public ::testing::TestWithParam<SceneCase> {
 protected:
  void SetUp() override {
    const std::string name = GetParam().name;
    ASSERT_EQ(dp_scene_load(scene_file(name, "scene.json").c_str(), &scene_.p), DP_OK)
        << dp_last_error();
    ASSERT_EQ(dp_demo_load_csv(scene_file(name, "true_path.csv").c_str(), &truth_.p), DP_OK)
        << dp_last_error();
    ASSERT_EQ(dp_demo_load_csv(scene_file(name, "demo.csv").c_str(), &demo_.p), DP_OK)
        << dp_last_error();
    ASSERT_EQ(dp_scene_start(scene_.p, start_.data()), DP_OK);
    ASSERT_EQ(dp_scene_goal(scene_.p, goal_.data()), DP_OK);
  }
  SceneHandle scene_;
  DemoHandle truth_, demo_;
  Pose start_{}, goal_{};
};

TEST_P(Scene, LoadsWithItsPartsAndValidStartAndGoal) {
  const SceneCase &c = GetParam();
  ASSERT_EQ(dp_scene_obstacle_count(scene_.p), c.obstacles.size());
  for (size_t i = 0; i < c.obstacles.size(); ++i) {
    EXPECT_STREQ(dp_scene_obstacle_name(scene_.p, i), c.obstacles[i].c_str());
    size_t triangles = 0;
    ASSERT_EQ(dp_scene_obstacle_info(scene_.p, i, nullptr, &triangles), DP_OK);
    EXPECT_GT(triangles, 0u);
    EXPECT_EQ(triangles % 12, 0u) << "meshes are unions of closed boxes";
  }
  EXPECT_STREQ(dp_scene_object_name(scene_.p), c.object);
  EXPECT_EQ(dp_scene_object_triangles(scene_.p) % 12, 0u);
  EXPECT_EQ(dp_scene_validate(scene_.p), DP_OK) << dp_last_error();
  EXPECT_FALSE(colliding(scene_.p, start_));
  EXPECT_FALSE(colliding(scene_.p, goal_));
}

TEST_P(Scene, StraightStartToGoalMotionCollides) {
  const Motion m = check_dense(scene_.p, {start_, goal_});
  EXPECT_GT(m.collisions, 0u) << "the straight motion from start to goal must not be free";
  std::printf("[ %s ] straight start-to-goal: %zu of %zu checked poses collide\n", GetParam().name,
              m.collisions, m.checks);
}

TEST_P(Scene, TruePathRunsFromStartToGoalInsideTheBounds) {
  const std::vector<Pose> path = demo_poses(truth_.p);
  ASSERT_GE(path.size(), 2u);
  EXPECT_LT(distance(path.front(), start_), 1e-8);
  EXPECT_LT(turn_angle(path.front(), start_), 1e-8);
  EXPECT_LT(distance(path.back(), goal_), 1e-8);
  EXPECT_LT(turn_angle(path.back(), goal_), 1e-8);
  double lo[3], hi[3];
  ASSERT_EQ(dp_scene_bounds(scene_.p, lo, hi), DP_OK);
  for (size_t i = 0; i < path.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(path[i][k], lo[k]) << "pose " << i << " axis " << k;
      EXPECT_LE(path[i][k], hi[k]) << "pose " << i << " axis " << k;
    }
}

TEST_P(Scene, TruePathIsCollisionFreeWhenCheckedDensely) {
  const std::vector<Pose> path = demo_poses(truth_.p);
  const Motion m = check_dense(scene_.p, path);
  EXPECT_EQ(m.collisions, 0u) << "first colliding segment: poses " << m.first_collision_segment
                              << " to " << m.first_collision_segment + 1;
  // Dense: never fewer checks than the path's length in 0.1 mm steps.
  double length = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) length += distance(path[i], path[i + 1]);
  EXPECT_GE(double(m.checks), length / kMaxStep);
  std::printf("[ %s ] true path: %zu poses, %.1f mm long, %zu dense checks, all free\n",
              GetParam().name, path.size(), length / kMm, m.checks);
}

TEST_P(Scene, TruePathKeepsAPositiveClearance) {
  // Sliding at zero clearance would count as a collision: the path keeps >= 0.2 mm.
  const std::vector<Pose> path = demo_poses(truth_.p);
  double least = INFINITY;
  for (const Pose &p : path) {
    dp_contact c;
    ASSERT_EQ(dp_scene_distance(scene_.p, p.data(), &c), DP_OK) << dp_last_error();
    EXPECT_EQ(c.colliding, 0);
    least = std::min(least, c.distance);
  }
  EXPECT_GT(least, 0.19 * kMm);
  EXPECT_LT(least, 1.0 * kMm) << "the path should be tight somewhere";
  std::printf("[ %s ] true path: least clearance %.3f mm\n", GetParam().name, least / kMm);
}

TEST_P(Scene, DemoHas100To300PosesAt30HzWithTheTruePathsTimes) {
  const size_t n = dp_demo_count(demo_.p);
  EXPECT_GE(n, 100u);
  EXPECT_LE(n, 300u);
  ASSERT_EQ(dp_demo_count(truth_.p), n);
  EXPECT_EQ(dp_demo_has_times(demo_.p), 1);
  EXPECT_EQ(dp_demo_has_times(truth_.p), 1);
  const std::vector<double> t = demo_times(demo_.p), tt = demo_times(truth_.p);
  for (size_t i = 0; i < n; ++i) {
    EXPECT_NEAR(t[i], double(i) / kRate, 1e-6) << "pose " << i;
    EXPECT_EQ(t[i], tt[i]) << "pose " << i;
  }
}

TEST_P(Scene, DemoTremorHasTheDocumentedSize) {
  const std::vector<Pose> demo = demo_poses(demo_.p), truth = demo_poses(truth_.p);
  ASSERT_EQ(demo.size(), truth.size());
  double pos_sq[3] = {0, 0, 0}, rot_sq[3] = {0, 0, 0}, pos_max = 0, rot_max = 0;
  for (size_t i = 0; i < demo.size(); ++i) {
    const Pose &d = demo[i], &t = truth[i];
    for (int k = 0; k < 3; ++k) pos_sq[k] += (d[k] - t[k]) * (d[k] - t[k]);
    pos_max = std::max(pos_max, distance(d, t));
    // scene-frame rotation vector of q_demo * conj(q_true)
    const double w = d[3] * t[3] + d[4] * t[4] + d[5] * t[5] + d[6] * t[6];
    double v[3] = {-d[3] * t[4] + d[4] * t[3] - d[5] * t[6] + d[6] * t[5],
                   -d[3] * t[5] + d[4] * t[6] + d[5] * t[3] - d[6] * t[4],
                   -d[3] * t[6] - d[4] * t[5] + d[5] * t[4] + d[6] * t[3]};
    const double sgn = w < 0 ? -1.0 : 1.0;
    const double vn = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double angle = 2.0 * std::atan2(vn, std::fabs(w));
    for (int k = 0; k < 3; ++k) {
      const double r = vn > 0 ? sgn * v[k] / vn * angle : 0.0;
      rot_sq[k] += r * r;
    }
    rot_max = std::max(rot_max, angle);
  }
  const double n = double(demo.size());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(pos_sq[k] / n), kTremorPos, 0.005 * kTremorPos) << "axis " << k;
    EXPECT_NEAR(std::sqrt(rot_sq[k] / n), kTremorRot, 0.005 * kTremorRot) << "axis " << k;
  }
  // Gaussian tremor: no outlier beyond 5 sigma of the 3-D deviation.
  EXPECT_LT(pos_max, 5.0 * std::sqrt(3.0) * kTremorPos);
  EXPECT_LT(rot_max, 5.0 * std::sqrt(3.0) * kTremorRot);
}

TEST_P(Scene, DemoHasSomeCollidingPoses) {
  const std::vector<Pose> demo = demo_poses(demo_.p);
  size_t bad = 0;
  for (const Pose &p : demo) bad += colliding(scene_.p, p) ? 1 : 0;
  // Tremor makes some poses collide where the part is engaged; free-space ones stay free.
  EXPECT_GE(bad, demo.size() / 10);
  EXPECT_LE(bad, demo.size() * 9 / 10);
  std::printf("[ %s ] demo: %zu of %zu poses collide\n", GetParam().name, bad, demo.size());
}

INSTANTIATE_TEST_SUITE_P(ExampleScenes, Scene,
                         ::testing::Values(SceneCase{"l_insertion", {"G"}, "L"},
                                           SceneCase{"tenon_insertion",
                                                     {"base", "mortise_a", "backstop", "mortise_b"},
                                                     "tenon"},
                                           SceneCase{"offset_peg", {"housing"}, "peg"}),
                         [](const ::testing::TestParamInfo<SceneCase> &info) {
                           return std::string(info.param.name);
                         });

// --------------------------------------------------------------------------------------
// The obvious ways in fail
// --------------------------------------------------------------------------------------

// Lowers the object (at the goal's orientation) vertically at each x in [x0, x1] (steps of
// dx) from z_from down to z_to in steps of dz; returns the x values where the whole drop
// is free, and checks that every drop starts free.
std::vector<double> free_drops(const dp_scene *scene, double x0, double x1, double dx,
                               double z_from, double z_to, double dz, size_t *columns) {
  std::vector<double> free_x;
  *columns = 0;
  const int nx = int(std::lround((x1 - x0) / dx));
  const int nz = int(std::ceil((z_from - z_to) / dz));
  for (int i = 0; i <= nx; ++i) {
    const double x = x0 + dx * i;
    ++*columns;
    EXPECT_FALSE(colliding(scene, quat_pose(x, 0, z_from))) << "drop at x " << x;
    bool hit = false;
    for (int k = 1; k <= nz && !hit; ++k)
      hit = colliding(scene, quat_pose(x, 0, z_from + (z_to - z_from) * k / nz));
    if (!hit) free_x.push_back(x);
  }
  return free_x;
}

TEST(LInsertion, HorizontalDropIntoTheGrooveCollidesAtEveryX) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("l_insertion", "scene.json").c_str(), &s.p), DP_OK)
      << dp_last_error();
  Pose goal;
  ASSERT_EQ(dp_scene_goal(s.p, goal.data()), DP_OK);
  // L upright, foot horizontal (the goal's orientation), centred across the groove, lowered
  // from 20 mm (foot above G's top face at 8.8 mm) to the goal's height (0.9 mm) in steps
  // of 0.25 mm (the 2 mm lip cannot be jumped over), for every position of L's origin at
  // which the foot (100 mm, origin at its middle) overlaps the opening (x 0 .. 88 mm):
  // origin x from -50 to 138 mm, every 0.1 mm.
  ASSERT_EQ(goal[3], 1.0);
  ASSERT_NEAR(goal[2], 0.9 * kMm, 1e-9);
  size_t columns = 0;
  const std::vector<double> free_x =
      free_drops(s.p, -50 * kMm, 138 * kMm, 0.1 * kMm, 20 * kMm, goal[2], 0.25 * kMm, &columns);
  EXPECT_EQ(columns, 1881u);
  EXPECT_TRUE(free_x.empty()) << free_x.size()
                              << " free drops, the first at x = " << free_x.front() / kMm << " mm";
  // The goal itself is free: it is the way down, not the goal, that is blocked.
  EXPECT_FALSE(colliding(s.p, goal));
}

TEST(LInsertion, ToeFirstEntryNeedsATiltWithinANarrowBand) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("l_insertion", "scene.json").c_str(), &s.p), DP_OK)
      << dp_last_error();
  // L on a line of slide that ends with the toe's bottom edge at the pivot point (x 100.5,
  // z 0.2 mm), here with the toe 7 mm under the lip (x 95 mm) and the heel still above the
  // left end wall. Only tilts of 4.89 .. 7.12 degrees are free (README): flatter, the
  // foot's bottom face hits the wall's top corner (x 0, z 8.8 mm); steeper, its top face
  // hits the lip's edge (x 88, z 6.8 mm).
  auto pose_at_tilt = [](double deg) {
    const double a = deg * kDeg, xt = 95 * kMm, zt = 0.2 * kMm + 5.5 * kMm * std::tan(a);
    // origin = toe - R_y(a) (50 mm, 0, 0); R_y(a) tips the toe down
    return Pose{xt - 50 * kMm * std::cos(a),
                0,
                zt + 50 * kMm * std::sin(a),
                std::cos(a / 2),
                0,
                std::sin(a / 2),
                0};
  };
  for (double deg : {0.0, 2.0, 4.0, 4.8, 7.2, 8.0, 10.0, 20.0})
    EXPECT_TRUE(colliding(s.p, pose_at_tilt(deg))) << deg << " degrees";
  for (double deg : {4.95, 5.15, 6.0, 7.0})
    EXPECT_FALSE(colliding(s.p, pose_at_tilt(deg))) << deg << " degrees";
}

TEST(TenonInsertion, LevelTenonLoweredFromAboveCollidesAtEveryX) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("tenon_insertion", "scene.json").c_str(), &s.p), DP_OK)
      << dp_last_error();
  Pose goal;
  ASSERT_EQ(dp_scene_goal(s.p, goal.data()), DP_OK);
  // The level tenon (165 mm) lowered from 110 mm (above everything) to the axis height
  // (30 mm) at every centre x from -100 to 200 mm (every 0.25 mm): A's board, the backstop
  // or B is always under it. Steps of 0.25 mm cannot jump over any wall (>= 3 mm).
  ASSERT_EQ(goal[3], 1.0);
  ASSERT_NEAR(goal[2], 30 * kMm, 1e-9);
  size_t columns = 0;
  const std::vector<double> free_x =
      free_drops(s.p, -100 * kMm, 200 * kMm, 0.25 * kMm, 110 * kMm, goal[2], 0.25 * kMm, &columns);
  EXPECT_EQ(columns, 1201u);
  EXPECT_TRUE(free_x.empty()) << free_x.size()
                              << " free drops, the first at x = " << free_x.front() / kMm << " mm";
}

TEST(TenonInsertion, LevelTenonOnTheAxisIsTrappedBetweenBackstopAndB) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("tenon_insertion", "scene.json").c_str(), &s.p), DP_OK)
      << dp_last_error();
  // Level on the axis, the tenon is free only with its centre between 48.5 mm (its A end
  // touching the backstop at -34 mm) and 77.5 mm (its B end touching the mortise bottom at
  // 160 mm): it cannot be slid in along the axis from either side.
  // Centres from -40 mm (A end behind the backstop) to 200 mm (B end beyond B's mortise).
  for (double x = -40.0; x <= 200.0; x += 0.5) {
    const bool inside = x > 48.6 && x < 77.4;
    const bool outside = x < 48.4 || x > 77.6;
    if (!inside && !outside) continue;
    EXPECT_EQ(colliding(s.p, quat_pose(x * kMm, 0, 30 * kMm)), outside) << "centre x " << x;
  }
}

TEST(OffsetPeg, UprightPegLoweredFromAboveCollidesAtEveryX) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("offset_peg", "scene.json").c_str(), &s.p), DP_OK)
      << dp_last_error();
  Pose goal;
  ASSERT_EQ(dp_scene_goal(s.p, goal.data()), DP_OK);
  // The upright peg lowered from 55 mm to the goal's depth (-19.5 mm) at every x from -20
  // to 60 mm (every 0.25 mm): over the socket the top plate blocks it, through the entry
  // hole the cavity floor does.
  ASSERT_EQ(goal[3], 1.0);
  ASSERT_NEAR(goal[2], -19.5 * kMm, 1e-9);
  size_t columns = 0;
  const std::vector<double> free_x =
      free_drops(s.p, -20 * kMm, 60 * kMm, 0.25 * kMm, 55 * kMm, goal[2], 0.25 * kMm, &columns);
  EXPECT_EQ(columns, 321u);
  EXPECT_TRUE(free_x.empty()) << free_x.size()
                              << " free drops, the first at x = " << free_x.front() / kMm << " mm";
}

TEST(OffsetPeg, PegMustBeWhollyInTheCavityToCrossIt) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("offset_peg", "scene.json").c_str(), &s.p), DP_OK)
      << dp_last_error();
  // Half-way across (x = 20 mm) the upright peg (30 mm long) fits only with its bottom
  // between 0 and 1.8 mm above the cavity floor (the cavity is 31.8 mm high).
  for (double z = -5.0; z <= 10.0; z += 0.1) {
    const bool fits = z > 0.05 && z < 1.75;
    const bool blocked = z < -0.05 || z > 1.85;
    if (!fits && !blocked) continue;
    EXPECT_EQ(colliding(s.p, quat_pose(20 * kMm, 0, z * kMm)), blocked) << "bottom z " << z;
  }
}

}  // namespace
