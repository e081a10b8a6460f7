// C entry points for marker detection and capture (the vision module).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>

#include "capi/barrier.hpp"
#include "capi/call_limits.hpp"
#include "capi/handles_demo.hpp"
#include "capi/handles_vision.hpp"
#include "capi/progress_relay.hpp"
#include "core/stop.hpp"
#include "core/worker.hpp"
#include "vision/capture.hpp"
#include "vision/image_input.hpp"
#include "vision/object_pose.hpp"

using dp::Error;
using dp::require;
using dp::capi::guard;
using dp::capi::require_ptr;
namespace v = dp::vision;

namespace {

constexpr size_t detect_def_v1_size = offsetof(dp_detect_def, time_limit_s);
constexpr size_t tracker_def_v1_size = offsetof(dp_tracker_def, reprojection_gate_px);

template <class T>
void set_null(T **out) {
  if (out) *out = nullptr;
}

v::CornerRefinement refinement_of(int32_t r) {
  switch (r) {
    case DP_CORNERS_EDGES:
      return v::CornerRefinement::edges;
    case DP_CORNERS_NONE:
      return v::CornerRefinement::none;
    case DP_CORNERS_SUBPIX:
      return v::CornerRefinement::subpix;
    case DP_CORNERS_CONTOUR:
      return v::CornerRefinement::contour;
    case DP_CORNERS_APRILTAG:
      return v::CornerRefinement::apriltag;
    default:
      throw Error(DP_ERR_UNKNOWN_NAME,
                  "refinement " + std::to_string(r) + " is not one of DP_CORNERS_*");
  }
}

cv::Mat gray_of(const dp_image *image, dp::CallLimits *limits = nullptr) {
  require_ptr(image, "image");
  v::PixelFormat f;
  switch (image->format) {
    case DP_PIXEL_GRAY8:
      f = v::PixelFormat::gray8;
      break;
    case DP_PIXEL_BGR8:
      f = v::PixelFormat::bgr8;
      break;
    case DP_PIXEL_RGB8:
      f = v::PixelFormat::rgb8;
      break;
    default:
      throw Error(DP_ERR_UNKNOWN_NAME,
                  "image->format " + std::to_string(image->format) + " is not one of DP_PIXEL_*");
  }
  return v::gray_from_buffer(image->data, image->width, image->height, image->stride, f, limits);
}

v::MarkerFinder finder_of(int32_t detector, const char *field) {
  switch (detector) {
    case DP_DETECTOR_AUTO:
      return v::MarkerFinder::automatic;
    case DP_DETECTOR_OPENCV:
      return v::MarkerFinder::opencv;
    case DP_DETECTOR_APRILTAG:
      return v::MarkerFinder::apriltag_library;
    default:
      throw Error(DP_ERR_UNKNOWN_NAME, std::string(field) + " " + std::to_string(detector) +
                                           " is not one of DP_DETECTOR_AUTO, _OPENCV, _APRILTAG");
  }
}

v::Dictionary dictionary_of(const char *name) {
  require_ptr(name, "def->dictionary");
  return v::dictionary_by_name_or_file(name);
}

// The image of a detection: a caller's buffer or a file.
struct DetectInput {
  const dp_image *image = nullptr;
  const char *path = nullptr;
};

void detect(const DetectInput &in, const dp_detect_def *user, dp_marker *out,
            dp_marker_quality *quality, size_t capacity, size_t *count) {
  const dp_detect_def def = dp::capi::read_def(user, dp_detect_def_init, detect_def_v1_size, "def");
  dp::CallLimits limits = dp::capi::call_limits(def.time_limit_s, def.should_stop, def.user);
  // Without a limit or should_stop the detection runs here; with one, on a worker that
  // the call can stop waiting for (core/worker.hpp).
  const bool limited = dp::capi::has_limits(def.time_limit_s, def.should_stop);
  const v::Dictionary dict = dictionary_of(def.dictionary);
  v::DetectorOptions o;
  o.tracking = false;
  o.refinement = refinement_of(def.refinement);
  o.finder = finder_of(def.detector, "def->detector");
  // The detector's own checks of dictionary and refinement, before any pixel is read.
  (void)v::MarkerDetector(dict, o);
  require(std::isfinite(def.marker_side) && def.marker_side >= 0, DP_ERR_OUT_OF_RANGE,
          "def->marker_side must be finite and >= 0 m");
  std::shared_ptr<const v::Camera> camera;
  if (def.camera_file) camera = std::make_shared<const v::Camera>(v::load_camera(def.camera_file));
  // The caller's pixels are copied here (they are valid during the call only); a file
  // is read where the detection runs. The work owns everything it reads.
  const cv::Mat pixels = in.image ? gray_of(in.image, &limits) : cv::Mat();
  const std::string path = in.path ? in.path : "";
  std::function<std::vector<v::MarkerDetection>(const v::DetectionStop &)> work =
      [pixels, path, dict, o, camera](const v::DetectionStop &stop) {
        const cv::Mat gray = path.empty() ? pixels : v::load_gray_image(path);
        if (camera) v::require_image_size(*camera, gray.size(), "the image");
        v::MarkerDetector detector(dict, o);
        return detector.detect(gray, stop);
      };
  const std::vector<v::MarkerDetection> found =
      limited ? dp::run_on_worker(std::move(work), limits, "detecting markers") : work({});
  if (!dp::capi::buffer_ready(out, capacity, found.size(), count, "out")) return;
  for (size_t i = 0; i < found.size(); ++i) {
    dp::stop_if(&limits, "estimating the markers' poses");
    if (quality) {
      quality[i].detector = found[i].by_library ? DP_DETECTOR_APRILTAG : DP_DETECTOR_OPENCV;
      quality[i].hamming = found[i].hamming;
      quality[i].decision_margin = found[i].decision_margin;
    }
    dp_marker &m = out[i];
    std::memset(&m, 0, sizeof m);
    m.id = found[i].id;
    m.refined = found[i].refined ? 1 : 0;
    for (int k = 0; k < 4; ++k)
      m.corners[2 * k] = found[i].corners[k].x, m.corners[2 * k + 1] = found[i].corners[k].y;
    if (!camera || def.marker_side <= 0) continue;
    // One marker: both planar solutions; the better is reported, the other's RMS tells
    // how ambiguous it is.
    v::MarkerObject obj{"marker",
                        0,
                        {v::Marker{m.id, def.marker_side, dp::Isometry::Identity(),
                                   v::marker_corners(def.marker_side)}},
                        true};
    v::MarkerObservation obs{0, {}, true};
    for (int k = 0; k < 4; ++k) obs.corners[k] = {found[i].corners[k].x, found[i].corners[k].y};
    v::Camera local = *camera;
    local.world_T_camera = dp::Isometry::Identity();
    const auto cand = v::view_candidates(local, obj, {obs});
    if (cand.empty()) continue;
    const v::CameraCorners cc{&local,
                              {obj.markers[0].corners.begin(), obj.markers[0].corners.end()},
                              {obs.corners.begin(), obs.corners.end()}};
    auto rms = [&](const dp::Isometry &T) {
      double s = 0;
      for (double r : v::corner_residuals({cc}, T)) s += r * r;
      return std::sqrt(s / 4);
    };
    m.has_pose = 1;
    dp::pose_to7(cand[0], m.pose);
    m.rms_px = rms(cand[0]);
    m.alternative_rms_px = cand.size() > 1 ? rms(cand[1]) : HUGE_VAL;
  }
}

v::TrackerOptions options_of(const dp_tracker_def &def) {
  v::TrackerOptions o;
  o.detector.refinement = refinement_of(def.refinement);
  o.detector.finder = finder_of(def.detector, "def->detector");
  require(def.tracking == 0 || def.tracking == 1, DP_ERR_OUT_OF_RANGE,
          "def->tracking must be 0 or 1");
  o.detector.tracking = def.tracking == 1;
  const double values[] = {def.sync_tolerance_s, def.huber_px, def.outlier_marker_px,
                           def.reprojection_gate_px, def.max_marker_distance_m};
  dp::require_finite(values, 5, "def");
  require(def.reprojection_gate_px > 0, DP_ERR_OUT_OF_RANGE,
          "def->reprojection_gate_px must be > 0");
  require(def.max_marker_distance_m > v::kMinMarkerDistance, DP_ERR_OUT_OF_RANGE,
          "def->max_marker_distance_m must be > 0.01 m");
  require(def.sync_tolerance_s >= 0 && def.sync_tolerance_s <= 1, DP_ERR_OUT_OF_RANGE,
          "def->sync_tolerance_s must be 0..1 s");
  require(def.huber_px > 0, DP_ERR_OUT_OF_RANGE, "def->huber_px must be > 0");
  require(def.outlier_marker_px > 0, DP_ERR_OUT_OF_RANGE, "def->outlier_marker_px must be > 0");
  o.sync_tolerance_s = def.sync_tolerance_s;
  o.pose.refine.huber_px = def.huber_px;
  o.pose.outlier_marker_px = def.outlier_marker_px;
  o.reprojection_gate_px = def.reprojection_gate_px;
  o.max_marker_distance_m = def.max_marker_distance_m;
  return o;
}

dp_tracker_def read_tracker_def(const dp_tracker_def *user) {
  return dp::capi::read_def(user, dp_tracker_def_init, tracker_def_v1_size, "def");
}

// The names the caller will ask for, checked before any frame is read.
void check_names(const v::MarkerLayout &layout, const dp_tracker_def &def) {
  for (const auto &[name, field] :
       {std::pair{def.moving, "def->moving"}, std::pair{def.fixed, "def->fixed"}}) {
    if (!name) continue;
    try {
      layout.object_index(name);
    } catch (const Error &e) {
      throw Error(e.status(), std::string(field) + ": " + e.what());
    }
  }
  if (def.moving && def.fixed)
    require(std::string(def.moving) != def.fixed, DP_ERR_INVALID_ARGUMENT,
            "def->moving and def->fixed are both '" + std::string(def.moving) +
                "': a part relative to itself is the identity");
}

const v::Tracker &tracker_of(const dp_tracker *t) {
  require_ptr(t, "tracker");
  return *t->tracker;
}

}  // namespace

extern "C" {

dp_status dp_detect_markers(const dp_image *image, const dp_detect_def *def, dp_marker *out,
                            size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(count, "count");
    require_ptr(image, "image");
    DetectInput in;
    in.image = image;
    detect(in, def, out, nullptr, capacity, count);
  });
}

dp_status dp_detect_markers_file(const char *path, const dp_detect_def *def, dp_marker *out,
                                 size_t capacity, size_t *count) {
  return guard(__func__, [&] {
    require_ptr(path, "path");
    require_ptr(count, "count");
    DetectInput in;
    in.path = path;
    detect(in, def, out, nullptr, capacity, count);
  });
}

dp_status dp_detect_markers_ex(const dp_image *image, const char *path, const dp_detect_def *def,
                               dp_marker *out, dp_marker_quality *quality, size_t capacity,
                               size_t *count) {
  return guard(__func__, [&] {
    require_ptr(count, "count");
    require((image != nullptr) != (path != nullptr), DP_ERR_INVALID_ARGUMENT,
            image ? "both image and path are given; pass one of them"
                  : "image and path are both NULL; pass one of them");
    DetectInput in;
    in.image = image;
    in.path = path;
    detect(in, def, out, quality, capacity, count);
  });
}

dp_status dp_tracker_create(const char *const *camera_files, const double *world_T_cameras7,
                            size_t camera_count, const char *objects_file,
                            const dp_tracker_def *def, dp_tracker **out) {
  set_null(out);
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(camera_files, "camera_files");
    require_ptr(objects_file, "objects_file");
    require(camera_count >= 1 && camera_count <= 64, DP_ERR_OUT_OF_RANGE,
            "camera_count is " + std::to_string(camera_count) + "; expected 1..64");
    require(world_T_cameras7 || camera_count == 1, DP_ERR_NULL_POINTER,
            "world_T_cameras7 is NULL with " + std::to_string(camera_count) +
                " cameras (only one camera may omit its pose)");
    const dp_tracker_def d = read_tracker_def(def);
    const v::TrackerOptions o = options_of(d);
    v::MarkerLayout layout = v::load_marker_layout(objects_file);
    check_names(layout, d);
    std::vector<v::Camera> cams;
    for (size_t i = 0; i < camera_count; ++i) {
      const std::string what = "camera_files[" + std::to_string(i) + "]";
      require_ptr(camera_files[i], what.c_str());
      v::Camera c = v::load_camera(camera_files[i]);
      if (world_T_cameras7)
        c.world_T_camera =
            dp::pose_from7(world_T_cameras7 + 7 * i, "world_T_cameras7[" + std::to_string(i) + "]");
      cams.push_back(std::move(c));
    }
    auto t = std::make_unique<dp_tracker>();
    t->tracker = std::make_unique<v::Tracker>(std::move(cams), std::move(layout), o);
    *out = dp::capi::hand_out(std::move(t));
  });
}

dp_status dp_capture(const char *rig_file, const char *objects_file, const dp_tracker_def *def,
                     dp_frame_progress_fn progress, dp_should_stop_fn should_stop, void *user,
                     dp_tracker **out) {
  set_null(out);
  return guard(__func__, [&] {
    require_ptr(out, "out");
    require_ptr(rig_file, "rig_file");
    require_ptr(objects_file, "objects_file");
    const dp_tracker_def d = read_tracker_def(def);
    const v::TrackerOptions o = options_of(d);
    v::MarkerLayout layout = v::load_marker_layout(objects_file);
    check_names(layout, d);
    dp::CallLimits limits = dp::capi::call_limits(d.time_limit_s, should_stop, user);
    std::vector<v::RigCamera> rig = v::load_rig(rig_file);
    auto t = std::make_unique<dp_tracker>();
    if (!dp::capi::has_limits(d.time_limit_s, should_stop)) {
      // No limit: here, on the calling thread.
      v::CaptureCallbacks cb;
      if (progress) cb.progress = [&](long done, long total) { progress(done, total, user); };
      t->tracker = v::run_capture(rig, layout, o, cb);
    } else {
      // One image's decode and marker search is a single OpenCV pass of tens of
      // milliseconds: the capture runs on a worker this call can stop waiting for
      // (core/worker.hpp), which asks only whether it was abandoned, between images.
      dp::capi::ProgressRelay relay(progress, user, -1);
      std::function<std::unique_ptr<v::Tracker>(const dp::Abandoned &)> work =
          [rig = std::move(rig), layout = std::move(layout), o,
           record = relay.recorder()](const dp::Abandoned &abandoned) {
            v::CaptureCallbacks cb;
            cb.should_stop = abandoned;
            cb.progress = record;
            return v::run_capture(rig, layout, o, cb);
          };
      t->tracker = dp::run_on_worker(std::move(work), limits, "capturing the recording",
                                     [&relay] { relay.forward(); });
    }
    *out = dp::capi::hand_out(std::move(t));
  });
}

void dp_tracker_destroy(dp_tracker *tracker) { dp::capi::destroy_handle(tracker, __func__); }

dp_status dp_tracker_push_frame(dp_tracker *tracker, uint32_t camera, double t,
                                const dp_image *image) {
  return guard(__func__, [&] {
    require_ptr(tracker, "tracker");
    tracker->tracker->push_frame(camera, t, gray_of(image));
  });
}

dp_status dp_tracker_push_file(dp_tracker *tracker, uint32_t camera, double t, const char *path) {
  return guard(__func__, [&] {
    require_ptr(tracker, "tracker");
    require_ptr(path, "path");
    tracker->tracker->push_image_file(camera, t, path);
  });
}

dp_status dp_tracker_flush(dp_tracker *tracker) {
  return guard(__func__, [&] {
    require_ptr(tracker, "tracker");
    tracker->tracker->flush();
  });
}

size_t dp_tracker_camera_count(const dp_tracker *tracker) {
  return dp::capi::live(tracker, __func__) ? tracker->tracker->cameras().size() : 0;
}

size_t dp_tracker_object_count(const dp_tracker *tracker) {
  return dp::capi::live(tracker, __func__) ? tracker->tracker->layout().objects.size() : 0;
}

const char *dp_tracker_object_name(const dp_tracker *tracker, size_t object) {
  if (!dp::capi::live(tracker, __func__) || object >= tracker->tracker->layout().objects.size())
    return nullptr;
  return tracker->tracker->layout().objects[object].name.c_str();
}

size_t dp_tracker_frame_count(const dp_tracker *tracker) {
  return dp::capi::live(tracker, __func__) ? tracker->tracker->frames().size() : 0;
}

dp_status dp_tracker_object_pose(const dp_tracker *tracker, size_t frame, size_t object, double *t,
                                 dp_object_pose *out) {
  return guard(__func__, [&] {
    const v::Tracker &tr = tracker_of(tracker);
    require_ptr(out, "out");
    require(frame < tr.frames().size(), DP_ERR_OUT_OF_RANGE,
            "frame " + std::to_string(frame) + " >= frame count " +
                std::to_string(tr.frames().size()) +
                " (call dp_tracker_flush to close the last frame)");
    require(object < tr.layout().objects.size(), DP_ERR_OUT_OF_RANGE,
            "object " + std::to_string(object) + " >= object count " +
                std::to_string(tr.layout().objects.size()));
    const v::FrameResult &fr = tr.frames()[frame];
    const v::ObjectEstimate &e = fr.objects[object];
    std::memset(out, 0, sizeof *out);
    if (t) *t = fr.t;
    if (!e.found) return;
    out->found = 1;
    out->cameras = e.cameras;
    out->markers = e.markers;
    out->corners = e.corners;
    out->rejected_markers = e.rejected_markers;
    out->ambiguous = e.ambiguous ? 1 : 0;
    dp::pose_to7(e.world_T_object, out->pose);
    out->rms_px = e.rms_px;
    out->confidence = e.confidence;
    out->sigma_position_m = e.sigma_position_m;
    out->sigma_rotation_rad = e.sigma_rotation_rad;
  });
}

dp_status dp_tracker_object_cameras(const dp_tracker *tracker, size_t frame, size_t object,
                                    uint64_t *used, uint64_t *dropped, int32_t *rejected) {
  return guard(__func__, [&] {
    const v::Tracker &tr = tracker_of(tracker);
    require(frame < tr.frames().size() && object < tr.layout().objects.size(), DP_ERR_OUT_OF_RANGE,
            "frame " + std::to_string(frame) + " or object " + std::to_string(object) +
                " out of range (" + std::to_string(tr.frames().size()) + " frames, " +
                std::to_string(tr.layout().objects.size()) + " objects)");
    const v::ObjectQuality &q = tr.frames()[frame].quality[object];
    uint64_t u = 0, d = 0;
    for (const v::CameraCheck &c : q.checks)
      (c.dropped || q.rejected ? d : u) |= uint64_t{1} << c.camera;
    if (used) *used = u;
    if (dropped) *dropped = d;
    if (rejected) *rejected = q.rejected ? 1 : 0;
  });
}

dp_status dp_tracker_sightings(const dp_tracker *tracker, size_t camera, size_t object,
                               size_t *frames) {
  return guard(__func__, [&] {
    const v::Tracker &tr = tracker_of(tracker);
    require_ptr(frames, "frames");
    require(camera < tr.cameras().size() && object < tr.layout().objects.size(),
            DP_ERR_OUT_OF_RANGE,
            "camera " + std::to_string(camera) + " or object " + std::to_string(object) +
                " out of range");
    *frames = tr.sightings(camera, object);
  });
}

dp_status dp_tracker_check(const dp_tracker *tracker) {
  return guard(__func__, [&] { tracker_of(tracker).check_consistency(); });
}

dp_status dp_tracker_camera_report(const dp_tracker *tracker, size_t camera,
                                   dp_camera_report *out) {
  return guard(__func__, [&] {
    const v::Tracker &tr = tracker_of(tracker);
    require_ptr(out, "out");
    require(camera < tr.cameras().size(), DP_ERR_OUT_OF_RANGE,
            "camera " + std::to_string(camera) + " >= camera count " +
                std::to_string(tr.cameras().size()));
    const v::CameraStats &s = tr.camera_stats(camera);
    std::memset(out, 0, sizeof *out);
    out->images = static_cast<int64_t>(s.images);
    for (const v::FrameResult &f : tr.frames())
      if (std::find(f.cameras.begin(), f.cameras.end(), camera) == f.cameras.end())
        ++out->frames_without;
    out->compared = static_cast<int64_t>(s.compared);
    out->disagreed = static_cast<int64_t>(s.disagreed);
    out->lone = static_cast<int64_t>(s.lone);
    out->lone_rejected = static_cast<int64_t>(s.lone_rejected);
    out->implausible_markers = static_cast<int64_t>(s.implausible);
  });
}

dp_status dp_tracker_demo(const dp_tracker *tracker, const char *moving, const char *fixed,
                          double smoothing_sigma_s, dp_demo **out) {
  set_null(out);
  return guard(__func__, [&] {
    const v::Tracker &tr = tracker_of(tracker);
    require_ptr(out, "out");
    require_ptr(moving, "moving");
    require_ptr(fixed, "fixed");
    require(std::isfinite(smoothing_sigma_s), DP_ERR_NOT_FINITE, "smoothing_sigma_s is not finite");
    auto d = std::make_unique<dp_demo>();
    d->demo = std::make_shared<const dp::Demo>(tr.demo(moving, fixed, smoothing_sigma_s));
    *out = dp::capi::hand_out(std::move(d));
  });
}

}  // extern "C"
