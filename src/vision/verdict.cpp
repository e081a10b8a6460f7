// Tracker::check_consistency: the capture's verdict on the rig and the layout, with
// the likely cause of what went wrong in words a user can act on.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "vision/tracker.hpp"

namespace dp::vision {

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string fmt(const char *f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

std::string pose_text(const Isometry &T) {
  double p[7];
  pose_to7(T, p);
  char buf[160];
  std::snprintf(buf, sizeof buf, "xyz [%.4f, %.4f, %.4f] quat_wxyz [%.4f, %.4f, %.4f, %.4f]", p[0],
                p[1], p[2], p[3], p[4], p[5], p[6]);
  return buf;
}

// The implied pose nearest the per-axis median position (robust to a few outliers).
Isometry central(const std::vector<Isometry> &poses) {
  Eigen::Vector3d m;
  for (int a = 0; a < 3; ++a) {
    std::vector<double> v;
    for (const Isometry &T : poses) v.push_back(T.translation()[a]);
    m[a] = median(v);
  }
  return *std::min_element(poses.begin(), poses.end(), [&](const Isometry &x, const Isometry &y) {
    return (x.translation() - m).norm() < (y.translation() - m).norm();
  });
}

// Median position and rotation distance of the poses to T.
std::pair<double, double> median_distance(const std::vector<Isometry> &poses, const Isometry &T) {
  std::vector<double> dt, dr;
  for (const Isometry &P : poses) {
    dt.push_back((P.translation() - T.translation()).norm());
    dr.push_back(rotation_distance(P, T));
  }
  return {median(dt), median(dr)};
}

// The likely cause for a camera that disagrees with the others; "" when no pattern fits.
std::string extrinsic_cause(const Camera &camera, const CameraStats &s) {
  if (s.implied_world_T_camera.empty()) return "";
  const Isometry &given = camera.world_T_camera;
  const auto inverted = median_distance(s.implied_world_T_camera, given.inverse());
  if (inverted.first < 0.02 && inverted.second < 3 * kDeg)
    return "its world_T_camera looks inverted (camera_T_world given): the other cameras put it at "
           "the inverse "
           "of the given pose; invert it in the rig file";
  const Isometry at = central(s.implied_world_T_camera);
  const auto spread = median_distance(s.implied_world_T_camera, at);
  if (spread.first > 0.01 || spread.second > 2 * kDeg) return "";
  // A consistent pose elsewhere: the extrinsic is wrong. Scaled positions: units.
  const double ratio = given.translation().norm() / std::max(1e-9, at.translation().norm());
  if (rotation_distance(given, at) < 3 * kDeg)
    for (const auto &[factor, unit] : {std::pair<double, const char *>{1000, "mm"}, {100, "cm"}})
      if (std::abs(ratio / factor - 1) < 0.1)
        return std::string("its world_T_camera position is ") + fmt("%.0f", factor) +
               " times the one the other cameras imply: a position in " + unit +
               " in a rig whose \"units\" is m?";
  return "its world_T_camera is wrong: the other cameras put it at " + pose_text(at) + " (given " +
         pose_text(given) + "); recalibrate the rig or use that pose";
}

std::string camera_problem(const Camera &camera, const CameraStats &s, double gate_px) {
  std::string head, cause;
  const double own = median(s.own_rms_px);
  if (s.compared >= 2 && 2 * s.disagreed > s.compared) {
    head = camera.name + " disagrees with the other cameras in " + std::to_string(s.disagreed) +
           " of " + std::to_string(s.compared) + " sightings (median RMS " +
           fmt("%.1f", median(s.disagree_rms_px)) + " px at their pose, gate " +
           fmt("%g", gate_px) + " px)";
    cause = extrinsic_cause(camera, s);
    if (cause.empty() && !s.own_rms_px.empty() && own > gate_px)
      cause = "its own markers do not fit one pose either (median RMS " + fmt("%.1f", own) +
              " px): its intrinsics are likely wrong (another camera's calibration file, or one "
              "made at another "
              "resolution)";
    if (cause.empty())
      cause =
          "where its view puts the objects varies from frame to frame relative to the others: "
          "check its "
          "intrinsics (calibration file), its world_T_camera, and that its frames are of this "
          "recording and in "
          "sync with the others";
  } else if (s.lone >= 2 && 2 * s.lone_rejected > s.lone) {
    head = camera.name + "'s markers fit no single pose in " + std::to_string(s.lone_rejected) +
           " of " + std::to_string(s.lone) + " sightings (median RMS " + fmt("%.1f", own) +
           " px, gate " + fmt("%g", gate_px) + " px)";
    cause = "its intrinsics (calibration file) or the marker layout are likely wrong";
  } else {
    return "";
  }
  return head + ": " + cause;
}

std::string units_problem(const MarkerObject &object, const ImplausibleMarkers &b,
                          const Camera &camera, double max_m) {
  if (b.count == 0 || 2 * b.count <= b.sightings) return "";
  std::string cause;
  if (b.distance_m > max_m) {
    for (const auto &[factor, unit] : {std::pair<double, const char *>{1000, "mm"}, {100, "cm"}})
      if (cause.empty() && b.distance_m / factor <= max_m)
        cause = std::string("the layout's sides are likely in ") + unit +
                " in a file whose \"units\" is m (add \"units\": \"" + unit + "\")";
    if (cause.empty()) cause = "the side is far too large for its image";
  } else {
    cause =
        "the side is far too small for its image: metres in a file whose \"units\" is mm or cm?";
  }
  return "object '" + object.name + "': marker " + std::to_string(b.id) + " (side " +
         fmt("%g", b.side_m) + " m) is " + fmt("%.0f", b.width_px) + " px wide in " + camera.name +
         ", which puts it " + fmt("%.3g", b.distance_m) +
         " m from the camera (plausible: " + fmt("%g", kMinMarkerDistance) + " to " +
         fmt("%g", max_m) + " m, max_marker_distance_m); " + std::to_string(b.count) + " of " +
         std::to_string(b.sightings) + " marker sightings were implausible: " + cause;
}

}  // namespace

void Tracker::check_consistency() const {
  std::vector<std::string> problems;
  for (size_t o = 0; o < layout_.objects.size(); ++o) {
    const ImplausibleMarkers &b = implausible_[o];
    const std::string p =
        units_problem(layout_.objects[o], b, cameras_[b.camera], options_.max_marker_distance_m);
    if (!p.empty()) problems.push_back(p);
  }
  // Wrong units also make every camera disagree: name the units, not the cameras.
  if (problems.empty())
    for (size_t c = 0; c < cameras_.size(); ++c) {
      const std::string p = camera_problem(cameras_[c], stats_[c], options_.reprojection_gate_px);
      if (!p.empty()) problems.push_back(p);
    }
  if (problems.empty()) return;
  // A specific cause first: with two cameras, the other one disagrees too, with it only.
  std::stable_partition(problems.begin(), problems.end(), [](const std::string &p) {
    return p.find("inverted") != std::string::npos || p.find("times the one") != std::string::npos;
  });
  std::string msg;
  for (const std::string &p : problems) msg += (msg.empty() ? "" : "; ") + p;
  throw Error(DP_ERR_INCONSISTENT, msg);
}

}  // namespace dp::vision
