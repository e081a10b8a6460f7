// A calibrated camera: OpenCV intrinsics (pinhole + distortion, as cv::projectPoints
// models them) and its pose in the world. Pixel convention: OpenCV's, integer
// coordinates at pixel centres.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/pose.hpp"

namespace dp::vision {

struct Camera {
  std::string name;  // names the camera in messages (file path or "camera 2")
  cv::Matx33d K = cv::Matx33d::eye();
  std::vector<double> dist;  // 0, 4, 5, 8, 12 or 14 coefficients in OpenCV's order
  cv::Size size;             // image size the calibration is valid for
  Isometry world_T_camera = Isometry::Identity();
};

// Reads camera_matrix, distortion_coefficients, image_width and image_height from an
// OpenCV calibration file (YAML, XML or JSON as cv::FileStorage writes them).
// world_T_camera is identity. Throws IO (missing/unreadable), PARSE (malformed, a
// field missing or of the wrong shape), NOT_FINITE, OUT_OF_RANGE (fx, fy <= 0, size).
Camera load_camera(const std::string &path);

// Writes the intrinsics in the same format (plus avg_reprojection_error if >= 0).
// Throws IO when the file cannot be written.
void save_camera(const Camera &camera, const std::string &path, double rms_px = -1.0);

// Checks intrinsics and pose: finite, fx, fy > 0, lower row 0 0 1, a known
// distortion length, positive size, a proper rotation. Throws with `camera.name`.
void validate_camera(const Camera &camera);

// Throws INVALID_ARGUMENT naming both sizes when an image does not match the calibration.
void require_image_size(const Camera &camera, cv::Size image, const std::string &what);

// The pose an OpenCV solver returns (Rodrigues rotation vector, translation; CV_64F 3x1).
Isometry isometry_from_rvec_tvec(const cv::Mat &rvec, const cv::Mat &tvec);

// Projects points given in the camera frame (z > 0 expected) to pixels.
std::vector<Eigen::Vector2d> project(const Camera &camera,
                                     const std::vector<Eigen::Vector3d> &points_camera);

// As project, and also d(pixel)/d(point_camera) for each point (2x3, row-major in
// `jacobians`, 6 doubles per point).
std::vector<Eigen::Vector2d> project(const Camera &camera,
                                     const std::vector<Eigen::Vector3d> &points_camera,
                                     std::vector<double> &jacobians);

// Normalised, undistorted image coordinates (x/z, y/z) of pixels.
std::vector<Eigen::Vector2d> undistort(const Camera &camera,
                                       const std::vector<Eigen::Vector2d> &pixels);

}  // namespace dp::vision
