// Chains: which joints a base -> tip path holds, the tool frame, and bad names or vectors.
#include "robot/chain.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "robot/kinematics.hpp"
#include "robot/urdf_model.hpp"
#include "robot_data.hpp"

namespace {

using dp_test::expect_error;

dp::RobotModel nextage() { return dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {}); }

TEST(Chain, NextageArmIncludesTheWaist) {
  const dp::Chain c = dp::make_chain(nextage(), "WAIST", "RARM_JOINT5_Link");
  EXPECT_EQ(c.dof(), 7);
  EXPECT_EQ(c.variable_list(),
            "CHEST_JOINT0, RARM_JOINT0, RARM_JOINT1, RARM_JOINT2, RARM_JOINT3, RARM_JOINT4, "
            "RARM_JOINT5");
  EXPECT_DOUBLE_EQ(c.variables[3].limits.lower, -2.75762);
  EXPECT_DOUBLE_EQ(c.variables[3].limits.velocity, 0.5);
  const dp::Chain arm = dp::make_chain(nextage(), "CHEST_JOINT0_Link", "RARM_JOINT5_Link");
  EXPECT_EQ(arm.dof(), 6);
  const dp::Chain none = dp::make_chain(nextage(), "WAIST", "WAIST");
  EXPECT_EQ(none.dof(), 0);
}

TEST(Chain, ToolFrameIsAppliedAfterTheTip) {
  dp::Chain c = dp::make_chain(nextage(), "WAIST", "RARM_JOINT5_Link");
  const double q[7] = {0.3, 0.1, -0.6, -1.2, 0.4, 0.2, -0.5};
  const dp::Isometry tip = dp::forward_kinematics(c, q).isometry();
  dp::Isometry tool = dp::Isometry::Identity();
  tool.translate(Eigen::Vector3d(-0.1, 0.02, -0.05));
  tool.rotate(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  c.set_tool(tool);
  const dp::Isometry with_tool = dp::forward_kinematics(c, q).isometry();
  EXPECT_LE(((tip * tool).matrix() - with_tool.matrix()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Chain, UnknownBaseOrTipIsUnknownName) {
  const dp::RobotModel m = nextage();
  expect_error([&] { dp::make_chain(m, "WAIST", "RARM_JOINT6_Link"); }, DP_ERR_UNKNOWN_NAME,
               "tip link 'RARM_JOINT6_Link' is not a link of robot 'nextage_like'");
  expect_error([&] { dp::make_chain(m, "waist", "RARM_JOINT5_Link"); }, DP_ERR_UNKNOWN_NAME,
               "(links: WAIST, ");
}

TEST(Chain, FloatingJointOnThePathIsUnsupported) {
  const dp::RobotModel m = dp::parse_urdf(R"(<robot name="r"><link name="a"/><link name="b"/>
    <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)",
                                          "", {});
  expect_error([&] { dp::make_chain(m, "a", "b"); }, DP_ERR_UNSUPPORTED,
               "'free' on the chain a -> b is floating");
}

TEST(Chain, TooManyJointsIsUnsupported) {
  std::string xml = "<robot name='long'><link name='l0'/>";
  for (int i = 1; i <= 17; ++i) {
    xml += "<link name='l" + std::to_string(i) + "'/><joint name='j" + std::to_string(i) +
           "' type='continuous'><parent link='l" + std::to_string(i - 1) + "'/><child link='l" +
           std::to_string(i) + "'/></joint>";
  }
  const dp::RobotModel m = dp::parse_urdf(xml + "</robot>", "", {});
  EXPECT_EQ(dp::make_chain(m, "l0", "l16").dof(), 16);
  expect_error([&] { dp::make_chain(m, "l0", "l17"); }, DP_ERR_UNSUPPORTED, "more than 16");
}

TEST(Chain, JointVectorChecks) {
  const dp::Chain c = dp::make_chain(nextage(), "WAIST", "RARM_JOINT5_Link");
  const double ok[7] = {0, 0, -0.5, -1, 0, 0, 0};
  EXPECT_NO_THROW(dp::check_joint_vector(c, ok, 7, true, "q"));
  expect_error([&] { dp::check_joint_vector(c, ok, 6, true, "q"); }, DP_ERR_INVALID_ARGUMENT,
               "q has 6 values; the chain WAIST -> RARM_JOINT5_Link has 7 joints (CHEST_JOINT0, ");
  double bad[7] = {0, 0, -0.5, 0.5, 0, 0, 0};  // RARM_JOINT2 upper limit is 0
  expect_error([&] { dp::check_joint_vector(c, bad, 7, true, "q"); }, DP_ERR_OUT_OF_RANGE,
               "q[3] (RARM_JOINT2) is 0.500000, outside its limits [-2.757620, 0.000000]");
  EXPECT_NO_THROW(dp::check_joint_vector(c, bad, 7, false, "q"));
  bad[1] = std::nan("");
  expect_error([&] { dp::check_joint_vector(c, bad, 7, false, "q"); }, DP_ERR_NOT_FINITE, "q");
  expect_error([&] { dp::check_joint_vector(c, nullptr, 7, false, "q"); }, DP_ERR_NULL_POINTER,
               "q is NULL");
}

}  // namespace
