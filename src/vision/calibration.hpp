// Calibration of a camera rig from views of a ChArUco board: each camera's intrinsics
// with OpenCV (cv::calibrateCamera on the board's chessboard corners), then the rig's
// extrinsics world_T_camera (world = camera 0) seeded from views of the board that two
// cameras share and refined with the board poses by the sparse bundle adjustment of
// bundle_adjustment.hpp.
//
// Frame f of every camera is taken at the same instant (a still board, or synchronised
// cameras): views[c][f] of different cameras share the board pose of frame f.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "vision/bundle_adjustment.hpp"
#include "vision/camera.hpp"
#include "vision/charuco.hpp"

namespace dp::vision {

struct RigCalibrationOptions {
  CharucoSpec board;       // the dictionary must be set
  size_t min_corners = 8;  // a view with fewer chessboard corners is not used
  size_t min_views = 3;    // per camera, for its intrinsics
  BundleOptions bundle;
  // Polled between images, between cameras and in the bundle adjustment (which gets
  // it too); null: no limit. One image's decode and detection and one camera's
  // cv::calibrateCamera run to their end.
  CallLimits *limits = nullptr;
};

struct CameraCalibration {
  Camera camera;                // intrinsics (5 distortion coefficients) and world_T_camera
  double intrinsic_rms_px = 0;  // cv::calibrateCamera's RMS over the camera's own views
  double rig_rms_px = 0;        // RMS after the bundle adjustment (shared board poses)
  size_t views = 0, corners = 0;
};

struct RigCalibration {
  std::vector<CameraCalibration> cameras;
  std::vector<size_t> board_frames;      // frame index of each adjusted board pose
  std::vector<Isometry> world_T_boards;  // board frame: OpenCV 4.6's (charuco.hpp)
  BundleResult bundle;
};

// views[c][f] (empty views allowed), image_sizes[c]. Throws TOO_FEW_POSES (a camera
// with fewer than min_views usable views, naming it and the counts), INVALID_ARGUMENT
// (a camera that shares no frame with the cameras linked to camera 0), OUT_OF_RANGE
// (options), TIMEOUT / CANCELLED (options.limits), and as adjust_rig.
RigCalibration calibrate_rig(const std::vector<std::vector<CharucoView>> &views,
                             const std::vector<cv::Size> &image_sizes,
                             const RigCalibrationOptions &options);

// The same from one image folder per camera (files in name order; frame f = the f-th
// file). progress(images done, images total) may be empty. Throws also IO, PARSE
// (images), INVALID_ARGUMENT (images of one camera of different sizes).
RigCalibration calibrate_rig_folders(const std::vector<std::string> &folders,
                                     const RigCalibrationOptions &options,
                                     const std::function<void(long, long)> &progress = {});

}  // namespace dp::vision
