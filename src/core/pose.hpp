// Rigid poses: conversion between the ABI's double[7] (x y z qw qx qy qz), RPY,
// matrices and Eigen types, with the validation every entry point needs.
#pragma once

#include <Eigen/Geometry>
#include <string>

namespace dp {

using Isometry = Eigen::Isometry3d;

// Validates a 7-double pose and converts it. `what` names the argument in messages
// (e.g. "poses7[12]"). Throws NOT_FINITE / BAD_QUATERNION.
Isometry pose_from7(const double *p, const std::string &what);

// Writes an isometry as 7 doubles, quaternion with qw >= 0.
void pose_to7(const Isometry &T, double *out);

// Validates a unit quaternion wxyz (|norm - 1| <= 1e-6) and returns it normalised.
Eigen::Quaterniond quat_from_wxyz(const double *q, const std::string &what);

// R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpy_to_matrix(double roll, double pitch, double yaw);

// Inverse of rpy_to_matrix; pitch in [-pi/2, pi/2]; at gimbal lock roll = 0.
Eigen::Vector3d matrix_to_rpy(const Eigen::Matrix3d &R);

// Validates a rotation matrix (orthonormal to 1e-6, det +1). Throws BAD_QUATERNION.
void require_rotation(const Eigen::Matrix3d &R, const std::string &what);

// Throws NOT_FINITE naming `what` if any of the n values is NaN or infinite.
void require_finite(const double *v, size_t n, const std::string &what);

}  // namespace dp
