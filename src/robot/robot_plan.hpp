// The robot stage: joint motion of a robot that holds the object along the object's
// path, with a fixed grasp.
//
// 1. The object path is densified (robot/path_ik.hpp) and every pose gives a tool pose
//    base_T_tool = base_T_world * world_T_object * object_T_tool.
// 2. IK at each sample, warm-started from the previous solution (the first from the
//    seed, the collision-free solution nearest to it). A sample is followed when IK
//    converges, the configuration is collision-free, no joint moves more than
//    max_joint_step, and the straight joint segment from the previous sample is
//    collision-free: the robot at check_resolution, the held object continuously
//    (certified by its clearance, at least min_clearance) and within max_deviation of
//    the object path. Otherwise a path pose is inserted there (refinement), or, where
//    the object path itself is too close to an obstacle, the nearest pose with
//    detour_clearance (a detour); docs/method.md, robot stage.
// 3. Otherwise the samples from there on are solved from several restarts until one has
//    a collision-free solution, and DD-RRT-Connect plans a joint path to it (the held
//    object leaves the path there; it is carried by the robot and checked as such).
// 4. The joint path is timed (robot/time_parameterization.hpp, under the same deadline
//    and should_stop) and every delivered sample is checked again: against the limits, and for
//    collisions; the blended path between the samples too, as in step 2. If a blend cuts a corner
//    into an obstacle, timing is redone with a smaller blend tolerance.
//
// Collision: every link against the scene's obstacles, the checked self-collision pairs
// (robot/robot_collision.hpp), and the held object (the scene's object, at the pose the
// robot carries it to) against the obstacles. The held object and the robot are not
// checked against each other (the gripper touches it).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "geometry/scene.hpp"
#include "robot/chain.hpp"
#include "robot/ik.hpp"
#include "robot/robot_collision.hpp"
#include "robot/time_parameterization.hpp"

namespace dp {

// Defaults of dp_robot_plan_def that RobotPlanOptions holds only as per-joint values:
// the acceleration of joints no limit file names (URDF has none), and the timing's
// blend tolerance, smaller than dp_timing_def's own 0.01 because the robot follows a
// part through narrow clearances (a blend that collides is reduced anyway).
constexpr double kDefaultMaxAcceleration = 1.0;  // rad/s^2 or m/s^2
constexpr double kRobotPathTolerance = 1e-4;     // rad or m

struct RobotPlanOptions {
  Isometry world_T_base = Isometry::Identity();   // the chain's base link in the scene
  Isometry object_T_tool = Isometry::Identity();  // the grasp
  std::vector<double> seed;             // dof values within limits; empty: the middle of each range
  double max_translation_step = 0.002;  // m, densification of the object path
  double max_rotation_step = 0.02;      // rad
  double max_joint_step = 0.2;          // rad or m: a larger jump is a break
  double check_resolution = 0.01;       // rad or m: joint steps between collision checks
  // The held object is checked continuously, certified by its clearance (see
  // robot_plan.cpp): it must stay at least min_clearance from every obstacle. Between
  // two samples it must stay within max_deviation (|dp| + L theta, L the part's radius:
  // a bound on how far any point of it is off) of the object path's straight edge, else
  // a sample is inserted. Where the object path itself comes closer than min_clearance,
  // a detour pose with detour_clearance is inserted. All in m, > 0.
  double min_clearance = 2e-6;
  double detour_clearance = 1e-5;
  double max_deviation = 1e-5;
  IkOptions ik;          // per sample (attempts: the warm start + restarts)
  TimingOptions timing;  // limits (dof values each), blend, rate
  bool self_collision = true;
  bool held_object = true;   // check the scene's object against the obstacles
  double time_limit = 10.0;  // s, > 0
  // When the clock started (the C call, which may have spent some of the limit already);
  // the epoch (default): at the entry of plan_robot_along_path.
  SteadyClock::time_point started{};
  std::function<bool()> should_stop;  // may be empty
  uint64_t random_seed = 0;
};

enum class RobotPlanOutcome { solved, no_ik, planning_failed, timeout, cancelled, in_collision };
const char *robot_plan_outcome_name(RobotPlanOutcome outcome);

struct RobotPlanResult {
  RobotPlanOutcome outcome = RobotPlanOutcome::planning_failed;
  std::string message;            // what happened, for a user
  Trajectory trajectory;          // timed, when solved; empty otherwise
  std::vector<double> waypoints;  // joint path before timing (count * dof)
  size_t samples = 0;             // tool poses after densification
  size_t followed = 0;            // samples reached by following the path
  size_t breaks = 0;              // gaps bridged (or not) by joint-space planning
  size_t ik_failures = 0;         // samples without a collision-free IK solution
  size_t refinements = 0;         // samples inserted on the object path to follow it closely
  size_t detours = 0;             // poses inserted off the path where it touches an obstacle
  double largest_detour = 0.0;    // m, |dp| + L theta of the farthest detour pose
  double blend_tolerance = 0.0;   // path_tolerance finally used by the timing
  double seconds = 0.0;           // wall time
};

// world_T_object: the object path (>= 1 pose). Throws INVALID_ARGUMENT (empty path,
// wrong seed size), OUT_OF_RANGE (options, seed outside limits), NOT_FINITE, and as
// time_parameterize for the limits. Outcomes other than solved are not exceptions: the
// deadline or should_stop ending any phase (densification, IK, planning, timing, the
// final checks) is the outcome timeout or cancelled, its message naming the phase.
RobotPlanResult plan_robot_along_path(const Chain &chain, const RobotCollision &collision,
                                      const Scene &scene,
                                      const std::vector<Isometry> &world_T_object,
                                      const RobotPlanOptions &options);

}  // namespace dp
