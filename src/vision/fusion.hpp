// Multi-camera pose refinement: world_T_object minimising the reprojection error of
// every corner in every camera, by Gauss-Newton on SE(3) (Levenberg damping for safety)
// with a Huber loss, so that one bad corner cannot drag the pose.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/pose.hpp"
#include "vision/camera.hpp"

namespace dp::vision {

// One camera's corners of one object: points in the object frame and their pixels.
struct CameraCorners {
  const Camera *camera = nullptr;
  std::vector<Eigen::Vector3d> object_points;
  std::vector<Eigen::Vector2d> pixels;
};

struct RefineOptions {
  double huber_px = 1.5;  // residuals beyond this count linearly, not quadratically
  int max_iterations = 30;
};

struct RefinedPose {
  Isometry world_T_object = Isometry::Identity();
  double rms_px = 0;  // plain RMS over all corners (pixel distance)
  double cost = 0;    // Huber cost, the minimised quantity
  size_t corners = 0;
  size_t inliers = 0;   // corners whose residual is at most 3 * huber_px
  bool behind = false;  // some point lay behind a camera: the seed was not usable
  // 1-sigma uncertainties from the Gauss-Newton normal equations, with the noise
  // level estimated from the residuals (floored at 0.1 px).
  double sigma_position_m = 0;
  double sigma_rotation_rad = 0;
  int iterations = 0;
};

// Refines `seed`. Needs at least 4 corners in total. Throws INVALID_ARGUMENT otherwise.
RefinedPose refine_pose(const std::vector<CameraCorners> &views, const Isometry &seed,
                        const RefineOptions &options = {});

// Per-corner residual norms (px) of a pose, in the order of the views and their points.
std::vector<double> corner_residuals(const std::vector<CameraCorners> &views,
                                     const Isometry &world_T_object);

}  // namespace dp::vision
