// Forward kinematics against independent references: the UR5e's official DH formulas,
// the vendor Nextage URDF (for the project's own model), chain inversion, finite
// differences for the Jacobian; and the no-allocation promise of the hot path.
#include "robot/kinematics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "core/sanitizers.hpp"
#include "robot/chain.hpp"
#include "robot/urdf_model.hpp"
#include "robot_data.hpp"

// Counts heap allocations while `counting` is set (the no-allocation test). AddressSanitizer
// owns the allocator in sanitized builds, so the count is not taken there (DP_ASAN: gcc's
// and clang's ways of saying so; clang 14 has no __SANITIZE_ADDRESS__).
#if defined(DP_ASAN)
#define DP_COUNT_ALLOCATIONS 0
#else
#define DP_COUNT_ALLOCATIONS 1
#endif
namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

#if DP_COUNT_ALLOCATIONS
void *operator new(std::size_t n) {
  if (counting) ++allocations;
  if (void *p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void *operator new[](std::size_t n) { return operator new(n); }
void operator delete(void *p) noexcept { std::free(p); }
void operator delete(void *p, std::size_t) noexcept { std::free(p); }
void operator delete[](void *p) noexcept { std::free(p); }
void operator delete[](void *p, std::size_t) noexcept { std::free(p); }
#endif

namespace {

constexpr double pi = 3.141592653589793;

// Standard DH: T = prod Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i), UR5e's published values.
dp::Isometry ur5e_dh(const double *q) {
  const double d[6] = {0.1625, 0, 0, 0.1333, 0.0997, 0.0996};
  const double a[6] = {0, -0.425, -0.3922, 0, 0, 0};
  const double alpha[6] = {pi / 2, 0, 0, pi / 2, -pi / 2, 0};
  dp::Isometry T = dp::Isometry::Identity();
  for (int i = 0; i < 6; ++i)
    T = T * Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) *
        Eigen::Translation3d(a[i], 0, d[i]) * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
  return T;
}

std::vector<double> random_q(const dp::Chain &c, std::mt19937_64 &rng) {
  std::vector<double> q(c.dof());
  for (int i = 0; i < c.dof(); ++i) {
    const dp::JointLimits &l = c.variables[i].limits;
    std::uniform_real_distribution<double> u(l.has_position ? l.lower : -pi,
                                             l.has_position ? l.upper : pi);
    q[i] = u(rng);
  }
  return q;
}

// Largest position (m) and rotation-matrix entry difference.
std::pair<double, double> difference(const dp::Isometry &a, const dp::Isometry &b) {
  return {(a.translation() - b.translation()).norm(),
          (a.linear() - b.linear()).cwiseAbs().maxCoeff()};
}

TEST(Kinematics, Ur5eVendorUrdfMatchesOfficialDh) {
  REQUIRE_FILE(dp_test::vendor_ur5e());
  const dp::RobotModel m = dp::load_urdf(dp_test::vendor_ur5e(), {});
  const dp::Chain c = dp::make_chain(m, "base", "tool0");
  ASSERT_EQ(c.dof(), 6);
  EXPECT_EQ(c.variable_list(),
            "shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, "
            "wrist_3_joint");
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const Eigen::Vector3d home = dp::forward_kinematics(c, zero).translation;
  EXPECT_NEAR((home - Eigen::Vector3d(-0.8172, -0.2329, 0.0628)).norm(), 0, 1e-9)
      << home.transpose();
  std::mt19937_64 rng(20240601);
  double worst_p = 0, worst_r = 0;
  for (int k = 0; k < 1000; ++k) {
    const std::vector<double> q = random_q(c, rng);
    const auto [dpos, drot] =
        difference(dp::forward_kinematics(c, q.data()).isometry(), ur5e_dh(q.data()));
    worst_p = std::max(worst_p, dpos);
    worst_r = std::max(worst_r, drot);
  }
  EXPECT_LE(worst_p, 1e-9);
  EXPECT_LE(worst_r, 1e-9);
  RecordProperty("worst_position_m", std::to_string(worst_p));
  std::printf("UR5e vendor URDF vs DH, 1000 configurations: worst %.3g m, %.3g (rotation)\n",
              worst_p, worst_r);
}

TEST(Kinematics, Ur5eLikeModelMatchesOfficialDh) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "base", "tool0");
  ASSERT_EQ(c.dof(), 6);
  std::mt19937_64 rng(7);
  for (int k = 0; k < 1000; ++k) {
    const std::vector<double> q = random_q(c, rng);
    const auto [dpos, drot] =
        difference(dp::forward_kinematics(c, q.data()).isometry(), ur5e_dh(q.data()));
    ASSERT_LE(dpos, 1e-12) << k;
    ASSERT_LE(drot, 1e-12) << k;
  }
}

TEST(Kinematics, Ur5eLikeFlangeMatchesVendorFlange) {
  REQUIRE_FILE(dp_test::vendor_ur5e());
  const dp::RobotModel vendor = dp::load_urdf(dp_test::vendor_ur5e(), {});
  const dp::RobotModel ours = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  for (const char *tip : {"tool0", "flange"}) {
    const dp::Chain cv = dp::make_chain(vendor, "base_link", tip);
    const dp::Chain co = dp::make_chain(ours, "base_link", tip);
    std::mt19937_64 rng(11);
    for (int k = 0; k < 200; ++k) {
      const std::vector<double> q = random_q(cv, rng);
      const auto [dpos, drot] = difference(dp::forward_kinematics(cv, q.data()).isometry(),
                                           dp::forward_kinematics(co, q.data()).isometry());
      ASSERT_LE(dpos, 1e-9) << tip;
      ASSERT_LE(drot, 1e-9) << tip;
    }
  }
}

TEST(Kinematics, NextageLikeModelMatchesVendorUrdf) {
  REQUIRE_FILE(dp_test::vendor_nextage());
  dp::UrdfOptions kinematics_only;
  kinematics_only.require_meshes = false;
  const dp::RobotModel vendor = dp::load_urdf(dp_test::vendor_nextage(), kinematics_only);
  const dp::RobotModel ours = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  for (const char *tip : {"RARM_JOINT5_Link", "LARM_JOINT5_Link", "HEAD_JOINT1_Link"}) {
    const dp::Chain cv = dp::make_chain(vendor, "WAIST", tip);
    const dp::Chain co = dp::make_chain(ours, "WAIST", tip);
    ASSERT_EQ(cv.variable_list(), co.variable_list());
    std::mt19937_64 rng(3);
    double worst = 0;
    for (int k = 0; k < 1000; ++k) {
      const std::vector<double> q = random_q(cv, rng);
      const auto [dpos, drot] = difference(dp::forward_kinematics(cv, q.data()).isometry(),
                                           dp::forward_kinematics(co, q.data()).isometry());
      worst = std::max({worst, dpos, drot});
    }
    EXPECT_LE(worst, 1e-9) << tip;
  }
  // Same joint names, types and limits everywhere.
  for (const dp::UrdfJoint &jv : vendor.joints) {
    const int i = ours.find_joint(jv.name);
    ASSERT_GE(i, 0) << jv.name;
    const dp::UrdfJoint &jo = ours.joints[i];
    EXPECT_EQ(jo.type, jv.type) << jv.name;
    EXPECT_EQ(jo.limits.lower, jv.limits.lower) << jv.name;
    EXPECT_EQ(jo.limits.upper, jv.limits.upper) << jv.name;
    EXPECT_EQ(jo.limits.velocity, jv.limits.velocity) << jv.name;
    EXPECT_EQ(jo.limits.effort, jv.limits.effort) << jv.name;
    EXPECT_EQ(jo.axis, jv.axis) << jv.name;
  }
}

// A chain run backwards (and one that goes up one arm and down the other) equals the
// composition of the downward chains.
TEST(Kinematics, ChainsThroughTheTreeComposeLikeTransforms) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  const dp::Chain left = dp::make_chain(m, "WAIST", "LARM_JOINT5_Link");
  const dp::Chain right = dp::make_chain(m, "WAIST", "RARM_JOINT5_Link");
  const dp::Chain back = dp::make_chain(m, "RARM_JOINT5_Link", "WAIST");
  const dp::Chain across = dp::make_chain(m, "LARM_JOINT5_Link", "RARM_JOINT5_Link");
  ASSERT_EQ(across.dof(), 12);  // the waist is not on the path between the hands
  std::mt19937_64 rng(5);
  for (int k = 0; k < 200; ++k) {
    const std::vector<double> ql = random_q(left, rng), qr = random_q(right, rng);
    const dp::Isometry wl = dp::forward_kinematics(left, ql.data()).isometry();
    const dp::Isometry wr = dp::forward_kinematics(right, qr.data()).isometry();
    // back's variables are right's, in reverse order.
    std::vector<double> qb(qr.rbegin(), qr.rend());
    auto [p1, r1] = difference(dp::forward_kinematics(back, qb.data()).isometry(), wr.inverse());
    EXPECT_LE(std::max(p1, r1), 1e-12);
    // across: left arm joints from the hand up (reverse), then the right arm without the waist.
    std::vector<double> qa(ql.rbegin(), ql.rend() - 1);
    qa.insert(qa.end(), qr.begin() + 1, qr.end());
    std::vector<double> qr_same = qr;
    qr_same[0] = ql[0];  // both arms hang from the same waist angle
    const dp::Isometry wr_same = dp::forward_kinematics(right, qr_same.data()).isometry();
    auto [p2, r2] =
        difference(dp::forward_kinematics(across, qa.data()).isometry(), wl.inverse() * wr_same);
    EXPECT_LE(std::max(p2, r2), 1e-12);
  }
}

// Columns of the Jacobian against central differences of FK.
void expect_jacobian_matches(const dp::Chain &c, uint64_t seed) {
  std::mt19937_64 rng(seed);
  for (int k = 0; k < 50; ++k) {
    std::vector<double> q = random_q(c, rng);
    dp::Jacobian J;
    const dp::Frame f = dp::forward_kinematics(c, q.data(), J);
    ASSERT_EQ(J.cols(), c.dof());
    EXPECT_LE((f.translation - dp::forward_kinematics(c, q.data()).translation).norm(), 1e-15);
    const double h = 1e-6;
    for (int i = 0; i < c.dof(); ++i) {
      std::vector<double> qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const dp::Frame fp = dp::forward_kinematics(c, qp.data()),
                      fm = dp::forward_kinematics(c, qm.data());
      const Eigen::Vector3d v = (fp.translation - fm.translation) / (2 * h);
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(fp.rotation * fm.rotation.transpose()));
      const Eigen::Vector3d w = aa.angle() * aa.axis() / (2 * h);
      EXPECT_LE((J.block<3, 1>(0, i) - v).norm(), 1e-7) << c.variables[i].name;
      EXPECT_LE((J.block<3, 1>(3, i) - w).norm(), 1e-7) << c.variables[i].name;
    }
  }
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const dp::RobotModel ur = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  dp::Chain c = dp::make_chain(ur, "base_link", "flange");
  c.set_tool(dp::Isometry(Eigen::Translation3d(0.02, -0.03, 0.15)));
  expect_jacobian_matches(c, 1);
  const dp::RobotModel nx = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  expect_jacobian_matches(dp::make_chain(nx, "WAIST", "RARM_JOINT5_Link"), 2);
  expect_jacobian_matches(dp::make_chain(nx, "LARM_JOINT5_Link", "RARM_JOINT5_Link"), 3);
}

TEST(Kinematics, MimicAndPrismaticJoints) {
  const dp::RobotModel m = dp::parse_urdf(R"(<robot name="r">
    <link name="a"/><link name="b"/><link name="c"/><link name="d"/>
    <joint name="lead" type="prismatic"><parent link="a"/><child link="b"/><axis xyz="1 0 0"/>
      <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
    <joint name="spin" type="continuous"><parent link="b"/><child link="c"/><axis xyz="0 0 -1"/></joint>
    <joint name="follow" type="revolute"><parent link="c"/><child link="d"/>
      <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/>
      <limit lower="-3" upper="3" velocity="1" effort="1"/>
      <mimic joint="spin" multiplier="-2" offset="0.1"/></joint>
  </robot>)",
                                          "", {});
  const dp::Chain c = dp::make_chain(m, "a", "d");
  ASSERT_EQ(c.variable_list(), "lead, spin");
  const double q[2] = {0.3, 0.4};
  const dp::Frame f = dp::forward_kinematics(c, q);
  // spin turns -0.4 about z; follow turns -2 * 0.4 + 0.1 about z.
  EXPECT_NEAR(
      (f.translation - Eigen::Vector3d(0.3 + 0.5 * std::cos(-0.4), 0.5 * std::sin(-0.4), 0)).norm(),
      0, 1e-15);
  const double yaw = std::atan2(f.rotation(1, 0), f.rotation(0, 0));
  EXPECT_NEAR(yaw, -0.4 - 0.8 + 0.1, 1e-15);
  expect_jacobian_matches(c, 4);
}

TEST(Kinematics, ForwardKinematicsAndJacobianDoNotAllocate) {
  if (!DP_COUNT_ALLOCATIONS) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "WAIST", "RARM_JOINT5_Link");
  const double q[7] = {0.1, -0.2, -0.5, -1.0, 0.3, 0.2, 0.1};
  dp::Jacobian J;
  double sink = 0;
  counting = true;
  for (int k = 0; k < 1000; ++k) {
    sink += dp::forward_kinematics(c, q).translation.x();
    sink += dp::forward_kinematics(c, q, J).translation.y() + J(0, 0);
  }
  counting = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_TRUE(std::isfinite(sink));
}

}  // namespace
