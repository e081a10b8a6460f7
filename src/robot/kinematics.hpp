// Forward kinematics and the geometric Jacobian of a chain. These are the inner loop of
// IK and of planning along a path, so they take raw joint arrays, use fixed-capacity
// Eigen types and never allocate. Inputs are not checked here (check_joint_vector).
#pragma once

#include <Eigen/Core>

#include "core/pose.hpp"
#include "robot/chain.hpp"

namespace dp {

using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, max_chain_joints, 1>;
// Rows 0-2: linear velocity of the tool frame's origin; rows 3-5: angular velocity; both
// in the base frame. Column i belongs to chain variable i.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, max_chain_joints>;

// A rigid transform as rotation + translation: cheaper to compose than a 4x4 matrix.
struct Frame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Isometry isometry() const;
};

// base_T_tool for the chain.dof() values in q.
Frame forward_kinematics(const Chain &chain, const double *q);

// base_T_tool and the Jacobian at q; J is resized to 6 x dof (within its capacity).
Frame forward_kinematics(const Chain &chain, const double *q, Jacobian &J);

}  // namespace dp
