#include "geometry/task_constraints.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.hpp"

namespace dp {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// The range of each rpy coordinate of matrix_to_rpy.
double coordinate_limit(int i) { return i == 1 ? M_PI / 2 : M_PI; }

}  // namespace

const char *constraint_axis_name(int axis) {
  static const char *names[] = {"x", "y", "z", "roll", "pitch", "yaw"};
  return axis >= 0 && axis < 6 ? names[axis] : "?";
}

bool TaskConstraints::any() const {
  for (bool b : rotation_bounded)
    if (b) return true;
  for (bool b : locked)
    if (b) return true;
  return false;
}

void TaskConstraints::validate() const {
  for (int i = 0; i < 3; ++i) {
    if (!rotation_bounded[i]) continue;
    const std::string name = constraint_axis_name(3 + i);
    require(std::isfinite(rpy_min[i]) && std::isfinite(rpy_max[i]), DP_ERR_NOT_FINITE,
            "constraints: the " + name + " range must be finite");
    std::ostringstream m;
    m << "constraints: " << name << " range [" << rpy_min[i] * kDeg << ", " << rpy_max[i] * kDeg
      << "] deg: ";
    require(rpy_min[i] <= rpy_max[i], DP_ERR_OUT_OF_RANGE, m.str() + "min must be <= max");
    const double lim = coordinate_limit(i) + 1e-12;
    std::ostringstream w;
    w << m.str() << "must lie within [" << -coordinate_limit(i) * kDeg << ", "
      << coordinate_limit(i) * kDeg << "] deg";
    require(rpy_min[i] >= -lim && rpy_max[i] <= lim, DP_ERR_OUT_OF_RANGE, w.str());
  }
}

ConstraintFrame::ConstraintFrame(const TaskConstraints &c, const Isometry &start)
    : c_(c),
      ref_(c.frame == TaskConstraints::Frame::start ? Eigen::Matrix3d(start.linear())
                                                    : Eigen::Matrix3d::Identity()),
      start_position_(start.translation()) {
  c_.validate();
  for (int i = 0; i < 3; ++i) {
    lo_[i] = -coordinate_limit(i);
    hi_[i] = coordinate_limit(i);
    if (c_.rotation_bounded[i]) {
      lo_[i] = c_.rpy_min[i];
      hi_[i] = c_.rpy_max[i];
    }
    if (c_.locked[3 + i]) lo_[i] = hi_[i] = 0.0;
  }
}

bool ConstraintFrame::rotation_constrained() const {
  for (int i = 0; i < 3; ++i)
    if (c_.rotation_bounded[i] || c_.locked[3 + i]) return true;
  return false;
}

Eigen::Vector3d ConstraintFrame::relative_rpy(const Isometry &pose) const {
  return matrix_to_rpy(ref_.transpose() * pose.linear());
}

Eigen::Matrix3d ConstraintFrame::rotation_of(const Eigen::Vector3d &rpy) const {
  return ref_ * rpy_to_matrix(rpy[0], rpy[1], rpy[2]);
}

std::string ConstraintFrame::violation(const Isometry &pose, double tol) const {
  std::ostringstream m;
  for (int i = 0; i < 3; ++i) {
    if (!c_.locked[i]) continue;
    const double d = pose.translation()[i] - start_position_[i];
    if (std::fabs(d) > tol) {
      m << constraint_axis_name(i) << " is locked at the start's " << start_position_[i]
        << " m but is " << pose.translation()[i] << " m";
      return m.str();
    }
  }
  if (!rotation_constrained()) return "";
  const Eigen::Vector3d rpy = relative_rpy(pose);
  for (int i = 0; i < 3; ++i) {
    if (rpy[i] >= lo_[i] - tol && rpy[i] <= hi_[i] + tol) continue;
    m << constraint_axis_name(3 + i) << " = " << rpy[i] * kDeg << " deg (about the "
      << (c_.frame == TaskConstraints::Frame::start ? "start pose's" : "scene's") << " axes) "
      << (c_.locked[3 + i] ? "but the axis is locked at 0"
                           : "is outside the allowed range [" + std::to_string(lo_[i] * kDeg) +
                                 ", " + std::to_string(hi_[i] * kDeg) + "] deg");
    return m.str();
  }
  return "";
}

Isometry ConstraintFrame::project(const Isometry &pose) const {
  Isometry T = pose;
  for (int i = 0; i < 3; ++i)
    if (c_.locked[i]) T.translation()[i] = start_position_[i];
  if (rotation_constrained()) {
    Eigen::Vector3d rpy = relative_rpy(pose);
    for (int i = 0; i < 3; ++i) rpy[i] = std::clamp(rpy[i], lo_[i], hi_[i]);
    T.linear() = rotation_of(rpy);
  }
  return T;
}

}  // namespace dp
