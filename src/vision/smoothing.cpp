#include "vision/smoothing.hpp"

#include <cmath>

namespace dp::vision {

std::vector<Isometry> smooth_poses(const std::vector<double> &times,
                                   const std::vector<Isometry> &poses, double sigma_s) {
  if (sigma_s <= 0 || poses.size() < 2) return poses;
  std::vector<Isometry> out(poses.size());
  const double reach = 3 * sigma_s;
  size_t lo = 0;
  for (size_t i = 0; i < poses.size(); ++i) {
    while (times[lo] < times[i] - reach) ++lo;
    const Eigen::Quaterniond qi(poses[i].linear());
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Vector4d q = Eigen::Vector4d::Zero();
    double wsum = 0;
    for (size_t k = lo; k < poses.size() && times[k] <= times[i] + reach; ++k) {
      const double u = (times[k] - times[i]) / sigma_s;
      const double w = std::exp(-0.5 * u * u);
      Eigen::Quaterniond qk(poses[k].linear());
      if (qk.dot(qi) < 0) qk.coeffs() = -qk.coeffs();
      p += w * poses[k].translation();
      q += w * qk.coeffs();
      wsum += w;
    }
    Isometry T = Isometry::Identity();
    T.translation() = p / wsum;
    T.linear() = Eigen::Quaterniond(q / q.norm()).toRotationMatrix();
    out[i] = T;
  }
  return out;
}

}  // namespace dp::vision
