#include "vision/fusion.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>

#include "core/error.hpp"

namespace dp::vision {

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kBehindPenalty = 1e6;  // cost of a point behind a camera, per point

double huber(double e, double d) { return e <= d ? 0.5 * e * e : d * (e - 0.5 * d); }

Eigen::Matrix3d skew(const Eigen::Vector3d &v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// T * (Exp(w), v): the body-frame retraction the Jacobians below are written for.
Isometry retract(const Isometry &T, const Vec6 &delta) {
  Isometry out = T;
  const Eigen::Vector3d v = delta.head<3>(), w = delta.tail<3>();
  const double angle = w.norm();
  const Eigen::Matrix3d dR = angle > 1e-15 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix()
                                           : Eigen::Matrix3d::Identity();
  out.linear() = T.linear() * dR;
  out.translation() = T.translation() + T.linear() * v;
  // Re-orthonormalise so that rounding never accumulates over many frames.
  out.linear() = Eigen::Quaterniond(out.linear()).normalized().toRotationMatrix();
  return out;
}

struct Linearisation {
  Mat6 H = Mat6::Zero();  // weighted J^T J
  Vec6 g = Vec6::Zero();  // weighted J^T r
  double cost = 0, sum_sq = 0, weighted_sq = 0;
  size_t n = 0, inliers = 0, behind = 0;
};

// Residuals, Huber weights (IRLS) and normal equations at T.
Linearisation linearise(const std::vector<CameraCorners> &views, const Isometry &T, double delta,
                        bool with_jacobians) {
  Linearisation L;
  std::vector<double> jac;
  for (const CameraCorners &v : views) {
    const Isometry camera_T_object = v.camera->world_T_camera.inverse() * T;
    const Eigen::Matrix3d R_co = camera_T_object.linear();
    std::vector<Eigen::Vector3d> pc(v.object_points.size());
    for (size_t i = 0; i < pc.size(); ++i) pc[i] = camera_T_object * v.object_points[i];
    const auto px = with_jacobians ? project(*v.camera, pc, jac) : project(*v.camera, pc);
    for (size_t i = 0; i < pc.size(); ++i) {
      ++L.n;
      if (pc[i].z() <= 1e-6) {
        ++L.behind;
        L.cost += kBehindPenalty;
        continue;
      }
      const Eigen::Vector2d r = px[i] - v.pixels[i];
      const double e = r.norm();
      L.sum_sq += e * e;
      L.cost += huber(e, delta);
      if (e <= 3 * delta) ++L.inliers;
      const double w = e <= delta ? 1.0 : delta / e;
      L.weighted_sq += w * e * e;
      if (!with_jacobians) continue;
      const Eigen::Map<const Eigen::Matrix<double, 2, 3, Eigen::RowMajor>> dpx(&jac[6 * i]);
      Eigen::Matrix<double, 3, 6> dpc;
      dpc.leftCols<3>() = R_co;
      dpc.rightCols<3>() = -R_co * skew(v.object_points[i]);
      const Eigen::Matrix<double, 2, 6> J = dpx * dpc;
      L.H.noalias() += w * J.transpose() * J;
      L.g.noalias() += w * J.transpose() * r;
    }
  }
  return L;
}

}  // namespace

std::vector<double> corner_residuals(const std::vector<CameraCorners> &views,
                                     const Isometry &world_T_object) {
  std::vector<double> out;
  for (const CameraCorners &v : views) {
    const Isometry camera_T_object = v.camera->world_T_camera.inverse() * world_T_object;
    std::vector<Eigen::Vector3d> pc(v.object_points.size());
    for (size_t i = 0; i < pc.size(); ++i) pc[i] = camera_T_object * v.object_points[i];
    const auto px = project(*v.camera, pc);
    for (size_t i = 0; i < pc.size(); ++i)
      out.push_back(pc[i].z() <= 1e-6 ? HUGE_VAL : (px[i] - v.pixels[i]).norm());
  }
  return out;
}

RefinedPose refine_pose(const std::vector<CameraCorners> &views, const Isometry &seed,
                        const RefineOptions &options) {
  size_t total = 0;
  for (const CameraCorners &v : views) {
    require(v.camera && v.object_points.size() == v.pixels.size(), DP_ERR_INTERNAL,
            "refine_pose: a view without camera or with mismatched point counts");
    total += v.pixels.size();
  }
  require(total >= 4, DP_ERR_INVALID_ARGUMENT,
          "a pose needs at least 4 corners, got " + std::to_string(total));
  require(options.huber_px > 0 && options.max_iterations >= 1, DP_ERR_OUT_OF_RANGE,
          "refine options: huber_px must be > 0 and max_iterations >= 1");

  Isometry T = seed;
  Linearisation L = linearise(views, T, options.huber_px, true);
  double lambda = 1e-6;
  int it = 0;
  for (; it < options.max_iterations && L.behind == 0; ++it) {
    bool accepted = false;
    Vec6 step = Vec6::Zero();
    const double before = L.cost;
    for (int attempt = 0; attempt < 10 && !accepted; ++attempt) {
      Mat6 A = L.H;
      A.diagonal() += lambda * (L.H.diagonal().array() + 1e-12).matrix();
      step = A.ldlt().solve(-L.g);
      if (!step.allFinite()) break;
      const Isometry candidate = retract(T, step);
      Linearisation next = linearise(views, candidate, options.huber_px, true);
      if (next.cost <= L.cost) {
        T = candidate;
        L = std::move(next);
        lambda = std::max(1e-9, lambda * 0.1);
        accepted = true;
      } else {
        lambda *= 10;
      }
    }
    // Converged: the update moves points by 10 nm / 10 nrad (Gauss-Newton's next step
    // would be ~1e-16), or the cost no longer changes.
    if (!accepted || step.norm() < 1e-8 || before - L.cost <= 1e-14 * before) break;
  }

  RefinedPose out;
  out.world_T_object = T;
  out.corners = L.n;
  out.inliers = L.inliers;
  out.cost = L.cost;
  out.behind = L.behind > 0;
  out.iterations = it;
  const size_t visible = L.n - L.behind;
  out.rms_px = visible ? std::sqrt(L.sum_sq / static_cast<double>(visible)) : HUGE_VAL;
  const double dof = std::max<double>(1.0, 2.0 * static_cast<double>(visible) - 6.0);
  const double sigma2 = std::max(L.weighted_sq / dof, 0.01);
  const Mat6 cov = L.H.ldlt().solve(Mat6::Identity()) * sigma2;
  if (cov.allFinite()) {
    out.sigma_position_m = std::sqrt(std::max(0.0, cov.topLeftCorner<3, 3>().trace()));
    out.sigma_rotation_rad = std::sqrt(std::max(0.0, cov.bottomRightCorner<3, 3>().trace()));
  } else {
    out.sigma_position_m = out.sigma_rotation_rad = HUGE_VAL;
  }
  return out;
}

}  // namespace dp::vision
