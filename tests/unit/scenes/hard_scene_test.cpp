// The harder scenes (examples/scenes/, made by scripts/make_hard_scenes.py): parts as
// single closed triangle shells (no box fast path), sub-millimetre clearances, human-like
// demonstrations. Proven through the public C API:
//  - every mesh is one closed shell that is not a box; start and goal are valid;
//  - the straight start-to-goal motion and the obvious direct ways collide;
//  - the true path stays in the bounds, satisfies the scene's constraints and is
//    collision-free when checked so that no point of the part moves more than 0.01 mm
//    between checked poses;
//  - the demonstration has the documented size, rate, lead-in/out and noise, most of its
//    engaged poses collide and a few lie outside the bounds;
//  - unguided RRTConnect with a budget counted in collision checks does not solve it.
// Dimensions used here are those of the scenes' README.md files.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "demoplan.h"
#include "scene_support.hpp"

namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180.0;
constexpr double kStep = 0.01 * kMm;  // no point of the part moves more between checks

using namespace scene_test_support;

// q = a * b (w x y z in elements 3..6 of a Pose, or plain arrays)
std::array<double, 4> qmul(const std::array<double, 4> &a, const std::array<double, 4> &b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}
std::array<double, 4> quat(const Pose &p) { return {p[3], p[4], p[5], p[6]}; }
std::array<double, 4> conj(const std::array<double, 4> &q) { return {q[0], -q[1], -q[2], -q[3]}; }

// roll, pitch, yaw (rad) with R = Rz(yaw) Ry(pitch) Rx(roll)
std::array<double, 3> rpy(const std::array<double, 4> &q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double r20 = 2 * (x * z - w * y), r21 = 2 * (y * z + w * x), r22 = 1 - 2 * (x * x + y * y),
               r10 = 2 * (x * y + w * z), r00 = 1 - 2 * (y * y + z * z);
  return {std::atan2(r21, r22), std::asin(std::max(-1.0, std::min(1.0, -r20))),
          std::atan2(r10, r00)};
}

bool colliding(const dp_scene *scene, const Pose &p) {
  dp_contact c;
  EXPECT_EQ(dp_scene_check_pose(scene, p.data(), &c), DP_OK) << dp_last_error();
  return c.colliding != 0;
}

size_t intervals(const Pose &a, const Pose &b, double radius) {
  const double n = (distance(a, b) + radius * turn_angle(a, b)) / kStep;
  return std::max<size_t>(1, static_cast<size_t>(std::ceil(n)));
}

struct Motion {
  size_t checks = 0, collisions = 0, first_collision_segment = SIZE_MAX;
};

Motion check_dense(const dp_scene *scene, const std::vector<Pose> &poses, double radius,
                   bool stop_at_first = false) {
  Motion m;
  for (size_t i = 0; i + 1 < poses.size(); ++i) {
    const size_t n = intervals(poses[i], poses[i + 1], radius);
    for (size_t k = (i == 0 ? 0 : 1); k <= n; ++k) {
      ++m.checks;
      if (colliding(scene, interpolate(poses[i], poses[i + 1], double(k) / double(n)))) {
        ++m.collisions;
        m.first_collision_segment = std::min(m.first_collision_segment, i);
        if (stop_at_first) return m;
      }
    }
  }
  return m;
}

std::vector<Pose> demo_poses(const dp_demo *d) {
  std::vector<Pose> out(dp_demo_count(d));
  size_t count = 0;
  EXPECT_EQ(dp_demo_poses(d, out.empty() ? nullptr : out[0].data(), out.size(), &count), DP_OK);
  return out;
}

std::vector<double> demo_times(const dp_demo *d) {
  std::vector<double> out(dp_demo_count(d));
  size_t count = 0;
  EXPECT_EQ(dp_demo_times(d, out.data(), out.size(), &count), DP_OK);
  return out;
}

struct MeshInfo {
  size_t shells = 0, distinct_vertices = 0, open_edges = 0;
  double radius = 0;
};

// Shells: triangles joined across edges (vertices matched by position), as the library
// defines them for its box fast path.
MeshInfo mesh_info(const std::string &file) {
  MeshInfo info;
  MeshHandle m;
  EXPECT_EQ(dp_mesh_load(file.c_str(), nullptr, &m.p), DP_OK) << dp_last_error();
  if (!m.p) return info;
  std::vector<double> v(3 * dp_mesh_vertex_count(m.p));
  std::vector<uint32_t> t(3 * dp_mesh_triangle_count(m.p));
  size_t n = 0;
  EXPECT_EQ(dp_mesh_vertices(m.p, v.data(), v.size() / 3, &n), DP_OK);
  EXPECT_EQ(dp_mesh_triangles(m.p, t.data(), t.size() / 3, &n), DP_OK);
  std::map<std::array<double, 3>, size_t> ids;
  std::vector<size_t> id(v.size() / 3);
  for (size_t i = 0; i < id.size(); ++i) {
    const std::array<double, 3> key{v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    id[i] = ids.emplace(key, ids.size()).first->second;
    info.radius =
        std::max(info.radius, std::sqrt(key[0] * key[0] + key[1] * key[1] + key[2] * key[2]));
  }
  info.distinct_vertices = ids.size();
  const size_t nt = t.size() / 3;
  std::vector<size_t> parent(nt);
  for (size_t i = 0; i < nt; ++i) parent[i] = i;
  auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  std::map<std::pair<size_t, size_t>, std::vector<size_t>> edges;
  for (size_t f = 0; f < nt; ++f)
    for (int k = 0; k < 3; ++k) {
      size_t a = id[t[3 * f + k]], b = id[t[3 * f + (k + 1) % 3]];
      edges[{std::min(a, b), std::max(a, b)}].push_back(f);
    }
  for (const auto &e : edges) {
    if (e.second.size() != 2) ++info.open_edges;
    for (size_t f : e.second) parent[find(f)] = find(e.second[0]);
  }
  for (size_t f = 0; f < nt; ++f) info.shells += find(f) == f ? 1 : 0;
  return info;
}

struct Constraints {
  bool frame_start;
  double roll[2], pitch[2], yaw[2];  // degrees
  std::vector<std::string> locked;
};

struct HardCase {
  const char *name;
  std::vector<std::string> obstacles;
  std::vector<std::string> meshes;  // every STL file of the scene
  const char *object;
  const char *object_mesh;
  double radius_mm;  // README: largest vertex distance of the part
  size_t true_poses, demo_poses, lead_in;
  double rate;  // demo rate, Hz
  double tremor_mm, drift_mm, wobble_deg, tremor_deg;
  std::vector<int> drift_axes;
  Constraints constraints;
};

void PrintTo(const HardCase &c, std::ostream *os) { *os << c.name; }

class HardScene : public ::testing::TestWithParam<HardCase> {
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
    ASSERT_EQ(dp_scene_bounds(scene_.p, lo_, hi_), DP_OK);
  }
  bool inside(const Pose &p) const {
    for (int k = 0; k < 3; ++k)
      if (p[k] < lo_[k] || p[k] > hi_[k]) return false;
    return true;
  }
  double radius() const { return GetParam().radius_mm * kMm; }
  SceneHandle scene_;
  DemoHandle truth_, demo_;
  Pose start_{}, goal_{};
  double lo_[3]{}, hi_[3]{};
};

TEST_P(HardScene, MeshesAreSingleClosedShellsThatAreNotBoxes) {
  const HardCase &c = GetParam();
  for (const std::string &file : c.meshes) {
    const MeshInfo m = mesh_info(scene_file(c.name, file));
    EXPECT_EQ(m.shells, 1u) << file;
    EXPECT_EQ(m.open_edges, 0u) << file << ": every edge shared by exactly two triangles";
    EXPECT_GT(m.distinct_vertices, 8u) << file << " would be a box";
  }
  EXPECT_NEAR(mesh_info(scene_file(c.name, c.object_mesh)).radius, radius(), 0.01 * kMm);
}

TEST_P(HardScene, LoadsWithValidStartAndGoalInsideTheBounds) {
  const HardCase &c = GetParam();
  ASSERT_EQ(dp_scene_obstacle_count(scene_.p), c.obstacles.size());
  for (size_t i = 0; i < c.obstacles.size(); ++i)
    EXPECT_STREQ(dp_scene_obstacle_name(scene_.p, i), c.obstacles[i].c_str());
  EXPECT_STREQ(dp_scene_object_name(scene_.p), c.object);
  EXPECT_EQ(dp_scene_validate(scene_.p), DP_OK) << dp_last_error();
  EXPECT_FALSE(colliding(scene_.p, start_));
  EXPECT_FALSE(colliding(scene_.p, goal_));
  EXPECT_TRUE(inside(start_));
  EXPECT_TRUE(inside(goal_));
}

TEST_P(HardScene, StraightStartToGoalMotionCollides) {
  const Motion m = check_dense(scene_.p, {start_, goal_}, radius(), true);
  EXPECT_GT(m.collisions, 0u) << "the straight motion from start to goal must not be free";
}

TEST_P(HardScene, TruePathRunsFromStartToGoalInsideTheBounds) {
  const std::vector<Pose> path = demo_poses(truth_.p);
  ASSERT_EQ(path.size(), GetParam().true_poses);
  EXPECT_LT(distance(path.front(), start_), 1e-8);
  EXPECT_LT(turn_angle(path.front(), start_), 1e-8);
  EXPECT_LT(distance(path.back(), goal_), 1e-8);
  EXPECT_LT(turn_angle(path.back(), goal_), 1e-8);
  for (size_t i = 0; i < path.size(); ++i) EXPECT_TRUE(inside(path[i])) << "pose " << i;
}

TEST_P(HardScene, TruePathIsCollisionFreeAtTenMicrometres) {
  const std::vector<Pose> path = demo_poses(truth_.p);
  const Motion m = check_dense(scene_.p, path, radius());
  EXPECT_EQ(m.collisions, 0u) << "first colliding segment: poses " << m.first_collision_segment
                              << " to " << m.first_collision_segment + 1;
  double length = 0;
  for (size_t i = 0; i + 1 < path.size(); ++i) length += distance(path[i], path[i + 1]);
  EXPECT_GE(double(m.checks), length / kStep);
  double least = INFINITY;
  for (const Pose &p : path) {
    dp_contact c;
    ASSERT_EQ(dp_scene_distance(scene_.p, p.data(), &c), DP_OK) << dp_last_error();
    least = std::min(least, c.distance);
  }
  EXPECT_GT(least, 0.15 * kMm);
  EXPECT_LT(least, 0.6 * kMm) << "the path should be tight somewhere";
  std::printf(
      "[ %s ] true path: %zu poses, %.1f mm, %zu checks, all free, least clearance "
      "%.3f mm\n",
      GetParam().name, path.size(), length / kMm, m.checks, least / kMm);
}

TEST_P(HardScene, StartGoalAndTruePathSatisfyTheConstraints) {
  const Constraints &c = GetParam().constraints;
  std::vector<Pose> poses = demo_poses(truth_.p);
  poses.push_back(start_);
  poses.push_back(goal_);
  const auto ref = c.frame_start ? quat(start_) : std::array<double, 4>{1, 0, 0, 0};
  const double tol = 1e-6;
  for (size_t i = 0; i < poses.size(); ++i) {
    const auto a = rpy(qmul(conj(ref), quat(poses[i])));
    const double *range[3] = {c.roll, c.pitch, c.yaw};
    const char *names[3] = {"roll", "pitch", "yaw"};
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(a[k] / kDeg, range[k][0] - tol) << names[k] << " pose " << i;
      EXPECT_LE(a[k] / kDeg, range[k][1] + tol) << names[k] << " pose " << i;
    }
    for (const std::string &l : c.locked) {
      if (l.size() == 1) {
        EXPECT_NEAR(poses[i][l[0] - 'x'], start_[l[0] - 'x'], 1e-9) << l;
      }
      for (int k = 0; k < 3; ++k)
        if (l == names[k]) {
          EXPECT_NEAR(a[k], 0.0, tol) << l;
        }
    }
  }
  if (c.frame_start)  // ranges contain 0 for frame start
    for (const double *r : {c.roll, c.pitch, c.yaw}) {
      EXPECT_LE(r[0], 0.0);
      EXPECT_GE(r[1], 0.0);
    }
}

TEST_P(HardScene, DemoHasTheDocumentedSizeRateAndNoise) {
  const HardCase &c = GetParam();
  const std::vector<Pose> demo = demo_poses(demo_.p), truth = demo_poses(truth_.p);
  ASSERT_EQ(demo.size(), c.demo_poses);
  ASSERT_EQ(dp_demo_has_times(demo_.p), 1);
  const std::vector<double> t = demo_times(demo_.p);
  for (size_t i = 0; i < t.size(); ++i) EXPECT_NEAR(t[i], double(i) / c.rate, 1e-6) << i;
  const size_t stride = size_t(std::lround(30.0 / c.rate));
  double sq[3] = {0, 0, 0}, lateral_max = 0, turn_max = 0;
  size_t n = 0;
  for (size_t i = c.lead_in; i < demo.size(); ++i) {
    const size_t j = (i - c.lead_in) * stride;
    if (j >= truth.size()) break;
    ++n;
    double lat = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = demo[i][k] - truth[j][k];
      sq[k] += d * d;
      if (std::find(c.drift_axes.begin(), c.drift_axes.end(), k) != c.drift_axes.end())
        lat += d * d;
    }
    lateral_max = std::max(lateral_max, std::sqrt(lat));
    turn_max = std::max(turn_max, turn_angle(demo[i], truth[j]));
  }
  EXPECT_EQ(n, (truth.size() - 1) / stride + 1);
  for (int k = 0; k < 3; ++k) {
    const bool drift = std::find(c.drift_axes.begin(), c.drift_axes.end(), k) != c.drift_axes.end();
    const double rms = std::sqrt(sq[k] / double(n));
    if (drift) {
      EXPECT_GT(rms, c.tremor_mm * kMm) << "axis " << k << " drifts";
    } else {
      EXPECT_NEAR(rms, c.tremor_mm * kMm, 0.25 * c.tremor_mm * kMm) << "axis " << k;
    }
  }
  // drift up to drift_mm plus tremor; it really drifts (more than the clearances)
  EXPECT_GT(lateral_max, 0.5 * c.drift_mm * kMm);
  EXPECT_LT(lateral_max, c.drift_mm * kMm + 5 * std::sqrt(2.0) * c.tremor_mm * kMm);
  // wobble (roll and yaw up to wobble_deg each) plus tremor
  EXPECT_GT(turn_max, c.wobble_deg * kDeg);
  EXPECT_LT(turn_max, (std::sqrt(2.0) * c.wobble_deg + 5 * std::sqrt(3.0) * c.tremor_deg) * kDeg);
}

TEST_P(HardScene, MostEngagedDemoPosesCollideAndAFewLeaveTheBounds) {
  const HardCase &c = GetParam();
  const std::vector<Pose> demo = demo_poses(demo_.p), truth = demo_poses(truth_.p);
  const size_t stride = size_t(std::lround(30.0 / c.rate));
  size_t bad = 0, engaged = 0, engaged_bad = 0, outside = 0;
  for (size_t i = 0; i < demo.size(); ++i) {
    const bool hit = colliding(scene_.p, demo[i]);
    bad += hit;
    outside += !inside(demo[i]);
    if (i < c.lead_in) continue;
    const size_t j = (i - c.lead_in) * stride;
    if (j >= truth.size()) continue;
    dp_contact d;
    ASSERT_EQ(dp_scene_distance(scene_.p, truth[j].data(), &d), DP_OK);
    if (d.distance < 2 * kMm) {
      ++engaged;
      engaged_bad += hit;
    }
  }
  EXPECT_GT(engaged, demo.size() / 5);
  EXPECT_GT(engaged_bad, engaged * 3 / 4) << "most engaged poses collide";
  EXPECT_LE(bad, demo.size() * 9 / 10) << "free-space poses stay free";
  EXPECT_GE(outside, 1u);
  EXPECT_LE(outside, 15u);
  std::printf(
      "[ %s ] demo: %zu poses, %zu collide, %zu engaged (%zu collide), %zu outside "
      "the bounds\n",
      c.name, demo.size(), bad, engaged, engaged_bad, outside);
}

TEST_P(HardScene, UnguidedRRTConnectDoesNotSolveItWithin40000Checks) {
  for (uint64_t seed = 1; seed <= 3; ++seed) {
    dp_plan_def def;
    dp_plan_def_init(&def);
    def.planner = "RRTConnect";
    def.seed = seed;
    def.checks_per_second = 20000;  // budgets counted in collision checks: deterministic
    def.time_limit = 20.0;          // a safety net: the work limit ends the call
    def.max_checks = 40000;
    def.segment_time = 2.0;
    def.postprocess = 0;
    // Plain OMPL: demoplan's local moves off (with them, the compliant slide alone gets
    // the key out of the puzzle; see the next test).
    def.local_moves = 0;
    PathHandle path;
    ASSERT_EQ(dp_plan_object(scene_.p, nullptr, &def, &path.p), DP_OK) << dp_last_error();
    EXPECT_NE(dp_path_status(path.p), DP_PLAN_SOLVED) << "seed " << seed;
    std::printf("[ %s ] unguided RRTConnect, seed %llu: %s\n", GetParam().name,
                (unsigned long long)seed, dp_plan_status_name(dp_path_status(path.p)));
  }
}

// One scene per row reads as a table.
// clang-format off
INSTANTIATE_TEST_SUITE_P(
    hard_scenes, HardScene,
    ::testing::Values(
        HardCase{"l_insertion_mesh", {"G"}, {"G.stl", "L.stl"}, "L", "L.stl", 70.718,
                 280, 298, 18, 30.0, 0.5, 3.0, 2.0, 0.5, {1},
                 {true, {-2, 2}, {-20, 5}, {-2, 2}, {"y"}}},
        HardCase{"tenon_rolled", {"base", "mortise_a", "mortise_b"},
                 {"base.stl", "mortise_a.stl", "mortise_b.stl", "tenon.stl"}, "tenon",
                 "tenon.stl", 92.744, 280, 298, 18, 30.0, 0.5, 3.0, 2.0, 0.5, {1},
                 {true, {-30, 10}, {-15, 15}, {-15, 15}, {}}},
        HardCase{"twisted_puzzle", {"plate_a", "plate_b", "stop", "base"},
                 {"plate.stl", "stop.stl", "base.stl", "key.stl"}, "key", "key.stl", 75.107,
                 235, 89, 0, 10.0, 1.0, 3.0, 2.0, 1.0, {1, 2},
                 {true, {-120, 30}, {-30, 30}, {-30, 30}, {}}}),
    [](const ::testing::TestParamInfo<HardCase> &info) { return std::string(info.param.name); });
// clang-format on

// --------------------------------------------------------------------------------------
// The obvious ways fail
// --------------------------------------------------------------------------------------

Pose pose(double x, double y, double z, const Pose &q) { return {x, y, z, q[3], q[4], q[5], q[6]}; }

TEST_P(HardScene, GuidedPlanningSolvesItAndEveryEdgeHoldsAtTenMicrometres) {
  // The demonstration as recorded (most engaged poses colliding); budgets in checks, so
  // the outcome is the same on every machine. Every edge of the returned path re-checked
  // with dp_scene_check_pose at poses no point of the part moves 0.01 mm between.
  dp_plan_def def;
  dp_plan_def_init(&def);
  def.seed = 1;
  def.checks_per_second = 20000;
  def.time_limit = 120.0;  // a safety net: the work limit ends the call
  def.max_checks = 400000;
  PathHandle path;
  ASSERT_EQ(dp_plan_object(scene_.p, demo_.p, &def, &path.p), DP_OK) << dp_last_error();
  ASSERT_EQ(dp_path_status(path.p), DP_PLAN_SOLVED) << dp_path_message(path.p);
  size_t n = 0;
  ASSERT_EQ(dp_path_poses(path.p, nullptr, 0, &n), DP_OK);
  std::vector<Pose> poses(n);
  ASSERT_EQ(dp_path_poses(path.p, poses.front().data(), n, &n), DP_OK);
  const Motion m = check_dense(scene_.p, poses, radius(), true);
  EXPECT_EQ(m.collisions, 0u) << "first colliding edge: poses " << m.first_collision_segment
                              << " to " << m.first_collision_segment + 1;
  std::printf("[ %s ] guided, seed 1: %zu poses, %llu checks\n", GetParam().name, n,
              (unsigned long long)dp_path_validity_checks(path.p));
}

TEST(HardSceneLInsertionMesh, LevelDropIntoTheGrooveCollidesAtEveryX) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("l_insertion_mesh", "scene.json").c_str(), &s.p), DP_OK);
  Pose goal;
  ASSERT_EQ(dp_scene_goal(s.p, goal.data()), DP_OK);
  // L level, centred across the groove, lowered from 20 mm (above G's top face at 7.4 mm)
  // to the goal's height (0.45 mm) in 0.25 mm steps (the 1.5 mm lip cannot be jumped), at
  // every origin x from -50 to 145 mm (every 0.5 mm) where the foot overlaps the opening.
  ASSERT_NEAR(goal[2], 0.45 * kMm, 1e-9);
  size_t free = 0;
  for (int i = 0; i <= 390; ++i) {
    const double x = (-50.0 + 0.5 * i) * kMm;
    bool hit = false;
    for (double z = 20.0; z >= 0.45 - 1e-9 && !hit; z -= 0.25)
      hit = colliding(s.p, pose(x, 0, std::max(z, 0.45) * kMm, goal));
    free += !hit;
  }
  EXPECT_EQ(free, 0u);
}

TEST(HardSceneTenonRolled, LevelTenonLoweredFromAboveCollidesAtEveryX) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("tenon_rolled", "scene.json").c_str(), &s.p), DP_OK);
  const Pose level{0, 0, 0, 1, 0, 0, 0};
  size_t free = 0;
  for (int i = 0; i <= 600; ++i) {  // centre x -100 .. 200 mm, every 0.5 mm
    const double x = (-100.0 + 0.5 * i) * kMm;
    bool hit = false;
    for (double z = 110.0; z >= 30.0 - 1e-9 && !hit; z -= 0.25)
      hit = colliding(s.p, pose(x, 0, z * kMm, level));
    free += !hit;
  }
  EXPECT_EQ(free, 0u);
}

TEST(HardSceneTenonRolled, RolledTenonDoesNotFitMortiseA) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("tenon_rolled", "scene.json").c_str(), &s.p), DP_OK);
  // The start's 20-degree roll kept: in A's 10.7 mm mortise the 10 mm tenon collides,
  // whatever the roll sign, while level and unrolled on the axis it is free.
  for (double roll : {20.0, -20.0, 5.0}) {
    const double h = roll * kDeg / 2;
    EXPECT_TRUE(colliding(s.p, {70 * kMm, 0, 30 * kMm, std::cos(h), std::sin(h), 0, 0})) << roll;
  }
  EXPECT_FALSE(colliding(s.p, {70 * kMm, 0, 30 * kMm, 1, 0, 0, 0}));
}

TEST(HardSceneTwistedPuzzle, KeyPulledBackWithoutTheTurnCollides) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("twisted_puzzle", "scene.json").c_str(), &s.p), DP_OK);
  Pose start, goal;
  ASSERT_EQ(dp_scene_start(s.p, start.data()), DP_OK);
  ASSERT_EQ(dp_scene_goal(s.p, goal.data()), DP_OK);
  const Motion m = check_dense(s.p, {start, pose(goal[0], 0, 0, start)}, 75.107 * kMm, true);
  EXPECT_GT(m.collisions, 0u);
}

TEST(HardSceneTwistedPuzzle, TurnIsFreeOnlyWithTheBladeInTheGap) {
  SceneHandle s;
  ASSERT_EQ(dp_scene_load(scene_file("twisted_puzzle", "scene.json").c_str(), &s.p), DP_OK);
  Pose start, goal;
  ASSERT_EQ(dp_scene_start(s.p, start.data()), DP_OK);
  ASSERT_EQ(dp_scene_goal(s.p, goal.data()), DP_OK);
  // The 90-degree turn about the key's axis (every degree), with the blade's back face at
  // x from -9.75 (the blade reaching into plate A) to 23 mm (into plate B), every 0.25 mm:
  // free only with the blade inside the 11 mm gap (back face x 6 .. 7 mm).
  for (int i = 0; i <= 131; ++i) {
    const double x = -9.75 + 0.25 * i;
    if (x >= 5.9 && x <= 7.1) continue;
    bool hit = false;
    for (int k = 0; k <= 90 && !hit; ++k)
      hit = colliding(s.p,
                      interpolate(pose(x * kMm, 0, 0, start), pose(x * kMm, 0, 0, goal), k / 90.0));
    EXPECT_TRUE(hit) << "blade back face at x " << x;
  }
  for (double x : {6.25, 6.5, 6.75}) {
    bool hit = false;
    for (int k = 0; k <= 90 && !hit; ++k)
      hit = colliding(s.p,
                      interpolate(pose(x * kMm, 0, 0, start), pose(x * kMm, 0, 0, goal), k / 90.0));
    EXPECT_FALSE(hit) << "blade back face at x " << x;
  }
}

}  // namespace
