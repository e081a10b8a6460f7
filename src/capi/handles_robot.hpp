// Handle structs behind dp_robot and dp_trajectory. Both are immutable after creation,
// except the robot's collision model, which is built on first use (once, thread-safe)
// and then kept.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "demoplan.h"
#include "robot/chain.hpp"
#include "robot/link_geometry.hpp"
#include "robot/robot_collision.hpp"
#include "robot/time_parameterization.hpp"
#include "robot/trajectory_file.hpp"
#include "robot/urdf_model.hpp"

struct dp_robot {
  std::shared_ptr<const dp::RobotModel> model;
  dp::Chain chain;
  bool has_chain = false;
  dp::SelfCollisionOptions self_collision;  // the SRDF's pairs (read at load), or sampling
  std::vector<double> rest;                 // per model joint: where joints off the chain stay
  // Per model joint, from dp_robot_def.joint_limits_path: acceleration limit (0: none)
  // and whether the velocity limit came from that file rather than the URDF.
  std::vector<double> max_acceleration;
  std::vector<bool> velocity_from_file;
  double default_velocity_scaling = 1.0, default_acceleration_scaling = 1.0;

  // The collision model: meshes loaded and self-collision pairs computed on first use.
  // A failure (a mesh that cannot be read) throws and leaves it unbuilt.
  const dp::RobotCollision &collision_model() const {
    std::lock_guard<std::mutex> lock(collision_mutex);
    if (!collision)
      collision = std::make_shared<const dp::RobotCollision>(model, dp::load_link_meshes(*model),
                                                             self_collision, rest);
    return *collision;
  }
  mutable std::mutex collision_mutex;
  mutable std::shared_ptr<const dp::RobotCollision> collision;
};

struct dp_trajectory {
  dp::Trajectory trajectory;
  std::vector<std::string> joint_names;
  dp::TrajectoryInfo info;  // robot, chain, placement, limits and scaling (the files)
  // dp_plan_robot's report; a trajectory from dp_robot_time_parameterize is "solved".
  dp_robot_plan_report report{};
  std::string message;
};
