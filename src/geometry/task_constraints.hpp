// What the task allows the held part to do, beyond the position bounds: ranges of its
// rotation (roll, pitch, yaw about a reference frame) and locked degrees of freedom.
// The paper's authors plan their L in x, z and pitch only, with roll and yaw within 2
// degrees; a scene says so with these constraints and the planner samples, validates
// and projects key poses accordingly.
//
// Rotation. R_rel = R_ref^T R, with R_ref the start's rotation (frame "start", rotation
// about the start pose's own axes) or the identity (frame "scene"); its roll, pitch and
// yaw follow R_rel = Rz(yaw) Ry(pitch) Rx(roll) (core/pose.hpp). A locked rotation axis
// is the range [0, 0]. Ranges are enforced at the path's states (vertices); along an edge
// the slerp between two allowed rotations keeps locked axes exactly when at most one
// rotation axis is free, and otherwise may leave a range by a small amount between them.
//
// Translation. A locked axis (x, y or z of the scene frame) is held at the start's value.
#pragma once

#include <array>
#include <string>

#include "core/pose.hpp"

namespace dp {

struct TaskConstraints {
  enum class Frame { start, scene };
  Frame frame = Frame::start;
  std::array<bool, 3> rotation_bounded{{false, false, false}};  // roll, pitch, yaw
  Eigen::Vector3d rpy_min = Eigen::Vector3d::Zero();            // rad, where bounded
  Eigen::Vector3d rpy_max = Eigen::Vector3d::Zero();
  std::array<bool, 6> locked{{false, false, false, false, false, false}};  // x y z r p y

  bool any() const;
  // Throws NOT_FINITE / OUT_OF_RANGE (min > max, a range beyond [-pi, pi] for roll and
  // yaw or [-pi/2, pi/2] for pitch), naming the axis.
  void validate() const;
};

// Axis names in the order of TaskConstraints::locked: "x", "y", "z", "roll", "pitch", "yaw".
const char *constraint_axis_name(int axis);

// The constraints bound to a start pose: checks, projection and sampling coordinates.
class ConstraintFrame {
 public:
  ConstraintFrame(const TaskConstraints &constraints, const Isometry &start);

  const TaskConstraints &constraints() const { return c_; }
  bool rotation_constrained() const;
  // Effective range of rotation axis i (a locked axis: [0, 0]; unbounded: the whole
  // range of the rpy coordinate).
  double lo(int i) const { return lo_[i]; }
  double hi(int i) const { return hi_[i]; }

  Eigen::Vector3d relative_rpy(const Isometry &pose) const;
  Eigen::Matrix3d rotation_of(const Eigen::Vector3d &relative_rpy) const;

  // "" when the pose satisfies the constraints within `tolerance` (m and rad), else a
  // sentence naming the axis, its value and the allowed range.
  std::string violation(const Isometry &pose, double tolerance = kTolerance) const;
  bool allows(const Isometry &pose, double tolerance = kTolerance) const {
    return violation(pose, tolerance).empty();
  }
  // The nearest pose in the sense of the coordinates: locked translations set to the
  // start's, relative roll, pitch and yaw clamped into their ranges.
  Isometry project(const Isometry &pose) const;

  // Locked translation axes keep this value (the start's position).
  const Eigen::Vector3d &start_position() const { return start_position_; }

  static constexpr double kTolerance = 1e-5;

 private:
  TaskConstraints c_;
  Eigen::Matrix3d ref_;
  Eigen::Vector3d start_position_;
  std::array<double, 3> lo_{}, hi_{};
};

}  // namespace dp
