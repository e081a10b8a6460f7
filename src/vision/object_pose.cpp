#include "vision/object_pose.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "core/error.hpp"

namespace dp::vision {

namespace {

cv::Mat dist_of(const Camera &c) {
  return c.dist.empty() ? cv::Mat() : cv::Mat(c.dist, true).reshape(1, 1);
}

bool close_poses(const Isometry &a, const Isometry &b) {
  return rotation_distance(a, b) < 0.02 && (a.translation() - b.translation()).norm() < 0.002;
}

// solvePnPGeneric's finite solutions, camera_T_object, for pixels seen through K and dist.
std::vector<Isometry> pnp_solutions(const std::vector<cv::Point3d> &obj,
                                    const std::vector<cv::Point2d> &img, const cv::Matx33d &K,
                                    const cv::Mat &dist, cv::SolvePnPMethod method) {
  std::vector<cv::Mat> rvecs, tvecs;
  try {
    cv::solvePnPGeneric(obj, img, K, dist, rvecs, tvecs, false, method);
  } catch (const cv::Exception &) {
    return {};  // degenerate geometry (e.g. collinear corners): no candidate from here
  }
  std::vector<Isometry> out;
  for (size_t i = 0; i < rvecs.size(); ++i) {
    cv::Mat r, t;
    rvecs[i].convertTo(r, CV_64F);
    tvecs[i].convertTo(t, CV_64F);
    if (cv::checkRange(r) && cv::checkRange(t)) out.push_back(isometry_from_rvec_tvec(r, t));
  }
  return out;
}

// RMS reprojection error (px) of camera_T_object; HUGE_VAL with a point behind the camera.
double reprojection_rms(const Camera &camera, const std::vector<cv::Point3d> &obj,
                        const std::vector<cv::Point2d> &img, const Isometry &camera_T_object) {
  std::vector<Eigen::Vector3d> pc;
  for (const cv::Point3d &p : obj) {
    pc.push_back(camera_T_object * Eigen::Vector3d(p.x, p.y, p.z));
    if (pc.back().z() <= 1e-9) return HUGE_VAL;
  }
  const std::vector<Eigen::Vector2d> px = project(camera, pc);
  double s = 0;
  for (size_t i = 0; i < px.size(); ++i)
    s += (px[i] - Eigen::Vector2d(img[i].x, img[i].y)).squaredNorm();
  const double rms = std::sqrt(s / static_cast<double>(px.size()));
  return std::isfinite(rms) ? rms : HUGE_VAL;
}

// OpenCV 4.6's IPPE hands its poses out as rotation vectors, which it derives wrongly
// within about 1e-6 rad of a half turn: a marker squarely facing the camera (a half turn
// about an axis in the image plane; exactly what a drawn or rendered test image gives)
// comes back unrotated, tens of pixels off, or as NaN. When the best IPPE fit is poor,
// SQPnP (a global solver for any 4 or more points, planar ones included, exact there) is
// asked too and its pose ranked with the others.
constexpr double kPoorFitPx = 0.5;

}  // namespace

std::vector<Isometry> pnp_candidates(const Camera &camera, const std::vector<cv::Point3d> &obj,
                                     const std::vector<cv::Point2d> &img, int pnp_method) {
  const auto method = static_cast<cv::SolvePnPMethod>(pnp_method);
  const cv::Mat dist = dist_of(camera);
  std::vector<std::pair<double, Isometry>> sols;
  for (const Isometry &T : pnp_solutions(obj, img, camera.K, dist, method))
    sols.emplace_back(reprojection_rms(camera, obj, img, T), T);
  auto by_error = [](const auto &a, const auto &b) { return a.first < b.first; };
  std::stable_sort(sols.begin(), sols.end(), by_error);
  if (method != cv::SOLVEPNP_SQPNP && (sols.empty() || !(sols.front().first <= kPoorFitPx))) {
    for (const Isometry &T : pnp_solutions(obj, img, camera.K, dist, cv::SOLVEPNP_SQPNP)) {
      const bool known = std::any_of(sols.begin(), sols.end(),
                                     [&](const auto &s) { return close_poses(s.second, T); });
      if (!known) sols.emplace_back(reprojection_rms(camera, obj, img, T), T);
    }
    std::stable_sort(sols.begin(), sols.end(), by_error);
  }
  std::vector<Isometry> out;
  for (auto &s : sols) out.push_back(s.second);
  return out;
}

namespace {

// Camera-side corners of one view, for refine_pose.
CameraCorners corners_of(const Camera &camera, const MarkerObject &object,
                         const std::vector<MarkerObservation> &markers) {
  CameraCorners cc;
  cc.camera = &camera;
  for (const MarkerObservation &m : markers)
    for (int c = 0; c < 4; ++c) {
      cc.object_points.push_back(object.markers[m.marker].corners[c]);
      cc.pixels.push_back(m.corners[c]);
    }
  return cc;
}

std::vector<CameraCorners> all_corners(const std::vector<Camera> &cameras,
                                       const MarkerObject &object,
                                       const std::vector<ViewObservation> &views) {
  std::vector<CameraCorners> out;
  for (const ViewObservation &v : views)
    if (!v.markers.empty()) out.push_back(corners_of(cameras[v.camera], object, v.markers));
  return out;
}

// Per-marker RMS (px) at a pose, keyed by (view, marker position in the view).
std::vector<std::vector<double>> marker_rms(const std::vector<CameraCorners> &corners,
                                            const Isometry &T) {
  std::vector<std::vector<double>> out;
  for (const CameraCorners &cc : corners) {
    const std::vector<double> r = corner_residuals({cc}, T);
    std::vector<double> per;
    for (size_t m = 0; 4 * m < r.size(); ++m) {
      double s = 0;
      for (size_t c = 0; c < 4; ++c) s += r[4 * m + c] * r[4 * m + c];
      per.push_back(std::sqrt(s / 4));
    }
    out.push_back(per);
  }
  return out;
}

// Refines every seed over all views; distinct results, lowest cost first.
std::vector<RefinedPose> refine_all(const std::vector<CameraCorners> &corners,
                                    const std::vector<Isometry> &seeds,
                                    const RefineOptions &options) {
  std::vector<RefinedPose> results;
  for (const Isometry &s : seeds) {
    RefinedPose r = refine_pose(corners, s, options);
    if (r.behind) continue;
    const bool dup = std::any_of(results.begin(), results.end(), [&](const RefinedPose &o) {
      return close_poses(o.world_T_object, r.world_T_object);
    });
    if (!dup) results.push_back(r);
  }
  std::stable_sort(results.begin(), results.end(),
                   [](const RefinedPose &a, const RefinedPose &b) { return a.cost < b.cost; });
  return results;
}

}  // namespace

double rotation_distance(const Isometry &a, const Isometry &b) {
  // atan2 of the quaternion keeps full precision near 0, where acos(trace) loses half.
  const Eigen::Quaterniond q(a.linear().transpose() * b.linear());
  return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w()));
}

std::vector<Isometry> view_candidates(const Camera &camera, const MarkerObject &object,
                                      const std::vector<MarkerObservation> &markers) {
  if (markers.empty()) return {};
  std::vector<cv::Point2d> img;
  for (const auto &m : markers)
    for (const auto &c : m.corners) img.emplace_back(c.x(), c.y());
  if (markers.size() == 1) {
    // IPPE_SQUARE wants the corners in the marker's own frame, in detectMarkers' order.
    const Marker &mk = object.markers[markers[0].marker];
    std::vector<cv::Point3d> obj;
    for (const auto &p : marker_corners(mk.side)) obj.emplace_back(p.x(), p.y(), p.z());
    std::vector<Isometry> out;
    for (const Isometry &camera_T_marker :
         pnp_candidates(camera, obj, img, cv::SOLVEPNP_IPPE_SQUARE))
      out.push_back(camera_T_marker * mk.object_T_marker.inverse());
    return out;
  }
  std::vector<cv::Point3d> obj;
  for (const auto &m : markers)
    for (const auto &p : object.markers[m.marker].corners) obj.emplace_back(p.x(), p.y(), p.z());
  // Coplanar markers keep the two-fold ambiguity of a plane; IPPE returns both.
  bool coplanar = object.planar;
  if (!coplanar) {
    const Marker &first = object.markers[markers[0].marker];
    const Eigen::Vector3d n = first.object_T_marker.linear().col(2),
                          c = first.object_T_marker.translation();
    double worst = 0;
    for (const auto &p : obj)
      worst = std::max(worst, std::abs(n.dot(Eigen::Vector3d(p.x, p.y, p.z) - c)));
    coplanar = worst <= 1e-6 + 1e-4 * first.side;
  }
  std::vector<Isometry> out =
      pnp_candidates(camera, obj, img, coplanar ? cv::SOLVEPNP_IPPE : cv::SOLVEPNP_SQPNP);
  if (out.empty() && !coplanar) out = pnp_candidates(camera, obj, img, cv::SOLVEPNP_EPNP);
  return out;
}

ObjectEstimate estimate_object(const std::vector<Camera> &cameras, const MarkerObject &object,
                               const std::vector<ViewObservation> &views_in, const Isometry *prior,
                               const PoseOptions &options) {
  ObjectEstimate est;
  std::vector<ViewObservation> views;
  for (const ViewObservation &v : views_in) {
    require(v.camera < cameras.size(), DP_ERR_INTERNAL,
            "estimate_object: camera index out of range");
    if (!v.markers.empty()) views.push_back(v);
  }
  if (views.empty()) return est;

  for (int round = 0; round < 2; ++round) {
    const std::vector<CameraCorners> corners = all_corners(cameras, object, views);
    std::vector<Isometry> seeds;
    for (const ViewObservation &v : views)
      for (const Isometry &camera_T_object : view_candidates(cameras[v.camera], object, v.markers))
        seeds.push_back(cameras[v.camera].world_T_camera * camera_T_object);
    if (prior) seeds.push_back(*prior);
    const std::vector<RefinedPose> results = refine_all(corners, seeds, options.refine);
    if (results.empty()) return est;

    // The best fit, unless a clearly different pose fits almost as well: then the one
    // nearer the prior.
    size_t chosen = 0;
    bool ambiguous = false;
    for (size_t i = 1; i < results.size(); ++i) {
      if (rotation_distance(results[i].world_T_object, results[0].world_T_object) < 0.05) continue;
      const double limit = std::max(options.ambiguity_ratio * results[0].rms_px,
                                    results[0].rms_px + options.ambiguity_gap_px);
      if (results[i].rms_px > limit) continue;
      ambiguous = true;
      if (prior && rotation_distance(results[i].world_T_object, *prior) <
                       rotation_distance(results[chosen].world_T_object, *prior))
        chosen = i;
    }
    const RefinedPose &best = results[chosen];

    // Drop markers that do not fit (partly occluded, misread) and solve again once.
    if (round == 0) {
      const auto rms = marker_rms(corners, best.world_T_object);
      std::vector<ViewObservation> kept;
      int dropped = 0, remaining = 0;
      for (size_t v = 0; v < views.size(); ++v) {
        ViewObservation k{views[v].camera, {}};
        for (size_t m = 0; m < views[v].markers.size(); ++m) {
          if (rms[v][m] > options.outlier_marker_px)
            ++dropped;
          else
            k.markers.push_back(views[v].markers[m]), ++remaining;
        }
        if (!k.markers.empty()) kept.push_back(k);
      }
      if (dropped > 0 && remaining > 0) {
        views = kept;
        est.rejected_markers = dropped;
        continue;
      }
    }

    est.found = true;
    est.world_T_object = best.world_T_object;
    est.rms_px = best.rms_px;
    est.cameras = static_cast<int>(views.size());
    for (const ViewObservation &v : views) est.markers += static_cast<int>(v.markers.size());
    est.corners = static_cast<int>(best.corners);
    est.ambiguous = ambiguous;
    est.sigma_position_m = best.sigma_position_m;
    est.sigma_rotation_rad = best.sigma_rotation_rad;
    const double ratio = best.rms_px / options.refine.huber_px;
    est.confidence = static_cast<double>(best.inliers) / static_cast<double>(best.corners) /
                     (1.0 + ratio * ratio) * (ambiguous ? 0.5 : 1.0);
    return est;
  }
  return est;
}

}  // namespace dp::vision
