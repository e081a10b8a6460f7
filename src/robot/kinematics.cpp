#include "robot/kinematics.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>

namespace dp {
namespace {

// R = R * rotation(joint axis, angle). About a coordinate axis only two columns change.
inline void rotate_about(Eigen::Matrix3d &R, const ChainJoint &j, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  if (j.axis_index >= 0) {
    const int a = (j.axis_index + 1) % 3, b = (j.axis_index + 2) % 3;
    const Eigen::Vector3d ca = R.col(a), cb = R.col(b);
    R.col(a) = c * ca + s * cb;
    R.col(b) = c * cb - s * ca;
  } else {
    R = R * Eigen::AngleAxisd(angle, j.axis).toRotationMatrix();
  }
}

template <bool with_jacobian>
Frame fk(const Chain &chain, const double *q, Jacobian *J) {
  Frame f;
  // World axes and points of the joints, for the Jacobian columns.
  std::array<Eigen::Vector3d, max_chain_joints> axes, origins;
  for (int k = 0; k < chain.joint_count; ++k) {
    const ChainJoint &j = chain.joints[k];
    f.translation += f.rotation * j.before_translation;
    f.rotation = f.rotation * j.before_rotation;
    const double value = j.multiplier * q[j.variable] + j.offset;
    if (with_jacobian) {
      axes[k] = f.rotation * j.axis;
      origins[k] = f.translation;
    }
    if (j.prismatic)
      f.translation += f.rotation * (j.axis * value);
    else
      rotate_about(f.rotation, j, value);
  }
  f.translation += f.rotation * chain.after_translation;
  f.rotation = f.rotation * chain.after_rotation;
  if (with_jacobian) {
    J->setZero(6, chain.dof());
    for (int k = 0; k < chain.joint_count; ++k) {
      const ChainJoint &j = chain.joints[k];
      if (j.prismatic) {
        J->template block<3, 1>(0, j.variable) += j.multiplier * axes[k];
      } else {
        J->template block<3, 1>(0, j.variable) +=
            j.multiplier * axes[k].cross(f.translation - origins[k]);
        J->template block<3, 1>(3, j.variable) += j.multiplier * axes[k];
      }
    }
  }
  return f;
}

}  // namespace

Isometry Frame::isometry() const {
  Isometry T = Isometry::Identity();
  T.linear() = rotation;
  T.translation() = translation;
  return T;
}

Frame forward_kinematics(const Chain &chain, const double *q) {
  return fk<false>(chain, q, nullptr);
}

Frame forward_kinematics(const Chain &chain, const double *q, Jacobian &J) {
  return fk<true>(chain, q, &J);
}

}  // namespace dp
