#include "vision/consensus.hpp"

#include <algorithm>
#include <cmath>

namespace dp::vision {

namespace {

// Median per-marker RMS (lower median: with two markers, the better one, so that one
// partly occluded marker does not condemn a camera) of a view at a pose.
double view_rms(const Camera &camera, const MarkerObject &object, const ViewObservation &view,
                const Isometry &world_T_object) {
  CameraCorners cc;
  cc.camera = &camera;
  for (const MarkerObservation &m : view.markers)
    for (int c = 0; c < 4; ++c) {
      cc.object_points.push_back(object.markers[m.marker].corners[c]);
      cc.pixels.push_back(m.corners[c]);
    }
  const std::vector<double> r = corner_residuals({cc}, world_T_object);
  std::vector<double> per;
  for (size_t m = 0; 4 * m + 3 < r.size(); ++m) {
    double s = 0;
    for (size_t c = 0; c < 4; ++c) s += r[4 * m + c] * r[4 * m + c];
    per.push_back(std::sqrt(s / 4));
  }
  if (per.empty()) return HUGE_VAL;
  std::sort(per.begin(), per.end());
  return per[(per.size() - 1) / 2];
}

std::vector<ViewObservation> without(const std::vector<ViewObservation> &views, size_t camera) {
  std::vector<ViewObservation> out;
  for (const ViewObservation &v : views)
    if (v.camera != camera) out.push_back(v);
  return out;
}

// The camera's own fit, and where the camera would have to be for it to agree with
// `others_world_T_object`.
void diagnose(const std::vector<Camera> &cameras, const MarkerObject &object,
              const ViewObservation &view, const Isometry *others_world_T_object,
              const PoseOptions &options, CameraCheck &check) {
  const ObjectEstimate own = estimate_object(cameras, object, {view}, nullptr, options);
  check.own_found = own.found;
  if (!own.found) return;
  check.own_rms_px = own.rms_px;
  if (!others_world_T_object) return;
  const Isometry &given = cameras[view.camera].world_T_camera;
  const Isometry camera_T_object = given.inverse() * own.world_T_object;
  check.has_implied = true;
  check.implied_world_T_camera = *others_world_T_object * camera_T_object.inverse();
}

}  // namespace

ConsensusEstimate estimate_with_consensus(const std::vector<Camera> &cameras,
                                          const MarkerObject &object,
                                          const std::vector<ViewObservation> &views_in,
                                          const Isometry *prior, const PoseOptions &options,
                                          double gate_px) {
  ConsensusEstimate out;
  std::vector<ViewObservation> views;
  for (const ViewObservation &v : views_in)
    if (!v.markers.empty()) views.push_back(v);
  if (views.empty()) return out;
  for (const ViewObservation &v : views) out.checks.push_back(CameraCheck{v.camera});
  auto check_of = [&](size_t camera) -> CameraCheck & {
    return *std::find_if(out.checks.begin(), out.checks.end(),
                         [&](const CameraCheck &c) { return c.camera == camera; });
  };

  std::vector<ViewObservation> active = views;
  ObjectEstimate est;
  bool fits = false;
  while (true) {
    est = estimate_object(cameras, object, active, prior, options);
    if (!est.found) break;
    size_t worst = 0;
    double worst_rms = -1;
    for (size_t i = 0; i < active.size(); ++i) {
      const double r = view_rms(cameras[active[i].camera], object, active[i], est.world_T_object);
      check_of(active[i].camera).rms_px = r;
      if (r > worst_rms) worst_rms = r, worst = i;
    }
    if (worst_rms <= gate_px) {
      fits = true;
      break;
    }
    if (active.size() == 1) break;  // a lone camera whose own fit is beyond the gate
    check_of(active[worst].camera).dropped = true;
    active.erase(active.begin() + static_cast<std::ptrdiff_t>(worst));
  }
  const size_t dropped = views.size() - active.size();
  const bool majority = active.size() > dropped;

  if (fits && majority) {
    out.estimate = est;
    for (CameraCheck &c : out.checks) {
      if (!c.dropped) continue;
      const auto &v = *std::find_if(views.begin(), views.end(),
                                    [&](const ViewObservation &o) { return o.camera == c.camera; });
      c.rms_px = view_rms(cameras[c.camera], object, v, est.world_T_object);
      diagnose(cameras, object, v, &est.world_T_object, options, c);
    }
    return out;
  }

  // Rejected. With several cameras and no majority every camera is a suspect: each is
  // compared with the fused pose of all the others.
  out.rejected = true;
  if (views.size() == 1) {
    diagnose(cameras, object, views[0], nullptr, options, out.checks[0]);
    return out;
  }
  for (CameraCheck &c : out.checks) {
    c.dropped = true;
    const auto &v = *std::find_if(views.begin(), views.end(),
                                  [&](const ViewObservation &o) { return o.camera == c.camera; });
    const ObjectEstimate others =
        estimate_object(cameras, object, without(views, c.camera), prior, options);
    if (others.found) c.rms_px = view_rms(cameras[c.camera], object, v, others.world_T_object);
    diagnose(cameras, object, v, others.found ? &others.world_T_object : nullptr, options, c);
  }
  return out;
}

}  // namespace dp::vision
