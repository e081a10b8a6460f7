// Collision checks per second: demoplan's world (C++ and through dp_scene_check_pose)
// against raw FCL calls on the same meshes and the same seeded poses, in one run.
// Prints JSON. Usage: bench_collision [SCENE.json ...] [--generated] [--poses N] [--repeats R]
// Without scene arguments it uses examples/scenes/*/scene.json when present, else (or with
// --generated, also) a generated L part and grooved block. A scene with a true_path.csv
// next to it gets a second case near contact: poses of that path, each moved by up to
// 0.5 mm and 0.5 degree (where planning spends its checks; uniform poses are mostly far
// from the obstacles or deep inside them).
#include <fcl/narrowphase/collision.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>
#include <string>
#include <vector>

#include "capi/handles_geometry.hpp"
#include "core/pose.hpp"
#include "demoplan.h"
#include "geometry/collision_world.hpp"
#include "io/pose_csv.hpp"
#include "io/scene_json.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using RawBvh = fcl::BVHModel<fcl::OBBRSSd>;

// ---- a generated scene: boxes, each face split into a k x k grid of quads ----------

void add_box(dp::Mesh &m, Eigen::Vector3d lo, Eigen::Vector3d hi, int k) {
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const uint32_t base = static_cast<uint32_t>(m.vertices.size());
      for (int i = 0; i <= k; ++i)
        for (int j = 0; j <= k; ++j) {
          Eigen::Vector3d p;
          p[axis] = side ? hi[axis] : lo[axis];
          p[u] = lo[u] + (hi[u] - lo[u]) * i / k;
          p[v] = lo[v] + (hi[v] - lo[v]) * j / k;
          m.vertices.push_back(p);
        }
      for (int i = 0; i < k; ++i)
        for (int j = 0; j < k; ++j) {
          const uint32_t a = base + i * (k + 1) + j, b = a + 1, c = a + k + 1, d = c + 1;
          m.triangles.push_back({a, c, d});
          m.triangles.push_back({a, d, b});
        }
    }
}

std::unique_ptr<dp::Scene> generated_scene() {
  // An L part (foot 60 x 20 x 10 mm, leg 10 x 20 x 50 mm) over a block with a groove
  // 62 mm long, 22 mm wide, 12 mm deep.
  dp::Mesh l, g;
  add_box(l, {0, -0.01, 0}, {0.06, 0.01, 0.01}, 4);
  add_box(l, {0, -0.01, 0}, {0.01, 0.01, 0.06}, 4);
  add_box(g, {-0.02, -0.04, -0.02}, {0.1, 0.04, 0}, 6);    // floor
  add_box(g, {-0.02, -0.04, 0}, {0.1, -0.011, 0.012}, 6);  // wall
  add_box(g, {-0.02, 0.011, 0}, {0.1, 0.04, 0.012}, 6);    // wall
  dp::finish_mesh(l, "L");
  dp::finish_mesh(g, "G");
  auto s = std::make_unique<dp::Scene>();
  s->add_obstacle("G", std::make_shared<const dp::Mesh>(g), dp::Isometry::Identity());
  s->set_object("L", std::make_shared<const dp::Mesh>(l), dp::Isometry::Identity());
  dp::Isometry start = dp::Isometry::Identity();
  start.translation() = Eigen::Vector3d(0, 0, 0.05);
  s->set_start(start);
  s->set_goal(start);
  s->set_bounds({-0.05, -0.05, -0.02}, {0.12, 0.05, 0.08});
  s->commit();
  return s;
}

// ---- raw FCL: the same meshes, built and queried directly ---------------------------

std::shared_ptr<RawBvh> raw_bvh(const dp::Mesh &m) {
  std::vector<fcl::Vector3d> v(m.vertices.begin(), m.vertices.end());
  std::vector<fcl::Triangle> t;
  for (const auto &f : m.triangles) t.emplace_back(f[0], f[1], f[2]);
  auto b = std::make_shared<RawBvh>();
  b->beginModel();
  b->addSubModel(v, t);
  b->endModel();
  return b;
}

dp::Isometry from7(const double *p) {
  dp::Isometry T = dp::Isometry::Identity();
  T.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return T;
}

struct Raw {
  std::vector<std::shared_ptr<RawBvh>> obstacles;
  std::vector<fcl::Transform3d> obstacle_tf;
  std::shared_ptr<RawBvh> object;
  fcl::Transform3d mesh_pose;

  bool collides(const double *pose7) const {
    const fcl::Transform3d tf = from7(pose7) * mesh_pose;
    fcl::CollisionRequestd request;
    for (size_t i = 0; i < obstacles.size(); ++i) {
      fcl::CollisionResultd result;
      fcl::collide(object.get(), tf, obstacles[i].get(), obstacle_tf[i], request, result);
      if (result.isCollision()) return true;
    }
    return false;
  }
};

// Uniform positions in the bounds, uniform random orientations, fixed seed.
std::vector<double> sample_poses(const dp::Scene &s, size_t n, uint32_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g(0, 1);
  std::vector<double> p(7 * n);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k)
      p[7 * i + k] = s.bounds()->min[k] + u(rng) * (s.bounds()->max[k] - s.bounds()->min[k]);
    Eigen::Vector4d q(g(rng), g(rng), g(rng), g(rng));
    q.normalize();
    for (int k = 0; k < 4; ++k) p[7 * i + 3 + k] = q[k];
  }
  return p;
}

// Poses of the scene's true_path.csv (a pose CSV), drawn with replacement and moved by up
// to 0.5 mm per axis and 0.5 degree about a random axis; empty without a file.
std::vector<double> near_contact_poses(const std::string &scene_path, size_t n, uint32_t seed) {
  const auto file = std::filesystem::path(scene_path).parent_path() / "true_path.csv";
  std::vector<double> p;
  if (!std::filesystem::exists(file)) return p;
  const dp::Demo path = dp::load_pose_csv(file.string());
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<size_t> pick(0, path.size() - 1);
  for (size_t i = 0; i < n; ++i) {
    Eigen::Isometry3d T = dp::pose_from7(&path.poses7[7 * pick(rng)], "true path pose");
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    T.linear() = Eigen::AngleAxisd(0.5 * M_PI / 180 * u(rng), axis).toRotationMatrix() * T.linear();
    T.translation() += 0.5e-3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    p.resize(p.size() + 7);
    dp::pose_to7(T, &p[p.size() - 7]);
  }
  return p;
}

template <class F>
double seconds(F &&run) {
  const auto t0 = Clock::now();
  run();
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

nlohmann::json measure(const std::string &label, std::unique_ptr<dp::Scene> scene, size_t n,
                       int repeats, std::vector<double> poses = {}) {
  Raw raw;
  size_t obstacle_triangles = 0;
  for (const auto &o : scene->obstacles()) {
    raw.obstacles.push_back(raw_bvh(*o.mesh));
    raw.obstacle_tf.push_back(o.pose);
    obstacle_triangles += o.mesh->triangles.size();
  }
  raw.object = raw_bvh(*scene->object()->mesh);
  raw.mesh_pose = scene->object()->mesh_pose;
  if (poses.empty()) poses = sample_poses(*scene, n, 20240611);
  const dp::CollisionWorld &world = scene->world();
  dp_scene handle;  // the C API's view of the same scene
  handle.scene = std::move(scene);

  std::vector<char> hit_raw(n), hit_dp(n), hit_c(n);
  double t_raw = 1e300, t_dp = 1e300, t_c = 1e300;
  // Best of `repeats`, interleaved so that drift in machine load hits all three alike.
  for (int r = 0; r < repeats; ++r) {
    t_raw = std::min(t_raw, seconds([&] {
                       for (size_t i = 0; i < n; ++i) hit_raw[i] = raw.collides(&poses[7 * i]);
                     }));
    t_dp = std::min(t_dp, seconds([&] {
                      for (size_t i = 0; i < n; ++i)
                        hit_dp[i] = world.first_collision(from7(&poses[7 * i])) >= 0;
                    }));
    t_c = std::min(t_c, seconds([&] {
                     dp_contact c;
                     for (size_t i = 0; i < n; ++i) {
                       if (dp_scene_check_pose(&handle, &poses[7 * i], &c) != DP_OK) std::abort();
                       hit_c[i] = c.colliding == 1;
                     }
                   }));
  }
  size_t collisions = 0;
  for (size_t i = 0; i < n; ++i) collisions += hit_raw[i];
  return {{"scene", label},
          {"obstacles", raw.obstacles.size()},
          {"obstacle_triangles", obstacle_triangles},
          {"object_triangles", raw.object->num_tris},
          {"poses", n},
          {"repeats", repeats},
          {"collision_fraction", double(collisions) / n},
          {"results_agree", hit_raw == hit_dp && hit_raw == hit_c},
          {"raw_fcl_checks_per_s", n / t_raw},
          {"demoplan_cpp_checks_per_s", n / t_dp},
          {"demoplan_capi_checks_per_s", n / t_c},
          {"time_ratio_cpp_vs_raw", t_dp / t_raw},
          {"time_ratio_capi_vs_raw", t_c / t_raw}};
}

}  // namespace

int main(int argc, char **argv) {
  size_t n = 200000;
  int repeats = 5;
  std::vector<std::string> scenes;
  bool generated = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--generated")
      generated = true;
    else if (a == "--poses" && i + 1 < argc)
      n = std::stoul(argv[++i]);
    else if (a == "--repeats" && i + 1 < argc)
      repeats = std::stoi(argv[++i]);
    else
      scenes.push_back(a);
  }
  if (scenes.empty() && !generated)
    for (const char *name : {"l_insertion", "tenon_insertion", "offset_peg"}) {
      const auto p =
          std::filesystem::path(DEMOPLAN_SOURCE_DIR) / "examples/scenes" / name / "scene.json";
      if (std::filesystem::exists(p)) scenes.push_back(p.string());
    }
  nlohmann::json cases = nlohmann::json::array();
  try {
    if (scenes.empty() || generated)
      cases.push_back(measure("generated L part and grooved block", generated_scene(), n, repeats));
    for (const std::string &s : scenes) {
      cases.push_back(measure(s, dp::load_scene_json(s), n, repeats));
      std::vector<double> near = near_contact_poses(s, n, 20240612);
      if (!near.empty())
        cases.push_back(
            measure(s + " near contact", dp::load_scene_json(s), n, repeats, std::move(near)));
    }
  } catch (const std::exception &e) {
    std::cerr << "bench_collision: " << e.what() << "\n";
    return 1;
  }
  double worst = 0;
  for (const auto &c : cases)
    worst = std::max({worst, c["time_ratio_cpp_vs_raw"].get<double>(),
                      c["time_ratio_capi_vs_raw"].get<double>()});
  std::cout << nlohmann::json({{"benchmark", "collision checks per second, demoplan vs raw FCL"},
                               {"cases", cases},
                               {"worst_time_ratio", worst},
                               {"target_time_ratio", 1.2},
                               {"within_target", worst <= 1.2}})
                   .dump(2)
            << "\n";
  return 0;
}
