// A task file (format "demoplan.task", docs/file-formats.md): everything one job of
// dp_task_run needs, read and checked once. The stage options are kept as the C def
// structs the stages take (filled by their *_def_init, then by the file), so that every
// default and every range check stays the one of the stage's own call.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "demoplan.h"

namespace dp::task {

// The demonstration as a recording: what dp_capture and dp_tracker_demo take.
struct Recording {
  std::string rig, objects, moving, fixed;
  double smoothing_sigma_s = 0;
  dp_tracker_def tracker{};  // moving / fixed pointed at the strings above at run time
  double scene_T_fixed[7] = {0, 0, 0, 1, 0, 0, 0};  // the fixed object in the scene frame
};

// The robot: dp_robot_def's fields plus the placement and limits of dp_robot_plan_def.
struct Robot {
  std::string urdf, srdf, base_link, tip_link, joint_limits;
  std::vector<std::string> package_dirs;
  std::vector<std::pair<std::string, double>> rest_joints;  // in file order
  double tool_pose[7] = {0, 0, 0, 1, 0, 0, 0};
  int32_t require_meshes = 1, self_collision_samples = 1000;
  double base_pose[7] = {0, 0, 0, 1, 0, 0, 0};  // world_T_base
  double grasp[7] = {0, 0, 0, 1, 0, 0, 0};      // object_T_tool
  // Absent: the joint_limits file's default scaling factors (as `demoplan trajectory`).
  std::optional<double> velocity_scaling, acceleration_scaling;
  // One value for every joint, or one per joint (checked against the chain at run time).
  std::vector<double> seed_joints, max_velocity, max_acceleration;
};

// Inputs given as handles through the C setters (dp_task_set_*) instead of files.
struct GivenInputs {
  const dp_scene *scene = nullptr;  // borrowed (the caller keeps it alive)
  const dp_robot *robot = nullptr;  // borrowed
  std::shared_ptr<dp_demo> demo;    // the task's own reference to the poses
  // With `robot`: dp_plan_robot's def as given, its arrays kept here (pointers unset).
  dp_robot_plan_def trajectory{};
  std::vector<double> seed, max_velocity, max_acceleration;
};

struct TaskSpec {
  std::string file;  // as given; "" for a task built with the setters
  std::optional<Recording> recording;
  std::string demonstration;  // a pose CSV, when there is no recording
  std::string scene;
  std::optional<Robot> robot;
  dp_rank_def rank{};
  dp_plan_def plan{};
  std::string planner;  // plan.planner points here at run time
  dp_robot_plan_def trajectory{};
  double time_limit_s = DP_NO_TIME_LIMIT;
  GivenInputs given;

  bool has_robot() const { return robot || given.robot; }
};

// Reads and checks a task file. Throws dp::Error (IO, PARSE, UNSUPPORTED, UNKNOWN_NAME,
// NOT_FINITE, BAD_QUATERNION, OUT_OF_RANGE) whose message starts with the file's path and
// names the field.
TaskSpec load_task_file(const std::string &path);

}  // namespace dp::task
