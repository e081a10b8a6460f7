// Every shipped task file (examples/tasks/), run as `demoplan run` runs it over 20 seeds,
// must give a trajectory that a controller can execute safely. Each trajectory is taken
// from the file that dp_trajectory_write_json writes (what a controller reads) and checked
// independently of the planner's own certification:
//   - the held object, placed by forward kinematics and the file's grasp, against every
//     obstacle with FCL's plain mesh-mesh test (not the library's box, triangle-pair or
//     clearance code), between the points at most 0.05 mm of motion apart (finer than the
//     planner's 2 mm / 0.02 rad samples), positions linearly interpolated as a controller
//     does;
//   - the robot's links (dp_robot_check) at joint steps of at most 2 mrad;
//   - velocities, accelerations and the finite-difference speed within the file's limits
//     and scaling; the motion starts at the path's first pose and ends at the scene's goal.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/sanitizers.hpp"
#include "scenes/scene_support.hpp"

namespace {

using namespace scene_test_support;
using Bvh = fcl::BVHModel<fcl::OBBRSSd>;
using nlohmann::json;

std::string task_file(const std::string &name) {
  return std::string(DEMOPLAN_SOURCE_DIR) + "/examples/tasks/" + name + ".json";
}

fcl::Transform3d to_fcl(const Pose &p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = Eigen::Quaterniond(p[3], p[4], p[5], p[6]).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return t;
}

Pose from_fcl(const fcl::Transform3d &t) {
  const Eigen::Quaterniond q(t.linear());
  return {
      t.translation().x(), t.translation().y(), t.translation().z(), q.w(), q.x(), q.y(), q.z()};
}

Pose pose_of(const json &a) {
  Pose p;
  for (int k = 0; k < 7; ++k) p[k] = a.at(k).get<double>();
  return p;
}

// A mesh handle as FCL's hierarchy, and the radius of its vertices about the origin.
std::shared_ptr<Bvh> to_bvh(const dp_mesh *mesh, double *radius) {
  size_t nv = 0, nt = 0;
  dp_mesh_vertices(mesh, nullptr, 0, &nv);
  dp_mesh_triangles(mesh, nullptr, 0, &nt);
  std::vector<double> v(3 * nv);
  std::vector<uint32_t> t(3 * nt);
  EXPECT_EQ(dp_mesh_vertices(mesh, v.data(), nv, &nv), DP_OK);
  EXPECT_EQ(dp_mesh_triangles(mesh, t.data(), nt, &nt), DP_OK);
  std::vector<fcl::Vector3d> points;
  std::vector<fcl::Triangle> triangles;
  double r = 0;
  for (size_t i = 0; i < nv; ++i) {
    points.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    r = std::max(r, points.back().norm());
  }
  for (size_t i = 0; i < nt; ++i) triangles.emplace_back(t[3 * i], t[3 * i + 1], t[3 * i + 2]);
  auto bvh = std::make_shared<Bvh>();
  bvh->beginModel();
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  if (radius) *radius = r;
  return bvh;
}

struct Obstacles {
  std::vector<std::shared_ptr<Bvh>> bvhs;
  std::vector<fcl::Transform3d> poses;
  std::vector<std::string> names;
};

Obstacles obstacles_of(const dp_scene *scene) {
  Obstacles o;
  for (size_t i = 0; i < dp_scene_obstacle_count(scene); ++i) {
    MeshHandle mesh;
    Pose pose;
    EXPECT_EQ(dp_scene_obstacle_mesh(scene, i, &mesh.p), DP_OK);
    EXPECT_EQ(dp_scene_obstacle_info(scene, i, pose.data(), nullptr), DP_OK);
    o.bvhs.push_back(to_bvh(mesh.p, nullptr));
    o.poses.push_back(to_fcl(pose));
    o.names.push_back(dp_scene_obstacle_name(scene, i));
  }
  return o;
}

// The scene file's object mesh (the shipped scenes are in metres with the mesh in the
// object frame; a scene that is not fails here rather than being checked wrongly).
std::shared_ptr<Bvh> object_of(const std::string &task, double *radius) {
  const std::string dir = task.substr(0, task.rfind('/') + 1);
  const json t = json::parse(std::ifstream(task));
  const std::string scene_path = dir + t.at("scene").get<std::string>();
  const json s = json::parse(std::ifstream(scene_path));
  EXPECT_EQ(s.value("units", "m"), "m") << scene_path;
  EXPECT_FALSE(s.at("object").contains("mesh_pose")) << scene_path;
  const std::string mesh_path = scene_path.substr(0, scene_path.rfind('/') + 1) +
                                s.at("object").at("mesh").get<std::string>();
  MeshHandle mesh;
  EXPECT_EQ(dp_mesh_load(mesh_path.c_str(), nullptr, &mesh.p), DP_OK) << dp_last_error();
  return mesh.p ? to_bvh(mesh.p, radius) : nullptr;
}

bool meshes_collide(const Bvh &a, const fcl::Transform3d &ta, const Bvh &b,
                    const fcl::Transform3d &tb) {
  const fcl::CollisionRequestd request(1, false);
  fcl::CollisionResultd result;
  fcl::collide(&a, ta, &b, tb, request, result);
  return result.isCollision();
}

// |dp| + r theta: how far any point of an object of radius r moves, at most.
double motion(const Pose &a, const Pose &b, double r) {
  return distance(a, b) + r * turn_angle(a, b);
}

int seeds_per_task() { return dp::built_with_asan ? 2 : 20; }

class ShippedTask : public ::testing::TestWithParam<const char *> {};

TEST_P(ShippedTask, EverySeedGivesAnExecutableCollisionFreeTrajectory) {
  const std::string file = task_file(GetParam());
  TaskHandle task;
  ASSERT_EQ(dp_task_load_json(file.c_str(), &task.p), DP_OK) << dp_last_error();
  double object_radius = 0;
  const std::shared_ptr<Bvh> object = object_of(file, &object_radius);
  ASSERT_NE(object, nullptr);
  const std::string out_file = ::testing::TempDir() + "task_trajectory_" + GetParam() + ".json";

  for (int seed = 1; seed <= seeds_per_task(); ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    dp_task_run_def def;
    dp_task_run_def_init(&def);
    def.override_seed = 1;
    def.seed = static_cast<uint64_t>(seed);
    ResultHandle result;
    ASSERT_EQ(dp_task_run(task.p, &def, &result.p), DP_OK) << dp_last_error();
    const dp_trajectory *trajectory = dp_task_result_trajectory(result.p);
    const dp_robot *robot = dp_task_result_robot(result.p);
    const dp_scene *scene = dp_task_result_scene(result.p);
    const dp_path *path = dp_task_result_path(result.p);
    ASSERT_TRUE(trajectory && robot && scene && path);
    ASSERT_EQ(dp_trajectory_write_json(trajectory, out_file.c_str()), DP_OK) << dp_last_error();
    const json tj = json::parse(std::ifstream(out_file));
    const Pose world_T_base = pose_of(tj.at("world_T_base"));
    const Pose object_T_tool = pose_of(tj.at("grasp").at("object_T_tool"));
    const fcl::Transform3d tool_T_object = to_fcl(object_T_tool).inverse();
    const double v_scale = tj.at("scaling").at("velocity"),
                 a_scale = tj.at("scaling").at("acceleration");
    const size_t dof = tj.at("joint_names").size();
    ASSERT_EQ(dof, dp_robot_dof(robot));
    std::vector<double> vmax, amax;
    for (const json &l : tj.at("limits")) {
      vmax.push_back(l.at("max_velocity").get<double>() * v_scale);
      amax.push_back(l.at("max_acceleration").get<double>() * a_scale);
    }
    const json &points = tj.at("points");
    ASSERT_GE(points.size(), 2u);
    const Obstacles obstacles = obstacles_of(scene);

    const auto object_at = [&](const std::vector<double> &q) {
      Pose base_T_tool;
      EXPECT_EQ(dp_robot_fk(robot, q.data(), q.size(), base_T_tool.data()), DP_OK)
          << dp_last_error();
      return from_fcl(to_fcl(world_T_base) * to_fcl(base_T_tool) * tool_T_object);
    };
    const auto object_free = [&](const Pose &p, std::string *hit) {
      const fcl::Transform3d t = to_fcl(p);
      for (size_t k = 0; k < obstacles.bvhs.size(); ++k)
        if (meshes_collide(*object, t, *obstacles.bvhs[k], obstacles.poses[k])) {
          *hit = obstacles.names[k];
          return false;
        }
      return true;
    };
    const auto robot_free = [&](const std::vector<double> &q) {
      dp_robot_contact c;
      EXPECT_EQ(dp_robot_check(robot, scene, world_T_base.data(), q.data(), q.size(), &c), DP_OK)
          << dp_last_error();
      return c.colliding == 0;
    };

    std::vector<double> prev;
    double prev_t = 0;
    size_t object_checks = 0, robot_checks = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      const json &p = points[i];
      const std::vector<double> q = p.at("positions").get<std::vector<double>>();
      const std::vector<double> v = p.at("velocities").get<std::vector<double>>();
      const std::vector<double> a = p.at("accelerations").get<std::vector<double>>();
      const double t = p.at("seconds").get<double>();
      ASSERT_EQ(q.size(), dof);
      for (size_t j = 0; j < dof; ++j) {
        ASSERT_LE(std::fabs(v[j]), vmax[j] * (1 + 1e-6)) << "point " << i << " joint " << j;
        ASSERT_LE(std::fabs(a[j]), amax[j] * (1 + 1e-6)) << "point " << i << " joint " << j;
      }
      if (prev.empty()) {
        Pose start;
        size_t n = 1;
        ASSERT_EQ(dp_path_poses(path, start.data(), 1, &n), DP_ERR_BUFFER_TOO_SMALL);
        std::vector<double> all(7 * n);
        ASSERT_EQ(dp_path_poses(path, all.data(), n, &n), DP_OK);
        std::copy(all.begin(), all.begin() + 7, start.begin());
        const Pose at = object_at(q);
        EXPECT_LT(distance(at, start), 1e-4);
        EXPECT_LT(turn_angle(at, start), 1e-3);
        std::string hit;
        ASSERT_TRUE(object_free(at, &hit)) << "the first point: the object touches " << hit;
        ASSERT_TRUE(robot_free(q)) << "the first point";
      } else {
        ASSERT_GT(t, prev_t);
        double step = 0;
        for (size_t j = 0; j < dof; ++j) {
          step = std::max(step, std::fabs(q[j] - prev[j]));
          // The positions a controller interpolates must keep the speed limit too.
          ASSERT_LE(std::fabs(q[j] - prev[j]), vmax[j] * (t - prev_t) * (1 + 1e-3) + 1e-9)
              << "point " << i << " joint " << j;
        }
        const Pose a0 = object_at(prev), a1 = object_at(q);
        const int object_steps = static_cast<int>(std::ceil(motion(a0, a1, object_radius) / 5e-5));
        const int joint_steps = static_cast<int>(std::ceil(step / 2e-3));
        const int n = std::max({1, object_steps, joint_steps});
        const int robot_every = std::max(1, n / std::max(1, joint_steps));  // <= 2 mrad apart
        for (int s = 1; s <= n; ++s) {
          const double u = static_cast<double>(s) / n;
          std::vector<double> qs(dof);
          for (size_t j = 0; j < dof; ++j) qs[j] = prev[j] + u * (q[j] - prev[j]);
          std::string hit;
          ASSERT_TRUE(object_free(object_at(qs), &hit))
              << "between points " << i - 1 << " and " << i << " (u = " << u
              << "): the object touches " << hit;
          ++object_checks;
          if (s == n || s % robot_every == 0) {
            ASSERT_TRUE(robot_free(qs))
                << "between points " << i - 1 << " and " << i << " (u = " << u << ")";
            ++robot_checks;
          }
        }
      }
      prev = q;
      prev_t = t;
    }
    Pose goal;
    ASSERT_EQ(dp_scene_goal(scene, goal.data()), DP_OK);
    const Pose end = object_at(prev);
    EXPECT_LT(distance(end, goal), 1e-4);
    EXPECT_LT(turn_angle(end, goal), 1e-3);
    EXPECT_GT(object_checks, points.size() - 1);
    EXPECT_GT(robot_checks, 0u);
  }
  std::remove(out_file.c_str());
}

INSTANTIATE_TEST_SUITE_P(Tasks, ShippedTask,
                         ::testing::Values("l_insertion_csv", "l_insertion_mesh_csv",
                                           "offset_peg_csv", "tenon_insertion_csv",
                                           "tenon_rolled_csv", "twisted_puzzle_csv"),
                         [](const ::testing::TestParamInfo<const char *> &info) {
                           return std::string(info.param);
                         });

}  // namespace
