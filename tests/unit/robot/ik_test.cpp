// IK: round trips from FK of random configurations (6-DOF UR5e, 7-DOF Nextage arm with
// waist, an underactuated arm), limits, the seed's solution first, distinct solutions,
// unreachable targets with their residual, determinism and bad inputs.
#include "robot/ik.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "core/error.hpp"
#include "robot/urdf_model.hpp"
#include "robot_data.hpp"

namespace {

constexpr double pi = 3.141592653589793;

using dp_test::expect_error;

dp::JointVector random_q(const dp::Chain &c, std::mt19937_64 &rng) {
  dp::JointVector q(c.dof());
  for (int i = 0; i < c.dof(); ++i) {
    const dp::JointLimits &l = c.variables[i].limits;
    q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
  }
  return q;
}

void expect_within_limits(const dp::Chain &c, const dp::JointVector &q) {
  for (int i = 0; i < c.dof(); ++i) {
    EXPECT_GE(q[i], c.variables[i].limits.lower) << c.variables[i].name;
    EXPECT_LE(q[i], c.variables[i].limits.upper) << c.variables[i].name;
  }
}

// The pose reached by q is the target within the tolerances.
void expect_reaches(const dp::Chain &c, const dp::JointVector &q, const dp::Isometry &target,
                    const dp::IkOptions &o) {
  const dp::Isometry T = dp::forward_kinematics(c, q.data()).isometry();
  EXPECT_LE((T.translation() - target.translation()).norm(), o.position_tolerance);
  EXPECT_LE(Eigen::AngleAxisd(T.linear() * target.linear().transpose()).angle(),
            o.orientation_tolerance);
}

// Solves n random reachable targets from random seeds; all must succeed.
void round_trips(const dp::Chain &c, int n, uint64_t seed) {
  std::mt19937_64 rng(seed);
  dp::IkOptions o;
  int failures = 0;
  for (int k = 0; k < n; ++k) {
    const dp::Isometry target = dp::forward_kinematics(c, random_q(c, rng).data()).isometry();
    const dp::JointVector start = random_q(c, rng);
    o.random_seed = static_cast<uint64_t>(k);
    const dp::IkResult r = dp::solve_ik(c, target, start.data(), c.dof(), o);
    if (!r.success) {
      ++failures;
      ADD_FAILURE() << "target " << k << " not solved: residual " << r.closest.position_error
                    << " m, " << r.closest.orientation_error << " rad after " << r.attempts
                    << " attempts";
      continue;
    }
    expect_reaches(c, r.solutions[0].q, target, o);
    expect_within_limits(c, r.solutions[0].q);
    EXPECT_EQ(r.closest.position_error, r.solutions[0].position_error);
  }
  EXPECT_EQ(failures, 0) << "of " << n;
}

TEST(Ik, Ur5eRoundTrips) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  round_trips(dp::make_chain(m, "base", "tool0"), 1000, 1);
}

TEST(Ik, VendorUr5eRoundTrips) {
  REQUIRE_FILE(dp_test::vendor_ur5e());
  const dp::RobotModel m = dp::load_urdf(dp_test::vendor_ur5e(), {});
  round_trips(dp::make_chain(m, "base_link", "tool0"), 300, 2);
}

TEST(Ik, NextageRedundantArmWithWaistRoundTrips) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "WAIST", "RARM_JOINT5_Link");
  ASSERT_EQ(c.dof(), 7);
  round_trips(c, 500, 3);
}

TEST(Ik, NextageArmWithoutWaistRoundTrips) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  round_trips(dp::make_chain(m, "CHEST_JOINT0_Link", "LARM_JOINT5_Link"), 300, 4);
}

// From a seed near a solution the solver returns that solution, not another branch.
TEST(Ik, SeedNearASolutionReturnsIt) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "base", "tool0");
  std::mt19937_64 rng(9);
  for (int k = 0; k < 200; ++k) {
    dp::JointVector q = random_q(c, rng);
    const dp::Isometry target = dp::forward_kinematics(c, q.data()).isometry();
    dp::JointVector seed = q;
    for (int i = 0; i < c.dof(); ++i)
      seed[i] += std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
    for (int i = 0; i < c.dof(); ++i)
      seed[i] = std::clamp(seed[i], c.variables[i].limits.lower, c.variables[i].limits.upper);
    const dp::IkResult r = dp::solve_ik(c, target, seed.data(), c.dof(), {});
    ASSERT_TRUE(r.success);
    EXPECT_EQ(r.attempts, 1);
    // The same branch: near-singular wrists make the joint error larger than the pose error.
    EXPECT_LE((r.solutions[0].q - q).norm(), 0.05) << k;
  }
}

// Several solutions come back nearest to the seed first, all distinct and all correct;
// the UR5e has up to 8 IK branches, doubled by its +-2 pi joint ranges.
TEST(Ik, DistinctSolutionsSortedByDistanceToSeed) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "base", "tool0");
  const double q[6] = {0.4, -1.2, 1.5, -0.9, 1.1, 0.3};
  const dp::Isometry target = dp::forward_kinematics(c, q).isometry();
  dp::IkOptions o;
  o.max_solutions = 8;
  o.max_attempts = 2000;
  const double seed[6] = {0, -1, 1, -1, 1, 0};
  const dp::IkResult r = dp::solve_ik(c, target, seed, 6, o);
  ASSERT_TRUE(r.success);
  ASSERT_EQ(r.solutions.size(), 8u);
  for (size_t i = 0; i < r.solutions.size(); ++i) {
    expect_reaches(c, r.solutions[i].q, target, o);
    EXPECT_NEAR(r.solutions[i].distance_to_seed,
                (r.solutions[i].q - Eigen::Map<const dp::JointVector>(seed, 6)).norm(), 1e-12);
    if (i) {
      EXPECT_GE(r.solutions[i].distance_to_seed, r.solutions[i - 1].distance_to_seed);
    }
    for (size_t j = 0; j < i; ++j)
      EXPECT_GT((r.solutions[i].q - r.solutions[j].q).norm(), o.distinct_distance);
  }
  // The seed is near q: the first solution is q itself.
  EXPECT_LE((r.solutions[0].q - Eigen::Map<const dp::JointVector>(q, 6)).norm(), 1e-4);
}

// Narrow limits: solutions stay inside them, and a target whose every solution lies
// outside them fails (with a closest attempt that is inside them).
TEST(Ik, RespectsJointLimits) {
  dp::RobotModel m = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  for (dp::UrdfJoint &j : m.joints) {
    if (!j.moves()) continue;
    j.limits.lower = -pi / 2;
    j.limits.upper = pi / 2;
  }
  m.joints[m.find_joint("elbow_joint")].limits.lower = 0.2;  // one elbow branch only
  const dp::Chain c = dp::make_chain(m, "base", "tool0");
  round_trips(c, 300, 12);
  // Both shoulder branches of this target have the base joint outside [-0.5, 0.5]
  // (at 1.8 rad and about 1.8 - pi + 2 asin(d4 / r) = -0.9 rad).
  for (dp::UrdfJoint &j : m.joints) {
    if (!j.moves()) continue;
    j.limits.lower = -0.5;
    j.limits.upper = 0.5;
  }
  const dp::Chain box = dp::make_chain(m, "base", "tool0");
  const dp::RobotModel full = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  const double behind[6] = {1.8, -1.0, 0.5, 0.0, 0.3, 0.0};
  const dp::Isometry target =
      dp::forward_kinematics(dp::make_chain(full, "base", "tool0"), behind).isometry();
  const double seed[6] = {0, 0, 0, 0, 0, 0};
  dp::IkOptions o;
  o.max_attempts = 100;
  const dp::IkResult r = dp::solve_ik(box, target, seed, 6, o);
  EXPECT_FALSE(r.success);
  expect_within_limits(box, r.closest.q);
  EXPECT_GT(r.closest.position_error, 0.05);
}

TEST(Ik, UnreachableTargetFailsWithItsResidual) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("ur5e_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "base", "tool0");
  dp::Isometry target = dp::Isometry::Identity();
  target.translation() = Eigen::Vector3d(2.0, 0.0, 0.3);  // reach is about 1 m
  const double seed[6] = {0, -1, 1, -1, 1, 0};
  dp::IkOptions o;
  o.max_attempts = 20;
  const dp::IkResult r = dp::solve_ik(c, target, seed, 6, o);
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.solutions.empty());
  EXPECT_EQ(r.attempts, 20);
  // The best the arm can do is stretch towards the target: about 1 m short.
  EXPECT_GT(r.closest.position_error, 0.8);
  EXPECT_LT(r.closest.position_error, 1.2);
  expect_within_limits(c, r.closest.q);
}

TEST(Ik, SameSeedSameResult) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "WAIST", "LARM_JOINT5_Link");
  std::mt19937_64 rng(21);
  const dp::Isometry target = dp::forward_kinematics(c, random_q(c, rng).data()).isometry();
  const dp::JointVector seed = random_q(c, rng);
  dp::IkOptions o;
  o.random_seed = 77;
  o.max_solutions = 3;
  const dp::IkResult a = dp::solve_ik(c, target, seed.data(), 7, o);
  const dp::IkResult b = dp::solve_ik(c, target, seed.data(), 7, o);
  ASSERT_EQ(a.solutions.size(), b.solutions.size());
  for (size_t i = 0; i < a.solutions.size(); ++i) EXPECT_EQ(a.solutions[i].q, b.solutions[i].q);
  EXPECT_EQ(a.iterations, b.iterations);
}

TEST(Ik, BadInputs) {
  const dp::RobotModel m = dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {});
  const dp::Chain c = dp::make_chain(m, "WAIST", "RARM_JOINT5_Link");
  const double seed[7] = {0, 0, -0.5, -1, 0, 0, 0};
  const dp::Isometry target = dp::forward_kinematics(c, seed).isometry();
  expect_error([&] { dp::solve_ik(c, target, seed, 6, {}); }, DP_ERR_INVALID_ARGUMENT,
               "seed has 6 values");
  double outside[7] = {0, 0, -0.5, 1, 0, 0, 0};
  expect_error([&] { dp::solve_ik(c, target, outside, 7, {}); }, DP_ERR_OUT_OF_RANGE,
               "seed[3] (RARM_JOINT2)");
  dp::IkOptions o;
  o.position_tolerance = 0;
  expect_error([&] { dp::solve_ik(c, target, seed, 7, o); }, DP_ERR_OUT_OF_RANGE,
               "position_tolerance");
  o = {};
  o.max_attempts = 0;
  expect_error([&] { dp::solve_ik(c, target, seed, 7, o); }, DP_ERR_OUT_OF_RANGE, "max_attempts");
  dp::Isometry nan_target = target;
  nan_target.translation().x() = std::nan("");
  expect_error([&] { dp::solve_ik(c, nan_target, seed, 7, {}); }, DP_ERR_NOT_FINITE, "target");
  const dp::Chain none = dp::make_chain(m, "WAIST", "WAIST");
  expect_error([&] { dp::solve_ik(none, target, nullptr, 0, {}); }, DP_ERR_INVALID_ARGUMENT,
               "no moving joint");
}

}  // namespace
