// The robot stage on post-processed object paths of the L insertion that touch G between
// two of their poses (saved from `demoplan plan --seed 5` and `--seed 1` before the object
// planner's edge checks were refined; tests/data). The robot stage used to report
// in_collision on them (and, on seeds 2 and 4, to accept a trajectory that carried L
// through G between its samples). Now it must succeed, and the timed trajectory,
// re-checked densely here with the plain collision test, must be free.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdio>
#include <memory>

#include "io/path_json.hpp"
#include "io/scene_json.hpp"
#include "plan/se3_motion_validator.hpp"
#include "robot/kinematics.hpp"
#include "robot/link_geometry.hpp"
#include "robot/robot_plan.hpp"
#include "robot_data.hpp"

namespace {

dp::Isometry translation(double x, double y, double z) {
  dp::Isometry T = dp::Isometry::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

std::vector<dp::Isometry> saved_path(const std::string &name) {
  const dp::io::PathFile f =
      dp::io::read_path_json(std::string(DEMOPLAN_SOURCE_DIR) + "/tests/data/" + name);
  std::vector<dp::Isometry> out;
  for (size_t i = 0; i < f.poses7.size() / 7; ++i)
    out.push_back(dp::pose_from7(&f.poses7[7 * i], "pose"));
  return out;
}

class RobotFollow : public ::testing::TestWithParam<const char *> {};

TEST_P(RobotFollow, SucceedsAndTheTimedTrajectoryIsFreeAtFineSteps) {
  const auto model = std::make_shared<const dp::RobotModel>(
      dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {}));
  std::vector<double> rest(model->joints.size(), 0.0);  // as scripts/demo
  rest[model->find_joint("LARM_JOINT1")] = -0.01;
  rest[model->find_joint("LARM_JOINT2")] = -1.57;
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), {}, rest);
  const dp::Chain chain = dp::make_chain(*model, "WAIST", "RARM_JOINT5_Link");
  const auto scene = dp::load_scene_json(std::string(DEMOPLAN_SOURCE_DIR) +
                                         "/examples/scenes/l_insertion/scene.json");
  const std::vector<dp::Isometry> path = saved_path(GetParam());

  // The path itself touches G between two of its poses (what made the stage fail).
  bool touches = false;
  for (size_t i = 1; i < path.size() && !touches; ++i)
    for (int k = 1; k < 1000 && !touches; ++k)
      touches = scene->world().first_collision(
                    dp::plan::interpolate_pose(path[i - 1], path[i], k / 1000.0)) >= 0;
  EXPECT_TRUE(touches) << "the fixture no longer shows the problem";

  // The settings of dp_plan_robot's defaults and `demoplan trajectory`.
  dp::RobotPlanOptions o;
  o.world_T_base = translation(-0.45, 0.2, 0);
  o.object_T_tool = translation(-0.046, 0, 0.15);
  for (const dp::ChainVariable &v : chain.variables)
    o.timing.max_velocity.push_back(v.limits.velocity);
  o.timing.max_acceleration.assign(7, 1.0);
  o.timing.path_tolerance = 1e-4;
  o.time_limit = 60;  // generous for sanitizer builds
  const dp::RobotPlanResult r = dp::plan_robot_along_path(chain, rc, *scene, path, o);
  ASSERT_EQ(r.outcome, dp::RobotPlanOutcome::solved) << r.message;
  std::printf("%s: %s\n", GetParam(), r.message.c_str());
  EXPECT_GT(r.detours, 0u);
  EXPECT_LE(r.largest_detour, 2e-3);

  // Dense re-check: every sample (links, self-collision, L), and L at 50 points between
  // neighbouring samples (joint chords; at 100 Hz and 1 rad/s^2 a chord is within
  // 1.3e-5 rad of the trajectory).
  const dp::Trajectory &t = r.trajectory;
  const int n = t.dof;
  const dp::ObstacleSet obstacles(scene->obstacles());
  const int waist = model->find_link("WAIST");
  const dp::Isometry tool_T_object = o.object_T_tool.inverse();
  const auto object_at = [&](const double *q) {
    return dp::Isometry(o.world_T_base * dp::forward_kinematics(chain, q).isometry() *
                        tool_T_object);
  };
  std::vector<dp::Isometry> links;
  std::vector<double> q(n);
  for (size_t k = 0; k < t.count(); ++k) {
    const double *qk = &t.positions[k * n];
    rc.poses().in_world(rc.poses().joint_values(chain, qk), waist, o.world_T_base, links);
    const dp::RobotContact c = rc.check(links, &obstacles, true);
    ASSERT_LT(c.link, 0) << "sample " << k << ": " << rc.describe(c, &obstacles);
    ASSERT_LT(scene->world().first_collision(object_at(qk)), 0) << "sample " << k << ": L hits G";
    if (k == 0) continue;
    for (int j = 1; j < 50; ++j) {
      for (int i = 0; i < n; ++i) q[i] = qk[i - n] + (qk[i] - qk[i - n]) * j / 50.0;
      ASSERT_LT(scene->world().first_collision(object_at(q.data())), 0)
          << "between samples " << k - 1 << " and " << k << " (" << j << "/50): L hits G";
    }
  }
  // L starts and ends where the path does.
  EXPECT_LE((object_at(&t.positions[0]).translation() - path.front().translation()).norm(), 1e-5);
  EXPECT_LE((object_at(&t.positions[(t.count() - 1) * n]).translation() - path.back().translation())
                .norm(),
            1e-5);
}

INSTANTIATE_TEST_SUITE_P(LInsertion, RobotFollow,
                         ::testing::Values("l_insertion_seed5_path.json",
                                           "l_insertion_seed1_path.json"),
                         [](const ::testing::TestParamInfo<const char *> &i) {
                           return std::string(i.param).find("seed5") != std::string::npos ? "Seed5"
                                                                                          : "Seed1";
                         });

}  // namespace
