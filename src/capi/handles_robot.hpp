// Handle structs behind dp_robot and dp_trajectory. Both are immutable after creation,
// except the robot's collision model, which is built at load (dp_robot_def's
// collision_at_load) or on first use (once, thread-safe) and then kept.
#pragma once

#include <chrono>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/deadline.hpp"
#include "core/stop.hpp"
#include "demoplan.h"
#include "io/trajectory_file.hpp"
#include "robot/chain.hpp"
#include "robot/link_geometry.hpp"
#include "robot/robot_collision.hpp"
#include "robot/time_parameterization.hpp"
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

  // The collision model: meshes loaded and self-collision pairs computed on first use,
  // under the calling call's limits (null: none), which are also polled while another
  // thread builds it. A failure (a mesh that cannot be read, a stop) throws and leaves it
  // unbuilt; the next use starts again.
  const dp::RobotCollision &collision_model(dp::CallLimits *limits = nullptr) const {
    std::unique_lock<std::timed_mutex> lock(collision_mutex, std::defer_lock);
    while (!lock.try_lock_for(std::chrono::microseconds(500)))
      dp::stop_if(limits, "waiting for another call to build the robot's collision model");
    if (!collision)
      collision = std::make_shared<const dp::RobotCollision>(
          model, dp::load_link_meshes(*model, limits), self_collision, rest, limits);
    return *collision;
  }
  mutable std::timed_mutex collision_mutex;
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
