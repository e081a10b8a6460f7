#include "capi/trajectory_info.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/pose.hpp"

namespace dp::capi {
namespace {

void check_scaling(double s, const char *name) {
  require(std::isfinite(s) && s > 0 && s <= 1, DP_ERR_OUT_OF_RANGE,
          std::string(name) + " is " + std::to_string(s) + ": a scaling factor must be in (0, 1]");
}

}  // namespace

double chain_acceleration(const dp_robot &robot, size_t k) {
  const int j = robot.chain.variables[k].model_joint;
  return j >= 0 && static_cast<size_t>(j) < robot.max_acceleration.size()
             ? robot.max_acceleration[j]
             : 0.0;
}

void fill_chain_info(const dp_robot &robot, TrajectoryInfo &info) {
  info.robot = robot.model->name;
  info.base_link = robot.chain.base;
  info.tip_link = robot.chain.tip;
  pose_to7(robot.chain.tool, info.tip_T_tool.data());
}

void resolve_limits(const dp_robot &robot, const double *def_velocity,
                    const double *def_acceleration, const double *default_acceleration,
                    TrajectoryInfo &info) {
  const std::vector<ChainVariable> &vars = robot.chain.variables;
  info.max_velocity.clear();
  info.max_acceleration.clear();
  info.velocity_from.clear();
  info.acceleration_from.clear();
  for (size_t k = 0; k < vars.size(); ++k) {
    const std::string &name = vars[k].name;
    const std::string at = "[" + std::to_string(k) + "] (joint '" + name + "')";
    double v = 0, a = 0;
    if (def_velocity) {
      v = def_velocity[k];
      require(
          std::isfinite(v) && v > 0, DP_ERR_OUT_OF_RANGE,
          "def->max_velocity" + at + " is " + std::to_string(v) + ": it must be finite and > 0");
      info.velocity_from.push_back("def");
    } else {
      v = vars[k].limits.velocity;
      require(
          v > 0, DP_ERR_OUT_OF_RANGE,
          "joint '" + name +
              "' has no velocity limit in the URDF: give def->max_velocity or a joint_limits.yaml");
      const int j = vars[k].model_joint;
      info.velocity_from.push_back(
          j >= 0 && static_cast<size_t>(j) < robot.velocity_from_file.size() &&
                  robot.velocity_from_file[j]
              ? "joint_limits"
              : "urdf");
    }
    if (def_acceleration) {
      a = def_acceleration[k];
      require(std::isfinite(a) && a > 0, DP_ERR_OUT_OF_RANGE,
              "def->max_acceleration" + at + " is " + std::to_string(a) +
                  ": it must be finite and > 0");
      info.acceleration_from.push_back("def");
    } else if ((a = chain_acceleration(robot, k)) > 0) {
      info.acceleration_from.push_back("joint_limits");
    } else {
      require(default_acceleration != nullptr, DP_ERR_NULL_POINTER,
              "def->max_acceleration is NULL and joint '" + name +
                  "' has no acceleration limit (URDF has none): give def->max_acceleration or load "
                  "the robot "
                  "with a joint_limits.yaml (dp_robot_def.joint_limits_path)");
      a = *default_acceleration;
      info.acceleration_from.push_back("default");
    }
    info.max_velocity.push_back(v);
    info.max_acceleration.push_back(a);
  }
}

void apply_scaling(double velocity_scaling, double acceleration_scaling, TrajectoryInfo &info,
                   TimingOptions &o) {
  check_scaling(velocity_scaling, "def->velocity_scaling");
  check_scaling(acceleration_scaling, "def->acceleration_scaling");
  info.velocity_scaling = velocity_scaling;
  info.acceleration_scaling = acceleration_scaling;
  o.max_velocity.clear();
  o.max_acceleration.clear();
  for (double v : info.max_velocity) o.max_velocity.push_back(v * velocity_scaling);
  for (double a : info.max_acceleration) o.max_acceleration.push_back(a * acceleration_scaling);
}

}  // namespace dp::capi
