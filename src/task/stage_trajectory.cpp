// The trajectory stage: the robot's motion carrying the object along the planned path.
#include <algorithm>

#include "core/error.hpp"
#include "task/task_run.hpp"

namespace dp::task {

namespace {

int stop_of(void *user) { return static_cast<const Run *>(user)->user_stop() ? 1 : 0; }

// A per-joint list of the task file: one value for every joint, or one per joint.
const double *per_joint(const std::vector<double> &given, size_t dof, const char *field,
                        std::vector<double> &out) {
  if (given.empty()) return nullptr;
  out = given.size() == 1 ? std::vector<double>(dof, given[0]) : given;
  require(out.size() == dof, DP_ERR_INVALID_ARGUMENT,
          std::string("robot.") + field + ": " + std::to_string(given.size()) +
              " values for a chain of " + std::to_string(dof) +
              " joints (give one value, or one per joint)");
  return out.data();
}

const char *outcome_name(int32_t o) {
  const char *name = dp_robot_plan_outcome_name(o);
  return name ? name : "unknown";
}

// dp_plan_robot's def from the task file's robot section.
dp_robot_plan_def def_from_file(const Run &run, size_t dof, std::vector<double> &vmax,
                                std::vector<double> &amax) {
  const Robot &r = *run.task.robot;
  dp_robot_plan_def def = run.task.trajectory;
  std::copy(r.base_pose, r.base_pose + 7, def.world_T_base);
  std::copy(r.grasp, r.grasp + 7, def.object_T_tool);
  if (!r.seed_joints.empty()) {
    require(r.seed_joints.size() == dof, DP_ERR_INVALID_ARGUMENT,
            "robot.seed_joints: " + std::to_string(r.seed_joints.size()) +
                " values for a chain of " + std::to_string(dof) + " joints");
    def.seed = r.seed_joints.data();
  }
  def.max_velocity = per_joint(r.max_velocity, dof, "max_velocity", vmax);
  def.max_acceleration = per_joint(r.max_acceleration, dof, "max_acceleration", amax);
  // Without scaling in the task, the joint_limits file's defaults (MoveIt's rule, as
  // `demoplan trajectory`).
  double vs = 1, as = 1;
  check(dp_robot_default_scaling(run.result.robot.get(), &vs, &as));
  def.velocity_scaling = r.velocity_scaling.value_or(vs);
  def.acceleration_scaling = r.acceleration_scaling.value_or(as);
  return def;
}

// dp_plan_robot's def as given to dp_task_set_robot, its arrays pointing at the copies.
dp_robot_plan_def def_given(const GivenInputs &g) {
  dp_robot_plan_def def = g.trajectory;
  def.seed = g.seed.empty() ? nullptr : g.seed.data();
  def.max_velocity = g.max_velocity.empty() ? nullptr : g.max_velocity.data();
  def.max_acceleration = g.max_acceleration.empty() ? nullptr : g.max_acceleration.data();
  return def;
}

}  // namespace

void stage_trajectory(Run &run, StageReport &report) {
  const dp_robot *robot = run.result.robot.get();
  const size_t dof = dp_robot_dof(robot);
  std::vector<double> vmax, amax;
  dp_robot_plan_def def =
      run.task.given.robot ? def_given(run.task.given) : def_from_file(run, dof, vmax, amax);
  def.time_limit_s = run.stage_limit(def.time_limit_s);
  def.should_stop = run.control.should_stop ? stop_of : nullptr;
  def.user = &run;
  if (run.control.override_seed) def.random_seed = run.control.seed;

  size_t n = 0;
  const dp_path *path = run.result.path.get();
  check(dp_path_poses(path, nullptr, 0, &n));
  std::vector<double> poses(7 * n);
  check(dp_path_poses(path, poses.data(), n, &n));
  dp_trajectory *t = nullptr;
  check(dp_plan_robot(robot, run.result.scene.get(), poses.data(), n, &def, &t));
  run.result.trajectory.reset(t);
  dp_robot_plan_report rep;
  check(dp_trajectory_plan_report(t, &rep));
  report.count("points", static_cast<double>(dp_trajectory_count(t)));
  report.count("duration_s", dp_trajectory_duration(t));
  report.count("samples", static_cast<double>(rep.samples));
  report.count("followed", static_cast<double>(rep.followed));
  report.count("breaks", static_cast<double>(rep.breaks));
  report.count("ik_failures", static_cast<double>(rep.ik_failures));
  report.count("time_scaling", rep.time_scaling);
  report.count("velocity_scaling", def.velocity_scaling);
  report.count("acceleration_scaling", def.acceleration_scaling);
  report.outcome = outcome_name(rep.outcome);
  report.message = dp_trajectory_message(t);
  if (rep.outcome == DP_ROBOT_PLAN_SOLVED) return;
  throw Error(rep.outcome == DP_ROBOT_PLAN_TIMEOUT     ? DP_ERR_TIMEOUT
              : rep.outcome == DP_ROBOT_PLAN_CANCELLED ? DP_ERR_CANCELLED
                                                       : DP_ERR_NO_SOLUTION,
              report.message);
}

}  // namespace dp::task
