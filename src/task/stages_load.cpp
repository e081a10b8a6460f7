// The stages that read the task's files: the scene, the robot, a pose CSV.
#include <algorithm>

#include "core/error.hpp"
#include "task/task_run.hpp"

namespace dp::task {

namespace {

// The scene stage's counts and message; `whose` is "" or "the caller's scene: ".
void report_scene(const dp_scene *scene, const char *whose, StageReport &report) {
  report.count("obstacles", static_cast<double>(dp_scene_obstacle_count(scene)));
  report.count("object_triangles", static_cast<double>(dp_scene_object_triangles(scene)));
  report.message = std::string(whose) + "moving object '" + dp_scene_object_name(scene) +
                   "' among " + std::to_string(dp_scene_obstacle_count(scene)) + " obstacle(s)";
}

// The robot stage's counts; its message says where the robot came from.
void count_robot(const dp_robot *robot, StageReport &report) {
  report.count("dof", static_cast<double>(dp_robot_dof(robot)));
  report.count("links", static_cast<double>(dp_robot_link_count(robot)));
}

}  // namespace

void stage_scene(Run &run, StageReport &report) {
  if (const dp_scene *given = run.task.given.scene) {
    run.stage_limit(DP_NO_TIME_LIMIT);
    run.result.scene.borrow(given);
    report_scene(given, "the caller's scene: ", report);
    return;
  }
  dp_scene_load_def def;
  dp_scene_load_def_init(&def);
  def.time_limit_s = run.stage_limit(DP_NO_TIME_LIMIT);  // the rest of the run's
  def.should_stop = run.control.should_stop;
  def.user = run.control.user;
  dp_scene *scene = nullptr;
  check(dp_scene_load_v2(run.task.scene.c_str(), &def, &scene));
  run.result.scene.reset(scene);
  report_scene(scene, "", report);
}

void stage_robot(Run &run, StageReport &report) {
  if (const dp_robot *given = run.task.given.robot) {
    run.stage_limit(DP_NO_TIME_LIMIT);
    run.result.robot.borrow(given);
    count_robot(given, report);
    report.message = std::string("the caller's robot '") + dp_robot_name(given) + "', " +
                     std::to_string(dp_robot_dof(given)) + " joints";
    return;
  }
  const Robot &r = *run.task.robot;
  dp_robot_def def;
  dp_robot_def_init(&def);
  // The collision model is built by the trajectory stage, under its own limit.
  def.time_limit_s = run.stage_limit(DP_NO_TIME_LIMIT);  // the rest of the run's
  def.should_stop = run.control.should_stop;
  def.user = run.control.user;
  def.base_link = r.base_link.empty() ? nullptr : r.base_link.c_str();
  def.tip_link = r.tip_link.c_str();
  std::copy(r.tool_pose, r.tool_pose + 7, def.tool_pose);
  std::vector<const char *> dirs, names;
  std::vector<double> values;
  for (const std::string &d : r.package_dirs) dirs.push_back(d.c_str());
  for (const auto &[name, value] : r.rest_joints)
    names.push_back(name.c_str()), values.push_back(value);
  def.package_dirs = dirs.data();
  def.package_dir_count = dirs.size();
  def.require_meshes = r.require_meshes;
  def.srdf_path = r.srdf.empty() ? nullptr : r.srdf.c_str();
  def.self_collision_samples = r.self_collision_samples;
  def.rest_joint_names = names.data();
  def.rest_joint_values = values.data();
  def.rest_joint_count = names.size();
  def.joint_limits_path = r.joint_limits.empty() ? nullptr : r.joint_limits.c_str();
  dp_robot *robot = nullptr;
  check(dp_robot_load_urdf(r.urdf.c_str(), &def, &robot));
  run.result.robot.reset(robot);
  count_robot(robot, report);
  report.message = std::string("robot '") + dp_robot_name(robot) + "', " +
                   std::to_string(dp_robot_dof(robot)) + " joints from " +
                   (r.base_link.empty() ? std::string("the root") : r.base_link) + " to " +
                   r.tip_link;
}

void stage_demonstration(Run &run, StageReport &report) {
  run.stage_limit(DP_NO_TIME_LIMIT);
  if (run.task.given.demo) {
    const dp_demo *given = run.task.given.demo.get();
    run.result.demo.share(run.task.given.demo);
    report.count("poses", static_cast<double>(dp_demo_count(given)));
    report.message = std::to_string(dp_demo_count(given)) + " poses given by the caller";
    return;
  }
  dp_demo *demo = nullptr;
  check(dp_demo_load_csv(run.task.demonstration.c_str(), &demo));
  run.result.demo.reset(demo);
  report.count("poses", static_cast<double>(dp_demo_count(demo)));
  if (!dp_demo_has_times(demo))
    report.warnings.push_back("the pose CSV has no t column: poses are taken 1/30 s apart");
  report.message = std::to_string(dp_demo_count(demo)) + " poses from " + run.task.demonstration;
}

}  // namespace dp::task
