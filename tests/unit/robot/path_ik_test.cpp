// IK along an object path with a fixed grasp: a path traced by a smooth joint motion is
// followed on the same branch without breaks; leaving the workspace is reported as
// breaks; densification bounds the steps.
#include "robot/path_ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "core/error.hpp"
#include "robot/urdf_model.hpp"
#include "robot_data.hpp"

namespace {

dp::Isometry pose(double x, double y, double z, double angle, const Eigen::Vector3d &axis) {
  dp::Isometry T = dp::Isometry::Identity();
  T.translate(Eigen::Vector3d(x, y, z));
  T.rotate(Eigen::AngleAxisd(angle, axis.normalized()));
  return T;
}

struct Rig {
  dp::RobotModel model = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  dp::Chain chain = dp::make_chain(model, "base", "tool0");
  dp::Isometry world_T_base = pose(0.3, -0.2, 0.8, 0.4, Eigen::Vector3d::UnitZ());
  dp::Isometry object_T_tool = pose(0.0, 0.05, 0.12, 2.5, Eigen::Vector3d(1, 0.2, 0));
};

// The object path that a straight joint motion from q0 to q1 carries.
std::vector<dp::Isometry> traced_path(const Rig &s, const double *q0, const double *q1, int n,
                                      std::vector<std::vector<double>> &joints) {
  std::vector<dp::Isometry> path;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    std::vector<double> q(6);
    for (int k = 0; k < 6; ++k) q[k] = (1 - t) * q0[k] + t * q1[k];
    joints.push_back(q);
    path.push_back(s.world_T_base * dp::forward_kinematics(s.chain, q.data()).isometry() *
                   s.object_T_tool.inverse());
  }
  return path;
}

TEST(PathIk, FollowsATracedPathOnOneBranch) {
  const Rig s;
  const double q0[6] = {0.2, -1.4, 1.6, -1.0, 1.2, 0.1}, q1[6] = {1.1, -1.0, 1.2, -1.6, 0.9, 0.8};
  std::vector<std::vector<double>> truth;
  const std::vector<dp::Isometry> path = traced_path(s, q0, q1, 200, truth);
  const dp::PathIkResult r =
      dp::ik_along_path(s.chain, path, s.object_T_tool, s.world_T_base, q0, 6, {});
  ASSERT_EQ(r.count(), 200u);
  EXPECT_TRUE(r.complete());
  for (size_t i = 0; i < r.count(); ++i) {
    ASSERT_TRUE(r.solved[i]) << i;
    double err = 0;
    for (int k = 0; k < 6; ++k) err = std::max(err, std::abs(r.joints[i * 6 + k] - truth[i][k]));
    EXPECT_LE(err, 1e-3) << "sample " << i << " left the branch";
    const dp::Isometry tool =
        s.world_T_base * dp::forward_kinematics(s.chain, &r.joints[i * 6]).isometry();
    EXPECT_LE((tool.translation() - (path[i] * s.object_T_tool).translation()).norm(), 1e-5);
  }
}

TEST(PathIk, UnreachableStretchIsABreak) {
  const Rig s;
  const double q0[6] = {0.2, -1.4, 1.6, -1.0, 1.2, 0.1};
  std::vector<dp::Isometry> path;
  const dp::Isometry start =
      s.world_T_base * dp::forward_kinematics(s.chain, q0).isometry() * s.object_T_tool.inverse();
  for (int i = 0; i < 30; ++i) {
    dp::Isometry p = start;
    const double out = i >= 10 && i < 20 ? 1.5 : 0.0;  // 1.5 m away for samples 10..19
    p.translation() += Eigen::Vector3d(out, 0, 0.002 * i);
    path.push_back(p);
  }
  dp::PathIkOptions o;
  o.ik.max_attempts = 5;
  const dp::PathIkResult r =
      dp::ik_along_path(s.chain, path, s.object_T_tool, s.world_T_base, q0, 6, o);
  EXPECT_FALSE(r.complete());
  for (int i = 0; i < 30; ++i) EXPECT_EQ(r.solved[i] == 1, i < 10 || i >= 20) << i;
  // Every unsolved sample is a break; coming back at 20 may or may not jump.
  for (int i = 10; i < 20; ++i)
    EXPECT_NE(std::find(r.breaks.begin(), r.breaks.end(), static_cast<size_t>(i)), r.breaks.end())
        << i;
  EXPECT_EQ(std::count(r.breaks.begin(), r.breaks.end(), 5u), 0);
}

TEST(PathIk, DensifyBoundsTheSteps) {
  const std::vector<dp::Isometry> two = {pose(0, 0, 0, 0, Eigen::Vector3d::UnitZ()),
                                         pose(0.1, 0, 0, 0.5, Eigen::Vector3d::UnitZ())};
  const std::vector<dp::Isometry> d = dp::densify_poses(two, 0.01, 0.05);
  ASSERT_EQ(d.size(), 11u);
  EXPECT_TRUE(d.front().isApprox(two.front()));
  EXPECT_TRUE(d.back().isApprox(two.back()));
  for (size_t i = 1; i < d.size(); ++i) {
    EXPECT_LE((d[i].translation() - d[i - 1].translation()).norm(), 0.01 + 1e-12);
    EXPECT_LE(Eigen::AngleAxisd(d[i].linear() * d[i - 1].linear().transpose()).angle(),
              0.05 + 1e-12);
  }
  EXPECT_THROW(dp::densify_poses(two, 0, 0.05), dp::Error);
}

TEST(PathIk, BadInputs) {
  const Rig s;
  const double q0[6] = {0.2, -1.4, 1.6, -1.0, 1.2, 0.1};
  try {
    dp::ik_along_path(s.chain, {}, s.object_T_tool, s.world_T_base, q0, 6, {});
    ADD_FAILURE();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_INVALID_ARGUMENT);
  }
  dp::PathIkOptions o;
  o.max_joint_step = 0;
  try {
    dp::ik_along_path(s.chain, {s.world_T_base}, s.object_T_tool, s.world_T_base, q0, 6, o);
    ADD_FAILURE();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_OUT_OF_RANGE);
  }
  try {
    dp::ik_along_path(s.chain, {s.world_T_base}, s.object_T_tool, s.world_T_base, q0, 5, {});
    ADD_FAILURE();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_INVALID_ARGUMENT);
  }
}

}  // namespace
