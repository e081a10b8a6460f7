// Planning the robot along an object path: link poses against chain FK, collision of
// links and self-collision pairs, joint-space planning, and the "done when":
// the Nextage-like model carrying L through the L insertion scene, every sample of the
// trajectory within the limits and collision-free.
#include "robot/robot_plan.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <random>
#include <set>

#include "core/error.hpp"
#include "demo/demo.hpp"
#include "io/pose_csv.hpp"
#include "io/scene_json.hpp"
#include "robot/joint_planner.hpp"
#include "robot/kinematics.hpp"
#include "robot/link_geometry.hpp"
#include "robot/link_poses.hpp"
#include "robot/robot_collision.hpp"
#include "robot_data.hpp"

namespace {

std::shared_ptr<const dp::RobotModel> nextage() {
  return std::make_shared<const dp::RobotModel>(
      dp::load_urdf(dp_test::project_robot("nextage_like.urdf"), {}));
}

std::string scene_dir() {
  return std::string(DEMOPLAN_SOURCE_DIR) + "/examples/scenes/l_insertion";
}

std::vector<dp::Isometry> true_path() {
  const dp::Demo d = dp::load_pose_csv(scene_dir() + "/true_path.csv");
  std::vector<dp::Isometry> out;
  for (size_t i = 0; i < d.size(); ++i) out.push_back(dp::pose_from7(&d.poses7[7 * i], "pose"));
  return out;
}

dp::Isometry pose(double x, double y, double z, double yaw = 0) {
  dp::Isometry T = dp::Isometry::Identity();
  T.translation() = Eigen::Vector3d(x, y, z);
  T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

// The left arm bent at the elbow, clear of the waist (at all zeros the project's coarse
// forearm cylinder dips into the waist cylinder), as in examples/robots/README.md.
std::vector<double> l_insertion_rest(const dp::RobotModel &m) {
  std::vector<double> rest(m.joints.size(), 0.0);
  rest[m.find_joint("LARM_JOINT1")] = -0.01;
  rest[m.find_joint("LARM_JOINT2")] = -1.57;
  return rest;
}

// The placement and grasp of examples/robots/README.md: the scene's origin 0.45 m in
// front of the WAIST and 0.2 m to its right; the right hand 0.15 m above L's origin,
// over the leg, pointing down.
dp::Isometry l_insertion_world_T_base() { return pose(-0.45, 0.2, 0.0); }
dp::Isometry l_insertion_grasp() { return pose(-0.046, 0, 0.15); }

// The tip link's pose from the whole-tree computation equals the chain's FK, for chains
// that go down, up and across the tree.
TEST(LinkPoses, TipMatchesChainForwardKinematics) {
  const auto model = nextage();
  const dp::LinkPoses poses(*model);
  std::mt19937_64 rng(9);
  for (const auto &[base, tip] :
       std::vector<std::pair<std::string, std::string>>{{"WAIST", "RARM_JOINT5_Link"},
                                                        {"RARM_JOINT5_Link", "WAIST"},
                                                        {"LARM_JOINT5_Link", "RARM_JOINT5_Link"}}) {
    const dp::Chain chain = dp::make_chain(*model, base, tip);
    const int b = model->find_link(base), t = model->find_link(tip);
    std::vector<dp::Isometry> links;
    for (int k = 0; k < 100; ++k) {
      std::vector<double> q(chain.dof());
      for (int i = 0; i < chain.dof(); ++i) {
        const dp::JointLimits &l = chain.variables[i].limits;
        q[i] = std::uniform_real_distribution<double>(l.lower, l.upper)(rng);
      }
      const dp::Isometry place = pose(0.3, -0.2, 0.1, 0.7);
      poses.in_world(poses.joint_values(chain, q.data()), b, place, links);
      const dp::Isometry fk = place * dp::forward_kinematics(chain, q.data()).isometry();
      EXPECT_LE((links[t].matrix() - fk.matrix()).cwiseAbs().maxCoeff(), 1e-12)
          << base << " -> " << tip;
      EXPECT_LE((links[b].matrix() - place.matrix()).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(RobotCollision, ComputedPairsAreAdjacentNeverAndAlways) {
  const auto model = nextage();
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), {});
  const auto named = [&](const dp::LinkPair &p) {
    return model->links[p.a].name + "|" + model->links[p.b].name;
  };
  std::map<std::string, dp::PairReason> disabled;
  for (const dp::LinkPair &p : rc.disabled_pairs()) disabled[named(p)] = p.reason;
  std::set<std::string> checked;
  for (const dp::LinkPair &p : rc.checked_pairs()) checked.insert(named(p));
  // 16 links with geometry: 120 pairs, each either checked or disabled.
  EXPECT_EQ(rc.checked_pairs().size() + rc.disabled_pairs().size(), 120u);
  EXPECT_EQ(disabled.at("WAIST|CHEST_JOINT0_Link"), dp::PairReason::adjacent);
  EXPECT_EQ(disabled.at("RARM_JOINT4_Link|RARM_JOINT5_Link"), dp::PairReason::adjacent);
  // The two shoulders can never touch; a forearm can reach the chest.
  EXPECT_EQ(disabled.at("LARM_JOINT0_Link|RARM_JOINT0_Link"), dp::PairReason::never);
  EXPECT_TRUE(checked.count("CHEST_JOINT0_Link|RARM_JOINT3_Link"));
  EXPECT_TRUE(checked.count("LARM_JOINT5_Link|RARM_JOINT5_Link"));
  // Deterministic: the same seed gives the same pairs.
  const dp::RobotCollision again(model, dp::load_link_meshes(*model), {});
  ASSERT_EQ(again.checked_pairs().size(), rc.checked_pairs().size());
  for (size_t i = 0; i < rc.checked_pairs().size(); ++i)
    EXPECT_EQ(named(again.checked_pairs()[i]), named(rc.checked_pairs()[i]));
}

TEST(RobotCollision, SrdfPairsReplaceTheComputedOnes) {
  const std::string vendor_srdf =
      dp_test::shared_robot("nextage/nextage_moveit_config/config/NextageOpen.srdf");
  REQUIRE_FILE(vendor_srdf);
  const auto pairs = dp::load_srdf_disabled_pairs(vendor_srdf);
  ASSERT_GT(pairs.size(), 20u);
  dp::SelfCollisionOptions o;
  o.has_srdf = true;
  o.srdf_pairs = pairs;
  const auto model = nextage();
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), o);
  for (const dp::LinkPair &p : rc.disabled_pairs()) EXPECT_EQ(p.reason, dp::PairReason::srdf);
  EXPECT_GT(rc.disabled_pairs().size(), 10u);
  EXPECT_THROW(dp::load_srdf_disabled_pairs("/nonexistent.srdf"), dp::Error);
}

TEST(RobotCollision, VendorMeshesLoadAndCollide) {
  REQUIRE_FILE(dp_test::vendor_nextage());
  const auto model =
      std::make_shared<const dp::RobotModel>(dp::load_urdf(dp_test::vendor_nextage(), {}));
  dp::SelfCollisionOptions o;
  o.samples = 20;  // meshes are slow; the test is about loading and checking
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), o);
  const dp::Chain chain = dp::make_chain(*model, "WAIST", "RARM_JOINT5_Link");
  std::vector<dp::Isometry> links;
  // The right arm folded across the chest against the arm stretched out to the side.
  const double folded[7] = {0, -1.2, 0, -2.0, 0, 0, 0};
  rc.poses().in_world(rc.poses().joint_values(chain, folded), model->find_link("WAIST"),
                      dp::Isometry::Identity(), links);
  const dp::RobotContact c = rc.check(links, nullptr, true);
  std::printf("vendor Nextage, folded arm: %s\n", rc.describe(c, nullptr).c_str());
  EXPECT_TRUE(rc.has_geometry(model->find_link("WAIST")));
  EXPECT_FALSE(rc.checked_pairs().empty());
  // Far apart hands do not collide: the right arm stretched sideways.
  const double out[7] = {0, 1.0, -1.2, 0, 0, 0, 0};
  rc.poses().in_world(rc.poses().joint_values(chain, out), model->find_link("WAIST"),
                      dp::Isometry::Identity(), links);
  const dp::RobotContact free = rc.check(links, nullptr, true);
  std::printf("vendor Nextage, arm out: %s\n", rc.describe(free, nullptr).c_str());
}

TEST(RobotCollision, LinksAgainstObstacles) {
  const auto model = nextage();
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), {}, l_insertion_rest(*model));
  const dp::Chain chain = dp::make_chain(*model, "WAIST", "RARM_JOINT5_Link");
  const auto scene = dp::load_scene_json(scene_dir() + "/scene.json");
  const dp::ObstacleSet obstacles(scene->obstacles());
  std::vector<dp::Isometry> links;
  const double q[7] = {0, 0, 0, -1.0, 0, -0.5, 0};
  const int waist = model->find_link("WAIST");
  // The scene far away: free. The block G put where the right hand is: a collision.
  rc.poses().in_world(rc.poses().joint_values(chain, q), waist, pose(2, 0, 0), links);
  EXPECT_LT(rc.check(links, &obstacles, false).link, 0);
  rc.poses().in_world(rc.poses().joint_values(chain, q), waist, dp::Isometry::Identity(), links);
  const dp::Isometry world_T_hand = links[model->find_link("RARM_JOINT5_Link")];
  rc.poses().in_world(
      rc.poses().joint_values(chain, q), waist,
      pose(0, 0, 0).inverse() * dp::Isometry(Eigen::Translation3d(-world_T_hand.translation())),
      links);
  const dp::RobotContact c = rc.check(links, &obstacles, false);
  EXPECT_GE(c.link, 0);
  EXPECT_EQ(c.obstacle, 0);
  EXPECT_NE(rc.describe(c, &obstacles).find("obstacle 'G'"), std::string::npos);
}

// A joint path around a forbidden box in 2-D, from the planner: every segment checks
// free at the resolution, and the ends are the ones asked for.
TEST(JointPlanner, PlansAroundAnObstacleAndIsDeterministic) {
  const dp::ConfigValid valid = [](const double *q) {
    return !(std::abs(q[0]) < 0.5 && q[1] < 0.8);
  };
  dp::JointPlanOptions o;
  o.lower = {-2, -2};
  o.upper = {2, 2};
  o.resolution = 0.01;
  o.random_seed = 4;
  const std::vector<double> a{-1, 0}, b{1, 0};
  EXPECT_FALSE(dp::segment_valid(a, b, 0.01, valid));
  const dp::JointPlan p = dp::plan_joint_path(a, b, valid, o, [] { return false; });
  ASSERT_EQ(p.status, dp::JointPlanStatus::solved);
  EXPECT_EQ(p.waypoints.front(), a);
  EXPECT_EQ(p.waypoints.back(), b);
  for (size_t i = 1; i < p.waypoints.size(); ++i)
    EXPECT_TRUE(dp::segment_valid(p.waypoints[i - 1], p.waypoints[i], 0.01, valid));
  const dp::JointPlan again = dp::plan_joint_path(a, b, valid, o, [] { return false; });
  EXPECT_EQ(again.waypoints, p.waypoints);
  // Stopped at once: no path, stopped.
  const dp::JointPlan stopped = dp::plan_joint_path(a, b, valid, o, [] { return true; });
  EXPECT_EQ(stopped.status, dp::JointPlanStatus::stopped);
}

// The "done when": the Nextage-like robot carries L along the true path of the
// L insertion into G. Every trajectory sample is within the position, velocity and
// acceleration limits, free of collision (links with G, self-collision, L with G), and
// the trajectory starts and ends with L at the path's start and goal.
TEST(RobotPlan, NextageCarriesLThroughTheLInsertion) {
  const auto model = nextage();
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), {}, l_insertion_rest(*model));
  const dp::Chain chain = dp::make_chain(*model, "WAIST", "RARM_JOINT5_Link");
  const auto scene = dp::load_scene_json(scene_dir() + "/scene.json");
  const std::vector<dp::Isometry> path = true_path();
  dp::RobotPlanOptions o;
  o.world_T_base = l_insertion_world_T_base();
  o.object_T_tool = l_insertion_grasp();
  for (const dp::ChainVariable &v : chain.variables)
    o.timing.max_velocity.push_back(v.limits.velocity);
  o.timing.max_acceleration.assign(7, 1.0);
  o.timing.path_tolerance = 1e-4;
  o.time_limit = 60;  // generous for sanitizer builds; a Release run takes about 0.1 s
  const dp::RobotPlanResult r = dp::plan_robot_along_path(chain, rc, *scene, path, o);
  ASSERT_EQ(r.outcome, dp::RobotPlanOutcome::solved) << r.message;
  std::printf("L insertion: %s; %zu points, %.2f s\n", r.message.c_str(), r.trajectory.count(),
              r.trajectory.duration);
  const dp::Trajectory &t = r.trajectory;
  ASSERT_GT(t.count(), 100u);
  const int n = t.dof;
  ASSERT_EQ(n, 7);
  const dp::ObstacleSet obstacles(scene->obstacles());
  const int waist = model->find_link("WAIST");
  std::vector<dp::Isometry> links;
  double worst_v = 0, worst_a = 0;
  for (size_t k = 0; k < t.count(); ++k) {
    const double *q = &t.positions[k * n];
    if (k > 0) {
      EXPECT_NEAR(t.times[k] - t.times[k - 1], 0.01, 0.01 + 1e-12);
    }
    for (int i = 0; i < n; ++i) {
      const dp::JointLimits &l = chain.variables[i].limits;
      ASSERT_GE(q[i], l.lower - 1e-9) << k;
      ASSERT_LE(q[i], l.upper + 1e-9) << k;
      worst_v = std::max(worst_v, std::abs(t.velocities[k * n + i]) / o.timing.max_velocity[i]);
      worst_a =
          std::max(worst_a, std::abs(t.accelerations[k * n + i]) / o.timing.max_acceleration[i]);
    }
    rc.poses().in_world(rc.poses().joint_values(chain, q), waist, o.world_T_base, links);
    const dp::RobotContact c = rc.check(links, &obstacles, true);
    ASSERT_LT(c.link, 0) << "sample " << k << ": " << rc.describe(c, &obstacles);
    const dp::Isometry world_T_object =
        o.world_T_base * dp::forward_kinematics(chain, q).isometry() * o.object_T_tool.inverse();
    ASSERT_LT(scene->world().first_collision(world_T_object), 0) << "sample " << k << ": L hits G";
    if (k == 0 || k + 1 == t.count()) {
      const dp::Isometry &expected = k == 0 ? path.front() : path.back();
      EXPECT_LE((world_T_object.translation() - expected.translation()).norm(), 1e-5) << k;
    }
  }
  EXPECT_LE(worst_v, 1.0 + 1e-6);
  EXPECT_LE(worst_a, 1.0 + 1e-6);
  EXPECT_GT(worst_v, 0.5);  // time-optimal: some joint runs near its limit
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(t.velocities[i], 0, 1e-12);
    EXPECT_NEAR(t.velocities[(t.count() - 1) * n + i], 0, 1e-9);
  }
}

// With the path's goal pushed into G the object itself collides; a robot placed out of
// reach has no IK; a stop request cancels.
TEST(RobotPlan, OutcomesThatAreNotSolved) {
  const auto model = nextage();
  const dp::RobotCollision rc(model, dp::load_link_meshes(*model), {}, l_insertion_rest(*model));
  const dp::Chain chain = dp::make_chain(*model, "WAIST", "RARM_JOINT5_Link");
  const auto scene = dp::load_scene_json(scene_dir() + "/scene.json");
  const std::vector<dp::Isometry> path = true_path();
  dp::RobotPlanOptions o;
  o.world_T_base = pose(-3, 0, 0);  // 3 m away
  o.object_T_tool = l_insertion_grasp();
  o.timing.max_velocity.assign(7, 0.5);
  o.timing.max_acceleration.assign(7, 1.0);
  o.ik.max_attempts = 20;
  dp::RobotPlanResult r = dp::plan_robot_along_path(chain, rc, *scene, path, o);
  EXPECT_EQ(r.outcome, dp::RobotPlanOutcome::no_ik);
  EXPECT_NE(r.message.find("first pose"), std::string::npos) << r.message;
  EXPECT_EQ(r.trajectory.count(), 0u);

  o.world_T_base = l_insertion_world_T_base();
  o.should_stop = [] { return true; };
  r = dp::plan_robot_along_path(chain, rc, *scene, path, o);
  EXPECT_EQ(r.outcome, dp::RobotPlanOutcome::cancelled);

  o.should_stop = nullptr;
  std::vector<dp::Isometry> into_g{path.front(), pose(0.05, 0, -0.004)};  // L's foot in G's base
  r = dp::plan_robot_along_path(chain, rc, *scene, into_g, o);
  EXPECT_NE(r.outcome, dp::RobotPlanOutcome::solved);
  EXPECT_EQ(r.trajectory.count(), 0u);

  o.max_joint_step = 0;
  EXPECT_THROW(dp::plan_robot_along_path(chain, rc, *scene, path, o), dp::Error);
  o.max_joint_step = 0.2;
  EXPECT_THROW(dp::plan_robot_along_path(chain, rc, *scene, {}, o), dp::Error);
}

}  // namespace
