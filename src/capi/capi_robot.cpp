// C entry points for robots: URDF loading, chain information, FK, IK, and timing of
// joint paths.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <functional>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/handles_robot.hpp"
#include "capi/trajectory_info.hpp"
#include "core/deadline.hpp"
#include "core/stop.hpp"
#include "io/joint_limits_yaml.hpp"
#include "robot/ik.hpp"
#include "robot/kinematics.hpp"

using dp::Error;
using dp::capi::guard;
using dp::capi::require_ptr;

namespace {

// First published sizes; older callers may pass no less (later fields keep their
// defaults).
constexpr size_t robot_def_v1_size = offsetof(dp_robot_def, joint_limits_path);
constexpr size_t ik_def_v1_size = offsetof(dp_ik_def, time_limit_s);
constexpr size_t timing_def_v1_size = offsetof(dp_timing_def, velocity_scaling);

template <class T>
void set_null(T **out) {
  if (out) *out = nullptr;
}

int32_t joint_type_code(dp::JointType t) {
  switch (t) {
    case dp::JointType::fixed:
      return DP_JOINT_FIXED;
    case dp::JointType::revolute:
      return DP_JOINT_REVOLUTE;
    case dp::JointType::continuous:
      return DP_JOINT_CONTINUOUS;
    case dp::JointType::prismatic:
      return DP_JOINT_PRISMATIC;
    case dp::JointType::floating:
      return DP_JOINT_FLOATING;
    case dp::JointType::planar:
      return DP_JOINT_PLANAR;
  }
  return DP_JOINT_FIXED;
}

dp::UrdfOptions urdf_options(const dp_robot_def &d) {
  dp::UrdfOptions o;
  dp::require(d.package_dirs != nullptr || d.package_dir_count == 0, DP_ERR_NULL_POINTER,
              "def->package_dirs is NULL but def->package_dir_count is " +
                  std::to_string(d.package_dir_count));
  for (size_t i = 0; i < d.package_dir_count; ++i) {
    dp::require(d.package_dirs[i] != nullptr, DP_ERR_NULL_POINTER,
                "def->package_dirs[" + std::to_string(i) + "] is NULL");
    o.package_dirs.emplace_back(d.package_dirs[i]);
  }
  dp::require(d.require_meshes == 0 || d.require_meshes == 1, DP_ERR_OUT_OF_RANGE,
              "def->require_meshes must be 0 or 1");
  o.require_meshes = d.require_meshes == 1;
  return o;
}

// Values of every model joint for the joints off the chain: 0 clamped into the limits,
// or the def's.
std::vector<double> rest_values(const dp::RobotModel &m, const dp_robot_def &d) {
  std::vector<double> v(m.joints.size(), 0.0);
  for (size_t j = 0; j < v.size(); ++j)
    if (m.joints[j].limits.has_position)
      v[j] = std::clamp(0.0, m.joints[j].limits.lower, m.joints[j].limits.upper);
  if (d.rest_joint_count == 0) return v;
  dp::require(
      d.rest_joint_names && d.rest_joint_values, DP_ERR_NULL_POINTER,
      "def->rest_joint_names or def->rest_joint_values is NULL but def->rest_joint_count is " +
          std::to_string(d.rest_joint_count));
  dp::require_finite(d.rest_joint_values, d.rest_joint_count, "def->rest_joint_values");
  for (size_t i = 0; i < d.rest_joint_count; ++i) {
    const std::string what = "def->rest_joint_names[" + std::to_string(i) + "]";
    dp::require(d.rest_joint_names[i] != nullptr, DP_ERR_NULL_POINTER, what + " is NULL");
    const int j = m.find_joint(d.rest_joint_names[i]);
    dp::require(
        j >= 0, DP_ERR_UNKNOWN_NAME,
        what + ": '" + d.rest_joint_names[i] + "' is not a joint of robot '" + m.name + "'");
    const dp::JointLimits &l = m.joints[j].limits;
    const double x = d.rest_joint_values[i];
    dp::require(!l.has_position || (x >= l.lower - 1e-9 && x <= l.upper + 1e-9),
                DP_ERR_OUT_OF_RANGE,
                "def->rest_joint_values[" + std::to_string(i) + "] (" + d.rest_joint_names[i] +
                    ") is " + std::to_string(x) + ", outside its limits [" +
                    std::to_string(l.lower) + ", " + std::to_string(l.upper) + "]");
    v[j] = x;
  }
  return v;
}

// def->joint_limits_path onto the model (velocity overrides) and the robot (acceleration
// limits, default scaling factors). Unknown joints are UNKNOWN_NAME naming file and line.
void apply_joint_limits(dp::RobotModel &m, dp_robot &r, const char *path) {
  r.max_acceleration.assign(m.joints.size(), 0.0);
  r.velocity_from_file.assign(m.joints.size(), false);
  if (!path) return;
  const dp::io::JointLimitsFile f = dp::io::read_joint_limits_yaml(path);
  for (const dp::io::JointLimitsEntry &e : f.joints) {
    const int j = m.find_joint(e.joint);
    dp::require(j >= 0, DP_ERR_UNKNOWN_NAME,
                f.source + ":" + std::to_string(e.line) + ": '" + e.joint +
                    "' is not a joint of robot '" + m.name + "'");
    if (e.has_velocity) {
      m.joints[j].limits.velocity = e.max_velocity;
      r.velocity_from_file[j] = true;
    }
    if (e.has_acceleration) r.max_acceleration[j] = e.max_acceleration;
  }
  r.default_velocity_scaling = f.default_velocity_scaling;
  r.default_acceleration_scaling = f.default_acceleration_scaling;
}

// The chain the def asks for: base defaults to the root link; no tip, no chain.
void attach_chain(dp_robot &r, const dp_robot_def &d) {
  const dp::Isometry tool = dp::pose_from7(d.tool_pose, "def->tool_pose");
  if (!d.tip_link) {
    dp::require(d.base_link == nullptr, DP_ERR_INVALID_ARGUMENT,
                "def->base_link is set but def->tip_link is NULL; give both or only tip_link");
    return;
  }
  const std::string base = d.base_link ? d.base_link : r.model->links[r.model->root_link].name;
  r.chain = dp::make_chain(*r.model, base, d.tip_link, tool);
  r.has_chain = true;
}

const dp::Chain &chain_of(const dp_robot *robot) {
  require_ptr(robot, "robot");
  dp::require(robot->has_chain, DP_ERR_INVALID_STATE,
              "the robot was loaded without a chain: set def->tip_link (and base_link)");
  return robot->chain;
}

template <class Load>
dp_status load_robot(const char *function, const dp_robot_def *def, dp_robot **out, Load &&load) {
  set_null(out);
  return guard(function, [&] {
    require_ptr(out, "out");
    const dp_robot_def d = dp::capi::read_def(def, dp_robot_def_init, robot_def_v1_size, "def");
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    dp::require(d.collision_at_load == 0 || d.collision_at_load == 1, DP_ERR_OUT_OF_RANGE,
                "def->collision_at_load must be 0 or 1");
    dp::require(d.self_collision_samples >= 10 && d.self_collision_samples <= 10000000,
                DP_ERR_OUT_OF_RANGE, "def->self_collision_samples must be 10..10^7");
    auto r = std::make_unique<dp_robot>();
    dp::RobotModel model = load(urdf_options(d));
    dp::stop_if(&limits, "reading the URDF");
    apply_joint_limits(model, *r, d.joint_limits_path);
    r->model = std::make_shared<const dp::RobotModel>(std::move(model));
    attach_chain(*r, d);
    r->self_collision.samples = d.self_collision_samples;
    r->rest = rest_values(*r->model, d);
    if (d.srdf_path) {
      r->self_collision.has_srdf = true;
      r->self_collision.srdf_pairs = dp::load_srdf_disabled_pairs(d.srdf_path);
    }
    dp::stop_if(&limits, "reading the SRDF and joint-limits files");
    if (d.collision_at_load == 1) r->collision_model(&limits);
    *out = dp::capi::hand_out(std::move(r));
  });
}

// Copies one of the trajectory's arrays (count rows of `width` doubles; width 0 means
// the trajectory's dof) into the caller's buffer of `capacity` rows.
dp_status copy_rows(const char *function, const dp_trajectory *t,
                    std::vector<double> dp::Trajectory::*field, size_t width, double *out,
                    size_t capacity, size_t *count) {
  return guard(function, [&] {
    require_ptr(t, "trajectory");
    const std::vector<double> &v = t->trajectory.*field;
    const size_t n = t->trajectory.count(), w = width ? width : t->joint_names.size();
    if (dp::capi::buffer_ready(out, capacity, n, count, "out"))
      std::copy(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n * w), out);
  });
}

}  // namespace

extern "C" {

void dp_robot_def_init(dp_robot_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  def->tool_pose[3] = 1.0;
  def->require_meshes = 1;
  def->self_collision_samples = 1000;
  def->time_limit_s = DP_NO_TIME_LIMIT;
}

dp_status dp_robot_load_urdf(const char *path, const dp_robot_def *def, dp_robot **out) {
  return load_robot(__func__, def, out, [&](const dp::UrdfOptions &o) {
    require_ptr(path, "path");
    return dp::load_urdf(path, o);
  });
}

dp_status dp_robot_from_urdf_string(const char *xml, const char *base_dir, const dp_robot_def *def,
                                    dp_robot **out) {
  return load_robot(__func__, def, out, [&](const dp::UrdfOptions &o) {
    require_ptr(xml, "xml");
    return dp::parse_urdf(xml, base_dir ? base_dir : "", o);
  });
}

void dp_robot_destroy(dp_robot *robot) { dp::capi::destroy_handle(robot, __func__); }

const char *dp_robot_name(const dp_robot *robot) {
  return dp::capi::live(robot, __func__) ? robot->model->name.c_str() : nullptr;
}

size_t dp_robot_link_count(const dp_robot *robot) {
  return dp::capi::live(robot, __func__) ? robot->model->links.size() : 0;
}

const char *dp_robot_link_name(const dp_robot *robot, size_t i) {
  if (!dp::capi::live(robot, __func__) || i >= robot->model->links.size()) return nullptr;
  return robot->model->links[i].name.c_str();
}

size_t dp_robot_joint_count(const dp_robot *robot) {
  return dp::capi::live(robot, __func__) ? robot->model->joints.size() : 0;
}

dp_status dp_robot_joint_info(const dp_robot *robot, size_t i, dp_joint_info *out) {
  return guard(__func__, [&] {
    require_ptr(robot, "robot");
    require_ptr(out, "out");
    const dp::RobotModel &m = *robot->model;
    dp::require(
        i < m.joints.size(), DP_ERR_OUT_OF_RANGE,
        "joint index " + std::to_string(i) + " >= joint count " + std::to_string(m.joints.size()));
    const dp::UrdfJoint &j = m.joints[i];
    std::memset(out, 0, sizeof *out);
    out->name = j.name.c_str();
    out->parent_link = m.links[j.parent_link].name.c_str();
    out->child_link = m.links[j.child_link].name.c_str();
    out->type = joint_type_code(j.type);
    out->has_position_limits = j.limits.has_position ? 1 : 0;
    out->lower = j.limits.has_position ? j.limits.lower : 0.0;
    out->upper = j.limits.has_position ? j.limits.upper : 0.0;
    out->max_velocity = j.limits.velocity;
    out->max_effort = j.limits.effort;
    out->mimic_joint = j.mimic.joint >= 0 ? m.joints[j.mimic.joint].name.c_str() : nullptr;
    out->mimic_multiplier = j.mimic.joint >= 0 ? j.mimic.multiplier : 0.0;
    out->mimic_offset = j.mimic.joint >= 0 ? j.mimic.offset : 0.0;
  });
}

size_t dp_robot_dof(const dp_robot *robot) {
  return dp::capi::live(robot, __func__) && robot->has_chain ? robot->chain.variables.size() : 0;
}

int64_t dp_robot_chain_joint(const dp_robot *robot, size_t k) {
  if (!dp::capi::live(robot, __func__) || !robot->has_chain || k >= robot->chain.variables.size())
    return -1;
  return robot->chain.variables[k].model_joint;
}

dp_status dp_robot_chain_limits(const dp_robot *robot, double *max_velocity,
                                double *max_acceleration, size_t n) {
  return guard(__func__, [&] {
    const dp::Chain &c = chain_of(robot);
    dp::require(n == c.variables.size(), DP_ERR_INVALID_ARGUMENT,
                "n is " + std::to_string(n) + " but the chain has " +
                    std::to_string(c.variables.size()) + " joints");
    for (size_t k = 0; k < n; ++k) {
      if (max_velocity) max_velocity[k] = c.variables[k].limits.velocity;
      if (max_acceleration) max_acceleration[k] = dp::capi::chain_acceleration(*robot, k);
    }
  });
}

dp_status dp_robot_default_scaling(const dp_robot *robot, double *velocity_scaling,
                                   double *acceleration_scaling) {
  return guard(__func__, [&] {
    require_ptr(robot, "robot");
    if (velocity_scaling) *velocity_scaling = robot->default_velocity_scaling;
    if (acceleration_scaling) *acceleration_scaling = robot->default_acceleration_scaling;
  });
}

dp_status dp_robot_fk(const dp_robot *robot, const double *q, size_t n, double pose[7]) {
  return guard(__func__, [&] {
    const dp::Chain &c = chain_of(robot);
    require_ptr(pose, "pose");
    dp::check_joint_vector(c, q, n, true, "q");
    dp::pose_to7(dp::forward_kinematics(c, q).isometry(), pose);
  });
}

void dp_ik_def_init(dp_ik_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  const dp::IkOptions o;
  def->position_tolerance = o.position_tolerance;
  def->orientation_tolerance = o.orientation_tolerance;
  def->max_iterations = o.max_iterations;
  def->max_attempts = o.max_attempts;
  def->random_seed = o.random_seed;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->should_stop = nullptr;
  def->user = nullptr;
}

dp_status dp_robot_ik(const dp_robot *robot, const double pose[7], const double *seed, size_t n,
                      const dp_ik_def *def, double *q, dp_ik_result *result) {
  return guard(__func__, [&] {
    const dp::Chain &c = chain_of(robot);
    require_ptr(pose, "pose");
    require_ptr(q, "q");
    require_ptr(result, "result");
    const dp_ik_def d = dp::capi::read_def(def, dp_ik_def_init, ik_def_v1_size, "def");
    dp::IkOptions o;
    o.position_tolerance = d.position_tolerance;
    o.orientation_tolerance = d.orientation_tolerance;
    o.max_iterations = d.max_iterations;
    o.max_attempts = d.max_attempts;
    o.random_seed = d.random_seed;
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    o.should_stop = [&limits] { return limits.poll() != DP_OK; };
    const dp::IkResult r = dp::solve_ik(c, dp::pose_from7(pose, "pose"), seed, n, o);
    std::copy_n(r.closest.q.data(), c.dof(), q);
    std::memset(result, 0, sizeof *result);
    result->solved = r.success ? 1 : 0;
    result->attempts = r.attempts;
    result->iterations = r.iterations;
    result->position_error = r.closest.position_error;
    result->orientation_error = r.closest.orientation_error;
    // Stopped before a solution: the outputs hold what was found, the status says why.
    if (!r.success && limits.status() != DP_OK)
      throw Error(
          limits.status(),
          limits.status() == DP_ERR_CANCELLED
              ? "cancelled by should_stop after " + std::to_string(r.attempts) + " attempts"
              : "def->time_limit_s ran out after " + std::to_string(r.attempts) + " attempts");
  });
}

void dp_timing_def_init(dp_timing_def *def) {
  if (!def) return;
  std::memset(def, 0, sizeof *def);
  def->struct_size = sizeof *def;
  const dp::TimingOptions o;
  def->path_tolerance = o.path_tolerance;
  def->rate_hz = o.rate_hz;
  def->velocity_scaling = 1.0;
  def->acceleration_scaling = 1.0;
  def->time_limit_s = DP_NO_TIME_LIMIT;
  def->should_stop = nullptr;
  def->user = nullptr;
}

dp_status dp_robot_time_parameterize(const dp_robot *robot, const double *waypoints, size_t n,
                                     const dp_timing_def *def, dp_trajectory **out) {
  set_null(out);
  return guard(__func__, [&] {
    require_ptr(out, "out");
    const dp::Chain &c = chain_of(robot);
    require_ptr(waypoints, "waypoints");
    const dp_timing_def d = dp::capi::read_def(def, dp_timing_def_init, timing_def_v1_size, "def");
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, d.should_stop, d.user);
    const size_t dof = c.variables.size();
    for (size_t i = 0; i < n; ++i) {
      dp::stop_every(&limits, i, "checking the waypoints");
      dp::check_joint_vector(c, waypoints + i * dof, dof, true,
                             "waypoints[" + std::to_string(i) + "]");
    }
    dp::TimingOptions o;
    o.limits = &limits;
    o.path_tolerance = d.path_tolerance;
    o.rate_hz = d.rate_hz;
    auto t = std::make_unique<dp_trajectory>();
    dp::TrajectoryInfo &info = t->info;
    dp::capi::fill_chain_info(*robot, info);
    dp::capi::resolve_limits(*robot, d.max_velocity, d.max_acceleration, nullptr, info);
    dp::capi::apply_scaling(d.velocity_scaling, d.acceleration_scaling, info, o);
    info.rate_hz = d.rate_hz;
    t->trajectory = dp::time_parameterize(waypoints, n, static_cast<int>(dof), o);
    for (const dp::ChainVariable &v : c.variables) t->joint_names.push_back(v.name);
    *out = dp::capi::hand_out(std::move(t));
  });
}

void dp_trajectory_destroy(dp_trajectory *trajectory) {
  dp::capi::destroy_handle(trajectory, __func__);
}

size_t dp_trajectory_count(const dp_trajectory *t) {
  return dp::capi::live(t, __func__) ? t->trajectory.count() : 0;
}

size_t dp_trajectory_dof(const dp_trajectory *t) {
  return dp::capi::live(t, __func__) ? t->joint_names.size() : 0;
}

double dp_trajectory_duration(const dp_trajectory *t) {
  return dp::capi::live(t, __func__) ? t->trajectory.duration : 0.0;
}

const char *dp_trajectory_joint_name(const dp_trajectory *t, size_t i) {
  if (!dp::capi::live(t, __func__) || i >= t->joint_names.size()) return nullptr;
  return t->joint_names[i].c_str();
}

dp_status dp_trajectory_times(const dp_trajectory *t, double *out, size_t capacity, size_t *count) {
  return copy_rows(__func__, t, &dp::Trajectory::times, 1, out, capacity, count);
}

dp_status dp_trajectory_positions(const dp_trajectory *t, double *out, size_t capacity,
                                  size_t *count) {
  return copy_rows(__func__, t, &dp::Trajectory::positions, 0, out, capacity, count);
}

dp_status dp_trajectory_velocities(const dp_trajectory *t, double *out, size_t capacity,
                                   size_t *count) {
  return copy_rows(__func__, t, &dp::Trajectory::velocities, 0, out, capacity, count);
}

dp_status dp_trajectory_accelerations(const dp_trajectory *t, double *out, size_t capacity,
                                      size_t *count) {
  return copy_rows(__func__, t, &dp::Trajectory::accelerations, 0, out, capacity, count);
}

dp_status dp_trajectory_write_json(const dp_trajectory *t, const char *file) {
  return guard(__func__, [&] {
    require_ptr(t, "trajectory");
    require_ptr(file, "file");
    dp::write_trajectory_json(t->trajectory, t->joint_names, t->info, file);
  });
}

dp_status dp_trajectory_write_csv(const dp_trajectory *t, const char *file) {
  return guard(__func__, [&] {
    require_ptr(t, "trajectory");
    require_ptr(file, "file");
    dp::write_trajectory_csv(t->trajectory, t->joint_names, file);
  });
}

}  // extern "C"
