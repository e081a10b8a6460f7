// Independent re-checking of planned paths, sharing no code with the planner: poses at
// most step_m / step_rad apart on every edge, position linear, rotation as
// R0 exp(t log(R0^T R1)) through Eigen::AngleAxis (the planner uses quaternion slerp).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace dp::test {

using Path = std::vector<Eigen::Isometry3d>;

inline Eigen::Isometry3d along(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b, double t) {
  const Eigen::AngleAxisd rel(a.linear().transpose() * b.linear());
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = a.linear() * Eigen::AngleAxisd(t * rel.angle(), rel.axis()).toRotationMatrix();
  T.translation() = (1 - t) * a.translation() + t * b.translation();
  return T;
}

inline double rotation_angle(const Eigen::Isometry3d &a, const Eigen::Isometry3d &b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// Empty string if valid, else what failed.
inline std::string recheck(const Path &path,
                           const std::function<bool(const Eigen::Isometry3d &)> &valid,
                           double step_m, double step_rad) {
  if (path.empty()) return "empty path";
  if (!valid(path[0])) return "pose 0 invalid";
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double dt = (path[i + 1].translation() - path[i].translation()).norm();
    const double dr = rotation_angle(path[i], path[i + 1]);
    const int n = std::max(
        {1, static_cast<int>(std::ceil(dt / step_m)), static_cast<int>(std::ceil(dr / step_rad))});
    for (int k = 1; k <= n; ++k) {
      if (!valid(along(path[i], path[i + 1], static_cast<double>(k) / n))) {
        std::ostringstream m;
        m << "edge " << i << " invalid at " << k << "/" << n;
        return m.str();
      }
    }
  }
  return "";
}

inline bool same_bits(const Path &a, const Path &b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::memcmp(a[i].matrix().data(), b[i].matrix().data(), sizeof(double) * 16) != 0)
      return false;
  return true;
}

}  // namespace dp::test
