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
#include "vision/detector.hpp"
#include "vision/marker_objects.hpp"
#include "vision/object_pose.hpp"

namespace dp::vision {

struct TrackerOptions {
  DetectorOptions detector;
  PoseOptions pose;
  double sync_tolerance_s = 0.008;  // a quarter of a 30 Hz frame period
  int prior_max_age = 15;           // frames a pose stays usable to resolve ambiguity
};

struct FrameResult {
  double t = 0;                      // time of the frame's first image
  std::vector<size_t> cameras;       // cameras that delivered an image to this frame
  std::vector<ObjectEstimate> objects;  // one per layout object, in layout order
  size_t markers_detected = 0;       // over all cameras, including unknown ids
};

// Relative poses of one object to another, for every frame where both were found.
struct RelativePoses {
  std::vector<double> times;
  std::vector<Isometry> fixed_T_moving;
  std::vector<size_t> frames;  // index of each pose's frame in Tracker::frames()
  size_t missing = 0;          // frames where either object was not found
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

  // fixed_T_moving over the closed frames (call flush() first), optionally smoothed
  // with a Gaussian of sigma_s seconds. Throws UNKNOWN_NAME for object names.
  RelativePoses relative_poses(const std::string &moving, const std::string &fixed,
                               double smoothing_sigma_s = 0) const;

  // The same as a demonstration. Throws TOO_FEW_POSES (with the counts of frames where
  // each object was seen) when fewer than 2 frames have both objects.
  Demo demo(const std::string &moving, const std::string &fixed, double smoothing_sigma_s = 0) const;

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

  std::vector<Camera> cameras_;
  MarkerLayout layout_;
  TrackerOptions options_;
  // detectors_[camera][dictionary]
  std::vector<std::vector<MarkerDetector>> detectors_;
  Pending pending_;
  std::vector<FrameResult> frames_;
  std::vector<std::vector<size_t>> sightings_;
  std::vector<std::vector<MarkerDetection>> last_detections_;
  double last_closed_t_ = -HUGE_VAL;
};

}  // namespace dp::vision
