// Handle structs behind dp_robot and dp_trajectory. Both are immutable after creation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "robot/chain.hpp"
#include "robot/time_parameterization.hpp"
#include "robot/urdf_model.hpp"

struct dp_robot {
  std::shared_ptr<const dp::RobotModel> model;
  dp::Chain chain;
  bool has_chain = false;
};

struct dp_trajectory {
  dp::Trajectory trajectory;
  std::vector<std::string> joint_names;
};
