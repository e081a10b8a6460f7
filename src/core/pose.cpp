#include "core/pose.hpp"

#include <cmath>

#include "core/error.hpp"

namespace dp {

void require_finite(const double *v, size_t n, const std::string &what) {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i]))
      throw Error(DP_ERR_NOT_FINITE, what + ": element " + std::to_string(i) + " is " +
                                         (std::isnan(v[i]) ? "NaN" : "infinite"));
  }
}

Eigen::Quaterniond quat_from_wxyz(const double *q, const std::string &what) {
  require_finite(q, 4, what);
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(norm - 1.0) > 1e-6)
    throw Error(DP_ERR_BAD_QUATERNION, what + ": quaternion norm is " + std::to_string(norm) +
                                           ", expected 1 (within 1e-6)");
  return Eigen::Quaterniond(q[0] / norm, q[1] / norm, q[2] / norm, q[3] / norm);
}

Isometry pose_from7(const double *p, const std::string &what) {
  require_finite(p, 7, what);
  Isometry T = Isometry::Identity();
  T.linear() = quat_from_wxyz(p + 3, what).toRotationMatrix();
  T.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
  return T;
}

void pose_to7(const Isometry &T, double *out) {
  Eigen::Quaterniond q(T.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  out[0] = T.translation().x();
  out[1] = T.translation().y();
  out[2] = T.translation().z();
  out[3] = q.w();
  out[4] = q.x();
  out[5] = q.y();
  out[6] = q.z();
}

Eigen::Matrix3d rpy_to_matrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d matrix_to_rpy(const Eigen::Matrix3d &R) {
  // atan2 of -sin(pitch) over cos(pitch) keeps full precision near +-pi/2, where asin
  // would lose half the digits.
  const double c = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), c);
  if (c < 1e-12) {
    // Gimbal lock: only yaw -/+ roll is defined; put it all in yaw.
    const double yaw = std::atan2(-R(0, 1), R(1, 1));
    return Eigen::Vector3d(0.0, pitch, yaw);
  }
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0)));
}

void require_rotation(const Eigen::Matrix3d &R, const std::string &what) {
  require_finite(R.data(), 9, what);
  const double orth = (R * R.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orth > 1e-6 || R.determinant() < 0)
    throw Error(DP_ERR_BAD_QUATERNION, what + ": not a rotation matrix (orthonormality error " +
                                           std::to_string(orth) + ", determinant " +
                                           std::to_string(R.determinant()) + ")");
}

}  // namespace dp
