// C entry points for robot collision checking and for planning the robot's motion along
// an object path (robot/robot_plan.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/def_sizes.hpp"
#include "capi/handles_geometry.hpp"
#include "capi/handles_robot.hpp"
#include "capi/trajectory_info.hpp"
#include "core/stop.hpp"
#include "robot/robot_plan.hpp"

using dp::Error;
using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

// The first published size; later fields keep their defaults for older callers.

const dp::Chain &chain_of(const dp_robot *robot) {
  require_ptr(robot, "robot");
  dp::require(robot->has_chain, DP_ERR_INVALID_STATE,
              "the robot was loaded without a chain: set def->tip_link (and base_link)");
  return robot->chain;
}

const dp::Scene *committed_scene(const dp_scene *scene, bool required) {
  if (!scene) {
    dp::require(!required, DP_ERR_NULL_POINTER, "scene is NULL");
    return nullptr;
  }
  require_ptr(scene, "scene");
  dp::require(scene->scene->committed(), DP_ERR_INVALID_STATE,
              "the scene is not committed: call dp_scene_commit first");
  return scene->scene.get();
}

int32_t pair_code(dp::PairReason r) {
  switch (r) {
    case dp::PairReason::srdf:
      return DP_PAIR_SRDF;
    case dp::PairReason::adjacent:
      return DP_PAIR_ADJACENT;
    case dp::PairReason::never:
      return DP_PAIR_NEVER;
    case dp::PairReason::always:
      return DP_PAIR_ALWAYS;
  }
  return DP_PAIR_ADJACENT;
}

int32_t outcome_code(dp::RobotPlanOutcome o) {
  switch (o) {
    case dp::RobotPlanOutcome::solved:
      return DP_ROBOT_PLAN_SOLVED;
    case dp::RobotPlanOutcome::no_ik:
      return DP_ROBOT_PLAN_NO_IK;
    case dp::RobotPlanOutcome::planning_failed:
      return DP_ROBOT_PLAN_PLANNING_FAILED;
    case dp::RobotPlanOutcome::timeout:
      return DP_ROBOT_PLAN_TIMEOUT;
    case dp::RobotPlanOutcome::cancelled:
      return DP_ROBOT_PLAN_CANCELLED;
    case dp::RobotPlanOutcome::in_collision:
      return DP_ROBOT_PLAN_IN_COLLISION;
  }
  return DP_ROBOT_PLAN_PLANNING_FAILED;
}

// n values per joint from a caller's array, or the fallback per joint.
std::vector<double> per_joint(const double *v, size_t dof, const char *name) {
  std::vector<double> out(v, v + dof);
  dp::require_finite(out.data(), out.size(), name);
  return out;
}

}  // namespace

extern "C" {

dp_status dp_robot_check(const dp_robot *robot, const dp_scene *scene, const double world_T_base[7],
                         const double *q, size_t n, dp_robot_contact *out) {
  return guard(__func__, [&] {
    const dp::Chain &c = chain_of(robot);
    require_ptr(out, "out");
    const dp::Scene *s = committed_scene(scene, false);
    const dp::Isometry base =
        world_T_base ? dp::pose_from7(world_T_base, "world_T_base") : dp::Isometry::Identity();
    dp::check_joint_vector(c, q, n, true, "q");
    const dp::RobotCollision &rc = robot->collision_model();
    const int frame = rc.model().find_link(c.base);
    std::vector<dp::Isometry> links;
    rc.poses().in_world(rc.poses().joint_values(c, q), frame, base, links);
    std::unique_ptr<dp::ObstacleSet> obstacles;
    if (s) obstacles = std::make_unique<dp::ObstacleSet>(*s);
    const dp::RobotContact contact = rc.check(links, obstacles.get(), true);
    out->colliding = contact.link >= 0 ? 1 : 0;
    out->link = contact.link;
    out->other_link = contact.other_link;
    out->obstacle = contact.obstacle;
  });
}

dp_status dp_robot_collision_pairs(const dp_robot *robot, int32_t which, int32_t *pairs,
                                   int32_t *reasons, size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(robot, "robot");
    dp::require(which == 0 || which == 1, DP_ERR_OUT_OF_RANGE,
                "which must be 0 (checked) or 1 (disabled)");
    const dp::RobotCollision &rc = robot->collision_model();
    const std::vector<dp::LinkPair> &v = which == 0 ? rc.checked_pairs() : rc.disabled_pairs();
    if (!dp::capi::buffer_ready(pairs, capacity, v.size(), count, "pairs")) return;
    for (size_t i = 0; i < v.size(); ++i) {
      pairs[2 * i] = v[i].a;
      pairs[2 * i + 1] = v[i].b;
      if (reasons) reasons[i] = which == 1 ? pair_code(v[i].reason) : -1;
    }
  });
}

void dp_robot_plan_def_init(dp_robot_plan_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->world_T_base[3] = 1.0;
  def->object_T_tool[3] = 1.0;
  def->default_max_acceleration = dp::kDefaultMaxAcceleration;
  const dp::RobotPlanOptions o;
  def->max_translation_step = o.max_translation_step;
  def->max_rotation_step = o.max_rotation_step;
  def->max_joint_step = o.max_joint_step;
  def->check_resolution = o.check_resolution;
  def->path_tolerance = dp::kRobotPathTolerance;
  def->rate_hz = o.timing.rate_hz;
  def->time_limit_s = o.time_limit;
  def->self_collision = o.self_collision ? 1 : 0;
  def->check_held_object = o.held_object ? 1 : 0;
  def->velocity_scaling = 1.0;  // scaling factors are the identity, not a tuning choice
  def->acceleration_scaling = 1.0;
}

dp_status dp_plan_robot(const dp_robot *robot, const dp_scene *scene, const double *object_poses7,
                        size_t n, const dp_robot_plan_def *def, dp_trajectory **out) {
  if (out) *out = nullptr;
  return guard(__func__, [&] {
    const dp::SteadyClock::time_point started = dp::SteadyClock::now();
    require_ptr(out, "out");
    const dp::Chain &c = chain_of(robot);
    const dp::Scene &s = *committed_scene(scene, true);
    dp::require(
        n >= 1, DP_ERR_TOO_FEW_POSES,
        "the object path is empty (n = 0): give at least one pose world_T_object (a path that "
        "dp_plan_object did not solve has none)");
    require_ptr(object_poses7, "object_poses7");
    const dp_robot_plan_def d =
        dp::capi::read_def(def, dp_robot_plan_def_init, dp::capi::robot_plan_def_v1_size, "def");
    // The clock of the whole call: checking the poses and building the robot's collision
    // model (on first use) spend the limit too.
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user, started);

    const size_t dof = c.variables.size();
    dp::RobotPlanOptions o;
    o.world_T_base = dp::pose_from7(d.world_T_base, "def->world_T_base");
    o.object_T_tool = dp::pose_from7(d.object_T_tool, "def->object_T_tool");
    if (d.seed) o.seed = per_joint(d.seed, dof, "def->seed");
    dp::TrajectoryInfo info;
    dp::capi::fill_chain_info(*robot, info);
    info.placed = true;
    dp::pose_to7(o.world_T_base, info.world_T_base.data());
    dp::pose_to7(o.object_T_tool, info.object_T_tool.data());
    dp::require(std::isfinite(d.default_max_acceleration) && d.default_max_acceleration > 0,
                DP_ERR_OUT_OF_RANGE, "def->default_max_acceleration must be finite and > 0");
    dp::capi::resolve_limits(*robot, d.max_velocity, d.max_acceleration,
                             &d.default_max_acceleration, info);
    dp::capi::apply_scaling(d.velocity_scaling, d.acceleration_scaling, info, o.timing);
    info.rate_hz = d.rate_hz;
    o.timing.path_tolerance = d.path_tolerance;
    o.timing.rate_hz = d.rate_hz;
    // The timing checks its own fields; check them here too so that a bad def fails
    // before any planning.
    dp::require(std::isfinite(d.path_tolerance) && d.path_tolerance >= 0, DP_ERR_OUT_OF_RANGE,
                "def->path_tolerance must be finite and >= 0");
    dp::require(std::isfinite(d.rate_hz) && d.rate_hz > 0 && d.rate_hz <= 1e6, DP_ERR_OUT_OF_RANGE,
                "def->rate_hz must be in (0, 1e6]");
    for (size_t i = 0; i < dof; ++i)
      dp::require(o.timing.max_velocity[i] > 0 && o.timing.max_acceleration[i] > 0,
                  DP_ERR_OUT_OF_RANGE,
                  "the velocity and acceleration limits of joint '" + c.variables[i].name +
                      "' must be > 0");
    o.max_translation_step = d.max_translation_step;
    o.max_rotation_step = d.max_rotation_step;
    o.max_joint_step = d.max_joint_step;
    o.check_resolution = d.check_resolution;
    o.time_limit = d.time_limit_s;
    o.started = started;
    dp::require(d.self_collision == 0 || d.self_collision == 1, DP_ERR_OUT_OF_RANGE,
                "def->self_collision must be 0 or 1");
    dp::require(d.check_held_object == 0 || d.check_held_object == 1, DP_ERR_OUT_OF_RANGE,
                "def->check_held_object must be 0 or 1");
    o.self_collision = d.self_collision == 1;
    o.held_object = d.check_held_object == 1;
    o.random_seed = d.random_seed;
    o.ik.random_seed = d.random_seed;
    if (d.should_stop) {
      const dp_should_stop_fn fn = d.should_stop;
      void *user = d.user;
      o.should_stop = [fn, user] { return fn(user) != 0; };
    }

    auto t = std::make_unique<dp_trajectory>();
    t->info = std::move(info);
    for (const dp::ChainVariable &v : c.variables) t->joint_names.push_back(v.name);
    dp::RobotPlanResult r;
    try {
      std::vector<dp::Isometry> poses;
      poses.reserve(n);
      for (size_t i = 0; i < n; ++i) {
        dp::stop_every(&limits, i, "checking the object poses");
        poses.push_back(
            dp::pose_from7(object_poses7 + 7 * i, "object_poses7[" + std::to_string(i) + "]"));
      }
      const dp::RobotCollision &rc = robot->collision_model(&limits);
      r = dp::plan_robot_along_path(c, rc, s, poses, o);
    } catch (const Error &e) {
      // A stop before the planner (while checking the poses or building the collision
      // model) is an outcome like one during it.
      if (e.status() != DP_ERR_TIMEOUT && e.status() != DP_ERR_CANCELLED) throw;
      r.outcome = e.status() == DP_ERR_CANCELLED ? dp::RobotPlanOutcome::cancelled
                                                 : dp::RobotPlanOutcome::timeout;
      r.message = e.what();
      r.seconds = std::chrono::duration<double>(dp::SteadyClock::now() - started).count();
    }
    t->trajectory = std::move(r.trajectory);
    if (t->trajectory.dof == 0) t->trajectory.dof = static_cast<int>(dof);
    t->message = r.message;
    dp_robot_plan_report &rep = t->report;
    rep.outcome = outcome_code(r.outcome);
    rep.samples = r.samples;
    rep.followed = r.followed;
    rep.breaks = r.breaks;
    rep.ik_failures = r.ik_failures;
    rep.blend_tolerance = r.blend_tolerance;
    rep.time_scaling = t->trajectory.time_scaling;
    rep.seconds = r.seconds;
    *out = dp::capi::hand_out(std::move(t));
  });
}

dp_status dp_trajectory_plan_report(const dp_trajectory *trajectory, dp_robot_plan_report *out) {
  return guard(__func__, [&] {
    require_ptr(trajectory, "trajectory");
    require_ptr(out, "out");
    *out = trajectory->report;
  });
}

const char *dp_trajectory_message(const dp_trajectory *trajectory) {
  return dp::capi::live(trajectory, __func__) ? trajectory->message.c_str() : nullptr;
}

const char *dp_robot_plan_outcome_name(int32_t outcome) {
  // The core's names, found through the one mapping of outcomes to codes.
  using O = dp::RobotPlanOutcome;
  for (O o : {O::solved, O::no_ik, O::planning_failed, O::timeout, O::cancelled, O::in_collision})
    if (outcome_code(o) == outcome) return dp::robot_plan_outcome_name(o);
  return nullptr;
}

}  // extern "C"
