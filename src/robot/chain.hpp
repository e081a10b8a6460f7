// A serial chain cut from a robot model: the tree path from a base link to a tip link
// (up to their common ancestor, then down), its moving joints as the variables of
// kinematics, and a tool frame fixed to the tip. Self-contained: it copies what it needs
// from the model. Immutable after construction apart from set_tool.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "core/pose.hpp"
#include "robot/urdf_model.hpp"

namespace dp {

// Fixed capacity that keeps FK, Jacobians and IK free of heap allocation.
constexpr int max_chain_joints = 16;

// One moving joint on the path, in the order forward kinematics applies them:
// frame_k = frame_{k-1} * before * motion(axis, multiplier * q[variable] + offset).
// A joint crossed from child to parent has its value negated (multiplier, offset).
struct ChainJoint {
  Eigen::Matrix3d before_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d before_translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in the joint frame
  int axis_index = -1;  // 0, 1, 2 when axis is +x, +y, +z (fast path); -1 otherwise
  bool prismatic = false;
  int variable = 0;
  double multiplier = 1.0;
  double offset = 0.0;
  int model_joint = -1;
};

// A variable of the chain: a non-mimic joint on the path, or the leader of a mimic
// joint on the path (which then moves the chain although it is not on it).
struct ChainVariable {
  std::string name;
  int model_joint = -1;
  JointType type = JointType::revolute;
  JointLimits limits;
};

struct Chain {
  std::string base, tip;
  std::vector<ChainVariable> variables;  // q[i] is variables[i]
  std::array<ChainJoint, max_chain_joints> joints;
  int joint_count = 0;
  Isometry tip_fixed = Isometry::Identity();  // last joint frame -> tip link
  Isometry tool = Isometry::Identity();       // tip link -> tool frame
  // last joint frame -> tool, split for the hot path.
  Eigen::Matrix3d after_rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d after_translation = Eigen::Vector3d::Zero();

  int dof() const { return static_cast<int>(variables.size()); }
  void set_tool(const Isometry &tip_T_tool);
  // Variable names joined by ", " for messages.
  std::string variable_list() const;
};

// Builds the chain from base to tip. Throws UNKNOWN_NAME for an unknown base or tip
// (listing close names), UNSUPPORTED for a floating or planar joint on the path or more
// than max_chain_joints moving joints.
Chain make_chain(const RobotModel &model, const std::string &base, const std::string &tip,
                 const Isometry &tip_T_tool = Isometry::Identity());

// Checks a joint vector for the chain: n must equal dof (INVALID_ARGUMENT), values finite
// (NOT_FINITE) and, if within_limits, inside the position limits with a 1e-9 margin
// (OUT_OF_RANGE). `what` names the argument in messages.
void check_joint_vector(const Chain &chain, const double *q, size_t n, bool within_limits,
                        const std::string &what);

}  // namespace dp
