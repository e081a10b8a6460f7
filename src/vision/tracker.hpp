// The capture pipeline: images of several calibrated cameras in, per multi-camera frame
// the pose of every marker object, and the demonstration fixed_T_moving out.
//
// Images are pushed one camera at a time. Images whose times lie within
// sync_tolerance_s of the first image of the open frame form one multi-camera frame; an
// image later than that (or a second image of a camera already in the frame) closes the
// open frame, whose objects are then estimated. Objects no camera saw in a frame are
// reported missing (ObjectEstimate::found == false), never interpolated.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "demo/demo.hpp"
#include "vision/camera.hpp"
#include "vision/consensus.hpp"
#include "vision/detector.hpp"
#include "vision/marker_objects.hpp"
#include "vision/object_pose.hpp"

namespace dp::vision {

struct TrackerOptions {
  DetectorOptions detector;
  PoseOptions pose;
  double sync_tolerance_s = 0.008;  // a quarter of a 30 Hz frame period
  int prior_max_age = 15;           // frames a pose stays usable to resolve ambiguity
  // A camera whose median marker RMS at the fused pose exceeds this disagrees (consensus.hpp).
  double reprojection_gate_px = 4.0;
  // A marker whose side and pixel size put it outside [kMinMarkerDistance, this] metres
  // from the camera is implausible (wrong units in the layout) and not used.
  double max_marker_distance_m = 10.0;
};

constexpr double kMinMarkerDistance = 0.01;  // m: no lens focuses a marker closer

// How one camera fared over the closed frames (capture diagnostics).
struct CameraStats {
  size_t images = 0;         // images pushed
  size_t compared = 0;       // object sightings shared with other cameras
  size_t disagreed = 0;      // ... in which this camera was dropped or no majority existed
  size_t lone = 0;           // object sightings by this camera alone
  size_t lone_rejected = 0;  // ... whose fit was beyond the gate
  size_t implausible = 0;    // markers whose size put them at an implausible distance
  std::vector<double> disagree_rms_px, own_rms_px;  // per disagreement (capped)
  std::vector<Isometry> implied_world_T_camera;     // per disagreement (capped)
};

// Markers of an object whose side and pixel size did not fit (the first one seen).
struct ImplausibleMarkers {
  size_t count = 0, sightings = 0;  // implausible marker sightings / all marker sightings
  int id = 0;
  size_t camera = 0;
  double side_m = 0, width_px = 0, distance_m = 0;
};

// Per object of a frame: how each camera that saw it fared.
struct ObjectQuality {
  std::vector<CameraCheck> checks;
  bool rejected = false;  // seen, but no pose within the gate / no majority of cameras
};

struct FrameResult {
  double t = 0;                         // time of the frame's first image
  std::vector<size_t> cameras;          // cameras that delivered an image to this frame
  std::vector<ObjectEstimate> objects;  // one per layout object, in layout order
  std::vector<ObjectQuality> quality;   // the same order
  size_t markers_detected = 0;          // over all cameras, including unknown ids
};

// Relative poses of one object to another, for every frame where both were found.
struct RelativePoses {
  std::vector<double> times;
  std::vector<Isometry> fixed_T_moving;
  std::vector<size_t> frames;      // index of each pose's frame in Tracker::frames()
  std::vector<double> confidence;  // the lower of both objects' confidence in that frame
  size_t missing = 0;              // frames where either object was not found
};

// Cameras one tracker takes (dp_tracker_create, dp_capture, dp_calibrate_rig: 1..64).
constexpr size_t kMaxCameras = 64;

class Tracker {
 public:
  // Validates the cameras (distinct names are not required) and the layout.
  // Throws INVALID_ARGUMENT for no cameras, OUT_OF_RANGE for more than kMaxCameras, or
  // as validate_camera.
  Tracker(std::vector<Camera> cameras, MarkerLayout layout, const TrackerOptions &options = {});

  // One image of `camera` taken at time t (s). 8-bit grey, BGR or BGRA. Throws
  // OUT_OF_RANGE (camera index), NOT_FINITE (t), INVALID_ARGUMENT (image type or size
  // differs from the calibration), BAD_TIMESTAMPS (earlier than the open frame, or a
  // second image of a camera within one frame). A failed call changes nothing.
  void push_frame(size_t camera, double t, const cv::Mat &image);

  // As push_frame, reading the image file (IO, PARSE as load_gray_image).
  void push_image_file(size_t camera, double t, const std::string &path);

  // Closes the open frame, if any.
  void flush();

  const std::vector<FrameResult> &frames() const { return frames_; }
  const std::vector<Camera> &cameras() const { return cameras_; }
  const MarkerLayout &layout() const { return layout_; }

  // Frames in which `camera` saw at least one marker of `object` (layout index).
  size_t sightings(size_t camera, size_t object) const { return sightings_[camera][object]; }

  // Detections of the last image pushed for a camera (for display and the CLI).
  const std::vector<MarkerDetection> &last_detections(size_t camera) const {
    return last_detections_[camera];
  }

  const CameraStats &camera_stats(size_t camera) const { return stats_[camera]; }
  const std::vector<ImplausibleMarkers> &implausible() const { return implausible_; }

  // The capture's verdict over the closed frames: throws INCONSISTENT naming every
  // camera that disagreed with the others (or whose lone fits failed the gate) in most
  // of its sightings, with the likely cause, or an object whose markers were mostly of
  // implausible size (units). Needs at least 2 comparisons for a camera to fail.
  void check_consistency() const;

  // fixed_T_moving over the closed frames (call flush() first), optionally smoothed
  // with a Gaussian of sigma_s seconds. Throws UNKNOWN_NAME for object names,
  // INVALID_ARGUMENT when moving == fixed.
  RelativePoses relative_poses(const std::string &moving, const std::string &fixed,
                               double smoothing_sigma_s = 0) const;

  // The same as a demonstration. Throws TOO_FEW_POSES (with the counts of frames where
  // each object was seen) when fewer than 2 frames have both objects.
  Demo demo(const std::string &moving, const std::string &fixed,
            double smoothing_sigma_s = 0) const;

 private:
  struct Pending {
    bool open = false;
    double t = 0;
    std::vector<size_t> cameras;
    // per object, the views of it in this frame
    std::vector<std::vector<ViewObservation>> views;
    size_t markers = 0;
  };

  void close_frame();
  void record(const ConsensusEstimate &ce);

  std::vector<Camera> cameras_;
  MarkerLayout layout_;
  TrackerOptions options_;
  // detectors_[camera][dictionary]
  std::vector<std::vector<MarkerDetector>> detectors_;
  Pending pending_;
  std::vector<FrameResult> frames_;
  std::vector<std::vector<size_t>> sightings_;
  std::vector<std::vector<MarkerDetection>> last_detections_;
  std::vector<CameraStats> stats_;
  std::vector<ImplausibleMarkers> implausible_;  // per object
  double last_closed_t_ = -HUGE_VAL;
};

}  // namespace dp::vision
