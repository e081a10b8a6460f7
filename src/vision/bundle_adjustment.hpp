// Sparse bundle adjustment of a camera rig's extrinsics: the poses of cameras 1..n-1
// (camera 0 is the world frame, the gauge) and of the board in every frame it was seen,
// minimising the reprojection error of every board corner in every camera with a Huber
// loss. Intrinsics stay fixed (each camera's own OpenCV calibration).
//
// The normal equations are block-sparse (a board pose couples only with the cameras
// that saw it), so they are factorised by SuiteSparse CHOLMOD with its fill-reducing
// ordering; Levenberg-Marquardt damping keeps every step a descent.
#pragma once

#include <vector>

#include "core/deadline.hpp"
#include "vision/camera.hpp"

namespace dp::vision {

// One camera's view of the board in one frame: board-frame points and their pixels.
struct BoardObservation {
  size_t camera = 0, frame = 0;  // frame: index into the board poses
  std::vector<Eigen::Vector3d> board_points;
  std::vector<Eigen::Vector2d> pixels;
};

struct BundleOptions {
  double huber_px = 2.0;
  int max_iterations = 50;
  CallLimits *limits = nullptr;  // polled before every solve; null: none
};

struct BundleResult {
  std::vector<double> rms_px;                   // per camera, over its corners after the adjustment
  std::vector<size_t> corners;                  // per camera
  double initial_rms_px = 0, final_rms_px = 0;  // over all corners
  int iterations = 0;
};

// Refines cameras[1..].world_T_camera and world_T_boards in place (cameras[0]'s pose is
// kept). Every camera and every board pose must appear in some observation. Throws
// INVALID_ARGUMENT (bad indices, a camera or frame without observations), OUT_OF_RANGE
// (options), OUT_OF_MEMORY / INTERNAL (CHOLMOD), TIMEOUT / CANCELLED (options.limits).
BundleResult adjust_rig(std::vector<Camera> &cameras, std::vector<Isometry> &world_T_boards,
                        const std::vector<BoardObservation> &observations,
                        const BundleOptions &options = {});

}  // namespace dp::vision
