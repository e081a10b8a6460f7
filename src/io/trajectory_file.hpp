// The trajectory files a controller takes (docs/file-formats.md): JSON shaped like ROS
// trajectory_msgs/JointTrajectory (format "demoplan.trajectory", version 2) that also
// names the robot, chain, base pose, grasp, limits and scaling used; and CSV (one row per
// point). Written by dp_trajectory_write_json / dp_trajectory_write_csv and the CLI.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "robot/time_parameterization.hpp"

namespace dp {

// Where a trajectory came from and what bounded it; kept with the trajectory.
struct TrajectoryInfo {
  std::string robot, base_link, tip_link;
  std::array<double, 7> tip_T_tool{0, 0, 0, 1, 0, 0, 0};
  // dp_plan_robot's placement; a trajectory from dp_robot_time_parameterize has none.
  bool placed = false;
  std::array<double, 7> world_T_base{0, 0, 0, 1, 0, 0, 0};
  std::array<double, 7> object_T_tool{0, 0, 0, 1, 0, 0, 0};
  // Per joint, before scaling, and where each came from ("urdf", "joint_limits",
  // "def", "default").
  std::vector<double> max_velocity, max_acceleration;
  std::vector<std::string> velocity_from, acceleration_from;
  double velocity_scaling = 1.0, acceleration_scaling = 1.0;
  double rate_hz = 0.0;
};

nlohmann::ordered_json trajectory_to_json(const Trajectory &t,
                                          const std::vector<std::string> &joint_names,
                                          const TrajectoryInfo &info);

// Write the file, replacing it. Throw dp::Error: INVALID_STATE (no points: nothing to
// write), IO naming the file (cannot be created or written).
void write_trajectory_json(const Trajectory &t, const std::vector<std::string> &joint_names,
                           const TrajectoryInfo &info, const std::string &file);
void write_trajectory_csv(const Trajectory &t, const std::vector<std::string> &joint_names,
                          const std::string &file);

}  // namespace dp
