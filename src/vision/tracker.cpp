#include "vision/tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "vision/image_input.hpp"
#include "vision/smoothing.hpp"

namespace dp::vision {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

}  // namespace

Tracker::Tracker(std::vector<Camera> cameras, MarkerLayout layout, const TrackerOptions &options)
    : cameras_(std::move(cameras)), layout_(std::move(layout)), options_(options) {
  require(!cameras_.empty(), DP_ERR_INVALID_ARGUMENT, "a tracker needs at least one camera");
  require(cameras_.size() <= kMaxCameras, DP_ERR_OUT_OF_RANGE,
          std::to_string(cameras_.size()) + " cameras; a tracker takes 1.." +
              std::to_string(kMaxCameras));
  for (const Camera &c : cameras_) validate_camera(c);
  require(!layout_.objects.empty() && !layout_.dictionaries.empty(), DP_ERR_INVALID_ARGUMENT,
          "a tracker needs a marker layout with at least one object");
  require(std::isfinite(options_.sync_tolerance_s) && options_.sync_tolerance_s >= 0,
          DP_ERR_OUT_OF_RANGE, "sync_tolerance_s must be finite and >= 0");
  require(std::isfinite(options_.reprojection_gate_px) && options_.reprojection_gate_px > 0,
          DP_ERR_OUT_OF_RANGE, "reprojection_gate_px must be finite and > 0");
  require(std::isfinite(options_.max_marker_distance_m) &&
              options_.max_marker_distance_m > kMinMarkerDistance,
          DP_ERR_OUT_OF_RANGE,
          "max_marker_distance_m must be finite and > " + num(kMinMarkerDistance) + " m");
  for (size_t c = 0; c < cameras_.size(); ++c) {
    detectors_.emplace_back();
    for (const Dictionary &d : layout_.dictionaries)
      detectors_.back().emplace_back(d, options_.detector);
  }
  sightings_.assign(cameras_.size(), std::vector<size_t>(layout_.objects.size(), 0));
  last_detections_.resize(cameras_.size());
  stats_.resize(cameras_.size());
  implausible_.resize(layout_.objects.size());
}

void Tracker::push_frame(size_t camera, double t, const cv::Mat &image) {
  require(camera < cameras_.size(), DP_ERR_OUT_OF_RANGE,
          "camera index " + std::to_string(camera) + " >= camera count " +
              std::to_string(cameras_.size()));
  require(std::isfinite(t), DP_ERR_NOT_FINITE,
          "frame time of camera " + std::to_string(camera) + " is not finite");
  const std::string what = "image of camera " + std::to_string(camera) + " at t = " + num(t);
  const cv::Mat gray = to_gray(image, what);
  require_image_size(cameras_[camera], gray.size(), what);
  const double tol = options_.sync_tolerance_s;
  const bool joins = pending_.open && t <= pending_.t + tol;
  if (pending_.open) {
    require(t >= pending_.t - tol, DP_ERR_BAD_TIMESTAMPS,
            what + " is earlier than the open frame at t = " + num(pending_.t));
    if (joins)
      for (size_t c : pending_.cameras)
        require(c != camera, DP_ERR_BAD_TIMESTAMPS,
                what + ": camera " + std::to_string(camera) +
                    " already has an image in the frame at t = " + num(pending_.t) +
                    " (times closer than sync_tolerance_s = " + num(tol) + ")");
  } else {
    require(t > last_closed_t_ + tol, DP_ERR_BAD_TIMESTAMPS,
            what + " is not later than the previous frame at t = " + num(last_closed_t_));
  }

  // Detection first: if it throws, nothing has changed.
  std::vector<MarkerDetection> all;
  std::vector<std::pair<size_t, std::vector<MarkerDetection>>> per_dict;
  for (size_t d = 0; d < layout_.dictionaries.size(); ++d) {
    auto found = detectors_[camera][d].detect(gray);
    all.insert(all.end(), found.begin(), found.end());
    per_dict.emplace_back(d, std::move(found));
  }

  if (pending_.open && !joins) close_frame();
  if (!pending_.open) {
    pending_ = Pending();
    pending_.open = true;
    pending_.t = t;
    pending_.views.assign(layout_.objects.size(), {});
  }
  pending_.cameras.push_back(camera);
  pending_.markers += all.size();
  ++stats_[camera].images;
  std::vector<ViewObservation> views(layout_.objects.size());
  for (auto &v : views) v.camera = camera;
  for (const auto &[d, found] : per_dict)
    for (const MarkerDetection &m : found) {
      const auto it = layout_.by_id.find({d, m.id});
      if (it == layout_.by_id.end()) continue;  // a marker of no object: ignored
      // Two markers with one layout id in one image: which is the object's is unknown.
      const auto copies = std::count_if(found.begin(), found.end(),
                                        [&](const MarkerDetection &o) { return o.id == m.id; });
      if (copies > 1) continue;
      const size_t object = it->second.first;
      const Marker &marker = layout_.objects[object].markers[it->second.second];
      // The distance its side and pixel size imply: far outside a cell's means wrong
      // units in the layout, and a pose from it would be garbage.
      double width = 0;
      for (int c = 0; c < 4; ++c) width += 0.25 * cv::norm(m.corners[c] - m.corners[(c + 1) % 4]);
      const double distance = width > 0 ? cameras_[camera].K(0, 0) * marker.side / width : HUGE_VAL;
      ImplausibleMarkers &bad = implausible_[object];
      ++bad.sightings;
      if (!(distance >= kMinMarkerDistance && distance <= options_.max_marker_distance_m)) {
        if (bad.count++ == 0)
          bad.id = m.id, bad.camera = camera, bad.side_m = marker.side, bad.width_px = width,
          bad.distance_m = distance;
        ++stats_[camera].implausible;
        continue;
      }
      MarkerObservation obs;
      obs.marker = it->second.second;
      obs.refined = m.refined;
      for (int c = 0; c < 4; ++c) obs.corners[c] = {m.corners[c].x, m.corners[c].y};
      views[it->second.first].markers.push_back(obs);
    }
  for (size_t o = 0; o < views.size(); ++o)
    if (!views[o].markers.empty()) {
      pending_.views[o].push_back(views[o]);
      ++sightings_[camera][o];
    }
  last_detections_[camera] = std::move(all);
}

void Tracker::push_image_file(size_t camera, double t, const std::string &path) {
  push_frame(camera, t, load_gray_image(path));
}

void Tracker::flush() {
  if (pending_.open) close_frame();
}

void Tracker::close_frame() {
  FrameResult r;
  r.t = pending_.t;
  r.cameras = pending_.cameras;
  r.markers_detected = pending_.markers;
  for (size_t o = 0; o < layout_.objects.size(); ++o) {
    // Unrefined corners (grazing views, where edge fitting refuses) are ~1-2 px off:
    // used only when nothing better saw the object.
    auto &views = pending_.views[o];
    const bool any_refined = std::any_of(views.begin(), views.end(), [](const ViewObservation &v) {
      return std::any_of(v.markers.begin(), v.markers.end(),
                         [](const MarkerObservation &m) { return m.refined; });
    });
    if (any_refined)
      for (auto &v : views)
        v.markers.erase(std::remove_if(v.markers.begin(), v.markers.end(),
                                       [](const MarkerObservation &m) { return !m.refined; }),
                        v.markers.end());
    // The most recent pose of this object, if recent enough to break an ambiguity.
    const Isometry *prior = nullptr;
    const size_t n = frames_.size();
    for (size_t k = 0; k < n && k < static_cast<size_t>(options_.prior_max_age); ++k)
      if (frames_[n - 1 - k].objects[o].found) {
        prior = &frames_[n - 1 - k].objects[o].world_T_object;
        break;
      }
    ConsensusEstimate ce = estimate_with_consensus(cameras_, layout_.objects[o], views, prior,
                                                   options_.pose, options_.reprojection_gate_px);
    record(ce);
    r.objects.push_back(ce.estimate);
    r.quality.push_back(ObjectQuality{std::move(ce.checks), ce.rejected});
  }
  frames_.push_back(std::move(r));
  last_closed_t_ = pending_.t;
  pending_ = Pending();
}

void Tracker::record(const ConsensusEstimate &ce) {
  constexpr size_t kKeep = 256;  // samples kept per camera for the diagnosis
  for (const CameraCheck &c : ce.checks) {
    CameraStats &s = stats_[c.camera];
    if (ce.checks.size() == 1) {
      ++s.lone;
      if (!ce.rejected) continue;
      ++s.lone_rejected;
    } else {
      ++s.compared;
      if (!c.dropped) continue;
      ++s.disagreed;
      if (s.disagree_rms_px.size() < kKeep) s.disagree_rms_px.push_back(c.rms_px);
      if (c.has_implied && s.implied_world_T_camera.size() < kKeep)
        s.implied_world_T_camera.push_back(c.implied_world_T_camera);
    }
    if (c.own_found && s.own_rms_px.size() < kKeep) s.own_rms_px.push_back(c.own_rms_px);
  }
}

RelativePoses Tracker::relative_poses(const std::string &moving, const std::string &fixed,
                                      double smoothing_sigma_s) const {
  const size_t m = layout_.object_index(moving), f = layout_.object_index(fixed);
  require(m != f, DP_ERR_INVALID_ARGUMENT,
          "the moving and the fixed object are both '" + moving +
              "': a part relative to itself is the identity");
  require(std::isfinite(smoothing_sigma_s) && smoothing_sigma_s >= 0, DP_ERR_OUT_OF_RANGE,
          "smoothing sigma must be finite and >= 0 s");
  RelativePoses out;
  for (size_t i = 0; i < frames_.size(); ++i) {
    const ObjectEstimate &a = frames_[i].objects[m], &b = frames_[i].objects[f];
    if (!a.found || !b.found) {
      ++out.missing;
      continue;
    }
    out.times.push_back(frames_[i].t);
    out.fixed_T_moving.push_back(b.world_T_object.inverse() * a.world_T_object);
    out.frames.push_back(i);
    out.confidence.push_back(std::min(a.confidence, b.confidence));
  }
  out.fixed_T_moving = smooth_poses(out.times, out.fixed_T_moving, smoothing_sigma_s);
  return out;
}

Demo Tracker::demo(const std::string &moving, const std::string &fixed,
                   double smoothing_sigma_s) const {
  const RelativePoses rel = relative_poses(moving, fixed, smoothing_sigma_s);
  if (rel.times.size() < 2) {
    const size_t m = layout_.object_index(moving), f = layout_.object_index(fixed);
    size_t seen_m = 0, seen_f = 0, rejected_m = 0, rejected_f = 0;
    for (const FrameResult &r : frames_) {
      seen_m += r.objects[m].found, seen_f += r.objects[f].found;
      rejected_m += r.quality[m].rejected, rejected_f += r.quality[f].rejected;
    }
    auto rejected = [&](size_t n) {
      return n ? " (rejected by the consistency gate in " + std::to_string(n) + ")" : std::string();
    };
    throw Error(DP_ERR_TOO_FEW_POSES,
                "'" + moving + "' and '" + fixed + "' were both found in " +
                    std::to_string(rel.times.size()) + " of " + std::to_string(frames_.size()) +
                    " frames ('" + moving + "' in " + std::to_string(seen_m) +
                    rejected(rejected_m) + ", '" + fixed + "' in " + std::to_string(seen_f) +
                    rejected(rejected_f) + "); a demonstration needs at least 2");
  }
  std::vector<double> poses7(7 * rel.times.size());
  for (size_t i = 0; i < rel.times.size(); ++i) pose_to7(rel.fixed_T_moving[i], &poses7[7 * i]);
  return make_demo(poses7.data(), rel.times.data(), rel.times.size(), "frames",
                   rel.confidence.data());
}

}  // namespace dp::vision
