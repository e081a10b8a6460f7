// A small ray-casting renderer that makes ground truth for the marker pipeline: flat
// textured rectangles (markers, box faces, a table, a hand) seen by a calibrated camera
// with lens distortion, plus lighting changes, blur and sensor noise.
//
// Each pixel is the mean of supersampling^2 rays. A ray's direction comes from
// cv::undistortPoints of its pixel position, so the image is the exact inverse of the
// cv::projectPoints model that ground-truth corners are computed with. Deterministic:
// noise comes from cv::RNG seeded per frame.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/core.hpp>
#include <vector>

#include "vision/camera.hpp"
#include "vision/dictionary.hpp"

namespace dp::vision::render {

// A rectangle; its frame: origin at the centre, x right, y up, z the front normal.
struct Plane {
  Isometry world_T_plane = Isometry::Identity();
  double width = 0, height = 0;  // metres
  cv::Mat texture;               // CV_32FC1 in [0, 1], row 0 at y = +height/2; empty: albedo
  float albedo = 0.5f;
  float back_albedo = 0.8f;  // the back side is plain (paper, plastic)
};

struct Lighting {
  double gain = 1.0, offset = 0.0;        // I = albedo * gain * (1 + gradient) + offset
  double gradient_x = 0, gradient_y = 0;  // relative change across the image width/height
};

struct RenderOptions {
  int supersampling = 3;    // rays per pixel along each axis
  bool adaptive = true;     // supersample only pixels next to an edge (same result, faster)
  float background = 0.3f;  // rays that hit nothing
  Lighting lighting;
  double blur_sigma_px = 0;  // Gaussian optical blur
  double noise_sigma = 0;    // Gaussian sensor noise, grey levels of 255
  uint64_t seed = 1;
};

class Renderer {
 public:
  explicit Renderer(const Camera &camera);
  // An 8-bit grey image of the camera's calibrated size.
  cv::Mat render(const std::vector<Plane> &planes, const RenderOptions &options) const;
  const Camera &camera() const { return camera_; }

 private:
  Camera camera_;
  cv::Mat rays_;  // CV_64FC2: normalised (x/z, y/z) of each pixel centre
};

// A square marker of outer side `side` (the black border) with `quiet_zone_bits` of
// white around it; the plane's frame is the marker's.
Plane marker_plane(const Dictionary &dictionary, int id, double side,
                   const Isometry &world_T_marker, int quiet_zone_bits = 1,
                   int pixels_per_bit = 16);

// A printed ChArUco board with `margin` metres of white paper around it. world_T_board
// is the pose of the board's own frame (OpenCV 4.6: origin at the top-left chessboard
// corner, x along a row, y down the board, z into it; charuco.hpp).
Plane charuco_plane(const cv::Ptr<cv::aruco::CharucoBoard> &board, const Isometry &world_T_board,
                    double margin = 0.01, int pixels_per_square = 96);

// An untextured rectangle.
Plane solid_plane(const Isometry &world_T_plane, double width, double height, float albedo);

// A low-contrast, seeded random texture (mean 0.5) for tables and walls.
cv::Mat clutter_texture(int size, uint64_t seed, double contrast = 0.15);

// Where a marker's corners appear, in detectMarkers' order (ground truth).
std::array<Eigen::Vector2d, 4> project_marker(const Camera &camera, const Isometry &world_T_marker,
                                              double side);

}  // namespace dp::vision::render
