// Pose conversions: RPY convention, quaternion validation, matrices, compose/inverse,
// checked on many seeded random poses against independent Eigen constructions.
#include "core/pose.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/error.hpp"
#include "demoplan.h"

namespace {

dp::Isometry random_pose(std::mt19937 &rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Quaterniond q(u(rng), u(rng), u(rng), u(rng));
  q.normalize();
  dp::Isometry T = dp::Isometry::Identity();
  T.linear() = q.toRotationMatrix();
  T.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
  return T;
}

TEST(Rpy, MatchesFixedAxesConvention) {
  // R = Rz(yaw) Ry(pitch) Rx(roll): a pure yaw of 90 degrees maps x onto y.
  const Eigen::Matrix3d R = dp::rpy_to_matrix(0, 0, M_PI / 2);
  EXPECT_NEAR((R * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-15);
  // Roll is applied first: roll 90 then yaw 90 maps y -> z -> z.
  const Eigen::Matrix3d R2 = dp::rpy_to_matrix(M_PI / 2, 0, M_PI / 2);
  EXPECT_NEAR((R2 * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-15);
}

TEST(Rpy, RoundTripsAwayFromGimbalLock) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> a(-M_PI, M_PI), p(-1.5, 1.5);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d rpy(a(rng), p(rng), a(rng));
    const Eigen::Vector3d back = dp::matrix_to_rpy(dp::rpy_to_matrix(rpy[0], rpy[1], rpy[2]));
    EXPECT_NEAR((back - rpy).norm(), 0, 1e-9) << i;
  }
}

TEST(Rpy, GimbalLockKeepsTheRotation) {
  for (double pitch : {M_PI / 2, -M_PI / 2}) {
    const Eigen::Matrix3d R = dp::rpy_to_matrix(0.3, pitch, -0.4);
    const Eigen::Vector3d rpy = dp::matrix_to_rpy(R);
    EXPECT_EQ(rpy[0], 0.0);
    EXPECT_NEAR((dp::rpy_to_matrix(rpy[0], rpy[1], rpy[2]) - R).norm(), 0, 1e-9);
  }
}

TEST(Quaternion, RejectsZeroAndNonUnit) {
  const double zero[4] = {0, 0, 0, 0}, big[4] = {1, 0, 0, 0.01}, nan[4] = {NAN, 0, 0, 0};
  const double ok[4] = {1 + 5e-7, 0, 0, 0};
  try {
    dp::quat_from_wxyz(zero, "q");
    FAIL();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_BAD_QUATERNION);
  }
  try {
    dp::quat_from_wxyz(big, "q");
    FAIL();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_BAD_QUATERNION);
  }
  try {
    dp::quat_from_wxyz(nan, "q");
    FAIL();
  } catch (const dp::Error &e) {
    EXPECT_EQ(e.status(), DP_ERR_NOT_FINITE);
  }
  EXPECT_NEAR(dp::quat_from_wxyz(ok, "q").norm(), 1.0, 1e-15);
}

TEST(PoseApi, ComposeInverseRelativeAgreeWithEigen) {
  std::mt19937 rng(11);
  for (int i = 0; i < 500; ++i) {
    const dp::Isometry A = random_pose(rng), B = random_pose(rng);
    double a[7], b[7], ab[7], ainv[7], rel[7];
    dp::pose_to7(A, a);
    dp::pose_to7(B, b);
    ASSERT_EQ(dp_pose_compose(a, b, ab), DP_OK);
    ASSERT_EQ(dp_pose_inverse(a, ainv), DP_OK);
    ASSERT_EQ(dp_pose_relative(a, b, rel), DP_OK);
    EXPECT_NEAR((dp::pose_from7(ab, "ab").matrix() - (A * B).matrix()).norm(), 0, 1e-12);
    EXPECT_NEAR((dp::pose_from7(ainv, "ainv").matrix() - A.inverse().matrix()).norm(), 0, 1e-12);
    EXPECT_NEAR((dp::pose_from7(rel, "rel").matrix() - (A.inverse() * B).matrix()).norm(), 0,
                1e-12);
    EXPECT_GE(ab[3], 0.0);
  }
}

TEST(PoseApi, MatrixRoundTripAndValidation) {
  std::mt19937 rng(3);
  for (int i = 0; i < 200; ++i) {
    double p[7], m[16], back[7];
    dp::pose_to7(random_pose(rng), p);
    ASSERT_EQ(dp_pose_to_matrix(p, m), DP_OK);
    ASSERT_EQ(dp_matrix_to_pose(m, back), DP_OK);
    for (int k = 0; k < 7; ++k) EXPECT_NEAR(back[k], p[k], 1e-12);
  }
  double m[16] = {2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}, pose[7];
  EXPECT_EQ(dp_matrix_to_pose(m, pose), DP_ERR_BAD_QUATERNION);
  double mirror[16] = {-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  EXPECT_EQ(dp_matrix_to_pose(mirror, pose), DP_ERR_BAD_QUATERNION);
  double last[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1};
  EXPECT_EQ(dp_matrix_to_pose(last, pose), DP_ERR_INVALID_ARGUMENT);
  EXPECT_NE(std::string(dp_last_error()).find("last row"), std::string::npos);
}

TEST(PoseApi, RpyQuatAgreeWithMatrix) {
  const double rpy[3] = {0.1, -0.7, 2.5};
  double q[4], back[3];
  ASSERT_EQ(dp_rpy_to_quat(rpy, q), DP_OK);
  const Eigen::Quaterniond eq(q[0], q[1], q[2], q[3]);
  EXPECT_NEAR((eq.toRotationMatrix() - dp::rpy_to_matrix(0.1, -0.7, 2.5)).norm(), 0, 1e-14);
  ASSERT_EQ(dp_quat_to_rpy(q, back), DP_OK);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], rpy[k], 1e-12);
}

}  // namespace
